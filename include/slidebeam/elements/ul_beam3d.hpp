#pragma once
// Updated Lagrangian (UL) 3D prismatic Euler-Bernoulli beam (dissertation section 2.1.1,
// after Bathe & Bolourchi 1979). Two nodes, six DOFs per node; global DOFs
//   q = [d1 (3), r1 (3), d2 (3), r2 (3)]
// d: total displacements from the initial configuration; r: the ACCUMULATED incremental
// rotation vectors (global axes). r is only ever used as a difference r - r_t within an
// increment (the increment's rotation vector, small and additive as in Bathe & Bolourchi);
// the nodal orientation itself is tracked by a proper rotation update at every commit,
// R_node <- exp([r - r_t]x) R_node (Rodrigues), never by adding angles.
//
// Reference configuration t = last committed state: straight chord x1 -> x2 (e1), section
// axes e2 (local y) and e3 = e1 x e2 (local z) from the two nodal section vectors a1, a2
// (the orientation vector carried by each node's rotation): e2 = normalize of the part of
// (a1 + a2)/2 normal to e1. Incremental local DOFs (2.1.4), here ordered
//   u_bar = [u1, v1, w1, tx1, ty1, tz1, u2, v2, w2, tx2, ty2, tz2],
// with the dissertation's slopes dv/dx = tz, dw/dx = -ty, are the increment's
// DEFORMATIONAL DOFs (incremental_corotation3d.hpp): the rigid rotation of the increment is
// removed (local axes of the frame that follows the current chord), since the slopes would
// take it as a bend; f = B^T f_bar, K = B^T K_bar B + sum_i f_bar_i d^2 u_bar_i / dq^2.
//
// Kinematics (2.1.2): U1 = u - y v' - z w', U2 = v - z theta, U3 = w + y theta;
// interpolation (2.1.5)-(2.1.6): u, theta linear, v, w cubic Hermite.
// Displacement gradient Theta (2.1.13) = [U1,1 U2,1 U3,1 U1,2 U3,2 U1,3 U2,3] = G(x,y,z) u_bar,
//   U1,1 = u' - y v'' - z w'',  U2,1 = v' - z theta',  U3,1 = w' + y theta',
//   U1,2 = -v',  U3,2 = theta,  U1,3 = -w',  U2,3 = -theta.
// Green-Lagrange strains (2.1.7)-(2.1.11), eps = B_l u_bar + 1/2 A(Theta) Theta (engineering shears):
//   eps11 = U1,1 + 1/2 (U1,1^2 + U2,1^2 + U3,1^2)
//   gam12 = (U1,2 + U2,1) + U1,1 U1,2 + U3,1 U3,2        (linear part -z theta')
//   gam13 = (U1,3 + U3,1) + U1,1 U1,3 + U2,1 U2,3        (linear part  y theta')
// Constitutive (2.1.20)-(2.1.21): S = D eps + tau, D = diag(E, Gt, Gt) with Gt = G J/(Iy+Iz):
// the Euler-Bernoulli field (2.1.2) has no warping, so its torsional stiffness would be
// G (Iy + Iz); scaling the shear modulus by J/(Iy + Iz) gives the St Venant stiffness G J.
// Internal force (2.1.23) f_bar = int (B_l + A B_nl)^T S dV, tangent (2.1.27)-(2.1.34)
// K_e = int (B_l + A B_nl)^T D (B_l + A B_nl) dV, K_g = int B_nl^T <S> B_nl dV; K_e + K_g is the
// exact derivative of f_bar (symmetric); B = d u_bar / dq maps them to global axes.
//
// Integration: Gauss-Legendre 5 (axis) x 3 x 3 (equivalent rectangle of the section,
// depth h = sqrt(12 Iz/A) along y and width b = sqrt(12 Iy/A) along z, exact for A, Iy,
// Iz), exact for all integrands: strains have degree <= 4 in x and <= 2 in each of y, z,
// the integrands degree <= 8 in x and <= 4 in y, z (Gauss 5: degree 9, Gauss 3: degree 5).
// The committed stresses S = D eps + tau stay in that polynomial space, so storing them at
// the 45 points represents them exactly (no stress fit). Sections are assumed doubly
// symmetric, principal axes = local (y, z); the 4th section moments are the rectangle's.
//
// Commit: tau <- S at every point (2nd Piola-Kirchhoff of the increment = Cauchy stress of
// the new configuration, small strains), nodal section vectors rotated by exp of the
// increment's nodal rotation vectors, new chord and frame.
//
// Mass (section 2.2.1): the consistent 12 x 12 Euler-Bernoulli mass (translations, and
// the torsional inertia rho (Iy + Iz)), rho A of the initial length, in the frame at t.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>

#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/element_contract.hpp"
#include "slidebeam/elements/incremental_corotation3d.hpp"
#include "slidebeam/elements/incremental_corotation3d_derivatives.hpp"
#include "slidebeam/elements/ul_beam2d.hpp"

namespace slidebeam {

/// Section and material of a 3D beam (principal axes y, z; doubly symmetric).
struct BeamSection3D {
  double E = 0.0;    ///< Young's modulus
  double G = 0.0;    ///< shear modulus
  double A = 0.0;    ///< area
  double Iy = 0.0;   ///< second moment about local y: int z^2 dA (bending in the x-z plane)
  double Iz = 0.0;   ///< second moment about local z: int y^2 dA (bending in the x-y plane)
  double J = 0.0;    ///< St Venant torsion constant
  double rho = 0.0;  ///< mass density (0 for statics)

  void validate(const std::string& prefix = "section") const {
    require_positive(prefix + ".E", E);
    require_positive(prefix + ".G", G);
    require_positive(prefix + ".A", A);
    require_positive(prefix + ".Iy", Iy);
    require_positive(prefix + ".Iz", Iz);
    require_positive(prefix + ".J", J);
    require_non_negative(prefix + ".rho", rho);
  }
};

/// Rotation matrix exp([w]x) of a rotation vector w (Rodrigues' formula, series near 0).
inline Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& w) {
  const double t2 = w.squaredNorm();
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  double a, b;  // sin t / t, (1 - cos t) / t^2
  if (t2 < 1e-8) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    const double t = std::sqrt(t2);
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

class UpdatedLagrangianBeam3D {
 public:
  static constexpr int num_dofs = 12;
  static constexpr int nx = 5, ns = 3, npts = nx * ns * ns;
  template <class S>
  using Vec = Eigen::Matrix<S, 12, 1>;
  template <class S>
  using Mat = Eigen::Matrix<S, 12, 12>;

  /// `orientation`: a vector not parallel to the element, whose part normal to the axis is
  /// the local y axis (the section axis of Iz).
  UpdatedLagrangianBeam3D(const Eigen::Vector3d& X1, const Eigen::Vector3d& X2, const BeamSection3D& section,
                          const Eigen::Vector3d& orientation, bool second_order_rotations = true)
      : X1_(X1), X2_(X2), section_(section), second_order_(second_order_rotations) {
    section_.validate("section");
    if (!X1.allFinite() || !X2.allFinite()) throw InputError("beam.nodes", "node coordinates must be finite");
    lo_ = (X2 - X1).norm();
    require_positive("element length", lo_);
    if (!orientation.allFinite()) throw InputError("beam.orientation", "must be a finite vector");
    const Eigen::Vector3d e1 = (X2 - X1) / lo_;
    const Eigen::Vector3d y = orientation - orientation.dot(e1) * e1;
    if (!(y.norm() > 1e-8 * orientation.norm()) || orientation.norm() == 0.0)
      throw InputError("beam.orientation", "must not be zero or parallel to the element axis");
    a0_ = y.normalized();
    h_ = std::sqrt(12.0 * section_.Iz / section_.A);
    b_ = std::sqrt(12.0 * section_.Iy / section_.A);
    Gt_ = section_.G * section_.J / (section_.Iy + section_.Iz);
    reset();
  }

  void reset() {
    ref_.q.setZero();
    ref_.x1 = X1_;
    ref_.x2 = X2_;
    ref_.a1 = a0_;
    ref_.a2 = a0_;
    set_frame();
    tau_.fill(0.0);
    q12_ = q13_ = 0.0;
  }

  const BeamSection3D& section() const noexcept { return section_; }
  double initial_length() const noexcept { return lo_; }
  bool second_order_rotations() const noexcept { return second_order_; }
  double reference_length() const noexcept { return ref_.length; }
  /// Rows e1, e2, e3 of the local frame at the last committed configuration.
  const Eigen::Matrix3d& reference_frame() const noexcept { return ref_.L; }
  const Vec<double>& committed_dofs() const noexcept { return ref_.q; }
  /// The committed configuration the increment is measured from (incremental_corotation3d.hpp).
  const CorotationReference& corotation_reference() const noexcept { return ref_; }

  /// The increment's deformational local DOFs (incremental_corotation3d.hpp): the rigid
  /// rotation of the increment removed, local axes of the current chord frame.
  Vec<double> local_increment(const Vec<double>& q) const { return deformational_increment(q, ref_); }

  /// Local force (2.1.23) and tangent (2.1.27)-(2.1.34); optional stresses (S11, S12, S13)
  /// per point and stress energy.
  ///
  /// Every strain row (B_l + A B_nl) and every K_g term is a combination of seven shape
  /// vectors of the axial station, n = [u', v', v'', w', w'', theta, theta'] (at most four
  /// non-zeros each), with coefficients polynomial in the section point (y, z). The 45 points
  /// therefore only accumulate 7-coefficient rows and a 7 x 7 coefficient matrix per station
  /// (C = sum W (E a a^T + G (b b^T + c c^T)) + the K_g coefficients); the 12 x 12 tangent is
  /// formed once per station as sum C_ab n_a n_b^T on the non-zeros.
  template <class S>
  void local_force(const Vec<S>& ub, Vec<S>& f, Mat<S>* K, std::array<S, 3 * npts>* stress = nullptr,
                   S* energy = nullptr) const {
    using C7 = Eigen::Matrix<S, 7, 1>;
    using D7 = Eigen::Matrix<double, 7, 1>;
    enum { U1 = 0, V1 = 1, V2 = 2, W1 = 3, W2 = 4, TH = 5, TH1 = 6 };
    const double E = section_.E, G = Gt_, l = l_;
    f.setZero();
    if (K) K->setZero();
    if (energy) *energy = S(0.0);
    // Section rotation phi = (theta, -w', v') and its x-derivative: p1, p1', p2, p2', p3, p3',
    // as (shape vector, sign).
    const int pidx[6] = {TH, TH1, W1, W2, V1, V2};
    const double psgn[6] = {1.0, 1.0, -1.0, -1.0, 1.0, 1.0};
    for (int i = 0; i < nx; ++i) {
      const ul_detail::Hermite H(ul_detail::gauss5_x[i], l);
      const double xi = ul_detail::gauss5_x[i];
      // The seven shape vectors on their non-zeros (v: dofs 1, 5, 7, 11; w: 2, 4, 8, 10 with
      // the slopes -ty).
      int nnz[7], idx[7][4];
      double val[7][4];
      auto set2 = [&](int a, int i0, double v0, int i1, double v1) {
        nnz[a] = 2;
        idx[a][0] = i0;
        val[a][0] = v0;
        idx[a][1] = i1;
        val[a][1] = v1;
      };
      set2(U1, 0, -1.0 / l, 6, 1.0 / l);
      set2(TH, 3, 1.0 - xi, 9, xi);
      set2(TH1, 3, -1.0 / l, 9, 1.0 / l);
      {
        const int iv[4] = {1, 5, 7, 11}, iw[4] = {2, 4, 8, 10};
        const double sw[4] = {1.0, -1.0, 1.0, -1.0};
        nnz[V1] = nnz[V2] = nnz[W1] = nnz[W2] = 4;
        for (int k = 0; k < 4; ++k) {
          idx[V1][k] = idx[V2][k] = iv[k];
          idx[W1][k] = idx[W2][k] = iw[k];
          val[V1][k] = H.d1[k];
          val[V2][k] = H.d2[k];
          val[W1][k] = sw[k] * H.d1[k];
          val[W2][k] = sw[k] * H.d2[k];
        }
      }
      S a[7];  // n_a . u_bar
      for (int s = 0; s < 7; ++s) {
        a[s] = S(0.0);
        for (int k = 0; k < nnz[s]; ++k) a[s] += val[s][k] * ub[idx[s][k]];
      }
      const S au1 = a[U1], av1 = a[V1], av2 = a[V2], aw1 = a[W1], aw2 = a[W2], at = a[TH], at1 = a[TH1];
      const S pv[6] = {at, at1, -aw1, -aw2, av1, av2};
      C7 fc = C7::Zero();                                   // force coefficients of the station
      Eigen::Matrix<S, 7, 7> Cm = Eigen::Matrix<S, 7, 7>::Zero();  // tangent coefficients
      S m11[6] = {S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0)};  // W S11 times 1, y, z, y^2, z^2, y z
      for (int j = 0; j < ns; ++j)
        for (int k = 0; k < ns; ++k) {
          const double y = 0.5 * h_ * ul_detail::gauss3_x[j], z = 0.5 * b_ * ul_detail::gauss3_x[k];
          const double W = ul_detail::gauss5_w[i] * l * 0.25 * section_.A * ul_detail::gauss3_w[j] * ul_detail::gauss3_w[k];
          // Rows of Theta (2.1.13) as coefficients of n.
          D7 g1 = D7::Zero(), g2 = D7::Zero(), g3 = D7::Zero();
          g1[U1] = 1.0;
          g1[V2] = -y;
          g1[W2] = -z;
          g2[V1] = 1.0;
          g2[TH1] = -z;
          g3[W1] = 1.0;
          g3[TH1] = y;
          // g4 = -n_v1, g5 = n_theta, g6 = -n_w1, g7 = -n_theta.
          const S T1 = au1 - y * av2 - z * aw2, T2 = av1 - z * at1, T3 = aw1 + y * at1;
          const S T4 = -av1, T5 = at, T6 = -aw1, T7 = -at;
          S e11 = T1 + 0.5 * (T1 * T1 + T2 * T2 + T3 * T3);
          S g12 = -z * at1 + T1 * T4 + T3 * T5;
          S g13 = y * at1 + T1 * T6 + T2 * T7;
          // Second-order rotation terms (Bathe & Bolourchi 1979): the section displacement
          // phi x r + 1/2 phi x (phi x r), r = (0, y, z), phi = (theta, -w', v'); their
          // contributions to the linear strain operator, quadratic in u_bar:
          //   q11 = 1/2 y (p1' p2 + p1 p2') + 1/2 z (p1' p3 + p1 p3')
          //   q12 = 1/2 p1 p2 + 1/2 z (p2' p3 + p2 p3') - y (p1 p1' + p3 p3')
          //   q13 = 1/2 p1 p3 + 1/2 y (p2' p3 + p2 p3') - z (p1 p1' + p2 p2')
          // Each term c a.u b.u adds c (a b^T + b a^T) to the strain's Hessian.
          struct Term { int comp; double c; int a, b; };
          const Term terms[14] = {{0, 0.5 * y, 1, 2}, {0, 0.5 * y, 0, 3}, {0, 0.5 * z, 1, 4}, {0, 0.5 * z, 0, 5},
                                  {1, 0.5, 0, 2},     {1, 0.5 * z, 3, 4}, {1, 0.5 * z, 2, 5}, {1, -y, 0, 1},
                                  {1, -y, 4, 5},      {2, 0.5, 0, 4},     {2, 0.5 * y, 3, 4}, {2, 0.5 * y, 2, 5},
                                  {2, -z, 0, 1},      {2, -z, 2, 3}};
          const int nterms = second_order_ ? 14 : 0;
          for (int t = 0; t < nterms; ++t) {
            const S v = terms[t].c * pv[terms[t].a] * pv[terms[t].b];
            if (terms[t].comp == 0) e11 += v;
            else if (terms[t].comp == 1) g12 += v;
            else g13 += v;
          }
          const int p = (i * ns + j) * ns + k;
          const S S11 = E * e11 + tau_[3 * p], S12 = G * g12 + tau_[3 * p + 1], S13 = G * g13 + tau_[3 * p + 2];
          if (stress) {  // material stresses only: the equilibrium shear is re-derived at commit
            (*stress)[3 * p] = S11;
            (*stress)[3 * p + 1] = S12;
            (*stress)[3 * p + 2] = S13;
          }
          if (energy) *energy += W * 0.5 * (S11 * S11 / E + (S12 * S12 + S13 * S13) / G);
          // (B_l + A B_nl) rows (2.1.16) as coefficients of n.
          C7 de, d2, d3;
          for (int m = 0; m < 7; ++m) {
            de[m] = g1[m] * (1.0 + T1) + g2[m] * T2 + g3[m] * T3;
            d2[m] = g1[m] * T4;  // the rest below
            d3[m] = g1[m] * T6;
          }
          d2[TH1] += -z;
          d2[V1] -= T1;   // g4 T1
          for (int m = 0; m < 7; ++m) d2[m] += g3[m] * T5;
          d2[TH] += T3;   // g5 T3
          d3[TH1] += y;
          d3[W1] -= T1;   // g6 T1
          for (int m = 0; m < 7; ++m) d3[m] += g2[m] * T7;
          d3[TH] -= T2;   // g7 T2
          for (int t = 0; t < nterms; ++t) {
            C7& d = terms[t].comp == 0 ? de : (terms[t].comp == 1 ? d2 : d3);
            const int ia = terms[t].a, ib = terms[t].b;
            d[pidx[ia]] += terms[t].c * pv[ib] * psgn[ia];
            d[pidx[ib]] += terms[t].c * pv[ia] * psgn[ib];
          }
          fc += (W * S11) * de + (W * S12) * d2 + (W * S13) * d3;
          // Equilibrium shear stresses Q/A (see commit): no linear virtual work (the linear
          // shear strains are torsional, int z dA = int y dA = 0), only their nonlinear part.
          fc += (W * q12_) * d2 + (W * q13_) * d3;
          fc[TH1] += W * (q12_ * z - q13_ * y);
          if (K) {
            const S wE = W * E, wG = W * G;
            Cm.noalias() += (wE * de) * de.transpose();
            Cm.noalias() += (wG * d2) * d2.transpose();
            Cm.noalias() += (wG * d3) * d3.transpose();
            // K_g (2.1.33)-(2.1.34)
            const S s11 = W * S11, s12 = W * (S12 + q12_), s13 = W * (S13 + q13_);
            // s11 (g1 g1^T + g2 g2^T + g3 g3^T) is quadratic in (y, z): its section moments
            // are added once per station (below).
            m11[0] += s11;
            m11[1] += s11 * y;
            m11[2] += s11 * z;
            m11[3] += s11 * (y * y);
            m11[4] += s11 * (z * z);
            m11[5] += s11 * (y * z);
            // sym(g1, g4) s12 + sym(g3, g5) s12 + sym(g1, g6) s13 + sym(g2, g7) s13
            for (int r = 0; r < 7; ++r) {
              const S gv = -s12 * g1[r], g5v = s12 * g3[r], g6v = -s13 * g1[r], g7v = -s13 * g2[r];
              Cm(r, V1) += gv;
              Cm(V1, r) += gv;
              Cm(r, TH) += g5v + g7v;
              Cm(TH, r) += g5v + g7v;
              Cm(r, W1) += g6v;
              Cm(W1, r) += g6v;
            }
            for (int t = 0; t < nterms; ++t) {
              const S sk = terms[t].comp == 0 ? s11 : (terms[t].comp == 1 ? s12 : s13);
              const int ia = terms[t].a, ib = terms[t].b;
              const S v = terms[t].c * sk * (psgn[ia] * psgn[ib]);
              Cm(pidx[ia], pidx[ib]) += v;
              Cm(pidx[ib], pidx[ia]) += v;
            }
          }
        }
      if (K) {
        // sum W S11 (g1 g1^T + g2 g2^T + g3 g3^T), g1 = n_u' - y n_v'' - z n_w'',
        // g2 = n_v' - z n_theta', g3 = n_w' + y n_theta' (the rows of Theta, 2.1.13).
        Cm(U1, U1) += m11[0];
        Cm(V1, V1) += m11[0];
        Cm(W1, W1) += m11[0];
        Cm(U1, V2) -= m11[1];
        Cm(V2, U1) -= m11[1];
        Cm(U1, W2) -= m11[2];
        Cm(W2, U1) -= m11[2];
        Cm(V2, V2) += m11[3];
        Cm(W2, W2) += m11[4];
        Cm(V2, W2) += m11[5];
        Cm(W2, V2) += m11[5];
        Cm(V1, TH1) -= m11[2];
        Cm(TH1, V1) -= m11[2];
        Cm(W1, TH1) += m11[1];
        Cm(TH1, W1) += m11[1];
        Cm(TH1, TH1) += m11[3] + m11[4];
      }
      // f += sum_a fc_a n_a; K += sum_ab C_ab n_a n_b^T, on the non-zeros.
      for (int s = 0; s < 7; ++s)
        for (int k = 0; k < nnz[s]; ++k) f[idx[s][k]] += fc[s] * val[s][k];
      if (K)
        for (int sb = 0; sb < 7; ++sb)
          for (int kb = 0; kb < nnz[sb]; ++kb)
            for (int sa = 0; sa < 7; ++sa) {
              const S c = Cm(sa, sb) * val[sb][kb];
              for (int ka = 0; ka < nnz[sa]; ++ka) (*K)(idx[sa][ka], idx[sb][kb]) += c * val[sa][ka];
            }
    }
  }

  /// Global force f = B^T f_bar(u_bar(q)) and tangent K = B^T K_bar B + sum_i f_bar_i
  /// d^2 u_bar_i / dq^2, B = d u_bar / dq, from the deformational increment u_bar(q) and its
  /// closed-form derivatives (incremental_corotation3d_derivatives.hpp): the exact derivative
  /// of f. The increment's nine quantities z carry all the dependence (dz/dq = Z).
  template <class S>
  void internal_force(const Vec<S>& q, Vec<S>& f, Mat<S>* K) const {
    static_assert(std::is_same<S, double>::value, "UpdatedLagrangianBeam3D::internal_force is evaluated in double");
    const Eigen::Matrix<double, 9, 1> z = increment_chord_and_rotations(q, ref_);
    DeformationalIncrementDerivatives d;
    deformational_increment_derivatives(z, ref_, d);
    Vec<double> fb;
    // u_bar's rows other than the seven active ones are zero (the chord frame fixes them).
    Eigen::Matrix<double, 7, 9> Ba;
    for (int i = 0; i < 7; ++i) Ba.row(i) = d.B.row(kActiveDofs[i]);
    if (K) {
      Mat<double> Kb;
      local_force<double>(d.ub, fb, &Kb);
      Eigen::Matrix<double, 7, 7> Ka;
      for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 7; ++i) Ka(i, j) = Kb(kActiveDofs[i], kActiveDofs[j]);
      Eigen::Matrix<double, 9, 9> Kz = deformational_increment_hessian(d, fb);
      Kz.noalias() += Ba.transpose() * (Ka * Ba);
      scatter_chord_matrix(Kz, *K);
    } else {
      local_force<double>(d.ub, fb, nullptr);
    }
    Eigen::Matrix<double, 7, 1> fa;
    for (int i = 0; i < 7; ++i) fa[i] = fb[kActiveDofs[i]];
    const Eigen::Matrix<double, 9, 1> fz = Ba.transpose() * fa;
    // f = Z^T fz: the chord moves with d2 and against d1.
    f.template segment<3>(0) = -fz.template segment<3>(0);
    f.template segment<3>(3) = fz.template segment<3>(3);
    f.template segment<3>(6) = fz.template segment<3>(0);
    f.template segment<3>(9) = fz.template segment<3>(6);
  }

  /// Consistent mass (section 2.2.1) in global axes for the frame at t.
  Mat<double> mass_matrix() const {
    const double rA = section_.rho * section_.A, L = lo_, m = rA * L / 420.0;
    Mat<double> Ml = Mat<double>::Zero();
    const double ax = rA * L / 6.0, tor = section_.rho * (section_.Iy + section_.Iz) * L / 6.0;
    Ml(0, 0) = Ml(6, 6) = 2 * ax;
    Ml(0, 6) = Ml(6, 0) = ax;
    Ml(3, 3) = Ml(9, 9) = 2 * tor;
    Ml(3, 9) = Ml(9, 3) = tor;
    Eigen::Matrix4d Mb;
    Mb << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L, -3 * L * L, 54, 13 * L, 156, -22 * L, -13 * L, -3 * L * L,
        -22 * L, 4 * L * L;
    Mb *= m;
    const int iv[4] = {1, 5, 7, 11}, iw[4] = {2, 4, 8, 10};
    const double sw[4] = {1.0, -1.0, 1.0, -1.0};
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        Ml(iv[a], iv[b]) = Mb(a, b);
        Ml(iw[a], iw[b]) = sw[a] * sw[b] * Mb(a, b);
      }
    Mat<double> T = Mat<double>::Zero();
    for (int blk = 0; blk < 4; ++blk) T.block<3, 3>(3 * blk, 3 * blk) = ref_.L;
    return T.transpose() * Ml * T;
  }

  template <class S>
  void evaluate(const ElementInput<S, 12>& in, ElementOutput<S, 12>& out) const {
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

  void commit(const Vec<double>& q) {
    if (!q.allFinite()) throw AnalysisError("UpdatedLagrangianBeam3D::commit: non-finite DOFs");
    std::array<double, 3 * npts> st;
    Vec<double> fb;
    local_force<double>(local_increment(q), fb, nullptr, &st);
    tau_ = st;
    ref_.a1 = rotation_from_vector(q.segment<3>(3) - ref_.q.segment<3>(3)) * ref_.a1;
    ref_.a2 = rotation_from_vector(q.segment<3>(9) - ref_.q.segment<3>(9)) * ref_.a2;
    ref_.q = q;
    ref_.x1 = X1_ + q.segment<3>(0);
    ref_.x2 = X2_ + q.segment<3>(6);
    set_frame();
    update_equilibrium_shear();
  }

  /// Stress-based elastic energy int 1/2 S^T D^-1 S dV (see UpdatedLagrangianBeam2D).
  double strain_energy(const Vec<double>& q) const {
    Vec<double> fb;
    double U = 0.0;
    local_force<double>(local_increment(q), fb, nullptr, nullptr, &U);
    return U;
  }
  double kinetic_energy(const Vec<double>& /*q*/, const Vec<double>& v) const {
    if (section_.rho <= 0.0) return 0.0;
    return 0.5 * v.dot(mass_matrix() * v);
  }

 private:
  /// The Euler-Bernoulli field has no shear strain from bending, so the transverse shear
  /// forces Q (= dM/dx) are not in the material stresses. Like the dissertation (which
  /// fits tau to the stresses from the element's end forces, section 2.1.1.7) the shear
  /// part of tau is taken from the element end forces of the new configuration:
  /// tau12 = Qy/A, tau13 = Qz/A (uniform; Q constant without distributed loads). They do
  /// no linear virtual work; their nonlinear part (K_g) turns the shear forces with the
  /// element, without which a rigid rotation would leave them behind.
  void update_equilibrium_shear() {
    q12_ = q13_ = 0.0;
    Vec<double> f0;
    local_force<double>(Vec<double>::Zero(), f0, nullptr);
    q12_ = f0[7] / section_.A;
    q13_ = f0[8] / section_.A;
  }
  void set_frame() {
    const Eigen::Vector3d d = ref_.x2 - ref_.x1;
    l_ = d.norm();
    ref_.length = l_;
    if (!(l_ > 0.0) || !std::isfinite(l_))
      throw AnalysisError("UpdatedLagrangianBeam3D: committed element length is " + detail::format_value(l_));
    const Eigen::Vector3d e1 = d / l_;
    const Eigen::Vector3d a = 0.5 * (ref_.a1 + ref_.a2);
    Eigen::Vector3d e2 = a - a.dot(e1) * e1;
    if (!(e2.norm() > 1e-10)) throw AnalysisError("UpdatedLagrangianBeam3D: section axis became parallel to the element axis");
    e2.normalize();
    const Eigen::Vector3d e3 = e1.cross(e2);
    ref_.L.row(0) = e1.transpose();
    ref_.L.row(1) = e2.transpose();
    ref_.L.row(2) = e3.transpose();
  }

  /// Local DOFs of u_bar that the chord frame leaves free (the rest are zero by construction).
  static constexpr int kActiveDofs[7] = {3, 4, 5, 6, 9, 10, 11};
  /// K = Z^T Kz Z (chord_jacobian): the chord's 3 x 3 blocks enter d1 with a minus sign.
  static void scatter_chord_matrix(const Eigen::Matrix<double, 9, 9>& Kz, Mat<double>& K) {
    const int rows[4] = {0, 3, 0, 6};  // z block of each node block d1, r1, d2, r2
    const double sign[4] = {-1.0, 1.0, 1.0, 1.0};
    for (int I = 0; I < 4; ++I)
      for (int J = 0; J < 4; ++J)
        K.template block<3, 3>(3 * I, 3 * J) = (sign[I] * sign[J]) * Kz.template block<3, 3>(rows[I], rows[J]);
  }

  Eigen::Vector3d X1_, X2_, a0_;
  CorotationReference ref_;  ///< committed configuration: nodes, section vectors, frame, chord, DOFs
  BeamSection3D section_;
  bool second_order_ = true;
  double q12_ = 0.0, q13_ = 0.0;  ///< equilibrium shear stresses Qy/A, Qz/A at t
  double lo_ = 0.0, h_ = 0.0, b_ = 0.0, Gt_ = 0.0, l_ = 0.0;
  std::array<double, 3 * npts> tau_{};
};

}  // namespace slidebeam
