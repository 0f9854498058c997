// Case-file parsing and validation: good cases build the intended model; every kind of
// bad input is rejected with an InputError naming the field and the offending value.
#include <catch2/catch.hpp>
#include <string>

#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

const std::string kGood = R"(
title = "test"
[material]
E = 1.0
[section]
A = 1.0e6
I = 1.0
[mesh]
start = [0.0, 0.0]
end = [1.0, 0.0]
elements = 8
formulation = "cgsm"
[[supports]]
node = "start"
fix = ["u1", "u2", "theta"]
[[loads]]
node = "end"
moment = 1.5707963267948966
[analysis]
increments = 4
[output]
nodes = [4]
)";

std::string error_of(const std::string& text) {
  try {
    const CaseSpec c = parse_case(text, "test.toml");
    BeamSystem2D system(build_model(c));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("case file: a valid case runs and matches the exact arc", "[io]") {
  const CaseSpec c = parse_case(kGood);
  CHECK(c.frame().elements == 8);
  CHECK(c.frame().tip_node == 8);
  const RunOutcome r = run_case(c);
  REQUIRE(r.completed);
  REQUIRE(r.table.rows.size() == 5);
  REQUIRE(r.table.columns == std::vector<std::string>{"load_factor", "tip_u1", "tip_u2", "tip_theta", "iterations", "n4_u1",
                                                       "n4_u2", "n4_theta"});
  const auto& last = r.table.rows.back();
  const double a = M_PI / 2;
  // 8 CGSM elements: the end-moment convergence study gives < 3e-5 L at a = pi/2.
  CHECK(std::abs(1 + last[1] - std::sin(a) / a) < 3e-5);
  CHECK(std::abs(last[2] - (1 - std::cos(a)) / a) < 3e-5);
  CHECK(last[3] == Approx(a).epsilon(1e-12));
  CHECK(last[7] == Approx(a / 2).epsilon(1e-12));  // mid-node rotation: uniform curvature
}

TEST_CASE("case file: bad input names the field and the value", "[io][validation]") {
  struct Bad { const char* from; const char* to; const char* expect; };
  const Bad cases[] = {
      {"E = 1.0", "E = -3.0", "material.E: must be a finite number > 0, got -3"},
      {"E = 1.0", "E = nan", "material.E: must be a finite number > 0, got nan"},
      {"A = 1.0e6", "A = 0.0", "section.A: must be a finite number > 0, got 0"},
      {"I = 1.0", "I = -inf", "section.I: must be a finite number > 0, got -inf"},
      {"elements = 8", "elements = 0", "mesh.elements: must be >= 1, got 0"},
      {"end = [1.0, 0.0]", "end = [0.0, 0.0]", "mesh.end: must differ from mesh.start"},
      {"elements = 8", "elemnts = 8", "mesh.elemnts: unknown key (did you mean 'elements'?)"},
      {"[analysis]", "[analysys]", "analysys: unknown key (did you mean 'analysis'?)"},
      {"node = \"end\"", "node = 12", "loads[0].node: node 12 does not exist (the mesh has nodes 0..8)"},
      {"node = \"end\"", "node = \"tipp\"", "loads[0].node: unknown node name 'tipp' (did you mean 'tip'?)"},
      {"formulation = \"cgsm\"", "formulation = \"cgms\"", "mesh.formulation: 'cgms' is not allowed (did you mean 'cgsm'?)"},
      {"moment = 1.5707963267948966", "moment = nan", "loads[0].moment: must be a finite number, got nan"},
      {"increments = 4", "increments = -2", "analysis.increments: must be >= 1, got -2"},
      {"increments = 4", "increments = 2.5", "analysis.increments: must be an integer, got the number 2.5"},
      {"fix = [\"u1\", \"u2\", \"theta\"]", "fix = [\"u1\", \"w\"]", "supports[0].fix: unknown DOF 'w'"},
      {"nodes = [4]", "nodes = [40]", "output.nodes: entries must be node indices 0..8"},
      {"E = 1.0", "E = \"steel\"", "material.E: must be a number, got the string \"steel\""},
  };
  for (const Bad& b : cases) {
    const std::string msg = error_of(replace(kGood, b.from, b.to));
    INFO("input: " << b.to << "\nerror: " << msg);
    CHECK(msg.find(b.expect) != std::string::npos);
  }
  CHECK(error_of("[material\nE = 1").find("TOML syntax error at line 1") != std::string::npos);
  CHECK(error_of(replace(kGood, "[[supports]]\nnode = \"start\"\nfix = [\"u1\", \"u2\", \"theta\"]", "")).find("supports") == 0);
}

TEST_CASE("case file: explicit nodes and connectivity", "[io]") {
  std::string text = replace(kGood, "start = [0.0, 0.0]\nend = [1.0, 0.0]\nelements = 8",
                             "nodes = [[0.0, 0.0], [0.5, 0.0], [1.0, 0.0]]\nconnectivity = [[0, 1], [1, 2]]");
  text = replace(text, "nodes = [4]", "nodes = [1]");
  const CaseSpec c = parse_case(text);
  CHECK_FALSE(c.frame().straight);
  CHECK(c.frame().num_nodes() == 3);
  const RunOutcome r = run_case(c);
  REQUIRE(r.completed);
  CHECK(r.table.rows.back()[3] == Approx(M_PI / 2).epsilon(1e-12));
  CHECK(error_of(replace(text, "[[0, 1], [1, 2]]", "[[0, 1], [1, 3]]")).find("mesh.connectivity[1]: node 3 does not exist") != std::string::npos);
}

TEST_CASE("result CSV numbers round-trip exactly", "[io]") {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.283185307179586, 1e22, 0.0})
    CHECK(std::strtod(format_number(v).c_str(), nullptr) == v);
}

TEST_CASE("case file: the UL beam refuses damping and mass options it cannot honour", "[io][validation][ul]") {
  // ul_beam2d.hpp has one inertia (the consistent mass of the last configuration) and no
  // Rayleigh damping: such requests were silently ignored before (damping work 0).
  const std::string base = replace(replace(replace(kGood, "formulation = \"cgsm\"", "formulation = \"ul\""), "increments = 4",
                                           "type = \"dynamic\"\ndt = 0.01\nt_end = 0.02"),
                                   "E = 1.0", "E = 1.0\nrho = 1.0");
  CHECK(error_of(base + "\n[damping]\nalpha = 0.5\n").find("damping.alpha: Rayleigh damping is not available for the updated Lagrangian beam") == 0);
  CHECK(error_of(base + "\n[damping]\nbeta = 0.5\n").find("damping.beta:") == 0);
  CHECK(error_of(base + "\n[mass]\nmodel = \"lumped\"\n").find("mass.model: \"lumped\" is not available for the updated Lagrangian beam") == 0);
  CHECK(error_of(base + "\n[mass]\nrotary_inertia = true\n").find("mass.rotary_inertia:") == 0);
  CHECK(error_of(base + "\n[mass]\nmodel = \"conventional\"\n").empty());  // what UL does: accepted
  CHECK(error_of(base).empty());
}
