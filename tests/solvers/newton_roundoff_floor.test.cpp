// Newton's round-off floor test (solvers/newton.hpp, issue #22 item 11).
//
// A node held between two pre-tensioned springs of stiffness k/2 each (tension T), loaded
// by P along them: R(x) = (T + k x / 2) - (T - k x / 2) - P, J = k. The exact solution is
// x = P / k, reached by the first Newton step. But each spring force is a number near T,
// so R can be evaluated no finer than about ulp(T): with T = 1e11, P = 0.3, k = 1 the
// residual floor (~1e-5) is above the guard 1e-6 P, the energy floor E_k / E_1 (~1e-9)
// above 1e-14, and the correction (~1e-5 of x) far above the round-off increment test;
// the iterate wanders within that floor forever. The same happens to the fine-mesh
// cantilever (EA/h, EI/h^3 forces from coordinates ~ L): docs/reliability.md.
// Before the floor test this ran into "no convergence in 30 iterations"; now it stops
// within the floor, |x - P/k| <= 2 ulp(T) / k (each of the two forces rounds by up to half
// an ulp of T, their difference exactly). Without the pre-tension the same problem still
// stops on the ordinary energy test with the exact answer.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "slidebeam/solvers/newton.hpp"

using namespace slidebeam;

namespace {

struct PretensionedResult {
  NewtonReport report;
  double x = 0.0;
};

PretensionedResult solve_pretensioned(double T, double P, double k) {
  ResidualSystem::Matrix J(1, 1);
  J.insert(0, 0) = k;
  J.makeCompressed();
  LinearSolver solver;
  NewtonSettings s;  // defaults: energy 1e-14, residual guard 1e-6, 30 iterations
  NewtonWorkspace ws;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  auto evaluate = [&](const Eigen::VectorXd& y, Eigen::VectorXd* R, ResidualSystem::Matrix* Jm) {
    if (R) {
      R->resize(1);
      const double left = T + 0.5 * k * y[0], right = T - 0.5 * k * y[0];
      (*R)[0] = (left - right) - P;
    }
    if (Jm) Jm->valuePtr()[0] = k;
  };
  PretensionedResult r;
  r.report = newton_solve(evaluate, x, J, solver, s, P, ws);
  r.x = x[0];
  return r;
}

}  // namespace

TEST_CASE("newton: a residual with a round-off floor above the guard stops at the floor, within it of the exact solution",
          "[newton][roundoff]") {
  const double T = 1e11, P = 0.3, k = 1.0;
  const double ulp_T = std::nextafter(T, std::numeric_limits<double>::infinity()) - T;  // 2^-16
  const PretensionedResult r = solve_pretensioned(T, P, k);
  INFO(r.report.reason << "; x = " << r.x << " after " << r.report.iterations << " iterations, residual "
                       << r.report.residual_norm << ", E/E1 " << r.report.energy / r.report.first_energy);
  REQUIRE(r.report.converged);
  CHECK(std::abs(r.x - P / k) <= 2.0 * ulp_T / k);
  // It stops because the floor is reached, not by luck on the guard: the guard cannot hold.
  CHECK(r.report.residual_norm > 1e-6 * P);

  // No pre-tension: no floor, the ordinary energy test (2.1.35) and guard, the exact answer.
  const PretensionedResult plain = solve_pretensioned(0.0, P, k);
  REQUIRE(plain.report.converged);
  CHECK(std::abs(plain.x - P / k) <= 4 * std::numeric_limits<double>::epsilon() * P / k);
  CHECK(plain.report.residual_norm <= 1e-6 * P);
}
