// [analysis] integrator = "ida" in case files (io/case_ida.hpp, docs/ida.md): frame and
// sliding cases run with SUNDIALS IDA agree with the fixed-step integrators, checked as an
// independent method: IDA is error-controlled (its own error is ~100x below the differences
// checked), the trapezoidal Newmark rule is second order, so |N(h) - IDA| / |N(h/2) - IDA|
// must be ~4 (both converge to the same solution as dt -> 0 and rtol -> 0).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#if defined(SLIDEBEAM_HAVE_IDA)
#include "slidebeam/io/case_ida.hpp"
#endif

using namespace slidebeam;
using namespace slidebeam::io;

namespace {

CaseSpec ida_example(const char* name, std::initializer_list<const char*> args) {
  std::vector<CaseOverride> ov;
  for (const char* a : args) ov.push_back(parse_override(a));
  return parse_case_with_overrides(read_text_file(std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/" + name + ".toml"), name, ov);
}

/// max over rows and the given columns of |a - b|; the tables must share the time grid.
double max_history_difference(const ResultTable& a, const ResultTable& b, std::initializer_list<const char*> cols) {
  REQUIRE(a.rows.size() == b.rows.size());
  const int ta = a.column("t"), tb = b.column("t");
  double d = 0.0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    REQUIRE(a.rows[i][ta] == Approx(b.rows[i][tb]).margin(1e-12));
    for (const char* c : cols) d = std::max(d, std::abs(a.rows[i][a.column(c)] - b.rows[i][b.column(c)]));
  }
  return d;
}

ResultTable run_table(const CaseSpec& c) {
  RunOutcome r = run_case(c);
  REQUIRE(r.completed);
  return r.table;
}

}  // namespace

TEST_CASE("ida case: rtol, atol, max_order, max_steps need integrator = \"ida\"", "[io][ida]") {
  for (const char* key : {"rtol", "max_steps"}) {
    INFO(key);
    try {
      const std::string set = std::string("analysis.") + key + "=10";
      ida_example("bathe-pendulum", {set.c_str()});
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.field() == std::string("analysis.") + key);
      CHECK_THAT(e.what(), Catch::Contains("applies to integrator = \"ida\" only"));
    }
  }
}

#if defined(SLIDEBEAM_HAVE_IDA)

TEST_CASE("ida case: the analysis keys reach the IDA settings", "[io][ida]") {
  const CaseSpec c = ida_example("bathe-pendulum", {"analysis.integrator=ida", "analysis.rtol=1e-7", "analysis.atol=1e-9", "analysis.max_order=3",
                                                          "analysis.max_steps=5000"});
  REQUIRE(c.frame().dyn.ida.enabled);
  const IdaSettings s = ida_settings(c.frame().dyn.ida, c.frame().dyn.settings);
  CHECK(s.rtol == 1e-7);
  CHECK(s.atol == 1e-9);
  CHECK(s.max_order == 3);
  CHECK(s.max_steps == 5000);  // the key the step-limit message names
  CHECK(s.dt_out == 0.01);  // the case's dt is the output interval
  CHECK(s.t_end == 10.0);
  for (const char* bad : {"analysis.max_order=6", "analysis.max_steps=0", "analysis.rtol=0", "analysis.rtol=1.5", "analysis.rtol=1e-30", "analysis.atol=-1"}) {
    INFO(bad);
    CHECK_THROWS_AS(ida_example("bathe-pendulum", {"analysis.integrator=ida", bad}), InputError);
  }
  const CaseSpec s2 = ida_example("reverse-spaghetti", {"analysis.integrator=ida", "analysis.rtol=1e-7"});
  CHECK(s2.sliding().ida.enabled);
  CHECK(s2.sliding().ida.rtol == 1e-7);
}

TEST_CASE("ida case: Bathe pendulum (frame dynamics) agrees with trapezoidal Newmark as dt -> 0", "[io][ida]") {
  // 2 s of the swing (tip displacement up to 3.04 m). Measured over tip_u1, tip_u2:
  // max |N(h) - IDA| = 8.63e-4 m (h = 0.01 s), 2.16e-4 (h/2), 5.40e-5 (h/4), 1.35e-5 (h/8):
  // ratio 4.00; IDA at rtol 1e-8 vs 1e-10 differs by 2.3e-8 m, so the IDA reference error
  // is negligible here.
  const ResultTable ida = run_table(ida_example("bathe-pendulum", {"analysis.t_end=2", "analysis.integrator=ida", "analysis.rtol=1e-9",
                                                                   "analysis.atol=1e-9"}));
  REQUIRE(ida.rows.size() == 201);  // the output grid k dt, dt = 0.01 s
  CHECK(ida.rows[137][0] == Approx(1.37).margin(1e-14));
  const ResultTable n1 = run_table(ida_example("bathe-pendulum", {"analysis.t_end=2"}));
  const ResultTable n2 = run_table(ida_example("bathe-pendulum", {"analysis.t_end=2", "analysis.dt=0.005", "output.every=2"}));
  const double e1 = max_history_difference(n1, ida, {"tip_u1", "tip_u2"});
  const double e2 = max_history_difference(n2, ida, {"tip_u1", "tip_u2"});
  INFO("e1 = " << e1 << ", e2 = " << e2);
  CHECK(e1 < 1e-3);
  CHECK(e1 / e2 == Approx(4.0).margin(0.2));  // second order: the same limit
}

TEST_CASE("ida case: reverse spaghetti (sliding, 1 s) agrees with Newmark as dt -> 0", "[io][ida]") {
  // Tip deflection history at 0.01 s. Measured: max |N(h) - IDA| = 5.15e-5 m (h = 1e-3 s),
  // 1.24e-5 (h/2), 3.04e-6 (h/4), 7.57e-7 (h/8): ratios 4.16, 4.06, 4.02; IDA at rtol 1e-8
  // vs 1e-10 differs by 4.8e-10 m.
  const ResultTable ida = run_table(ida_example("reverse-spaghetti", {"analysis.t_end=1", "analysis.integrator=ida", "analysis.rtol=1e-8",
                                                                      "analysis.atol=1e-10"}));
  REQUIRE(ida.rows.size() == 101);  // output.every = 10 outputs of dt = 1e-3 s
  const ResultTable n1 = run_table(ida_example("reverse-spaghetti", {"analysis.t_end=1"}));
  const ResultTable n2 = run_table(ida_example("reverse-spaghetti", {"analysis.t_end=1", "analysis.dt=5e-4", "output.every=20"}));
  const double e1 = max_history_difference(n1, ida, {"tip_deflection"});
  const double e2 = max_history_difference(n2, ida, {"tip_deflection"});
  INFO("e1 = " << e1 << ", e2 = " << e2);
  CHECK(e1 < 1e-4);  // 1 % of the 1 cm initial deflection
  CHECK(e1 / e2 == Approx(4.0).margin(0.3));  // second order: the same limit
  // Same start: the static preload and t = 0 row are integrator independent.
  CHECK(ida.rows[0][ida.column("tip_deflection")] == Approx(0.01).epsilon(1e-8));
}

TEST_CASE("ida case: a load step just after the start, output interval 0.25 to 1 s, agrees with generalized-alpha as dt -> 0",
          "[io][ida]") {
  // Issue #22: the cantilever-ramp beam with its tip load switched on at t1 = 0.05 s
  // (history = "step") and stiffness-proportional damping beta = 1e-4 (the axial and high
  // bending modes overdamped, the first mode at 0.5 %), to 1 s. IDA with an output interval
  // of 0.25, 0.5 or 1 s stopped at the step: "IDA integration stopped at t = 0.05
  // (IDA_ERR_FAIL) ... results up to t = 0 kept" (0.3 happened to get through). Now IDA stops
  // at the step (a breakpoint of the history), restarts there, and the energy check (too
  // coarse on the output grid) no longer stops the run either.
  // Expected values: generalized-alpha (rho_inf 0.9) at h = 2.5e-4 and 1.25e-4 s, second
  // order: measured max |G(h) - IDA| over the tip (u1, u2, theta) at t = 0.5, 1 of 0.256 and
  // 0.068 in (ratio 3.8) of a 44 in deflection; the Richardson extrapolate
  // G(h/2) + (G(h/2) - G(h)) / 3 is within 6e-3 in of IDA.
  const std::initializer_list<const char*> cols = {"tip_u1", "tip_u2", "tip_theta"};
  auto with = [](std::vector<const char*> extra) {
    std::vector<const char*> a = {"loads.0.history=step", "loads.0.t1=0.05", "analysis.t_end=1", "damping.beta=1e-4"};
    a.insert(a.end(), extra.begin(), extra.end());
    std::vector<CaseOverride> ov;
    for (const char* x : a) ov.push_back(parse_override(x));
    return parse_case_with_overrides(read_text_file(std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/cantilever-ramp.toml"),
                                     "cantilever-ramp", ov);
  };
  const ResultTable g1 = run_table(with({"analysis.integrator=generalized-alpha", "analysis.rho_inf=0.9", "analysis.dt=2.5e-4",
                                         "output.every=2000"}));
  const ResultTable g2 = run_table(with({"analysis.integrator=generalized-alpha", "analysis.rho_inf=0.9", "analysis.dt=1.25e-4",
                                         "output.every=4000"}));
  REQUIRE(g1.rows.size() == 3);  // t = 0, 0.5, 1
  for (const char* dt : {"analysis.dt=0.5", "analysis.dt=0.25", "analysis.dt=1"}) {
    INFO(dt);
    RunOutcome r = run_case(with({"analysis.integrator=ida", dt}));
    INFO(r.message);
    REQUIRE(r.completed);
    // the rows at 0, 0.5 and 1 (every row for dt = 0.5; 0.25: every other one; 1: no t = 0.5)
    ResultTable ida = r.table;
    if (std::string(dt) == "analysis.dt=0.25") ida.rows = {ida.rows[0], ida.rows[2], ida.rows[4]};
    if (std::string(dt) == "analysis.dt=1") {
      REQUIRE(ida.rows.size() == 2);
      ResultTable a = g2;
      a.rows = {g2.rows[0], g2.rows[2]};
      CHECK(max_history_difference(a, ida, cols) < 0.1);
      continue;
    }
    REQUIRE(ida.rows.size() == 3);
    const double e1 = max_history_difference(g1, ida, cols), e2 = max_history_difference(g2, ida, cols);
    INFO("e1 = " << e1 << ", e2 = " << e2);
    CHECK(e2 < 0.1);
    CHECK(e1 / e2 == Approx(4.0).margin(0.5));  // second order: the same limit
    double richardson = 0.0;
    for (std::size_t i = 0; i < ida.rows.size(); ++i)
      for (const char* c : cols) {
        const double x1 = g1.rows[i][g1.column(c)], x2 = g2.rows[i][g2.column(c)];
        richardson = std::max(richardson, std::abs(x2 + (x2 - x1) / 3.0 - ida.rows[i][ida.column(c)]));
      }
    INFO("Richardson extrapolate vs IDA: " << richardson);
    CHECK(richardson < 0.02);
  }
}

#else

TEST_CASE("ida case: a build without SUNDIALS rejects integrator = \"ida\"", "[io][ida]") {
  for (const char* name : {"bathe-pendulum", "reverse-spaghetti"}) {
    try {
      ida_example(name, {"analysis.integrator=ida"});
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.field() == "analysis.integrator");
      CHECK_THAT(e.what(), Catch::Contains("this build has no SUNDIALS IDA"));
    }
  }
}

#endif
