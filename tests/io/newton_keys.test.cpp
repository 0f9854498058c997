// [analysis] energy_residual (io/newton_keys.hpp): read by every case kind, a misspelt
// value is named with the allowed ones, and the two tests give the same history within the
// Newton tolerance while "updated" (OpenSees' EnergyIncr) never takes more iterations.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {
CaseSpec with(const char* example, const std::string& value) {
  return parse_case_with_overrides(example_text(example), example, {parse_override("analysis.energy_residual=" + value)});
}
}  // namespace

TEST_CASE("energy_residual is read by static, dynamic, 3D and sliding cases", "[io][newton]") {
  CHECK(with("end-moment", "\"updated\"").frame().analysis.newton.energy_residual == EnergyResidual::Updated);
  CHECK(with("end-moment", "\"current\"").frame().analysis.newton.energy_residual == EnergyResidual::Current);
  CHECK(parse_case(example_text("end-moment"), "end-moment").frame().analysis.newton.energy_residual == EnergyResidual::Current);
  CHECK(with("cantilever-ramp", "\"updated\"").frame().dyn.settings.newton.energy_residual == EnergyResidual::Updated);
  CHECK(with("bend45", "\"updated\"").frame3d().analysis.newton.energy_residual == EnergyResidual::Updated);
  CHECK(with("reverse-spaghetti", "\"updated\"").sliding().run.time.newton.energy_residual == EnergyResidual::Updated);
  try {
    with("cantilever-ramp", "\"updatd\"");
    FAIL("a misspelt energy_residual was accepted");
  } catch (const InputError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("analysis.energy_residual") != std::string::npos);
    CHECK(m.find("updatd") != std::string::npos);
    CHECK(m.find("updated") != std::string::npos);
  }
}

TEST_CASE("energy_residual updated: the same ramp history within the tolerance, no more iterations", "[io][newton][dynamics]") {
  const RunOutcome cur = run_case(with("cantilever-ramp", "\"current\""));
  const RunOutcome upd = run_case(with("cantilever-ramp", "\"updated\""));
  REQUIRE(cur.completed);
  REQUIRE(upd.completed);
  REQUIRE(cur.table.rows.size() == upd.table.rows.size());
  const auto it = std::find(cur.table.columns.begin(), cur.table.columns.end(), "iterations");
  REQUIRE(it != cur.table.columns.end());
  const std::size_t ic = static_cast<std::size_t>(it - cur.table.columns.begin());
  double it_cur = 0, it_upd = 0, dev = 0, amp = 0;
  for (std::size_t r = 0; r < cur.table.rows.size(); ++r) {
    it_cur += cur.table.rows[r][ic];
    it_upd += upd.table.rows[r][ic];
    dev = std::max(dev, std::abs(cur.table.rows[r][2] - upd.table.rows[r][2]));  // tip_u2
    amp = std::max(amp, std::abs(cur.table.rows[r][2]));
  }
  INFO("iterations current " << it_cur << " updated " << it_upd << " max tip_u2 difference " << dev << " of " << amp);
  CHECK(it_upd < it_cur);
  // Both stop on the example's energy tolerance; the histories differ by one Newton step
  // at that tolerance (measured 1.2e-13 of the amplitude), far below the time-step error.
  CHECK(dev <= 1e-6 * amp);
}
