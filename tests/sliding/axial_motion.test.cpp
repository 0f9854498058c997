// AxialMotion: laws (4.1.32)-(4.1.34), (6.1.2)-(6.1.5), (6.5.1) and bound checks.
// References: closed-form values computed by hand from the printed laws, and the
// derivatives V, dV/dt, d2V/dt2 checked against 4th-order central differences of the
// next-lower quantity (an independent method; truncation error O(h^4) ~ 1e-10 here).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "slidebeam/fem/axial_motion.hpp"

using slidebeam::AxialMotion;
using slidebeam::InputError;

namespace {
double d1(const std::function<double(double)>& f, double t, double h) {
  return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h);
}
void check_derivatives(const AxialMotion& m, double t, double tol) {
  const double h = 1e-3;
  auto L = [&](double s) { return m.at(s).L; };
  auto V = [&](double s) { return m.at(s).V; };
  auto A = [&](double s) { return m.at(s).dV; };
  const auto s = m.at(t);
  CHECK(s.V == Approx(d1(L, t, h)).margin(tol));
  CHECK(s.dV == Approx(d1(V, t, h)).margin(tol));
  CHECK(s.d2V == Approx(d1(A, t, h)).margin(tol * 10));
}
}  // namespace

TEST_CASE("axial motion laws: closed-form values and derivatives", "[sliding][axial]") {
  const double pi = std::acos(-1.0);
  SECTION("quadratic (4.1.32): spaghetti case of 4.1.4.1, L0 = 0.521, V0 = -0.03, a0 = -0.054") {
    const auto m = AxialMotion::quadratic(0.521, -0.03, -0.054);
    const auto s = m.at(2.0);  // hand: 0.521 - 0.06 - 0.108 = 0.353; V = -0.03 - 0.108
    CHECK(s.L == Approx(0.353).epsilon(1e-14));
    CHECK(s.V == Approx(-0.138).epsilon(1e-14));
    CHECK(s.dV == -0.054);
    check_derivatives(m, 1.3, 1e-9);
  }
  SECTION("repositional (4.1.33): L0 = 0.35, c0 = 0.7, t0 = 1.2 reaches L0 + c0 at t0 with V = 0") {
    const auto m = AxialMotion::repositional(0.35, 0.7, 1.2);
    CHECK(m.L(1.2) == Approx(1.05).epsilon(1e-14));
    CHECK(m.V(1.2) == Approx(0.0).margin(1e-14));
    CHECK(m.V(0.6) == Approx(2 * 0.7 / 1.2).epsilon(1e-14));  // peak velocity 2 c0/t0 at t0/2
    CHECK(m.L(0.6) == Approx(0.35 + 0.35).epsilon(1e-14));
    check_derivatives(m, 0.37, 1e-8);
  }
  SECTION("perturbed (4.1.34)") {
    const auto m = AxialMotion::perturbed(0.4255, 0.0133, 40.0, 0.041);
    const double t = pi / 80.0;  // sin(40 t) = 1
    CHECK(m.L(t) == Approx(0.4255 * 1.0133 + 0.041 * t).epsilon(1e-14));
    CHECK(m.V(t) == Approx(0.041).epsilon(1e-12));
    check_derivatives(m, 0.11, 1e-6);
  }
  SECTION("parabolic (6.1.5): L = alpha sqrt t, singular start rejected") {
    const auto m = AxialMotion::parabolic(0.5);
    CHECK(m.L(4.0) == Approx(1.0).epsilon(1e-15));
    CHECK(m.V(4.0) == Approx(0.125).epsilon(1e-15));
    CHECK(m.dV(4.0) == Approx(-0.25 * 0.5 / 8.0).epsilon(1e-15));
    check_derivatives(m, 1.0, 1e-9);
    CHECK_THROWS_AS(m.at(0.0), InputError);
    CHECK_THROWS_AS(m.check_bounds(0.0, 1.0, 0.0, 10.0), InputError);
  }
  SECTION("periodic (6.5.1)") {
    const auto m = AxialMotion::periodic(0.525, 0.2, 30.0);
    CHECK(m.L(0.0) == Approx(0.525 * 0.8).epsilon(1e-15));
    CHECK(m.L(pi / 30.0) == Approx(0.525 * 1.2).epsilon(1e-14));
    check_derivatives(m, 0.05, 1e-6);
  }
  SECTION("user-defined with finite-difference d2V") {
    const auto m = AxialMotion::user([](double t) { return 1.0 + std::sin(t); }, [](double t) { return std::cos(t); },
                                     [](double t) { return -std::sin(t); });
    CHECK(m.at(0.3).d2V == Approx(-std::cos(0.3)).epsilon(1e-8));
  }
}

TEST_CASE("axial motion: invalid parameters and bounds name the field and the time", "[sliding][axial]") {
  CHECK_THROWS_AS(AxialMotion::quadratic(-1.0, 0.0), InputError);
  CHECK_THROWS_AS(AxialMotion::repositional(1.0, 0.7, 0.0), InputError);
  CHECK_THROWS_AS(AxialMotion::periodic(1.0, 1.5, 1.0), InputError);
  CHECK_THROWS_AS(AxialMotion::user({}, {}, {}), InputError);
  // Retraction L = 0.521 - 0.03 t - 0.027 t^2 falls below 0.2 m at the root of
  // 0.027 t^2 + 0.03 t - 0.321 = 0: t = (-0.03 + sqrt(0.0009 + 4*0.027*0.321)) / 0.054 = 2.93694081...
  const auto m = AxialMotion::quadratic(0.521, -0.03, -0.054);
  CHECK_NOTHROW(m.check_bounds(0.0, 2.9, 0.2, 1.0));
  try {
    m.check_bounds(0.0, 5.0, 0.2, 1.0);
    FAIL("no exception");
  } catch (const InputError& e) {
    const double t_exact = (-0.03 + std::sqrt(0.0009 + 4 * 0.027 * 0.321)) / 0.054;
    const std::string msg = e.what();
    CHECK(e.field() == "axial_motion");
    INFO(msg);
    const auto pos = msg.find("at t = ");
    REQUIRE(pos != std::string::npos);
    const double t_reported = std::stod(msg.substr(pos + 7));
    CHECK(t_reported == Approx(t_exact).epsilon(1e-8));  // bisection to 1e-9 of the span
  }
}
