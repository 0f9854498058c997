// The energy-consistent step of sliding beams (docs/derivations/energy-conserving.md section 8):
//  * element: the discrete-gradient identity (D28) with the energies evaluated separately in
//    doubles, and J = dr/dq1 against central differences of the residual (independent method);
//  * system: the step balance (D30) E1 - E0 = W_drive + W_load - W_damp + du . R(u1) on random
//    large-rotation state pairs (rigid rotations to +-3 rad, L0 != L1, V0 != V1), with E from
//    the closed-form outputs (energies(), not the Lagrangian the step differentiates): an
//    exact identity, to round-off;
//  * the discrete drive work converges to the trapezoidal quadrature of the code's continuous
//    drive power F V (drive_force, Lagrange's equation of L) at second order as h -> 0;
//  * V = 0, constant L: an undamped free beam keeps T + U to the Newton tolerance at a large step;
//  * small amplitude: the scheme and Newmark's trapezoidal rule converge (each at second
//    order) to the same solution of the reverse-spaghetti beam (their difference falls at
//    least like dt^2: an independent scheme on the same equations).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/elements/sliding_discrete_step2d.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/sliding/sliding_run.hpp"
#include "slidebeam/sliding/sliding_step_system.hpp"
#include "slidebeam/solvers/energy_conserving.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using CC = SlidingCorotationalBeam2D;

using namespace slidebeam::test;

namespace {

/// A straight beam of n elements at free length L turned rigidly by `angle` about the exit
/// (channel-frame displacements of the mesh points).
Eigen::VectorXd rigid_rotation(const SlidingBeamSystem<CC>& sys, double L, double angle) {
  const int n = sys.elements();
  Eigen::VectorXd full = Eigen::VectorXd::Zero(3 * (n + 1));
  for (int k = 1; k <= n; ++k) {
    const double s = k * L / n;
    full[3 * k] = s * (std::cos(angle) - 1.0);
    full[3 * k + 1] = s * std::sin(angle);
    full[3 * k + 2] = angle;
  }
  Eigen::VectorXd u(sys.size());
  for (int i = 0; i < sys.size(); ++i) u[i] = full[sys.dofs().global_of_equation(i)];
  return u;
}

/// A cantilever bent to tip deflection d along the static tip-load shape w = d x^2 (3 - x)/2,
/// x = s/L, with the section rotations atan(w') and the axial displacement that keeps the
/// centre line inextensible (trapezoid on a fine grid): a large-amplitude start at rest in
/// strain, clamped at the exit.
Eigen::VectorXd bent(const SlidingBeamSystem<CC>& sys, double L, double d) {
  const int n = sys.elements(), sub = 400;
  auto slope = [&](double s) { const double x = s / L; return d * (6.0 * x - 3.0 * x * x) / (2.0 * L); };
  Eigen::VectorXd full = Eigen::VectorXd::Zero(3 * (n + 1));
  double X = 0.0, Y = 0.0, s_prev = 0.0;  // position of the material point along the bent line
  for (int k = 1; k <= n; ++k) {
    const double s1 = k * L / n;
    for (int j = 1; j <= sub; ++j) {
      const double sa = s_prev + (s1 - s_prev) * (j - 1) / sub, sb = s_prev + (s1 - s_prev) * j / sub, ds = sb - sa;
      const double ta = std::atan(slope(sa)), tb = std::atan(slope(sb));
      X += 0.5 * (std::cos(ta) + std::cos(tb)) * ds;
      Y += 0.5 * (std::sin(ta) + std::sin(tb)) * ds;
    }
    s_prev = s1;
    full[3 * k] = X - s1;
    full[3 * k + 1] = Y;
    full[3 * k + 2] = std::atan(slope(s1));
  }
  Eigen::VectorXd u(sys.size());
  for (int i = 0; i < sys.size(); ++i) u[i] = full[sys.dofs().global_of_equation(i)];
  return u;
}

double tip_u2(SlidingBeamSystem<CC>& sys, const Eigen::VectorXd& u) { return sys.full(u)[sys.dofs().index(sys.elements(), 1)]; }

}  // namespace

TEST_CASE("sliding EC element: discrete-gradient identity and exact step Jacobian", "[sliding][energy-conserving]") {
  const CC el(spaghetti_section(), StrainMeasure::GreenLagrange, Eigen::Vector2d(-3.0, -9.81));
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst_identity = 0.0, worst_J = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 4, i = 1 + trial % n;
    SlidingStepElementInput in;
    in.L0 = 0.5;
    in.L1 = 0.5 + 0.05 * U(gen);
    in.V0 = 0.4 * U(gen);
    in.V1 = 0.4 * U(gen);
    in.h = 0.01;
    in.dv_dq = 2.0 / in.h;
    const double rot = 3.0 * U(gen);
    for (int k = 0; k < 6; ++k) {
      in.q0[k] = 0.01 * U(gen);
      in.v0[k] = U(gen);
    }
    in.q1 = in.q0;
    for (int k = 0; k < 6; ++k) in.q1[k] += 0.02 * U(gen);
    for (int k : {2, 5}) {
      in.q0[k] += rot;
      in.q1[k] += rot + 0.5 * U(gen);
    }
    in.v1 = 2.0 * (in.q1 - in.q0) / in.h - in.v0;
    const SlidingElementMotion m = SlidingElementMotion::at(AxialState{in.L0, in.V0, 0.0, 0.0}, i, n);
    SlidingStepElementOutput o;
    sliding_step_element(el, m, in, o);
    REQUIRE_FALSE(o.midpoint);
    // (D28) with T, Pi, Vg as plain doubles (no dual numbers on this side)
    const auto a0 = el.lagrangian_parts<double, double>(m, in.q0, in.v0, in.L0, in.V0);
    const auto a1 = el.lagrangian_parts<double, double>(m, in.q1, in.v1, in.L1, in.V1);
    Eigen::Matrix<double, 7, 1> dz;
    dz << in.q1 - in.q0, in.L1 - in.L0;
    const double delta = (in.L1 - in.L0) - 0.5 * in.h * (in.V0 + in.V1);
    const double lhs = dz.dot(o.r);
    const double rhs = (a1[0] - a0[0]) + (a1[1] + a1[2] - a0[1] - a0[2]) + delta * (o.pL1 - o.pL0) / in.h;
    double scale = 0.0;
    for (int k = 0; k < 3; ++k) scale += std::abs(a0[k]) + std::abs(a1[k]);
    worst_identity = std::max(worst_identity, std::abs(lhs - rhs) / scale);
    // J = dr/dq1 by central differences (v1 follows q1 through (D1))
    Eigen::Matrix<double, 7, 6> Jfd;
    for (int j = 0; j < 6; ++j) {
      const double e = 1e-7 * std::max(1.0, std::abs(in.q1[j]));
      SlidingStepElementInput p = in, q = in;
      p.q1[j] += e;
      q.q1[j] -= e;
      p.v1 = 2.0 * (p.q1 - p.q0) / in.h - in.v0;
      q.v1 = 2.0 * (q.q1 - q.q0) / in.h - in.v0;
      SlidingStepElementOutput op, oq;
      sliding_step_element(el, m, p, op);
      sliding_step_element(el, m, q, oq);
      Jfd.col(j) = (op.r - oq.r) / (2.0 * e);
    }
    worst_J = std::max(worst_J, (Jfd - o.J).norm() / o.J.norm());
  }
  INFO("identity " << worst_identity << ", Jacobian " << worst_J);
  CHECK(worst_identity < 1e-14);
  CHECK(worst_J < 1e-7);
}

TEST_CASE("sliding EC system: step balance on random large-rotation state pairs", "[sliding][energy-conserving]") {
  const BeamSection2D sec = spaghetti_section();
  const CC el(sec, StrainMeasure::GreenLagrange, Eigen::Vector2d(-2.0, -9.81));
  SlidingBeamOptions opt;
  opt.elements = 5;
  opt.total_length = 1.5;
  opt.damping = SlidingDamping::Rayleigh;
  opt.alpha = 0.7;
  opt.beta = 2e-3;
  SlidingTipLoad load;
  load.f1 = 0.3;
  load.f2 = -0.8;
  load.moment = 0.05;
  load.history.kind = HistoryKind::Ramp;  // changes over the step
  load.history.t1 = 0.5;
  SlidingBeamSystem<CC> sys(el, AxialMotion::quadratic(0.5, 0.2, -1.5), opt, {load});
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0, min_damp = 1.0;
  for (int trial = 0; trial < 30; ++trial) {
    const double t0 = 0.1 + 0.2 * std::abs(U(gen)), h = 0.01 * (1.0 + std::abs(U(gen)));
    const AxialState s0 = sys.motion().at(t0), s1 = sys.motion().at(t0 + h);
    REQUIRE(s0.L != s1.L);
    REQUIRE(s0.V != s1.V);
    Eigen::VectorXd u0 = rigid_rotation(sys, s0.L, 3.0 * U(gen)), u1 = rigid_rotation(sys, s1.L, 3.0 * U(gen));
    for (int i = 0; i < sys.size(); ++i) {
      u0[i] += 0.02 * U(gen);
      u1[i] += 0.02 * U(gen);
    }
    const Eigen::VectorXd v0 = Eigen::VectorXd::Random(sys.size());
    DiscreteStep st;
    st.t0 = t0;
    st.h = h;
    st.u0 = &u0;
    st.v0 = &v0;
    Eigen::VectorXd R, v1;
    sys.evaluate_step(st, u1, st.coefficients(), &R, nullptr);
    st.end_velocity(u1, v1);
    const StepBalance b = sys.step_balance(st, u1);
    const Eigen::VectorXd a = Eigen::VectorXd::Zero(sys.size());  // the energies do not depend on it
    const SlidingOutputs o0 = sys.outputs(t0, u0, v0, a), o1 = sys.outputs(t0 + h, u1, v1, a);
    const double E0 = o0.kinetic + o0.strain + o0.gravity, E1 = o1.kinetic + o1.strain + o1.gravity;
    const double Ru = (u1 - u0).dot(R);
    const double r = E1 - E0 - (b.drive_work + b.load_work - b.damping_work) - Ru;
    const double scale = std::abs(E0) + std::abs(E1) + std::abs(b.drive_work) + std::abs(b.load_work) + std::abs(b.damping_work) + std::abs(Ru);
    worst = std::max(worst, std::abs(r) / scale);
    min_damp = std::min(min_damp, b.damping_work);
    CHECK(std::abs(b.E0 - E0) <= 1e-12 * std::abs(E0));  // the audit's energies are the outputs'
  }
  INFO("worst relative defect " << worst);
  CHECK(worst < 1e-13);
  CHECK(min_damp > 0.0);  // mid-step Rayleigh damping only removes energy (alpha part: h vbar^T alpha M vbar)
}

namespace {

struct DriveRun {
  double W_drive = 0.0, W_trap = 0.0, E_err = 0.0;
  double tip = 0.0;
};

/// The EC run of a deploying, decelerating, undamped beam released from a tip deflection:
/// sum of the audited drive work and the trapezoidal integral of the continuous F V, F from
/// drive_force with the central-difference acceleration of the states.
DriveRun drive_run(double h, double t_end) {
  const CC el(spaghetti_section(), StrainMeasure::GreenLagrange, Eigen::Vector2d(0.0, -9.81));
  SlidingBeamOptions opt;
  opt.elements = 4;
  opt.total_length = 1.0;
  SlidingBeamSystem<CC> sys(el, AxialMotion::quadratic(0.45, 0.5, -1.2), opt);
  sys.check_motion(0.0, t_end);
  // released from rest, bent to 30 % of L (tip rotation 0.42 rad), under gravity
  const Eigen::VectorXd u0 = bent(sys, 0.45, 0.3 * 0.45), v0 = Eigen::VectorXd::Zero(sys.size());
  EnergyConservingSettings s;
  s.dt = h;
  s.t_end = t_end;
  s.newton.energy_tolerance = 1e-20;
  s.newton.residual_tolerance = 1e-12;
  SlidingStepSystem<SlidingCorotationalBeam2D> step(sys);
  EnergyConservingIntegrator ec(step, s);
  DriveRun out;
  double defect = 0.0;
  const auto res = ec.run(u0, v0, {}, [&](double, const StepBalance& b) {
    out.W_drive += b.drive_work;
    defect += b.defect();
  });
  INFO(res.message);
  REQUIRE(res.completed);
  const auto& X = res.states;
  std::vector<double> P(X.size());
  for (std::size_t k = 0; k < X.size(); ++k) {
    const Eigen::VectorXd a = (k == 0)              ? Eigen::VectorXd((-3.0 * X[0].v + 4.0 * X[1].v - X[2].v) / (2.0 * h))
                              : (k + 1 == X.size()) ? Eigen::VectorXd((3.0 * X[k].v - 4.0 * X[k - 1].v + X[k - 2].v) / (2.0 * h))
                                                    : Eigen::VectorXd((X[k + 1].v - X[k - 1].v) / (2.0 * h));
    P[k] = sys.outputs(X[k].t, X[k].u, X[k].v, a).drive_power;
  }
  for (std::size_t k = 1; k < X.size(); ++k) out.W_trap += 0.5 * (P[k] + P[k - 1]) * (X[k].t - X[k - 1].t);
  out.E_err = defect;
  out.tip = tip_u2(sys, X.back().u);
  return out;
}

}  // namespace

TEST_CASE("sliding EC: the discrete drive work is the continuous F V to second order", "[sliding][energy-conserving]") {
  const double t_end = 0.2;
  const DriveRun a = drive_run(4e-3, t_end), b = drive_run(2e-3, t_end), c = drive_run(1e-3, t_end);
  const double ea = std::abs(a.W_drive - a.W_trap), eb = std::abs(b.W_drive - b.W_trap), ec = std::abs(c.W_drive - c.W_trap);
  INFO("W_drive " << a.W_drive << ", " << b.W_drive << ", " << c.W_drive << "; |W_drive - trapz(F V)| " << ea << ", " << eb << ", "
                  << ec << "; ratios " << ea / eb << ", " << eb / ec << "; summed step defects " << a.E_err << ", " << c.E_err);
  CHECK(std::abs(c.W_drive) > 1e-3);  // the drive does real work here
  CHECK(ea / eb > 3.4);
  CHECK(ea / eb < 4.6);
  CHECK(eb / ec > 3.4);
  CHECK(eb / ec < 4.6);
  CHECK(std::abs(c.E_err) < 1e-9 * std::abs(c.W_drive));
}

TEST_CASE("sliding EC: V = 0 and constant L keep T + U of an undamped free beam", "[sliding][energy-conserving]") {
  const CC el(spaghetti_section(), StrainMeasure::GreenLagrange);
  SlidingBeamOptions opt;
  opt.elements = 6;
  SlidingBeamSystem<CC> sys(el, AxialMotion::constant(0.5), opt);
  sys.check_motion(0.0, 1.0);
  // bent to 60 % of L (tip rotation 0.73 rad) and moving across: tip velocity 0.5 m/s
  Eigen::VectorXd u0 = bent(sys, 0.5, 0.3), v0 = Eigen::VectorXd::Zero(sys.size());
  for (int k = 1; k <= opt.elements; ++k) v0[sys.dofs().equation(sys.dofs().index(k, 1))] = -0.5 * k / opt.elements;
  EnergyConservingSettings s;
  s.dt = 5e-3;  // ~ a fifth of the first period: Newmark's trapezoidal rule is no guide here
  s.t_end = 1.0;
  s.newton.energy_tolerance = 1e-24;
  s.newton.residual_tolerance = 1e-12;
  SlidingStepSystem<SlidingCorotationalBeam2D> step(sys);
  EnergyConservingIntegrator ec(step, s);
  double worst = 0.0, W = 0.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
  const SlidingOutputs o0 = sys.outputs(0.0, u0, v0, zero);
  const double E0 = o0.kinetic + o0.strain;
  const auto res = ec.run(u0, v0, [&](const DynamicState& st) {
    const SlidingOutputs o = sys.outputs(st.t, st.u, st.v, zero);
    worst = std::max(worst, std::abs(o.kinetic + o.strain - E0) / E0);
  }, [&](double, const StepBalance& b) { W += std::abs(b.drive_work); });
  INFO(res.message);
  REQUIRE(res.completed);
  INFO("max |E - E0| / E0 = " << worst << " over " << res.steps << " steps, " << double(res.total_iterations) / res.steps << " iterations/step");
  CHECK(W == 0.0);  // no drive work without motion (dL = 0, delta = 0)
  CHECK(worst < 1e-10);
}

namespace {

/// The reverse-spaghetti beam, motion and Yuh & Young damping (examples/reverse-spaghetti.toml,
/// section 6.1.1) with 8 elements, released from the static deflection under a 0.28 N tip load
/// (about 1 cm), to t = 0.4 s; the tip deflection history at the 4e-3 s grid.
std::vector<double> spaghetti_tip(TimeScheme scheme, double dt) {
  SlidingBeamOptions opt;
  opt.elements = 8;
  opt.damping = SlidingDamping::YuhYoung;
  SlidingBeamSystem<CC> sys(CC(spaghetti_section()), AxialMotion::quadratic(0.4255, 0.041), opt);
  SlidingRunSettings rs;
  rs.time.scheme = scheme;
  rs.time.dt = dt;
  rs.time.t_end = 0.4;
  rs.time.newton.energy_tolerance = 1e-24;
  rs.time.newton.residual_tolerance = 1e-12;
  rs.initial.static_preload = true;
  rs.initial.preload.f2 = 0.28;
  rs.time.record_every = static_cast<int>(std::lround(4e-3 / dt));
  std::vector<double> tip;
  const auto out = run_sliding(sys, rs, [&](const DynamicState&, const SlidingOutputs& o) { tip.push_back(o.tip_deflection); });
  REQUIRE(out.result.completed);
  return tip;
}

}  // namespace

TEST_CASE("sliding EC: small amplitude, the same solution as Newmark's trapezoidal rule", "[sliding][energy-conserving]") {
  const double dts[3] = {4e-3, 2e-3, 1e-3};
  std::vector<double> ec[3], nm[3];
  for (int k = 0; k < 3; ++k) {
    ec[k] = spaghetti_tip(TimeScheme::EnergyConserving, dts[k]);
    nm[k] = spaghetti_tip(TimeScheme::Newmark, dts[k]);
    REQUIRE(ec[k].size() == nm[k].size());
  }
  auto max_diff = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
  };
  double tip = 0.0;
  for (double x : nm[2]) tip = std::max(tip, std::abs(x));
  const double d[3] = {max_diff(ec[0], nm[0]), max_diff(ec[1], nm[1]), max_diff(ec[2], nm[2])};
  // each scheme's own convergence: successive differences fall like dt^2
  const double se[2] = {max_diff(ec[0], ec[1]), max_diff(ec[1], ec[2])}, sn[2] = {max_diff(nm[0], nm[1]), max_diff(nm[1], nm[2])};
  INFO("max |tip| " << tip << "; max |EC - Newmark| " << d[0] << ", " << d[1] << ", " << d[2] << " (ratios " << d[0] / d[1] << ", "
                    << d[1] / d[2] << "); EC self-convergence ratio " << se[0] / se[1] << ", Newmark " << sn[0] / sn[1]);
  CHECK(tip > 5e-3);
  CHECK(d[2] < 1e-3 * tip);
  // Each converges (successive differences measured to fall by 3.08 (EC) and 2.69 (Newmark)
  // from 4e-3/2e-3 to 2e-3/1e-3: second order, not yet asymptotic at these steps), and their
  // difference falls faster than dt^2 (measured 17.1, 15.4 per halving: in the linear limit
  // both are the midpoint rule, derivation section 6, so they share the leading error term).
  CHECK(se[0] / se[1] > 2.5);
  CHECK(sn[0] / sn[1] > 2.5);
  CHECK(d[0] / d[1] > 3.4);
  CHECK(d[1] / d[2] > 3.4);
}
