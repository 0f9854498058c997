#pragma once
// atan2 for the hot kernels: within 2 ulp of libm's (tests/base/fast_atan2.test.cpp checks
// it against std::atan2 and against the exact quadrant rules), inlined and without
// libm's table lookups and slow paths. The co-rotational beam evaluates one chord angle
// per element and Newton iteration; glibc's atan2 took 12 % of a whole dynamic run.
//
// Method: the octant symmetries reduce atan2(y, x) to atan(u) with 0 <= u <= tan(pi/8),
// u = min/max or (min - max)/(min + max) = tan(atan(min/max) - pi/4), one division. There
// atan(u) = u + u z g(z), z = u^2, with g the degree-10 near-minimax (Chebyshev) fit of
// (atan(sqrt z) - sqrt z)/z^(3/2) on [0, tan^2(pi/8)]: absolute error 3.2e-17 in g, so a
// relative error below 5.5e-18 in atan(u), far below one rounding. (Coefficients computed
// with mpmath.chebyfit at 50 digits, tools/fit_atan2.py.) Zeros, infinities, NaN and
// magnitudes beyond 1e300 go to std::atan2, so every special case follows C's rules.
#include <cmath>

namespace slidebeam {

inline double fast_atan2(double y, double x) noexcept {
  const double ax = std::abs(x), ay = std::abs(y);
  const bool steep = ay > ax;  // |angle| in (pi/4, 3pi/4): atan2 = pi/2 - atan(ax/ay)
  const double mn = steep ? ax : ay, mx = steep ? ay : ax;
  if (!(mx > 0.0 && mx < 1e300)) return std::atan2(y, x);  // zeros, inf, NaN, near-overflow
  constexpr double tan_pi_8 = 0.41421356237309504880;
  const bool upper = mn > tan_pi_8 * mx;  // atan(mn/mx) in (pi/8, pi/4]
  const double u = (upper ? mn - mx : mn) / (upper ? mn + mx : mx);
  const double z = u * u;
  // Estrin's scheme: the same polynomial as Horner's rule with a dependency chain of
  // 5 multiply-adds instead of 10 (the kernel waits on this angle).
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double p0 = -0.3333333333333333 + 0.1999999999999552 * z;
  const double p1 = -0.14285714284666542 + 0.11111111015256361 * z;
  const double p2 = -0.09090904578123903 + 0.07692183190826087 * z;
  const double p3 = -0.06664511447381948 + 0.0585814891280221 * z;
  const double p4 = -0.0508544973794026 + 0.03923165829558719 * z;
  const double p5 = -0.01917688711906226;
  const double g = (p0 + p1 * z2) + (p2 + p3 * z2) * z4 + (p4 + p5 * z2) * z8;
  constexpr double pi = 3.14159265358979323846, pi_2 = 1.57079632679489661923, pi_4 = 0.78539816339744830962;
  double r = u + (u * z) * g;  // atan(u)
  if (upper) r += pi_4;
  if (steep) r = pi_2 - r;
  if (x < 0.0) r = pi - r;
  return std::signbit(y) ? -r : r;
}

}  // namespace slidebeam
