// The whole shape at the written rows ([output] shape = true; fem/nodal_shape.hpp). Expected
// values: the tip columns the same run writes (the shape's last node must be the tip, to
// the bit: the same operations), the clamp at the channel exit, and Euler-Bernoulli theory
// for a cantilever under a small tip load P at every node (Timoshenko & Gere, Mechanics of
// Materials, cantilever with an end load):
//   w(x) = P x^2 (3L - x) / (6 EI),  theta(x) = P x (2L - x) / (2 EI).
// At k = P L^2 / EI = 1e-4 the geometric nonlinearity changes them by O(k^2) = 1e-8
// relative, and cubic beam elements are nodally exact for end loads; Newton's energy test
// (1e-14 relative) leaves ~1e-7 relative in u, so 1e-6 of the tip value is the tolerance.
// Axially, to second order, the nodes move by the shortening of the bent beam and the
// stretch by the load's axial part P sin(theta):
//   -1/2 int_0^x w'^2 = -(P/2EI)^2 (4 L^2 x^3/3 - L x^4 + x^5/5) / 2,
//   int_0^x P theta / EA = P^2 (L x^2 - x^3/3) / (2 EI EA).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/io/shape_csv.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

struct Recorded {
  RunOutcome out;
  std::vector<NodalShape2D> shapes;
};

Recorded run_with_shapes(const std::string& text) {
  Recorded r;
  r.out = run_case(parse_case(text, "shape.toml"), {}, {}, true, [&](const NodalShape2D& s) { r.shapes.push_back(s); });
  return r;
}

double column(const RunOutcome& o, std::size_t row, const std::string& name) {
  const int j = o.table.column(name);
  REQUIRE(j >= 0);
  return o.table.rows[row][static_cast<std::size_t>(j)];
}

const double kPi = 3.14159265358979323846;

double axial_displacement(double P, double EI, double EA, double L, double x) {
  const double c = P / (2.0 * EI);
  const double shortening = 0.5 * c * c * (4.0 * L * L * x * x * x / 3.0 - L * x * x * x * x + x * x * x * x * x / 5.0);
  return P * P * (L * x * x - x * x * x / 3.0) / (2.0 * EI * EA) - shortening;
}

std::string sliding_case(const std::string& formulation, const std::string& extra) {
  return "[beam]\nE = 68.96e9\nA = 4.3434e-5\nI = 1.059e-11\nrho = 3144.3858\n"
         "[channel]\nexit = [0.1, -0.2]\nangle = 30.0\n"
         "[motion]\nkind = \"quadratic\"\nL0 = 0.4255\nV0 = 0.041\n"
         "[sliding]\nformulation = \"" + formulation + "\"\nelements = 8\n" + extra +
         "[output]\nshape = true\nevery = 5\n";
}

}  // namespace

TEST_CASE("nodal shape of a sliding run: the last node is the tip columns, node 0 the channel exit", "[io][shape][sliding]") {
  for (const std::string f : {"cc", "ul", "stretched", "linear"}) {
    CAPTURE(f);
    const Recorded r = run_with_shapes(sliding_case(f, "[initial]\ntip_deflection = 0.01\n[analysis]\nt_end = 0.05\ndt = 1.0e-3\n"));
    REQUIRE(r.out.completed);
    REQUIRE(r.shapes.size() == r.out.table.rows.size());
    REQUIRE(r.shapes.size() >= 2);
    const double ca = std::cos(30.0 * kPi / 180.0), sa = std::sin(30.0 * kPi / 180.0);
    for (std::size_t i = 0; i < r.shapes.size(); ++i) {
      const NodalShape2D& s = r.shapes[i];
      REQUIRE(s.nodes() == 9);
      REQUIRE(s.in_channel());
      CHECK(s.time == column(r.out, i, "t"));
      const int n = s.nodes() - 1;
      // The same operations as the tip columns: equal to the bit.
      CHECK(s.u1[n] == column(r.out, i, "tip_u1"));
      CHECK(s.u2[n] == column(r.out, i, "tip_u2"));
      CHECK(s.theta[n] == column(r.out, i, "tip_theta"));
      CHECK(s.x[n] == column(r.out, i, "tip_x"));
      CHECK(s.y[n] == column(r.out, i, "tip_y"));
      CHECK(s.x1[n] == column(r.out, i, "L") + column(r.out, i, "tip_u1"));
      // Node 0 is clamped at the exit.
      CHECK(s.x[0] == 0.1);
      CHECK(s.y[0] == -0.2);
      CHECK(s.x1[0] == 0.0);
      CHECK(s.x2[0] == 0.0);
      CHECK(s.theta[0] == 0.0);
      // Every node: global = exit + R(angle) (x1, x2), x1 = k L / n + u1.
      for (int k = 0; k <= n; ++k) {
        CHECK(s.x[k] == Approx(0.1 + ca * s.x1[k] - sa * s.x2[k]).margin(1e-15));
        CHECK(s.y[k] == Approx(-0.2 + sa * s.x1[k] + ca * s.x2[k]).margin(1e-15));
        CHECK(s.x1[k] == Approx(column(r.out, i, "L") * k / n + s.u1[k]).margin(1e-15));
        CHECK(s.x2[k] == s.u2[k]);
      }
    }
  }
}

TEST_CASE("nodal shape of a sliding run under a small static tip load: Euler-Bernoulli at every node", "[io][shape][sliding]") {
  // The first row is the static deflection under the preload, released at t_start (6.3).
  const double EI = kE * kI, L = 0.4255, P = 1e-4 * EI / (L * L);
  const std::string extra = "[initial]\ntip_load = [0.0, " + slidebeam::detail::format_value(P) +
                            ", 0.0]\n[analysis]\nt_end = 0.002\ndt = 1.0e-3\n";
  const Recorded r = run_with_shapes(sliding_case("cc", extra));
  REQUIRE(r.out.completed);
  const NodalShape2D& s = r.shapes.front();
  const double tip = P * L * L * L / (3.0 * EI);
  const int n = s.nodes() - 1;
  const double ca = std::cos(30.0 * kPi / 180.0), sa = std::sin(30.0 * kPi / 180.0);
  for (int k = 0; k <= n; ++k) {
    const double x = L * k / n;
    CAPTURE(k);
    CHECK(s.x2[k] == Approx(P * x * x * (3.0 * L - x) / (6.0 * EI)).margin(1e-6 * tip));
    CHECK(s.theta[k] == Approx(P * x * (2.0 * L - x) / (2.0 * EI)).margin(1e-6 * P * L * L / (2.0 * EI)));
    const double x1 = x + axial_displacement(P, EI, kE * kA, L, x);
    CHECK(s.x1[k] == Approx(x1).margin(1e-6 * tip));
    CHECK(s.x[k] == Approx(0.1 + ca * x1 - sa * s.x2[k]).margin(1e-6 * tip));
    CHECK(s.y[k] == Approx(-0.2 + sa * x1 + ca * s.x2[k]).margin(1e-6 * tip));
  }
}

namespace {
// A 2 m cantilever placed at (2, 3) along +x, 8 CGSM elements, tip load P = k EI / L^2
// (rho = 100: first period 78 ms).
std::string cantilever(double k, const std::string& analysis) {
  const double EI = 1.0e7 / 12.0, L = 2.0;
  return "[material]\nE = 1.0e7\nrho = 100.0\n[section]\nA = 1.0\nI = 0.0833333333333333333\n"
         "[mesh]\nstart = [2.0, 3.0]\nend = [4.0, 3.0]\nelements = 8\nformulation = \"cgsm\"\n"
         "[[supports]]\nnode = \"start\"\nfix = [\"u1\", \"u2\", \"theta\"]\n"
         "[[loads]]\nnode = \"end\"\nforce = [0.0, " + slidebeam::detail::format_value(k * EI / (L * L)) + "]\n" + analysis +
         "[output]\nshape = true\n";
}
}  // namespace

TEST_CASE("nodal shape of a static frame: Euler-Bernoulli cantilever at every node", "[io][shape][frame]") {
  const double EI = 1.0e7 / 12.0, L = 2.0, P = 1e-4 * EI / (L * L);
  const Recorded r = run_with_shapes(cantilever(1e-4, "[analysis]\ntype = \"static\"\nincrements = 2\n"));
  REQUIRE(r.out.completed);
  REQUIRE(r.shapes.size() == r.out.table.rows.size());
  const NodalShape2D& s = r.shapes.back();
  CHECK(s.time == column(r.out, r.out.table.rows.size() - 1, "load_factor"));
  REQUIRE_FALSE(s.in_channel());
  REQUIRE(s.nodes() == 9);
  const double tip = P * L * L * L / (3.0 * EI);
  for (int k = 0; k < s.nodes(); ++k) {
    const double x = L * k / 8.0;
    CAPTURE(k);
    CHECK(s.u2[k] == Approx(P * x * x * (3.0 * L - x) / (6.0 * EI)).margin(1e-6 * tip));
    CHECK(s.theta[k] == Approx(P * x * (2.0 * L - x) / (2.0 * EI)).margin(1e-6 * P * L * L / (2.0 * EI)));
    CHECK(s.x[k] == Approx(2.0 + x + axial_displacement(P, EI, 1.0e7, L, x)).margin(1e-6 * tip));
    CHECK(s.y[k] == 3.0 + s.u2[k]);
  }
  const std::size_t last = r.out.table.rows.size() - 1;
  CHECK(s.u1[8] == column(r.out, last, "tip_u1"));
  CHECK(s.u2[8] == column(r.out, last, "tip_u2"));
  CHECK(s.theta[8] == column(r.out, last, "tip_theta"));
}

TEST_CASE("nodal shape of a dynamic frame: the last node is the tip columns at every row", "[io][shape][frame]") {
  const Recorded r = run_with_shapes(cantilever(0.01, "[analysis]\ntype = \"dynamic\"\ndt = 1.0e-3\nt_end = 0.04\n"));
  INFO(r.out.message);
  REQUIRE(r.out.completed);
  REQUIRE(r.shapes.size() == 41);
  REQUIRE(r.shapes.size() == r.out.table.rows.size());
  for (std::size_t i = 0; i < r.shapes.size(); ++i) {
    const NodalShape2D& s = r.shapes[i];
    CHECK(s.time == column(r.out, i, "t"));
    CHECK(s.u1[8] == column(r.out, i, "tip_u1"));
    CHECK(s.u2[8] == column(r.out, i, "tip_u2"));
    CHECK(s.theta[8] == column(r.out, i, "tip_theta"));
    CHECK(s.x[8] == 4.0 + s.u1[8]);
    CHECK(s.x[0] == 2.0);
    CHECK(s.y[0] == 3.0);
  }
}

TEST_CASE("output.shape: a boolean, refused by name; 3D frames refuse it; off by default", "[io][shape]") {
  std::string bad = cantilever(1e-4, "[analysis]\ntype = \"static\"\n");
  bad.replace(bad.find("shape = true"), 12, "shape = 1");
  CHECK_THROWS_WITH(parse_case(bad, "bad.toml"), Catch::Contains("output.shape: must be true or false, got"));
  std::string off = cantilever(1e-4, "[analysis]\ntype = \"static\"\nincrements = 1\n");
  off.replace(off.find("shape = true"), 12, "shape = false");
  const Recorded r = run_with_shapes(off);
  CHECK(r.out.completed);
  CHECK(r.shapes.empty());
  CHECK_FALSE(case_wants_shape(parse_case(off)));
  const std::string frame3d =
      "[frame3d]\nformulation = \"ul\"\n[material]\nE = 1.0e7\nG = 5.0e6\n[section]\nA = 1.0\nIy = 0.08\nIz = 0.08\nJ = 0.14\n"
      "[mesh]\nstart = [0.0, 0.0, 0.0]\nend = [10.0, 0.0, 0.0]\nelements = 2\norientation = [0.0, 0.0, 1.0]\n"
      "[[supports]]\nnode = \"start\"\nfix = \"clamp\"\n[[loads]]\nnode = \"tip\"\nforce = [0.0, 0.0, 1.0]\n"
      "[analysis]\ntype = \"static\"\n[output]\nshape = true\n";
  CHECK_THROWS_WITH(parse_case(frame3d, "3d.toml"), Catch::Contains("output.shape: is not available for 3D frames yet"));
}

TEST_CASE("shape file: path beside the CSV and its columns", "[io][shape]") {
  CHECK(shape_csv_path("out.csv") == "out-shape.csv");
  CHECK(shape_csv_path("dir/run.csv") == "dir/run-shape.csv");
  CHECK(shape_csv_path("dir.v2/run") == "dir.v2/run-shape.csv");
  CHECK(shape_csv_path("run") == "run-shape.csv");
  CHECK(shape_columns("t", true) == std::vector<std::string>{"t", "node", "x", "y", "theta", "u1", "u2", "x1", "x2"});
  CHECK(shape_columns("load_factor", false) == std::vector<std::string>{"load_factor", "node", "x", "y", "theta", "u1", "u2"});
}
