// Time integrators on systems with exact solutions: a linear oscillator (closed form),
// and the nonlinear pendulum's energy. Expected values: exact solutions and the known
// accuracy of the schemes (second order; average acceleration conserves the energy of a
// linear undamped system exactly; generalized-alpha with rho_inf < 1 damps high
// frequencies), never our own output.
#include <catch2/catch.hpp>
#include <cmath>

#include "slidebeam/solvers/time_integration.hpp"
#include "solvers/scalar_system.hpp"

using namespace slidebeam;

namespace {

using testing::Oscillator;  // R = m a + c v + k u + k3 u^3 - f0 cos(w t), one DOF (solvers/scalar_system.hpp)

double run_error(TimeScheme scheme, double dt, double rho = 1.0) {
  Oscillator osc;  // omega = 2, free vibration from u0 = 1: u = cos(2 t)
  TimeIntegrationSettings s;
  s.scheme = scheme;
  s.rho_inf = rho;
  s.dt = dt;
  s.t_end = 5.0;
  TimeIntegrator ti(osc, s);
  const DynamicResult r = ti.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  REQUIRE(r.completed);
  REQUIRE(r.states.back().t == 5.0);
  return std::abs(r.states.back().u[0] - std::cos(2.0 * 5.0));
}

}  // namespace

TEST_CASE("time integration: second-order convergence on the linear oscillator", "[dynamics][integrator]") {
  for (auto scheme : {TimeScheme::Newmark, TimeScheme::GeneralizedAlpha}) {
    for (double rho : {1.0, 0.8}) {
      const double e1 = run_error(scheme, 0.01, rho), e2 = run_error(scheme, 0.005, rho);
      INFO("scheme " << int(scheme) << " rho " << rho << " errors " << e1 << " " << e2);
      CHECK(std::log2(e1 / e2) == Approx(2.0).margin(0.05));
      CHECK(e2 < 1e-3);
      if (scheme == TimeScheme::Newmark) break;
    }
  }
}

TEST_CASE("time integration: average acceleration conserves the linear oscillator's energy", "[dynamics][integrator]") {
  Oscillator osc;
  TimeIntegrationSettings s;
  s.dt = 0.3;  // large step: the trapezoidal rule is unconditionally stable and conservative
  s.t_end = 300.0;
  TimeIntegrator ti(osc, s);
  double emax = 0, emin = 1e300;
  ti.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1), [&](const DynamicState& st) {
    const double E = 0.5 * osc.m * st.v[0] * st.v[0] + 0.5 * osc.k * st.u[0] * st.u[0];
    emax = std::max(emax, E);
    emin = std::min(emin, E);
  });
  CHECK((emax - emin) / emax < 1e-12);
}

TEST_CASE("time integration: generalized-alpha damps the unresolved frequency as rho_inf says", "[dynamics][integrator]") {
  // For omega dt -> infinity the amplification matrix of Chung & Hulbert's scheme has the
  // triple eigenvalue -rho_inf (a Jordan block), so |u_n| ~ C n^2 rho^n: the decay rate
  // per step |u_N|^(1/N) / N^(2/N) tends to rho; N is chosen so that rho^N ~ 1e-8 keeps the
  // amplitude far above round-off, and the constant C (< 1 here) leaves up to 4 % (measured 0.488, 0.771, 0.933).
  Oscillator osc;
  osc.m = 1.0;
  osc.k = 4e6;  // omega = 2000, dt = 1: omega dt = 2000
  for (double rho : {0.5, 0.8, 0.95}) {
    TimeIntegrationSettings s;
    s.scheme = TimeScheme::GeneralizedAlpha;
    s.rho_inf = rho;
    s.dt = 1.0;
    const int N = static_cast<int>(std::ceil(std::log(1e-8) / std::log(rho)));
    s.t_end = N;
    TimeIntegrator ti(osc, s);
    const DynamicResult r = ti.run(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
    REQUIRE(r.completed);
    const double rate = std::pow(std::abs(r.states[N].u[0]), 1.0 / N) / std::pow(double(N), 2.0 / N);
    INFO("rho " << rho << " measured decay per step " << rate);
    CHECK(rate == Approx(rho).epsilon(0.05));
  }
}

TEST_CASE("time integration: forced Duffing oscillator, Newton per step and modified Newton agree", "[dynamics][integrator]") {
  Oscillator osc;
  osc.k3 = 5.0;
  osc.c = 0.1;
  osc.f0 = 3.0;
  osc.w = 1.3;
  TimeIntegrationSettings s;
  s.dt = 0.01;
  s.t_end = 20.0;
  TimeIntegrator full(osc, s);
  const DynamicResult a = full.run(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  s.newton.method = NewtonMethod::Modified;
  s.newton.max_iterations = 200;
  TimeIntegrator mod(osc, s);
  const DynamicResult b = mod.run(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  REQUIRE(a.completed);
  REQUIRE(b.completed);
  CHECK(std::abs(a.states.back().u[0] - b.states.back().u[0]) < 1e-8);
  CHECK(b.total_iterations >= a.total_iterations);
}

TEST_CASE("time integration: bad settings are rejected by name", "[dynamics][validation]") {
  Oscillator osc;
  TimeIntegrationSettings s;
  s.t_end = 1.0;
  CHECK_THROWS_WITH(TimeIntegrator(osc, s), Catch::Contains("analysis.dt: must be a finite number > 0, got 0"));
  s.dt = 0.1;
  s.t_end = -1.0;
  CHECK_THROWS_WITH(TimeIntegrator(osc, s), Catch::Contains("analysis.t_end: must be greater than the start time"));
  s.t_end = 1.0;
  s.scheme = TimeScheme::GeneralizedAlpha;
  s.rho_inf = 1.5;
  CHECK_THROWS_WITH(TimeIntegrator(osc, s), Catch::Contains("analysis.rho_inf: must be in [0, 1], got 1.5"));
}
