#pragma once
// Interpolating cubic spline of tabulated values y(x) with not-a-knot end conditions (the
// third derivative continuous at the second and the next-to-last point, as scipy's
// CubicSpline default): the value and its first two derivatives are continuous, the third
// is piecewise constant, and a cubic polynomial is reproduced exactly. Two points give the
// straight line, three the parabola through them.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

class CubicSpline {
 public:
  /// `x` strictly increasing and finite, `y` finite, the same length >= 2. `field` names
  /// the input in errors (e.g. "motion.times").
  CubicSpline(std::vector<double> x, std::vector<double> y, const std::string& field = "spline")
      : x_(std::move(x)), y_(std::move(y)) {
    const std::size_t n = x_.size();
    if (n < 2) throw InputError(field, "needs at least 2 points, got " + std::to_string(n));
    if (y_.size() != n)
      throw InputError(field, "needs as many values as abscissae, got " + std::to_string(y_.size()) + " and " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x_[i]) || !std::isfinite(y_[i]))
        throw InputError(field, "point " + std::to_string(i) + " is not finite: (" + detail::format_value(x_[i]) + ", " +
                                    detail::format_value(y_[i]) + ")");
      if (i > 0 && !(x_[i] > x_[i - 1]))
        throw InputError(field, "abscissae must increase strictly: point " + std::to_string(i) + " at " + detail::format_value(x_[i]) +
                                    " follows " + detail::format_value(x_[i - 1]));
    }
    m_.assign(n, 0.0);  // second derivatives at the points
    if (n == 3) {       // the parabola: constant second derivative, twice the second divided difference
      const double a = ((y_[2] - y_[1]) / (x_[2] - x_[1]) - (y_[1] - y_[0]) / (x_[1] - x_[0])) / (x_[2] - x_[0]);
      m_.assign(3, 2.0 * a);
    } else if (n >= 4) {
      solve_second_derivatives();
    }
  }

  std::size_t size() const { return x_.size(); }
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }

  /// Value and first three derivatives at x (the end cubics continue outside the table).
  std::array<double, 4> at(double x) const {
    const std::size_t i = interval(x);
    const double h = x_[i + 1] - x_[i], t = x - x_[i];
    const double mi = m_[i], mj = m_[i + 1];
    const double slope = (y_[i + 1] - y_[i]) / h - h * (2.0 * mi + mj) / 6.0;
    const double third = (mj - mi) / h;
    return {y_[i] + t * (slope + t * (0.5 * mi + t * third / 6.0)), slope + t * (mi + 0.5 * t * third), mi + t * third, third};
  }

 private:
  std::size_t interval(double x) const {
    const auto it = std::upper_bound(x_.begin(), x_.end(), x);
    const std::size_t k = static_cast<std::size_t>(it - x_.begin());
    return std::min(std::max<std::size_t>(k, 1), x_.size() - 1) - 1;
  }

  // Continuity of the first derivative at the interior points, h_{i-1} M_{i-1} +
  // 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}) with the slopes d_i of the chords,
  // and not-a-knot rows h_1 M_0 - (h_0 + h_1) M_1 + h_0 M_2 = 0 (and mirrored at the end).
  void solve_second_derivatives() {
    const int n = static_cast<int>(x_.size());
    std::vector<double> h(n - 1), d(n - 1);
    for (int i = 0; i + 1 < n; ++i) {
      h[i] = x_[i + 1] - x_[i];
      d[i] = (y_[i + 1] - y_[i]) / h[i];
    }
    std::vector<Eigen::Triplet<double>> a;
    a.reserve(3 * n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    a.emplace_back(0, 0, h[1]);
    a.emplace_back(0, 1, -(h[0] + h[1]));
    a.emplace_back(0, 2, h[0]);
    for (int i = 1; i + 1 < n; ++i) {
      a.emplace_back(i, i - 1, h[i - 1]);
      a.emplace_back(i, i, 2.0 * (h[i - 1] + h[i]));
      a.emplace_back(i, i + 1, h[i]);
      rhs[i] = 6.0 * (d[i] - d[i - 1]);
    }
    a.emplace_back(n - 1, n - 3, h[n - 2]);
    a.emplace_back(n - 1, n - 2, -(h[n - 3] + h[n - 2]));
    a.emplace_back(n - 1, n - 1, h[n - 3]);
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(a.begin(), a.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    const Eigen::VectorXd m = lu.solve(rhs);
    for (int i = 0; i < n; ++i) m_[i] = m[i];
  }

  std::vector<double> x_, y_, m_;
};

}  // namespace slidebeam
