// The energy-decaying variant (rho_inf < 1) of the energy-consistent sliding step
// (docs/derivations/energy-conserving.md section 9, (D32)-(D35)):
//  * element: the identity (D33) dz . r = (T1 - T0) + (U1 - U0) + W_kin + delta_xi (pL1 - pL0)/h
//    with T, Pi, Vg evaluated separately in doubles, W_kin >= 0, on random large-rotation
//    pairs; J = dr/dq1 against central differences of the residual (v1 follows q1 through (D1));
//  * system: the step balance (D35) E1 - E0 = W_drive + W_load - W_damp - W_num + du . R(u1)
//    with E from the closed-form outputs (energies(), not the Lagrangian the step
//    differentiates), W_num >= 0: an exact identity, to round-off;
//  * a run: V = 0, constant L, undamped: T + U never grows (beyond the Newton tolerance), and
//    what it loses is the audited W_num;
//  * a tip body ([tip] mass, rotary_inertia; (D36)): the same step balance with rho_inf = 1 and
//    < 1, its energies from outputs() (the body's own closed-form terms), and at V = 0 and
//    rho_inf = 1 T + U of beam and body kept to the Newton tolerance.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/elements/sliding_discrete_step2d.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/sliding/sliding_step_system.hpp"
#include "slidebeam/sliding/sliding_run.hpp"
#include "slidebeam/solvers/energy_conserving.hpp"
#include "support/reference_strip.hpp"

// Everything, the test cases too, in this namespace: the file shares a unity translation unit
// with the other sliding tests (tests/CMakeLists.txt).
namespace sliding_energy_decaying_test {

using namespace slidebeam;
using namespace slidebeam::test;
using CC = SlidingCorotationalBeam2D;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// v1 of the kinematics (D1) with xi.
Vec6 end_rate(const SlidingStepElementInput& in) { return ((in.q1 - in.q0) / in.h - (0.5 - in.xi) * in.v0) / (0.5 + in.xi); }

/// A straight beam of n elements at free length L turned rigidly by `angle` about the exit.
Eigen::VectorXd turned(const SlidingBeamSystem<CC>& sys, double L, double angle) {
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

TEST_CASE("sliding EC rho_inf < 1, element: the decaying identity (D33) and the exact step Jacobian", "[sliding][energy-conserving]") {
  const CC el(spaghetti_section(), StrainMeasure::GreenLagrange, Eigen::Vector2d(-3.0, -9.81));
  std::mt19937 gen(29);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst_identity = 0.0, worst_J = 0.0, min_kin = 1e300;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 4, i = 1 + trial % n;
    const double rho_inf = trial % 2 ? 0.8 : 0.3;
    SlidingStepElementInput in;
    in.xi = energy_decay_xi(rho_inf);
    in.L0 = 0.5;
    in.L1 = 0.5 + 0.05 * U(gen);
    in.V0 = 0.4 * U(gen);
    in.V1 = 0.4 * U(gen);
    in.h = 0.01;
    in.dv_dq = 1.0 / ((0.5 + in.xi) * in.h);
    in.audit = true;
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
    in.v1 = end_rate(in);
    const SlidingElementMotion m = SlidingElementMotion::at(AxialState{in.L0, in.V0, 0.0, 0.0}, i, n);
    SlidingStepElementOutput o;
    sliding_step_element(el, m, in, o);
    REQUIRE_FALSE(o.midpoint);
    // (D33) with T, Pi, Vg as plain doubles (no dual numbers on this side)
    const auto a0 = el.lagrangian_parts<double, double>(m, in.q0, in.v0, in.L0, in.V0);
    const auto a1 = el.lagrangian_parts<double, double>(m, in.q1, in.v1, in.L1, in.V1);
    Eigen::Matrix<double, 7, 1> dz;
    dz << in.q1 - in.q0, in.L1 - in.L0;
    const double delta = (in.L1 - in.L0) - in.h * ((0.5 - in.xi) * in.V0 + (0.5 + in.xi) * in.V1);
    const double lhs = dz.dot(o.r);
    const double rhs = (a1[0] - a0[0]) + (a1[1] + a1[2] - a0[1] - a0[2]) + o.kinetic_dissipation + delta * (o.pL1 - o.pL0) / in.h;
    double scale = o.kinetic_dissipation;
    for (int k = 0; k < 3; ++k) scale += std::abs(a0[k]) + std::abs(a1[k]);
    worst_identity = std::max(worst_identity, std::abs(lhs - rhs) / scale);
    min_kin = std::min(min_kin, o.kinetic_dissipation / (std::abs(a0[0]) + std::abs(a1[0])));
    // J = dr/dq1 by central differences (v1 follows q1 through (D1) with xi)
    Eigen::Matrix<double, 7, 6> Jfd;
    for (int j = 0; j < 6; ++j) {
      const double e = 1e-7 * std::max(1.0, std::abs(in.q1[j]));
      SlidingStepElementInput p = in, q = in;
      p.q1[j] += e;
      q.q1[j] -= e;
      p.v1 = end_rate(p);
      q.v1 = end_rate(q);
      SlidingStepElementOutput op, oq;
      sliding_step_element(el, m, p, op);
      sliding_step_element(el, m, q, oq);
      Jfd.col(j) = (op.r - oq.r) / (2.0 * e);
    }
    worst_J = std::max(worst_J, (Jfd - o.J).norm() / o.J.norm());
  }
  INFO("identity " << worst_identity << ", Jacobian " << worst_J << ", smallest W_kin / (|T0| + |T1|) " << min_kin);
  CHECK(worst_identity < 1e-14);
  CHECK(worst_J < 1e-7);
  CHECK(min_kin > 0.0);  // xi dzd^T Mh(z0) dzd: positive for every pair with dzd != 0
}

struct PairAudit {
  double worst = 0.0;          ///< largest |E1 - E0 - W - du . R| / scale
  double min_numerical = 1e300;
  double worst_E0 = 0.0;       ///< largest |audit E0 - outputs E0| / |E0|
};

/// (D35) on random large-rotation state pairs of `sys` (rigid rotations to +-3 rad, L0 != L1,
/// V0 != V1), xi from rho_inf alternating over `rho`: E from the closed-form outputs
/// (energies(), and the tip body's own terms), not from the Lagrangian the step differentiates.
PairAudit random_pair_audit(SlidingBeamSystem<CC>& sys, const std::vector<double>& rho, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  PairAudit out;
  for (int trial = 0; trial < 30; ++trial) {
    const double t0 = 0.1 + 0.2 * std::abs(U(gen)), h = 0.01 * (1.0 + std::abs(U(gen)));
    const AxialState s0 = sys.motion().at(t0), s1 = sys.motion().at(t0 + h);
    REQUIRE(s0.V != s1.V);
    Eigen::VectorXd u0 = turned(sys, s0.L, 3.0 * U(gen)), u1 = turned(sys, s1.L, 3.0 * U(gen));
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
    st.xi = energy_decay_xi(rho[trial % rho.size()]);
    Eigen::VectorXd R, v1;
    sys.evaluate_step(st, u1, st.coefficients(), &R, nullptr);
    st.end_velocity(u1, v1);
    const StepBalance b = sys.step_balance(st, u1);
    const Eigen::VectorXd a = Eigen::VectorXd::Zero(sys.size());  // the energies do not depend on it
    const SlidingOutputs o0 = sys.outputs(t0, u0, v0, a), o1 = sys.outputs(t0 + h, u1, v1, a);
    const double E0 = o0.kinetic + o0.strain + o0.gravity, E1 = o1.kinetic + o1.strain + o1.gravity;
    const double Ru = (u1 - u0).dot(R);
    const double r = E1 - E0 - (b.drive_work + b.load_work - b.damping_work - b.numerical_dissipation) - Ru;
    const double scale = std::abs(E0) + std::abs(E1) + std::abs(b.drive_work) + std::abs(b.load_work) + std::abs(b.damping_work) +
                         b.numerical_dissipation + std::abs(Ru);
    out.worst = std::max(out.worst, std::abs(r) / scale);
    if (st.xi > 0.0) out.min_numerical = std::min(out.min_numerical, b.numerical_dissipation);
    out.worst_E0 = std::max(out.worst_E0, std::abs(b.E0 - E0) / std::abs(E0));
  }
  return out;
}

/// The strip under gravity (-2, -9.81) on an accelerating motion, with Rayleigh damping and a
/// ramped tip load (changing over the step), optionally carrying a tip body.
SlidingBeamSystem<CC> loaded_beam(double tip_mass, double tip_inertia) {
  const CC el(spaghetti_section(), StrainMeasure::GreenLagrange, Eigen::Vector2d(-2.0, -9.81));
  SlidingBeamOptions opt;
  opt.elements = 5;
  opt.total_length = 1.5;
  opt.damping = SlidingDamping::Rayleigh;
  opt.alpha = 0.7;
  opt.beta = 2e-3;
  opt.tip_mass = tip_mass;
  opt.tip_rotary_inertia = tip_inertia;
  SlidingTipLoad load;
  load.f1 = 0.3;
  load.f2 = -0.8;
  load.moment = 0.05;
  load.history.kind = HistoryKind::Ramp;
  load.history.t1 = 0.5;
  return SlidingBeamSystem<CC>(el, AxialMotion::quadratic(0.5, 0.2, -1.5), opt, {load});
}

TEST_CASE("sliding EC rho_inf < 1, system: step balance with W_num >= 0 on random large-rotation pairs", "[sliding][energy-conserving]") {
  SlidingBeamSystem<CC> sys = loaded_beam(0.0, 0.0);
  const PairAudit a = random_pair_audit(sys, {0.9, 0.5}, 5);
  INFO("worst relative defect " << a.worst << ", smallest W_num " << a.min_numerical);
  CHECK(a.worst < 1e-13);
  CHECK(a.min_numerical > 0.0);  // (D34): xi (dzd^T Mh(z0) dzd + dq^T K_d dq), both PSD
  CHECK(a.worst_E0 < 1e-12);     // the audit's energies are the outputs'
}

TEST_CASE("sliding EC with a tip body: step balance (D36) on random large-rotation pairs, rho_inf = 1 and < 1", "[sliding][energy-conserving][tip]") {
  // 20 g at the tip (a tenth of the free part's mass) with rotary inertia 2e-5 kg m^2
  SlidingBeamSystem<CC> sys = loaded_beam(0.02, 2e-5);
  REQUIRE(sys.discrete_step_unsupported().empty());
  const PairAudit c = random_pair_audit(sys, {1.0}, 11), d = random_pair_audit(sys, {0.8, 0.5}, 13);
  INFO("worst relative defect rho_inf = 1: " << c.worst << ", < 1: " << d.worst << ", smallest W_num " << d.min_numerical);
  CHECK(c.worst < 1e-13);
  CHECK(d.worst < 1e-13);
  CHECK(d.min_numerical > 0.0);
  CHECK(c.worst_E0 < 1e-12);  // the outputs' tip-body energies are the step's
}

struct FreeRun {
  double E0 = 0.0, E_end = 0.0, worst_growth = 0.0, worst_change = 0.0, W_num = 0.0, W_drive = 0.0, iterations = 0.0;
};

/// An undamped, unloaded free beam at V = 0 and constant L (6 elements, L = 0.5 m) turned by
/// 0.6 rad and swinging back at 1 m/s at the tip (large rotations, every mode rung), with an
/// optional tip body, by the EC step at dt = 2 ms to 0.5 s; E from the closed-form outputs.
FreeRun free_run(double rho_inf, double tip_mass, double tip_inertia) {
  const CC el(spaghetti_section(), StrainMeasure::GreenLagrange);
  SlidingBeamOptions opt;
  opt.elements = 6;
  opt.tip_mass = tip_mass;
  opt.tip_rotary_inertia = tip_inertia;
  SlidingBeamSystem<CC> sys(el, AxialMotion::constant(0.5), opt);
  sys.check_motion(0.0, 0.5);
  const Eigen::VectorXd u0 = turned(sys, 0.5, 0.6);
  Eigen::VectorXd v0 = Eigen::VectorXd::Zero(sys.size());
  for (int k = 1; k <= opt.elements; ++k) v0[sys.dofs().equation(sys.dofs().index(k, 1))] = -1.0 * k / opt.elements;
  v0[sys.dofs().equation(sys.dofs().index(opt.elements, 2))] = -2.0;  // the tip section turning too
  EnergyConservingSettings s;
  s.dt = 2e-3;
  s.t_end = 0.5;
  s.rho_inf = rho_inf;
  s.newton.energy_tolerance = 1e-24;
  s.newton.residual_tolerance = 1e-12;
  SlidingStepSystem<CC> step(sys);
  EnergyConservingIntegrator ec(step, s);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
  const SlidingOutputs o0 = sys.outputs(0.0, u0, v0, zero);
  FreeRun out;
  out.E0 = out.E_end = o0.kinetic + o0.strain;
  double E_prev = out.E0;
  const auto res = ec.run(
      u0, v0,
      [&](const DynamicState& st) {
        const SlidingOutputs o = sys.outputs(st.t, st.u, st.v, zero);
        const double E = o.kinetic + o.strain;
        out.worst_growth = std::max(out.worst_growth, (E - E_prev) / out.E0);
        out.worst_change = std::max(out.worst_change, std::abs(E - out.E0) / out.E0);
        E_prev = out.E_end = E;
      },
      [&](double, const StepBalance& b) {
        out.W_num += b.numerical_dissipation;
        out.W_drive += std::abs(b.drive_work);
      });
  INFO(res.message);
  REQUIRE(res.completed);
  out.iterations = double(res.total_iterations) / res.steps;
  return out;
}

TEST_CASE("sliding EC rho_inf = 0.8: a free beam at V = 0 loses energy only, and exactly the audited W_num", "[sliding][energy-conserving]") {
  const FreeRun r = free_run(0.8, 0.0, 0.0);
  INFO("E_end / E0 = " << r.E_end / r.E0 << ", W_num / E0 = " << r.W_num / r.E0 << ", largest step growth / E0 " << r.worst_growth
                       << ", " << r.iterations << " iterations/step");
  CHECK(r.W_drive == 0.0);                                   // no drive work without motion
  CHECK(r.worst_growth < 1e-12);                             // every step's W_num >= 0: the energy never grows
  CHECK(r.E_end < 0.999 * r.E0);                             // and it does decay here
  CHECK(std::abs(r.E0 - r.E_end - r.W_num) < 1e-10 * r.E0);  // by exactly what the audit says
}

TEST_CASE("sliding EC with a tip body at V = 0: T + U kept (rho_inf = 1), or lost by exactly W_num (0.8)", "[sliding][energy-conserving][tip]") {
  // 20 g and 2e-5 kg m^2 at the tip; E includes the body's kinetic energy (outputs())
  const FreeRun c = free_run(1.0, 0.02, 2e-5), d = free_run(0.8, 0.02, 2e-5);
  INFO("rho_inf = 1: max |E - E0| / E0 = " << c.worst_change << " (" << c.iterations << " iterations/step); 0.8: E_end / E0 = "
                                           << d.E_end / d.E0 << ", W_num / E0 = " << d.W_num / d.E0 << " (" << d.iterations
                                           << " iterations/step)");
  CHECK(c.W_drive == 0.0);
  CHECK(c.W_num == 0.0);
  CHECK(c.worst_change < 1e-10);
  CHECK(d.worst_growth < 1e-12);
  CHECK(std::abs(d.E0 - d.E_end - d.W_num) < 1e-10 * d.E0);
}

/// The reverse-spaghetti beam and motion (examples/reverse-spaghetti.toml, section 6.1.1) with 8
/// elements and Yuh & Young damping, carrying 10 g and 1e-6 kg m^2 at the tip, released from
/// the static deflection under a 0.28 N tip load, to t = 0.4 s; the tip deflection at the 4 ms grid.
std::vector<double> tip_body_history(TimeScheme scheme, double dt) {
  SlidingBeamOptions opt;
  opt.elements = 8;
  opt.damping = SlidingDamping::YuhYoung;
  opt.tip_mass = 0.01;
  opt.tip_rotary_inertia = 1e-6;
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

TEST_CASE("sliding EC with a tip body: the same solution as Newmark's trapezoidal rule as dt -> 0", "[sliding][energy-conserving][tip]") {
  // An independent scheme on the same equations (Newmark's residual form with add_tip_body):
  // in the linear limit both are the midpoint rule (derivation sections 6 and 10: the body's
  // mass is constant), so their difference falls faster than either one's own error
  // (measured 2.8e-5, 2.0e-6, 1.7e-7 m of a 9.8 mm response: 14.2 and 11.4 per halving).
  const double dts[3] = {4e-3, 2e-3, 1e-3};
  double d[3], tip = 0.0;
  for (int k = 0; k < 3; ++k) {
    const std::vector<double> ec = tip_body_history(TimeScheme::EnergyConserving, dts[k]), nm = tip_body_history(TimeScheme::Newmark, dts[k]);
    REQUIRE(ec.size() == nm.size());
    d[k] = 0.0;
    for (std::size_t i = 0; i < ec.size(); ++i) {
      d[k] = std::max(d[k], std::abs(ec[i] - nm[i]));
      tip = std::max(tip, std::abs(nm[i]));
    }
  }
  INFO("max |tip| " << tip << "; max |EC - Newmark| " << d[0] << ", " << d[1] << ", " << d[2] << " (ratios " << d[0] / d[1] << ", "
                    << d[1] / d[2] << ")");
  CHECK(tip > 5e-3);
  CHECK(d[2] < 1e-3 * tip);
  CHECK(d[0] / d[1] > 3.4);  // at least second order (dt^2: 4 per halving)
  CHECK(d[1] / d[2] > 3.4);
}

}  // namespace sliding_energy_decaying_test
