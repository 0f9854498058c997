// The point-to-point and tabulated motion laws (fem/axial_motion.hpp, base/cubic_spline.hpp,
// io/motion_spec.hpp). Expected values: the derivatives of the septic smooth step
// f = 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7 in closed form (f' = 140 s^3 (1 - s)^3; peaks 35/16,
// 7.5132 and 52.5 found by sympy from f), central differences of L and V (an independent
// route to V and dV), and the exactness of a not-a-knot spline on a cubic polynomial.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/base/cubic_spline.hpp"
#include "slidebeam/fem/axial_motion.hpp"
#include "slidebeam/io/motion_spec.hpp"

using slidebeam::AxialMotion;
using slidebeam::CubicSpline;
using slidebeam::InputError;

namespace {

double central_difference(const AxialMotion& m, double t, double h, int what) {
  const auto a = m.at(t + h), b = m.at(t - h);
  const double fa = what == 0 ? a.L : what == 1 ? a.V : a.dV, fb = what == 0 ? b.L : what == 1 ? b.V : b.dV;
  return (fa - fb) / (2 * h);
}

std::string motion_law_error(const std::string& body) {
  try {
    const toml::table t = toml::parse(body);
    const auto m = slidebeam::io::parse_motion(t);
    slidebeam::io::validate_motion(m, 0.0, 2.0, 1e-3);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("point-to-point: the septic step from L0 to L1 with bounded jerk", "[motion]") {
  const double L0 = 0.1, L1 = 1.2, T = 3.0, t0 = 0.5, dL = L1 - L0;
  const auto m = AxialMotion::point_to_point(L0, L1, T, t0);
  CHECK(m.at(0.0).L == L0);
  CHECK(m.at(t0).L == L0);
  CHECK(m.at(t0 + T).L == L1);
  CHECK(m.at(10.0).L == L1);
  CHECK(m.at(10.0).V == 0.0);
  CHECK(m.at(t0 + 0.5 * T).L == Approx(L0 + 0.5 * dL).epsilon(1e-15));  // f(1/2) = 1/2 by symmetry
  CHECK(m.at(t0 + 0.5 * T).V == Approx(2.1875 * dL / T).epsilon(1e-15));  // f'(1/2) = 140/64
  CHECK(m.at(t0 + 0.5 * T).d2V == Approx(-52.5 * dL / (T * T * T)).epsilon(1e-14));  // f'''(1/2) = -52.5
  // V, dV, d2V are the derivatives of L, V, dV (central differences, error O(h^2) ~ 1e-10 here)
  double vmax = 0, amax = 0, jmax = 0;
  for (int k = 1; k < 300; ++k) {
    const double t = t0 + T * k / 300.0;
    const auto s = m.at(t);
    CHECK(s.V == Approx(central_difference(m, t, 1e-5, 0)).margin(1e-9));
    CHECK(s.dV == Approx(central_difference(m, t, 1e-5, 1)).margin(1e-8));
    CHECK(s.d2V == Approx(central_difference(m, t, 1e-5, 2)).margin(1e-7));
    vmax = std::max(vmax, std::abs(s.V)), amax = std::max(amax, std::abs(s.dV)), jmax = std::max(jmax, std::abs(s.d2V));
  }
  CHECK(vmax <= 2.1875 * dL / T * (1 + 1e-12));
  CHECK(amax <= 7.513188403792246 * dL / (T * T) * (1 + 1e-12));
  CHECK(jmax <= 52.5 * dL / (T * T * T) * (1 + 1e-12));
  // continuous at both ends: V, dV and the jerk vanish there
  for (double te : {t0 + 1e-9, t0 + T - 1e-9}) {
    CHECK(std::abs(m.at(te).V) < 1e-20);
    CHECK(std::abs(m.at(te).dV) < 1e-13);
    CHECK(std::abs(m.at(te).d2V) < 1e-5);
  }
  // retraction: L1 < L0 runs the same step backwards
  const auto back = AxialMotion::point_to_point(L1, L0, T, t0);
  CHECK(back.at(t0 + 0.3 * T).L == Approx(L0 + L1 - m.at(t0 + 0.3 * T).L).epsilon(1e-14));
}

TEST_CASE("cubic spline: not-a-knot reproduces a cubic, three points the parabola, two the line", "[motion][spline]") {
  auto p = [](double x) { return 0.3 - 0.2 * x + 0.7 * x * x - 0.11 * x * x * x; };
  const std::vector<double> xs = {0.0, 0.3, 0.35, 1.0, 1.7, 2.0, 3.1};  // uneven spacing
  std::vector<double> ys;
  for (double x : xs) ys.push_back(p(x));
  const CubicSpline s(xs, ys);
  for (double x = 0.0; x <= 3.1; x += 0.0137) {
    const auto d = s.at(x);
    CHECK(d[0] == Approx(p(x)).margin(1e-13));
    CHECK(d[1] == Approx(-0.2 + 1.4 * x - 0.33 * x * x).margin(1e-12));
    CHECK(d[2] == Approx(1.4 - 0.66 * x).margin(1e-11));
    CHECK(d[3] == Approx(-0.66).margin(1e-10));
  }
  const CubicSpline parabola({0.0, 1.0, 3.0}, {1.0, 2.0, 10.0});  // y = 1 + 0.5 x... : 1, 2, 10 -> y = 1 + x^2 - ... check below
  // through (0,1), (1,2), (3,10): y = 1 + a x + b x^2 with a + b = 1, 3a + 9b = 9 -> b = 1, a = 0
  CHECK(parabola.at(2.0)[0] == Approx(5.0).epsilon(1e-14));
  CHECK(parabola.at(2.0)[2] == Approx(2.0).epsilon(1e-14));
  const CubicSpline line({1.0, 2.0}, {3.0, 5.0});
  CHECK(line.at(1.25)[0] == Approx(3.5).epsilon(1e-15));
  CHECK(line.at(1.25)[1] == Approx(2.0).epsilon(1e-15));
  CHECK_THROWS_WITH(CubicSpline({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}, "motion.times"),
                    "motion.times: abscissae must increase strictly: point 2 at 1 follows 1");
  CHECK_THROWS_WITH(CubicSpline({0.0}, {1.0}, "motion.times"), "motion.times: needs at least 2 points, got 1");
}

TEST_CASE("motion table: a tabulated L(t) with consistent V and dV/dt", "[motion][spline]") {
  // a tabulated deployment: L = 0.1 + 0.3 t^2 - 0.05 t^3 sampled at 9 uneven times; the spline is exact on it
  std::vector<double> ts = {0.0, 0.2, 0.5, 0.7, 1.0, 1.3, 1.6, 1.8, 2.0}, ls;
  for (double t : ts) ls.push_back(0.1 + 0.3 * t * t - 0.05 * t * t * t);
  const auto m = AxialMotion::table(ts, ls);
  for (double t = 0.0; t <= 2.0; t += 0.01) {
    CHECK(m.at(t).L == Approx(0.1 + 0.3 * t * t - 0.05 * t * t * t).margin(1e-14));
    CHECK(m.at(t).V == Approx(0.6 * t - 0.15 * t * t).margin(1e-13));
    CHECK(m.at(t).dV == Approx(0.6 - 0.3 * t).margin(1e-12));
  }
  // any table: V and dV are the derivatives of the same interpolant (central differences)
  const auto w = AxialMotion::table({0.0, 0.5, 1.0, 1.5, 2.0}, {0.2, 0.25, 0.4, 0.42, 0.6});
  for (double t = 0.05; t < 2.0; t += 0.1) {
    CHECK(w.at(t).V == Approx(central_difference(w, t, 1e-6, 0)).margin(1e-8));
    CHECK(w.at(t).dV == Approx(central_difference(w, t, 1e-6, 1)).margin(1e-7));
  }
  CHECK(w.table_span().first == 0.0);
  CHECK(w.table_span().second == 2.0);
}

TEST_CASE("motion table and point-to-point from a case file; bad input named", "[motion][io]") {
  using slidebeam::io::parse_motion;
  {
    const toml::table t = toml::parse("kind = \"point-to-point\"\nL0 = 0.1\nL1 = 1.2\nduration = 3.0\nt0 = 0.5\n");
    const auto m = parse_motion(t);
    CHECK(m.kind == "point-to-point");
    CHECK(m.motion.at(2.0).L == Approx(0.65).epsilon(1e-14));  // the midpoint of the step
  }
  {
    const toml::table t = toml::parse("kind = \"table\"\ntimes = [0.0, 1.0, 2.0, 3.0]\nlengths = [0.1, 0.2, 0.4, 0.7]\n");
    const auto m = parse_motion(t);
    CHECK(m.motion.at(1.0).L == Approx(0.2).epsilon(1e-14));  // interpolating
    CHECK(m.motion.at(3.0).L == Approx(0.7).epsilon(1e-14));
  }
  CHECK(motion_law_error("kind = \"table\"\ntimes = [0.0, 1.0, 2.0]\nlengths = [0.1, 0.2, 0.4]\n").empty());
  CHECK(motion_law_error("kind = \"table\"\ntimes = [0.0, 1.0]\nlengths = [0.1, 0.2]\n") ==
        "motion.times: must cover the analysis span [0, 2] s (a table is not extrapolated), the table runs from 0 to 1 s");
  CHECK(motion_law_error("kind = \"table\"\ntimes = [0.0, 2.0, 1.0]\nlengths = [0.1, 0.2, 0.4]\n") ==
        "motion.times: abscissae must increase strictly: point 2 at 1 follows 2");
  CHECK(motion_law_error("kind = \"table\"\ntimes = [0.0, 2.0]\nlengths = [0.1, -0.2]\n") == "motion.lengths[1]: must be > 0 (a free length), got -0.2");
  CHECK(motion_law_error("kind = \"table\"\ntimes = [0.0, 2.0]\nlengths = [0.1, \"x\"]\n") == "motion.lengths[1]: must be a number, got the string \"x\"");
  CHECK(motion_law_error("kind = \"table\"\ntimes = [0.0, 2.0, 3.0]\nlengths = [0.1, 0.2]\n") ==
        "motion.times: needs as many values as abscissae, got 2 and 3");
  CHECK(motion_law_error("kind = \"table\"\nlengths = [0.1, 0.2]\n") == "motion.times: is required for kind = \"table\" (an array of numbers)");
  CHECK(motion_law_error("kind = \"point-to-point\"\nL0 = 0.1\nL1 = 1.2\nduration = 0.0\n").rfind("motion.duration: must be", 0) == 0);
  CHECK(motion_law_error("kind = \"point-to-point\"\nL0 = 0.1\nL1 = 1.2\nduration = 1.0\nV0 = 1.0\n") ==
        "motion.V0: does not apply to kind = \"point-to-point\"; allowed here: kind, L0, L1, duration, t0");
}
