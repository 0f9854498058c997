// Modes of case files (io/case_modes.hpp, issue #18). References: beta_i L of the
// Euler-Bernoulli cantilever (Blevins 1979, table 8-1), omega_i = (beta_i L)^2
// sqrt(EI / (rho A L^4)); the prestressed column's omega_1^2 / omega_1^2(0) = 0.51964 at
// P = P_cr / 2 is this code's own converged value (the same at 8, 16 and 32 elements,
// tests/solvers/modal_analysis.test.cpp), checked here for the case path only.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "slidebeam/io/case_file.hpp"
#include "slidebeam/io/case_modes.hpp"
#include "slidebeam/io/case_overrides.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::test;

namespace {
const std::string kColumn = std::string(SLIDEBEAM_SOURCE_DIR) + "/tests/io/cases/column_modes.toml";
}  // namespace

TEST_CASE("case modes: a static frame case about its loaded and its undeformed state", "[modes][io]") {
  const io::CaseSpec c = io::load_case_file(kColumn);
  io::ModesOptions o;
  o.modal.count = 3;
  o.unloaded = true;
  const io::CaseModes free = io::case_modes(c, o);
  const double scale = std::sqrt(175.0 / (7850.0 * 1e-4));  // sqrt(EI / rho A), L = 1
  // 16 elements: the h^4 errors 1.3e-7, 5.1e-6 of the unit cantilever
  CHECK(free.modes.omega(0) / (kBeta1 * kBeta1 * scale) - 1.0 == Approx(0.0).margin(3e-7));
  CHECK(free.modes.omega(1) / (kBeta2 * kBeta2 * scale) - 1.0 == Approx(0.0).margin(1.1e-5));
  CHECK_THAT(free.state, Catch::Matchers::Contains("undeformed"));
  o.unloaded = false;
  const io::CaseModes loaded = io::case_modes(c, o);
  CHECK_THAT(loaded.state, Catch::Matchers::Contains("static equilibrium at load factor 1"));
  CHECK(loaded.modes.omega2[0] / free.modes.omega2[0] == Approx(0.51964).margin(2e-4));  // EA finite: 1e-5 shifts
  // nodal arrays: 17 nodes x (u1, u2, theta), clamped node 0, the column shortened under P
  REQUIRE(loaded.shapes.size() == 3);
  CHECK(loaded.shapes[0].rows() == 17);
  CHECK(loaded.shapes[0].row(0).norm() == 0.0);
  CHECK(loaded.nodes(16, 0) == 1.0);
  // -P L / EA to the strain's own size (1e-5: the Green-Lagrange axial force, measured 1.5e-5)
  CHECK(loaded.displacement(16, 0) == Approx(-215.89759627382972 / (210e9 * 1e-4)).epsilon(5e-5));
  // past the Euler load the first mode is reported unstable
  const io::CaseSpec over = io::load_case_file(kColumn, {io::parse_override("loads.0.force=[-500.0, 0.0]")});
  const io::CaseModes u = io::case_modes(over, o);
  CHECK(u.modes.stability[0] == ModeStability::Unstable);
  CHECK(u.modes.unstable_count() == 1);
}

TEST_CASE("case modes: a sliding case frozen at L(t) is the cantilever of that length", "[modes][io]") {
  const io::CaseSpec c = io::parse_case_with_overrides(
      R"(title = "frozen"
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "quadratic"
L0 = 0.5
V0 = 0.1
[sliding]
formulation = "cc"
elements = 16
[analysis]
t_end = 1.0
dt = 0.01
)",
      "frozen", {});
  io::ModesOptions o;
  o.modal.count = 2;
  o.time = 1.0;  // L = 0.6 m
  const io::CaseModes m = io::case_modes(c, o);
  const double scale = std::sqrt(68.96e9 * 1.059e-11 / (3144.3858 * 4.3434e-5)) / (0.6 * 0.6);
  CHECK(m.modes.omega(0) / (kBeta1 * kBeta1 * scale) - 1.0 == Approx(0.0).margin(3e-7));
  CHECK(m.modes.omega(1) / (kBeta2 * kBeta2 * scale) - 1.0 == Approx(0.0).margin(1.1e-5));
  CHECK(m.nodes(16, 0) == Approx(0.6));
  CHECK_THAT(m.state, Catch::Matchers::Contains("L = 0.6 m"));
  o.time.reset();  // t_start: L0
  CHECK(io::case_modes(c, o).modes.omega(0) == Approx(m.modes.omega(0) * 0.36 / 0.25).epsilon(1e-6));
}

TEST_CASE("case modes: bad requests are input errors naming the field", "[modes][io]") {
  const io::CaseSpec c = io::load_case_file(kColumn);
  io::ModesOptions o;
  o.time = 1.0;
  CHECK_THROWS_WITH(io::case_modes(c, o), Catch::Matchers::StartsWith("modes.time"));
  o = {};
  o.modal.count = 0;
  CHECK_THROWS_WITH(io::case_modes(c, o), Catch::Matchers::StartsWith("modes.count"));
  const io::CaseSpec massless = io::load_case_file(kColumn, {io::parse_override("material.rho=0.0")});
  CHECK_THROWS_WITH(io::case_modes(massless, {}), Catch::Matchers::StartsWith("material.rho") && Catch::Matchers::Contains("no mass"));
}

TEST_CASE("case modes: the shape CSV has a row per mode and node", "[modes][io]") {
  const io::CaseSpec c = io::load_case_file(kColumn);
  io::ModesOptions o;
  o.modal.count = 2;
  const io::CaseModes m = io::case_modes(c, o);
  const std::string path = "case_modes_test.csv";
  io::write_mode_shapes(path, m);
  std::ifstream in(path);
  std::string line;
  int lines = 0;
  std::getline(in, line);
  CHECK(line == "mode,omega2,omega,frequency,node,x,y,u1,u2,theta");
  while (std::getline(in, line)) ++lines;
  CHECK(lines == 2 * 17);
  std::remove(path.c_str());
}

namespace case_modes_loaded_test {
// The strip (tests/support/reference_strip.hpp), 0.5 m, 16 CGSM elements, clamped at x = 0:
// as a sliding beam frozen at L = 0.5 m (V = 0) and as a fixed-length frame cantilever. The
// two are different code paths (SlidingBeamSystem with the sliding CC kernel, BeamSystem2D
// with the co-rotational beam) for the same structure.
std::string sliding_strip(const std::string& extra_sliding, const std::string& initial) {
  return R"(title = "frozen strip"
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "quadratic"
L0 = 0.5
V0 = 0.0
[sliding]
formulation = "cc"
elements = 16
)" + extra_sliding + "\n" + initial + R"(
[analysis]
t_end = 1.0
dt = 0.01
)";
}
std::string frame_strip(const std::string& loads_and_gravity) {
  return R"(title = "strip cantilever"
[material]
E = 68.96e9
rho = 3144.3858
[section]
A = 4.3434e-5
I = 1.059e-11
[mesh]
start = [0.0, 0.0]
end = [0.5, 0.0]
elements = 16
formulation = "cgsm"
[[supports]]
node = "start"
fix = ["u1", "u2", "theta"]
)" + loads_and_gravity + R"(
[analysis]
type = "static"
increments = 10
)";
}
}  // namespace case_modes_loaded_test

TEST_CASE("case modes: a sliding case about its preloaded or sagging state is the loaded cantilever", "[modes][io]") {
  using namespace case_modes_loaded_test;
  io::ModesOptions o;
  o.modal.count = 3;
  // A tip preload of 2 N: about 20 % of L tip deflection (PL^3 / 3EI = 0.114 m linear).
  const io::CaseSpec sliding = io::parse_case_with_overrides(sliding_strip("", "[initial]\ntip_load = [0.0, 2.0, 0.0]"), "s", {});
  const io::CaseSpec frame = io::parse_case_with_overrides(frame_strip("[[loads]]\nnode = \"end\"\nforce = [0.0, 2.0]"), "f", {});
  const io::CaseModes straight = io::case_modes(sliding, o);
  CHECK_THAT(straight.state, Catch::Matchers::Contains("undeformed"));
  o.loaded = true;
  const io::CaseModes preloaded = io::case_modes(sliding, o);
  CHECK_THAT(preloaded.state, Catch::Matchers::Contains("tip preload (0 N, 2 N, 0 N m)"));
  o.loaded = false;
  const io::CaseModes loaded_frame = io::case_modes(frame, o);
  // the same static state (tip deflection) and the same frequencies to the Newton tolerance
  CHECK(preloaded.displacement(16, 1) == Approx(loaded_frame.displacement(16, 1)).epsilon(1e-9));
  CHECK(preloaded.displacement(16, 1) > 0.08);
  for (int i = 0; i < 3; ++i) {
    INFO("mode " << i + 1);
    CHECK(preloaded.modes.omega(i) == Approx(loaded_frame.modes.omega(i)).epsilon(1e-8));
  }
  // the load moves the frequencies (geometric stiffness and the bent shape): not the straight beam's
  CHECK(std::abs(preloaded.modes.omega(0) / straight.modes.omega(0) - 1.0) > 1e-3);

  // Gravity across the strip. Small (g = 9.81e-3 m/s^2, sag 2.9e-5 L): the state is the
  // linear cantilever's under a uniform load, tip q L^4 / (8 EI) (Hermite elements with
  // consistent loads are nodally exact; the nonlinear terms are ~(w/L)^2 = 1e-9 of it).
  const double q = kRho * kA * 9.81e-3, exact_tip = q * std::pow(0.5, 4) / (8.0 * kE * kI);
  const io::CaseSpec light = io::parse_case_with_overrides(sliding_strip("gravity = [0.0, -9.81e-3]", ""), "g", {});
  o.loaded = true;
  const io::CaseModes light_sag = io::case_modes(light, o);
  CHECK(light_sag.displacement(16, 1) == Approx(-exact_tip).epsilon(1e-7));
  CHECK_THAT(light_sag.state, Catch::Matchers::Contains("gravity"));
  // Full gravity (sag 2.9 % of L) against the frame cantilever under [gravity]: two
  // discretisations of the weight (the sliding element's potential of the rotated element,
  // the frame's consistent nodal loads of the reference configuration) that agree to
  // O(h^2): the sag differs by 5.2e-3, 1.3e-3, 3.2e-4, 8.1e-5 at 8, 16, 32, 64 elements and
  // omega_1 by 6.2e-6, 1.5e-6, 3.8e-7, 1.0e-7 (the sliding sag is the same to 1e-10 at every
  // mesh; the frame's converges to it).
  const io::CaseSpec sagging = io::parse_case_with_overrides(sliding_strip("gravity = [0.0, -9.81]", ""), "g", {});
  const io::CaseSpec frame_g = io::parse_case_with_overrides(frame_strip("[gravity]\nacceleration = [0.0, -9.81]"), "fg", {});
  const io::CaseModes sag = io::case_modes(sagging, o);
  o.loaded = false;
  const io::CaseModes sag_frame = io::case_modes(frame_g, o);
  CHECK_THAT(sag_frame.state, Catch::Matchers::Contains("static equilibrium"));
  CHECK(sag.displacement(16, 1) == Approx(sag_frame.displacement(16, 1)).epsilon(2e-3));
  CHECK(sag.displacement(16, 1) < 0.0);
  for (int i = 0; i < 3; ++i) CHECK(sag.modes.omega(i) == Approx(sag_frame.modes.omega(i)).epsilon(1e-5));

  // nothing to deflect it, or a frame case: said
  o.loaded = true;
  const io::CaseSpec bare = io::parse_case_with_overrides(sliding_strip("", ""), "b", {});
  CHECK_THROWS_WITH(io::case_modes(bare, o), Catch::Matchers::StartsWith("modes.loaded") && Catch::Matchers::Contains("no sustained load"));
  CHECK_THROWS_WITH(io::case_modes(frame, o), Catch::Matchers::StartsWith("modes.loaded"));
}
