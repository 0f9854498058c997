// [frame3d] case files (io/case3d.hpp): the 45-degree bend example through the case runner
// against the published tip displacement (tests/REFERENCES.md, Bathe & Bolourchi 1979, the same
// reference values as tests/solvers/ul_static.test.cpp), a straight 3D cantilever loaded in
// two planes against the planar UL frame case in each plane, and input errors naming the
// field.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

double col(const RunOutcome& r, const char* name, std::size_t row) {
  const int i = r.table.column(name);
  REQUIRE(i >= 0);
  return r.table.rows.at(row)[static_cast<std::size_t>(i)];
}

std::string frame3d_error_of(const std::string& text) {
  try {
    const CaseSpec c = parse_case(text, "t.toml");
    if (c.kind() == CaseModel::Frame3D) (void)frame3d_free_dofs(c.frame3d());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kCantilever = R"(
[frame3d]
[material]
E = 1.0
G = 0.5
[section]
A = 1.0e4
Iz = 1.0
Iy = 2.0
J = 1.5
[mesh]
start = [0, 0, 0]
end = [1, 0, 0]
elements = 8
orientation = [0, 1, 0]
[[supports]]
node = "start"
fix = "clamp"
[[loads]]
node = "tip"
force = [0, 0.01, 0.02]
[analysis]
increments = 10
)";

std::string planar(double I, double fy) {
  return "[material]\nE = 1.0\n[section]\nA = 1.0e4\nI = " + std::to_string(I) +
         "\n[mesh]\nstart = [0, 0]\nend = [1, 0]\nelements = 8\nformulation = \"ul\"\n"
         "[[supports]]\nnode = \"start\"\nfix = [\"u1\", \"u2\", \"theta\"]\n"
         "[[loads]]\nnode = \"end\"\nforce = [0, " + std::to_string(fy) + "]\n[analysis]\nincrements = 10\n";
}
}  // namespace

TEST_CASE("frame3d case: the bend45 example reproduces the peer and the published tip", "[ul3d][io][bend45]") {
  const CaseSpec c = load_case_file(example_path("bend45"));
  REQUIRE(c.kind() == CaseModel::Frame3D);
  CHECK(c.frame3d().nodes.size() == 9);
  CHECK(c.frame3d().elements.size() == 8);
  // The arc: node 8 at (100 sin 45, 100 (1 - cos 45), 0).
  CHECK(c.frame3d().nodes[8].x() == Approx(100 * std::sin(M_PI / 4)).epsilon(1e-14));
  CHECK(c.frame3d().nodes[8].y() == Approx(100 * (1 - std::cos(M_PI / 4))).epsilon(1e-13));
  int header_calls = 0;
  std::size_t streamed = 0;
  const RunOutcome r = run_case(c, [&](const std::vector<std::string>&) { ++header_calls; },
                                [&](const std::vector<double>&) { ++streamed; });
  REQUIRE(r.completed);
  CHECK(header_calls == 1);
  // Unloaded state + 60 increments, none halved (measured 61 rows, 310 iterations).
  const std::size_t last = r.table.rows.size() - 1;
  CHECK(last == 60);
  CHECK(streamed == r.table.rows.size());
  CHECK(r.table.columns == std::vector<std::string>{"load_factor", "tip_u1", "tip_u2", "tip_u3", "tip_r1", "tip_r2", "tip_r3", "iterations"});
  const double ux = col(r, "tip_u1", last), uy = col(r, "tip_u2", last), uz = col(r, "tip_u3", last);
  WARN("bend45 via the case runner: " << last + 1 << " rows, tip (" << ux << ", " << uy << ", " << uz << ")");
  // Published (Bathe & Bolourchi 1979, tests/REFERENCES.md) in these axes: (-23.5, -13.4, 53.4)
  // in; measured (-23.802, -13.654, 53.642): 1.3 %, 1.9 %, 0.45 % (the mesh limit, 1.4 %,
  // 2.5 %, 0.38 %: ul_static.test.cpp). Peer (OpenSeesPy 3.7.1.2 corotational, same mesh and
  // increments): (-23.8198, -13.7172, 53.6779), 1.1e-3 relative distance.
  CHECK(col(r, "load_factor", last) == 1.0);
  CHECK(std::abs(ux + 23.5) / 23.5 < 0.015);
  CHECK(std::abs(uy + 13.4) / 13.4 < 0.025);
  CHECK(std::abs(uz - 53.4) / 53.4 < 0.006);
  CHECK(std::hypot(ux + 23.8198, uy + 13.7172, uz - 53.6779) / 60.31 < 2e-3);  // |peer| = 60.31
  // The tip rotation vector is a proper rotation (angle <= pi) and non-trivial.
  const double rz = std::hypot(col(r, "tip_r1", last), col(r, "tip_r2", last), col(r, "tip_r3", last));
  CHECK(rz > 0.1);
  CHECK(rz <= M_PI);
  // Robust to rounding: nodes from sin/cos instead of the parser's rotation differ by ~1e-14.
  // Before the increment's rigid rotation was removed from the local DOFs, the path passed
  // states with an indefinite tangent and the two tips differed by 2.6e-4 (and an uncapped
  // Newton reached another branch, uz 32.17); now both paths are the same to round-off
  // (measured below), bound 1e-9.
  CaseSpec p = c;
  for (int i = 0; i <= 8; ++i) {
    const double ph = M_PI / 4 * i / 8;
    p.frame3d().nodes[static_cast<std::size_t>(i)] = Eigen::Vector3d(100 * std::sin(ph), 100 * (1 - std::cos(ph)), 0);
  }
  const RunOutcome rp = run_case(p);
  REQUIRE(rp.completed);
  const double uz_p = col(rp, "tip_u3", rp.table.rows.size() - 1);
  WARN("bend45 with sin/cos nodes: tip uz " << uz_p << " (parser's nodes " << uz << ")");
  CHECK(std::abs(uz_p - uz) < 1e-9 * uz);
}

TEST_CASE("frame3d case: a straight cantilever loaded in two planes = the planar UL case in each plane", "[ul3d][io]") {
  // EIz = 1 (x-y plane), EIy = 2 (x-z plane), tip Fy = 0.01, Fz = 0.02: each plane deflects
  // ~ k/3 (linear theory). The planes couple only at second order in the rotations
  // (tip rotation 0.005): measured differences ~1e-5 (ul_static.test.cpp), bound 3e-5.
  const RunOutcome r3 = run_case(parse_case(kCantilever, "t.toml"));
  const RunOutcome ry = run_case(parse_case(planar(1.0, 0.01), "y.toml"));
  const RunOutcome rz = run_case(parse_case(planar(2.0, 0.02), "z.toml"));
  REQUIRE(r3.completed);
  REQUIRE(ry.completed);
  REQUIRE(rz.completed);
  const std::size_t last = 10;
  CHECK(std::abs(col(r3, "tip_u2", last) / col(ry, "tip_u2", last) - 1) < 3e-5);
  CHECK(std::abs(col(r3, "tip_u3", last) / col(rz, "tip_u2", last) - 1) < 3e-5);
  // Rotations: about +z for the x-y plane; bending in x-z (w' > 0) turns about -y.
  CHECK(std::abs(col(r3, "tip_r3", last) / col(ry, "tip_theta", last) - 1) < 3e-4);
  CHECK(std::abs(-col(r3, "tip_r2", last) / col(rz, "tip_theta", last) - 1) < 3e-4);
  CHECK(col(ry, "tip_u2", last) == Approx(0.01 / 3).epsilon(3e-4));  // P L^3 / 3 EI
}

TEST_CASE("frame3d case: meshes share joints, nodes by point, validation", "[ul3d][io][input]") {
  const std::string L = R"(
[frame3d]
[material]
E = 1.0
nu = 0.3
[section]
A = 100
Iy = 1
Iz = 1
J = 2
[[mesh]]
start = [0, 0, 0]
end = [0, 0, 1]
elements = 4
orientation = [1, 0, 0]
[[mesh]]
start = [0, 0, 1]
end = [1, 0, 1]
elements = 3
[[supports]]
node = [0, 0, 0]
fix = ["u1", "u2", "u3", "r1", "r2", "r3"]
[[loads]]
node = [1, 0, 1]
moment = [0, 0, 0.01]
[analysis]
increments = 2
[output]
nodes = [4]
)";
  const CaseSpec c = parse_case(L, "L.toml");
  REQUIRE(c.kind() == CaseModel::Frame3D);
  CHECK(c.frame3d().nodes.size() == 8);  // 5 + 4 - 1 shared corner
  CHECK(c.frame3d().elements[4][0] == 4);
  CHECK(c.frame3d().tip_node == 7);
  CHECK(c.frame3d().section.G == Approx(1.0 / 2.6));
  CHECK(frame3d_free_dofs(c.frame3d()) == 42);
  CHECK(result_columns(c).size() == 14);
  CHECK(result_columns(c)[8] == "n4_u1");
  const RunOutcome r = run_case(c);
  CHECK(r.completed);

  CHECK_THAT(frame3d_error_of(std::string(kCantilever) + "\n[output]\ntip_nod = 3\n"), Catch::Contains("output.tip_nod") && Catch::Contains("did you mean 'tip_node'"));
  std::string t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("Iz = 1.0"), 8, "Izz = 1.0")), Catch::Contains("section.Izz") && Catch::Contains("did you mean 'Iz'"));
  t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("\"clamp\""), 7, "[\"u1\", \"w3\"]")), Catch::Contains("supports[0].fix") && Catch::Contains("'w3'"));
  t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("[0, 1, 0]"), 9, "[2, 0, 0]")), Catch::Contains("mesh.orientation"));
  t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("G = 0.5"), 7, "G = 0.5\nnu = 0.2")), Catch::Contains("exactly one of G"));
  t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("[frame3d]"), 9, "[frame3D]")), Catch::Contains("did you mean 'frame3d'"));
  t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("node = \"tip\""), 12, "node = [1, 0, 0.5]")), Catch::Contains("loads[0].node") && Catch::Contains("no node"));
  t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("increments = 10"), 15, "type = \"dynamic\"")), Catch::Contains("analysis.type"));
  t = kCantilever;
  CHECK_THAT(frame3d_error_of(t.replace(t.find("J = 1.5"), 7, "J = -1.5")), Catch::Contains("section.J"));
}
