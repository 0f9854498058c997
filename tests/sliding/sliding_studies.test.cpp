// Checks behind docs/sliding-studies.md: the forced chapter 6 examples keep L(t) > 0 over
// their (shortened) spans, and damping of the co-rotational sliding beam against the
// linear inextensible beam at small amplitude. The geometric (foreshortening, axial)
// effects of the CC element vanish like amplitude^2, so CC -> linear is an independent
// check of the same PDE.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "slidebeam/io/sliding_case.hpp"

using namespace slidebeam;

namespace {

std::string read_example(const std::string& name) {
  std::ifstream f(std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/" + name + ".toml");
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// (6.1.3): L = L0 + c0/t0 (t - t0/(2 pi) sin(2 pi t/t0)).
double repositional_L(double t, double L0, double c0, double t0) {
  const double pi = 3.14159265358979323846;
  return L0 + c0 / t0 * (t - t0 / (2.0 * pi) * std::sin(2.0 * pi * t / t0));
}

// The spaghetti strip (6.1.1) retracting at 0.1145 m/s for 1 s, released from a static tip
// deflection `amp`, with the given [damping] table.
std::string retraction_case(const char* formulation, double amp, const std::string& damping) {
  return std::string("[beam]\nE = 68.96e9\nA = 4.3434e-5\nI = 1.059e-11\nrho = 3144.3858\n"
                     "[motion]\nkind = \"quadratic\"\nL0 = 0.525\nV0 = -0.1145\n"
                     "[sliding]\nelements = 8\nformulation = \"") +
         formulation + "\"\n" + damping + "[initial]\ntip_deflection = " + std::to_string(amp) +
         "\n[analysis]\nt_end = 1.0\ndt = 1.0e-3\n";
}

std::vector<double> tip_u2(const std::string& text) {
  const io::SlidingCase c = io::parse_sliding_case(toml::parse(text));
  io::ResultTable table;
  const io::SlidingRunStatus st = io::run_sliding_case(c, table, {}, {});
  REQUIRE(st.completed);
  const auto& cols = table.columns;
  const std::size_t k = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "tip_u2") - cols.begin());
  REQUIRE(k < cols.size());
  std::vector<double> y;
  for (const auto& row : table.rows) y.push_back(row[k]);
  return y;
}

// max |CC - linear| / amp over the run.
double cc_vs_linear(double amp, const std::string& damping) {
  const auto a = tip_u2(retraction_case("cc", amp, damping));
  const auto b = tip_u2(retraction_case("linear", amp, damping));
  REQUIRE(a.size() == b.size());
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m / amp;
}

}  // namespace

TEST_CASE("forced repositional retractions stop before L reaches zero", "[sliding][examples]") {
  // Section 6.4.5 gives L0 = 0.525 m; the printed c0 then drive L(t) through zero before t0,
  // so the examples stop early (docs/sliding-studies.md). Expected L from (6.1.3) in closed form.
  struct Case {
    const char* name;
    double c0, t0, t_end;
  };
  for (const Case& k : {Case{"forced-repositional-retraction", -3.5, 1.2, 0.30},
                        Case{"forced-repositional-retraction-fast", -0.7, 0.2, 0.095}}) {
    INFO(k.name);
    const io::SlidingCase c = io::parse_sliding_case(toml::parse(read_example(k.name)));
    CHECK(c.run.time.t_end == Approx(k.t_end));
    const double L_end = repositional_L(k.t_end, 0.525, k.c0, k.t0);
    CHECK(c.motion.motion.at(k.t_end).L == Approx(L_end).epsilon(1e-12));
    CHECK(L_end > 0.2);  // at least 0.2 m left: 3 cm elements at n = 8
    // (6.1.3) decreases monotonically for c0 < 0, so L_end is the minimum over the run.
    for (double t = 0.0; t <= k.t_end; t += k.t_end / 100.0) CHECK(c.motion.motion.at(t).L >= L_end - 1e-12);
  }
}

TEST_CASE("mass-proportional damping: co-rotational -> linear at small amplitude", "[sliding][damping]") {
  // alpha = 0.76 1/s (the Yuh & Young fit's alpha at L0). The mass matrix is the same
  // in both models at small amplitude, so the only differences are geometric and scale like amp^2.
  const std::string damping = "[damping]\nkind = \"rayleigh\"\nalpha = 0.76\n";
  const double r1 = cc_vs_linear(1e-4, damping), r2 = cc_vs_linear(1e-5, damping);
  WARN("max |CC - linear| / amp: " << r1 << " at 0.1 mm, " << r2 << " at 0.01 mm");
  CHECK(r1 < 1e-6);  // undamped extrusion: 2.0e-7 at 0.1 mm (docs/sliding-beams.md)
  CHECK(r1 / r2 > 30.0);  // amp^2 scaling: 100 per decade, with margin
}

TEST_CASE("stiffness-proportional damping does not damp the foreshortening motion", "[sliding][damping]") {
  // beta K_d acts on the co-rotated deformation rates (SlidingCorotationalBeam2D::
  // stiffness_damping_matrix). The inextensible motion of a bending beam moves the nodes
  // axially (foreshortening) without straining; the former beta K0 in the channel frame damped
  // it with EA/lo (measured then: CC off the linear element by 3.3 % of the amplitude at 1 mm,
  // docs/sliding-studies.md). Now the 1 mm response matches the linear one (measured 2.1e-6),
  // like the undamped runs (3.9e-5 at 1 mm over 1 s in sliding-beams.md).
  const std::string damping = "[damping]\nkind = \"rayleigh\"\nbeta = 1.44e-4\n";
  const double r = cc_vs_linear(1e-3, damping);
  WARN("max |CC - linear| / amp at 1 mm with beta = 1.44e-4: " << r);
  CHECK(r < 1e-4);
}
