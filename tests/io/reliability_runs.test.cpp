// Failures during a run (issue #9): a run that cannot continue stops with a message naming
// the time (or load factor) and the cause, and keeps every state computed before it --
// a singular tangent or NaN residual in the static and Newmark solvers, IDA's error codes,
// a diverging sliding-beam run, a Galerkin run whose integrator fails, a solver's
// AnalysisError in a frame dynamic case -- and bad API input to the Galerkin model names
// the field. Expected values: closed forms (u = lambda / k statically, u = cos 2t for the
// oscillators, within the integrators' known error) and the runs' own messages compared
// with their own rows (the last kept row is at the time the message names), never a
// number copied from earlier output.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <regex>
#include <string>

#include "solvers/scalar_system.hpp"
#include "slidebeam/io/case_file.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/modal/galerkin_run.hpp"
#include "slidebeam/modal/galerkin_sliding_beam.hpp"
#include "slidebeam/solvers/static_analysis.hpp"
#include "slidebeam/solvers/time_integration.hpp"
#if defined(SLIDEBEAM_HAVE_IDA)
#include "slidebeam/solvers/ida.hpp"
#endif

using namespace slidebeam;

namespace {

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

// The time in "... results up to t = T ..." (10 significant digits).
double kept_time(const std::string& message) {
  std::smatch m;
  const std::regex re("results up to t = ([-+0-9.eE]+)");
  REQUIRE(std::regex_search(message, m, re));
  return std::stod(m[1].str());
}

// The reverse-spaghetti strip (examples/reverse-spaghetti.toml, section 6.1.1) without the
// preload, under a tip force ramped to 10 kN over 0.2 s: its bending load scale EI/L^2 is
// about 4 N, so with one cutback allowed a step fails within the first 0.05 s (at
// t = 0.013 s with today's solver), in general off the output stride (every 10 steps).
const char* kDiverging = R"(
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
formulation = "cc"
elements = 8
[damping]
kind = "yuh-young"
[[loads]]
f2 = 1.0e4
history = "ramp-constant"
t1 = 0.2
[analysis]
t_end = 0.5
dt = 1.0e-3
max_cutbacks = 1
balance_check = "off"  # what is tested is Newton's failure; the energy check (mid-step work) stops this run at 0.01 s first
[output]
every = 10
)";

// examples/galerkin-reverse-spaghetti.toml (4.1.4.1) from a modal initial state.
const char* kGalerkin = R"(
[beam]
E = 68.96e9
I = 1.059e-11
rho = 3144.3858
A = 4.3434e-5
[motion]
kind = "quadratic"
L0 = 0.4255
V0 = 0.041
[galerkin]
support = "cantilever"
modes = 4
model = "linear"
damping = "yuh-young"
[initial]
q0 = [0.01, 0.0, 0.0, 0.0]
[analysis]
t_end = 1.0
solver = "rk45"
rtol = 1e-8
atol = 1e-10
output_dt = 0.005
)";

}  // namespace

TEST_CASE("sliding case: a diverging run keeps every converged row, the last at the time the message names", "[sliding][io][reliability]") {
  const io::CaseSpec c = io::parse_case(kDiverging);
  std::size_t streamed = 0;
  const io::RunOutcome r = io::run_case(c, {}, [&](const std::vector<double>&) { ++streamed; });
  INFO(r.message);
  REQUIRE_FALSE(r.completed);
  CHECK_FALSE(r.interrupted);
  CHECK(r.message.find("time integration stopped at t = ") == 0);
  const double t_kept = kept_time(r.message);
  REQUIRE(r.table.rows.size() >= 2);        // the initial state and at least one step
  CHECK(streamed == r.table.rows.size());  // every kept row was streamed (the CLI's CSV)
  CHECK(t_kept < 0.05);
  // precondition of the next check: the failure is off the stride of 10 steps of 1 ms
  CHECK(std::abs(t_kept / 0.01 - std::round(t_kept / 0.01)) > 1e-6);
  // The last row is the last converged state, even though it is off the output stride.
  CHECK(r.table.rows.back()[0] == Approx(t_kept).epsilon(1e-9));
  for (std::size_t i = 1; i < r.table.rows.size(); ++i) CHECK(r.table.rows[i][0] > r.table.rows[i - 1][0]);
  for (const auto& row : r.table.rows)
    for (double v : row) CHECK(std::isfinite(v));
}

TEST_CASE("galerkin case: an integrator failure names the physical time and keeps the rows", "[galerkin][io][reliability]") {
  // A gravity load 1e200 m/s^2 along the beam makes the modal forcing so large that the
  // Dormand-Prince step underflows at once: only the initial state is kept, at t = 0.
  const io::CaseSpec c = io::parse_case(replaced(kGalerkin, "damping = \"yuh-young\"", "damping = \"yuh-young\"\ngravity = 1e200"));
  const io::RunOutcome r = io::run_case(c);
  INFO(r.message);
  REQUIRE_FALSE(r.completed);
  CHECK_FALSE(r.interrupted);
  CHECK(r.message.find("Galerkin run stopped; results up to t = 0 s kept") == 0);
  CHECK(r.message.find("Runge-Kutta") != std::string::npos);  // the cause, from the integrator
  REQUIRE(r.table.rows.size() == 1);
  CHECK(r.table.rows.back()[0] == kept_time(r.message));
  // The same failure with Newmark steps stops in Newton, named the same way.
  const io::CaseSpec n = io::parse_case(replaced(
      replaced(replaced(kGalerkin, "damping = \"yuh-young\"", "damping = \"yuh-young\"\ngravity = 1e200"), "solver = \"rk45\"",
                  "solver = \"newmark\"\ndt = 0.001"),
      "rtol = 1e-8\natol = 1e-10\n", ""));
  const io::RunOutcome rn = io::run_case(n);
  INFO(rn.message);
  if (!rn.completed) {
    CHECK(rn.message.find("Galerkin run stopped; results up to t = ") == 0);
    REQUIRE(!rn.table.rows.empty());
    CHECK(rn.table.rows.back()[0] == Approx(kept_time(rn.message)).epsilon(1e-9));
  }
}

// examples/truss-2dof.toml without its point mass: node 1's free u1, u2 have no mass.
const char* kMassless = R"(
[material]
E = 1.0
rho = 0.0
[section]
A = 1.0
I = 1.0
[mesh]
nodes = [[0.0, 0.0], [0.0, 10.0], [-1.0, 0.0]]
connectivity = [[0, 2]]
[[supports]]
node = 0
fix = ["u1", "u2", "theta"]
[[supports]]
node = 2
fix = ["u1", "u2", "theta"]
[[trusses]]
node1 = 0
node2 = 1
E = 5000.0
A = 1.2
[[springs]]
node = 1
dof = "u1"
stiffness = 100.0
[analysis]
type = "dynamic"
integrator = "newmark"
dt = 0.01
t_end = 10.0
[output]
tip_node = 1
)";

TEST_CASE("frame dynamic case: a massless free DOF is bad input found before the run; the integrator itself still refuses it", "[io][reliability]") {
  // Issue #22 item 8: this used to reach the integrator's "the mass matrix is singular"
  // (a failed run, exit 3, an existing CSV cut to its header); the case runner now names
  // the node, the DOF and the key before the run, for every integrator.
  std::vector<std::string> variants = {kMassless, replaced(kMassless, "integrator = \"newmark\"", "integrator = \"energy-conserving\"")};
#if defined(SLIDEBEAM_HAVE_IDA)
  variants.push_back(replaced(kMassless, "integrator = \"newmark\"", "integrator = \"ida\""));
#endif
  for (const std::string& text : variants) {
    const io::CaseSpec c = io::parse_case(text);
    try {
      io::run_case(c);
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find("material.rho: is 0 and the free DOF node 1 u1 has no mass") != std::string::npos);
    }
  }
  // The integrator keeps its own check for API users who bypass the case runner.
  BeamSystem2D system(io::build_model(io::parse_case(kMassless)));
  TimeIntegrationSettings s;
  s.dt = 0.01;
  s.t_end = 0.1;
  TimeIntegrator ti(system, s);
  CHECK_THROWS_WITH(ti.run(Eigen::VectorXd::Zero(system.size()), Eigen::VectorXd::Zero(system.size())),
                    Catch::Contains("the mass matrix is singular"));
}

TEST_CASE("case runner: an AnalysisError while the model is set up (a cancellation) ends the run as interrupted, not an exception", "[io][reliability]") {
  // detail::stopped_by: a Cancelled thrown between setup phases (fem/sparse_assembler.hpp,
  // io/case_runner.hpp) reaches the caller as an interrupted outcome with no rows.
  const io::CaseSpec c = io::parse_case(replaced(kMassless, "[output]", "[[point_masses]]\nnode = 1\nmass = 1.0\n[output]"));
  request_cancel();
  io::RunOutcome r;
  REQUIRE_NOTHROW(r = io::run_case(c));
  clear_cancel();
  INFO(r.message);
  CHECK_FALSE(r.completed);
  CHECK(r.interrupted);
  CHECK(r.message == "interrupted while the model was set up; no state kept");
  CHECK(r.table.empty());
  CHECK(r.table.columns.front() == "t");
}

TEST_CASE("galerkin model: bad API input names the field and the value", "[galerkin][reliability]") {
  BeamProperties p{68.96e9, 1.059e-11, 3144.3858, 4.3434e-5, 0.0};
  const AxialMotion m = AxialMotion::quadratic(0.4255, 0.041);
  GalerkinOptions o;
  o.modes = 4;
  auto field_of = [&](const BeamProperties& pp, const AxialMotion& mm, const GalerkinOptions& oo) -> std::string {
    try {
      GalerkinSlidingBeam b(pp, mm, oo);
    } catch (const InputError& e) {
      return e.field() + " | " + e.what();
    }
    return "accepted";
  };
  CHECK(field_of(p, m, o) == "accepted");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Bad { double BeamProperties::*member; double value; const char* expect; };
  const Bad bad[] = {{&BeamProperties::E, -1.0, "beam.E | beam.E: must be a finite number > 0, got -1"},
                     {&BeamProperties::I, 0.0, "beam.I | beam.I: must be a finite number > 0, got 0"},
                     {&BeamProperties::rho, nan, "beam.rho | beam.rho: must be a finite number > 0, got nan"},
                     {&BeamProperties::A, -4.0, "beam.A | beam.A: must be a finite number > 0, got -4"},
                     {&BeamProperties::g, std::numeric_limits<double>::infinity(), "beam.g | beam.g: must be a finite number, got inf"}};
  for (const Bad& b : bad) {
    BeamProperties q = p;
    q.*(b.member) = b.value;
    CHECK(field_of(q, m, o) == b.expect);
  }
  for (int modes : {0, 31}) {
    GalerkinOptions q = o;
    q.modes = modes;
    CHECK(field_of(p, m, q) == "modal.modes | modal.modes: must be in 1..30, got " + std::to_string(modes));
  }
  {
    GalerkinOptions q = o;
    q.damping.kind = ModalDamping::Kind::Constant;
    CHECK(field_of(p, m, q).find("modal.damping.zeta | ") == 0);  // constant damping without a zeta
    q.damping.zeta = {0.01, -0.5};
    CHECK(field_of(p, m, q) == "modal.damping.zeta | modal.damping.zeta: must be a finite number >= 0, got -0.5");
  }
  // L(t_ref) = 0.4255 - 1 * 1 < 0: no length scale for (4.1.24)
  {
    GalerkinOptions q = o;
    q.t_ref = 1.0;
    CHECK(field_of(p, AxialMotion::quadratic(0.4255, -1.0), q).find("axial_motion.L(t_ref) | ") == 0);
  }
  // run_galerkin: the initial state's size, the span, the Newmark step, the motion over the span
  GalerkinSlidingBeam beam(p, m, o);
  GalerkinRunSettings rs;
  rs.t_end = 1.0;
  const Eigen::VectorXd z4 = Eigen::VectorXd::Zero(4), z3 = Eigen::VectorXd::Zero(3);
  CHECK_THROWS_WITH(run_galerkin(beam, rs, z3, z4), Catch::StartsWith("initial_conditions: q0 and qdot0 need 4 entries"));
  GalerkinRunSettings back = rs;
  back.t_end = -1.0;
  CHECK_THROWS_WITH(run_galerkin(beam, back, z4, z4), Catch::StartsWith("analysis.t_end: must be greater than t_start"));
  GalerkinRunSettings nm = rs;
  nm.solver = GalerkinSolver::Newmark;
  nm.dt = 0.0;
  CHECK_THROWS_WITH(run_galerkin(beam, nm, z4, z4), Catch::StartsWith("analysis.dt: must be a finite number > 0, got 0"));
  // retracting at 1 m/s from 0.4255 m: L = 0 at t = 0.4255 s, inside the span
  GalerkinSlidingBeam retract(p, AxialMotion::quadratic(0.4255, -1.0), o);
  CHECK_THROWS_AS(run_galerkin(retract, rs, z4, z4), InputError);
}

namespace {

// R = m a + k u - f(t): one DOF. Statics (t = the load factor, f = t): u = t / k exactly.
// Beyond t_bad the tangent is zero (singular) or the residual NaN, as asked.
class BadAfter : public testing::ScalarSystem {
 public:
  double m = 2.0, k = 8.0, t_bad = std::numeric_limits<double>::infinity();
  bool nan = false;   // NaN residual instead of a singular tangent
  bool forced = true; // f(t) = t (statics); false: free vibration (dynamics)
  void evaluate(double t, const Vector& u, const Vector&, const Vector& a, bool, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    const bool bad = t > t_bad;
    if (R) {
      R->resize(1);
      (*R)[0] = bad && nan ? std::numeric_limits<double>::quiet_NaN() : m * a[0] + k * u[0] - (forced ? t : 0.0);
    }
    if (J) J->valuePtr()[0] = bad && !nan ? 0.0 : cf.K * k + cf.M * m;
  }
};

}  // namespace

TEST_CASE("static analysis: a singular tangent or a NaN residual stops at the load factor, converged states kept", "[static][reliability]") {
  for (const bool nan : {false, true}) {
    BadAfter sys;
    sys.t_bad = 0.5;
    sys.nan = nan;
    StaticSettings s;
    s.increments = 10;
    s.max_cutbacks = 2;  // 0.5 -> 0.6, 0.55, 0.525: all beyond t_bad
    const StaticResult r = solve_static(sys, s);
    INFO(r.message);
    CHECK_FALSE(r.completed);
    CHECK(r.message.find("static analysis stopped at increment 6 of 10: Newton failed going from load factor 0.5 to 0.525 (") == 0);
    CHECK(r.message.find(nan ? "the residual is not finite (NaN or Inf)" : "the tangent matrix is singular (iteration 1") != std::string::npos);
    CHECK(r.message.find("after 2 cutbacks; 5 converged states kept, the last at load factor 0.5") != std::string::npos);
    REQUIRE(r.steps.size() == 6);  // the unloaded state and load factors 0.1 .. 0.5
    for (std::size_t i = 0; i < r.steps.size(); ++i) {
      CHECK(r.steps[i].load_factor == Approx(0.1 * static_cast<double>(i)));
      CHECK(r.steps[i].u[0] == Approx(r.steps[i].load_factor / 8.0).margin(1e-12));  // exact: u = lambda / k
    }
  }
}

namespace {
DynamicResult run_bad_oscillator(bool nan, double t_bad, int record_every) {
  BadAfter sys;
  sys.forced = false;  // 2 a + 8 u = 0, u0 = 1: u = cos 2t
  sys.t_bad = t_bad;
  sys.nan = nan;
  TimeIntegrationSettings s;
  s.dt = 0.01;
  s.t_end = 1.0;
  s.max_cutbacks = 2;
  s.record_every = record_every;
  TimeIntegrator ti(sys, s);
  return ti.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
}
}  // namespace

TEST_CASE("time integration: a singular tangent or a NaN residual stops at the time, states kept", "[dynamics][reliability]") {
  for (const bool nan : {false, true}) {
    // Bad just after t = 0.1: the step 0.1 -> 0.11 and its halvings to 0.105, 0.1025 all fail.
    const DynamicResult r = run_bad_oscillator(nan, 0.1 + 1e-9, 1);
    INFO(r.message);
    CHECK_FALSE(r.completed);
    CHECK_FALSE(r.interrupted);
    CHECK(r.message.find("time integration stopped at t = 0.1 (step 11, dt = 0.0025): ") == 0);
    CHECK(r.message.find(nan ? "the residual is not finite (NaN or Inf)" : "the tangent matrix is singular") != std::string::npos);
    CHECK(r.message.find("after 2 step halvings; 10 steps computed, results up to t = 0.1 kept") != std::string::npos);
    REQUIRE(r.states.size() == 11);  // t = 0, 0.01, ..., 0.1
    CHECK(r.states.back().t == Approx(0.1));
    // trapezoidal rule at omega dt = 0.02: phase error (omega dt)^2 / 12 per radian, < 1e-5 here
    for (const DynamicState& st : r.states) CHECK(std::abs(st.u[0] - std::cos(2.0 * st.t)) < 1e-5);
    // Bad from t = 0.105: halved sub-steps converge up to just below it, then fail; with an
    // output stride the last converged sub-step is recorded, at the time the message names.
    const DynamicResult q = run_bad_oscillator(nan, 0.105, 4);
    INFO(q.message);
    CHECK_FALSE(q.completed);
    CHECK(kept_time(q.message) > 0.1);
    CHECK(q.states.back().t == Approx(kept_time(q.message)).epsilon(1e-9));
  }
}

// With record_every = 1 (the frame dynamic case runner's setting) the last converged
// off-grid sub-step was not recorded although the message said "results up to t = <that
// time> kept" (found by the session-4 audit); solvers/time_integration.hpp now records it
// whatever the stride.
TEST_CASE("time integration: without an output stride the last converged sub-step is kept too", "[dynamics][reliability]") {
  const DynamicResult q = run_bad_oscillator(false, 0.105, 1);
  INFO(q.message);
  REQUIRE_FALSE(q.completed);
  CHECK(q.states.back().t == Approx(kept_time(q.message)).epsilon(1e-9));
}

#if defined(SLIDEBEAM_HAVE_IDA)
namespace {

// m a + k u = 0 (m = 2, k = 8: u = cos 2t from u0 = 1); after t_singular the Jacobian is
// zero, so IDA's Newton matrix [[cj, -1], [0, 0]] is singular.
class SingularAfter : public testing::ScalarSystem {
 public:
  double t_singular = std::numeric_limits<double>::infinity();
  void evaluate(double t, const Vector& u, const Vector&, const Vector& a, bool, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    if (R) {
      R->resize(1);
      (*R)[0] = 2.0 * a[0] + 8.0 * u[0];
    }
    if (J) J->valuePtr()[0] = t > t_singular ? 0.0 : cf.K * 8.0 + cf.M * 2.0;
  }
};

void check_kept_states(const DynamicResult& r, double dt_out) {
  REQUIRE(r.states.size() >= 2);
  for (std::size_t i = 1; i < r.states.size(); ++i) CHECK(r.states[i].t > r.states[i - 1].t);
  // every kept state is right: u = cos 2t (IDA at rtol 1e-6)
  for (const DynamicState& st : r.states) CHECK(std::abs(st.u[0] - std::cos(2.0 * st.t)) < 1e-4);
  // the output grid up to the time the message names is complete
  const double t_kept = kept_time(r.message);
  const long on_grid = std::lround(t_kept / dt_out);
  REQUIRE(static_cast<long>(r.states.size()) >= on_grid + 1);
  CHECK(r.states[static_cast<std::size_t>(on_grid)].t == Approx(t_kept).epsilon(1e-9));
}

}  // namespace

TEST_CASE("ida: the step limit (IDA_TOO_MUCH_WORK) stops the run naming analysis.max_steps, the time, the states kept",
          "[dynamics][ida][reliability]") {
  SingularAfter osc;
  IdaSettings s;
  s.dt_out = 0.1;
  s.t_end = 100.0;
  s.max_steps = 200;  // the oscillator needs ~50 steps per period at rtol 1e-6: runs out after a few periods
  IdaIntegrator ida(osc, s);
  const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  INFO(r.message);
  CHECK_FALSE(r.completed);
  CHECK_FALSE(r.interrupted);
  CHECK(r.message.find("IDA integration stopped at t = ") == 0);
  CHECK((r.message.find("(IDA_TOO_MUCH_WORK): the step limit analysis.max_steps") != std::string::npos ||
         r.message.find("the step limit analysis.max_steps = 200 was reached") != std::string::npos));
  CHECK(kept_time(r.message) < 100.0);
  check_kept_states(r, s.dt_out);
}

TEST_CASE("ida: a singular Newton matrix stops the run with the time and the cause, the states kept", "[dynamics][ida][reliability]") {
  SingularAfter osc;
  osc.t_singular = 0.52;
  IdaSettings s;
  s.dt_out = 0.1;
  s.t_end = 2.0;
  s.linear_solver = IdaLinearSolver::Dense;
  IdaIntegrator ida(osc, s);
  const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  INFO(r.message);
  CHECK_FALSE(r.completed);
  CHECK(r.message.find("IDA integration stopped at t = 0.5") == 0);
  // the cause: the factorization failed (or Newton failed repeatedly without a usable matrix)
  CHECK((r.message.find("(IDA_LSETUP_FAIL): the Newton matrix could not be factorized (singular tangent?)") != std::string::npos ||
         r.message.find("(IDA_CONV_FAIL): repeated Newton convergence failures") != std::string::npos));
  CHECK(kept_time(r.message) == Approx(0.5));
  check_kept_states(r, s.dt_out);
}
#endif  // SLIDEBEAM_HAVE_IDA
