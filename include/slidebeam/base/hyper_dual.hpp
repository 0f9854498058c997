#pragma once
// Hyper-dual numbers x = v + d1 e1 + d2 e2 + d12 e1 e2 (e1^2 = e2^2 = 0): one evaluation of a
// function gives f, df/dx along two directions and the exact mixed second derivative
// (Fike & Alonso 2011). Used where a quantity is a mixed derivative of a Lagrangian, e.g.
// the drive force d/dt(dL/dV) - dL/dL of a sliding beam, without hand-derived formulas.
// Only what the kernels need: arithmetic, sqrt, atan2.
#include <cmath>

namespace slidebeam {

struct HyperDual {
  double v = 0.0, d1 = 0.0, d2 = 0.0, d12 = 0.0;

  HyperDual() = default;
  HyperDual(double value) : v(value) {}  // NOLINT: implicit from double, like a scalar
  HyperDual(double value, double e1, double e2, double e12 = 0.0) : v(value), d1(e1), d2(e2), d12(e12) {}

  double value() const noexcept { return v; }

  HyperDual& operator+=(const HyperDual& o) {
    v += o.v;
    d1 += o.d1;
    d2 += o.d2;
    d12 += o.d12;
    return *this;
  }
  HyperDual& operator-=(const HyperDual& o) {
    v -= o.v;
    d1 -= o.d1;
    d2 -= o.d2;
    d12 -= o.d12;
    return *this;
  }
  HyperDual& operator*=(const HyperDual& o) { return *this = *this * o; }
  HyperDual& operator/=(const HyperDual& o) { return *this = *this / o; }

  friend HyperDual operator-(const HyperDual& a) { return {-a.v, -a.d1, -a.d2, -a.d12}; }
  friend HyperDual operator+(HyperDual a, const HyperDual& b) { return a += b; }
  friend HyperDual operator-(HyperDual a, const HyperDual& b) { return a -= b; }
  friend HyperDual operator*(const HyperDual& a, const HyperDual& b) {
    return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + a.v * b.d2,
            a.d12 * b.v + a.d1 * b.d2 + a.d2 * b.d1 + a.v * b.d12};
  }
  /// f(a) for a scalar function with f(v), f'(v), f''(v).
  static HyperDual apply(const HyperDual& a, double f, double fp, double fpp) {
    return {f, fp * a.d1, fp * a.d2, fp * a.d12 + fpp * a.d1 * a.d2};
  }
  friend HyperDual operator/(const HyperDual& a, const HyperDual& b) {
    const double iv = 1.0 / b.v;
    return a * apply(b, iv, -iv * iv, 2.0 * iv * iv * iv);
  }
  friend HyperDual sqrt(const HyperDual& a) {
    const double s = std::sqrt(a.v);
    return apply(a, s, 0.5 / s, -0.25 / (s * a.v));
  }
  /// atan2(y, x) = theta0 + atan(u), u = (x0 y - y0 x)/(x0 x + y0 y) has zero value, and
  /// atan(u) = u + O(u^3) is exact to second order.
  friend HyperDual atan2(const HyperDual& y, const HyperDual& x) {
    const double theta0 = std::atan2(y.v, x.v);
    HyperDual u = (x.v * y - y.v * x) / (x.v * x + y.v * y);
    u.v = 0.0;
    return u + HyperDual(theta0);
  }
  friend bool operator<(const HyperDual& a, const HyperDual& b) { return a.v < b.v; }
  friend bool operator>(const HyperDual& a, const HyperDual& b) { return a.v > b.v; }
};

}  // namespace slidebeam
