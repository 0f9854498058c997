// Dynamic case files end to end: the damped cantilever under an infinite-duration tip
// load settles on the static solution of the same model (independent solver path: the
// load-control static analysis), and the recorded energies balance the work of the
// external and damping forces.
#include <catch2/catch.hpp>
#include <cmath>

#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {
}  // namespace

TEST_CASE("dynamic case: damped cantilever settles on the static solution", "[io][dynamics]") {
  const CaseSpec dyn = load_case_file(example_path("damped-cantilever"));
  REQUIRE(dyn.frame().dynamic);
  const RunOutcome r = run_case(dyn);
  INFO(r.message);
  REQUIRE(r.completed);
  const auto& last = r.table.rows.back();
  REQUIRE(last[0] == 3.0);

  // The same model, statically: strip the dynamic sections and solve by load control.
  CaseSpec stat = dyn;
  stat.frame().dynamic = false;
  stat.frame().analysis.increments = 10;
  stat.frame().analysis.max_cutbacks = 6;
  const RunOutcome s = run_case(stat);
  REQUIRE(s.completed);
  const auto& st = s.table.rows.back();
  // Dampers of 3 lb s/in at every translational DOF: about 8 % of critical at omega_1 = 103
  // rad/s, so after 3 s the transient has decayed far below 1e-4 in (measured: the last
  // 0.6 s change the tip by < 1e-6 in).
  for (int k = 1; k <= 3; ++k) {
    INFO("component " << k << " dynamic " << last[k] << " static " << st[k]);
    CHECK(std::abs(last[k] - st[k]) < 1e-4 * (1 + std::abs(st[k])));
  }
  // The static answer itself is the elastica (tests/REFERENCES.md, k = 1: v/L = 0.30172077) to the
  // 8-element CGSM accuracy and the axial stretch P/EA (5e-4 L covers both; measured 4e-5 L).
  CHECK(std::abs(st[2] / 100.0 - 0.30172077) < 5e-4);
}

TEST_CASE("dynamic case: energy balance T + U = W_ext - W_damp", "[io][dynamics]") {
  // A smooth load (ramp over 1 s, then held) keeps the unresolved axial modes quiet, so the
  // trapezoidal rule (Newmark average acceleration) is stable and nearly conservative.
  CaseSpec c = load_case_file(example_path("damped-cantilever"));
  c.frame().dyn.settings.t_end = 2.0;
  c.frame().dyn.settings.scheme = TimeScheme::Newmark;
  c.frame().record_every = 1;
  for (auto& l : c.frame().loads) {
    l.history.kind = HistoryKind::RampConstant;
    l.history.t1 = 1.0;
  }
  const RunOutcome r = run_case(c);
  REQUIRE(r.completed);
  const int T = r.table.column("kinetic_energy"), U = r.table.column("strain_energy"), W = r.table.column("external_work"),
            D = r.table.column("damping_work");
  double worst = 0.0, scale = 0.0;
  for (const auto& row : r.table.rows) {
    worst = std::max(worst, std::abs(row[T] + row[U] - row[W] + row[D]));
    scale = std::max(scale, std::abs(row[W]));
  }
  WARN("energy balance: worst |T + U - W_ext + W_damp| = " << worst << " of W_ext up to " << scale);
  // Measured 4.5e-7 of the work done with the example's dampers (3 lb s/in per DOF; it was
  // 5.5e-5 with the earlier, undamped-axially, mass-proportional case): the nonlinear energy
  // error of the trapezoidal rule is second order in dt.
  CHECK(worst < 2e-4 * scale);
}
