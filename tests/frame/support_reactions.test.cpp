// Support reactions of planar frames ([output] reactions = true, BeamSystem2D::support_reactions).
// Expected values: the elastica's root moment (Mattiasson 1981, tests/REFERENCES.md), the
// exact end moment, and Newton's second law for a lumped-mass beam computed from the nodal
// masses and accelerations alone (not from the system's residual).
#include <catch2/catch.hpp>
#include <cmath>

#include "slidebeam/frame/frame_dynamics.hpp"
#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

CaseSpec example_with(const char* name, std::initializer_list<const char*> sets) {
  std::vector<CaseOverride> ov;
  for (const char* s : sets) ov.push_back(parse_override(s));
  return parse_case_with_overrides(example_text(name), name, ov);
}

double column(const RunOutcome& r, const char* name) { return r.table.rows.back()[r.table.column(name)]; }

}  // namespace

TEST_CASE("reactions: the columns are named by the supported nodes and are opt-in", "[frame][reactions]") {
  const CaseSpec plain = example_with("tip-load", {});
  CHECK(result_columns(plain) == std::vector<std::string>{"load_factor", "tip_u1", "tip_u2", "tip_theta", "iterations"});
  const CaseSpec with = example_with("tip-load", {"output.reactions=true"});
  CHECK(result_columns(with) ==
        std::vector<std::string>{"load_factor", "tip_u1", "tip_u2", "tip_theta", "iterations", "r0_f1", "r0_f2", "r0_moment"});
  CHECK_THROWS_AS(example_with("tip-load", {"output.reactions=1"}), InputError);
}

TEST_CASE("reactions: the clamp of the tip-loaded elastica carries the load and the root moment", "[frame][reactions]") {
  // P = 10 EI/L^2 upward at the tip. The clamp carries -P and the root moment -P x_tip;
  // discrete equilibrium holds to the Newton tolerance at any mesh (co-rotational internal
  // forces are self-equilibrated). Against the inextensible elastica, x_tip/L = 1 - u/L =
  // 0.44500440225 (tests/REFERENCES.md, solved there by shooting at 30 digits); A = 1e4 in^2
  // makes the axial strain 8e-9. Measured -r0_moment/(P L) - 0.44500440225: 9.3e-7, 5.8e-8,
  // 4.5e-9, 1.2e-9 at 16, 32, 64, 128 elements (fourth order down to the extensibility floor),
  // so 2e-8 relative at 64 elements.
  const double P = 833.33333333333333, L = 100.0;
  for (const char* n : {"16", "64"}) {
    const std::string mesh = std::string("mesh.elements=") + n;
    const RunOutcome r = run_case(example_with("tip-load", {"output.reactions=true", "section.A=1e4", mesh.c_str()}));
    INFO(n << " elements: " << r.message);
    REQUIRE(r.completed);
    const double x_tip = L + column(r, "tip_u1");
    CHECK(column(r, "r0_f1") == Approx(0.0).margin(1e-7 * P));
    CHECK(column(r, "r0_f2") == Approx(-P).epsilon(1e-10));
    CHECK(column(r, "r0_moment") == Approx(-P * x_tip).epsilon(1e-10));  // moment equilibrium about the root
    if (std::string(n) == "64") CHECK(-column(r, "r0_moment") / (P * L) == Approx(0.44500440225).epsilon(2e-8));
  }
}

TEST_CASE("reactions: the end moment that rolls the cantilever into a circle is carried by the clamp", "[frame][reactions]") {
  const double M = 52359.877559829887;  // 2 pi EI / L
  const RunOutcome r = run_case(example_with("end-moment", {"output.reactions=true"}));
  REQUIRE(r.completed);
  CHECK(column(r, "r0_f1") == Approx(0.0).margin(1e-8 * M / 100.0));
  CHECK(column(r, "r0_f2") == Approx(0.0).margin(1e-8 * M / 100.0));
  CHECK(column(r, "r0_moment") == Approx(-M).epsilon(1e-10));
}

TEST_CASE("reactions: in dynamics the clamp force is the rate of momentum minus the loads (lumped mass)", "[frame][reactions][dynamics]") {
  // The damped cantilever without its dampers, lumped mass, with gravity, Newmark: at every state
  // sum_i m_i a_i = r + P + sum_i m_i g (forces) and sum_i x_i x m_i a_i = r_M + x_tip x P
  // + sum_i x_i x m_i g - sum_i J_i theta_i'' (moments about the root), with m_i the nodal masses
  // rho A h / 2 per element end and J_i the lumped rotary inertias: Newton's and Euler's laws
  // for the lumped masses, independent of the beam's internal forces.
  std::string text = example_text("damped-cantilever");
  text = text.substr(0, text.find("[[springs]]")) + "[mass]\nmodel = \"lumped\"\n[gravity]\nacceleration = [0.0, -386.1]\n" +
         text.substr(text.find("[analysis]"));
  CaseSpec c = parse_case(text, "damped-cantilever-lumped");
  // Newmark: its equations hold at the step's end state (generalized-alpha's at an
  // intermediate one, where the end state's reactions would not balance).
  c.frame().dyn.settings.scheme = TimeScheme::Newmark;
  c.frame().dyn.settings.t_end = 0.05;
  c.frame().dyn.settings.store_states = true;
  BeamSystem2D system(build_model(c));
  const int n_el = c.frame().num_nodes() - 1;
  const double h = 100.0 / n_el, rhoA = 7.3e-4 * 25.0, P = 156250.0, g = -386.1;
  std::vector<DynamicState> states;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  const DynamicResult res = run_frame_dynamics(system, c.frame().dyn.settings, zero, zero, [&](const DynamicState& s) { states.push_back(s); });
  REQUIRE(res.completed);
  REQUIRE(states.size() > 10);
  double worst_force = 0.0, worst_moment = 0.0;
  for (const auto& s : states) {
    const Eigen::VectorXd u = system.expand(s.u), a = system.expand(s.a);
    const Eigen::VectorXd r = system.support_reactions(s.t, s.u, s.v, s.a, true);
    Eigen::Vector2d momentum_rate = Eigen::Vector2d::Zero(), weight = Eigen::Vector2d::Zero();
    double moment_rate = 0.0, weight_moment = 0.0;
    for (int i = 0; i <= n_el; ++i) {
      const double m = rhoA * h * ((i == 0 || i == n_el) ? 0.5 : 1.0);
      const Eigen::Vector2d x(i * h + u[3 * i], u[3 * i + 1]), ai(a[3 * i], a[3 * i + 1]);
      momentum_rate += m * ai;
      const double J = system.beams()[0].lumped_rotary_inertia() * ((i == 0 || i == n_el) ? 1.0 : 2.0);
      moment_rate += m * (x.x() * ai.y() - x.y() * ai.x()) + J * a[3 * i + 2];
      weight += Eigen::Vector2d(0.0, m * g);
      weight_moment += m * g * x.x();
    }
    const Eigen::Vector2d x_tip(100.0 + u[3 * n_el], u[3 * n_el + 1]);
    const Eigen::Vector2d force_sum = Eigen::Vector2d(r[0], r[1]) + Eigen::Vector2d(0.0, P) + weight;
    const double moment_sum = r[2] + x_tip.x() * P + weight_moment;
    worst_force = std::max(worst_force, (force_sum - momentum_rate).norm() / P);
    worst_moment = std::max(worst_moment, std::abs(moment_sum - moment_rate) / (P * 100.0));
  }
  INFO("worst relative force defect " << worst_force << ", moment defect " << worst_moment);
  CHECK(worst_force < 1e-8);
  CHECK(worst_moment < 1e-8);
}
