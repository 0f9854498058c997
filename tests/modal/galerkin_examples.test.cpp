// The Galerkin examples of chapter 4 (examples/galerkin-*.toml, docs/galerkin.md): every
// parameter the dissertation prints (sections 4.1.4, 4.2.3, 4.3) is checked against the text
// through the parsed motion law, and the cheap ones run to t_end.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "slidebeam/io/case_runner.hpp"

using namespace slidebeam;
using namespace slidebeam::io;

namespace {

std::string path_of(const std::string& name) { return std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/" + name + ".toml"; }

// First cantilever frequency at L (root of (4.1.31), beta1 = 1.875104068711961) for the strip of 4.1.4.
double omega1(double L) {
  const double b = 1.875104068711961;
  return b * b * std::sqrt(68.96e9 * 1.059e-11 / (3144.3858 * 4.3434e-5)) / (L * L);
}

struct Expect {
  const char* name;
  BeamSupport support;
  GalerkinModel model;
  ModalDamping::Kind damping;
  double g;
  // law: 'q' L0 + V0 t + A0 t^2/2 (4.1.32); 'r' L0 + c0/t0 (t - t0/(2 pi) sin(2 pi t/t0)) (4.1.33);
  // 'p' L0 (1 + eps sin(11 omega1(L0) t)) + V0 t (4.1.34)
  char law;
  double L0, a, b;  // q: V0, A0; r: c0, t0; p: V0, eps
};

double law(const Expect& e, double t) {
  const double pi = 3.14159265358979323846;
  if (e.law == 'q') return e.L0 + e.a * t + 0.5 * e.b * t * t;
  if (e.law == 'r') return e.L0 + e.a / e.b * (t - e.b / (2 * pi) * std::sin(2 * pi * t / e.b));
  return e.L0 * (1.0 + e.b * std::sin(11.0 * omega1(e.L0) * t)) + e.a * t;
}

}  // namespace

TEST_CASE("Galerkin examples carry the parameters of chapter 4", "[galerkin][io]") {
  using K = ModalDamping::Kind;
  const auto C = BeamSupport::Cantilever, CC = BeamSupport::ClampedClamped;
  const auto Lin = GalerkinModel::Linear, NL = GalerkinModel::Nonlinear;
  const Expect cases[] = {
      {"galerkin-repositional-extrusion", C, Lin, K::YuhYoung, 0, 'r', 0.35, 0.7, 1.2},   // 4.1.4.2
      {"galerkin-repositional-retraction", C, Lin, K::YuhYoung, 0, 'r', 1.05, -0.7, 1.2},
      {"galerkin-perturbed", C, Lin, K::YuhYoung, 0, 'p', 0.4255, 0.041, 0.0133},          // 4.1.4.3 (V0 ours)
      {"galerkin-tc01", C, NL, K::None, 0, 'q', 1.5, -0.1145, 0},                          // 4.2.3.1
      {"galerkin-tc02", C, NL, K::None, 0, 'q', 1.5, 0.041, 0},
      {"galerkin-tc03", C, NL, K::None, 0, 'q', 1.5, -0.03, -0.054},                       // reconstructed
      {"galerkin-tc04", C, NL, K::None, 0, 'q', 1.5, 0.004, 0.0075},
      {"galerkin-tc05", C, NL, K::None, 0, 'r', 1.5, 0.7, 20.8},
      {"galerkin-tc06", C, NL, K::None, 0, 'r', 1.5, 0.7, 0.875},
      {"galerkin-tc07", C, NL, K::None, 0, 'r', 3.0, -0.7, 0.875},
      {"galerkin-tc08", C, NL, K::YuhYoung, 0, 'p', 1.5, 0.1145, 0.0133},
      {"galerkin-tc09", CC, NL, K::None, 0, 'q', 1.5, 0.5725, 0},                          // 4.2.3.2
      {"galerkin-tc10", CC, NL, K::None, 0, 'r', 1.5, 0.7, 0.875},
      {"galerkin-tc11", CC, NL, K::YuhYoung, 0, 'r', 3.0, -0.7, 0.875},
      {"galerkin-gravity-1", C, NL, K::None, 9.81, 'q', 1.5, -0.1145, 0},                  // 4.3
      {"galerkin-gravity-2", C, NL, K::None, 9.81, 'q', 1.5, -0.5725, 0},
  };
  for (const Expect& e : cases) {
    INFO(e.name);
    const CaseSpec s = load_case_file(path_of(e.name));
    const GalerkinCase& g = s.galerkin();
    CHECK(g.options.support == e.support);
    CHECK(g.options.model == e.model);
    CHECK(g.options.damping.kind == e.damping);
    CHECK(g.beam.g == e.g);
    CHECK(g.beam.E == 68.96e9);
    CHECK(g.beam.rho * g.beam.A == Approx(3144.3858 * 4.3434e-5).epsilon(1e-15));
    for (double f : {0.0, 0.37, 0.81, 1.0}) {
      const double t = f * g.run.t_end;
      CHECK(g.motion.motion.L(t) == Approx(law(e, t)).epsilon(1e-12));
    }
    CHECK(g.motion.motion.L(g.run.t_end) > 0.1);  // spans stop short of L = 0
    if (e.model == NL) {
      CHECK(g.description.find("galerkin.model = \"linear\"") != std::string::npos);
      CHECK(g.tip_deflection == Approx(0.05 * e.L0));  // our initial condition: 5 % of L0
    } else {
      CHECK(g.tip_deflection == 0.01);
    }
  }
}

TEST_CASE("cheap Galerkin examples run to t_end from the stated initial deflection", "[galerkin][io]") {
  for (const char* name : {"galerkin-repositional-extrusion", "galerkin-repositional-retraction", "galerkin-perturbed",
                           "galerkin-tc06", "galerkin-tc09", "galerkin-tc10"}) {
    INFO(name);
    const CaseSpec s = load_case_file(path_of(name));
    ResultTable table;
    const GalerkinRunStatus st = run_galerkin_case(s.galerkin(), table, {}, {});
    REQUIRE(st.completed);
    CHECK(table.rows.front()[2] == Approx(s.galerkin().tip_deflection).epsilon(1e-12));
    CHECK(table.rows.back()[0] == Approx(s.galerkin().run.t_end).margin(1e-9));
  }
}
