// The channel's reaction on the beam at the exit ([output] reactions = true: exit_f1, exit_f2,
// exit_moment; SlidingBeamSystem::exit_reaction). Expected values: statics of the whole free
// part — the forces exactly (co-rotational internal forces are self-equilibrated, the
// consistent weight of an element is rho A lo g), the root moment from linear beam theory at
// a deflection of 1e-5 L (its nonlinear part is O((w/L)^2) relative).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/sliding/mode_shape_start.hpp"
#include "slidebeam/sliding/preload.hpp"
#include "slidebeam/solvers/time_integration.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::test;

namespace {

SlidingBeamSystem<SlidingCorotationalBeam2D> frozen(const Eigen::Vector2d& g, double tip_mass) {
  const BeamSection2D s = spaghetti_section();
  SlidingBeamOptions o;
  o.elements = 8;
  o.tip_mass = tip_mass;
  return SlidingBeamSystem<SlidingCorotationalBeam2D>(SlidingCorotationalBeam2D(s, StrainMeasure::GreenLagrange, g), AxialMotion::constant(kStripL0), o);
}

}  // namespace

TEST_CASE("exit reaction: the channel carries the weight, the tip body and the tip load, and their moment", "[sliding][reactions]") {
  const double rhoA = kRho * kA, m = 0.05, g2 = -1e-3, P2 = 1e-5;
  auto sys = frozen(Eigen::Vector2d(0.0, g2), m);
  SlidingTipLoad load;
  load.f2 = P2;
  const Eigen::VectorXd u = static_preload_state(sys, 0.0, load, 1, NewtonSettings{});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(u.size());
  // the static state under the preload: the run's loads are the system's (none), so add P2 by hand
  const Eigen::Vector3d r = sys.exit_reaction(0.0, u, zero, zero);
  const double W = (rhoA * kStripL0 + m) * g2;
  CHECK(r[0] == Approx(0.0).margin(1e-12 * std::abs(W)));
  CHECK(r[1] + P2 == Approx(-W).epsilon(1e-10));
  CHECK(r[2] + P2 * kStripL0 == Approx(-(rhoA * g2 * kStripL0 * kStripL0 / 2.0 + m * g2 * kStripL0)).epsilon(1e-8));
}

TEST_CASE("exit reaction: axial gravity and an axial tip load are carried exactly at a large deflection", "[sliding][reactions]") {
  // 5 cm tip deflection (10 % of L): the axial and transverse force sums stay exact.
  const double rhoA = kRho * kA, m = 0.02, g1 = -9.81 * 0.5, g2 = -9.81 * std::sqrt(3.0) / 2.0, P1 = -0.3, P2 = 2.0;
  auto sys = frozen(Eigen::Vector2d(g1, g2), m);
  SlidingTipLoad load;
  load.f1 = P1;
  load.f2 = P2;
  const Eigen::VectorXd u = static_preload_state(sys, 0.0, load, 10, NewtonSettings{});
  REQUIRE(std::abs(sys.full(u)[sys.dofs().index(8, 1)]) > 0.04);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(u.size());
  const Eigen::Vector3d r = sys.exit_reaction(0.0, u, zero, zero);
  CHECK(r[0] + P1 == Approx(-(rhoA * kStripL0 + m) * g1).epsilon(1e-9));
  CHECK(r[1] + P2 == Approx(-(rhoA * kStripL0 + m) * g2).epsilon(1e-9));
}

TEST_CASE("exit reaction: the columns of a case with [output] reactions = true", "[sliding][reactions][io]") {
  const std::string text = R"(
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "constant"
L0 = 0.5
[sliding]
elements = 8
gravity = [0.0, -9.81]
[damping]
kind = "none"
[analysis]
t_end = 0.002
dt = 0.001
[output]
reactions = true
)";
  const io::RunOutcome r = io::run_case(io::parse_case(text));
  REQUIRE(r.completed);
  const auto& cols = r.table.columns;
  REQUIRE(cols.size() >= 3);
  CHECK(std::vector<std::string>(cols.end() - 3, cols.end()) == std::vector<std::string>{"exit_f1", "exit_f2", "exit_moment"});
  // The values are exit_reaction's at each row's state (checked above); here only that the
  // rows carry them: finite, and a beam sagging under its weight bends the root.
  for (const auto& row : r.table.rows)
    for (int k = 1; k <= 3; ++k) CHECK(std::isfinite(row[row.size() - k]));
  CHECK(std::abs(r.table.rows.back()[r.table.column("exit_moment")]) > 0.0);
}

TEST_CASE("exit reaction: in vibration it is the rate of the free part's momentum minus its weight", "[sliding][reactions][dynamics]") {
  // A frozen beam under gravity swinging in its first mode (1 cm at the tip). The momentum of
  // the free part, P = sum over elements of dT_e/d(rigid velocity), is computed from the
  // element kinetic energies alone by polarization (T is quadratic in the rates: P.e =
  // [T(qd + e) - T(qd - e)] / 2 with e a unit rigid translation of both element nodes).
  // The trapezoidal rule advances v by h (a0 + a1)/2, so over each step the momentum
  // changes by h ((r0 + r1)/2 + W) up to the O(h^3) of the slowly turning co-rotational mass
  // (a central difference of P would not do: the unresolved axial modes make a alternate from
  // step to step). Measured: max |dP/h - (r0 + r1)/2 - W| = 9.7e-5 of max |r| at 2000 steps
  // per period and 3.7e-5 at 4000 (ratio 2.6: the defect falls with h, between first and
  // second order, the unresolved axial modes taking part), so 2e-4 and a ratio above 2.
  const double rhoA = kRho * kA, g2 = -9.81;
  auto sys = frozen(Eigen::Vector2d(0.0, g2), 0.0);
  const int n = sys.elements();
  const double T1 = 2.0 * M_PI / (1.875104068711961 * 1.875104068711961 * std::sqrt(kE * kI / (rhoA * std::pow(kStripL0, 4))));
  const AxialState frozen_state = sys.motion().at(0.0);
  auto momentum = [&](const DynamicState& st) {
    const Eigen::VectorXd q = sys.full(st.u), qd = sys.full(st.v);
    Eigen::Vector2d P = Eigen::Vector2d::Zero();
    for (int e = 1; e <= n; ++e) {
      const SlidingElementMotion m = SlidingElementMotion::at(frozen_state, e, n);
      const Eigen::Matrix<double, 6, 1> qe = q.segment<6>(3 * (e - 1)), ve = qd.segment<6>(3 * (e - 1));
      for (int c = 0; c < 2; ++c) {
        Eigen::Matrix<double, 6, 1> unit = Eigen::Matrix<double, 6, 1>::Zero();
        unit[c] = unit[3 + c] = 1.0;
        P[c] += 0.5 * (sys.element().kinetic_energy(m, qe, ve + unit) - sys.element().kinetic_energy(m, qe, ve - unit));
      }
    }
    return P;
  };
  auto reaction = [&](const DynamicState& st) {
    const Eigen::Vector3d r = sys.exit_reaction(st.t, st.u, st.v, st.a);
    return Eigen::Vector2d(r[0], r[1]);
  };
  const Eigen::Vector2d W(0.0, rhoA * kStripL0 * g2);
  const Eigen::VectorXd u0 = mode_shape_state(sys, 0.0, 1, 0.01);
  double defect[2] = {0.0, 0.0}, scale = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    TimeIntegrationSettings s;
    s.dt = T1 / (pass == 0 ? 2000.0 : 4000.0);
    s.t_end = 1.2 * T1;
    std::vector<DynamicState> states;
    REQUIRE(TimeIntegrator(sys, s).run(u0, Eigen::VectorXd::Zero(u0.size()), [&](const DynamicState& st) { states.push_back(st); }).completed);
    for (std::size_t i = 0; i + 1 < states.size(); ++i) {
      const Eigen::Vector2d dP = momentum(states[i + 1]) - momentum(states[i]);
      const Eigen::Vector2d r0 = reaction(states[i]), r1 = reaction(states[i + 1]);
      defect[pass] = std::max(defect[pass], (dP / s.dt - 0.5 * (r0 + r1) - W).norm());
      scale = std::max(scale, r1.norm());
    }
  }
  INFO("max |dP/h - (r0 + r1)/2 - W| = " << defect[0] << ", " << defect[1] << " N at 2000, 4000 steps per period; max |r| = " << scale << " N");
  CHECK(defect[0] < 2e-4 * scale);
  CHECK(defect[0] / defect[1] > 2.0);
}
