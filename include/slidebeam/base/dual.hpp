#pragma once
// Forward-mode dual numbers with a fixed number N of directions: x = v + sum_i d_i e_i
// (e_i e_j = 0). One evaluation of a function gives its value and its gradient along N
// seed directions. A lean replacement of Eigen::AutoDiffScalar<Matrix<double, N, 1>> for
// element kernels: plain fixed arrays, every operation inline, no expression templates and
// no make_coherent resizing, so a 6- or 12-direction Jacobian costs a few times a residual.
// Only what the kernels need: arithmetic (with double on either side), sqrt, atan2, sin, cos, value().
#include <Eigen/Core>
#include <cmath>

#include "slidebeam/base/fast_atan2.hpp"

// Every operation inlined even at -O2 (a call per 12-wide update costs more than the update).
#if defined(__GNUC__)
#define SLIDEBEAM_DUAL_INLINE inline __attribute__((always_inline))
// For a kernel built on Dual: inline everything it calls. GCC keeps Eigen's 8-wide gradient
// constructors (Matrix from a.d * b.v + b.d * a.v) out of line otherwise, and the calls
// dominate a sliding-beam run (docs/performance-sliding.md).
#define SLIDEBEAM_FLATTEN __attribute__((flatten))
#else
#define SLIDEBEAM_DUAL_INLINE inline
#define SLIDEBEAM_FLATTEN
#endif

namespace slidebeam {

template <int N>
struct Dual {
  using Grad = Eigen::Matrix<double, N, 1>;
  double v;
  Grad d;  ///< fixed-size Eigen vector: its packet (SIMD) code vectorizes every update

  /// Uninitialized, like double and Eigen's fixed-size types (the kernels build arrays of
  /// these and fill them; zeroing them first cost more than the arithmetic).
  Dual() {}  // NOLINT
  SLIDEBEAM_DUAL_INLINE Dual(double value) : v(value), d(Grad::Zero()) {}  // NOLINT: implicit from double (derivative 0)
  template <class Expr>
  SLIDEBEAM_DUAL_INLINE Dual(double value, const Expr& grad) : v(value), d(grad) {}
  /// The independent variable number `dir` (derivative 1 along it).
  static Dual variable(double value, int dir) {
    Dual r(value);
    r.d[dir] = 1.0;
    return r;
  }

  double value() const noexcept { return v; }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator+=(double o) {
    v += o;
    return *this;
  }
  Dual& operator-=(double o) {
    v -= o;
    return *this;
  }
  Dual& operator*=(double o) {
    v *= o;
    d *= o;
    return *this;
  }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }
  Dual& operator/=(double o) { return *this = *this / o; }

  friend SLIDEBEAM_DUAL_INLINE Dual operator-(const Dual& a) { return Dual(-a.v, -a.d); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator+(const Dual& a, const Dual& b) { return Dual(a.v + b.v, a.d + b.d); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator-(const Dual& a, const Dual& b) { return Dual(a.v - b.v, a.d - b.d); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator+(const Dual& a, double b) { return Dual(a.v + b, a.d); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator+(double a, const Dual& b) { return Dual(a + b.v, b.d); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator-(const Dual& a, double b) { return Dual(a.v - b, a.d); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator-(double a, const Dual& b) { return Dual(a - b.v, -b.d); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator*(const Dual& a, const Dual& b) { return Dual(a.v * b.v, a.d * b.v + b.d * a.v); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator*(const Dual& a, double b) { return Dual(a.v * b, a.d * b); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator*(double a, const Dual& b) { return Dual(a * b.v, b.d * a); }
  /// (a/b)' = (a' - (a/b) b') / b; the value exactly as for doubles.
  friend SLIDEBEAM_DUAL_INLINE Dual operator/(const Dual& a, const Dual& b) {
    const double ib = 1.0 / b.v, q = a.v * ib;
    return Dual(a.v / b.v, (a.d - b.d * q) * ib);
  }
  friend SLIDEBEAM_DUAL_INLINE Dual operator/(const Dual& a, double b) { return Dual(a.v / b, a.d * (1.0 / b)); }
  friend SLIDEBEAM_DUAL_INLINE Dual operator/(double a, const Dual& b) {
    const double ib = 1.0 / b.v;
    return Dual(a / b.v, b.d * (-a * ib * ib));
  }
  friend SLIDEBEAM_DUAL_INLINE Dual sqrt(const Dual& a) {
    const double r = std::sqrt(a.v);
    return Dual(r, a.d * (0.5 / r));
  }
  /// d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
  friend SLIDEBEAM_DUAL_INLINE Dual atan2(const Dual& y, const Dual& x) {
    const double ir = 1.0 / (x.v * x.v + y.v * y.v);
    return Dual(fast_atan2(y.v, x.v), y.d * (x.v * ir) - x.d * (y.v * ir));  // the value within 2 ulp of std::atan2
  }
  friend SLIDEBEAM_DUAL_INLINE Dual sin(const Dual& a) { return Dual(std::sin(a.v), a.d * std::cos(a.v)); }
  friend SLIDEBEAM_DUAL_INLINE Dual cos(const Dual& a) { return Dual(std::cos(a.v), a.d * (-std::sin(a.v))); }
};

}  // namespace slidebeam

namespace Eigen {
/// Lets Eigen fixed-size matrices hold dual numbers (costs for its evaluators only).
template <int N>
struct NumTraits<slidebeam::Dual<N>> : NumTraits<double> {
  using Real = slidebeam::Dual<N>;
  using NonInteger = slidebeam::Dual<N>;
  using Nested = slidebeam::Dual<N>;
  using Literal = slidebeam::Dual<N>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = N + 1, MulCost = 2 * N + 1 };
};
}  // namespace Eigen
