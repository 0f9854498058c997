#pragma once
// Consistent co-rotational planar Euler-Bernoulli beam (dissertation section 2.1.2-2.1.3,
// after Crisfield 1990). Two nodes, DOFs q = [u1, v1, alpha, u2, v2, beta] (2.1.60):
// global nodal displacements and total nodal rotations. Rotations are unbounded angles
// (planar rotations commute and simply add), and the only angle ever wrapped is the
// small deformational one between a node's section and the element chord, so the beam
// rolls through any number of full turns without a branch cut.
//
// Strain measures:
//  * Engineering (CESM): P = EA u/lo, M = EI/lo [4 2; 2 4] theta (2.1.48)-(2.1.49), (2.1.75).
//  * Green-Lagrange effective (CGSM): eps = u/lo + (u/lo)^2/2 + theta^T [4 -1; -1 4] theta / 60
//    (2.1.111), P = EA eps, axial virtual work P lo d(eps) (2.1.113)-(2.1.114).
//
// Both derive from a strain energy U(u_bar, theta1, theta2) of the local quantities, so
// internal force and tangent follow by the chain rule through the local-to-global maps:
//   f = B^T g,   K = B^T D B + g_u * d2(u_bar)/dq2 + (g_1 + g_2) * d2(theta)/dq2,
// with B the rows g1^T, g2^T of (2.1.59), (2.1.67)-(2.1.72), g = dU/d(local), D the local
// Hessian of U, d2(u_bar)/dq2 = z z^T / lc (the P k_t2 term) and d2(theta_i)/dq2 =
// (r z^T + z r^T)/lc^2 (the M_i k_t3, M_i k_t4 terms). This is the consistent tangent
// (2.1.106) for CESM and (2.1.122) for CGSM, written compactly; the printed arcsin form
// of (2.1.53) is exactly theta_i here in its range |theta_i| < pi/2, which makes all its
// 1/cos and tan terms (k_t5 of (2.1.105)) cancel out of the exact derivative.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <type_traits>

#include "slidebeam/base/fast_atan2.hpp"
#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/elements/corotational_beam2d_inertia.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

enum class StrainMeasure {
  Engineering,   ///< CESM, section 2.1.2
  GreenLagrange  ///< CGSM, section 2.1.3
};

/// Local (co-rotational) state of the element: axial extension and local nodal rotations.
template <class Scalar>
struct CorotationalLocalState {
  Scalar lc;        ///< current chord length
  Scalar c, s;      ///< cos, sin of the chord angle phi
  Scalar u_bar;     ///< axial extension lc - lo (2.1.44)
  Scalar theta1;    ///< local rotation at node 1 (2.1.53)
  Scalar theta2;    ///< local rotation at node 2 (2.1.53)
};

class CorotationalBeam2D {
 public:
  static constexpr int num_dofs = 6;
  template <class S>
  using Vec = Eigen::Matrix<S, 6, 1>;
  template <class S>
  using Mat = Eigen::Matrix<S, 6, 6>;

  CorotationalBeam2D(const Eigen::Vector2d& X1, const Eigen::Vector2d& X2, const BeamSection2D& section,
                     StrainMeasure measure = StrainMeasure::GreenLagrange,
                     BeamMassModel mass_model = BeamMassModel::Corotational, bool rotary_inertia = false)
      : x21_(X2 - X1), section_(section), measure_(measure), mass_model_(mass_model), rotary_inertia_(rotary_inertia) {
    lo_ = x21_.norm();
    require_positive("element length", lo_);
    phi0_ = std::atan2(x21_.y(), x21_.x());
    // Per-element constants of the double kernel (local_gradient): divisions cost 4-5x a
    // multiplication and the kernel runs once per element per Newton iteration.
    inv_lo_ = 1.0 / lo_;
    EA_lo_ = section_.EA() / lo_;
    EI_lo_ = section_.EI() / lo_;
    // Lumped nodal mass and rotary inertia (corotational_beam2d_inertia's lumped branch).
    const double rhoA = section_.rho * section_.A, rhoI = rotary_inertia_ ? section_.rho * section_.I : 0.0;
    lumped_mass_ = 0.5 * rhoA * lo_;
    lumped_rotary_ = rhoA * lo_ * lo_ * lo_ / 78.0 + 0.5 * rhoI * lo_;
  }

  double initial_length() const noexcept { return lo_; }
  double initial_angle() const noexcept { return phi0_; }
  const Eigen::Vector2d& initial_chord() const noexcept { return x21_; }
  /// Lumped nodal mass and rotary inertia (the Lumped mass model).
  double lumped_mass() const noexcept { return lumped_mass_; }
  double lumped_rotary_inertia() const noexcept { return lumped_rotary_; }
  const BeamSection2D& section() const noexcept { return section_; }
  StrainMeasure strain_measure() const noexcept { return measure_; }

  /// Local quantities (2.1.43)-(2.1.56) from the global DOFs.
  template <class S>
  CorotationalLocalState<S> local_state(const Vec<S>& q) const {
    using std::atan2;
    using std::sqrt;
    CorotationalLocalState<S> st;
    const S ux = q[3] - q[0], uy = q[4] - q[1];  // u21 (2.1.42)
    const S dx = x21_.x() + ux, dy = x21_.y() + uy;
    st.lc = sqrt(dx * dx + dy * dy);
    const S inv_lc = 1.0 / st.lc;  // one division on the sqrt's dependency chain, not two
    st.c = dx * inv_lc;  // e1 (2.1.56)
    st.s = dy * inv_lc;
    // Belytschko-Hsieh round-off-safe extension (2.1.44).
    st.u_bar = ((2.0 * x21_.x() + ux) * ux + (2.0 * x21_.y() + uy) * uy) / (st.lc + lo_);
    // Local rotation = angle from the chord e1 to the section normal a1 (2.1.53)-(2.1.55):
    // theta_i = rotation_i + phi0 - phi, wrapped to [-pi, pi] only in this small relative
    // angle. One atan2 for the chord angle phi; std::remainder(x, 2 pi) wraps exactly for
    // any |x| (rigid rotations of many turns). The wrap subtracts a constant multiple of
    // 2 pi, so derivative parts (AutoDiff scalars) pass through unchanged.
    constexpr double two_pi = 6.283185307179586476925286766559;
    S phi;
    if constexpr (std::is_same<S, double>::value)
      phi = fast_atan2(dy, dx);  // within 2 ulp of std::atan2, inlined (base/fast_atan2.hpp)
    else
      phi = atan2(dy, dx);
    auto wrap = [](const S& x) -> S {
      if constexpr (std::is_arithmetic<S>::value) {
        // |x| <= pi: remainder(x, 2 pi) is x itself (quotient 0, ties to even), skip libm.
        return std::abs(x) <= 0.5 * two_pi ? x : std::remainder(x, two_pi);
      } else {
        S r = x;
        r.value() = std::remainder(x.value(), two_pi);
        return r;
      }
    };
    st.theta1 = wrap(q[2] + phi0_ - phi);
    st.theta2 = wrap(q[5] + phi0_ - phi);
    return st;
  }

  /// The effective Green-Lagrange axial strain (2.1.111) of the local state, e = u_bar / lo,
  /// in the operation order of the energies (energy_of, the discrete gradient, the sliding
  /// element's drive force); the gradient paths keep their own order h = d eps / d theta.
  template <class S>
  static S effective_strain(const S& e, const S& theta1, const S& theta2) {
    return e + 0.5 * e * e + (theta1 * (4.0 * theta1 - theta2) + theta2 * (4.0 * theta2 - theta1)) / 60.0;
  }

  /// Strain energy of the local state for an element of undeformed length lo, with any
  /// scalar type (also for lo: the sliding element differentiates it with respect to the
  /// free length). CESM: EA u^2 / (2 lo) (2.1.49); CGSM: EA lo eps^2 / 2 with eps of
  /// (2.1.111); bending theta^T EI/lo [2 1; 1 2] theta (2.1.75). local_energy below uses it.
  template <class S, class Len>
  static S energy_of(const S& u_bar, const S& theta1, const S& theta2, const Len& lo, double EA, double EI,
                     StrainMeasure measure) {
    const S Ub = EI / lo * (2.0 * theta1 * theta1 + 2.0 * theta1 * theta2 + 2.0 * theta2 * theta2);
    if (measure == StrainMeasure::Engineering) return 0.5 * EA * u_bar * u_bar / lo + Ub;
    const S e = u_bar / lo;
    const S eps = effective_strain(e, theta1, theta2);
    return 0.5 * EA * lo * eps * eps + Ub;
  }

  /// Strain energy U and its first and second derivatives with respect to the local
  /// quantities x = (u_bar, theta1, theta2).
  template <class S>
  void local_energy(const CorotationalLocalState<S>& st, S& U, Eigen::Matrix<S, 3, 1>& g,
                    Eigen::Matrix<S, 3, 3>& D) const {
    const double EA = section_.EA(), EI = section_.EI(), lo = lo_;
    // Bending: M = EI/lo [4 2; 2 4] theta (2.1.75)
    const S m1 = EI / lo * (4.0 * st.theta1 + 2.0 * st.theta2);
    const S m2 = EI / lo * (2.0 * st.theta1 + 4.0 * st.theta2);
    U = energy_of(st.u_bar, st.theta1, st.theta2, lo, EA, EI, measure_);
    D.setZero();
    if (measure_ == StrainMeasure::Engineering) {
      const S P = EA * st.u_bar / lo;  // (2.1.49)
      g << P, m1, m2;
      D(0, 0) = EA / lo;
    } else {
      // Effective Green-Lagrange axial strain (2.1.111) and its gradient (2.1.112).
      const S e = st.u_bar / lo;
      const S h1 = (4.0 * st.theta1 - st.theta2) / 30.0;  // d eps / d theta1
      const S h2 = (4.0 * st.theta2 - st.theta1) / 30.0;  // d eps / d theta2
      const S eps = e + 0.5 * e * e + (st.theta1 * h1 + st.theta2 * h2) * 0.5;
      const S P = EA * eps;
      const S de = 1.0 + e;  // d eps / d u_bar * lo
      // g = lo P d(eps)/dx  (2.1.113)-(2.1.114)
      g << P * de, P * lo * h1 + m1, P * lo * h2 + m2;
      D(0, 0) = EA / lo * de * de + P / lo;
      D(0, 1) = D(1, 0) = EA * de * h1;
      D(0, 2) = D(2, 0) = EA * de * h2;
      D(1, 1) = EA * lo * h1 * h1 + P * lo * (4.0 / 30.0);
      D(2, 2) = EA * lo * h2 * h2 + P * lo * (4.0 / 30.0);
      D(1, 2) = D(2, 1) = EA * lo * h1 * h2 - P * lo * (1.0 / 30.0);
    }
    D(1, 1) += 4.0 * EI / lo;
    D(2, 2) += 4.0 * EI / lo;
    D(1, 2) += 2.0 * EI / lo;
    D(2, 1) += 2.0 * EI / lo;
  }

  /// g = dU/d(u_bar, theta1, theta2) and the symmetric D of local_energy, without U
  /// (the same expressions, double only).
  void local_gradient(const CorotationalLocalState<double>& st, double& g0, double& g1, double& g2, double& D00,
                      double& D01, double& D02, double& D11, double& D12, double& D22) const {
    const double EA = section_.EA(), lo = lo_, EA_lo = EA_lo_, EI_lo = EI_lo_;
    const double m1 = EI_lo * (4.0 * st.theta1 + 2.0 * st.theta2);  // (2.1.75)
    const double m2 = EI_lo * (2.0 * st.theta1 + 4.0 * st.theta2);
    if (measure_ == StrainMeasure::Engineering) {
      g0 = EA_lo * st.u_bar;  // (2.1.49)
      g1 = m1;
      g2 = m2;
      D00 = EA_lo;
      D01 = D02 = D11 = D22 = D12 = 0.0;
    } else {
      const double e = st.u_bar * inv_lo_;  // (2.1.111)-(2.1.114)
      const double h1 = (4.0 * st.theta1 - st.theta2) * (1.0 / 30.0);
      const double h2 = (4.0 * st.theta2 - st.theta1) * (1.0 / 30.0);
      const double eps = e + 0.5 * e * e + (st.theta1 * h1 + st.theta2 * h2) * 0.5;
      const double P = EA * eps;
      const double de = 1.0 + e;
      g0 = P * de;
      g1 = P * lo * h1 + m1;
      g2 = P * lo * h2 + m2;
      D00 = EA_lo * de * de + P * inv_lo_;
      D01 = EA * de * h1;
      D02 = EA * de * h2;
      D11 = EA * lo * h1 * h1 + P * lo * (4.0 / 30.0);
      D22 = EA * lo * h2 * h2 + P * lo * (4.0 / 30.0);
      D12 = EA * lo * h1 * h2 - P * lo * (1.0 / 30.0);
    }
    D11 += 4.0 * EI_lo;  // = 4 EI / lo exactly (a power-of-two multiple)
    D22 += 4.0 * EI_lo;
    D12 += 2.0 * EI_lo;
  }

  /// Internal force f = dU/dq and (optionally) the consistent tangent K = d2U/dq2.
  template <class S>
  void internal_force(const Vec<S>& q, Vec<S>& f, Mat<S>* K) const {
    if constexpr (std::is_same<S, double>::value) {
      internal_force_scaled(q, f, K, 1.0);
      return;
    }
    const CorotationalLocalState<S> st = local_state(q);
    S U;
    Eigen::Matrix<S, 3, 1> g;
    Eigen::Matrix<S, 3, 3> D;
    local_energy(st, U, g, D);
    // r = d(lc)/dq (2.1.59); z/lc = d(phi)/dq (2.1.86), z = [s, -c, 0, -s, c, 0].
    Vec<S> r, z;
    r << -st.c, -st.s, S(0.0), st.c, st.s, S(0.0);
    z << st.s, -st.c, S(0.0), -st.s, st.c, S(0.0);
    // B = d(u_bar, theta1, theta2)/dq (2.1.71): theta_i = rotation_i + phi0 - phi.
    Eigen::Matrix<S, 3, 6> B;
    B.row(0) = r.transpose();
    const S inv_lc = S(1.0) / st.lc;
    B.row(1) = z.transpose() * (-inv_lc);
    B.row(2) = B.row(1);
    B(1, 2) += 1.0;
    B(2, 5) += 1.0;
    f.noalias() = B.transpose() * g;  // (2.1.73), (2.1.76)
    if (K) {
      K->noalias() = B.transpose() * D * B;                               // k_t1
      K->noalias() += (g[0] * inv_lc) * (z * z.transpose());             // P k_t2
      K->noalias() += ((g[1] + g[2]) * inv_lc * inv_lc) * (r * z.transpose() + z * r.transpose());  // M k_t3,4
    }
  }

  /// internal_force for doubles in reduced coordinates: f, K depend on q only through
  /// y = (w2 - w1, theta_a, theta_b) (the rows r, z of (2.1.59), (2.1.86) are [-e, 0, e, 0]
  /// patterns), so K = T^T Kr T with the 4 x 4 Kr and T the signed selection q -> y. Same
  /// formulas as the generic path (B^T D B + P k_t2 + M k_t3,4), ~5x fewer operations; the
  /// result agrees to round-off. Writes cK K (cK = 1: K itself) when K is non-null.
  void internal_force_scaled(const Vec<double>& q, Vec<double>& f, Mat<double>* K, double cK) const {
    internal_force_scaled(local_state(q), f, K, cK);
  }
  /// The same from the local state of q (local_state(q), e.g. computed for all elements
  /// of a group in one pass: ElementGroup).
  void internal_force_scaled(const CorotationalLocalState<double>& st, Vec<double>& f, Mat<double>* K, double cK) const {
    double g0, g1, g2, D00, D01, D02, D11, D12, D22;
    local_gradient(st, g0, g1, g2, D00, D01, D02, D11, D12, D22);
    const double c = st.c, s = st.s, il = 1.0 / st.lc;
    const double bx = s * il, by = -c * il;  // rows 1, 2 of B on w2 - w1: -z/lc (2.1.71)
    const double gm = g1 + g2;
    const double fx = c * g0 + bx * gm, fy = s * g0 + by * gm;  // f on w2 - w1 (2.1.73), (2.1.76)
    f << -fx, -fy, g1, fx, fy, g2;
    if (!K) return;
    // Kr = Br^T D Br + g0/lc zeta zeta^T + gm/lc^2 (rho zeta^T + zeta rho^T),
    // rho = (c, s) = r on w2 - w1, zeta = (-s, c) = z on w2 - w1.
    const double Dm = D01 + D02, Dt = D11 + 2.0 * D12 + D22;
    const double kp = g0 * il, km = gm * il * il;
    const double zx = -s, zy = c;
    const double kxx = D00 * c * c + 2.0 * Dm * c * bx + Dt * bx * bx + kp * zx * zx + 2.0 * km * c * zx;
    const double kyy = D00 * s * s + 2.0 * Dm * s * by + Dt * by * by + kp * zy * zy + 2.0 * km * s * zy;
    const double kxy = D00 * c * s + Dm * (c * by + bx * s) + Dt * bx * by + kp * zx * zy + km * (c * zy + zx * s);
    const double kx1 = D01 * c + (D11 + D12) * bx, ky1 = D01 * s + (D11 + D12) * by;
    const double kx2 = D02 * c + (D12 + D22) * bx, ky2 = D02 * s + (D12 + D22) * by;
    Mat<double>& k = *K;
    const double xx = cK * kxx, xy = cK * kxy, yy = cK * kyy, x1 = cK * kx1, y1 = cK * ky1, x2 = cK * kx2,
                 y2 = cK * ky2, t11 = cK * D11, t12 = cK * D12, t22 = cK * D22;
    // K(a, b) = sign_a sign_b Kr(y_a, y_b): node 1 translations enter y with sign -1.
    k << xx, xy, -x1, -xx, -xy, -x2,  //
        xy, yy, -y1, -xy, -yy, -y2,   //
        -x1, -y1, t11, x1, y1, t12,   //
        -xx, -xy, x1, xx, xy, x2,     //
        -xy, -yy, y1, xy, yy, y2,     //
        -x2, -y2, t12, x2, y2, t22;
  }

  /// The end sections (N1, V1, M1, N2, V2, M2) in the co-rotated axes (e1 the current
  /// chord; convention of fem/element_forces.hpp) straight from the local internal force
  /// f~ = [P M1 M2] of (2.1.73)-(2.1.74) ((2.1.49), (2.1.75); CGSM: the conjugates of
  /// (u_bar, theta1, theta2) of (2.1.113)-(2.1.114)): N = P at both ends, the end moments
  /// -M1 and M2 (M1, M2 act on the element's sections), and the shear that balances them
  /// over the chord, V = -(M1 + M2)/lc. Elastic force only: no inertia, no damping.
  std::array<double, 6> end_sections(const Vec<double>& q) const {
    const CorotationalLocalState<double> st = local_state(q);
    double g0, g1, g2, D00, D01, D02, D11, D12, D22;
    local_gradient(st, g0, g1, g2, D00, D01, D02, D11, D12, D22);
    const double V = -(g1 + g2) / st.lc;
    return {g0, V, -g1, g0, V, g2};
  }

  /// Residual and the combined Jacobian Je = cK K + cC C + cM M in one call, for the
  /// element groups (no separate K, C, M matrices). Handles the lumped and massless
  /// elements without stiffness-proportional damping; returns false otherwise (the caller
  /// then uses evaluate). Same values as evaluate followed by the combination.
  bool evaluate_combined(const ElementInput<double, 6>& in, double cK, double cC, double cM, Vec<double>& R,
                         Mat<double>* Je) const {
    if (!combined_applies(in)) return false;
    evaluate_combined(in, local_state(in.u), cK, cC, cM, R, Je);
    return true;
  }
  /// Whether evaluate_combined handles this request (lumped or no inertia, no beta damping).
  bool combined_applies(const ElementInput<double, 6>& in) const noexcept {
    const bool inertia = in.request.inertia && section_.rho > 0.0;
    return !(beta_ > 0.0 || (inertia && mass_model_ != BeamMassModel::Lumped));
  }
  using LocalState = CorotationalLocalState<double>;
  /// evaluate_combined with st = local_state(in.u) given (in.u itself is not read), for a
  /// request with combined_applies(in).
  void evaluate_combined(const ElementInput<double, 6>& in, const LocalState& st, double cK, double cC, double cM,
                         Vec<double>& R, Mat<double>* Je) const {
    const bool inertia = in.request.inertia && section_.rho > 0.0;
    if (Je && in.request.K) {
      internal_force_scaled(st, R, Je, cK);
    } else {
      internal_force_scaled(st, R, nullptr, 1.0);
      if (Je) Je->setZero();
    }
    if (!inertia) return;
    const double m = lumped_mass_, J = lumped_rotary_;
    const double diag[6] = {m, m, J, m, m, J};
    for (int i = 0; i < 6; ++i) R[i] += diag[i] * in.a[i];
    if (alpha_ > 0.0)
      for (int i = 0; i < 6; ++i) R[i] += alpha_ * (diag[i] * in.v[i]);
    if (Je) {
      if (in.request.C && alpha_ > 0.0)
        for (int i = 0; i < 6; ++i) (*Je)(i, i) += cC * (alpha_ * diag[i]);
      if (in.request.M)
        for (int i = 0; i < 6; ++i) (*Je)(i, i) += cM * diag[i];
    }
  }

  template <class S>
  void add_stiffness_damping(const ElementInput<S, 6>& in, ElementOutput<S, 6>& out) const {
    const CorotationalLocalState<S> st = local_state(in.u);
    Vec<S> r, z;
    r << -st.c, -st.s, S(0.0), st.c, st.s, S(0.0);
    z << st.s, -st.c, S(0.0), -st.s, st.c, S(0.0);
    Eigen::Matrix<S, 3, 6> B;
    const S inv_lc = S(1.0) / st.lc;
    B.row(0) = r.transpose();
    B.row(1) = z.transpose() * (-inv_lc);
    B.row(2) = B.row(1);
    B(1, 2) += 1.0;
    B(2, 5) += 1.0;
    // Material (linear) local stiffness (2.1.75).
    const double EA = section_.EA(), EI = section_.EI();
    Eigen::Matrix<S, 3, 3> Dm = Eigen::Matrix<S, 3, 3>::Zero();
    Dm(0, 0) = EA / lo_;
    Dm(1, 1) = Dm(2, 2) = 4.0 * EI / lo_;
    Dm(1, 2) = Dm(2, 1) = 2.0 * EI / lo_;
    const Mat<S> Cb = beta_ * (B.transpose() * Dm * B);
    out.residual.noalias() += Cb * in.v;
    if (in.request.C) out.C += Cb;
  }

  /// Power dissipated by the Rayleigh damping at (u, v).
  double damping_power(const Vec<double>& u, const Vec<double>& v) const {
    if (alpha_ == 0.0 && beta_ == 0.0) return 0.0;
    ElementInput<double, 6> in;
    in.u = u;
    in.v = v;
    in.request.inertia = true;
    in.request.K = false;
    in.request.C = false;
    in.request.M = false;
    ElementOutput<double, 6> with, without;
    evaluate(in, with);
    CorotationalBeam2D undamped = *this;
    undamped.alpha_ = undamped.beta_ = 0.0;
    undamped.evaluate(in, without);
    return (with.residual - without.residual).dot(v);
  }

  template <class S>
  S strain_energy(const Vec<S>& q) const {
    S U;
    Eigen::Matrix<S, 3, 1> g;
    Eigen::Matrix<S, 3, 3> D;
    local_energy(local_state(q), U, g, D);
    return U;
  }

  BeamMassModel mass_model() const noexcept { return mass_model_; }
  double rayleigh_alpha() const noexcept { return alpha_; }
  double rayleigh_beta() const noexcept { return beta_; }

  /// Rayleigh damping C = alpha M + beta K_m. The stiffness part acts on the rate of the
  /// local deformations only (B v, (2.1.71)), so rigid-body motion is not damped and the
  /// damping force is objective. Its dependence on u is left out of K (a secant damping
  /// tangent): Newton stays convergent but not exactly quadratic when beta > 0.
  void set_rayleigh(double alpha, double beta) {
    require_non_negative("damping.alpha", alpha);
    require_non_negative("damping.beta", beta);
    alpha_ = alpha;
    beta_ = beta;
  }

  /// Residual-form kernel: R_e = f_int(u) (+ f_inertia(u, v, a) when in.request.inertia),
  /// K = dR/du, C = dR/dv, M = dR/da (section 2.2.2, (2.2.35)-(2.2.41)).
  template <class S>
  void evaluate(const ElementInput<S, 6>& in, ElementOutput<S, 6>& out) const {
    internal_force(in.u, out.residual, in.request.K ? &out.K : nullptr);
    if (in.request.inertia && section_.rho > 0.0 && mass_model_ == BeamMassModel::Lumped) {
      // Lumped mass: constant diagonal M, no C or K contribution (the masses of
      // corotational_beam2d_inertia's lumped branch, without building three 6x6 matrices).
      const double m = lumped_mass_, J = lumped_rotary_;
      const double diag[6] = {m, m, J, m, m, J};
      for (int i = 0; i < 6; ++i) out.residual[i] += diag[i] * in.a[i];
      if (in.request.C) out.C.setZero();
      if (in.request.M) {
        out.M.setZero();
        for (int i = 0; i < 6; ++i) out.M(i, i) = S(diag[i]);
      }
      if (alpha_ > 0.0) {
        for (int i = 0; i < 6; ++i) out.residual[i] += alpha_ * (diag[i] * in.v[i]);
        if (in.request.C)
          for (int i = 0; i < 6; ++i) out.C(i, i) += alpha_ * diag[i];
      }
    } else if (in.request.inertia && section_.rho > 0.0) {
      BeamInertiaResult<S> inertia;
      const double rhoA = section_.rho * section_.A, rhoI = rotary_inertia_ ? section_.rho * section_.I : 0.0;
      corotational_beam2d_inertia<S>(x21_, rhoA, rhoI, mass_model_, in.u, in.v, in.a, inertia);
      out.residual += inertia.force;
      if (in.request.K) out.K += inertia.K;
      if (in.request.C) out.C = inertia.C;
      if (in.request.M) out.M = inertia.M;
      if (alpha_ > 0.0) {
        out.residual.noalias() += alpha_ * (inertia.M * in.v);
        if (in.request.C) out.C.noalias() += alpha_ * inertia.M;
      }
    } else {
      if (in.request.C) out.C.setZero();
      if (in.request.M) out.M.setZero();
    }
    if (in.request.inertia && beta_ > 0.0) add_stiffness_damping(in, out);
  }

  /// Kinetic energy of the element at (u, v) for its mass model: 1/2 v^T M(u) v (the
  /// kinetic co-energy (2.2.11) is quadratic in the velocities).
  double kinetic_energy(const Vec<double>& u, const Vec<double>& v) const {
    if (section_.rho <= 0.0) return 0.0;
    BeamInertiaResult<double> inertia;
    const double rhoA = section_.rho * section_.A, rhoI = rotary_inertia_ ? section_.rho * section_.I : 0.0;
    corotational_beam2d_inertia<double>(x21_, rhoA, rhoI, mass_model_, u, v, Vec<double>::Zero(), inertia);
    return 0.5 * v.dot(inertia.M * v);
  }

 private:
  Eigen::Vector2d x21_;
  BeamSection2D section_;
  StrainMeasure measure_;
  BeamMassModel mass_model_ = BeamMassModel::Corotational;
  bool rotary_inertia_ = false;
  double alpha_ = 0.0, beta_ = 0.0;
  double lo_ = 0.0;
  double phi0_ = 0.0;
  double inv_lo_ = 0.0, EA_lo_ = 0.0, EI_lo_ = 0.0;  ///< 1/lo, EA/lo, EI/lo (constructor)
  double lumped_mass_ = 0.0, lumped_rotary_ = 0.0;     ///< lumped nodal mass, rotary inertia
};

}  // namespace slidebeam
