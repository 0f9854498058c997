// The planar updated Lagrangian beam through the planar system (BeamSystem2D commits the
// converged configuration to each element): against the elastica (tests/REFERENCES.md) and the
// co-rotational element on the same mesh, and its known failure for large end moments.
#include <catch2/catch.hpp>
#include <cmath>

#include "reference/elastica.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

using namespace slidebeam;

namespace {
Eigen::Vector3d solve(BeamFormulation f, int n, int increments, double fy, double m) {
  Model2D model;
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = 1e4;
  const auto ids = model.add_straight_beam({0, 0}, {1, 0}, n, s, StrainMeasure::GreenLagrange, f);
  model.clamp(ids.front());
  if (fy != 0) model.add_load(ids.back(), U2, fy);
  if (m != 0) model.add_load(ids.back(), THETA, m);
  BeamSystem2D sys(model);
  StaticSettings st;
  st.increments = increments;
  st.max_cutbacks = 6;
  const StaticResult r = solve_static(sys, st, {}, [&](double l) { return std::abs(l) * std::hypot(fy, m); });
  REQUIRE(r.completed);
  const Eigen::VectorXd u = sys.expand(r.steps.back().u);
  return Eigen::Vector3d(1 + u[3 * ids.back()], u[3 * ids.back() + 1], u[3 * ids.back() + 2]);
}
}  // namespace

TEST_CASE("UL in the planar system: tip load within its accuracy, co-rotational far better", "[static][ul]") {
  // 8 elements, 60 increments (the dissertation's set-up); the UL element's own tests measured
  // a v/L error of 2.0e-4 at k = 1 (docs/updated-lagrangian.md).
  const auto ref = reference::cantilever_dead_tip_load(0.0, 1.0);
  const Eigen::Vector3d ul = solve(BeamFormulation::UpdatedLagrangian, 8, 60, 1.0, 0.0);
  const Eigen::Vector3d cc = solve(BeamFormulation::Corotational, 8, 60, 1.0, 0.0);
  WARN("k=1 tip v/L: UL " << ul[1] << " CC " << cc[1] << " elastica " << ref.y);
  CHECK(std::abs(ul[1] - ref.y) < 5e-4 * ref.y);
  CHECK(std::abs(cc[1] - ref.y) < std::abs(ul[1] - ref.y));
}

TEST_CASE("UL in the planar system: a full-circle end moment is beyond UL (shown, not hidden)", "[static][ul]") {
  // ML/(2 pi EI) = 1: the co-rotational beam closes the circle, UL misses it by > 5 % of L
  // (dissertation section 2.1.1.7: UL fails for ML/2piEI >= 0.5; Crisfield 1990).
  const Eigen::Vector3d ul = solve(BeamFormulation::UpdatedLagrangian, 8, 60, 0.0, 2 * M_PI);
  const Eigen::Vector3d cc = solve(BeamFormulation::Corotational, 8, 60, 0.0, 2 * M_PI);
  WARN("a = 2 pi tip: UL (" << ul[0] << ", " << ul[1] << ", " << ul[2] << ") CC (" << cc[0] << ", " << cc[1] << ")");
  CHECK(std::hypot(cc[0], cc[1]) < 1e-10);
  CHECK(std::hypot(ul[0], ul[1]) > 0.05);
}

TEST_CASE("UL in the planar system: Rayleigh damping and rotary inertia are refused, not ignored", "[ul][validation]") {
  // ul_beam2d.hpp has no Rayleigh damping and one mass model (found: [damping] was silently
  // ignored by UL beams, docs/examples-dynamics.md); the co-rotational beam accepts both.
  BeamSection2D s;
  s.E = 1.0;
  s.A = 1e4;
  s.I = 1.0;
  s.rho = 1.0;
  for (auto f : {BeamFormulation::UpdatedLagrangian, BeamFormulation::Corotational}) {
    Model2D m;
    const auto ids = m.add_straight_beam({0, 0}, {1, 0}, 4, s, StrainMeasure::GreenLagrange, f);
    m.clamp(ids.front());
    m.set_rayleigh_damping(0.1, 0.0);
    if (f == BeamFormulation::UpdatedLagrangian)
      CHECK_THROWS_WITH(BeamSystem2D(m), Catch::Contains("damping: Rayleigh damping is not available for updated Lagrangian"));
    else
      CHECK_NOTHROW(BeamSystem2D(m));
    Model2D r;
    const auto jr = r.add_straight_beam({0, 0}, {1, 0}, 4, s, StrainMeasure::GreenLagrange, f);
    r.clamp(jr.front());
    r.set_mass_model(BeamMassModel::Conventional, true);
    if (f == BeamFormulation::UpdatedLagrangian)
      CHECK_THROWS_WITH(BeamSystem2D(r), Catch::Contains("mass.rotary_inertia"));
    else
      CHECK_NOTHROW(BeamSystem2D(r));
  }
}
