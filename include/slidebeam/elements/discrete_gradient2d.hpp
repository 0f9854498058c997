#pragma once
// Element-level discrete gradients of the planar strain energies for the energy-conserving
// integrator; equations (D..) are those of docs/derivations/energy-conserving.md.
//
// For a step q0 -> q1 of one element, f_bar(q0, q1) is a force with
//     (q1 - q0) . f_bar = U(q1) - U(q0)      exactly (to round-off), for ANY step size,
//     f_bar(q0, q1) -> f(q) = dU/dq          as q1, q0 -> q (second order in |q1 - q0|).
//
// Co-rotational beam (dissertation 2.1.2-2.1.3): U is a quadratic form of the local
// deformations, in y = (u_bar, theta1, theta2) for CESM (2.1.49), (2.1.75) and in
// (eps_eff, theta1, theta2) for CGSM (2.1.111), with eps_eff a polynomial in y. So it is
// enough to have EXACT secant derivatives of the three maps q -> y (D5)-(D7):
//   u_bar: lc1 - lc0 = (w_m / lc_bar) . (w1 - w0),  lc_bar = (lc0 + lc1)/2      (D5)
//   phi:   phi1 - phi0 = psi (J w_m) . (w1 - w0),   psi = atan2(c, d) / c,       (D6)
//          c = w0 x w1, d = w0 . w1 (w = x21 + u21 the chord (2.1.42), J = +90 deg)
//   theta_i = rotation_i + phi_o - phi                                          (D7)
// i.e. y1 - y0 = B_bar (q1 - q0) with B_bar the secant counterpart of G^T of (2.1.71),
// and a discrete local stress g_bar with U1 - U0 = g_bar . (y1 - y0) (D9), (D10):
//   CESM: g_bar = D (y0 + y1)/2 (the average of P, M1, M2 of (2.1.75));
//   CGSM: g_bar = [P_bar (1 + e_bar), P_bar lo h_bar + m_bar],  P_bar = EA (eps0 + eps1)/2,
//         e_bar, h_bar = [4 -1; -1 4] theta_bar / 30, m_bar the averages (2.1.112)-(2.1.114).
// Then f_bar = B_bar^T g_bar has the structure of f = G f~ (2.1.73), (2.1.76) with the
// chord direction e1 replaced by w_m / lc_bar and z / lc by psi J w_m.
//
// Properties: translation invariance (node forces equal and opposite: linear momentum is
// conserved exactly by the midpoint rule), rigid-body steps give f_bar = B_bar^T g with
// y1 = y0, no cancellation-prone divisions (psi is evaluated by a series near c = 0), no
// 2 pi branch: theta_i(q1) is continued from theta_i(q0) along the step (D8).
// Angular momentum is conserved only to O(dphi^2) per step (the derivation, section 4).
//
// Optional dissipation kappa >= 0 (energy-decaying variant, (D20)): g_bar += kappa D_m
// (y1 - y0) with D_m the material local stiffness (2.1.75), which adds the work
// kappa (y1 - y0)^T D_m (y1 - y0) >= 0 to (q1 - q0) . f_bar. Stiffness-proportional
// Rayleigh damping beta B^T D_m B v discretised with v_bar = (q1 - q0)/h is the same term
// with kappa = beta / h.
//
// Kernel rules of the code base: double only (the tangent is written by hand and checked
// against central differences in the tests), fixed-size Eigen types, no allocation.
#include <Eigen/Core>
#include <cmath>

#include <type_traits>
#include <utility>

#include "slidebeam/elements/corotational_beam2d.hpp"
#include "slidebeam/elements/point_mass.hpp"
#include "slidebeam/elements/truss2d.hpp"
#include "slidebeam/fem/discrete_step.hpp"

namespace slidebeam {

/// psi = atan2(c, d) / c and its partial derivatives, smooth through c = 0 for d > 0
/// ((D6)): psi = A(x)/d with A(x) = atan(x)/x, x = c/d.
struct AtanRatio {
  double psi, psi_c, psi_d;
};
inline AtanRatio atan_ratio(double c, double d) noexcept {
  AtanRatio r;
  if (d > 0.0 && std::abs(c) < 1e-2 * d) {
    // Taylor series of atan(x)/x to x^10: truncation < x^12 / 13 < 1e-25 for |x| < 1e-2.
    const double x = c / d, x2 = x * x, id = 1.0 / d;
    const double A = 1.0 + x2 * (-1.0 / 3 + x2 * (1.0 / 5 + x2 * (-1.0 / 7 + x2 * (1.0 / 9 + x2 * (-1.0 / 11)))));
    const double Ap = x * (-2.0 / 3 + x2 * (4.0 / 5 + x2 * (-6.0 / 7 + x2 * (8.0 / 9 + x2 * (-10.0 / 11)))));
    r.psi = A * id;
    r.psi_c = Ap * id * id;
    r.psi_d = -(A + x * Ap) * id * id;
    return r;
  }
  const double r2 = c * c + d * d;
  r.psi = std::atan2(c, d) / c;
  r.psi_c = (d / r2 - r.psi) / c;
  r.psi_d = -1.0 / r2;
  return r;
}

/// Result of one element step evaluation (energies for the per-step audit).
struct DiscreteStepEnergy {
  double U0 = 0.0, U1 = 0.0;  ///< strain energies at q0 and at q1 (continued local rotations)
  double dissipated = 0.0;    ///< kappa (y1 - y0)^T D_m (y1 - y0)
};

/// Discrete-gradient internal force of a co-rotational beam for the step q0 -> q1
/// ((D5)-(D12)), with the dissipative local stress kappa D_m (y1 - y0)
/// (kappa = 0: energy-conserving). When K is non-null it receives cK d f_bar / d q1
/// (exact, unsymmetric; (D13)-(D15)).
inline void corotational_discrete_force(const CorotationalBeam2D& el, const Eigen::Matrix<double, 6, 1>& q0,
                                        const Eigen::Matrix<double, 6, 1>& q1, double kappa,
                                        Eigen::Matrix<double, 6, 1>& f, Eigen::Matrix<double, 6, 6>* K,
                                        double cK = 1.0, DiscreteStepEnergy* energy = nullptr) {
  using V2 = Eigen::Vector2d;
  using M2 = Eigen::Matrix2d;
  const BeamSection2D& sec = el.section();
  const double EA = sec.EA(), EI = sec.EI(), lo = el.initial_length();
  const V2& x21 = el.initial_chord();
  const CorotationalLocalState<double> s0 = el.local_state(q0), s1 = el.local_state(q1);
  const V2 w0(x21.x() + q0[3] - q0[0], x21.y() + q0[4] - q0[1]);
  const V2 w1(x21.x() + q1[3] - q1[0], x21.y() + q1[4] - q1[1]);
  const V2 wm = 0.5 * (w0 + w1);
  const double l0 = s0.lc, l1 = s1.lc, lb = 0.5 * (l0 + l1), ilb = 1.0 / lb;
  // Chord rotation of the step, exact in (-pi, pi) (D6).
  const double c = w0.x() * w1.y() - w0.y() * w1.x(), d = w0.dot(w1);
  const AtanRatio ar = atan_ratio(c, d);
  const double dphi = std::atan2(c, d);
  const V2 Jwm(-wm.y(), wm.x());
  const V2 rb = wm * ilb;     // secant d(lc)/d(w) (D5)
  const V2 Gp = ar.psi * Jwm;  // secant d(phi)/d(w) (D6)
  // Local deformations at both ends; theta continued along the step (D8).
  const double ub0 = s0.u_bar, ub1 = s1.u_bar;
  const double a0 = s0.theta1, b0 = s0.theta2;
  const double a1 = a0 + (q1[2] - q0[2]) - dphi, b1 = b0 + (q1[5] - q0[5]) - dphi;
  // Discrete local stress g_bar (D9)-(D10) and Dg = d g_bar / d y1 (D13).
  const double EI_lo = EI / lo, EA_lo = EA / lo;
  const double tb1 = 0.5 * (a0 + a1), tb2 = 0.5 * (b0 + b1);
  const double mb1 = EI_lo * (4.0 * tb1 + 2.0 * tb2), mb2 = EI_lo * (2.0 * tb1 + 4.0 * tb2);  // (2.1.75)
  Eigen::Vector3d g;
  Eigen::Matrix3d Dg = Eigen::Matrix3d::Zero();
  if (el.strain_measure() == StrainMeasure::Engineering) {
    g << EA_lo * 0.5 * (ub0 + ub1), mb1, mb2;
    Dg(0, 0) = 0.5 * EA_lo;
  } else {
    auto eps_of = [&](double ub, double t1, double t2) { return CorotationalBeam2D::effective_strain(ub / lo, t1, t2); };  // (2.1.111)
    const double e1 = ub1 / lo, eb = 0.5 * (ub0 + ub1) / lo;
    const double Pb = EA * 0.5 * (eps_of(ub0, a0, b0) + eps_of(ub1, a1, b1));  // average of P, not P(average)
    const double hb1 = (4.0 * tb1 - tb2) / 30.0, hb2 = (4.0 * tb2 - tb1) / 30.0;
    g << Pb * (1.0 + eb), Pb * lo * hb1 + mb1, Pb * lo * hb2 + mb2;
    // d Pb / d y1 = EA/2 d eps / d y1 (2.1.112)
    const Eigen::RowVector3d dP(0.5 * EA * (1.0 + e1) / lo, 0.5 * EA * (4.0 * a1 - b1) / 30.0,
                                0.5 * EA * (4.0 * b1 - a1) / 30.0);
    Dg.row(0) = (1.0 + eb) * dP;
    Dg(0, 0) += 0.5 * Pb / lo;
    Dg.row(1) = (lo * hb1) * dP;
    Dg.row(2) = (lo * hb2) * dP;
    Dg(1, 1) += 0.5 * Pb * lo * (4.0 / 30.0);
    Dg(1, 2) -= 0.5 * Pb * lo * (1.0 / 30.0);
    Dg(2, 1) -= 0.5 * Pb * lo * (1.0 / 30.0);
    Dg(2, 2) += 0.5 * Pb * lo * (4.0 / 30.0);
  }
  Dg(1, 1) += 2.0 * EI_lo;
  Dg(1, 2) += EI_lo;
  Dg(2, 1) += EI_lo;
  Dg(2, 2) += 2.0 * EI_lo;
  if (kappa > 0.0 || energy) {
    const double du = ub1 - ub0, d1 = a1 - a0, d2 = b1 - b0;
    if (kappa > 0.0) {  // (D20): g += kappa D_m dy, D_m of (2.1.75)
      g[0] += kappa * EA_lo * du;
      g[1] += kappa * EI_lo * (4.0 * d1 + 2.0 * d2);
      g[2] += kappa * EI_lo * (2.0 * d1 + 4.0 * d2);
      Dg(0, 0) += kappa * EA_lo;
      Dg(1, 1) += 4.0 * kappa * EI_lo;
      Dg(1, 2) += 2.0 * kappa * EI_lo;
      Dg(2, 1) += 2.0 * kappa * EI_lo;
      Dg(2, 2) += 4.0 * kappa * EI_lo;
    }
    if (energy) {
      energy->U0 = CorotationalBeam2D::energy_of(ub0, a0, b0, lo, EA, EI, el.strain_measure());
      energy->U1 = CorotationalBeam2D::energy_of(ub1, a1, b1, lo, EA, EI, el.strain_measure());
      energy->dissipated = kappa * (EA_lo * du * du + EI_lo * (4.0 * d1 * d1 + 4.0 * d1 * d2 + 4.0 * d2 * d2));
    }
  }
  // f_bar = B_bar^T g_bar (D11): node-2 translation force F, node 1 gets -F.
  const double gm = g[1] + g[2];
  const V2 F = g[0] * rb - gm * Gp;
  f << -F.x(), -F.y(), g[1], F.x(), F.y(), g[2];
  if (!K) return;
  // (D14): K = B_bar^T Dg B1 + geometric part on the chord, with B1 the exact
  // d y / d q at q1 (2.1.71) and d(rb)/d(w1), d(Gp)/d(w1) of (D15).
  Eigen::Matrix<double, 3, 6> Bb, B1;
  Bb << -rb.x(), -rb.y(), 0.0, rb.x(), rb.y(), 0.0,  //
      Gp.x(), Gp.y(), 1.0, -Gp.x(), -Gp.y(), 0.0,    //
      Gp.x(), Gp.y(), 0.0, -Gp.x(), -Gp.y(), 1.0;
  const double il1 = 1.0 / l1;
  const double cx = s1.c, sy = s1.s, gx = -sy * il1, gy = cx * il1;  // e1 and J w1 / l1^2 at q1
  B1 << -cx, -sy, 0.0, cx, sy, 0.0,  //
      gx, gy, 1.0, -gx, -gy, 0.0,    //
      gx, gy, 0.0, -gx, -gy, 1.0;
  K->noalias() = Bb.transpose() * (Dg * B1);
  M2 Jm;
  Jm << 0.0, -1.0, 1.0, 0.0;
  const V2 Jw0(-w0.y(), w0.x());
  const M2 drb = (0.5 * ilb) * (M2::Identity() - (ilb * il1) * (wm * w1.transpose()));
  const M2 dGp = (0.5 * ar.psi) * Jm + Jwm * (ar.psi_c * Jw0 + ar.psi_d * w0).transpose();
  const M2 Kw = g[0] * drb - gm * dGp;
  K->block<2, 2>(3, 3) += Kw;
  K->block<2, 2>(3, 0) -= Kw;
  K->block<2, 2>(0, 3) -= Kw;
  K->block<2, 2>(0, 0) += Kw;
  if (cK != 1.0) *K *= cK;
}

/// Discrete-gradient force of the large-displacement truss (truss2d.hpp): Green-Lagrange
/// eps = (l^2 - L^2)/(2 L^2) is quadratic in the chord w, so eps1 - eps0 = w_m . dw / L^2
/// exactly and f_bar = +-(EA / L) sigma w_m with sigma = (eps0 + eps1)/2 + kappa (eps1 - eps0)
/// (D16). The force is along w_m: linear AND angular momentum are conserved exactly.
/// K (optional) = cK d f_bar / d q1 (unsymmetric).
inline void truss2d_discrete_force(const Eigen::Vector2d& x21, double EA, const Eigen::Matrix<double, 4, 1>& q0,
                                   const Eigen::Matrix<double, 4, 1>& q1, double kappa,
                                   Eigen::Matrix<double, 4, 1>& f, Eigen::Matrix<double, 4, 4>* K, double cK = 1.0,
                                   DiscreteStepEnergy* energy = nullptr) {
  const double L2 = x21.squaredNorm(), L = std::sqrt(L2);
  const Eigen::Vector2d w0(x21.x() + q0[2] - q0[0], x21.y() + q0[3] - q0[1]);
  const Eigen::Vector2d w1(x21.x() + q1[2] - q1[0], x21.y() + q1[3] - q1[1]);
  const Eigen::Vector2d wm = 0.5 * (w0 + w1);
  const double e0 = (w0.squaredNorm() - L2) / (2.0 * L2), e1 = (w1.squaredNorm() - L2) / (2.0 * L2);
  const double sigma = 0.5 * (e0 + e1) + kappa * (e1 - e0);
  const Eigen::Vector2d F = (EA / L * sigma) * wm;
  f << -F, F;
  if (energy) {
    energy->U0 = 0.5 * EA * L * e0 * e0;
    energy->U1 = 0.5 * EA * L * e1 * e1;
    energy->dissipated = kappa * EA * L * (e1 - e0) * (e1 - e0);
  }
  if (!K) return;
  const Eigen::Matrix2d k =
      (cK * EA / L) * ((0.5 + kappa) / L2 * (wm * w1.transpose()) + 0.5 * sigma * Eigen::Matrix2d::Identity());
  *K << k, -k, -k, k;
}


// ---- the element hook of the discrete step (fem/discrete_step.hpp) ------------------------
// evaluate_step(element, in, out): out.residual = M (v1 - v0)/h + f_bar(q0, q1) + C v_bar and
// out.J = dR/dq1 for one element, with the energy audit when asked (D2), (D18), (D19).

/// Co-rotational beam with the lumped mass (the configuration-dependent masses need the
/// discrete gradient of 1/2 v0^T M(q) v1: docs/derivations/energy-conserving.md section 3),
/// Rayleigh alpha on the mass and beta on the material stiffness (beta K_m v_bar = (beta/h)
/// D_m dy, (D19)).
inline void evaluate_step(const CorotationalBeam2D& el, const ElementStepInput<6>& in, ElementStepOutput<6>& out) {
  const double h = in.h, xi = in.xi;
  const double kb = el.rayleigh_beta() / h;
  DiscreteStepEnergy en;
  corotational_discrete_force(el, in.q0, in.q1, xi + kb, out.residual, in.jacobian ? &out.J : nullptr, in.c.K,
                              in.balance ? &en : nullptr);
  const double m = el.lumped_mass(), Jr = el.lumped_rotary_inertia(), alpha = el.rayleigh_alpha();
  const double diag[6] = {m, m, Jr, m, m, Jr};
  for (int i = 0; i < 6; ++i) {
    const double dv = in.v1[i] - in.v0[i], vb = (in.q1[i] - in.q0[i]) / h;
    out.residual[i] += diag[i] * (dv / h + alpha * vb);
    if (in.jacobian) out.J(i, i) += diag[i] * (in.c.M + alpha * in.c.C);
    if (in.balance) {
      out.T0 += 0.5 * diag[i] * in.v0[i] * in.v0[i];
      out.T1 += 0.5 * diag[i] * in.v1[i] * in.v1[i];
      out.damping_work += h * alpha * diag[i] * vb * vb;
      out.numerical_dissipation += xi * diag[i] * dv * dv;
    }
  }
  if (in.balance) {
    out.U0 = en.U0;
    out.U1 = en.U1;
    const double k = xi + kb;
    if (k > 0.0) {
      out.damping_work += en.dissipated * (kb / k);
      out.numerical_dissipation += en.dissipated * (xi / k);
    }
  }
}

/// Truss with its constant (lumped or consistent) mass (D16).
inline void evaluate_step(const Truss2D& el, const ElementStepInput<4>& in, ElementStepOutput<4>& out) {
  DiscreteStepEnergy en;
  truss2d_discrete_force(el.initial_chord(), el.axial_stiffness(), in.q0, in.q1, in.xi, out.residual, in.jacobian ? &out.J : nullptr,
                         in.c.K, in.balance ? &en : nullptr);
  const Eigen::Matrix4d M = el.mass_matrix();
  const Eigen::Vector4d dv = in.v1 - in.v0;
  out.residual.noalias() += M * dv / in.h;
  if (in.jacobian) out.J += in.c.M * M;
  if (in.balance) {
    out.T0 = 0.5 * in.v0.dot(M * in.v0);
    out.T1 = 0.5 * in.v1.dot(M * in.v1);
    out.U0 = en.U0;
    out.U1 = en.U1;
    out.numerical_dissipation = en.dissipated + in.xi * dv.dot(M * dv);
  }
}

/// Point mass and rotary inertia: M (v1 - v0)/h.
inline void evaluate_step(const PointMass2D& el, const ElementStepInput<3>& in, ElementStepOutput<3>& out) {
  const double diag[3] = {el.mass(), el.mass(), el.rotary_inertia()};
  if (in.jacobian) out.J.setZero();
  for (int i = 0; i < 3; ++i) {
    const double dv = in.v1[i] - in.v0[i];
    out.residual[i] = diag[i] * dv / in.h;
    if (in.jacobian) out.J(i, i) = in.c.M * diag[i];
    if (in.balance) {
      out.T0 += 0.5 * diag[i] * in.v0[i] * in.v0[i];
      out.T1 += 0.5 * diag[i] * in.v1[i] * in.v1[i];
      out.numerical_dissipation += in.xi * diag[i] * dv * dv;
    }
  }
}

/// Ground spring and damper: f_bar = k [(u0 + u1)/2 + xi du] + c v_bar.
inline void evaluate_step(const GroundSpring& el, const ElementStepInput<1>& in, ElementStepOutput<1>& out) {
  const double k = el.stiffness(), cd = el.damping(), a0 = in.q0[0], a1 = in.q1[0], du = a1 - a0, vb = du / in.h;
  out.residual[0] = k * (0.5 * (a0 + a1) + in.xi * du) + cd * vb;
  if (in.jacobian) out.J(0, 0) = in.c.K * k * (0.5 + in.xi) + in.c.C * cd;
  if (in.balance) {
    out.U0 = 0.5 * k * a0 * a0;
    out.U1 = 0.5 * k * a1 * a1;
    out.damping_work = in.h * cd * vb * vb;
    out.numerical_dissipation = in.xi * k * du * du;
  }
}

/// True for the element kinds that have the discrete-step hook above.
template <class E, class = void>
struct has_discrete_step : std::false_type {};
template <class E>
struct has_discrete_step<E, std::void_t<decltype(evaluate_step(std::declval<const E&>(), std::declval<const ElementStepInput<E::num_dofs>&>(),
                                                               std::declval<ElementStepOutput<E::num_dofs>&>()))>> : std::true_type {};

}  // namespace slidebeam
