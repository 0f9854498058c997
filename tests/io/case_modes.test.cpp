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
