// Finite-element sliding-beam case files ([sliding] route), bad input (issue #9): every
// error path names the dotted field and the value. Expected numbers are exact: the
// crossing times of the constant-velocity law L = L0 + V0 t (4.1.32) with the bound,
// t = (L_bound - L0) / V0, to the 1e-9-of-span bisection of AxialMotion::check_bounds.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

// The Yuh & Young / Stylianou aluminium strip of chapters 4 and 6; every table of a
// [sliding] case with a non-default value, so each key can be broken in turn.
const std::string kFull = R"(
title = "sliding io test"
description = "every table"
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
total_length = 1.0
[channel]
exit = [0.1, -0.2]
angle = 30.0
[motion]
kind = "quadratic"
L0 = 0.4255
V0 = 0.041
A0 = 0.0
[sliding]
formulation = "cc"
elements = 4
strain = "cgsm"
far_end = "free"
gravity = [0.0, -9.81]
[damping]
kind = "rayleigh"
alpha = 0.1
beta = 1e-5
[[loads]]
f1 = 0.0
f2 = 0.01
moment = 0.0
history = "table"
times = [0.0, 0.01]
values = [0.0, 1.0]
[initial]
tip_deflection = 0.01
velocity = "mesh"
increments = 4
[analysis]
t_start = 0.0
t_end = 0.02
dt = 0.005
integrator = "newmark"
beta = 0.25
gamma = 0.5
rho_inf = 1.0
newton = "full"
energy_tolerance = 1e-12
absolute_energy_tolerance = 0.0
residual_tolerance = 1e-8
max_iterations = 20
max_cutbacks = 2
[output]
every = 1
)";

// The minimal case (defaults everywhere else).
const std::string kMin = R"(
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "quadratic"
L0 = 0.4255
V0 = 0.041
[sliding]
elements = 4
[analysis]
t_end = 0.02
dt = 0.005
)";

/// {field, message} of the InputError parse_case throws; {"", ""} if it accepts the text.
std::pair<std::string, std::string> sliding_error_of(const std::string& text) {
  try {
    (void)parse_case(text, "sliding.toml");
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"", ""};
}

void require_error(const std::string& text, const std::string& field, const std::string& needle) {
  const auto [f, what] = sliding_error_of(text);
  INFO(what);
  CHECK(f == field);
  CHECK(what.find(needle) != std::string::npos);
}

/// The number after "at t = " in a motion error.
double time_in(const std::string& what) {
  const auto pos = what.find("at t = ");
  REQUIRE(pos != std::string::npos);
  return std::strtod(what.c_str() + pos + 7, nullptr);
}

}  // namespace

TEST_CASE("sliding case: the test cases parse and route to the sliding model", "[sliding][io]") {
  const CaseSpec full = parse_case(kFull, "full.toml");
  REQUIRE(full.kind() == CaseModel::Sliding);
  CHECK(full.sliding().options.elements == 4);
  CHECK(full.sliding().loads.size() == 1);
  REQUIRE(full.sliding().initial_tip_deflection);
  CHECK(*full.sliding().initial_tip_deflection == 0.01);
  CHECK(parse_case(kMin).kind() == CaseModel::Sliding);
}

TEST_CASE("sliding case: an unknown key in any table is named, with a did-you-mean", "[sliding][io]") {
  struct Typo {
    std::string after, line, field, suggestion;
  };
  const std::vector<Typo> typos = {
      {"title = \"sliding io test\"", "analysys = 1", "analysys", "'analysis'"},
      {"rho = 3144.3858", "rhoo = 1.0", "beam.rhoo", "'rho'"},
      {"angle = 30.0", "angel = 1.0", "channel.angel", "'angle'"},
      {"V0 = 0.041", "Vo = 1.0", "motion.Vo", "'V0'"},
      {"elements = 4", "elemnts = 4", "sliding.elemnts", "'elements'"},
      {"alpha = 0.1", "alfa = 0.1", "damping.alfa", "'alpha'"},
      {"moment = 0.0", "momnet = 0.0", "loads[0].momnet", "'moment'"},
      {"increments = 4", "tip_deflecton = 0.1", "initial.tip_deflecton", "'tip_deflection'"},
      {"max_cutbacks = 2", "max_cutback = 2", "analysis.max_cutback", "'max_cutbacks'"},
      {"every = 1", "evry = 2", "output.evry", "'every'"},
  };
  for (const auto& t : typos) {
    const std::string text = replace(kFull, t.after, t.after + "\n" + t.line);
    const auto [f, what] = sliding_error_of(text);
    INFO(what);
    CHECK(f == t.field);
    CHECK(what.find("unknown key (did you mean " + t.suggestion + "?)") != std::string::npos);
  }
  // a misspelt model table is caught before the frame parser guesses
  require_error(replace(kMin, "[sliding]", "[slidng]"), "slidng", "unknown key (did you mean 'sliding'?)");
}

TEST_CASE("sliding case: non-positive or non-finite section properties", "[sliding][io]") {
  for (const char* key : {"E", "A", "I", "rho"}) {
    const std::string line = std::string(key) + " = ";
    const auto pos = kMin.find("\n" + line);
    REQUIRE(pos != std::string::npos);
    const auto eol = kMin.find('\n', pos + 1);
    for (const char* bad : {"0.0", "-1.0", "nan", "inf", "-inf"}) {
      const std::string text = kMin.substr(0, pos + 1) + line + bad + kMin.substr(eol);
      const auto [f, what] = sliding_error_of(text);
      INFO(what);
      CHECK(f == std::string("beam.") + key);
      CHECK(what.find("must be a finite number > 0, got ") != std::string::npos);
    }
  }
  require_error(replace(kMin, "E = 68.96e9", "E = -2"), "beam.E", "got -2");
}

TEST_CASE("sliding case: element count 1..1e5", "[sliding][io]") {
  require_error(replace(kMin, "elements = 4", "elements = 0"), "sliding.elements", "must be in 1..100000 (the sliding-beam limit), got 0");
  require_error(replace(kMin, "elements = 4", "elements = -3"), "sliding.elements", "got -3");
  require_error(replace(kMin, "elements = 4", "elements = 100001"), "sliding.elements", "got 100001");
  require_error(replace(kMin, "elements = 4", "elements = 4000000000"), "sliding.elements", "integer out of range: must be in -1e9..1e9, got 4000000000");
  require_error(replace(kMin, "elements = 4", "elements = 4.0"), "sliding.elements", "must be an integer, got the number 4");
  CHECK(sliding_error_of(replace(kMin, "elements = 4", "elements = 100000")).first.empty());
  CHECK(sliding_error_of(replace(kMin, "elements = 4", "elements = 1")).first.empty());
}

TEST_CASE("sliding case: strain measure and membrane strain belong to their formulations", "[sliding][io]") {
  for (const char* f : {"ul", "stretched", "linear"})
    require_error(replace(kMin, "elements = 4", std::string("elements = 4\nformulation = \"") + f + "\"\nstrain = \"cesm\""),
                  "sliding.strain", "applies to formulation = \"cc\" only");
  for (const char* f : {"cc", "linear"})
    require_error(replace(kMin, "elements = 4", std::string("elements = 4\nformulation = \"") + f + "\"\nmembrane = \"pointwise\""),
                  "sliding.membrane", "applies to formulation = \"ul\" or \"stretched\" only");
  for (const char* f : {"ul", "stretched"})
    CHECK(sliding_error_of(replace(kMin, "elements = 4", std::string("elements = 4\nformulation = \"") + f + "\"\nmembrane = \"pointwise\""))
              .first.empty());
  require_error(replace(kMin, "elements = 4", "elements = 4\nformulation = \"cx\""), "sliding.formulation",
                "'cx' is not allowed (did you mean 'cc'?)");
  require_error(replace(kMin, "elements = 4", "elements = 4\nstrain = \"cgms\""), "sliding.strain", "(did you mean 'cgsm'?)");
}

TEST_CASE("sliding case: the initial static deflection", "[sliding][io]") {
  const std::string both = replace(kFull, "tip_deflection = 0.01", "tip_deflection = 0.01\ntip_load = [0.0, 1.0, 0.0]");
  require_error(both, "initial", "give one of tip_load, tip_deflection or mode (with amplitude), not several");
  require_error(replace(kFull, "tip_deflection = 0.01", "tip_deflection = 0.0"), "initial.tip_deflection", "must be nonzero");
  require_error(replace(kFull, "tip_deflection = 0.01", "tip_deflection = -0.0"), "initial.tip_deflection", "must be nonzero");
  // a cantilever's tip under a tip load stays within |d| < L(t_start) = 0.4255 m
  require_error(replace(kFull, "tip_deflection = 0.01", "tip_deflection = 0.851"), "initial.tip_deflection",
                "must be smaller in magnitude than the free length L(t_start) = 0.425");
  require_error(replace(kFull, "tip_deflection = 0.01", "tip_deflection = -0.4255"), "initial.tip_deflection", "got -0.425");
  require_error(replace(kFull, "tip_deflection = 0.01", "tip_load = [0.0, 1.0]"), "initial.tip_load", "must be [f1, f2, moment]");
  require_error(replace(kFull, "tip_deflection = 0.01", "tip_load = [0.0, \"1\", 0.0]"), "initial.tip_load", "entries must be numbers");
  require_error(replace(kFull, "increments = 4", "increments = 0"), "initial.increments", "must be in 1..100000, got 0");
  require_error(replace(kFull, "increments = 4", "increments = 1000000000"), "initial.increments", "must be in 1..100000, got 1000000000");
  require_error(replace(kFull, "velocity = \"mesh\"", "velocity = \"mass\""), "initial.velocity", "'mass' is not allowed");
  // the clamped far end fixes u2 and theta at the tip: a preload or transverse tip load would vanish
  const std::string clamped = replace(kFull, "far_end = \"free\"", "far_end = \"clamped\"");
  require_error(clamped, "initial.tip_deflection", "needs sliding.far_end = \"free\"");
  const std::string clamped_load = replace(clamped, "tip_deflection = 0.01", "");
  require_error(clamped_load, "loads[0].f2", "acts on a DOF that sliding.far_end = \"clamped\" fixes (only f1 acts there), got 0.01");
  CHECK(sliding_error_of(replace(clamped_load, "f2 = 0.01", "f2 = 0.0")).first.empty());
}

TEST_CASE("sliding case: a motion leaving 0 < L <= L_B inside the span is rejected, naming the time", "[sliding][io]") {
  // retraction L = 0.525 - 0.1145 t reaches L_min = 1e-3 L0 at t = 0.999 * 0.525 / 0.1145
  const std::string retract =
      replace(replace(replace(kMin, "V0 = 0.041", "V0 = -0.1145"), "L0 = 0.4255", "L0 = 0.525"), "t_end = 0.02", "t_end = 6.0");
  {
    const auto [f, what] = sliding_error_of(retract);
    INFO(what);
    CHECK(f == "motion");
    CHECK(what.find("the free length L(t) leaves [") != std::string::npos);
    CHECK(what.find("inside the analysis span [0, 6] s") != std::string::npos);
    CHECK(time_in(what) == Approx(0.999 * 0.525 / 0.1145).epsilon(0).margin(1e-8));  // bisection to 6e-9 s
  }
  // the same case as a file (tests/io/cases/sliding_retracts_to_zero.toml)
  try {
    (void)load_case_file(std::string(SLIDEBEAM_SOURCE_DIR) + "/tests/io/cases/sliding_retracts_to_zero.toml");
    FAIL("accepted a retraction to zero");
  } catch (const InputError& e) {
    CHECK(time_in(e.what()) == Approx(0.999 * 0.525 / 0.1145).epsilon(0).margin(1e-8));
  }
  // extrusion past the total length L_B = 0.5 m: L0 + V0 t = 0.5 at t = 0.0745 / 0.041
  {
    const std::string text = replace(replace(kMin, "t_end = 0.02", "t_end = 5.0"), "rho = 3144.3858", "rho = 3144.3858\ntotal_length = 0.5");
    const auto [f, what] = sliding_error_of(text);
    INFO(what);
    CHECK(f == "motion");
    CHECK(time_in(what) == Approx(0.0745 / 0.041).epsilon(0).margin(1e-8));
  }
  // an oscillating law: periodic L0 (1 - a cos w t) with a = 0.5, L_B = 0.6 m first exceeds
  // it where cos w t = (1 - 0.6/0.4255)/0.5, i.e. t = acos(-0.8202...) / w
  {
    const std::string per = replace(replace(kMin, "kind = \"quadratic\"\nL0 = 0.4255\nV0 = 0.041", "kind = \"periodic\"\nL0 = 0.4255\na = 0.5\nomega = 10.0"),
                                    "rho = 3144.3858", "rho = 3144.3858\ntotal_length = 0.6");
    const std::string text = replace(per, "t_end = 0.02", "t_end = 1.0");
    const auto [f, what] = sliding_error_of(text);
    INFO(what);
    CHECK(f == "motion");
    CHECK(time_in(what) == Approx(std::acos((1.0 - 0.6 / 0.4255) / 0.5) / 10.0).epsilon(0).margin(1e-8));
  }
  require_error(replace(kMin, "rho = 3144.3858", "rho = 3144.3858\ntotal_length = 0.0001"), "motion.L_max",
                "the beam's total length must exceed the minimum free length");
}

TEST_CASE("sliding case: the parabolic law needs t_start > 0", "[sliding][io]") {
  const std::string para = replace(kMin, "kind = \"quadratic\"\nL0 = 0.4255\nV0 = 0.041", "kind = \"parabolic\"\nalpha = 0.5");
  require_error(para, "analysis.t_start", "must be > 0 for kind = \"parabolic\"");
  require_error(replace(para, "t_end = 0.02", "t_end = 0.02\nt_start = 0.0"), "analysis.t_start", "got 0");
  require_error(replace(para, "t_end = 0.02", "t_end = 0.02\nt_start = -1.0"), "analysis.t_start", "got -1");
  CHECK(sliding_error_of(replace(para, "t_end = 0.02", "t_end = 0.02\nt_start = 0.01")).first.empty());
  require_error(replace(para, "alpha = 0.5", "alpha = 0.5\nL0 = 1.0"), "motion.L0", "does not apply to kind = \"parabolic\"");
}

TEST_CASE("sliding case: time step and span", "[sliding][io]") {
  require_error(replace(kMin, "dt = 0.005", "dt = 0.0"), "analysis.dt", "must be a finite number > 0, got 0");
  require_error(replace(kMin, "dt = 0.005", "dt = -0.001"), "analysis.dt", "got -0.001");
  require_error(replace(kMin, "dt = 0.005", "dt = 1e-12"), "analysis.dt", "more than 1e9 steps");
  require_error(replace(kMin, "t_end = 0.02", "t_end = 0.0"), "analysis.t_end", "must be greater than");
  require_error(replace(kMin, "t_end = 0.02", "t_end = 0.02\nt_start = 0.02"), "analysis.t_end", "got 0.02");
  require_error(replace(kMin, "t_end = 0.02", "t_end = 0.02\nt_start = 1.0"), "analysis.t_end", "must be greater than");
  require_error(replace(kMin, "dt = 0.005", ""), "analysis.dt", "is required");
  require_error(replace(kFull, "every = 1", "every = 0"), "output.every", "must be >= 1, got 0");
  // generalized-alpha ignores beta and gamma, but a nan there is still bad input
  const std::string ga = replace(kFull, "integrator = \"newmark\"", "integrator = \"generalized-alpha\"");
  require_error(replace(ga, "beta = 0.25", "beta = nan"), "analysis.beta", "must be a finite number, got nan");
  require_error(replace(ga, "gamma = 0.5", "gamma = inf"), "analysis.gamma", "got inf");
}

TEST_CASE("sliding case: nan and inf (TOML literals) in any number are rejected, naming the field", "[sliding][io]") {
  // Every "key = number" line of kFull (and each entry of its number arrays), replaced by
  // nan, inf and -inf in turn. A few keys are checked for range elsewhere; here each must be
  // rejected with the dotted field of the key (for [[loads]]: loads[0]...).
  struct Table {
    std::string header, path;
  };
  const std::vector<Table> tables = {{"[beam]", "beam"},       {"[channel]", "channel"}, {"[motion]", "motion"},
                                     {"[sliding]", "sliding"}, {"[damping]", "damping"}, {"[[loads]]", "loads[0]"},
                                     {"[initial]", "initial"}, {"[analysis]", "analysis"}, {"[output]", "output"}};
  int checked = 0;
  std::string table_path;
  std::size_t line_start = 0;
  while (line_start < kFull.size()) {
    std::size_t eol = kFull.find('\n', line_start);
    if (eol == std::string::npos) eol = kFull.size();
    const std::string line = kFull.substr(line_start, eol - line_start);
    for (const auto& t : tables)
      if (line == t.header) table_path = t.path;
    const auto eq = line.find(" = ");
    if (eq != std::string::npos && !table_path.empty()) {
      const std::string key = line.substr(0, eq), value = line.substr(eq + 3);
      std::vector<std::string> variants;  // the line with one number replaced by a placeholder "@"
      if (value[0] == '[') {
        if (value.find('"') == std::string::npos)
          for (std::size_t k = 1; k < value.size(); ++k)
            if ((value[k - 1] == '[' || value[k - 1] == ' ') && value[k] != ' ') {
              const std::size_t end = value.find_first_of(",]", k);
              variants.push_back(key + " = " + value.substr(0, k) + "@" + value.substr(end));
            }
      } else if (value[0] != '"' && key != "elements" && key != "increments" && key != "max_iterations" && key != "max_cutbacks" &&
                 key != "every") {  // integers: a float literal is a type error, tested above
        variants.push_back(key + " = @");
      }
      for (const auto& v : variants)
        for (const char* bad : {"nan", "inf", "-inf"}) {
          std::string repl = v;
          repl.replace(repl.find('@'), 1, bad);
          const std::string text = kFull.substr(0, line_start) + repl + kFull.substr(eol);
          const auto [f, what] = sliding_error_of(text);
          INFO(repl << " in [" << table_path << "]: " << what);
          REQUIRE_FALSE(f.empty());
          CHECK(f.rfind(table_path, 0) == 0);
          CHECK(what.find(key) != std::string::npos);
          CHECK((what.find("nan") != std::string::npos || what.find("inf") != std::string::npos));
          ++checked;
        }
    }
    line_start = eol + 1;
  }
  CHECK(checked == 3 * 32);  // the 32 numbers of kFull
}

TEST_CASE("sliding case: wrong types and shapes are named", "[sliding][io]") {
  require_error(replace(kMin, "E = 68.96e9", "E = \"68.96e9\""), "beam.E", "must be a number, got the string \"68.96e9\"");
  require_error(replace(kFull, "exit = [0.1, -0.2]", "exit = [0.1]"), "channel.exit", "must be a point [x, y]");
  require_error(replace(kFull, "gravity = [0.0, -9.81]", "gravity = 9.81"), "sliding.gravity", "must be a point [x, y]");
  require_error(replace(kFull, "[[loads]]", "[loads]"), "loads", "must be an array of tables [[loads]]");
  require_error(replace(kMin, "[motion]", "motion = 1\n[motio]"), "motio", "unknown key");
  require_error("sliding = 3\n" + replace(kMin, "[sliding]\nelements = 4", ""), "sliding", "must be a table");
  require_error(replace(kMin, "kind = \"quadratic\"", "kind = \"quadratc\""), "motion.kind", "(did you mean 'quadratic'?)");
  require_error(replace(kFull, "kind = \"rayleigh\"", "kind = \"raleigh\""), "damping.kind", "(did you mean 'rayleigh'?)");
}

TEST_CASE("sliding case: an unreachable preload deflection ends the run with a message, not an exception", "[sliding][io]") {
  // 0.4 m = 0.94 L: the 8-element static solution the secant iteration reaches has looped
  // (tip rotation > pi); the run reports it as a failed analysis with no rows.
  const std::string text = replace(replace(replace(kMin, "elements = 4", "elements = 8"), "[analysis]", "[initial]\ntip_deflection = 0.4\n[analysis]"),
                                   "t_end = 0.02", "t_end = 0.01");
  const CaseSpec c = parse_case(text);
  const RunOutcome r = run_case(c);
  INFO(r.message);
  CHECK_FALSE(r.completed);
  CHECK_FALSE(r.interrupted);
  CHECK(r.message.find("initial.tip_deflection") != std::string::npos);
  CHECK(r.table.rows.empty());
  CHECK(r.table.columns.size() == sliding_columns().size());
}

TEST_CASE("sliding case: gravity is given in global axes (down is down whatever the channel angle), or along J1, J2", "[sliding][io]") {
  // kFull: a channel at 30 degrees and sliding.gravity = [0, -9.81] (global): along
  // J1 = (cos 30, sin 30) and J2 = (-sin 30, cos 30) that is (-9.81 sin 30, -9.81 cos 30).
  const Eigen::Vector2d g = parse_case(kFull, "full.toml").sliding().gravity;
  CHECK(g.x() == Approx(-9.81 * 0.5).epsilon(1e-15));
  CHECK(g.y() == Approx(-9.81 * std::sqrt(3.0) / 2.0).epsilon(1e-15));
  const std::string channel_axes = replace(kFull, "gravity = [0.0, -9.81]", "gravity_channel = [0.0, -9.81]");
  CHECK(parse_case(channel_axes, "full.toml").sliding().gravity == Eigen::Vector2d(0.0, -9.81));
  require_error(replace(kFull, "gravity = [0.0, -9.81]", "gravity = [0.0, -9.81]\ngravity_channel = [0.0, -9.81]"),
                "sliding.gravity_channel", "not both");
  // A beam extruded to the left (angle 180 degrees: J2 points down) under global gravity
  // sags down, as the one extruded to the right: the same motion mirrored, so the tip
  // deflection along J2 changes sign and the global tip height is the same.
  const std::string base = replace(kMin, "elements = 4", "elements = 4\ngravity = [0.0, -9.81]");
  const RunOutcome right = run_case(parse_case(base));
  const RunOutcome left = run_case(parse_case(base + "[channel]\nangle = 180.0\n"));
  REQUIRE(right.completed);
  REQUIRE(left.completed);
  const auto col = [](const RunOutcome& r, const char* name) { return r.table.rows.back()[r.table.column(name)]; };
  CHECK(col(right, "tip_deflection") < -1e-6);
  CHECK(col(left, "tip_deflection") == Approx(-col(right, "tip_deflection")).epsilon(1e-9));
  CHECK(col(left, "tip_y") == Approx(col(right, "tip_y")).epsilon(1e-9));
  CHECK(col(left, "tip_x") == Approx(-col(right, "tip_x")).epsilon(1e-9));
}
