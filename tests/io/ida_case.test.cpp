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

TEST_CASE("ida case: rtol, atol, max_order need integrator = \"ida\"", "[io][ida]") {
  try {
    ida_example("bathe-pendulum", {"analysis.rtol=1e-6"});
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.field() == "analysis.rtol");
    CHECK_THAT(e.what(), Catch::Contains("applies to integrator = \"ida\" only"));
  }
}

#if defined(SLIDEBEAM_HAVE_IDA)

TEST_CASE("ida case: the analysis keys reach the IDA settings", "[io][ida]") {
  const CaseSpec c = ida_example("bathe-pendulum", {"analysis.integrator=ida", "analysis.rtol=1e-7", "analysis.atol=1e-9", "analysis.max_order=3"});
  REQUIRE(c.frame().dyn.ida.enabled);
  const IdaSettings s = ida_settings(c.frame().dyn.ida, c.frame().dyn.settings);
  CHECK(s.rtol == 1e-7);
  CHECK(s.atol == 1e-9);
  CHECK(s.max_order == 3);
  CHECK(s.dt_out == 0.01);  // the case's dt is the output interval
  CHECK(s.t_end == 10.0);
  for (const char* bad : {"analysis.max_order=6", "analysis.rtol=0", "analysis.rtol=1.5", "analysis.rtol=1e-30", "analysis.atol=-1"}) {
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
