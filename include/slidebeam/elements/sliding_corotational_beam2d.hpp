#pragma once
// Consistent co-rotational variable-domain sliding beam element (dissertation section 5.2).
//
// Frame, DOFs and the flow rate g = a + b xi: fem/element_contract.hpp.
//
// Kinematics ((5.2.8)-(5.2.15), (5.2.22)-(5.2.24)). With x1 = node a's position, d = chord,
// phi = chord angle, e2 = (-sin phi, cos phi) and the local rotations thbar_k = th_k - phi
// (2.1.53), the co-rotational interpolation places the material at xi in [0, 1] at
//     r(xi) = x1 + xi d + lo (N3(xi) thbar_a + N4(xi) thbar_b) e2 = sum_k N_k(xi) P_k,
//     N = [1, xi, xi (1-xi)^2, -xi^2 (1-xi)],   P = [x1, d, lo thbar_a e2, lo thbar_b e2]
// (N3, N4 here are the rotation entries 3 and 6 of H2 in (5.2.15), numbered by position in N)
// (the axial part of (5.2.14) is exactly xi d because lo + u_bar = |d|; the transverse part
// is (5.2.15) with zeta = 2 xi - 1). P are "primitives": nonlinear in q, explicitly time
// dependent through lo(t) and the mesh points s_k(t).
//
// Kinetic co-energy (5.2.46) with the material derivative D/Dt = d/dt|_xi + g d/dxi
// ((5.2.45) and Appendix G (86)-(91)):
//     T = 1/2 mu int_0^1 |sum N_k dP_k/dt + g sum N_k' P_k|^2 dxi,   mu = rhoA lo
//       = 1/2 mu (Pdot^T G Pdot + 2 Pdot^T B P + P^T S P),
//     G = int N N^T,  B = int g N N'^T = a B0 + b B1,  S = int g^2 N' N'^T = a^2 S0 + 2ab S1 + b^2 S2.
// Lagrange's equations are covariant under the time-dependent point map q -> P(q, t), so the
// element's inertia force is f_q = A^T f_P, A = dP/dq ((5.2.22)-(5.2.29) are this map written
// out through Q and dQ/dt), with the primitive-space form of (5.2.36)-(5.2.38):
//     f_P = m Pddot + c_eq Pdot + k_eq P,
//     m = mu G,  c_eq = dm/dt + c2 - c2^T = mu_dot G + mu (B - B^T)             (5.2.37)
//     k_eq = k_m + dc2/dt = -mu S + d(mu B)/dt                                  (5.2.38)
// (each acting on both components of the 2-vectors P_k). The sliding inertia force f_eq of
// (5.2.40) is the part of this that does not vanish with q: the mesh points s_k(t) J1 and
// lo(t) inside P. All integrals are exact (4-point Gauss on polynomials of degree <= 6).
//
// Strain energy: the co-rotational energy of corotational_beam2d.hpp (CESM or CGSM) with the
// current undeformed length lo(t) = L(t)/n. Rotary inertia is neglected, as in (5.2.6).
//
// Jacobians: K and C of the inertia part by forward-mode dual numbers (base/dual.hpp) through
// the primitives in 8 reduced directions (chord d, its rate, the two rotations and their
// rates; see inertia_jacobians); M = A^T m A exactly; the elastic tangent is the
// exact consistent tangent of CorotationalBeam2D. The drive force (the generalized force on
// the prescribed coordinate L) is d/dt(dLag/dV) - dLag/dL of the element Lagrangian, by one
// hyper-dual evaluation each (base/hyper_dual.hpp; drive_force), or in closed form from the
// primitives together with the energies (energies(), used for the per-step outputs).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <type_traits>

#include "slidebeam/base/dual.hpp"
#include "slidebeam/base/hyper_dual.hpp"
#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/elements/corotational_beam2d.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

namespace detail {

/// Exact element integrals of the co-rotational interpolation N(xi) (constants).
struct SlidingCorotationalIntegrals {
  Eigen::Matrix4d G, B0, B1, S0, S1, S2;
  Eigen::Vector4d W;  ///< int N dxi (gravity)

  static void shape(double x, Eigen::Vector4d& N, Eigen::Vector4d& dN) {
    N << 1.0, x, x * (1.0 - x) * (1.0 - x), -x * x * (1.0 - x);
    dN << 0.0, 1.0, 1.0 - 4.0 * x + 3.0 * x * x, -2.0 * x + 3.0 * x * x;
  }

  SlidingCorotationalIntegrals() {
    // 4-point Gauss-Legendre on [0, 1]: exact for degree 7.
    const double r1 = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
    const double r2 = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
    const double w1 = (18.0 + std::sqrt(30.0)) / 36.0, w2 = (18.0 - std::sqrt(30.0)) / 36.0;
    const double xs[4] = {-r2, -r1, r1, r2}, ws[4] = {w2, w1, w1, w2};
    G.setZero();
    B0.setZero();
    B1.setZero();
    S0.setZero();
    S1.setZero();
    S2.setZero();
    W.setZero();
    for (int p = 0; p < 4; ++p) {
      const double x = 0.5 * (1.0 + xs[p]), w = 0.5 * ws[p];
      Eigen::Vector4d N, dN;
      shape(x, N, dN);
      G += w * N * N.transpose();
      B0 += w * N * dN.transpose();
      B1 += (w * x) * N * dN.transpose();
      S0 += w * dN * dN.transpose();
      S1 += (w * x) * dN * dN.transpose();
      S2 += (w * x * x) * dN * dN.transpose();
      W += w * N;
    }
  }

  static const SlidingCorotationalIntegrals& get() {
    static const SlidingCorotationalIntegrals I;
    return I;
  }
};

template <class S>
inline double scalar_value(const S& x) {
  if constexpr (std::is_arithmetic<S>::value)
    return x;
  else
    return x.value();
}

/// atan2 for the element's scalars: fast_atan2 (within 2 ulp of std::atan2, inlined) for
/// doubles, the scalar type's own atan2 otherwise (Dual uses fast_atan2 for its value too).
template <class S>
inline S scalar_atan2(const S& y, const S& x) {
  using std::atan2;
  if constexpr (std::is_same<S, double>::value)
    return fast_atan2(y, x);
  else
    return atan2(y, x);
}

/// x - 2 pi k with k chosen on the value, so derivative parts pass unchanged.
template <class S>
inline S wrap_angle(const S& x) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  const double v = scalar_value(x);
  if (std::abs(v) <= 0.5 * two_pi) return x;  // remainder(v, 2 pi) = v: the same bits, without libm
  return x - (v - std::remainder(v, two_pi));
}

}  // namespace detail

class SlidingCorotationalBeam2D {
 public:
  static constexpr int num_dofs = 6;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;

  explicit SlidingCorotationalBeam2D(const BeamSection2D& section, StrainMeasure measure = StrainMeasure::GreenLagrange,
                                     const Eigen::Vector2d& gravity_channel = Eigen::Vector2d::Zero())
      : section_(section), measure_(measure), gravity_(gravity_channel) {
    section.validate("section");
    require_finite("gravity", gravity_channel.x());
    require_finite("gravity", gravity_channel.y());
  }

  const BeamSection2D& section() const noexcept { return section_; }
  StrainMeasure strain_measure() const noexcept { return measure_; }
  const Eigen::Vector2d& gravity() const noexcept { return gravity_; }
  /// Section rotation from the third nodal DOF (the rotation itself).
  static double rotation(const SlidingElementMotion&, double theta) { return theta; }
  /// d(rotation)/d(dof3) and its second derivative: a tip moment M does the virtual work
  /// M d(rotation), so its generalized force on the third DOF is M times the first.
  static Eigen::Vector2d rotation_derivatives(const SlidingElementMotion&, double) { return {1.0, 0.0}; }

  /// Residual R = inertia (when dynamic) + dPi/dq - gravity force and K = dR/dq,
  /// C = dR/dqdot, M = dR/dqddot (C, M zero when !dynamic).
  void evaluate(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd, bool dynamic, Vec6& R,
                Mat6* K, Mat6* C, Mat6* M) const {
    // Elastic part: the fixed-length co-rotational element at the current lo.
    const CorotationalBeam2D elastic(Eigen::Vector2d(m.s_start, 0.0), Eigen::Vector2d(m.s_start + m.lo, 0.0),
                                     section_, measure_);
    elastic.internal_force<double>(q, R, K);
    const bool gravity = gravity_.squaredNorm() > 0.0;
    if (!dynamic && !gravity) {
      if (C) C->setZero();
      if (M) M->setZero();
      return;
    }
    if (!dynamic) {
      // Gravity only (statics): -grad of the potential, with its tangent.
      if (!K) {
        Vec6 fg;
        gravity_force<double>(m, q, fg);
        R += fg;
      } else {
        using D6 = Dual<6>;
        Eigen::Matrix<D6, 6, 1> qa, fg;
        for (int i = 0; i < 6; ++i) qa[i] = D6::variable(q[i], i);
        gravity_force<D6>(m, qa, fg);
        for (int i = 0; i < 6; ++i) {
          R[i] += fg[i].v;
          for (int j = 0; j < 6; ++j) (*K)(i, j) += fg[i].d[j];
        }
      }
      if (C) C->setZero();
      if (M) M->setZero();
      return;
    }
    if (!K && !C) {
      // Residual only: the same double operations as the value part of the dual path.
      Vec6 f;
      inertia_force<double>(m, q, qd, qdd, f);
      if (gravity) {
        Vec6 fg;
        gravity_force<double>(m, q, fg);
        f += fg;
      }
      R += f;
      if (M) *M = mass_matrix(m, q);
      return;
    }
    inertia_jacobians(m, q, qd, qdd, gravity, R, K, C, M);
  }

  /// Inertia force f_q = A^T f_P (see the header comment), any scalar type.
  template <class S>
  void inertia_force(const SlidingElementMotion& m, const Eigen::Matrix<S, 6, 1>& q, const Eigen::Matrix<S, 6, 1>& qd,
                     const Eigen::Matrix<S, 6, 1>& qdd, Eigen::Matrix<S, 6, 1>& f) const {
    Primitives<S> p;
    primitives(m, q, qd, &qdd, p);
    Eigen::Matrix4d mass, c_eq, k_eq;
    inertia_coefficients(m, mass, c_eq, k_eq);
    Eigen::Matrix<S, 4, 2> fP;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 2; ++c) {
        S acc = S(0.0);
        for (int l = 0; l < 4; ++l)
          acc += mass(k, l) * p.Pdd(l, c) + c_eq(k, l) * p.Pd(l, c) + k_eq(k, l) * p.P(l, c);
        fP(k, c) = acc;
      }
    project(p, m.lo, fP, f);
  }

  /// Residual term of gravity: +d(potential)/dq, potential = -mu sum_k W_k g.P_k (the
  /// residual holds internal minus external forces, so this is minus the gravity load).
  template <class S>
  void gravity_force(const SlidingElementMotion& m, const Eigen::Matrix<S, 6, 1>& q, Eigen::Matrix<S, 6, 1>& f) const {
    const auto& I = detail::SlidingCorotationalIntegrals::get();
    Primitives<S> p;
    const Eigen::Matrix<S, 6, 1> zero = Eigen::Matrix<S, 6, 1>::Zero();
    primitives<S>(m, q, zero, nullptr, p);
    const double mu = section_.rho * section_.A * m.lo;
    Eigen::Matrix<S, 4, 2> fP;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 2; ++c) fP(k, c) = S(-mu * I.W[k] * gravity_[c]);
    project(p, m.lo, fP, f);
  }

  /// M = A^T (mu G) A, exact (the residual is linear in qddot).
  Mat6 mass_matrix(const SlidingElementMotion& m, const Vec6& q) const {
    Primitives<double> p;
    primitives<double>(m, q, Vec6::Zero(), nullptr, p);
    return mass_of(p, m.lo);
  }

  /// Small-displacement elastic stiffness at length lo in the undeformed configuration
  /// (Euler-Bernoulli, for Rayleigh / Yuh-Young damping).
  Mat6 linear_stiffness(const SlidingElementMotion& m) const {
    const CorotationalBeam2D elastic(Eigen::Vector2d(m.s_start, 0.0), Eigen::Vector2d(m.s_start + m.lo, 0.0),
                                     section_, StrainMeasure::Engineering);
    Vec6 f;
    Mat6 K;
    elastic.internal_force<double>(Vec6::Zero(), f, &K);
    return K;
  }

  /// Stiffness-proportional (Rayleigh) damping matrix on the rates of the local
  /// deformations only: B^T K_l B, B = d(u_bar, thbar_a, thbar_b)/dq (2.1.71) at q and K_l
  /// the linear local stiffness at lo (2.1.75), as CorotationalBeam2D does. Rigid rotations
  /// and the axial drawing-in of a bending beam (no strain) are not damped, so the damping
  /// force is objective; K0 in the channel frame would damp them.
  Mat6 stiffness_damping_matrix(const SlidingElementMotion& m, const Vec6& q) const {
    const double dx = m.lo + q[3] - q[0], dy = q[4] - q[1];
    const double l = std::sqrt(dx * dx + dy * dy), c = dx / l, s = dy / l;
    Eigen::Matrix<double, 3, 6> B;
    B << -c, -s, 0.0, c, s, 0.0,  // d(lc)/dq
        -s / l, c / l, 1.0, s / l, -c / l, 0.0,  // d(thbar_a)/dq = e_tha - d(phi)/dq
        -s / l, c / l, 0.0, s / l, -c / l, 1.0;
    const double EA = section_.EA(), EI = section_.EI(), lo = m.lo;
    Eigen::Matrix3d Kl;
    Kl << EA / lo, 0.0, 0.0, 0.0, 4.0 * EI / lo, 2.0 * EI / lo, 0.0, 2.0 * EI / lo, 4.0 * EI / lo;
    return B.transpose() * Kl * B;
  }

  /// The explicit lo(t) part of the local STRETCHING rate, as a damping force:
  /// Bᵀ K_l (∂ū/∂lo lo_dot, 0, 0). The element length grows with the deployment while the
  /// DOFs are held at the moving mesh points, so dū/dt = B₁ qdot + (∂ū/∂lo) lo_dot; with
  /// B₁ qdot alone a turned, unstretched chord carried through the moving mesh was
  /// "stretched" at (1 - cos phi) lo_dot and damped with beta EA / lo (measured: CC strain
  /// energy 33 J against UL 0.005 J in a fast extrusion with beta = 3e-3 s). From
  /// dx = lo + q4 - q1: ∂l/∂lo = c, ∂ū/∂lo = c - 1 = -dy^2 / (l (l + dx)).
  /// The rotation rates keep B qdot (no ∂thbar/∂lo = s/l term): that term is FIRST order in
  /// the deflection and would part CC from the linear element's beta K0 qdot at small
  /// amplitude (measured 5.1e-4 of a 1 mm response), while the axial term is second order
  /// and vanishes in the linear limit. The total stiffness-damping force is
  /// beta (stiffness_damping_matrix qdot + this).
  Vec6 stiffness_damping_rate_offset(const SlidingElementMotion& m, const Vec6& q) const {
    const double dx = m.lo + q[3] - q[0], dy = q[4] - q[1];
    const double l = std::sqrt(dx * dx + dy * dy), c = dx / l, s = dy / l;
    const double axial_force = section_.EA() / m.lo * (-dy * dy / (l * (l + dx))) * m.lo_dot;
    Vec6 f;
    f << -c * axial_force, -s * axial_force, 0.0, c * axial_force, s * axial_force, 0.0;  // B₁ᵀ N
    return f;
  }
  /// The axial stretching rate the damping sees: B₁ qdot + (∂ū/∂lo) lo_dot (for tests).
  double stiffness_damping_stretch_rate(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd) const {
    const double dx = m.lo + q[3] - q[0], dy = q[4] - q[1];
    const double l = std::sqrt(dx * dx + dy * dy), c = dx / l, s = dy / l;
    return c * (qd[3] - qd[0]) + s * (qd[4] - qd[1]) - dy * dy / (l * (l + dx)) * m.lo_dot;
  }

  double strain_energy(const SlidingElementMotion& m, const Vec6& q) const {
    return lagrangian_parts<double, double>(m, q, Vec6(Vec6::Zero()), m.lo * m.count, m.V)[1];
  }
  double gravity_energy(const SlidingElementMotion& m, const Vec6& q) const {
    return lagrangian_parts<double, double>(m, q, Vec6(Vec6::Zero()), m.lo * m.count, m.V)[2];
  }
  /// Kinetic energy of the element's material (including its transport along J1).
  double kinetic_energy(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd) const {
    return lagrangian_parts<double, double>(m, q, qd, m.lo * m.count, m.V)[0];
  }

  /// The element's share of the force the drive must apply along J1 to keep the prescribed
  /// motion: F = d/dt(dLag/dV) - dLag/dL, Lag = T - Pi - gravity potential, as a function
  /// of (q, qdot, L, V); d/dt along the motion (qdot, qddot, V, dV).
  double drive_force(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd) const {
    const double L = m.lo * m.count;
    // d/dt (dLag/dV): direction 1 = time (first-order Taylor of the trajectory), 2 = V.
    Eigen::Matrix<HyperDual, 6, 1> qh, qdh;
    for (int i = 0; i < 6; ++i) {
      qh[i] = HyperDual(q[i], qd[i], 0.0);
      qdh[i] = HyperDual(qd[i], qdd[i], 0.0);
    }
    const HyperDual Lh(L, m.V, 0.0), Vh(m.V, m.dV, 1.0);
    const auto a = lagrangian_parts<HyperDual>(m, qh, qdh, Lh, Vh);
    const double ddt_dLdV = (a[0] - a[1] - a[2]).d12;
    // dLag/dL at fixed q, qdot, V.
    Eigen::Matrix<HyperDual, 6, 1> q0, qd0;
    for (int i = 0; i < 6; ++i) {
      q0[i] = HyperDual(q[i]);
      qd0[i] = HyperDual(qd[i]);
    }
    const auto b = lagrangian_parts<HyperDual>(m, q0, qd0, HyperDual(L, 1.0, 0.0), HyperDual(m.V));
    const double dLdL = (b[0] - b[1] - b[2]).d1;
    return ddt_dLdV - dLdL;
  }

  /// kinetic_energy, strain_energy, gravity_energy and drive_force in one pass, in closed
  /// form from the double primitives (equal to those to round-off; they cost 5 Lagrangian
  /// evaluations, two of them hyper-dual). With T = T(P, Pdot, L, V) written as
  ///     T = 1/2 c L [Pdot.G Pdot + 2 w Pdot.Bh P + w^2 P.Sh P],  c = rhoA / n, w = V / L,
  ///     B = w Bh, Bh = k B0 - B1,  S = w^2 Sh, Sh = k^2 S0 - 2k S1 + S2  (k = n - i + 1),
  /// and P = P(q, L), Pdot = A qdot + P_L V (P_L = dP/dL at fixed q), the chain rule gives
  /// d/dt(dT/dV) - dT/dL = P_L . f_P + d/dt(dT/dV|_P) - dT/dL|_P (the terms through P_L cancel
  /// since d(P_L)/dt = dPdot/dL), f_P = m Pddot + c_eq Pdot + k_eq P the primitive inertia
  /// force of inertia_force ((5.2.36)-(5.2.38)), and
  ///     d/dt(dT/dV|_P) = c [Pddot.Bh P + Pdot.Bh Pdot + w_dot P.Sh P + 2 w Pdot.Sh P],
  ///     dT/dL|_P = c/2 [Pdot.G Pdot - w^2 P.Sh P].
  /// dPi/dL and dVg/dL at fixed q are the explicit lo-derivatives of energy_of ((2.1.44),
  /// (2.1.111)) and of the gravity potential (1/n d/dlo).
  SlidingElementEnergies energies(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd) const {
    const auto& I = detail::SlidingCorotationalIntegrals::get();
    Primitives<double> p;
    primitives<double>(m, q, qd, &qdd, p);
    const double n = static_cast<double>(m.count), j = static_cast<double>(m.index - 1);
    const double k = static_cast<double>(m.count - m.index + 1);
    const double rhoA = section_.rho * section_.A, cn = rhoA / n, lo = m.lo, mu = rhoA * lo;
    const double w = -m.b, w_dot = -m.b_dot;
    const Eigen::Matrix4d Bh = k * I.B0 - I.B1, Sh = (k * k) * I.S0 - (2.0 * k) * I.S1 + I.S2;
    Eigen::Matrix4d mass, c_eq, k_eq;
    inertia_coefficients(m, mass, c_eq, k_eq);
    // P_L = dP/dL at fixed q (= Pdot at qdot = 0, V = 1): dphi/dL = -s / (l n).
    const double tl = p.s / p.l;  // d(thbar)/dlo = -dphi/dlo
    const double e1[2] = {p.c, p.s}, e2[2] = {-p.s, p.c};
    Eigen::Matrix<double, 4, 2> PL;
    PL(0, 0) = j / n;
    PL(0, 1) = 0.0;
    PL(1, 0) = 1.0 / n;
    PL(1, 1) = 0.0;
    for (int c = 0; c < 2; ++c) {
      PL(2, c) = ((p.tha + lo * tl) * e2[c] + lo * p.tha * tl * e1[c]) / n;
      PL(3, c) = ((p.thb + lo * tl) * e2[c] + lo * p.thb * tl * e1[c]) / n;
    }
    double gdd = 0.0, bdp = 0.0, sp = 0.0, bddp = 0.0, bdd = 0.0, sdp = 0.0, fl = 0.0, wgp = 0.0, wgl = 0.0;
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector4d P = p.P.col(c), Pd = p.Pd.col(c), Pdd = p.Pdd.col(c);
      const Eigen::Vector4d GPd = I.G * Pd, BP = Bh * P, SP = Sh * P;
      gdd += Pd.dot(GPd);
      bdp += Pd.dot(BP);
      sp += P.dot(SP);
      bddp += Pdd.dot(BP);
      bdd += Pd.dot(Bh * Pd);
      sdp += Pd.dot(SP);
      fl += PL.col(c).dot(mass * Pdd + c_eq * Pd + k_eq * P);
      wgp += gravity_[c] * I.W.dot(P);
      wgl += gravity_[c] * I.W.dot(PL.col(c));
    }
    SlidingElementEnergies out;
    out.kinetic = 0.5 * mu * (gdd + 2.0 * w * bdp + w * w * sp);
    out.gravity = -mu * wgp;
    const double drive_T = fl + cn * (bddp + bdd + w_dot * sp + 2.0 * w * sdp) - 0.5 * cn * (gdd - w * w * sp);
    const double dVg_dL = -cn * wgp - mu * wgl;
    // Strain energy: u_bar = l - lo (written as in lagrangian_parts), d(u_bar)/dlo = c - 1.
    const double ux = q[3] - q[0], uy = q[4] - q[1], dx = lo + ux, dy = uy;
    const double u_bar = ((2.0 * lo + ux) * ux + uy * uy) / (p.l + lo);
    const double ub_lo = dx > 0.0 ? -dy * dy / (p.l * (p.l + dx)) : p.c - 1.0;  // no cancellation
    const double t1 = p.tha, t2 = p.thb, EA = section_.EA(), EI = section_.EI();
    out.strain = CorotationalBeam2D::energy_of(u_bar, t1, t2, lo, EA, EI, measure_);
    const double Qb = 2.0 * t1 * t1 + 2.0 * t1 * t2 + 2.0 * t2 * t2;  // Ub = EI / lo Qb
    const double dUb_dlo = -EI * Qb / (lo * lo) + EI / lo * 6.0 * (t1 + t2) * tl;
    double dPi_dlo = 0.0;
    if (measure_ == StrainMeasure::Engineering) {
      dPi_dlo = EA * u_bar * ub_lo / lo - 0.5 * EA * u_bar * u_bar / (lo * lo) + dUb_dlo;
    } else {
      const double e = u_bar / lo;
      const double eps = CorotationalBeam2D::effective_strain(e, t1, t2);  // (2.1.111)
      const double eps_lo = (1.0 + e) * (ub_lo / lo - u_bar / (lo * lo)) + 6.0 * (t1 + t2) * tl / 60.0;
      dPi_dlo = 0.5 * EA * eps * eps + EA * lo * eps * eps_lo + dUb_dlo;
    }
    out.drive_force = drive_T + dPi_dlo / n + dVg_dL;
    return out;
  }

  /// [T, Pi, gravity potential] of the element as functions of (q, qdot, L, V): the mesh
  /// (s_k = k L/n, lo = L/n), its rates and the flow rate g are rebuilt from L and V.
  template <class S, class Q>
  std::array<S, 3> lagrangian_parts(const SlidingElementMotion& m, const Eigen::Matrix<Q, 6, 1>& q,
                                    const Eigen::Matrix<Q, 6, 1>& qd, const S& L, const S& V) const {
    using std::atan2;
    using std::sqrt;
    const double n = static_cast<double>(m.count);
    const double j = static_cast<double>(m.index - 1), k = static_cast<double>(m.count - m.index + 1);
    const S lo = L / n, lo_dot = V / n, s0 = j * lo, s0_dot = j * lo_dot;
    const S a = k * V / L, b = -V / L;
    Eigen::Matrix<S, 6, 1> qs, qds;
    for (int i = 0; i < 6; ++i) {
      qs[i] = S(q[i]);
      qds[i] = S(qd[i]);
    }
    // Primitives and their rates (as in primitives(), with lo and s0 as scalars here).
    const S dx = lo + qs[3] - qs[0], dy = qs[4] - qs[1];
    const S ddx = lo_dot + qds[3] - qds[0], ddy = qds[4] - qds[1];
    const S l2 = dx * dx + dy * dy, l = sqrt(l2);
    const S c = dx / l, s = dy / l;
    const S phi = detail::scalar_atan2(dy, dx);
    const S phid = (dx * ddy - dy * ddx) / l2;
    const S tha = detail::wrap_angle(S(qs[2] - phi)), thb = detail::wrap_angle(S(qs[5] - phi));
    const S thad = qds[2] - phid, thbd = qds[5] - phid;
    const S e2x = -s, e2y = c, e2dx = -phid * c, e2dy = -phid * s;
    S P[4][2] = {{s0 + qs[0], qs[1]}, {dx, dy}, {lo * tha * e2x, lo * tha * e2y}, {lo * thb * e2x, lo * thb * e2y}};
    S Pd[4][2] = {{s0_dot + qds[0], qds[1]},
                  {ddx, ddy},
                  {(lo_dot * tha + lo * thad) * e2x + lo * tha * e2dx, (lo_dot * tha + lo * thad) * e2y + lo * tha * e2dy},
                  {(lo_dot * thb + lo * thbd) * e2x + lo * thb * e2dx, (lo_dot * thb + lo * thbd) * e2y + lo * thb * e2dy}};
    // T = 1/2 mu int |sum N Pd + g sum N' P|^2 (exact by 4-point Gauss: degree 6).
    const double r1 = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
    const double r2 = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
    const double w1 = (18.0 + std::sqrt(30.0)) / 36.0, w2 = (18.0 - std::sqrt(30.0)) / 36.0;
    const double xs[4] = {-r2, -r1, r1, r2}, ws[4] = {w2, w1, w1, w2};
    S T2 = S(0.0);
    for (int p = 0; p < 4; ++p) {
      const double x = 0.5 * (1.0 + xs[p]), w = 0.5 * ws[p];
      Eigen::Vector4d N, dN;
      detail::SlidingCorotationalIntegrals::shape(x, N, dN);
      const S g = a + b * x;
      for (int cc = 0; cc < 2; ++cc) {
        S v = S(0.0);
        for (int kk = 0; kk < 4; ++kk) v += N[kk] * Pd[kk][cc] + g * (dN[kk] * P[kk][cc]);
        T2 += w * v * v;
      }
    }
    const double rhoA = section_.rho * section_.A;
    const S T = 0.5 * rhoA * lo * T2;
    // Strain energy at length lo; Belytschko-Hsieh extension (2.1.44).
    const S ux = qs[3] - qs[0], uy = qs[4] - qs[1];
    const S u_bar = ((2.0 * lo + ux) * ux + uy * uy) / (l + lo);
    const S Pi = CorotationalBeam2D::energy_of(u_bar, tha, thb, lo, section_.EA(), section_.EI(), measure_);
    const auto& I = detail::SlidingCorotationalIntegrals::get();
    S Vg = S(0.0);
    for (int kk = 0; kk < 4; ++kk) Vg -= I.W[kk] * (gravity_[0] * P[kk][0] + gravity_[1] * P[kk][1]);
    Vg = Vg * (rhoA * lo);
    return {T, Pi, Vg};
  }

 private:
  template <class S>
  struct Primitives {
    Eigen::Matrix<S, 4, 2> P, Pd, Pdd;
    S c, s, l, tha, thb;  ///< chord direction, chord length, local rotations
  };

  /// P, dP/dt and (when qdd) d2P/dt2 from the element state and the motion.
  template <class S>
  void primitives(const SlidingElementMotion& m, const Eigen::Matrix<S, 6, 1>& q, const Eigen::Matrix<S, 6, 1>& qd,
                  const Eigen::Matrix<S, 6, 1>* qdd, Primitives<S>& p) const {
    using std::atan2;
    using std::sqrt;
    const S dx = m.lo + q[3] - q[0], dy = q[4] - q[1];
    const S ddx = m.lo_dot + qd[3] - qd[0], ddy = qd[4] - qd[1];
    const S l2 = dx * dx + dy * dy;
    p.l = sqrt(l2);
    p.c = dx / p.l;
    p.s = dy / p.l;
    const S phi = detail::scalar_atan2(dy, dx);
    const S cr = dx * ddy - dy * ddx;  // d x d_dot
    const S phid = cr / l2;
    p.tha = detail::wrap_angle(S(q[2] - phi));  // (2.1.53)
    p.thb = detail::wrap_angle(S(q[5] - phi));
    const S thad = qd[2] - phid, thbd = qd[5] - phid;
    const S e1x = p.c, e1y = p.s, e2x = -p.s, e2y = p.c;
    const S e2dx = -phid * e1x, e2dy = -phid * e1y;  // d e2/dt = -phi_dot e1
    const double lo = m.lo, lod = m.lo_dot, lodd = m.lo_ddot;
    // Element-wise (not comma-initialized: no temporaries for dual scalars).
    p.P(0, 0) = m.s_start + q[0];
    p.P(0, 1) = q[1];
    p.P(1, 0) = dx;
    p.P(1, 1) = dy;
    p.P(2, 0) = lo * p.tha * e2x;
    p.P(2, 1) = lo * p.tha * e2y;
    p.P(3, 0) = lo * p.thb * e2x;
    p.P(3, 1) = lo * p.thb * e2y;
    const S fa = lod * p.tha + lo * thad, fb = lod * p.thb + lo * thbd;
    p.Pd(0, 0) = m.s_start_dot + qd[0];
    p.Pd(0, 1) = qd[1];
    p.Pd(1, 0) = ddx;
    p.Pd(1, 1) = ddy;
    p.Pd(2, 0) = fa * e2x + lo * p.tha * e2dx;
    p.Pd(2, 1) = fa * e2y + lo * p.tha * e2dy;
    p.Pd(3, 0) = fb * e2x + lo * p.thb * e2dx;
    p.Pd(3, 1) = fb * e2y + lo * p.thb * e2dy;
    if (!qdd) {
      p.Pdd.setZero();
      return;
    }
    const Eigen::Matrix<S, 6, 1>& a = *qdd;
    const S dddx = m.lo_ddot + a[3] - a[0], dddy = a[4] - a[1];
    const S phidd = (dx * dddy - dy * dddx) / l2 - 2.0 * (dx * ddx + dy * ddy) * cr / (l2 * l2);
    const S thadd = a[2] - phidd, thbdd = a[5] - phidd;
    // d2 e2/dt2 = -phi_ddot e1 - phi_dot^2 e2
    const S e2ddx = -phidd * e1x - phid * phid * e2x, e2ddy = -phidd * e1y - phid * phid * e2y;
    const S ga = lodd * p.tha + 2.0 * lod * thad + lo * thadd, gb = lodd * p.thb + 2.0 * lod * thbd + lo * thbdd;
    p.Pdd(0, 0) = m.s_start_ddot + a[0];
    p.Pdd(0, 1) = a[1];
    p.Pdd(1, 0) = dddx;
    p.Pdd(1, 1) = dddy;
    p.Pdd(2, 0) = ga * e2x + 2.0 * fa * e2dx + lo * p.tha * e2ddx;
    p.Pdd(2, 1) = ga * e2y + 2.0 * fa * e2dy + lo * p.tha * e2ddy;
    p.Pdd(3, 0) = gb * e2x + 2.0 * fb * e2dx + lo * p.thb * e2ddx;
    p.Pdd(3, 1) = gb * e2y + 2.0 * fb * e2dy + lo * p.thb * e2ddy;
  }

  /// f_q = A^T f_P with A = dP/dq (2.1.86: d phi = e2 . d(d) / l; d thbar = d th - d phi).
  template <class S>
  static void project(const Primitives<S>& p, double lo, const Eigen::Matrix<S, 4, 2>& fP, Eigen::Matrix<S, 6, 1>& f) {
    const S zx = -p.s / p.l, zy = p.c / p.l;  // d phi / d(d)
    f.setZero();
    f[0] = fP(0, 0) - fP(1, 0);
    f[1] = fP(0, 1) - fP(1, 1);
    f[3] = fP(1, 0);
    f[4] = fP(1, 1);
    // P3 = lo tha e2: dP3 = lo (e2 dtha - tha e1 dphi), dtha = dth_a - dphi.
    const S g3 = lo * (-p.s * fP(2, 0) + p.c * fP(2, 1)), h3 = lo * p.tha * (p.c * fP(2, 0) + p.s * fP(2, 1));
    const S g4 = lo * (-p.s * fP(3, 0) + p.c * fP(3, 1)), h4 = lo * p.thb * (p.c * fP(3, 0) + p.s * fP(3, 1));
    f[2] += g3;
    f[5] += g4;
    const S w = g3 + h3 + g4 + h4;  // coefficient of d phi
    f[0] += w * zx;
    f[1] += w * zy;
    f[3] -= w * zx;
    f[4] -= w * zy;
  }

  /// Primitive-space inertia operators f_P = mass Pddot + c_eq Pdot + k_eq P (header comment).
  void inertia_coefficients(const SlidingElementMotion& m, Eigen::Matrix4d& mass, Eigen::Matrix4d& c_eq,
                            Eigen::Matrix4d& k_eq) const {
    const auto& I = detail::SlidingCorotationalIntegrals::get();
    const double rhoA = section_.rho * section_.A;
    const double mu = rhoA * m.lo, mu_dot = rhoA * m.lo_dot;
    const Eigen::Matrix4d Bm = m.a * I.B0 + m.b * I.B1;
    const Eigen::Matrix4d Bd = m.a_dot * I.B0 + m.b_dot * I.B1;
    const Eigen::Matrix4d Sm = m.a * m.a * I.S0 + 2.0 * m.a * m.b * I.S1 + m.b * m.b * I.S2;
    mass = mu * I.G;                                  // (5.2.26)
    c_eq = mu_dot * I.G + mu * (Bm - Bm.transpose());  // (5.2.37)
    k_eq = -mu * Sm + mu_dot * Bm + mu * Bd;           // (5.2.38)
  }

  /// R += inertia (+ gravity) force, K += its q-derivative, C = its qdot-derivative, M = A^T m A.
  /// Forward-mode dual numbers in 8 reduced directions z = (d_x, d_y, d_dot_x, d_dot_y, th_a,
  /// th_b, th_dot_a, th_dot_b) (d = chord): apart from P_0 = (s_start + u1_a, u2_a) and its
  /// rate, the primitives depend on node a's displacement and velocity only through d and
  /// d_dot, so d/du_a = -d/d(d) there. Seeding u_b (d_dot: u_b dot) with unit derivatives and
  /// holding u_a constant gives the z-gradients; f = A^T f_P (project) is then differentiated
  /// through both the frame and f_P in one pass, and the direct P_0 terms (f_P linear in P_0,
  /// P_0 dot with the coefficients k_eq(:,0), c_eq(:,0)) are added as A^T times constants.
  /// The value part repeats inertia_force<double>'s operations, so R is unchanged.
  SLIDEBEAM_FLATTEN void inertia_jacobians(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd, bool gravity,
                         Vec6& R, Mat6* K, Mat6* C, Mat6* M) const {
    using D8 = Dual<8>;
    Eigen::Matrix<D8, 6, 1> qa, qda, qdda;
    for (int i = 0; i < 6; ++i) {
      qa[i] = D8(q[i]);
      qda[i] = D8(qd[i]);
      qdda[i] = D8(qdd[i]);
    }
    qa[3].d[0] = qa[4].d[1] = 1.0;    // d = lo + u_b - u_a
    qda[3].d[2] = qda[4].d[3] = 1.0;  // d_dot
    qa[2].d[4] = qa[5].d[5] = 1.0;
    qda[2].d[6] = qda[5].d[7] = 1.0;
    Primitives<D8> p;
    primitives<D8>(m, qa, qda, &qdda, p);
    Eigen::Matrix4d mass, c_eq, k_eq;
    inertia_coefficients(m, mass, c_eq, k_eq);
    Eigen::Matrix<D8, 4, 2> fP;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 2; ++c) {
        double acc = 0.0;  // inertia_force's order of operations
        for (int l = 0; l < 4; ++l)
          acc += mass(k, l) * p.Pdd(l, c).v + c_eq(k, l) * p.Pd(l, c).v + k_eq(k, l) * p.P(l, c).v;
        Eigen::Matrix<double, 8, 1> g = k_eq(k, 1) * p.P(1, c).d + c_eq(k, 1) * p.Pd(1, c).d;  // P_0: no z-gradient
        for (int l = 2; l < 4; ++l)
          g.noalias() += mass(k, l) * p.Pdd(l, c).d + c_eq(k, l) * p.Pd(l, c).d + k_eq(k, l) * p.P(l, c).d;
        fP(k, c) = D8(acc, g);
      }
    Eigen::Matrix<D8, 6, 1> f;
    project(p, m.lo, fP, f);
    Vec6 fv;
    for (int i = 0; i < 6; ++i) fv[i] = f[i].v;
    Primitives<double> pv;  // the frame as doubles
    pv.c = p.c.v;
    pv.s = p.s.v;
    pv.l = p.l.v;
    pv.tha = p.tha.v;
    pv.thb = p.thb.v;
    // z-gradients to columns (q, qdot): d/du_b = d/d(d), d/du_a = -d/d(d) + direct P_0 terms.
    Eigen::Matrix<double, 6, 12> J;
    for (int i = 0; i < 6; ++i) {
      const auto& d = f[i].d;
      J(i, 0) = -d[0], J(i, 1) = -d[1], J(i, 2) = d[4], J(i, 3) = d[0], J(i, 4) = d[1], J(i, 5) = d[5];
      J(i, 6) = -d[2], J(i, 7) = -d[3], J(i, 8) = d[6], J(i, 9) = d[2], J(i, 10) = d[3], J(i, 11) = d[7];
    }
    for (int c = 0; c < 2; ++c) {
      Eigen::Matrix<double, 4, 2> e = Eigen::Matrix<double, 4, 2>::Zero();
      Vec6 col;
      e.col(c) = k_eq.col(0);
      project(pv, m.lo, e, col);
      J.col(c) += col;
      e.col(c) = c_eq.col(0);
      project(pv, m.lo, e, col);
      J.col(6 + c) += col;
    }
    if (gravity) {
      // Gravity: f_P is constant, so its Jacobian is d(A^T) f_P only (q directions).
      const auto& I = detail::SlidingCorotationalIntegrals::get();
      const double mu = section_.rho * section_.A * m.lo;
      Eigen::Matrix<D8, 4, 2> fPg;
      for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 2; ++c) fPg(k, c) = D8(-mu * I.W[k] * gravity_[c]);
      Eigen::Matrix<D8, 6, 1> fg;
      project(p, m.lo, fPg, fg);
      for (int i = 0; i < 6; ++i) {
        fv[i] += fg[i].v;
        const auto& d = fg[i].d;
        J(i, 0) -= d[0], J(i, 1) -= d[1], J(i, 2) += d[4], J(i, 3) += d[0], J(i, 4) += d[1], J(i, 5) += d[5];
      }
    }
    R += fv;
    if (K) *K += J.leftCols<6>();
    if (C) *C = J.rightCols<6>();
    if (M) *M = mass_of(pv, m.lo);
  }

  /// A^T (mu G (x) I2) A with A = dP/dq (5.2.26), by small fixed-size loops (no GEMM).
  Mat6 mass_of(const Primitives<double>& p, double lo) const {
    const auto& I = detail::SlidingCorotationalIntegrals::get();
    const Eigen::Matrix<double, 8, 6> A = jacobian(p, lo);
    const double mu = section_.rho * section_.A * lo;
    Eigen::Matrix<double, 8, 6> GA;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 2; ++c) {
        Eigen::Matrix<double, 1, 6> r = (mu * I.G(k, 0)) * A.row(c);
        for (int l = 1; l < 4; ++l) r += (mu * I.G(k, l)) * A.row(2 * l + c);
        GA.row(2 * k + c) = r;
      }
    return A.transpose().lazyProduct(GA);
  }

  static Eigen::Matrix<double, 8, 6> jacobian(const Primitives<double>& p, double lo) {
    Eigen::Matrix<double, 8, 6> A = Eigen::Matrix<double, 8, 6>::Zero();
    A(0, 0) = A(1, 1) = 1.0;
    A(2, 0) = A(3, 1) = -1.0;
    A(2, 3) = A(3, 4) = 1.0;
    Eigen::Matrix<double, 1, 6> dphi = Eigen::Matrix<double, 1, 6>::Zero();
    const double zx = -p.s / p.l, zy = p.c / p.l;
    dphi << -zx, -zy, 0.0, zx, zy, 0.0;
    const double e1[2] = {p.c, p.s}, e2[2] = {-p.s, p.c};
    for (int c = 0; c < 2; ++c) {
      Eigen::Matrix<double, 1, 6> dtha = -dphi, dthb = -dphi;
      dtha(2) += 1.0;
      dthb(5) += 1.0;
      A.row(4 + c) = lo * (e2[c] * dtha - p.tha * e1[c] * dphi);
      A.row(6 + c) = lo * (e2[c] * dthb - p.thb * e1[c] * dphi);
    }
    return A;
  }

  BeamSection2D section_;
  StrainMeasure measure_;
  Eigen::Vector2d gravity_;
};

}  // namespace slidebeam
