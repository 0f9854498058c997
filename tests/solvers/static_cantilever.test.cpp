// Static verification of the co-rotational beam against exact elastica solutions
// (tests/REFERENCES.md, "Statics of the cantilever elastica"). Tolerances come from
// the mesh-convergence study below (printed with -s): both strain measures converge at
// second order in the element size, so the error at n elements is bounded by the change
// from n/2 to n elements; EA = 1e9 EI/L^2 keeps the axial-strain (extensibility) error,
// absent from the inextensible references, near 2e-9.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "reference/elastica.hpp"
#include "solvers/cantilever_fixture.hpp"

using namespace slidebeam;
using namespace slidebeam::testing;

namespace {
const char* name(StrainMeasure m) { return m == StrainMeasure::Engineering ? "CESM" : "CGSM"; }
double order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }
}  // namespace

TEST_CASE("end moment: the beam rolls up through a = 2 pi and a = 4 pi", "[static][end-moment]") {
  // Exact: the beam bends into an arc of radius EI/M; at a = 2 pi k the tip is back at the
  // root with rotation a (tests/REFERENCES.md, end moment). 20 increments = steps of pi/5 or 2 pi/5.
  for (auto m : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange})
    for (double a : {2 * M_PI, 4 * M_PI})
      for (int n : {4, 8, 16, 32}) {
        const TipState t = solve_cantilever(n, m, 0, 0, a, 20);
        INFO(name(m) << " a=" << a << " n=" << n);
        REQUIRE(t.completed);
        CHECK(std::abs(t.x) < 1e-12);
        CHECK(std::abs(t.y) < 1e-12);
        CHECK(t.theta == Approx(a).epsilon(1e-12));
      }
}

TEST_CASE("end moment: tip error vs the exact arc, second order (CESM) and fourth order (CGSM)", "[static][end-moment]") {
  // At a = 2 pi the closed polygon hides the discretisation error; measure it at
  // a = pi/2, pi, 3 pi/2 (exact tip L sin(a)/a, L (1 - cos a)/a). CESM keeps every chord
  // at its initial length (P = 0), so the nodes form the midpoint-rule polygon of the arc:
  // error ~ a^2 L / (24 n^2), second order. CGSM's effective strain (2.1.111) includes the
  // curvature term, which shortens each chord towards the arc's chord 2R sin(a/2n): the
  // measured order is 4 (a finding of this study, observed for 4..32 elements).
  for (auto m : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange})
    for (double a : {M_PI / 2, M_PI, 1.5 * M_PI}) {
      const auto exact = reference::cantilever_end_moment(a);
      double err[4];
      const int ns[4] = {4, 8, 16, 32};
      for (int i = 0; i < 4; ++i) {
        const TipState t = solve_cantilever(ns[i], m, 0, 0, a, 10);
        REQUIRE(t.completed);
        err[i] = std::hypot(t.x - exact.x, t.y - exact.y);
        WARN(name(m) << " a=" << a << " n=" << ns[i] << " tip error " << err[i]);
      }
      const double expected_order = m == StrainMeasure::Engineering ? 2.0 : 4.0;
      for (int i = 0; i < 3; ++i) {
        INFO(name(m) << " a=" << a << " n=" << ns[i] << "->" << ns[i + 1]);
        CHECK(order(err[i], err[i + 1]) == Approx(expected_order).margin(0.12));
      }
      // Measured at 32 elements: CESM <= 2.8e-4 L, CGSM <= 2.0e-7 L.
      CHECK(err[3] < (m == StrainMeasure::Engineering ? 3e-4 : 3e-7));
    }
}

TEST_CASE("tip load: CGSM matches the elastica table, CESM converges to it", "[static][tip-load]") {
  // tests/REFERENCES.md, transverse dead tip load (Mattiasson 1981, recomputed), k = PL^2/EI.
  struct Row { double k, v, u, theta; };
  const Row table[] = {{1, 0.30172077, 0.05643324, 0.46135195},
                       {2, 0.49345748, 0.16064172, 0.78174983},
                       {5, 0.71379152, 0.38762836, 1.21536811},
                       {10, 0.81060902, 0.55499559, 1.43028553}};
  for (const Row& r : table) {
    INFO("k=" << r.k);
    // The independent reference helper reproduces the table (it is what the tests
    // below compare against at more digits). The table's digits are truncated, not
    // rounded: e.g. theta(k=5) = 1.2153681176 and theta(k=10) = 1.4302855388 (shooting
    // with RK4 here and, independently, a Python RK4 shooting script), so it is matched to
    // one unit of its 8th digit, 1e-8.
    const auto ref = reference::cantilever_dead_tip_load(0.0, r.k);
    CHECK(std::abs(ref.y - r.v) < 1e-8);
    CHECK(std::abs((1 - ref.x) - r.u) < 1e-8);
    CHECK(std::abs(ref.theta - r.theta) < 1e-8);

    const TipState c64 = solve_cantilever(64, StrainMeasure::GreenLagrange, 0, r.k, 0, 10, NewtonMethod::Full);
    const TipState c32 = solve_cantilever(32, StrainMeasure::GreenLagrange, 0, r.k, 0, 10, NewtonMethod::Full);
    REQUIRE(c64.completed);
    REQUIRE(c32.completed);
    // Convergence study (n = 32 -> 64 changes are <= 7e-8): error bound 5e-8 at n = 64.
    CHECK(std::abs(c64.y - ref.y) < 5e-8);
    CHECK(std::abs(c64.x - ref.x) < 5e-8);
    CHECK(std::abs(c64.theta - ref.theta) < 5e-8);
    // ... and is still converging: halving the elements cuts the error at least 3x.
    CHECK(std::hypot(c64.x - ref.x, c64.y - ref.y) < std::hypot(c32.x - ref.x, c32.y - ref.y) / 3);

    // The dissertation's observation (section 2.1.3.3): on coarse meshes (2 and 4
    // elements) CGSM is markedly more accurate than CESM.
    for (int n : {2, 4}) {
      const TipState e = solve_cantilever(n, StrainMeasure::Engineering, 0, r.k, 0, 10);
      const TipState g = solve_cantilever(n, StrainMeasure::GreenLagrange, 0, r.k, 0, 10);
      REQUIRE(e.completed);
      REQUIRE(g.completed);
      const double err_e = std::hypot(e.x - ref.x, e.y - ref.y), err_g = std::hypot(g.x - ref.x, g.y - ref.y);
      WARN("k=" << r.k << " n=" << n << " tip error CESM " << err_e << " CGSM " << err_g);
      CHECK(err_g < 0.5 * err_e);
    }
    // CESM converges to the same answer at second order.
    const TipState e16 = solve_cantilever(16, StrainMeasure::Engineering, 0, r.k, 0, 10);
    const TipState e32 = solve_cantilever(32, StrainMeasure::Engineering, 0, r.k, 0, 10);
    const double o = order(std::abs(e16.y - ref.y), std::abs(e32.y - ref.y));
    CHECK(o == Approx(2.0).margin(0.1));
  }
}

TEST_CASE("tip load: modified Newton reaches the same equilibrium with more iterations", "[static][tip-load]") {
  // A slender but not extreme section, EA L^2/EI = 1.2e5 (a square section with L/h = 100):
  // the tangent of the last converged state lacks the membrane coupling a large EA makes
  // dominant, so modified Newton needs moderate axial stiffness (with EA L^2/EI = 1e9 it
  // diverges, as the method must; full Newton does not).
  const double EA = 1.2e5;
  const TipState full = solve_cantilever(16, StrainMeasure::GreenLagrange, 0, 2.0, 0, 10, NewtonMethod::Full, 30, EA);
  const TipState mod = solve_cantilever(16, StrainMeasure::GreenLagrange, 0, 2.0, 0, 10, NewtonMethod::Modified, 5000, EA);
  REQUIRE(full.completed);
  REQUIRE(mod.completed);
  CHECK(std::abs(mod.y - full.y) < 1e-9);
  CHECK(std::abs(mod.theta - full.theta) < 1e-9);
  CHECK(mod.iterations > full.iterations);
}

TEST_CASE("post-buckling: axial tip load with a 0.1 % transverse perturbation", "[static][post-buckling]") {
  // The dissertation's set-up (section 2.1.3.3): compressive tip load P > P_cr = pi^2 EI/(4 L^2)
  // with a transverse tip load of 0.1 % of P. Reference: the perturbed elastica solved by
  // shooting (tests/reference/elastica.hpp), an independent method; the unperturbed closed
  // form (elliptic integrals) is close to it.
  for (double k : {3.0, 5.0, 10.0}) {
    INFO("k=" << k << " (P/Pcr=" << k / (M_PI * M_PI / 4) << ")");
    const auto ref = reference::cantilever_dead_tip_load(-k, 1e-3 * k);
    const TipState t = solve_cantilever(64, StrainMeasure::GreenLagrange, -k, 1e-3 * k, 0, 40);
    REQUIRE(t.completed);
    CHECK(std::abs(t.x - ref.x) < 2e-7);
    CHECK(std::abs(t.y - ref.y) < 2e-7);
    CHECK(std::abs(t.theta - ref.theta) < 2e-7);
    const auto pure = reference::cantilever_axial_postbuckling_exact(k);
    CHECK(std::abs(t.theta - pure.theta) < 0.05 * pure.theta);  // 0.1 % perturbation: a nearby branch
  }
}

TEST_CASE("static band assembly (tangent straight into the band LDL^T storage): bitwise the sparse path", "[static][band]") {
  // StaticSettings::band_assembly on (default) against off on the same model: the same sums
  // in the same order and the same factorization, so every converged state and iteration
  // count is the same to the bit. Co-rotational tip load (full and modified Newton), a run
  // whose large increments are cut back (the band refilled after a failed Newton), an
  // updated Lagrangian mesh (path-dependent element state) and ground springs (1-DOF
  // elements off the chain).
  for (int variant = 0; variant < 4; ++variant) {
    StaticResult r[2];
    for (int band = 0; band < 2; ++band) {
      Model2D model;
      BeamSection2D section = unit_section();
      section.A = 1e4;
      const BeamFormulation f = variant == 3 ? BeamFormulation::UpdatedLagrangian : BeamFormulation::Corotational;
      const auto ids = model.add_straight_beam({0, 0}, {1, 0}, 12, section, StrainMeasure::GreenLagrange, f);
      model.clamp(ids.front());
      model.add_load(ids.back(), U2, 3.0);
      model.add_load(ids.back(), THETA, variant == 3 ? 0.5 : 1.0);
      model.add_spring(ids[6], U2, 2.0);
      BeamSystem2D system(model);
      StaticSettings s;
      s.increments = variant == 2 ? 2 : 10;
      s.newton.method = variant == 1 ? NewtonMethod::Modified : NewtonMethod::Full;
      s.newton.max_iterations = variant == 2 ? 5 : (variant == 1 ? 200 : 30);
      s.max_cutbacks = 8;
      s.band_assembly = band == 1;
      r[band] = solve_static(system, s);
    }
    INFO("variant " << variant);
    REQUIRE(r[0].completed);
    REQUIRE(r[1].completed);
    CHECK_FALSE(r[0].band_assembly);
    CHECK(r[1].band_assembly);
    REQUIRE(r[0].steps.size() == r[1].steps.size());
    for (std::size_t k = 0; k < r[0].steps.size(); ++k) {
      CHECK(r[0].steps[k].iterations == r[1].steps[k].iterations);
      CHECK(r[0].steps[k].load_factor == r[1].steps[k].load_factor);
      CHECK(std::memcmp(r[0].steps[k].u.data(), r[1].steps[k].u.data(), sizeof(double) * r[0].steps[k].u.size()) == 0);
    }
    if (variant == 2) CHECK(r[1].steps.size() > 3);  // cutbacks happened (2 nominal increments)
  }
}
