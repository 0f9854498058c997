// Galerkin sliding-beam case files ([galerkin] route): the [motion] parser, every error path,
// the motion check over the analysis span, and runs checked against independent references:
//   - V = 0 free vibration at the exact cantilever frequency beta1^2 sqrt(EI/(rho A))/L^2
//     (root of (4.1.31), tests/REFERENCES.md), period from the CSV zero crossings;
//   - Newmark's exact discrete solution q_n = q0 cos(w_h n dt), tan(w_h dt/2) = w dt/2;
//   - the energy column against beam theory: mode-1 strain energy EI/2 int w''^2 and the
//     static tip-load deflection's 3 EI d^2 / (2 L^3).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

// Section of chapters 4 and 6 (tests/REFERENCES.md "Sliding-beam properties").

const std::string kCase = R"(
title = "test"
[beam]
E = 68.96e9
I = 1.059e-11
rho = 3144.3858
A = 4.3434e-5
[motion]
kind = "quadratic"
L0 = 0.525
V0 = -0.1145
[galerkin]
support = "cantilever"
modes = 4
model = "linear"
damping = "none"
[initial]
q0 = [0.01, 0.0, 0.0, 0.0]
[analysis]
t_end = 1.0
solver = "rk45"
output_dt = 0.01
)";

std::string galerkin_error_of(const std::string& text) {
  try {
    (void)parse_case(text, "test.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

MotionSpec motion_of(const std::string& body, std::optional<MotionBeam> beam = std::nullopt) {
  const toml::table t = toml::parse(body);
  return parse_motion(t, "motion", beam);
}

std::string motion_error(const std::string& body, std::optional<MotionBeam> beam = std::nullopt) {
  try {
    (void)motion_of(body, beam);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Times of the upward zero crossings of column `col` (linear interpolation between rows).
std::vector<double> up_crossings(const ResultTable& t, int col) {
  std::vector<double> out;
  for (std::size_t k = 1; k < t.rows.size(); ++k) {
    const double a = t.rows[k - 1][col], b = t.rows[k][col];
    if (a < 0.0 && b >= 0.0) out.push_back(t.rows[k - 1][0] + (t.rows[k][0] - t.rows[k - 1][0]) * a / (a - b));
  }
  return out;
}

}  // namespace

TEST_CASE("motion spec: every law evaluates its formula", "[galerkin][io]") {
  const double t = 0.37;
  {
    const AxialMotion m = motion_of("kind = \"quadratic\"\nL0 = 0.5\nV0 = 0.1\nA0 = -0.2").motion;
    CHECK(m.L(t) == Approx(0.5 + 0.1 * t - 0.1 * t * t).epsilon(1e-15));  // (6.1.2)
    CHECK(m.V(t) == Approx(0.1 - 0.2 * t).epsilon(1e-15));
  }
  {
    const AxialMotion m = motion_of("kind = \"repositional\"\nL0 = 1.05\nc0 = -0.7\nt0 = 1.2").motion;
    CHECK(m.L(t) == Approx(1.05 - 0.7 / 1.2 * (t - 1.2 / (2 * M_PI) * std::sin(2 * M_PI * t / 1.2))).epsilon(1e-15));  // (6.1.3)
  }
  {
    const AxialMotion m = motion_of("kind = \"perturbed\"\nL0 = 0.4255\neps = 0.0133\nomega_hat = 300.0\nV0 = 0.041").motion;
    CHECK(m.L(t) == Approx(0.4255 * (1 + 0.0133 * std::sin(300.0 * t)) + 0.041 * t).epsilon(1e-15));  // (6.1.4)
  }
  {
    const AxialMotion m = motion_of("kind = \"parabolic\"\nalpha = 0.3").motion;
    CHECK(m.L(t) == Approx(0.3 * std::sqrt(t)).epsilon(1e-15));  // (6.1.5)
  }
  {
    const MotionSpec s = motion_of("kind = \"Periodic\"\nL0 = 0.525\na = 0.2\nomega = 40.0");
    CHECK(s.kind == "periodic");
    CHECK(s.motion.L(t) == Approx(0.525 * (1 - 0.2 * std::cos(40.0 * t))).epsilon(1e-15));  // (6.5.1)
  }
  CHECK(motion_of("kind = \"constant\"\nL0 = 0.7").motion.V(t) == 0.0);
  // Relative frequencies: omega1_bar = beta1^2 sqrt(EI / (rho A L0^4)) at L0 (section 6.5, 4.1.4.3).
  const MotionBeam beam{kE * kI, kRho * kA};
  const double w1 = kBeta1 * kBeta1 * std::sqrt(kE * kI / (kRho * kA)) / (0.525 * 0.525);
  CHECK(first_cantilever_frequency(0.525, beam) == Approx(w1).epsilon(1e-14));
  {
    // sqrt(omega / (2 omega1_bar)) = 0.67  =>  omega = 2 omega1_bar 0.67^2; V(t) = L0 a omega sin(omega t)
    const AxialMotion m = motion_of("kind = \"periodic\"\nL0 = 0.525\na = 0.2\nomega_ratio = 0.67", beam).motion;
    const double w = 2 * w1 * 0.67 * 0.67;
    CHECK(m.V(t) == Approx(0.525 * 0.2 * w * std::sin(w * t)).epsilon(1e-13));
  }
  {
    const AxialMotion m = motion_of("kind = \"perturbed\"\nL0 = 0.525\neps = 0.0133\nomega_hat_over_omega1 = 11.0", beam).motion;
    CHECK(m.L(t) == Approx(0.525 * (1 + 0.0133 * std::sin(11 * w1 * t))).epsilon(1e-14));
  }
}

TEST_CASE("motion spec: bad input names the field", "[galerkin][io]") {
  struct Bad { const char* body; const char* expect; };
  const Bad cases[] = {
      {"L0 = 0.5", "motion.kind: is required: one of quadratic, repositional"},
      {"kind = 3", "motion.kind: must be a string, got the integer 3"},
      {"kind = \"quadratc\"\nL0 = 0.5", "motion.kind: 'quadratc' is not allowed (did you mean 'quadratic'?)"},
      {"kind = \"quadratic\"\nL0 = 0.5\nV00 = 0.1", "motion.V00: unknown key (did you mean 'V0'?); allowed here: kind, L0, V0, A0"},
      {"kind = \"quadratic\"\nL0 = 0.5\na0 = 0.1", "motion.a0: unknown key (did you mean 'A0'?)"},
      {"kind = \"quadratic\"\nL0 = 0.5\nomega = 3.0", "motion.omega: does not apply to kind = \"quadratic\"; allowed here: kind, L0, V0, A0"},
      {"kind = \"quadratic\"\nL0 = -0.5", "motion.L0: must be a finite number > 0, got -0.5"},
      {"kind = \"quadratic\"\nV0 = 0.1", "motion.L0: is required (a number)"},
      {"kind = \"quadratic\"\nL0 = 0.5\nV0 = nan", "motion.V0: must be a finite number, got nan"},
      {"kind = \"quadratic\"\nL0 = 0.5\nA0 = \"fast\"", "motion.A0: must be a number, got the string \"fast\""},
      {"kind = \"repositional\"\nL0 = 0.5\nc0 = 0.7\nt0 = 0.0", "motion.t0: must be a finite number > 0, got 0"},
      {"kind = \"repositional\"\nL0 = 0.5\nc0 = inf\nt0 = 1.0", "motion.c0: must be a finite number, got inf"},
      {"kind = \"perturbed\"\nL0 = 0.5\neps = 0.01", "motion.omega_hat: is required: give omega_hat or omega_hat_over_omega1"},
      {"kind = \"perturbed\"\nL0 = 0.5\neps = 0.01\nomega_hat = -1.0", "motion.omega_hat: must be a finite number >= 0, got -1"},
      {"kind = \"perturbed\"\nL0 = 0.5\neps = 0.01\nomega_hat_over_omega1 = 11.0", "motion.omega_hat_over_omega1: is relative to the first cantilever frequency"},
      {"kind = \"parabolic\"\nalpha = 0.0", "motion.alpha: must be a finite number > 0, got 0"},
      {"kind = \"periodic\"\nL0 = 0.5\na = 1.0\nomega = 2.0", "motion.a: must satisfy |a| < 1"},
      {"kind = \"periodic\"\nL0 = 0.5\na = 0.2\nomega = 2.0\nomega_ratio = 1.0", "motion.omega: give either omega or omega_ratio, not both"},
      {"kind = \"periodic\"\nL0 = 0.5\na = 0.2\nomega_ratio = 1.0", "motion.omega_ratio: is relative to the first cantilever frequency"},
      {"kind = \"constant\"\nL0 = 0.5\nV0 = 0.0", "motion.V0: does not apply to kind = \"constant\""},
  };
  for (const Bad& b : cases) {
    const std::string msg = motion_error(b.body);
    INFO("input: " << b.body << "\nerror: " << msg);
    CHECK(msg.find(b.expect) != std::string::npos);
  }
}

TEST_CASE("motion validation names the time at which L(t) leaves its bounds", "[galerkin][io]") {
  // L = 0.525 - 0.1145 t reaches L_min = 0.1 at t = 0.425 / 0.1145 = 3.7117903930131 s.
  const MotionSpec m = motion_of("kind = \"quadratic\"\nL0 = 0.525\nV0 = -0.1145");
  CHECK_NOTHROW(validate_motion(m, 0.0, 3.7, 0.1));
  try {
    validate_motion(m, 0.0, 4.0, 0.1);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.field() == "motion");
    CHECK(std::string(e.what()).find("at t = 3.71179039") != std::string::npos);
  }
  // Extrusion past the beam's total length 0.6 m: t = (0.6 - 0.4255) / 0.041 = 4.2560975609756 s.
  const MotionSpec x = motion_of("kind = \"quadratic\"\nL0 = 0.4255\nV0 = 0.041");
  CHECK_THROWS_WITH(validate_motion(x, 0.0, 10.0, 0.01, 0.6), Catch::Contains("leaves [0.01, 0.6] at t = 4.25609756"));
  const MotionSpec p = motion_of("kind = \"periodic\"\nL0 = 0.5\na = -0.9\nomega = 1.0");
  // Periodic, violation inside the span: L = 0.5 (1 + 0.9 cos t) < 0.1 first at t = acos(-8/9).
  CHECK_THROWS_WITH(validate_motion(p, 0.0, 10.0, 0.1), Catch::Contains("at t = " + slidebeam::detail::format_value(std::acos(-8.0 / 9.0)).substr(0, 8)));
  // The parabolic law (6.1.5) is singular at t = 0.
  const MotionSpec q = motion_of("kind = \"parabolic\"\nalpha = 0.3");
  CHECK_THROWS_WITH(validate_motion(q, 0.0, 1.0, 1e-3), Catch::StartsWith("analysis.t_start: must be > 0 for kind = \"parabolic\""));
  CHECK_NOTHROW(validate_motion(q, 0.01, 1.0, 1e-3));
  CHECK_THROWS_WITH(validate_motion(m, 0.0, 1.0, 0.0), Catch::StartsWith("motion.L_min: must be a finite number > 0"));
}

TEST_CASE("galerkin case: parsing routes the galerkin table and keeps every setting", "[galerkin][io]") {
  const CaseSpec c = parse_case(kCase);
  REQUIRE(c.kind() == CaseModel::Galerkin);
  CHECK(c.title == "test");
  const GalerkinCase& g = c.galerkin();
  CHECK(g.options.modes == 4);
  CHECK(g.options.model == GalerkinModel::Linear);
  CHECK(g.motion.kind == "quadratic");
  CHECK(g.motion.motion.L(1.0) == Approx(0.525 - 0.1145).epsilon(1e-15));
  CHECK(g.run.solver == GalerkinSolver::RungeKutta);
  CHECK(g.min_length == Approx(1e-3 * 0.525));
  CHECK(result_columns(c) == std::vector<std::string>{"t", "L", "tip_deflection", "energy", "q1", "q2", "q3", "q4"});
  CHECK_THROWS_WITH(build_model(c), Catch::StartsWith("galerkin: a Galerkin modal case has no finite-element model"));

  const CaseSpec s = load_case_file(example_path("galerkin-spaghetti"));
  CHECK(s.galerkin().options.damping.kind == ModalDamping::Kind::YuhYoung);
  CHECK(s.galerkin().motion.motion.V(2.0) == -0.1145);
  const CaseSpec p = load_case_file(example_path("galerkin-parametric"));
  CHECK(p.galerkin().options.model == GalerkinModel::Nonlinear);
  const double w1 = kBeta1 * kBeta1 * std::sqrt(kE * kI / (kRho * kA)) / (0.525 * 0.525);
  CHECK(p.galerkin().motion.motion.at(0.01).dV == Approx(0.525 * 0.2 * std::pow(2 * w1, 2) * std::cos(2 * w1 * 0.01)).epsilon(1e-12));
  CHECK(load_case_file(example_path("galerkin-reverse-spaghetti")).galerkin().motion.motion.L(10.0) == Approx(0.8355).epsilon(1e-15));
  // A misspelt [galerkin] falls to the frame parser, which still points at it.
  CHECK(galerkin_error_of(replace(kCase, "[galerkin]", "[galerkn]")).find("galerkn: unknown key (did you mean 'galerkin'?)") == 0);
  CHECK(galerkin_error_of(replace(kCase, "[galerkin]", "[other]")).find("beam: [beam] belongs to a sliding-beam model: add a [galerkin] table") == 0);
}

TEST_CASE("galerkin case: bad input names the field and the value", "[galerkin][io]") {
  struct Bad { const char* from; const char* to; const char* expect; };
  const Bad cases[] = {
      {"E = 68.96e9", "E = -1.0", "beam.E: must be a finite number > 0, got -1"},
      {"rho = 3144.3858", "rho = 0", "beam.rho: must be a finite number > 0, got 0"},
      {"rho = 3144.3858", "rhoo = 3144.3858", "beam.rhoo: unknown key (did you mean 'rho'?)"},
      {"[beam]", "length = -1.0\n[beam]", "length: unknown key"},
      {"modes = 4", "modes = 0", "galerkin.modes: must be in 1..30, got 0"},
      {"modes = 4", "modes = 4.5", "galerkin.modes: must be an integer, got the number 4.5"},
      {"support = \"cantilever\"", "support = \"cantilevr\"", "galerkin.support: 'cantilevr' is not allowed (did you mean 'cantilever'?)"},
      {"model = \"linear\"", "model = \"nonlinaer\"", "galerkin.model: 'nonlinaer' is not allowed (did you mean 'nonlinear'?)"},
      {"damping = \"none\"", "damping = \"constant\"", "galerkin.zeta: is required with damping = \"constant\""},
      {"damping = \"none\"", "damping = \"constant\"\nzeta = [0.01, -0.02]", "galerkin.zeta[1]: must be a finite number >= 0, got -0.02"},
      {"damping = \"none\"", "damping = \"none\"\nzeta = [0.01]", "galerkin.zeta: only applies with damping = \"constant\""},
      {"damping = \"none\"", "damping = \"yuhyoung\"", "galerkin.damping: 'yuhyoung' is not allowed (did you mean 'yuh-young'?)"},
      {"damping = \"none\"", "gravity = nan", "galerkin.gravity: must be a finite number, got nan"},
      {"damping = \"none\"", "mode = 3", "galerkin.mode: unknown key (did you mean 'modes'?)"},
      {"q0 = [0.01, 0.0, 0.0, 0.0]", "q0 = [0.01, 0.0]", "initial.q0: needs 4 entries (galerkin.modes = 4), got 2"},
      {"q0 = [0.01, 0.0, 0.0, 0.0]", "q0 = [0.01, 0.0, \"x\", 0.0]", "initial.q0[2]: must be a number, got the string \"x\""},
      {"q0 = [0.01, 0.0, 0.0, 0.0]", "qdot0 = [0.0, 0.0, 0.0, inf]", "initial.qdot0[3]: must be a finite number, got inf"},
      {"q0 = [0.01, 0.0, 0.0, 0.0]", "q0 = [0.01, 0.0, 0.0, 0.0]\ntip_deflection = 0.01", "initial.tip_deflection: give either tip_deflection"},
      {"q0 = [0.01, 0.0, 0.0, 0.0]", "tip_deflection = 0.01\nshape = \"mode2\"", "initial.shape: 'mode2' is not allowed (did you mean 'mode1'?)"},
      {"q0 = [0.01, 0.0, 0.0, 0.0]", "shape = \"static\"", "initial.shape: only applies with initial.tip_deflection"},
      {"q0 = [0.01, 0.0, 0.0, 0.0]", "", "initial: give q0 and/or qdot0 (modal), or tip_deflection"},
      {"t_end = 1.0", "t_end = -1.0", "analysis.t_end: must be greater than t_start = 0, got -1"},
      {"t_end = 1.0", "t_ned = 1.0", "analysis.t_ned: unknown key (did you mean 't_end'?)"},
      {"solver = \"rk45\"", "solver = \"rk4\"", "analysis.solver: 'rk4' is not allowed (did you mean 'rk45'?)"},
      {"solver = \"rk45\"", "solver = \"newmark\"", "analysis.dt: is required (a number)"},
      {"solver = \"rk45\"", "solver = \"newmark\"\nrtol = 1e-6\ndt = 0.001", "analysis.rtol: only applies to solver = \"rk45\""},
      {"solver = \"rk45\"", "solver = \"newmark\"\ndt = 0.003", "analysis.output_dt: must be a whole multiple of dt = 0.003"},
      {"solver = \"rk45\"", "solver = \"generalized-alpha\"\ndt = 0.001\nrho_inf = 1.5", "analysis.rho_inf: must be in [0, 1], got 1.5"},
      {"solver = \"rk45\"", "rho_inf = 0.5", "analysis.rho_inf: only applies to solver = \"generalized-alpha\""},
      {"solver = \"rk45\"", "rtol = 0.0", "analysis.rtol: must be a finite number in [1e-15, 1)"},
      {"solver = \"rk45\"", "rtol = 1e-30", "round-off), got 1e-30"},
      {"output_dt = 0.01", "output_dt = -0.01", "analysis.output_dt: must be a finite number >= 0, got -0.01"},
      {"output_dt = 0.01", "min_length = 0.0", "analysis.min_length: must be a finite number > 0, got 0"},
      // The motion over the span: L = 0.525 - 0.1145 t reaches min_length 0.3 at t = 1.9650655021834 s.
      {"output_dt = 0.01", "min_length = 0.3\nt_end = 2.5", ""},
      {"V0 = -0.1145", "V0 = -0.1145\nomega = 1.0", "motion.omega: does not apply to kind = \"quadratic\""},
  };
  for (const Bad& b : cases) {
    std::string text = replace(kCase, b.from, b.to);
    if (std::string(b.to).find("t_end = 2.5") != std::string::npos) text = replace(text, "t_end = 1.0\n", "");
    const std::string msg = galerkin_error_of(text);
    INFO("input: " << b.to << "\nerror: " << msg);
    if (*b.expect) {
      CHECK(msg.find(b.expect) != std::string::npos);
    } else {
      CHECK(msg.find("motion: the free length L(t) leaves [0.3, inf] at t = 1.96506550") == 0);
    }
  }
  // Beam total length limits an extrusion.
  std::string ext = replace(replace(kCase, "V0 = -0.1145", "V0 = 0.1145"), "A = 4.3434e-5", "A = 4.3434e-5\nlength = 0.6");
  CHECK(galerkin_error_of(ext).find("motion: the free length L(t) leaves [0.0005250000000000001, 0.6] at t = 0.65502183") == 0);
  CHECK(galerkin_error_of(replace(ext, "length = 0.6", "length = 0.0")).find("beam.length: must be a finite number > 0, got 0") == 0);
  // Parabolic extrusion from t = 0 is rejected; from t_start > 0 it runs.
  std::string par = replace(kCase, "kind = \"quadratic\"\nL0 = 0.525\nV0 = -0.1145", "kind = \"parabolic\"\nalpha = 0.3");
  CHECK(galerkin_error_of(par).find("analysis.t_start: must be > 0 for kind = \"parabolic\"") == 0);
  const CaseSpec pc = parse_case(replace(par, "t_end = 1.0", "t_start = 0.25\nt_end = 1.0"));
  CHECK(pc.galerkin().min_length == Approx(1e-3 * 0.3 * 0.5));  // default: 1e-3 L(t_start), L(0.25) = 0.15 m
}

TEST_CASE("galerkin case: V = 0 free vibration at the exact cantilever frequency (CSV zero crossings)", "[galerkin][io]") {
  const double L = 0.4255, d = 0.01;
  const double w = kBeta1 * kBeta1 * std::sqrt(kE * kI / (kRho * kA)) / (L * L), T = 2 * M_PI / w;
  std::string text = replace(kCase, "kind = \"quadratic\"\nL0 = 0.525\nV0 = -0.1145", "kind = \"constant\"\nL0 = 0.4255");
  text = replace(text, "q0 = [0.01, 0.0, 0.0, 0.0]", "tip_deflection = 0.01\nshape = \"mode1\"");
  text = replace(text, "t_end = 1.0", "t_end = " + slidebeam::detail::format_value(10 * T) + "\nrtol = 1e-11\natol = 1e-14");
  text = replace(text, "output_dt = 0.01", "output_dt = " + slidebeam::detail::format_value(T / 400));
  const RunOutcome r = run_case(parse_case(text));
  REQUIRE(r.completed);
  REQUIRE(r.table.rows.size() == 4001);
  const int tip = r.table.column("tip_deflection"), E = r.table.column("energy");
  CHECK(r.table.rows.front()[tip] == Approx(d).epsilon(1e-14));  // the tip convention: d at S = 1
  const auto up = up_crossings(r.table, tip);
  REQUIRE(up.size() == 10);
  const double period = (up.back() - up.front()) / 9.0;
  INFO("period from crossings " << period << " s, exact " << T << " s, relative error " << period / T - 1);
  // RK45 at rtol 1e-11 over 10 periods: phase drift ~1e-11 (measured 7e-15); linear
  // interpolation at a zero of a cosine (zero curvature there) errs by O((w h)^3 h), and the
  // same at every crossing, so the mean period is unaffected.
  CHECK(period == Approx(T).epsilon(1e-11));
  // Energy: mode 1 with tip d stores EI/2 int w''^2 = EI beta1^4 d^2 / (8 L^3) (phi1(1) = 2 for
  // the orthonormal mode); the undamped V = 0 model keeps it.
  const double U = kE * kI * std::pow(kBeta1, 4) * d * d / (8 * L * L * L);
  for (const auto& row : r.table.rows) CHECK(row[E] == Approx(U).epsilon(1e-9));

  // Newmark (trapezoidal) on the same case: exact discrete solution q0 cos(w_h t), tan(w_h dt/2) = w dt/2.
  std::string nm = replace(text, "solver = \"rk45\"", "solver = \"newmark\"\ndt = " + slidebeam::detail::format_value(T / 64));
  nm = replace(nm, "\nrtol = 1e-11\natol = 1e-14", "");
  nm = replace(nm, "output_dt = " + slidebeam::detail::format_value(T / 400), "output_dt = " + slidebeam::detail::format_value(T / 32));
  const RunOutcome rn = run_case(parse_case(nm));
  REQUIRE(rn.completed);
  REQUIRE(rn.table.rows.size() == 321);
  const double dt = T / 64, wh = 2.0 / dt * std::atan(w * dt / 2.0);
  double err = 0.0;
  for (const auto& row : rn.table.rows) err = std::max(err, std::abs(row[tip] - d * std::cos(wh * row[0])));
  INFO("Newmark: max deviation from the exact discrete solution " << err << " m");
  CHECK(err <= 1e-12 * d);  // Newton to 1e-10 of the residual on a linear system: round-off level
}

TEST_CASE("galerkin case: static tip-load initial shape stores the beam-theory energy 3 EI d^2 / (2 L^3)", "[galerkin][io]") {
  // eta = (d/L0)(3S^2 - S^3)/2 projected on 12 modes; the modal strain energy converges to
  // the exact bending energy of the statically deflected cantilever (tip stiffness 3EI/L^3).
  const double L = 0.525, d = 0.02;
  std::string text = replace(kCase, "modes = 4", "modes = 12");
  text = replace(text, "q0 = [0.01, 0.0, 0.0, 0.0]", "tip_deflection = 0.02");
  text = replace(text, "t_end = 1.0", "t_end = 1e-4");
  const CaseSpec c = parse_case(replace(text, "V0 = -0.1145", "V0 = 0.0"));
  const RunOutcome r = run_case(c);
  REQUIRE(r.completed);
  const auto& first = r.table.rows.front();
  CHECK(first[2] == Approx(d).epsilon(1e-14));
  const double U = 3 * kE * kI * d * d / (2 * L * L * L);
  INFO("modal energy " << first[3] << " J, beam theory " << U << " J");
  // Modal series of the tip-load shape: q_i ~ phi_i(1) / beta_i^4 (integrate by parts four
  // times; the shear at the tip is the only boundary term), so the missing energy
  // sum_{i>N} beta_i^4 q_i^2 ~ sum_{i>N} beta_i^-4 falls like N^-3: measured relative errors
  // 6.2e-4 (N = 4), 8.0e-5 (8), 2.37e-5 (12), 5.1e-6 (20).
  CHECK(first[3] == Approx(U).epsilon(3e-5));
  CHECK(std::abs(first[4]) > 10 * std::abs(first[5]));  // mode 1 dominates

  // Clamped-clamped: deflection d at mid-span under a central load stores 96 EI d^2 / L^3
  // (mid-span stiffness 192 EI/L^3); the moment's kink slows the series (measured relative
  // errors 6.6e-3 (N = 4), 1.0e-3 (8), 3.3e-4 (12), 7.6e-5 (20)), and the antisymmetric
  // modes 2, 4, ... get nothing.
  const RunOutcome cc = run_case(parse_case(replace(replace(text, "V0 = -0.1145", "V0 = 0.0"), "\"cantilever\"", "\"clamped-clamped\"")));
  REQUIRE(cc.completed);
  const auto& c0 = cc.table.rows.front();
  CHECK(c0[2] == Approx(d).epsilon(1e-14));
  CHECK(c0[3] == Approx(96 * kE * kI * d * d / (L * L * L)).epsilon(4e-4));
  for (int i = 1; i < 12; i += 2) CHECK(std::abs(c0[4 + i]) < 1e-14 * std::abs(c0[4]));
}

TEST_CASE("galerkin case: examples run and stream every row through the callbacks", "[galerkin][io]") {
  for (const char* name : {"galerkin-spaghetti", "galerkin-reverse-spaghetti", "galerkin-parametric"}) {
    const CaseSpec c = load_case_file(example_path(name));
    std::vector<std::string> header;
    std::size_t streamed = 0;
    const RunOutcome r = run_case(
        c, [&](const std::vector<std::string>& h) { header = h; }, [&](const std::vector<double>&) { ++streamed; });
    INFO(name << ": " << r.message);
    REQUIRE(r.completed);
    CHECK(header == r.table.columns);
    CHECK(streamed == r.table.rows.size());
    CHECK(r.table.rows.back()[0] == Approx(c.galerkin().run.t_end).epsilon(1e-14));
    CHECK(r.table.rows.front()[2] == Approx(c.galerkin().tip_deflection).epsilon(1e-14));
    CHECK(r.table.rows.back()[1] == Approx(c.galerkin().motion.motion.L(c.galerkin().run.t_end)).epsilon(1e-14));
  }
}

TEST_CASE("galerkin case: a cancellation request stops the run and keeps the rows", "[galerkin][io]") {
  for (const char* solver : {"solver = \"rk45\"", "solver = \"newmark\"\ndt = 0.001"}) {
    const CaseSpec c = parse_case(replace(kCase, "solver = \"rk45\"", solver));
    clear_cancel();
    std::size_t rows = 0;
    const RunOutcome r = run_case(c, {}, [&](const std::vector<double>&) {
      if (++rows == 5) request_cancel();  // as the CLI's SIGINT handler does
    });
    clear_cancel();
    INFO(solver << ": " << r.message);
    CHECK(r.interrupted);
    CHECK_FALSE(r.completed);
    CHECK(r.table.rows.size() >= 5);
    CHECK(r.table.rows.size() <= 6);
    CHECK(r.message.find("interrupted") != std::string::npos);
  }
}
