#pragma once
// Updated Lagrangian (UL) planar Euler-Bernoulli beam (dissertation section 2.1.1, after
// Bathe & Bolourchi 1979), the planar restriction of the 3D element of ul_beam3d.hpp.
// Two nodes, global DOFs q = [u1, v1, theta1, u2, v2, theta2] (total displacements and
// rotations from the INITIAL configuration, as every solver's state is total).
//
// Reference configuration ("t"): the last committed (converged) state. The element is the
// straight chord between the committed node positions, of length l, with the committed
// stress field tau (2.1.21) stored at the integration points. The incremental nodal
// displacements u_bar = T (q - q_t), with T the chord rotation of t (2.1.3)-(2.1.4), drive
//   displacement field (2.1.2):  U1 = u(x) - y v'(x),  U2 = v(x),
//   interpolation (2.1.5)-(2.1.6): u linear, v cubic Hermite (nodal slopes = rotation
//   increments; the planar rows of (2.1.6)),
//   Green-Lagrange strain split (2.1.7)-(2.1.14) in matrix form eps = B_l u + 1/2 A Theta,
//     with Theta = [U1,1, U2,1, U1,2] (the planar part of (2.1.13)):
//     eps11 = U1,1 + 1/2 (U1,1^2 + U2,1^2),
//     gam12 = (U1,2 + U2,1) + U1,1 U1,2  = -U1,1 U2,1  (linear part 0: Euler-Bernoulli),
//   (the matrix form (2.1.11) with (2.1.14) gives the engineering shear gam12 = 2 eps12; the
//   1/2 printed in (2.1.10) for eta12 is the tensor component),
//   constitutive law (2.1.20)-(2.1.21): S = D eps + tau, D = diag(E, G),
//   internal force (2.1.23): f_bar = int (B_l + A B_nl)^T S dV over the volume at t,
//   tangent (2.1.27)-(2.1.34): K_bar = int (B_l + A B_nl)^T D (B_l + A B_nl) dV  (K_e)
//                                    + int B_nl^T <S> B_nl dV                  (K_g),
//   which is the exact derivative of f_bar (D and tau are constant over an increment),
//   so full Newton converges quadratically and the static tangent is symmetric.
// Global: f = T^T f_bar, K = T^T K_bar T.
//
// Integration: Gauss-Legendre, 5 points along the axis x 3 points across the depth, exact
// for every integrand: the strains are polynomials of degree <= 4 in x and <= 2 in y, the
// virtual-work and stiffness integrands of degree <= 8 in x and <= 4 in y (5-point Gauss is
// exact to degree 9, 3-point to degree 5). The section is the equivalent rectangle of A and
// I (depth h = sqrt(12 I/A)), which reproduces A and I exactly; the 4th moment int y^4 dA
// (only in strain-squared terms) is the rectangle's. The committed stress S = D eps + tau is
// a polynomial of the same degrees (<= 4 in x, <= 2 in y), so storing it at the 5 x 3
// points represents it exactly: no stress fitting is needed and every integral is exact.
//
// Commit (after convergence): tau <- S at every point (the 2nd Piola-Kirchhoff stress of
// the increment taken as the Cauchy stress of the new configuration, small strains), then
// the reference becomes the new chord. Rotations in the plane commute, so the planar
// rotation DOF is simply additive.
//
// Mass (section 2.2.1): the consistent Euler-Bernoulli mass (translational, no rotary
// inertia), rho A of the INITIAL length (mass conserved), in the local frame of the last
// committed configuration: M = T^T M_loc T, inertia force M a, constant within a step.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>

#include "slidebeam/base/error.hpp"
#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/fem/element_contract.hpp"
#include "slidebeam/fem/element_forces.hpp"

namespace slidebeam {

namespace ul_detail {
/// Gauss-Legendre points and weights on [0, 1] (5 points, exact to degree 9).
inline constexpr double gauss5_x[5] = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                       0.95308992296933200};
inline constexpr double gauss5_w[5] = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                       0.23931433524968324, 0.11846344252809454};
/// Gauss-Legendre points and weights on [-1, 1] (3 points, exact to degree 5).
inline constexpr double gauss3_x[3] = {-0.77459666924148338, 0.0, 0.77459666924148338};
inline constexpr double gauss3_w[3] = {0.55555555555555556, 0.88888888888888889, 0.55555555555555556};

/// Cubic Hermite functions on [0, l] at xi = x/l: values, first and second x-derivatives
/// for (v1, slope1, v2, slope2) (the f4, l f5, f6, -x f1 of (2.1.5)).
struct Hermite {
  double N[4], d1[4], d2[4];
  Hermite(double xi, double l) {
    const double x2 = xi * xi, x3 = x2 * xi;
    N[0] = 1 - 3 * x2 + 2 * x3;
    N[1] = l * (xi - 2 * x2 + x3);
    N[2] = 3 * x2 - 2 * x3;
    N[3] = l * (x3 - x2);
    d1[0] = (-6 * xi + 6 * x2) / l;
    d1[1] = 1 - 4 * xi + 3 * x2;
    d1[2] = (6 * xi - 6 * x2) / l;
    d1[3] = 3 * x2 - 2 * xi;
    d2[0] = (-6 + 12 * xi) / (l * l);
    d2[1] = (-4 + 6 * xi) / l;
    d2[2] = (6 - 12 * xi) / (l * l);
    d2[3] = (6 * xi - 2) / l;
  }
};

/// M += s * (a b^T + b a^T) (a, b double vectors; s scalar of any type).
template <class MatS, class VecD, class S>
inline void add_sym_outer(MatS& M, const VecD& a, const VecD& b, const S& s) {
  const int n = static_cast<int>(a.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) += s * (a[i] * b[j] + b[i] * a[j]);
}
/// M += s * a a^T.
template <class MatS, class VecD, class S>
inline void add_outer(MatS& M, const VecD& a, const S& s) {
  const int n = static_cast<int>(a.size());
  for (int j = 0; j < n; ++j) {
    if (a[j] == 0.0) continue;
    for (int i = 0; i < n; ++i) M(i, j) += s * (a[i] * a[j]);
  }
}
}  // namespace ul_detail

class UpdatedLagrangianBeam2D {
 public:
  static constexpr int num_dofs = 6;
  static constexpr int nx = 5, ny = 3, npts = nx * ny;
  template <class S>
  using Vec = Eigen::Matrix<S, 6, 1>;
  template <class S>
  using Mat = Eigen::Matrix<S, 6, 6>;

  /// G: shear modulus of the nonlinear shear strain gam12 (G = 0 drops it).
  UpdatedLagrangianBeam2D(const Eigen::Vector2d& X1, const Eigen::Vector2d& X2, const BeamSection2D& section, double G)
      : X1_(X1), X2_(X2), section_(section), G_(G) {
    section_.validate("section");
    require_non_negative("section.G", G_);
    if (!X1.allFinite() || !X2.allFinite()) throw InputError("beam.nodes", "node coordinates must be finite");
    lo_ = (X2 - X1).norm();
    require_positive("element length", lo_);
    h_ = std::sqrt(12.0 * section_.I / section_.A);
    reset();
  }
  /// G = E/2 (Poisson's ratio 0, as in the dissertation's examples).
  UpdatedLagrangianBeam2D(const Eigen::Vector2d& X1, const Eigen::Vector2d& X2, const BeamSection2D& section)
      : UpdatedLagrangianBeam2D(X1, X2, section, 0.5 * section.E) {}

  /// Back to the initial, stress-free configuration.
  void reset() {
    uc_.setZero();
    x1_ = X1_;
    x2_ = X2_;
    set_frame();
    tau11_.fill(0.0);
    tau12_.fill(0.0);
    q12_ = 0.0;
    committed_force_.setZero();
  }

  const BeamSection2D& section() const noexcept { return section_; }
  double shear_modulus() const noexcept { return G_; }
  double initial_length() const noexcept { return lo_; }
  /// Chord length and direction (cos, sin) of the last committed configuration.
  double reference_length() const noexcept { return l_; }
  double reference_cos() const noexcept { return c_; }
  double reference_sin() const noexcept { return s_; }
  const Vec<double>& committed_dofs() const noexcept { return uc_; }
  /// Committed stresses at point (i along x, j across y).
  double tau11(int i, int j) const { return tau11_[i * ny + j]; }
  double tau12(int i, int j) const { return tau12_[i * ny + j]; }

  /// Incremental local DOFs u_bar = T (q - q_t) (2.1.3)-(2.1.4).
  template <class S>
  Vec<S> local_increment(const Vec<S>& q) const {
    Vec<S> ub;
    for (int n = 0; n < 2; ++n) {
      const S dx = q[3 * n] - uc_[3 * n], dy = q[3 * n + 1] - uc_[3 * n + 1];
      ub[3 * n] = c_ * dx + s_ * dy;
      ub[3 * n + 1] = -s_ * dx + c_ * dy;
      ub[3 * n + 2] = q[3 * n + 2] - uc_[3 * n + 2];
    }
    return ub;
  }

  /// Local internal force (2.1.23) and tangent K_e + K_g (2.1.29), (2.1.33) for the
  /// increment ub. If `stress` is given, the current 2nd Piola-Kirchhoff stresses (S11, S12)
  /// at the points are written there (used by commit).
  template <class S>
  void local_force(const Vec<S>& ub, Vec<S>& f, Mat<S>* K, std::array<S, 2 * npts>* stress = nullptr,
                   S* energy = nullptr) const {
    using Eigen::Matrix;
    const double E = section_.E, G = G_, l = l_;
    f.setZero();
    if (K) K->setZero();
    if (energy) *energy = S(0.0);
    for (int i = 0; i < nx; ++i) {
      const double xi = ul_detail::gauss5_x[i];
      const ul_detail::Hermite H(xi, l);
      // Shape-function derivative rows: u' , v', v''  (2.1.18)-(2.1.19).
      Matrix<double, 6, 1> Nu1, Nv1, Nv2;
      Nu1 << -1.0 / l, 0, 0, 1.0 / l, 0, 0;
      Nv1 << 0, H.d1[0], H.d1[1], 0, H.d1[2], H.d1[3];
      Nv2 << 0, H.d2[0], H.d2[1], 0, H.d2[2], H.d2[3];
      S a_u1(0.0), a_v1(0.0), a_v2(0.0);
      for (int k = 0; k < 6; ++k) {
        a_u1 += Nu1[k] * ub[k];
        a_v1 += Nv1[k] * ub[k];
        a_v2 += Nv2[k] * ub[k];
      }
      for (int j = 0; j < ny; ++j) {
        const double y = 0.5 * h_ * ul_detail::gauss3_x[j];
        const double W = ul_detail::gauss5_w[i] * l * 0.5 * section_.A * ul_detail::gauss3_w[j];
        // Rows of Theta (2.1.13): g1 -> U1,1, g2 -> U2,1, (U1,2 = -U2,1).
        const Matrix<double, 6, 1> g1 = Nu1 - y * Nv2;
        const Matrix<double, 6, 1>& g2 = Nv1;
        const S T1 = a_u1 - y * a_v2;  // U1,1
        const S T2 = a_v1;             // U2,1
        const S eps11 = T1 + 0.5 * (T1 * T1 + T2 * T2);
        const S gam12 = -(T1 * T2);
        const int p = i * ny + j;
        const S S11 = E * eps11 + tau11_[p];   // (2.1.21)
        const S S12 = G * gam12 + tau12_[p];
        if (stress) {
          (*stress)[2 * p] = S11;
          (*stress)[2 * p + 1] = S12;
        }
        if (energy) {
          *energy += W * 0.5 * S11 * S11 / E;
          if (G > 0.0) *energy += W * 0.5 * S12 * S12 / G;
        }
        // (B_l + A B_nl) rows (2.1.16): d eps11 / d ub and d gam12 / d ub.
        Vec<S> de, dg;
        for (int k = 0; k < 6; ++k) {
          de[k] = g1[k] * (1.0 + T1) + g2[k] * T2;
          dg[k] = -(g1[k] * T2 + g2[k] * T1);
        }
        f += (W * S11) * de + (W * (S12 + q12_)) * dg;
        if (K) {
          // K_e (2.1.29)
          const S wE = W * E, wG = W * G;
          for (int b = 0; b < 6; ++b)
            for (int a = 0; a < 6; ++a) (*K)(a, b) += wE * de[a] * de[b] + wG * dg[a] * dg[b];
          // K_g (2.1.33)-(2.1.34): S11 (g1 g1^T + g2 g2^T) - S12 (g1 g2^T + g2 g1^T)
          ul_detail::add_outer(*K, g1, W * S11);
          ul_detail::add_outer(*K, g2, W * S11);
          ul_detail::add_sym_outer(*K, g1, g2, -(W * (S12 + q12_)));
        }
      }
    }
  }

  /// Internal force in global axes and its exact tangent (2.1.27).
  template <class S>
  void internal_force(const Vec<S>& q, Vec<S>& f, Mat<S>* K) const {
    const Vec<S> ub = local_increment(q);
    Vec<S> fb;
    if (!K) {
      local_force<S>(ub, fb, nullptr);
    } else {
      Mat<S> Kb;
      local_force<S>(ub, fb, &Kb);
      // K = T^T Kb T with T = blockdiag(R, R), R = [c s 0; -s c 0; 0 0 1].
      Mat<double> T = Mat<double>::Zero();
      for (int n = 0; n < 2; ++n) {
        T(3 * n, 3 * n) = c_;
        T(3 * n, 3 * n + 1) = s_;
        T(3 * n + 1, 3 * n) = -s_;
        T(3 * n + 1, 3 * n + 1) = c_;
        T(3 * n + 2, 3 * n + 2) = 1.0;
      }
      const Mat<S> Ts = T.template cast<S>();
      *K = Ts.transpose() * Kb * Ts;
    }
    for (int n = 0; n < 2; ++n) {
      f[3 * n] = c_ * fb[3 * n] - s_ * fb[3 * n + 1];
      f[3 * n + 1] = s_ * fb[3 * n] + c_ * fb[3 * n + 1];
      f[3 * n + 2] = fb[3 * n + 2];
    }
  }

  /// The end sections (N1, V1, M1, N2, V2, M2) in the co-rotated axes of the current chord
  /// (convention of fem/element_forces.hpp) from the updated internal force (2.1.23),
  /// f = T^T f_bar: the forces the element's neighbours exert on it at its ends. At the
  /// committed state it is the force of the converged increment, kept by commit: the
  /// committed stresses re-read in the new reference (f_bar at u_bar = 0) are not in
  /// equilibrium to the Newton tolerance, the increment's force is. Elastic force only (no
  /// inertia).
  std::array<double, 6> end_sections(const Vec<double>& q) const {
    Vec<double> f;
    if (q == uc_)
      f = committed_force_;
    else
      internal_force<double>(q, f, nullptr);
    const Eigen::Vector2d d = (X2_ + q.segment<2>(3)) - (X1_ + q.segment<2>(0));
    const double l = d.norm();
    return end_sections_from_end_forces(f.head<3>(), f.tail<3>(), d.x() / l, d.y() / l);
  }

  /// Consistent mass in global axes (section 2.2.1), for the committed frame.
  Mat<double> mass_matrix() const {
    const double m = section_.rho * section_.A * lo_ / 420.0, L = lo_;
    Mat<double> Ml;
    Ml << 140, 0, 0, 70, 0, 0,  //
        0, 156, 22 * L, 0, 54, -13 * L,  //
        0, 22 * L, 4 * L * L, 0, 13 * L, -3 * L * L,  //
        70, 0, 0, 140, 0, 0,  //
        0, 54, 13 * L, 0, 156, -22 * L,  //
        0, -13 * L, -3 * L * L, 0, -22 * L, 4 * L * L;
    Ml *= m;
    Mat<double> T = Mat<double>::Zero();
    for (int n = 0; n < 2; ++n) {
      T(3 * n, 3 * n) = c_;
      T(3 * n, 3 * n + 1) = s_;
      T(3 * n + 1, 3 * n) = -s_;
      T(3 * n + 1, 3 * n + 1) = c_;
      T(3 * n + 2, 3 * n + 2) = 1.0;
    }
    return T.transpose() * Ml * T;
  }

  /// Residual-form kernel: R_e = f_int(u relative to the committed state)
  /// (+ M a when in.request.inertia and rho > 0); K = dR/du, C = 0, M = dR/da.
  template <class S>
  void evaluate(const ElementInput<S, 6>& in, ElementOutput<S, 6>& out) const {
    internal_force<S>(in.u, out.residual, in.request.K ? &out.K : nullptr);
    const bool inertia = in.request.inertia && section_.rho > 0.0;
    if (inertia || in.request.M) {
      const Mat<S> M = mass_matrix().template cast<S>();
      if (inertia) out.residual.noalias() += M * in.a;
      if (in.request.M) {
        if (inertia)
          out.M = M;
        else
          out.M.setZero();
      }
    }
    if (in.request.C) out.C.setZero();
  }

  /// Accepts the converged state q (total DOFs): stores the stresses S as the new tau and
  /// makes the current chord the reference configuration.
  void commit(const Vec<double>& q) {
    if (!q.allFinite()) throw AnalysisError("UpdatedLagrangianBeam2D::commit: non-finite DOFs");
    std::array<double, 2 * npts> st;
    Vec<double> fb;
    local_force<double>(local_increment<double>(q), fb, nullptr, &st);
    for (int p = 0; p < npts; ++p) {
      tau11_[p] = st[2 * p];
      tau12_[p] = st[2 * p + 1];
    }
    for (int n = 0; n < 2; ++n) {  // f = T^T f_bar in the frame of the increment (end_sections)
      committed_force_[3 * n] = c_ * fb[3 * n] - s_ * fb[3 * n + 1];
      committed_force_[3 * n + 1] = s_ * fb[3 * n] + c_ * fb[3 * n + 1];
      committed_force_[3 * n + 2] = fb[3 * n + 2];
    }
    uc_ = q;
    x1_ = X1_ + q.segment<2>(0);
    x2_ = X2_ + q.segment<2>(3);
    set_frame();
    update_equilibrium_shear();
  }

  /// Elastic strain energy stored in the current stresses, int 1/2 S^T D^-1 S dV (the
  /// stress-based energy of the small-strain material; with tau = 0 it is the strain energy
  /// of the increment's potential up to O(strain^3) terms). It is NOT the potential of the
  /// internal force in general (the UL path is history-dependent), so tests use it for
  /// energy balance checks only.
  double strain_energy(const Vec<double>& q) const {
    Vec<double> fb;
    double U = 0.0;
    local_force<double>(local_increment<double>(q), fb, nullptr, nullptr, &U);
    return U;
  }

  /// Kinetic energy 1/2 v^T M v.
  double kinetic_energy(const Vec<double>& /*q*/, const Vec<double>& v) const {
    if (section_.rho <= 0.0) return 0.0;
    return 0.5 * v.dot(mass_matrix() * v);
  }

 private:
  /// Transverse shear of the new configuration, tau12 = Q/A from the element end forces
  /// (see UpdatedLagrangianBeam3D::update_equilibrium_shear): the Euler-Bernoulli field
  /// carries no bending shear strain, so without it K_g would not turn the shear force
  /// with the element.
  void update_equilibrium_shear() {
    q12_ = 0.0;
    Vec<double> f0;
    local_force<double>(Vec<double>::Zero(), f0, nullptr);
    q12_ = f0[4] / section_.A;
  }
  void set_frame() {
    const Eigen::Vector2d d = x2_ - x1_;
    l_ = d.norm();
    if (!(l_ > 0.0) || !std::isfinite(l_))
      throw AnalysisError("UpdatedLagrangianBeam2D: committed element length is " + detail::format_value(l_));
    c_ = d.x() / l_;
    s_ = d.y() / l_;
  }

  Eigen::Vector2d X1_, X2_, x1_, x2_;
  BeamSection2D section_;
  double G_ = 0.0, lo_ = 0.0, h_ = 0.0;
  double l_ = 0.0, c_ = 1.0, s_ = 0.0;
  double q12_ = 0.0;  ///< equilibrium shear stress Q/A at t
  Vec<double> uc_ = Vec<double>::Zero();
  Vec<double> committed_force_ = Vec<double>::Zero();  ///< internal force of the converged increment (global axes)
  std::array<double, npts> tau11_{}, tau12_{};
};

}  // namespace slidebeam
