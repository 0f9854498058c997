#pragma once
// Dual numbers whose value and derivative parts are themselves a scalar type T (double, or
// a Dual<M> of base/dual.hpp): NestedDual<Dual<M>, N> carries f, its gradient along M inner
// directions, its gradient along N outer directions and all M x N mixed second derivatives,
// in one evaluation. Used where a residual is itself a gradient of a Lagrangian (the
// discrete-gradient step of a sliding beam, elements/sliding_corotational_step.hpp): the
// inner directions give the gradient, the outer ones its exact Jacobian.
// Only what lagrangian_parts needs: arithmetic (with double on either side), sqrt, atan2,
// sin, cos, value() (the double value, for branch decisions such as angle wrapping).
#include <type_traits>

#include "slidebeam/base/dual.hpp"

namespace slidebeam {

template <class T, int N>
struct NestedDual {
  T v;
  T d[N];

  NestedDual() {}  // NOLINT: uninitialized, like double
  NestedDual(double x) : v(x) {  // NOLINT: implicit, derivative 0
    for (int i = 0; i < N; ++i) d[i] = T(0.0);
  }
  NestedDual(const T& x) : v(x) {  // NOLINT
    for (int i = 0; i < N; ++i) d[i] = T(0.0);
  }

  double value() const noexcept {
    if constexpr (std::is_arithmetic<T>::value)
      return v;
    else
      return v.value();
  }

  NestedDual& operator+=(const NestedDual& o) {
    v += o.v;
    for (int i = 0; i < N; ++i) d[i] += o.d[i];
    return *this;
  }
  NestedDual& operator-=(const NestedDual& o) {
    v -= o.v;
    for (int i = 0; i < N; ++i) d[i] -= o.d[i];
    return *this;
  }
  NestedDual& operator*=(const NestedDual& o) { return *this = *this * o; }
  NestedDual& operator/=(const NestedDual& o) { return *this = *this / o; }

  friend SLIDEBEAM_DUAL_INLINE NestedDual operator-(const NestedDual& a) {
    NestedDual r;
    r.v = -a.v;
    for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator+(const NestedDual& a, const NestedDual& b) {
    NestedDual r;
    r.v = a.v + b.v;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator-(const NestedDual& a, const NestedDual& b) {
    NestedDual r;
    r.v = a.v - b.v;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator+(const NestedDual& a, double b) {
    NestedDual r = a;
    r.v += b;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator+(double a, const NestedDual& b) { return b + a; }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator-(const NestedDual& a, double b) {
    NestedDual r = a;
    r.v -= b;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator-(double a, const NestedDual& b) {
    NestedDual r = -b;
    r.v += a;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator*(const NestedDual& a, const NestedDual& b) {
    NestedDual r;
    r.v = a.v * b.v;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator*(const NestedDual& a, double b) {
    NestedDual r;
    r.v = a.v * b;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator*(double a, const NestedDual& b) { return b * a; }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator/(const NestedDual& a, const NestedDual& b) {
    const T ib = 1.0 / b.v, q = a.v * ib;
    NestedDual r;
    r.v = q;
    for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - b.d[i] * q) * ib;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator/(const NestedDual& a, double b) { return a * (1.0 / b); }
  friend SLIDEBEAM_DUAL_INLINE NestedDual operator/(double a, const NestedDual& b) {
    const T ib = 1.0 / b.v, s = -a * ib * ib;
    NestedDual r;
    r.v = a * ib;
    for (int i = 0; i < N; ++i) r.d[i] = b.d[i] * s;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual sqrt(const NestedDual& a) {
    using std::sqrt;
    const T s = sqrt(a.v), f = 0.5 / s;
    NestedDual r;
    r.v = s;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * f;
    return r;
  }
  /// d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
  friend SLIDEBEAM_DUAL_INLINE NestedDual atan2(const NestedDual& y, const NestedDual& x) {
    using std::atan2;
    const T ir = 1.0 / (x.v * x.v + y.v * y.v), cx = x.v * ir, cy = y.v * ir;
    NestedDual r;
    r.v = atan2(y.v, x.v);
    for (int i = 0; i < N; ++i) r.d[i] = y.d[i] * cx - x.d[i] * cy;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual sin(const NestedDual& a) {
    using std::cos;
    using std::sin;
    const T c = cos(a.v);
    NestedDual r;
    r.v = sin(a.v);
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * c;
    return r;
  }
  friend SLIDEBEAM_DUAL_INLINE NestedDual cos(const NestedDual& a) {
    using std::cos;
    using std::sin;
    const T s = -sin(a.v);
    NestedDual r;
    r.v = cos(a.v);
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * s;
    return r;
  }
};

}  // namespace slidebeam

namespace Eigen {
/// Lets Eigen fixed-size matrices hold nested dual numbers (storage and element access).
template <class T, int N>
struct NumTraits<slidebeam::NestedDual<T, N>> : NumTraits<double> {
  using Real = slidebeam::NestedDual<T, N>;
  using NonInteger = slidebeam::NestedDual<T, N>;
  using Nested = slidebeam::NestedDual<T, N>;
  using Literal = slidebeam::NestedDual<T, N>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = N + 1, MulCost = 2 * N + 1 };
};
}  // namespace Eigen
