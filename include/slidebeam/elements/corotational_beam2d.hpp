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
#include <cmath>

#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/elements/corotational_beam2d_inertia.hpp"
#include "slidebeam/elements/element.hpp"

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
  }

  double initial_length() const noexcept { return lo_; }
  double initial_angle() const noexcept { return phi0_; }
  const Eigen::Vector2d& initial_chord() const noexcept { return x21_; }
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
    st.c = dx / st.lc;  // e1 (2.1.56)
    st.s = dy / st.lc;
    // Belytschko-Hsieh round-off-safe extension (2.1.44).
    st.u_bar = ((2.0 * x21_.x() + ux) * ux + (2.0 * x21_.y() + uy) * uy) / (st.lc + lo_);
    // Local rotation = angle from the chord e1 to the section normal a1 (2.1.53)-(2.1.55):
    // theta_i = rotation_i + phi0 - phi, wrapped to [-pi, pi] only in this small relative
    // angle. One atan2 for the chord angle phi; std::remainder(x, 2 pi) wraps exactly for
    // any |x| (rigid rotations of many turns). The wrap subtracts a constant multiple of
    // 2 pi, so derivative parts (AutoDiff scalars) pass through unchanged.
    constexpr double two_pi = 6.283185307179586476925286766559;
    const S phi = atan2(dy, dx);
    auto wrap = [](const S& x) -> S {
      if constexpr (std::is_arithmetic<S>::value) {
        return std::remainder(x, two_pi);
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
    const S eps = e + 0.5 * e * e + (theta1 * (4.0 * theta1 - theta2) + theta2 * (4.0 * theta2 - theta1)) / 60.0;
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

  /// Internal force f = dU/dq and (optionally) the consistent tangent K = d2U/dq2.
  template <class S>
  void internal_force(const Vec<S>& q, Vec<S>& f, Mat<S>* K) const {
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
      const double rhoA = section_.rho * section_.A, rhoI = rotary_inertia_ ? section_.rho * section_.I : 0.0;
      const double lo = lo_;
      const double m = 0.5 * rhoA * lo;
      const double J = rhoA * lo * lo * lo / 78.0 + 0.5 * rhoI * lo;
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
};

}  // namespace slidebeam
