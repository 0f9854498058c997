#pragma once
// General band LU with partial pivoting: the banded path of LinearSolver for unsymmetric
// tangents (sliding beams, updated Lagrangian, gyroscopic terms); linalg/band_ldlt.hpp has
// the symmetric one and the rules both follow.
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <vector>

#include "slidebeam/base/error.hpp"

namespace slidebeam {
namespace detail {

/// General band LU with partial pivoting (LAPACK dgbtf2 / dgbtrs, unblocked): lower and
/// upper bandwidths kl, ku; column-major band storage of leading dimension 2 kl + ku + 1,
/// entry (i, j) at row kv + i - j of column j (kv = kl + ku: room for the fill of the
/// row interchanges). Pivot test as the dense path: |u_jj| > 1e-13 max_i |a_ij|.
class BandLU {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  void analyse(const Matrix& A, int kl, int ku) {
    n_ = static_cast<int>(A.rows());
    kl_ = kl;
    ku_ = ku;
    kv_ = kl + ku;
    ld_ = 2 * kl + ku + 1;
    ab_.assign(static_cast<std::size_t>(n_) * ld_, 0.0);
    colmax_.assign(static_cast<std::size_t>(n_), 0.0);
    ipiv_.assign(static_cast<std::size_t>(n_), 0);
    src_.clear();
    dst_.clear();
    col_.clear();
    for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
      const int begin = A.outerIndexPtr()[j];
      const int end = A.isCompressed() ? A.outerIndexPtr()[j + 1] : begin + A.innerNonZeroPtr()[j];
      for (int p = begin; p < end; ++p) {
        const int i = A.innerIndexPtr()[p];
        src_.push_back(p);
        dst_.push_back(static_cast<int>(j) * ld_ + kv_ + i - static_cast<int>(j));
        col_.push_back(static_cast<int>(j));
      }
    }
  }
  bool factorize(const Matrix& A) {
    std::fill(ab_.begin(), ab_.end(), 0.0);
    std::fill(colmax_.begin(), colmax_.end(), 0.0);
    const double* a = A.valuePtr();
    for (std::size_t k = 0; k < src_.size(); ++k) {
      const double v = a[src_[k]];
      ab_[static_cast<std::size_t>(dst_[k])] = v;
      double& cm = colmax_[static_cast<std::size_t>(col_[k])];
      cm = std::max(cm, std::abs(v));
    }
    const int n = n_, kl = kl_, kv = kv_, ld = ld_;
    double* ab = ab_.data();
    auto at = [&](int i, int j) -> double& { return ab[j * ld + kv + i - j]; };
    int ju = 0;  // last column touched by the interchanges so far
    for (int j = 0; j < n; ++j) {
      const int km = std::min(kl, n - 1 - j);
      int jp = 0;
      double best = std::abs(at(j, j));
      for (int p = 1; p <= km; ++p)
        if (std::abs(at(j + p, j)) > best) {
          best = std::abs(at(j + p, j));
          jp = p;
        }
      ipiv_[static_cast<std::size_t>(j)] = j + jp;
      if (!(best > 1e-13 * colmax_[static_cast<std::size_t>(j)]) || !std::isfinite(best)) return false;
      ju = std::max(ju, std::min(j + ku_ + jp, n - 1));
      if (jp != 0)
        for (int c = j; c <= ju; ++c) std::swap(at(j, c), at(j + jp, c));
      const double inv = 1.0 / at(j, j);
      for (int p = 1; p <= km; ++p) at(j + p, j) *= inv;
      for (int c = j + 1; c <= ju; ++c) {
        const double t = at(j, c);
        if (t != 0.0)
          for (int p = 1; p <= km; ++p) at(j + p, c) -= at(j + p, j) * t;
      }
    }
    return true;
  }
  void solve_in_place(double* x) const {
    const int n = n_, kl = kl_, kv = kv_, ld = ld_;
    const double* ab = ab_.data();
    auto at = [&](int i, int j) { return ab[j * ld + kv + i - j]; };
    for (int j = 0; j < n - 1; ++j) {  // L y = P x
      const int l = ipiv_[static_cast<std::size_t>(j)];
      if (l != j) std::swap(x[l], x[j]);
      const int km = std::min(kl, n - 1 - j);
      for (int p = 1; p <= km; ++p) x[j + p] -= at(j + p, j) * x[j];
    }
    for (int j = n - 1; j >= 0; --j) {  // U x = y, U of bandwidth kl + ku
      x[j] /= at(j, j);
      const double xj = x[j];
      for (int i = std::max(0, j - kv); i < j; ++i) x[i] -= at(i, j) * xj;
    }
  }
  int size() const noexcept { return n_; }

 private:
  int n_ = 0, kl_ = 0, ku_ = 0, kv_ = 0, ld_ = 1;
  std::vector<double> ab_, colmax_;
  std::vector<int> ipiv_, src_, dst_, col_;
};

}  // namespace detail
}  // namespace slidebeam
