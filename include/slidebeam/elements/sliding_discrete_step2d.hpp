#pragma once
// One element's slice of the energy-consistent step of a sliding beam
// (docs/derivations/energy-conserving.md section 8, (D24)-(D31)), for any sliding element
// with the templated Lagrangian `lagrangian_parts<S, Q>(m, q, qd, L, V) -> [T, Pi, Vg]`
// (SlidingCorotationalBeam2D).
//
// Extended coordinates z = (q, L) (7: the six element DOFs and the free length), rates
// zd = (qd, V). T is a homogeneous quadratic in zd, T = 1/2 zd^T Mh(z) zd, so with
//     p = dT/dzd,   f(z) = 1/2 zd0^T Mh(z) zd1 = [T(z, zd0 + zd1) - T(z, zd0 - zd1)]/4    (D25)
// the step residual of the element (without damping and loads) is
//     r = (p1 - p0)/h - dbar f(z0, z1) + dbar U(z0, z1),   U = Pi + Vg                   (D26)
// with the Gonzalez discrete gradient in the metric W = diag(1/lo^2 on lengths, 1 on angles)
//     dbar g = grad g(z_m) + [(g1 - g0 - grad g(z_m).dz) / (dz^T W dz)] W dz             (D27)
// (grad g(z_m) alone when dz^T W dz < kMidpointBelow: the correction is then below round-off).
// Identity (exact algebra, (D28)): dz . r = (T1 - T0) + (U1 - U0) + delta (pL1 - pL0)/h,
// delta = dL - h (V0 + V1)/2, whenever dq = h (v0 + v1)/2.
//
// Energy-decaying variant (xi > 0, (D32)-(D35)): the kinematics (D1) with xi, and f replaced by
//     f_xi(z) = (1/2 - xi) zd0^T Mh(z) zd1 + xi zd1^T Mh(z) zd1
//             = [T(z, (1 - 2 xi) zd0 + (1 + 2 xi) zd1) - (1 - 2 xi)^2 T(z, zd0 - zd1)] / 4   (D32)
// (f_0 = f of (D25)), so that dz . r = (T1 - T0) + (U1 - U0) + W_kin + delta_xi (pL1 - pL0)/h
// with W_kin = xi dzd^T Mh(z0) dzd >= 0, dzd = zd1 - zd0, delta_xi = dL - h ((1/2 - xi) V0 +
// (1/2 + xi) V1) (D33). f_xi(z1) = (1/2 - xi) zd0 . p1 + 2 xi T1 comes from the momenta,
// f_xi(z0) = (1/2 - xi) p0 . zd1 + 2 xi T(z0, zd1) needs one first-order evaluation more.
//
// Derivatives by nested dual numbers through lagrangian_parts (base/nested_dual.hpp): the
// inner Dual<7> gives the gradients (p by zd at z1, grad f and grad U by z at z_m), the outer
// six directions are q1, moving z1 by e_j, v1 by (dv1/dq1) e_j and z_m by e_j/2, so that
// J = dr/dq1 is exact. Cost: 3 nested and 1 first-order Lagrangian evaluations (xi > 0: one
// first-order more, and one in doubles for the audit).
#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <utility>

#include "slidebeam/base/dual.hpp"
#include "slidebeam/base/nested_dual.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

struct SlidingStepElementInput {
  Eigen::Matrix<double, 6, 1> q0, q1, v0, v1;  ///< element DOFs and rates at t0, t1 (v1 from (D1))
  double L0 = 0.0, L1 = 0.0, V0 = 0.0, V1 = 0.0;  ///< prescribed free length and its rate at t0, t1
  double h = 0.0;
  double dv_dq = 0.0;  ///< dv1/dq1 of the kinematics (D1): 2/h, or 1/((1/2 + xi) h)
  double xi = 0.0;     ///< 0: energy-conserving; > 0: the energy-decaying variant (D32)-(D33)
  bool audit = false;  ///< fill kinetic_dissipation (one more evaluation, only the step audit needs it)
};

struct SlidingStepElementOutput {
  Eigen::Matrix<double, 7, 1> r;  ///< (D26): rows q (6) and L (1)
  Eigen::Matrix<double, 7, 6> J;  ///< dr/dq1
  double T0 = 0.0, T1 = 0.0, Pi0 = 0.0, Pi1 = 0.0, Vg0 = 0.0, Vg1 = 0.0;
  double pL0 = 0.0, pL1 = 0.0;  ///< dT/dV at the two ends (the delta term of (D28))
  double kinetic_dissipation = 0.0;  ///< W_kin = xi dzd^T Mh(z0) dzd = 2 xi T(z0, zd1 - zd0) >= 0 (D33), with audit
  bool midpoint = false;        ///< (D27) fell back to the midpoint gradient
};

namespace detail {
/// Whether E offers the templated Lagrangian the discrete step differentiates.
template <class E, class = void>
struct has_lagrangian_parts : std::false_type {};
template <class E>
struct has_lagrangian_parts<E, std::void_t<decltype(std::declval<const E&>().template lagrangian_parts<double, double>(
                                   std::declval<const SlidingElementMotion&>(), std::declval<const Eigen::Matrix<double, 6, 1>&>(),
                                   std::declval<const Eigen::Matrix<double, 6, 1>&>(), 0.0, 0.0))>> : std::true_type {};
}  // namespace detail

/// Below this dz^T W dz (|dz| < 1e-5 lo) the Gonzalez correction of (D27) is O(|dz|^2)
/// smaller than round-off amplifies it (eps |g| / |dz|): the midpoint gradient is used.
constexpr double kMidpointBelow = 1e-10;

template <class E>
SLIDEBEAM_FLATTEN void sliding_step_element(const E& el, const SlidingElementMotion& m, const SlidingStepElementInput& in,
                                            SlidingStepElementOutput& out) {
  using D7 = Dual<7>;
  using D6 = Dual<6>;
  using O = NestedDual<D7, 6>;
  // z0: T0, p0 = dT/dzd (first order in zd); U0.
  Eigen::Matrix<D7, 6, 1> qa, qda;
  for (int i = 0; i < 6; ++i) {
    qa[i] = D7(in.q0[i]);
    qda[i] = D7::variable(in.v0[i], i);
  }
  const auto e0 = el.template lagrangian_parts<D7, D7>(m, qa, qda, D7(in.L0), D7::variable(in.V0, 6));
  const Eigen::Matrix<double, 7, 1> p0 = e0[0].d;
  out.T0 = e0[0].v;
  out.Pi0 = e0[1].v;
  out.Vg0 = e0[2].v;
  out.pL0 = p0[6];
  // z1: p1 and dp1/dq1; U1 and dU1/dq1.
  Eigen::Matrix<O, 6, 1> qo, qdo;
  for (int i = 0; i < 6; ++i) {
    qo[i] = O(D7(in.q1[i]));
    qo[i].d[i] = D7(1.0);
    qdo[i] = O(D7::variable(in.v1[i], i));
    qdo[i].d[i] = D7(in.dv_dq);
  }
  const auto e1 = el.template lagrangian_parts<O, O>(m, qo, qdo, O(D7(in.L1)), O(D7::variable(in.V1, 6)));
  out.T1 = e1[0].v.v;
  out.Pi1 = e1[1].v.v;
  out.Vg1 = e1[2].v.v;
  out.pL1 = e1[0].v.d[6];
  D6 p1[7];
  for (int k = 0; k < 7; ++k) {
    p1[k] = D6(e1[0].v.d[k]);
    for (int j = 0; j < 6; ++j) p1[k].d[j] = e1[0].d[j].d[k];
  }
  D6 U1(out.Pi1 + out.Vg1);
  for (int j = 0; j < 6; ++j) U1.d[j] = e1[1].d[j].v + e1[2].d[j].v;
  // z_m with the rates a = (1 - 2 xi) zd0 + (1 + 2 xi) zd1 and b = (1 - 2 xi)(zd0 - zd1) (zd0 +- zd1
  // for xi = 0): grad f_xi = [grad T(z_m, a) - grad T(z_m, b)]/4 ((D25), (D32)) and grad U by z,
  // with their q1-derivatives.
  const double ca = 1.0 - 2.0 * in.xi, cb = 1.0 + 2.0 * in.xi;
  Eigen::Matrix<O, 6, 1> qm, qs, qd;
  for (int i = 0; i < 6; ++i) {
    qm[i] = O(D7::variable(0.5 * (in.q0[i] + in.q1[i]), i));
    qm[i].d[i] = D7(0.5);
    qs[i] = O(D7(ca * in.v0[i] + cb * in.v1[i]));
    qs[i].d[i] = D7(cb * in.dv_dq);
    qd[i] = O(D7(ca * (in.v0[i] - in.v1[i])));
    qd[i].d[i] = D7(-(ca * in.dv_dq));
  }
  const O Lm(D7::variable(0.5 * (in.L0 + in.L1), 6));
  const auto es = el.template lagrangian_parts<O, O>(m, qm, qs, Lm, O(D7(ca * in.V0 + cb * in.V1)));
  const auto ed = el.template lagrangian_parts<O, O>(m, qm, qd, Lm, O(D7(ca * (in.V0 - in.V1))));
  D6 gf[7], gU[7];
  for (int k = 0; k < 7; ++k) {
    gf[k] = D6(0.25 * (es[0].v.d[k] - ed[0].v.d[k]));
    gU[k] = D6(es[1].v.d[k] + es[2].v.d[k]);
    for (int j = 0; j < 6; ++j) {
      gf[k].d[j] = 0.25 * (es[0].d[j].d[k] - ed[0].d[j].d[k]);
      gU[k].d[j] = es[1].d[j].d[k] + es[2].d[j].d[k];
    }
  }
  // f at the two ends from the momenta: f(z1) = (1/2 - xi) zd0 . p1 + 2 xi T1,
  // f(z0) = (1/2 - xi) p0 . zd1 + 2 xi T(z0, zd1) (xi = 0: zd0 . p1 / 2 and p0 . zd1 / 2).
  const double zd0[7] = {in.v0[0], in.v0[1], in.v0[2], in.v0[3], in.v0[4], in.v0[5], in.V0};
  const double c0 = 0.5 - in.xi;
  D6 f1(0.0), f0(c0 * p0[6] * in.V1);
  for (int k = 0; k < 7; ++k) f1 += (c0 * zd0[k]) * p1[k];
  for (int k = 0; k < 6; ++k) {
    f0.v += c0 * p0[k] * in.v1[k];
    f0.d[k] = c0 * p0[k] * in.dv_dq;
  }
  out.kinetic_dissipation = 0.0;
  if (in.xi != 0.0) {
    D6 T1(out.T1);
    for (int j = 0; j < 6; ++j) T1.d[j] = e1[0].d[j].v;
    f1 += (2.0 * in.xi) * T1;
    // T(z0, zd1) with its q1-derivative through zd1 (z0 is fixed)
    Eigen::Matrix<D6, 6, 1> qz, qv;
    for (int i = 0; i < 6; ++i) {
      qz[i] = D6(in.q0[i]);
      qv[i] = D6(in.v1[i]);
      qv[i].d[i] = in.dv_dq;
    }
    const auto e01 = el.template lagrangian_parts<D6, D6>(m, qz, qv, D6(in.L0), D6(in.V1));
    f0 += (2.0 * in.xi) * e01[0];
    if (in.audit) {
      const Eigen::Matrix<double, 6, 1> dv = in.v1 - in.v0;
      out.kinetic_dissipation = 2.0 * in.xi * el.template lagrangian_parts<double, double>(m, in.q0, dv, in.L0, in.V1 - in.V0)[0];
    }
  }
  const D6 U0(out.Pi0 + out.Vg0);
  // (D27): the metric, unit-consistent (lengths over the mid-step element length).
  const double lo = 0.5 * (in.L0 + in.L1) / static_cast<double>(m.count), wl = 1.0 / (lo * lo);
  const double w[7] = {wl, wl, 1.0, wl, wl, 1.0, wl};
  D6 dz[7];
  for (int k = 0; k < 6; ++k) dz[k] = D6::variable(in.q1[k] - in.q0[k], k);
  dz[6] = D6(in.L1 - in.L0);
  D6 nW(0.0), af(0.0), aU(0.0);
  for (int k = 0; k < 7; ++k) {
    nW += (w[k] * dz[k]) * dz[k];
    af += gf[k] * dz[k];
    aU += gU[k] * dz[k];
  }
  out.midpoint = !(nW.v >= kMidpointBelow);
  D6 kf(0.0), kU(0.0);
  if (!out.midpoint) {
    kf = (f1 - f0 - af) / nW;
    kU = (U1 - U0 - aU) / nW;
  }
  const double ih = 1.0 / in.h;
  for (int k = 0; k < 7; ++k) {
    const D6 wdz = w[k] * dz[k];
    const D6 rk = (p1[k] - p0[k]) * ih - (gf[k] + kf * wdz) + (gU[k] + kU * wdz);
    out.r[k] = rk.v;
    out.J.row(k) = rk.d.transpose();
  }
}

}  // namespace slidebeam
