// Adaptive time steps for Newmark and generalized-alpha (solvers/adaptive_time_integration.hpp,
// issue #17 item 2). References: the exact solution of the linear oscillator, and for the
// suddenly loaded damped cantilever (examples/damped-cantilever.toml) a fixed-step run at
// dt = 1e-5 s (100x below the example's 1 ms), never the adaptive run itself.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/solvers/adaptive_time_integration.hpp"
#include "solvers/scalar_system.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::test;

namespace {

using testing::Oscillator;  // m = 2, k = 8: u = cos(2 t) from u0 = 1

struct OscRun {
  double error = 0;  // max over the output times of |u - cos(2 t)|
  long steps = 0;
  AdaptiveResult res;
};

OscRun oscillator_run(TimeScheme scheme, double rtol, double rho = 1.0) {
  Oscillator osc;
  TimeIntegrationSettings s;
  s.scheme = scheme;
  s.rho_inf = rho;
  s.dt = 0.01;  // initial step; output grid every 100 dt = 1 s
  s.t_end = 10.0;
  AdaptiveStepSettings a;
  a.enabled = true;
  a.rtol = rtol;
  a.atol = rtol;  // |u| <= 1: atol = rtol keeps the zero crossings from driving the step
  a.output_every = 100;
  AdaptiveTimeIntegrator ti(osc, s, a);
  OscRun out;
  out.res = ti.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  REQUIRE(out.res.completed);
  REQUIRE(out.res.states.size() == 11);  // t = 0, 1, ..., 10 exactly
  for (std::size_t k = 0; k < out.res.states.size(); ++k) {
    const DynamicState& st = out.res.states[k];
    CHECK(st.t == Approx(double(k)).margin(1e-12));
    CHECK(st.step == static_cast<int>(100 * k));
    out.error = std::max(out.error, std::abs(st.u[0] - std::cos(2.0 * st.t)));
  }
  out.steps = out.res.steps;
  return out;
}

io::CaseSpec cantilever(const std::vector<io::CaseOverride>& o) { return io::load_case_file(example_path("damped-cantilever"), o); }

/// Tip deflection v(t) of the damped cantilever at the output times 0.01 k s up to t_end = 1 s.
struct TipHistory {
  std::vector<double> t, v;
  long steps = 0;
};

TipHistory cantilever_tip(double dt, const AdaptiveStepSettings* adaptive) {
  io::CaseSpec c = cantilever({{"analysis.t_end", "1.0"}});
  const io::FrameCase& f = c.frame();
  BeamSystem2D system(io::build_model(f));
  TimeIntegrationSettings s = f.dyn.settings;
  const int every = static_cast<int>(std::lround(0.01 / dt));
  s.dt = dt;
  s.record_every = every;
  const int tip = system.dofs().index(f.tip_node, 1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  TipHistory h;
  auto observe = [&](const DynamicState& st) {
    if (st.step < 0 || st.step % every != 0) return;
    h.t.push_back(st.t);
    h.v.push_back(system.expand(st.u)[tip]);
  };
  DynamicResult r;
  if (adaptive) {
    AdaptiveStepSettings a = *adaptive;
    a.output_every = every;
    r = AdaptiveTimeIntegrator(system, s, a).run(zero, zero, observe);
  } else {
    s.record_every = 1;
    r = TimeIntegrator(system, s).run(zero, zero, observe);
  }
  REQUIRE(r.completed);
  h.steps = r.steps;
  return h;
}

double max_difference(const TipHistory& a, const TipHistory& b) {
  REQUIRE(a.t.size() == b.t.size());
  double e = 0;
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    REQUIRE(std::abs(a.t[i] - b.t[i]) < 1e-12);
    e = std::max(e, std::abs(a.v[i] - b.v[i]));
  }
  return e;
}

/// The linear oscillator whose residual is NaN at the first evaluation after t = 0.5:
/// one Newton failure, one halving.
class FailOnce : public Oscillator {
 public:
  bool failed = false;
  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool b, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    Oscillator::evaluate(t, u, v, a, b, cf, R, J);
    if (t > 0.5 && !failed && R) {
      failed = true;
      (*R)[0] = std::nan("");
    }
  }
};

std::string field_of(const std::vector<io::CaseOverride>& o, const char* example = "damped-cantilever") {
  try {
    io::load_case_file(example_path(example), o);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("adaptive steps: the oscillator's global error follows rtol", "[dynamics][integrator][adaptive]") {
  for (auto scheme : {TimeScheme::Newmark, TimeScheme::GeneralizedAlpha}) {
    const double rho = scheme == TimeScheme::Newmark ? 1.0 : 0.8;
    const OscRun r3 = oscillator_run(scheme, 1e-3, rho), r4 = oscillator_run(scheme, 1e-4, rho), r5 = oscillator_run(scheme, 1e-5, rho);
    // Local error per step <= tol with h ~ tol^(1/3) gives a global error ~ tol / h ~ tol^(2/3).
    const double p1 = std::log10(r3.error / r4.error), p2 = std::log10(r4.error / r5.error);
    INFO("scheme " << int(scheme) << " rtol 1e-3/1e-4/1e-5: errors " << r3.error << " " << r4.error << " " << r5.error << " steps "
                   << r3.steps << " " << r4.steps << " " << r5.steps << " observed orders " << p1 << " " << p2);
    CHECK(r3.error > r4.error);
    CHECK(r4.error > r5.error);
    CHECK(p1 > 0.5);
    CHECK(p1 < 1.2);
    CHECK(p2 > 0.5);
    CHECK(p2 < 1.2);
    CHECK(r5.error < 1e-2);  // 10 s = 3.2 periods; measured 7e-3 (Newmark), 5e-3 (rho_inf 0.8)
    // steps ~ tol^(-1/3): a factor 10^(1/3) = 2.15 per decade
    CHECK(double(r4.steps) / r3.steps == Approx(2.15).epsilon(0.25));
    CHECK(double(r5.steps) / r4.steps == Approx(2.15).epsilon(0.25));
  }
}

TEST_CASE("adaptive steps: the suddenly loaded damped cantilever in far fewer steps", "[dynamics][integrator][adaptive]") {
  // SLIDEBEAM_ADAPTIVE_TABLE=1 prints the steps/accuracy table of docs/integrators.md.
  const bool table = std::getenv("SLIDEBEAM_ADAPTIVE_TABLE") != nullptr;
  const TipHistory ref = cantilever_tip(1e-5, nullptr);  // 100 000 fixed steps
  auto adaptive_run = [&](double rtol, double atol) {
    AdaptiveStepSettings a;
    a.enabled = true;
    a.rtol = rtol;
    a.atol = atol;
    const TipHistory h = cantilever_tip(1e-3, &a);
    const double e = max_difference(h, ref);
    if (table) std::cout << "adaptive rtol " << rtol << " atol " << atol << ": " << h.steps << " steps, max |v - v_ref| = " << e << " in\n";
    return std::make_pair(h.steps, e);
  };
  if (table)
    for (double rtol : {1e-3, 1e-5})
      for (double atol : {1e-6, 1e-4}) adaptive_run(rtol, atol);
  if (table) adaptive_run(1e-4, 1e-4);
  const auto [steps_ad, e_ad] = adaptive_run(1e-4, 1e-6);
  // The largest fixed step with an error no larger than the adaptive run's.
  double dt_same = 0;
  long steps_same = 0;
  for (double dt : {1e-3, 5e-4, 2.5e-4, 1.25e-4, 1e-4, 5e-5, 2.5e-5}) {
    const TipHistory fx = cantilever_tip(dt, nullptr);
    const double e = max_difference(fx, ref);
    if (table) std::cout << "fixed dt " << dt << ": " << fx.steps << " steps, max |v - v_ref| = " << e << " in\n";
    UNSCOPED_INFO("fixed dt " << dt << ": " << fx.steps << " steps, max |v - v_ref| = " << e << " in");
    if (e <= e_ad && dt_same == 0) {
      dt_same = dt;
      steps_same = fx.steps;
      if (!table) break;
    }
  }
  INFO("adaptive rtol 1e-4, atol 1e-6: " << steps_ad << " steps, max |v - v_ref| = " << e_ad << " in; fixed dt " << dt_same << ": "
                                         << steps_same << " steps");
  CHECK(e_ad < 0.05);  // tip deflection about 30 in; measured 0.021
  REQUIRE(dt_same > 0);
  CHECK(steps_ad * 3 < steps_same);
}

TEST_CASE("adaptive steps: the step grows back after a cutback", "[dynamics][integrator][adaptive]") {
  FailOnce osc;
  TimeIntegrationSettings s;
  s.dt = 0.01;
  s.t_end = 2.0;
  AdaptiveStepSettings a;
  a.enabled = true;
  a.rtol = 1e-2;
  a.atol = 1e-2;
  a.output_every = 10;  // output every 0.1 s, dt_max = 0.1
  a.dt_max = 0.05;
  AdaptiveTimeIntegrator ti(osc, s, a);
  std::vector<double> t;
  const AdaptiveResult r = ti.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1), [&](const DynamicState& st) { t.push_back(st.t); });
  REQUIRE(r.completed);
  CHECK(osc.failed);
  CHECK(r.rejected_newton == 1);
  // Step sizes: dt_max before t = 0.5, half of it across the failure, dt_max again soon after.
  std::vector<double> h;
  for (std::size_t i = 1; i < t.size(); ++i) h.push_back(t[i] - t[i - 1]);
  std::size_t i_cut = 0;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (t[i] >= 0.5 - 1e-12) {
      i_cut = i;
      break;
    }
  INFO("steps around the cutback: t = " << t[i_cut] << " h = " << h[i_cut] << ", " << h[i_cut + 1] << ", " << h[i_cut + 2]);
  CHECK(h[i_cut - 1] == Approx(0.05));
  CHECK(h[i_cut] == Approx(0.025));  // the halved step
  bool grown = false;
  for (std::size_t i = i_cut + 1; i < std::min(h.size(), i_cut + 4); ++i) grown = grown || h[i] == Approx(0.05);
  CHECK(grown);
  CHECK(std::abs(r.states.back().u[0] - std::cos(4.0)) < 0.05);
}

TEST_CASE("adaptive steps: a too large first step is rejected by the error test and recovers", "[dynamics][integrator][adaptive]") {
  Oscillator osc;
  TimeIntegrationSettings s;
  s.dt = 0.5;  // a quarter period of cos(2 t) is 0.785
  s.t_end = 5.0;
  AdaptiveStepSettings a;
  a.enabled = true;
  a.rtol = 1e-4;
  a.atol = 1e-4;
  AdaptiveTimeIntegrator ti(osc, s, a);
  const AdaptiveResult r = ti.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  REQUIRE(r.completed);
  CHECK(r.rejected_error >= 1);
  CHECK(r.h_min < 0.5);
  CHECK(r.states.size() == 11);
  for (const DynamicState& st : r.states) CHECK(std::abs(st.u[0] - std::cos(2 * st.t)) < 2e-2);  // test (a): ~1e-2 at rtol 1e-4
}

TEST_CASE("adaptive steps: the case runner's rows sit on the output grid", "[dynamics][io][adaptive]") {
  const io::CaseSpec c = cantilever({{"analysis.adaptive", "true"}, {"analysis.rtol", "1e-4"}, {"analysis.t_end", "0.5"}});
  REQUIRE(c.frame().dyn.adaptive.enabled);
  CHECK(c.frame().dyn.adaptive.rtol == 1e-4);
  const io::RunOutcome r = io::run_case(c);
  INFO(r.message);
  REQUIRE(r.completed);
  REQUIRE(r.table.rows.size() == 51);  // t = 0, 0.01, ..., 0.5 ([output] every = 10, dt = 1 ms)
  for (std::size_t k = 0; k < r.table.rows.size(); ++k) CHECK(r.table.rows[k][0] == Approx(0.01 * k).margin(1e-14));
  CHECK(r.table.rows.back()[0] == 0.5);
  // The fixed-step run: the same times bit for bit, the same columns but dt and steps.
  const io::RunOutcome f = io::run_case(cantilever({{"analysis.t_end", "0.5"}}));
  REQUIRE(f.table.rows.size() == r.table.rows.size());
  for (std::size_t k = 0; k < r.table.rows.size(); ++k) CHECK(r.table.rows[k][0] == f.table.rows[k][0]);
  std::vector<std::string> cols = f.table.columns;
  cols.push_back("dt");  // adaptive runs only: the step that reached the row and the steps so far
  cols.push_back("steps");
  CHECK(r.table.columns == cols);
  const std::size_t idt = cols.size() - 2;
  CHECK(r.table.rows[0][idt] == 0.0);
  double steps = 0;
  for (std::size_t k = 1; k < r.table.rows.size(); ++k) {
    CHECK(r.table.rows[k][idt] > 0.0);
    CHECK(r.table.rows[k][idt] <= 0.01 + 1e-15);
    CHECK(r.table.rows[k][idt + 1] > steps);
    steps = r.table.rows[k][idt + 1];
  }
  CHECK(r.table.rows.back()[2] == Approx(f.table.rows.back()[2]).epsilon(1e-3));
}

TEST_CASE("adaptive steps: t_end off the output grid ends with the fixed run's last row", "[dynamics][io][adaptive]") {
  const io::RunOutcome r = io::run_case(cantilever({{"analysis.adaptive", "true"}, {"analysis.t_end", "0.0557"}}));
  const io::RunOutcome f = io::run_case(cantilever({{"analysis.t_end", "0.0557"}}));
  INFO(r.message);
  REQUIRE(r.completed);
  REQUIRE(f.table.rows.size() == 7);  // 0, 0.01, ..., 0.05 and t_end (56 steps, the last of 1.7 ms)
  REQUIRE(r.table.rows.size() == f.table.rows.size());
  for (std::size_t k = 0; k < r.table.rows.size(); ++k) CHECK(r.table.rows[k][0] == f.table.rows[k][0]);
}

TEST_CASE("adaptive steps: bad keys name the field", "[dynamics][io][adaptive]") {
  CHECK(field_of({{"analysis.adaptive", "\"yes\""}}) == "analysis.adaptive");
  CHECK(field_of({{"analysis.adaptive", "true"}, {"analysis.rtol", "-1"}}) == "analysis.rtol");
  CHECK(field_of({{"analysis.adaptive", "true"}, {"analysis.atol", "0"}}) == "analysis.atol");
  CHECK(field_of({{"analysis.adaptive", "true"}, {"analysis.dt_min", "0.1"}}) == "analysis.dt_min");  // > dt
  CHECK(field_of({{"analysis.adaptive", "true"}, {"analysis.dt_max", "1e-4"}}) == "analysis.dt_max");  // < dt
  CHECK(field_of({{"analysis.adaptive", "true"}, {"analysis.dt_max", "-1"}}) == "analysis.dt_max");
  CHECK(field_of({{"analysis.dt_min", "1e-6"}}) == "analysis.dt_min");  // without adaptive
  CHECK(field_of({{"analysis.rtol", "1e-4"}}) == "analysis.rtol");      // without adaptive or ida
  CHECK(field_of({{"analysis.adaptive", "true"}, {"analysis.integrator", "\"energy-conserving\""}}) == "analysis.adaptive");
  CHECK(field_of({{"analysis.adaptive", "false"}}) == "(no error)");
  CHECK(field_of({{"analysis.adaptive", "true"}, {"analysis.rtol", "1e-5"}, {"analysis.atol", "1e-8"}, {"analysis.dt_min", "1e-7"},
                  {"analysis.dt_max", "5e-3"}}) == "(no error)");
  CHECK(field_of({{"analysis.adaptive", "true"}}, "forced-repositional-extrusion-fast") == "analysis.adaptive");
  try {
    io::load_case_file(example_path("forced-repositional-extrusion-fast"), {{"analysis.adaptive", "true"}});
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("planar frames only") != std::string::npos);
  }
}
