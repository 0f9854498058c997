// Dormand-Prince 5(4) (solvers/runge_kutta.hpp). References: exact solutions of
// y' = -y (exp) and of the harmonic oscillator; bad settings raise InputError.
#include <catch2/catch.hpp>

#include <cmath>

#include "slidebeam/solvers/runge_kutta.hpp"

using namespace slidebeam;

TEST_CASE("Dormand-Prince 5(4) meets its tolerance and lands on the output grid", "[solvers][rk]") {
  RungeKuttaSettings s;
  s.t_end = 20.0;
  s.output_dt = 0.5;
  s.rtol = 1e-10;
  s.atol = 1e-12;
  Eigen::VectorXd y(2);
  y << 1.0, 0.0;
  double err = 0.0;
  int outputs = 0;
  const auto rep = dormand_prince([](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { dx << x(1), -4.0 * x(0); }, y, s,
                                  [&](double t, const Eigen::VectorXd& x) {
                                    ++outputs;
                                    CHECK(std::abs(t / 0.5 - std::round(t / 0.5)) < 1e-12);
                                    err = std::max(err, std::abs(x(0) - std::cos(2 * t)));
                                  });
  REQUIRE(rep.completed);
  CHECK(outputs == 41);
  CHECK(err < 1e-8);  // global error ~ tolerance x number of periods
  CHECK(rep.accepted < 2000);
  Eigen::VectorXd z(1);
  z << 1.0;
  s.output_dt = 0.0;
  dormand_prince([](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { dx = -x; }, z, s, [](double, const Eigen::VectorXd&) {});
  CHECK(z(0) == Approx(std::exp(-20.0)).margin(1e-11));  // atol 1e-12 per step, decaying
  s.rtol = -1.0;
  CHECK_THROWS_AS(dormand_prince([](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { dx = -x; }, z, s,
                                 [](double, const Eigen::VectorXd&) {}),
                  InputError);
}
