// Path following in statics: Crisfield's arc-length method (solvers/arc_length.hpp) through
// the limit points of a snap-through truss, against its exact equilibrium curve; and the
// load-control branch check (StaticSettings::branch_check) on the post-buckled cantilever,
// against the perturbed elastica (tests/reference/elastica.hpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "reference/elastica.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/arc_length.hpp"
#include "solvers/cantilever_fixture.hpp"

using namespace slidebeam;

namespace arc_length_test {

// The shallow two-bar truss of section 2.2.2.4 (examples/snap-through.toml without the
// spring): support at (0, 0), loaded node at (S, Y0), S = sqrt(99), Y0 = 1, L = 10,
// EA = L^3, horizontal motion fixed. Green strain (2 Y0 w + w^2) / (2 L^2) gives the exact
// equilibrium P(w) = EA / (2 L^3) w (w + Y0) (w + 2 Y0) = w (w + 1) (w + 2) / 2, with limit
// points at w = -1 +- 1/sqrt(3), P = -+ 1 / (3 sqrt(3)).
constexpr double kLoad = -0.3;  // downward, beyond the limit load 0.19245
double truss_equilibrium_load(double w) { return 0.5 * w * (w + 1.0) * (w + 2.0); }

Model2D snap_truss() {
  Model2D m;
  const int support = m.add_node(0.0, 0.0);
  const int apex = m.add_node(std::sqrt(99.0), 1.0);
  const int dummy = m.add_node(-1.0, 0.0);
  BeamSection2D s;
  s.E = 1.0;
  s.A = 1.0;
  s.I = 1.0;
  m.add_beam(support, dummy, s, StrainMeasure::Engineering);  // case files need a beam; both ends fixed
  m.clamp(support);
  m.clamp(dummy);
  m.fix(apex, U1);
  m.fix(apex, THETA);
  m.add_truss(support, apex, 1000.0, 1.0);
  m.add_load(apex, U2, kLoad);
  return m;
}

// The root of P(w) = kLoad beyond the second limit point (w < -2), by Newton on the cubic.
double far_branch_root() {
  double w = -2.5;
  for (int k = 0; k < 60; ++k) w -= (truss_equilibrium_load(w) - kLoad) / (1.0 + 3.0 * w + 1.5 * w * w);
  return w;
}

}  // namespace arc_length_test

TEST_CASE("arc length: the snap-through truss follows its exact curve through both limit points", "[static][arc-length]") {
  using namespace arc_length_test;
  const Model2D model = snap_truss();
  BeamSystem2D system(model);
  StaticSettings s;
  s.control = StaticControl::ArcLength;
  s.increments = 10;
  const StaticResult r = solve_arc_length(system, s);
  INFO(r.message);
  REQUIRE(r.completed);
  const int eq = system.dofs().equation(system.dofs().index(1, U2));
  REQUIRE(eq >= 0);
  double lambda_max = 0.0, lambda_min = 0.0;
  bool passed_second_limit = false;
  for (const StaticStep& st : r.steps) {
    const double w = st.u[eq];
    // Every state lies on the exact curve (Newton tolerance: 1e-14 relative energy, ||R|| <= 1e-6 |lambda q|).
    CHECK(truss_equilibrium_load(w) == Approx(st.load_factor * kLoad).margin(1e-12));
    if (w > -2.0) lambda_max = std::max(lambda_max, st.load_factor);  // before the curve's return to P = 0 at w = -2
    lambda_min = std::min(lambda_min, st.load_factor);
    passed_second_limit = passed_second_limit || w < -1.0 - 1.0 / std::sqrt(3.0);
  }
  const double lambda_limit = 1.0 / (3.0 * std::sqrt(3.0)) / std::abs(kLoad);  // 0.6415
  CHECK(lambda_max <= lambda_limit * (1 + 1e-12));
  CHECK(lambda_max > 0.5 * lambda_limit);
  CHECK(lambda_min < 0.0);  // the load reverses: only between the two limit points
  CHECK(passed_second_limit);
  CHECK(r.steps.back().load_factor == 1.0);
  CHECK(r.steps.back().u[eq] == Approx(far_branch_root()).epsilon(1e-12));
}

TEST_CASE("arc length: refuses loads it cannot scale and bad settings", "[static][arc-length]") {
  using namespace arc_length_test;
  Model2D model = snap_truss();
  BeamSystem2D system(model);
  StaticSettings s;
  s.control = StaticControl::ArcLength;
  s.arc_length = -1.0;
  CHECK_THROWS_WITH(solve_arc_length(system, s), Catch::Contains("analysis.arc_length"));
  s.arc_length = 0.0;
  s.final_load_factor = 0.0;
  CHECK_THROWS_WITH(solve_arc_length(system, s), Catch::Contains("analysis.load_factor"));

  Model2D unloaded;
  BeamSection2D sec = testing::unit_section();
  const auto ids = unloaded.add_straight_beam({0, 0}, {1, 0}, 2, sec, StrainMeasure::Engineering);
  unloaded.clamp(ids.front());
  BeamSystem2D none(unloaded);
  s.final_load_factor = 1.0;
  CHECK_THROWS_WITH(solve_arc_length(none, s), Catch::Contains("needs loads that the load factor scales"));

  Model2D quadratic = snap_truss();
  quadratic.add_load(1, U2, 0.01, [](double l) { return l * l; });
  BeamSystem2D q(quadratic);
  CHECK_THROWS_WITH(solve_arc_length(q, s), Catch::Contains("proportional to the load factor"));
}

namespace arc_length_test {
// The post-buckled cantilever of section 2.1.3.3 (examples/post-buckling.toml): L = 100 in,
// E = 1e7 psi, A = 1 in^2, I = 1/12 in^4, axial compression P = 5 EI / L^2 (2.03 times
// Euler's pi^2 EI / (4 L^2)) and a transverse perturbation of 0.1 % of it, 16 CGSM elements.
constexpr double kLength = 100.0, kEI = 1e7 / 12.0;
constexpr double kAxial = -5.0 * kEI / (kLength * kLength), kTransverse = -1e-3 * kAxial;
struct Tip {
  double x, y;  // of L
  StaticResult result;
};
Tip post_buckling(int increments, bool branch_check, int max_cutbacks, StaticControl control = StaticControl::Load) {
  Model2D model;
  BeamSection2D section;
  section.E = 1e7;
  section.A = 1.0;
  section.I = 1.0 / 12.0;
  const auto ids = model.add_straight_beam({0, 0}, {kLength, 0}, 16, section, StrainMeasure::GreenLagrange);
  model.clamp(ids.front());
  model.add_load(ids.back(), U1, kAxial);
  model.add_load(ids.back(), U2, kTransverse);
  BeamSystem2D system(model);
  StaticSettings s;
  s.increments = increments;
  s.branch_check = branch_check;
  s.max_cutbacks = max_cutbacks;
  s.control = control;
  const double scale = std::hypot(kAxial, kTransverse);
  StaticResult r = control == StaticControl::ArcLength ? solve_arc_length(system, s)
                                                        : solve_static(system, s, {}, [&](double l) { return std::abs(l) * scale; });
  const Eigen::VectorXd u = system.expand(r.steps.back().u);
  const int i = system.dofs().index(ids.back(), 0);
  return {1.0 + u[i] / kLength, u[i + 1] / kLength, std::move(r)};
}
}  // namespace arc_length_test

TEST_CASE("branch check: four load increments follow the imperfection past the bifurcation", "[static][branch-check]") {
  using namespace arc_length_test;
  // The perturbed elastica (the branch continuously connected to the imperfect path):
  // tip (0.0599, +0.7953) of L; 16 elements are within 3e-4 of it (the 40-increment run below;
  // the axial strain P/EA = 4e-5 is below that).
  const auto exact = reference::cantilever_dead_tip_load(-5.0, 5e-3);  // k = P L^2 / EI
  REQUIRE(exact.y > 0.79);
  const Tip fine = post_buckling(40, true, 10);
  REQUIRE(fine.result.completed);
  CHECK(fine.result.warnings.empty());
  CHECK(std::hypot(fine.x - exact.x, fine.y - exact.y) < 3e-4);

  // Without the check, 4 increments land on the mirror image (the dissertation's 4
  // increments; docs/dissertation-verdicts.md): a completed run on the wrong side.
  const Tip unchecked = post_buckling(4, false, 10);
  REQUIRE(unchecked.result.completed);
  CHECK(unchecked.y == Approx(-fine.y).epsilon(1e-3));

  // With it, the jumping increment is cut back until the path stays on the imperfection's side,
  // and the end state is the 40-increment one (the same equilibrium, to Newton's tolerance).
  const Tip checked = post_buckling(4, true, 10);
  REQUIRE(checked.result.completed);
  CHECK(checked.result.warnings.empty());
  CHECK(checked.result.converged_states > 5);  // sub-steps were taken
  CHECK(checked.x == Approx(fine.x).margin(1e-9));
  CHECK(checked.y == Approx(fine.y).margin(1e-9));

  // No cutback allowed: the jump is kept, and said.
  const Tip warned = post_buckling(4, true, 0);
  REQUIRE(warned.result.completed);
  REQUIRE(warned.result.warnings.size() >= 1);
  CHECK_THAT(warned.result.warnings.front(), Catch::Contains("another equilibrium branch") && Catch::Contains("load factor 0.5"));
  CHECK(warned.y < 0.0);
}

TEST_CASE("arc length: the post-buckled cantilever reaches the perturbed elastica", "[static][arc-length]") {
  using namespace arc_length_test;
  const Tip fine = post_buckling(40, true, 10);
  const Tip arc = post_buckling(40, true, 10, StaticControl::ArcLength);
  INFO(arc.result.message);
  REQUIRE(arc.result.completed);
  CHECK(arc.result.steps.back().load_factor == 1.0);
  CHECK(arc.x == Approx(fine.x).margin(1e-9));
  CHECK(arc.y == Approx(fine.y).margin(1e-9));
  CHECK(arc.y > 0.0);
}

TEST_CASE("arc length: the tip-loaded cantilever ends on the elastica, as load control does", "[static][arc-length]") {
  // k = P L^2 / EI = 10: no limit point; the arc-length path must land on lambda = 1 exactly
  // and on the same equilibrium as load control (cantilever_fixture.hpp), both within the
  // 16-element discretisation error of the exact elastica.
  Model2D model;
  const auto ids = model.add_straight_beam({0, 0}, {1, 0}, 16, testing::unit_section(), StrainMeasure::Engineering);
  model.clamp(ids.front());
  model.add_load(ids.back(), U2, 10.0);
  BeamSystem2D system(model);
  StaticSettings s;
  s.control = StaticControl::ArcLength;
  const StaticResult r = solve_arc_length(system, s);
  REQUIRE(r.completed);
  CHECK(r.steps.back().load_factor == 1.0);
  const Eigen::VectorXd u = system.expand(r.steps.back().u);
  const int i = system.dofs().index(ids.back(), 0);
  const testing::TipState load = testing::solve_cantilever(16, StrainMeasure::Engineering, 0.0, 10.0, 0.0, 10);
  CHECK(1.0 + u[i] == Approx(load.x).margin(1e-10));
  CHECK(u[i + 1] == Approx(load.y).margin(1e-10));
  const auto exact = reference::cantilever_dead_tip_load(0.0, 10.0);
  CHECK(std::hypot(1.0 + u[i] - exact.x, u[i + 1] - exact.y) < 2e-3);
}
