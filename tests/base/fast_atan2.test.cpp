// fast_atan2 (base/fast_atan2.hpp), the chord angle of the co-rotational beam kernel.
// Expected values: libm's std::atan2 (glibc documents < 1 ulp; an independent
// implementation: tables and correction steps, not a polynomial fit) and C's exact
// special-value rules (C11 Annex F.10.1.4). Bound: 2 ulp, what the method guarantees
// (the reduced atan(u) is within 5.5e-18 relative; the octant steps u + pi/4, pi/2 - r,
// pi - r each add at most one rounding of a result >= pi/8 in magnitude, plus libm's own).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "slidebeam/base/fast_atan2.hpp"

namespace {
/// Distance in units in the last place between two finite doubles of the same sign.
std::int64_t ulp_distance(double a, double b) {
  if (a == b) return 0;
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  if ((ia < 0) != (ib < 0)) return std::numeric_limits<std::int64_t>::max();
  return ia > ib ? ia - ib : ib - ia;
}
}  // namespace

TEST_CASE("fast_atan2 is within 2 ulp of std::atan2 over all octants and 60 decades", "[core][atan2]") {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), decade(-30.0, 30.0);
  std::int64_t worst = 0;
  long exact = 0;
  const long samples = 2000000;
  for (long k = 0; k < samples; ++k) {
    // Mostly O(1) chords (the kernel's case), every third y and fifth x scaled by 1e+-30.
    const double y = unit(rng) * (k % 3 == 0 ? std::pow(10.0, decade(rng)) : 1.0);
    const double x = unit(rng) * (k % 5 == 0 ? std::pow(10.0, decade(rng)) : 1.0);
    const std::int64_t d = ulp_distance(slidebeam::fast_atan2(y, x), std::atan2(y, x));
    if (d == 0) ++exact;
    if (d > worst) {
      worst = d;
      INFO("y = " << y << ", x = " << x);
      CHECK(d <= 2);
    }
  }
  CHECK(worst <= 2);
  CHECK(exact > samples / 2);  // most results are libm's to the bit (seen: 80 %)
}

TEST_CASE("fast_atan2 near the octant boundaries and at tan(pi/8)", "[core][atan2]") {
  const double t8 = 0.41421356237309504880;
  for (double r : {t8, std::nextafter(t8, 0.0), std::nextafter(t8, 1.0), 1.0, std::nextafter(1.0, 0.0),
                   std::nextafter(1.0, 2.0), 1e-300, 1e-160, 1e-17, 0.5, 2.0, 1e17, 1e160})
    for (double sy : {1.0, -1.0})
      for (double sx : {1.0, -1.0}) {
        INFO("ratio " << r << " signs " << sy << " " << sx);
        CHECK(ulp_distance(slidebeam::fast_atan2(sy * r, sx * 1.0), std::atan2(sy * r, sx * 1.0)) <= 2);
        CHECK(ulp_distance(slidebeam::fast_atan2(sy * 1.0, sx * r), std::atan2(sy * 1.0, sx * r)) <= 2);
      }
}

TEST_CASE("fast_atan2 follows C's special-value rules (signed zeros, infinities, NaN)", "[core][atan2]") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double big = 1e305, huge = std::numeric_limits<double>::max(), tiny = std::numeric_limits<double>::denorm_min();
  const double cases[][2] = {{0.0, 0.0},  {-0.0, 0.0}, {0.0, -0.0}, {-0.0, -0.0}, {0.0, 1.0},   {-0.0, 1.0},
                             {0.0, -1.0}, {-0.0, -1.0}, {1.0, 0.0}, {-1.0, -0.0}, {inf, 1.0},   {1.0, inf},
                             {1.0, -inf}, {-1.0, -inf}, {inf, inf}, {-inf, -inf}, {big, big},   {huge, -huge},
                             {tiny, 1.0}, {1.0, tiny},  {tiny, tiny}, {-tiny, -tiny}};
  for (const auto& c : cases) {
    const double got = slidebeam::fast_atan2(c[0], c[1]), want = std::atan2(c[0], c[1]);
    INFO("atan2(" << c[0] << ", " << c[1] << ") = " << got << ", libm " << want);
    CHECK(ulp_distance(got, want) <= 2);
    CHECK(std::signbit(got) == std::signbit(want));
  }
  CHECK(std::isnan(slidebeam::fast_atan2(nan, 1.0)));
  CHECK(std::isnan(slidebeam::fast_atan2(1.0, nan)));
  CHECK(std::isnan(slidebeam::fast_atan2(nan, nan)));
}
