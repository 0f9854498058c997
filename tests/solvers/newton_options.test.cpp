// The opt-in Newton options (benchmarks/bench_end_to_end --line-search, --predictor):
//  * energy line search (NewtonSettings::line_search): R(x) = atan(x) from x0 = 3. Plain
//    Newton diverges for |x0| > 1.3917 (the root of 2x = (1 + x^2) atan x: each step
//    overshoots further); R is the gradient of the convex x atan x - ln(1 + x^2)/2, so the
//    line search on s(a) = dx . R(x0 + a dx) must bring it to the exact root x = 0;
//  * step predictors (TimeIntegrationSettings::predictor) change the first iterate only:
//    the converged Duffing history is the same equations' solution (to the Newton tolerance).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "slidebeam/solvers/newton.hpp"
#include "slidebeam/solvers/time_integration.hpp"
#include "solvers/scalar_system.hpp"

using namespace slidebeam;

namespace {

NewtonReport solve_atan(double x0, bool line_search, double& x_end) {
  ResidualSystem::Matrix J(1, 1);
  J.insert(0, 0) = 1.0;
  J.makeCompressed();
  LinearSolver solver;
  NewtonSettings s;
  s.line_search = line_search;
  s.max_iterations = 40;
  NewtonWorkspace ws;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, x0);
  auto evaluate = [](const Eigen::VectorXd& y, Eigen::VectorXd* R, ResidualSystem::Matrix* Jm) {
    if (R) {
      R->resize(1);
      (*R)[0] = std::atan(y[0]);
    }
    if (Jm) Jm->valuePtr()[0] = 1.0 / (1.0 + y[0] * y[0]);
  };
  const NewtonReport r = newton_solve(evaluate, x, J, solver, s, 1.0, ws);
  x_end = x[0];
  return r;
}

// The forced Duffing oscillator m = 2, c = 0.1, k = 8, k3 = 5, f0 = 3, w = 1.3.
testing::Oscillator duffing() {
  testing::Oscillator o;
  o.c = 0.1;
  o.k3 = 5.0;
  o.f0 = 3.0;
  o.w = 1.3;
  return o;
}

}  // namespace

TEST_CASE("newton: the energy line search rescues a diverging full Newton (atan)", "[newton][line-search]") {
  double x_plain = 0.0, x_ls = 0.0;
  const NewtonReport plain = solve_atan(3.0, false, x_plain);
  const NewtonReport ls = solve_atan(3.0, true, x_ls);
  INFO("plain: " << plain.reason << " x = " << x_plain << "; line search: " << ls.iterations << " iterations, x = " << x_ls);
  CHECK_FALSE(plain.converged);  // it once "converged" at x = -3.8e292: ||dx|| <= tol ||x|| with both norms inf
  CHECK(plain.reason.find("diverged") != std::string::npos);
  REQUIRE(ls.converged);
  CHECK(std::abs(x_ls) < 1e-10);
  // Inside the convergence region the line search never triggers: identical iterates.
  double a = 0.0, b = 0.0;
  const NewtonReport pa = solve_atan(1.0, false, a), pb = solve_atan(1.0, true, b);
  REQUIRE(pa.converged);
  REQUIRE(pb.converged);
  CHECK(a == b);
  CHECK(pa.iterations == pb.iterations);
}

TEST_CASE("time integration: step predictors change the first iterate, not the solution", "[dynamics][integrator]") {
  testing::Oscillator osc = duffing();
  TimeIntegrationSettings s;
  s.dt = 0.01;
  s.t_end = 10.0;
  s.newton.residual_tolerance = 1e-10;
  const DynamicResult ref = TimeIntegrator(osc, s).run(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  REQUIRE(ref.completed);
  for (StepPredictor p : {StepPredictor::ConstantAcceleration, StepPredictor::ConstantVelocity}) {
    s.predictor = p;
    const DynamicResult r = TimeIntegrator(osc, s).run(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
    REQUIRE(r.completed);
    REQUIRE(r.states.size() == ref.states.size());
    double d = 0.0;
    for (std::size_t k = 0; k < r.states.size(); ++k) d = std::max(d, std::abs(r.states[k].u[0] - ref.states[k].u[0]));
    INFO("predictor " << static_cast<int>(p) << " max difference " << d << ", iterations " << r.total_iterations
                      << " vs " << ref.total_iterations);
    CHECK(d < 1e-9);
    // A smooth history: extrapolating from the last step starts closer than du = 0.
    CHECK(r.total_iterations <= ref.total_iterations);
  }
}

// NewtonSettings::energy_residual. Reference: a plain Newton loop written out here for
// R(x) = x^3 - 8 from x0 = 5 (an independent implementation of the two stopping rules):
// Current stops at the first k with |dx_k R(x_k)| <= tol, Updated (OpenSees EnergyIncr)
// at the first k with |dx_k R(x_k + dx_k)| <= tol; both return x_{k+1}.
TEST_CASE("Newton energy test on the updated residual stops where a hand-written loop says", "[newton]") {
  const double tol = 1e-12;
  int k_current = 0, k_updated = 0;
  double x_current = 0.0, x_updated = 0.0;
  {
    double x = 5.0;
    for (int k = 1; k <= 30; ++k) {
      const double r = x * x * x - 8.0, dx = -r / (3.0 * x * x);
      const double x_next = x + dx, r_next = x_next * x_next * x_next - 8.0;
      if (k_current == 0 && std::abs(dx * r) <= tol) k_current = k, x_current = x_next;
      if (k_updated == 0 && std::abs(dx * r_next) <= tol) k_updated = k, x_updated = x_next;
      x = x_next;
    }
  }
  REQUIRE(k_updated == k_current - 1);  // the look-ahead saves one iteration here
  for (const auto which : {EnergyResidual::Current, EnergyResidual::Updated}) {
    ResidualSystem::Matrix J(1, 1);
    J.insert(0, 0) = 1.0;
    J.makeCompressed();
    LinearSolver solver;
    NewtonSettings s;
    s.energy_tolerance = 1e-300;  // only the absolute test
    s.absolute_energy_tolerance = tol;
    s.residual_tolerance = std::numeric_limits<double>::infinity();  // no norm guard (OpenSees has none)
    s.increment_tolerance = 0.0;
    s.energy_residual = which;
    NewtonWorkspace ws;
    Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 5.0);
    auto evaluate = [](const Eigen::VectorXd& y, Eigen::VectorXd* R, ResidualSystem::Matrix* Jm) {
      if (R) {
        R->resize(1);
        (*R)[0] = y[0] * y[0] * y[0] - 8.0;
      }
      if (Jm) Jm->valuePtr()[0] = 3.0 * y[0] * y[0];
    };
    // An infinite residual tolerance switches the guard off; it must not declare the start
    // state (R = 117) to be in equilibrium (it did: 0 iterations).
    const NewtonReport r = newton_solve(evaluate, x, J, solver, s, 1.0, ws);
    REQUIRE(r.converged);
    if (which == EnergyResidual::Current) {
      CHECK(r.iterations == k_current);
      CHECK(x[0] == x_current);
    } else {
      CHECK(r.iterations == k_updated);
      CHECK(x[0] == x_updated);
    }
  }
}
