// SUNDIALS IDA on residual-form systems (include/slidebeam/solvers/ida.hpp, docs/ida.md).
// Expected values: closed-form solutions (damped oscillator, matrix exponential of a
// linear 3-DOF chain), conservation of energy by the exact flow, and the Newmark /
// generalized-alpha integrators with a step-halving error estimate; never IDA's own
// earlier output. Built only when CMake found SUNDIALS (SLIDEBEAM_HAVE_IDA).
#if defined(SLIDEBEAM_HAVE_IDA)

#include <catch2/catch.hpp>
#include <unsupported/Eigen/MatrixFunctions>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "solvers/scalar_system.hpp"
#include "slidebeam/fem/load_history.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/ida.hpp"
#include "slidebeam/solvers/time_integration.hpp"

using namespace slidebeam;

namespace {

// R = m a + c v + k u - f0 cos(w t), one DOF; optionally NaN or an exception after t_bad.
class IdaOscillator : public testing::ScalarSystem {
 public:
  double m = 2.0, c = 0.0, k = 8.0, f0 = 0.0, w = 0.0;
  double t_nan = std::numeric_limits<double>::infinity();
  double t_throw = std::numeric_limits<double>::infinity();
  int commits = 0;
  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    if (t > t_throw) throw AnalysisError("element 7 inverted (test)");
    if (R) {
      R->resize(1);
      (*R)[0] = t > t_nan ? std::numeric_limits<double>::quiet_NaN() : m * a[0] + c * v[0] + k * u[0] - f0 * std::cos(w * t);
    }
    if (J) J->valuePtr()[0] = cf.K * k + cf.C * c + cf.M * m;
  }
  void commit_state(double, const Vector&, const Vector&, const Vector&) override { ++commits; }
};

// Linear 3-DOF chain M a + C v + K u = 0 with non-proportional damping (tridiagonal pattern).
class Chain3 : public ResidualSystem {
 public:
  Eigen::Matrix3d M, C, K;
  Chain3() {
    M = Eigen::Vector3d(1.0, 2.0, 1.5).asDiagonal();
    const double k1 = 4, k2 = 3, k3 = 5, c1 = 0.3, c3 = 0.2;  // ground-1, 1-2, 2-3
    K << k1 + k2, -k2, 0, -k2, k2 + k3, -k3, 0, -k3, k3;
    C << c1, 0, 0, 0, c3, -c3, 0, -c3, c3;
  }
  int size() const override { return 3; }
  bool symmetric() const override { return true; }
  Matrix make_jacobian() const override {
    Matrix J(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = std::max(0, i - 1); j <= std::min(2, i + 1); ++j) J.insert(i, j) = 0.0;
    J.makeCompressed();
    return J;
  }
  void evaluate(double, const Vector& u, const Vector& v, const Vector& a, bool, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    if (R) *R = M * a + C * v + K * u;
    if (J) {
      const Eigen::Matrix3d D = cf.K * K + cf.C * C + cf.M * M;
      for (int j = 0; j < 3; ++j)
        for (Matrix::InnerIterator it(*J, j); it; ++it) it.valueRef() = D(it.row(), j);
    }
  }
};

double damped_closed_form(double t) {  // m = 2, c = 0.4, k = 8, u0 = 1, v0 = 0
  const double wn = 2.0, zeta = 0.4 / (2 * 2.0 * wn), wd = wn * std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

Model2D loaded_cantilever() {  // tests/solvers/beam_dynamics.test.cpp's last test
  Model2D m;
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = 1e3;
  s.rho = 1.0 / 1e3;  // rho A = 1
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, 8, s, StrainMeasure::GreenLagrange);
  m.clamp(ids.front());
  m.set_mass_model(BeamMassModel::Corotational);
  m.add_load(8, U2, 3.0, [](double) { return 1.0; });
  return m;
}

using TipHistory = std::vector<Eigen::Vector3d>;  // tip (ux, uy, theta) at t = 0, 0.05, ..., 2

TipHistory newmark_history(TimeScheme scheme, double dt, double rho) {
  BeamSystem2D sys(loaded_cantilever());
  TimeIntegrationSettings s;
  s.scheme = scheme;
  s.rho_inf = rho;
  s.dt = dt;
  s.t_end = 2.0;
  s.record_every = static_cast<int>(std::lround(0.05 / dt));
  TimeIntegrator ti(sys, s);
  TipHistory h;
  const DynamicResult r = ti.run(Eigen::VectorXd::Zero(sys.size()), Eigen::VectorXd::Zero(sys.size()),
                                 [&](const DynamicState& st) { h.push_back(sys.expand(st.u).segment<3>(3 * 8)); });
  REQUIRE(r.completed);
  REQUIRE(h.size() == 41);
  return h;
}

double max_difference(const TipHistory& a, const TipHistory& b) {
  REQUIRE(a.size() == b.size());
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

}  // namespace

TEST_CASE("ida: damped oscillator follows its closed form, error scales with rtol", "[dynamics][ida]") {
  // Global error of a BDF code is roughly proportional to the tolerance (not exactly:
  // measured max errors 4.9e-4, 2.9e-6, 8.9e-8 at rtol 1e-4, 1e-6, 1e-8, i.e. 3..9 rtol).
  std::vector<double> errors;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    IdaOscillator osc;
    osc.c = 0.4;  // zeta = 0.05: the C block of the Newton matrix matters
    IdaSettings s;
    s.rtol = rtol;
    s.atol = 1e-2 * rtol;
    s.dt_out = 0.1;
    s.t_end = 5.0;
    IdaIntegrator ida(osc, s);
    const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
    REQUIRE(r.completed);
    REQUIRE(r.states.size() == 51);
    CHECK(r.states.back().t == 5.0);
    CHECK(osc.commits == 50);  // commit_state at every output time
    double e = 0;
    for (const DynamicState& st : r.states) e = std::max(e, std::abs(st.u[0] - damped_closed_form(st.t)));
    INFO("rtol " << rtol << ": max error " << e << " in " << ida.statistics().steps << " steps");
    CHECK(e < 20 * rtol);
    errors.push_back(e);
  }
  CHECK(errors[1] < errors[0] / 30);
  CHECK(errors[2] < errors[1] / 10);
}

TEST_CASE("ida: KLU, band and dense Newton matrices reproduce a damped 3-DOF chain", "[dynamics][ida]") {
  // Exact solution: x(t) = exp(A t) x0 with x = [u; v], A = [[0, I], [-M^-1 K, -M^-1 C]].
  Chain3 ch;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A.topRightCorner<3, 3>().setIdentity();
  A.bottomLeftCorner<3, 3>() = -ch.M.inverse() * ch.K;
  A.bottomRightCorner<3, 3>() = -ch.M.inverse() * ch.C;
  Eigen::Matrix<double, 6, 1> x0;
  x0 << 1.0, 0.0, -0.5, 0.0, 0.3, 0.0;
  // The Newton matrix handed to SUNDIALS, read back: [[cj I, -I], [K, C + cj M]].
  const double cj = 37.5;
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 6);
  expected.topLeftCorner(3, 3) = cj * Eigen::Matrix3d::Identity();
  expected.topRightCorner(3, 3) = -Eigen::Matrix3d::Identity();
  expected.bottomLeftCorner(3, 3) = ch.K;
  expected.bottomRightCorner(3, 3) = ch.C + cj * ch.M;
  std::vector<IdaLinearSolver> solvers{IdaLinearSolver::Dense, IdaLinearSolver::Band};
  if (ida_has_klu()) solvers.push_back(IdaLinearSolver::SparseKLU);
  for (IdaLinearSolver ls : solvers) {
    {
      IdaSettings s;
      s.dt_out = 1.0;
      s.t_end = 1.0;
      s.linear_solver = ls;
      IdaIntegrator ida(ch, s);
      const Eigen::MatrixXd J = ida.newton_matrix(0.0, cj, x0.head<3>(), x0.tail<3>(), Eigen::Vector3d::Zero());
      INFO("solver " << to_string(ls) << ": Newton matrix\n" << J);
      CHECK((J - expected).norm() == 0.0);
    }
    IdaSettings s;
    s.rtol = 1e-8;
    s.atol = 1e-10;
    s.dt_out = 0.25;
    s.t_end = 10.0;
    s.linear_solver = ls;
    IdaIntegrator ida(ch, s);
    const DynamicResult r = ida.run(x0.head<3>(), x0.tail<3>());
    REQUIRE(r.completed);
    REQUIRE(ida.linear_solver() == ls);
    double e = 0;
    for (const DynamicState& st : r.states) {
      const Eigen::Matrix<double, 6, 1> x = (A * st.t).exp() * x0;
      e = std::max({e, (st.u - x.head<3>()).lpNorm<Eigen::Infinity>(), (st.v - x.tail<3>()).lpNorm<Eigen::Infinity>()});
    }
    const IdaStatistics& st = ida.statistics();
    INFO("solver " << to_string(ls) << ": max error " << e << ", " << st.steps << " steps, " << st.nonlinear_iterations
                   << " Newton iterations, " << st.nonlinear_convergence_failures << " convergence failures, band "
                   << st.band_upper << "/" << st.band_lower);
    CHECK(e < 1e-6);
    // A linear problem with the exact Newton matrix: no convergence failure and about one
    // iteration per step (IDA reuses the matrix while cj changes little).
    CHECK(st.nonlinear_convergence_failures == 0);
    CHECK(st.nonlinear_iterations < 1.6 * st.steps);
    if (ls == IdaLinearSolver::Band) {
      // Interleaved unknowns u_j -> 2j, v_j -> 2j+1 (F1_j in row 2j, F2_i in row 2i+1):
      // row 2i+1 has entries in columns 2(i-1) .. 2(i+1)+1, i.e. 3 below and 2 above the
      // diagonal; (F1_j, v_j) adds 1 above.
      CHECK(st.band_upper == 2);
      CHECK(st.band_lower == 3);
    }
  }
}

TEST_CASE("ida: the maximum BDF order sets the numerical damping of an undamped oscillator", "[dynamics][ida]") {
  // The exact flow conserves E = (m v^2 + k u^2)/2. BDF1 (backward Euler) and BDF2 are
  // A-stable and dissipate oscillations; orders 3..5 are not A-stable near the imaginary
  // axis and keep the energy far better at the same tolerance. Measured at rtol = 1e-4
  // over 50 periods: E/E0 = 0.076 (order 1), 0.967 (order 2), 0.988 (order 5).
  auto energy_ratio = [](int order) {
    IdaOscillator osc;  // omega = 2, period pi
    IdaSettings s;
    s.rtol = 1e-4;
    s.atol = 1e-6;
    s.max_order = order;
    s.dt_out = M_PI;
    s.t_end = 50 * M_PI;
    IdaIntegrator ida(osc, s);
    const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
    REQUIRE(r.completed);
    auto E = [&](const DynamicState& st) { return 0.5 * osc.m * st.v[0] * st.v[0] + 0.5 * osc.k * st.u[0] * st.u[0]; };
    return E(r.states.back()) / E(r.states.front());
  };
  const double e1 = energy_ratio(1), e2 = energy_ratio(2), e5 = energy_ratio(5);
  INFO("E(50 T)/E0: order 1 " << e1 << ", order 2 " << e2 << ", order 5 " << e5);
  CHECK(e1 < 0.2);
  CHECK(e2 < 1.0);
  CHECK(e1 < e2);
  CHECK(std::abs(e5 - 1) < std::abs(e2 - 1));
  CHECK(std::abs(e5 - 1) < 0.05);
}

TEST_CASE("ida: large-rotation cantilever history agrees with Newmark and generalized-alpha", "[dynamics][ida][beam]") {
  // Suddenly applied tip load: every mode up to omega_max = 3832 is excited, the tip swings
  // through |(ux, uy, theta)| = 2.06 (rotation up to 1.7 rad). Reference for the tolerance: a step-
  // halving study of each Newmark scheme, dt = h, h/2, h/4 with h = 0.00125. With
  // d1 = |N(h) - N(h/2)|, d2 = |N(h/2) - N(h/4)| (history maxima) and the observed
  // contraction r = d2/d1 (measured 0.43 for Newmark, 0.44 for generalized-alpha: slower
  // than the asymptotic 1/4 because the top modes' phase, ~omega^3 dt^2 T / 12, is not yet
  // resolved), the error of N(h) is at most d1 / (1 - r) (measured 2.1e-2) if the errors
  // keep contracting at that rate. IDA at rtol = 1e-8 is converged far below that (1e-6
  // against rtol = 1e-9), so |IDA - N(h)| must stay under the bound (measured 1.08e-2 for
  // Newmark, 1.26e-2 for generalized-alpha), and N(h/4) must be closer to IDA than N(h).
  BeamSystem2D sys(loaded_cantilever());
  IdaSettings s;
  s.rtol = 1e-8;
  s.atol = 1e-8;
  s.dt_out = 0.05;
  s.t_end = 2.0;
  IdaIntegrator ida(sys, s);
  TipHistory hi;
  const DynamicResult r = ida.run(Eigen::VectorXd::Zero(sys.size()), Eigen::VectorXd::Zero(sys.size()),
                                  [&](const DynamicState& st) { hi.push_back(sys.expand(st.u).segment<3>(3 * 8)); });
  REQUIRE(r.completed);
  REQUIRE(hi.size() == 41);
  double max_tip = 0, max_rot = 0;
  for (const auto& x : hi) {
    max_tip = std::max(max_tip, x.norm());  // the norm the differences are measured in
    max_rot = std::max(max_rot, std::abs(x[2]));
  }
  CHECK(max_rot > 1.0);  // truly large rotation
  const double h = 0.00125;
  for (auto scheme : {TimeScheme::Newmark, TimeScheme::GeneralizedAlpha}) {
    const double rho = scheme == TimeScheme::Newmark ? 1.0 : 0.9;
    const TipHistory n1 = newmark_history(scheme, h, rho), n2 = newmark_history(scheme, h / 2, rho),
                     n4 = newmark_history(scheme, h / 4, rho);
    const double d1 = max_difference(n1, n2), d2 = max_difference(n2, n4);
    const double ratio = d2 / d1;
    REQUIRE(ratio < 0.8);  // the halving study contracts
    const double bound = d1 / (1 - ratio);
    const double e1 = max_difference(hi, n1), e4 = max_difference(hi, n4);
    WARN("IDA (" << r.steps << " steps) vs " << (scheme == TimeScheme::Newmark ? "Newmark" : "gen-alpha")
                 << ": |IDA - N(h)| = " << e1 << ", |IDA - N(h/4)| = " << e4 << "; halving d1 = " << d1 << ", d2 = " << d2
                 << ", bound " << bound << " (max tip displacement " << max_tip << ")");
    CHECK(e1 < bound);
    CHECK(e4 < e1);
    CHECK(e1 < 1e-2 * max_tip);  // and the histories agree to 1 % of the largest tip state (2.06)
  }
}

TEST_CASE("ida: bad settings are rejected by name", "[dynamics][ida][validation]") {
  IdaOscillator osc;
  IdaSettings s;
  s.dt_out = 0.1;
  s.t_end = 1.0;
  {
    IdaSettings b = s;
    b.rtol = 0.0;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.rtol: must be a finite number in [1e-15, 1)"));
    // below double precision's round-off: rejected up front (it used to stop at t = 0 with
    // IDA_ILL_INPUT "tstop behind t", a message that names neither the tolerance nor the field)
    b.rtol = 1e-30;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.rtol: must be a finite number in [1e-15, 1)") &&
                                                 Catch::Contains("round-off), got 1e-30"));
    b.rtol = 1.0;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.rtol"));
    b.rtol = 1e-15;  // the smallest allowed value still runs
    CHECK_NOTHROW(IdaIntegrator(osc, b));
  }
  {
    IdaSettings b = s;
    b.atol = -1e-9;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.atol"));
  }
  {
    IdaSettings b = s;
    b.max_order = 6;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.max_order: must be in 1..5 (BDF order), got 6"));
  }
  {
    IdaSettings b = s;
    b.dt_out = 0.0;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.dt_out"));
  }
  {
    IdaSettings b = s;
    b.t_end = -1.0;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.t_end: must be greater than the start time"));
  }
  {
    IdaSettings b = s;
    b.max_steps = 0;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.max_steps"));
  }
  {
    IdaSettings b = s;
    b.initial_step = NAN;
    CHECK_THROWS_WITH(IdaIntegrator(osc, b), Catch::Contains("analysis.initial_step"));
  }
  try {
    IdaSettings b = s;
    b.max_order = 0;
    IdaIntegrator bad(osc, b);
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.field() == "analysis.max_order");
  }
}

namespace {
/// The oscillator (u = cos 2t from u0 = 1) with outputs every 0.1 s to t_end, its residual
/// NaN after t_nan: a run that fails there.
DynamicResult run_until_nan(double t_nan, double t_end) {
  IdaOscillator osc;
  osc.t_nan = t_nan;
  IdaSettings s;
  s.dt_out = 0.1;
  s.t_end = t_end;
  IdaIntegrator ida(osc, s);
  return ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
}
}  // namespace

TEST_CASE("ida: a residual that turns NaN stops the run with the time, states kept", "[dynamics][ida]") {
  const DynamicResult r = run_until_nan(1.03, 3.0);
  INFO(r.message);
  CHECK_FALSE(r.completed);
  CHECK_FALSE(r.interrupted);
  CHECK_THAT(r.message, Catch::Contains("IDA integration stopped at t = 1.0"));
  CHECK_THAT(r.message, Catch::Contains("NaN or Inf at t = 1.0"));
  CHECK_THAT(r.message, Catch::Contains("kept"));
  CHECK(r.steps < 2000);  // stops promptly instead of creeping towards t = 1.03
  // Outputs 0, 0.1, ..., 1.0, then possibly IDA's last successful step before 1.03.
  REQUIRE(r.states.size() >= 11);
  CHECK(r.states[10].t == Approx(1.0));
  CHECK(r.states.back().t <= 1.03);
  CHECK(std::abs(r.states[10].u[0] - std::cos(2.0)) < 1e-4);  // the kept states are right (u = cos 2t)
}

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
TEST_CASE("ida: failed runs give back every byte they allocate", "[dynamics][ida][memory]") {
  // Session 5's LeakSanitizer run found IDAGetReturnFlagName's string (24 bytes) lost per
  // failed IDA run; this checks the same in a plain build: glibc's count of heap bytes in
  // use (mallinfo2) does not grow over 1000 failing runs. Measured: the first few hundred
  // runs allocate ~2.6 KB once (lazily grown buffers), later counts move by a few hundred
  // bytes; with the leak put back the count grew by exactly 32 bytes per run (24 and the
  // chunk header): 12,800 B over 400 runs. Allowed: 4 KiB over 1000 (the leak: 32,000 B).
  auto failing_run = [] { return run_until_nan(0.3, 1.0).completed; };
  bool any_completed = false;
  for (int k = 0; k < 500; ++k) any_completed = failing_run() || any_completed;  // warm-up
  const std::size_t before = mallinfo2().uordblks;
  for (int k = 0; k < 1000; ++k) any_completed = failing_run() || any_completed;
  const std::size_t after = mallinfo2().uordblks;
  CHECK_FALSE(any_completed);
  INFO("heap in use after 500 failed runs " << before << " B, after 1000 more " << after << " B");
  CHECK(after <= before + 4096);
}
#endif

TEST_CASE("ida: an exception in the residual and a cancellation stop the run cleanly", "[dynamics][ida]") {
  {
    IdaOscillator osc;
    osc.t_throw = 0.55;
    IdaSettings s;
    s.dt_out = 0.1;
    s.t_end = 2.0;
    IdaIntegrator ida(osc, s);
    const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
    INFO(r.message);
    CHECK_FALSE(r.completed);
    CHECK_THAT(r.message, Catch::Contains("element 7 inverted (test)"));
    CHECK_THAT(r.message, Catch::Contains("stopped at t = 0.5"));
    REQUIRE(r.states.size() >= 6);
    CHECK(r.states[5].t == Approx(0.5));
  }
  {
    IdaOscillator osc;
    IdaSettings s;
    s.dt_out = 0.1;
    s.t_end = 2.0;
    IdaIntegrator ida(osc, s);
    const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1), [](const DynamicState& st) {
      if (st.t >= 0.5 - 1e-12) request_cancel();
    });
    clear_cancel();
    CHECK(r.interrupted);
    CHECK_FALSE(r.completed);
    CHECK_THAT(r.message, Catch::Contains("interrupted at t = 0.5"));
    REQUIRE(r.states.size() == 6);
    CHECK(r.states.back().t == Approx(0.5));
  }
}

namespace {
// u = cos 2t (m = 2, k = 8, u0 = 1), counting residual evaluations; `cancel_after` > 0
// requests a cancellation from inside the residual at that evaluation.
class CountingOscillator : public testing::ScalarSystem {
 public:
  long evaluations = 0, cancel_after = 0, evaluations_at_cancel = -1;
  void evaluate(double, const Vector& u, const Vector&, const Vector& a, bool, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    ++evaluations;
    if (evaluations == cancel_after) {
      request_cancel();
      evaluations_at_cancel = evaluations;
    }
    if (R) {
      R->resize(1);
      (*R)[0] = 2.0 * a[0] + 8.0 * u[0];
    }
    if (J) J->valuePtr()[0] = cf.K * 8.0 + cf.M * 2.0;
  }
};
}  // namespace

TEST_CASE("ida: a cancellation inside one long output interval stops it at once, its last step kept", "[dynamics][ida]") {
  // Issue #22: cancellation was polled between output times only, so a long output interval
  // ran to its end (> 40 s on a stiff case). One output interval over 100 s (about 30
  // periods, 5862 steps at rtol 1e-8); the residual requests the cancellation at its
  // 2000th evaluation. The old code finished the interval (3944 more evaluations) and
  // returned completed.
  CountingOscillator osc;
  osc.cancel_after = 2000;
  IdaSettings s;
  s.rtol = 1e-8;
  s.atol = 1e-10;
  s.dt_out = 100.0;
  s.t_end = 100.0;
  IdaIntegrator ida(osc, s);
  const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  clear_cancel();
  INFO(r.message);
  REQUIRE(osc.evaluations_at_cancel == 2000);
  CHECK(r.interrupted);
  CHECK_FALSE(r.completed);
  CHECK(osc.evaluations - osc.evaluations_at_cancel <= 1);  // IDA called nothing after the request
  // The initial state and IDA's last internal step, well inside the interval (not t = 100).
  REQUIRE(r.states.size() == 2);
  const DynamicState& last = r.states.back();
  CHECK(last.t > 1.0);
  CHECK(last.t < 99.0);
  CHECK(std::abs(last.u[0] - std::cos(2.0 * last.t)) < 1e-5);  // a converged step, not a trial iterate
  CHECK(std::abs(last.v[0] + 2.0 * std::sin(2.0 * last.t)) < 1e-5);
  CHECK(std::abs(last.a[0] + 4.0 * std::cos(2.0 * last.t)) < 1e-3);
  std::ostringstream t;
  t.precision(10);
  t << last.t;
  CHECK_THAT(r.message, Catch::Contains("IDA integration interrupted at t = " + t.str() + " (inside the output interval after t = 0)"));
  CHECK_THAT(r.message, Catch::Contains("results up to t = " + t.str() + " kept"));
  CHECK(r.steps > 100);
  CHECK(r.steps < 5000);
}

TEST_CASE("ida: a cancellation from another thread stops a long output interval within 0.5 s", "[dynamics][ida]") {
  // The CLI's SIGINT handler sets the flag asynchronously; here a thread does, 0.2 s into a
  // single output interval of 1e5 s (~3e7 steps, ~30 s). Measured: the run returns 2e-4 s
  // after the request. The old code ran on until analysis.max_steps (1e6 steps, 1.0 s after
  // the request) and reported a failure, not an interruption.
  CountingOscillator osc;
  IdaSettings s;
  s.dt_out = 1e5;
  s.t_end = 1e5;
  IdaIntegrator ida(osc, s);
  using clock = std::chrono::steady_clock;
  std::atomic<long long> requested_ns{0};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    requested_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now().time_since_epoch()).count();
    request_cancel();
  });
  const DynamicResult r = ida.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  const long long returned_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now().time_since_epoch()).count();
  canceller.join();
  clear_cancel();
  INFO(r.message);
  REQUIRE(requested_ns > 0);
  const double latency = 1e-9 * static_cast<double>(returned_ns - requested_ns.load());
  INFO("request to return: " << latency << " s");
  CHECK(r.interrupted);
  CHECK(latency < 0.5);
  CHECK_THAT(r.message, Catch::Contains("inside the output interval after t = 0"));
  REQUIRE(r.states.size() == 2);
  CHECK(r.states.back().t > 0.0);
  CHECK(r.states.back().t < 1e5);
  CHECK(std::abs(r.states.back().u[0] - std::cos(2.0 * r.states.back().t)) < 1e-2);
}

namespace {
// m a + c v + k u = F f(t) with f a load history (m = 2, c = 0.4, k = 8: wn = 2, zeta = 0.05),
// from rest; F large, so that the acceleration jump F / m at a step (5e4) is far beyond
// what IDA's error test (atol 1e-9) lets a step cross.
class SteppedOscillator : public testing::ScalarSystem {
 public:
  double F = 1e5;
  LoadHistory history;
  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    if (R) {
      R->resize(1);
      (*R)[0] = 2.0 * a[0] + 0.4 * v[0] + 8.0 * u[0] - F * history(t);
    }
    if (J) J->valuePtr()[0] = cf.K * 8.0 + cf.C * 0.4 + cf.M * 2.0;
  }
};

// Closed form: the response to a unit step switched on at t0 (0 before), times F.
double step_response(double t, double t0, double F) {
  if (t < t0) return 0.0;
  const double wn = 2.0, zeta = 0.05, wd = wn * std::sqrt(1 - zeta * zeta), s = t - t0;
  return F / 8.0 * (1.0 - std::exp(-zeta * wn * s) * (std::cos(wd * s) + zeta * wn / wd * std::sin(wd * s)));
}
}  // namespace

TEST_CASE("ida: a load step inside an output interval is a breakpoint: IDA restarts there and follows the closed form",
          "[dynamics][ida]") {
  // Issue #22: a load switched on just after the start with an output interval of 0.3 or
  // more failed with IDA_ERR_FAIL at the step ("results up to t = 0 kept"): the acceleration
  // jumps by F / m there, and no step across the jump passes the error test. Whether one got
  // through depended on where IDA's steps happened to fall (its first step is 0.001 times
  // the first output interval): without breakpoints, 4 of the 50 runs below failed (dt_out
  // 0.1 with t1 = 0.1 on the grid, 0.2 with 0.07 and 0.1, 0.3 with 0.03). With the history's
  // breakpoints IDA stops at the step (the residual there taken just before it), restarts
  // with the new acceleration, and every run follows the closed form.
  // Expected values: the exact step response (independent of IDA).
  double worst = 0.0;
  for (double dt_out : {0.1, 0.2, 0.3, 0.5, 1.0})
    for (double t1 : {0.001, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05, 0.07, 0.1, 0.13}) {
      INFO("dt_out = " << dt_out << ", t1 = " << t1);
      SteppedOscillator osc;
      osc.history.kind = HistoryKind::Step;
      osc.history.t1 = t1;
      IdaSettings s;
      s.dt_out = dt_out;
      s.t_end = 2.0;
      s.breakpoints = osc.history.breakpoints();
      IdaIntegrator ida(osc, s);
      const DynamicResult r = ida.run(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
      INFO(r.message);
      REQUIRE(r.completed);
      CHECK(ida.statistics().restarts == 1);
      REQUIRE(r.states.size() == static_cast<std::size_t>(std::ceil(2.0 / dt_out - 1e-9)) + 1);
      for (const DynamicState& st : r.states) {
        CHECK(st.t == Approx(std::min(st.step * dt_out, 2.0)).margin(1e-12));  // the output grid and t_end
        worst = std::max(worst, std::abs(st.u[0] - step_response(st.t, t1, osc.F)) / (osc.F / 8.0));
      }
      // On the grid point t1 = 0.1 (dt_out 0.1) the row holds the acceleration after the step.
      if (std::abs(t1 - dt_out) < 1e-12) CHECK(r.states[1].a[0] == Approx(osc.F / 2.0).epsilon(1e-6));
    }
  INFO("max |u - exact| / (F / k) = " << worst);
  CHECK(worst < 5e-5);  // measured 9.6e-6 (rtol 1e-6)
}

TEST_CASE("ida: a rectangular pulse (on at t1, off at t2) is followed through both jumps", "[dynamics][ida]") {
  // Pulse 0.05 <= t < 0.45 inside one output interval of 1 s: two restarts. Exact: the step
  // response at t1 minus the one at t2. Unsorted, duplicated and out-of-span breakpoints are
  // accepted (t = -1 and 5 ignored).
  SteppedOscillator osc;
  osc.history.kind = HistoryKind::RectangularPulse;
  osc.history.t1 = 0.05;
  osc.history.t2 = 0.45;
  IdaSettings s;
  s.dt_out = 1.0;
  s.t_end = 3.0;
  s.breakpoints = {0.45, 0.05, 0.45, -1.0, 5.0};
  IdaIntegrator ida(osc, s);
  const DynamicResult r = ida.run(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  INFO(r.message);
  REQUIRE(r.completed);
  CHECK(ida.statistics().restarts == 2);
  REQUIRE(r.states.size() == 4);
  for (const DynamicState& st : r.states) {
    const double exact = step_response(st.t, 0.05, osc.F) - step_response(st.t, 0.45, osc.F);
    CHECK(std::abs(st.u[0] - exact) < 5e-5 * osc.F / 8.0);
  }
  // Counters add up over the restarts (IDAReInit zeroes IDA's own).
  CHECK(ida.statistics().steps == r.steps);
  CHECK(ida.statistics().steps > 50);
  CHECK(ida.statistics().residual_evaluations > ida.statistics().steps);
}

TEST_CASE("ida: load histories name their jumps and kinks as breakpoints", "[dynamics][ida]") {
  LoadHistory h;
  CHECK(h.breakpoints() == std::vector<double>{0.0});  // constant: on at t = 0
  h.kind = HistoryKind::Step;
  h.t1 = 0.2;
  CHECK(h.breakpoints() == std::vector<double>{0.2});
  h.kind = HistoryKind::RampRamp;
  h.t2 = 0.5;
  CHECK(h.breakpoints() == std::vector<double>{0.0, 0.2, 0.5});
  h.kind = HistoryKind::Ramp;
  CHECK(h.breakpoints().empty());
  h.kind = HistoryKind::Table;
  h.times = {0.0, 1.0, 2.0};
  h.values = {0.0, 1.0, 0.5};
  CHECK(h.breakpoints() == h.times);
}

#endif  // SLIDEBEAM_HAVE_IDA
