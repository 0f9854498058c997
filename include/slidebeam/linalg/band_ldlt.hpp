#pragma once
// Symmetric band LDL^T of the banded path of LinearSolver (linalg/linear_solver.hpp), and
// the bandwidth of a sparse pattern that selects it.
//
// Banded path (both kinds), chosen automatically when the equation numbering is banded
// (a chain of 2-node beams with 3 DOFs per node in natural order: half-bandwidth 5) and
// the band storage is at most kBandStorageFactor x the matrix's own: detail::BandLDLT
// (symmetric, no pivoting, as SimplicialLDLT) and detail::BandLU (partial pivoting within
// the band, LAPACK dgbtf2/dgbtrs). No symbolic phase, no ordering, no allocation after the
// first call, O(n b^2) work. Hand-written rather than SUNDIALS' SUNDlsMat_bandGBTRF: the
// core headers must not depend on libsundials (optional, IDA only), and the fixed-bandwidth
// kernels below are as fast (docs/performance.md). The factors differ from the sparse path
// (natural instead of AMD order) only by round-off; set_band(false) selects the sparse path.
// From n >= 4b the band LDL^T eliminates from both ends at once (run_twisted: two
// independent pivot chains instead of one; another elimination order, so again a
// round-off difference). A system may assemble straight into the band LDL^T storage
// (band_ldlt_storage, set_band_storage_input; ResidualSystem::evaluate_band).
//
// Singularity: each pivot d_i is tested against the diagonal entry a_ii of P A P^T it
// was reduced from, |d_i| > 1e-13 |a_ii| (a zero pivot, from cancellation to round-off
// of its own column, or NaN/Inf). A ratio against max |D| is meaningless for long stiff
// chains, whose healthy pivots span many orders of magnitude.
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "slidebeam/base/error.hpp"

// GCC vectorizes the band update into 16-byte reloads of values stored as 8-byte scalars
// one column earlier: every such reload misses store forwarding (docs/performance.md).
// Scalar code for that one kernel.
#if defined(__GNUC__) && !defined(__clang__)
#define SLIDEBEAM_NO_VECTORIZE __attribute__((optimize("no-tree-vectorize")))
#else
#define SLIDEBEAM_NO_VECTORIZE
#endif

namespace slidebeam {
namespace detail {

/// Lower and upper bandwidth of a sparse pattern (max i - j, max j - i over the stored entries).
inline void bandwidths(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& A, int& lower, int& upper) {
  lower = upper = 0;
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double, Eigen::ColMajor, int>::InnerIterator it(A, j); it; ++it) {
      lower = std::max(lower, static_cast<int>(it.row() - j));
      upper = std::max(upper, static_cast<int>(j - it.row()));
    }
}

/// Symmetric band LDL^T (no pivoting) of half-bandwidth b. Column-major lower band:
/// column j holds d_j (a_jj before the factorization) and L(j+1 .. j+b, j), w = b + 1
/// doubles, with b zero padding columns at the end so that every column updates exactly
/// b columns (no tail branches). Right-looking: column j is scaled by 1/d_j and its rank-1
/// update of the next b x b triangle is b(b+1)/2 independent multiply-adds, so the only
/// dependency chain from column to column is one update and one division (the up-looking
/// row algorithm of SimplicialLDLT chains every entry of a row; it is ~2x slower here).
/// B > 0 fixes the bandwidth at compile time.
class BandLDLT {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  void analyse(const Matrix& A, int b) {
    n_ = static_cast<int>(A.rows());
    b_ = b;
    w_ = b + 1;
    band_.assign(static_cast<std::size_t>(n_ + b_ + 1) * w_, 0.0);  // b + 1 zero padding columns
    aii_.assign(static_cast<std::size_t>(n_), 0.0);
    work_.assign(static_cast<std::size_t>(n_ + b_), 0.0);
    src_.clear();
    dst_.clear();
    for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
      const int begin = A.outerIndexPtr()[j];
      const int end = A.isCompressed() ? A.outerIndexPtr()[j + 1] : begin + A.innerNonZeroPtr()[j];
      for (int p = begin; p < end; ++p) {
        const int i = A.innerIndexPtr()[p];
        if (i < j) continue;  // lower triangle, as SimplicialLDLT<Lower>
        src_.push_back(p);
        dst_.push_back(static_cast<int>(j) * w_ + (i - static_cast<int>(j)));
      }
    }
    // Envelope: row i can fill in from its first stored column on; fill_ = envelope
    // positions that are not in the pattern (none for a chain of 2-node elements).
    std::vector<int> first(static_cast<std::size_t>(n_), 0);
    for (int i = 0; i < n_; ++i) first[static_cast<std::size_t>(i)] = i;
    std::vector<char> stored(band_.size(), 0);
    for (int d : dst_) {
      stored[static_cast<std::size_t>(d)] = 1;
      const int j = d / w_, i = j + d % w_;
      first[static_cast<std::size_t>(i)] = std::min(first[static_cast<std::size_t>(i)], j);
    }
    fill_.clear();
    twisted_ = (b_ == 5 || b_ == 3 || b_ == 2) && n_ >= 4 * b_;
    if (twisted_) {
      // The twisted order fills from both ends: reset every band position of the matrix
      // that is not in the pattern (none for a chain of 2-node elements).
      for (int j = 0; j < n_; ++j)
        for (int p = 1; p <= b_ && j + p < n_; ++p)
          if (!stored[static_cast<std::size_t>(j * w_ + p)]) fill_.push_back(j * w_ + p);
    } else {
      for (int i = 0; i < n_; ++i)
        for (int j = first[static_cast<std::size_t>(i)]; j < i; ++j)
          if (!stored[static_cast<std::size_t>(j * w_ + i - j)]) fill_.push_back(j * w_ + i - j);
    }
    inv_d_.assign(static_cast<std::size_t>(n_), 0.0);
    // Every band position outside the pattern (fill, the rows past n, the padding): what a
    // factorization of band-assembled values resets after a failure (factorize_storage).
    nonpattern_.clear();
    for (std::size_t k = 0; k < band_.size(); ++k)
      if (!stored[k]) nonpattern_.push_back(static_cast<int>(k));
    // The copy A -> band as contiguous runs (a CSC column's lower part is contiguous in
    // both; full-length columns continue into the next): a chain of 2-node beams copies in
    // a few long block moves instead of one indexed load and store per entry.
    runs_.clear();
    for (std::size_t k = 0; k < src_.size(); ++k) {
      if (!runs_.empty()) {
        Run& r = runs_.back();
        if (src_[k] == r.src + r.len && dst_[k] == r.dst + r.len) {
          ++r.len;
          continue;
        }
      }
      runs_.push_back({src_[k], dst_[k], 1});
    }
    dirty_ = true;
  }
  bool factorize(const Matrix& A) {
    // Only the fill positions are reset (inside the envelope for the one-ended kernel:
    // outside it a successful factorization leaves exact zeros, 0 * finite L; every
    // non-pattern position of the matrix for the twisted one). After a failure (possibly
    // non-finite values anywhere) the whole band is cleared.
    if (dirty_)
      std::fill(band_.begin(), band_.end(), 0.0);
    else
      for (int p : fill_) band_[static_cast<std::size_t>(p)] = 0.0;
    const double* a = A.valuePtr();
    double* band = band_.data();
    switch (b_) {
      case 5: copy_runs<6>(a, band); break;
      case 3: copy_runs<4>(a, band); break;
      case 2: copy_runs<3>(a, band); break;
      default: copy_runs<0>(a, band); break;
    }
    return run_kernel();
  }
  /// The band storage itself, for a system that assembles straight into it
  /// (ResidualSystem::evaluate_band): lower band, column-major, half_bandwidth() + 1
  /// values per column. factorize_storage() factorizes what was assembled there.
  double* storage() noexcept { return band_.data(); }
  int half_bandwidth() const noexcept { return b_; }
  /// Factorizes the values assembled into storage() (every pattern position assigned).
  bool factorize_storage() {
    // The fill positions as in factorize; after a failure every non-pattern position
    // (possibly non-finite now), but never the assembled values.
    for (int p : dirty_ ? nonpattern_ : fill_) band_[static_cast<std::size_t>(p)] = 0.0;
    return run_kernel();
  }
  /// x = A^-1 b (x resized to n).
  template <class Rhs>
  void solve(const Rhs& rhs, Eigen::VectorXd& x) const {
    for (int i = 0; i < n_; ++i) work_[static_cast<std::size_t>(i)] = rhs[i];
    if (twisted_) {
      switch (b_) {
        case 5: solve_twisted<5>(); break;
        case 3: solve_twisted<3>(); break;
        default: solve_twisted<2>(); break;
      }
    } else switch (b_) {
      case 5: solve_run<5>(); break;
      case 3: solve_run<3>(); break;
      case 2: solve_run<2>(); break;
      default: solve_run<0>(); break;
    }
    x.resize(n_);
    for (int i = 0; i < n_; ++i) x[i] = work_[static_cast<std::size_t>(i)];
  }
  int size() const noexcept { return n_; }

 private:
  bool run_kernel() {
    bool ok;
    if (twisted_) {
      switch (b_) {
        case 5: ok = run_twisted<5>(); break;
        case 3: ok = run_twisted<3>(); break;
        default: ok = run_twisted<2>(); break;
      }
    } else {
      switch (b_) {
        case 5: ok = run<5>(); break;
        case 3: ok = run<3>(); break;
        case 2: ok = run<2>(); break;
        default: ok = run<0>(); break;
      }
    }
    dirty_ = !ok;
    return ok;
  }
  /// The A -> band copy. A chain's runs are one band column each (W = b + 1 values): a
  /// copy of constant size is a few register moves, where a memmove call per 48-byte
  /// column cost 4 % of a whole dynamic run.
  template <int W>
  void copy_runs(const double* a, double* band) const noexcept {
    for (const Run& r : runs_) {
      if (W > 0 && r.len == W)
        std::memcpy(band + r.dst, a + r.src, sizeof(double) * static_cast<std::size_t>(W));
      else
        std::copy_n(a + r.src, r.len, band + r.dst);
    }
  }
  template <int B>
  SLIDEBEAM_NO_VECTORIZE bool run() {
    const int n = n_;
    double* band = band_.data();
    for (int i = 0; i < n; ++i) aii_[static_cast<std::size_t>(i)] = band[i * (b_ + 1)];
    if constexpr (B > 0) {
      constexpr int w = B + 1;
      double d = n > 0 ? band[0] : 0.0;  // the pivot, carried in a register
      for (int j = 0; j < n; ++j) {
        double* cj = band + j * w;
        if (!(std::isfinite(d) && std::abs(d) > 1e-13 * std::abs(aii_[static_cast<std::size_t>(j)]) && d != 0.0)) return false;
        const double inv = 1.0 / d;
        double t[B + 1];
        for (int p = 1; p <= B; ++p) {
          t[p] = cj[p];
          cj[p] = t[p] * inv;  // L(j + p, j)
        }
        // The next pivot a(j+1, j+1) - t_1^2 / d_j: t_1^2 and a(j+1, j+1) (final but for this
        // column's update) are ready before 1/d_j, so the column-to-column dependency chain is
        // one division and one multiply-add (no multiply, no store-to-load round trip).
        const double d_next = cj[w] - (t[1] * t[1]) * inv;
        for (int q = 1; q <= B; ++q) {  // a(j+p, j+q) -= t_p L(j+q, j), p >= q
          double* ck = cj + q * w;
          const double l = cj[q];
          for (int p = q; p <= B; ++p) ck[p - q] -= t[p] * l;
        }
        cj[w] = d_next;  // D(j + 1) when column j + 1 comes
        d = d_next;
      }
      return true;
    } else {
      const int b = b_, w = b + 1;
      for (int j = 0; j < n; ++j) {
        double* cj = band + j * w;
        const double d = cj[0];
        if (!(std::isfinite(d) && std::abs(d) > 1e-13 * std::abs(aii_[static_cast<std::size_t>(j)]) && d != 0.0)) return false;
        eliminate_column(cj, w, 1.0 / d, b);
      }
      return true;
    }
  }
  /// One right-looking elimination step on the lower band column cj (pivot cj[0], 1/pivot
  /// inv), rows j + 1 .. j + last: a(j+p, j+q) -= a(j+p, j) L(j+q, j) for q <= p <= last,
  /// then the column scaled to L(j + p, j).
  SLIDEBEAM_NO_VECTORIZE static void eliminate_column(double* cj, int w, double inv, int last) {
    for (int q = 1; q <= last; ++q) {
      double* ck = cj + q * w;
      const double l = cj[q] * inv;
      for (int p = q; p <= last; ++p) ck[p - q] -= cj[p] * l;
    }
    for (int p = 1; p <= last; ++p) cj[p] *= inv;
  }
  template <int B>
  void solve_run() const {
    const int n = n_;
    const double* band = band_.data();
    double* x = work_.data();
    if constexpr (B > 0) {
      constexpr int w = B + 1;
      for (int i = n; i < n + B; ++i) x[i] = 0.0;
      double y[B];  // window x[j .. j+B-1] of the forward sweep
      for (int p = 0; p < B; ++p) y[p] = x[p];
      for (int j = 0; j < n; ++j) {  // L y = b, then y / d
        const double* cj = band + j * w;
        const double xj = y[0];
        x[j] = xj / cj[0];
        for (int p = 1; p < B; ++p) y[p - 1] = y[p] - cj[p] * xj;
        y[B - 1] = x[j + B] - cj[B] * xj;
      }
      double z[B];  // window x[j+1 .. j+B] of the backward sweep
      for (int p = 0; p < B; ++p) z[p] = 0.0;
      for (int j = n - 1; j >= 0; --j) {  // L^T x = z
        const double* cj = band + j * w;
        // The terms of older x first: only the last one waits for x[j + 1] (one
        // multiply-add per equation on the dependency chain instead of B).
        double s = x[j];
        for (int p = B; p >= 2; --p) s -= cj[p] * z[p - 1];
        s -= cj[1] * z[0];
        x[j] = s;
        for (int p = B - 1; p > 0; --p) z[p] = z[p - 1];
        z[0] = s;
      }
    } else {
      const int b = b_, w = b + 1;
      for (int i = n; i < n + b; ++i) x[i] = 0.0;
      for (int j = 0; j < n; ++j) {  // L y = b (column sweep; the padding absorbs the tail)
        const double* cj = band + j * w;
        const double xj = x[j];
        for (int p = 1; p <= b; ++p) x[j + p] -= cj[p] * xj;
      }
      for (int j = 0; j < n; ++j) x[j] /= band[j * w];  // D z = y
      for (int j = n - 1; j >= 0; --j) {  // L^T x = z
        const double* cj = band + j * w;
        double s = x[j];
        for (int p = 1; p <= b; ++p) s -= cj[p] * x[j + p];  // x[n..] = 0
        x[j] = s;
      }
    }
  }
  // Twisted factorization (n >= 4b): the pivots of a band LDL^T form one chain of
  // divisions, each waiting for the last (latency bound: ~19 cycles per equation while
  // the rest of the work is a few multiply-adds). Eliminating from both ends at once
  // gives two independent chains the processor runs side by side. Elimination order:
  // top 0 .. m-1 (columns, as run<B>), bottom n-1 .. m+b (rows, mirrored), then the b x b
  // middle block m .. m+b-1. That is A(pi, pi) = L D L^T for this permutation pi, and its
  // fill stays inside the band: the top steps change only entries with both indices
  // < m+b, the bottom steps only entries with both indices >= m, so neither reads what the
  // other writes except the middle block, which both only subtract from. Storage: L(j+p, j)
  // of a top column and the middle at band[j w + p] as in run<B>; U(i-p, i) = a(i, i-p)/d_i
  // of a bottom row i in the same slot a(i, i-p) had, band[(i-p) w + p].
  template <int B>
  SLIDEBEAM_NO_VECTORIZE bool run_twisted() {
    constexpr int w = B + 1;
    const int n = n_, m = (n - B) / 2, nb = n - B - m;  // nb = m or m + 1 bottom rows
    double* band = band_.data();
    const double* aii = aii_.data();
    double* inv_d = inv_d_.data();
    for (int i = 0; i < n; ++i) aii_[static_cast<std::size_t>(i)] = band[i * w];
    auto pivot_ok = [](double d, double a) { return std::isfinite(d) && std::abs(d) > 1e-13 * std::abs(a) && d != 0.0; };
    auto top = [&](int j, double d) {  // column j with pivot d; returns the next pivot
      double* cj = band + j * w;
      const double inv = 1.0 / d;
      inv_d[j] = inv;
      double t[B + 1];
      for (int p = 1; p <= B; ++p) {
        t[p] = cj[p];
        cj[p] = t[p] * inv;
      }
      const double d_next = cj[w] - (t[1] * t[1]) * inv;
      for (int q = 1; q <= B; ++q) {
        double* ck = cj + q * w;
        const double l = cj[q];
        for (int p = q; p <= B; ++p) ck[p - q] -= t[p] * l;
      }
      cj[w] = d_next;
      return d_next;
    };
    auto bottom = [&](int i, double d) {  // row i with pivot d; returns the pivot of row i - 1
      const double inv = 1.0 / d;
      inv_d[i] = inv;
      double t[B + 1], u[B + 1];
      for (int p = 1; p <= B; ++p) {
        double& a = band[(i - p) * w + p];  // a(i, i - p)
        t[p] = a;
        u[p] = t[p] * inv;
        a = u[p];
      }
      const double d_next = band[(i - 1) * w] - (t[1] * t[1]) * inv;
      for (int p = 1; p <= B; ++p) {  // a(i-q, i-p) -= t_p U(i-q, i), q <= p
        double* cs = band + (i - p) * w;
        for (int q = 1; q <= p; ++q) cs[p - q] -= t[p] * u[q];
      }
      band[(i - 1) * w] = d_next;
      return d_next;
    };
    double dt = band[0], db = band[(n - 1) * w];
    for (int k = 0; k < m; ++k) {
      const int j = k, i = n - 1 - k;
      if (!pivot_ok(dt, aii[j]) || !pivot_ok(db, aii[i])) return false;
      dt = top(j, dt);
      db = bottom(i, db);
    }
    if (nb > m) {
      const int i = n - 1 - m;
      if (!pivot_ok(db, aii[i])) return false;
      bottom(i, db);
    }
    // The middle block: top-down, rows limited to the block (rows >= m + b hold U).
    const int end = m + B;
    for (int j = m; j < end; ++j) {
      double* cj = band + j * w;
      const double d = cj[0];
      if (!pivot_ok(d, aii[j])) return false;
      const double inv = 1.0 / d;
      inv_d[j] = inv;
      eliminate_column(cj, w, inv, end - 1 - j);
    }
    return true;
  }
  /// x = A^-1 b in work_ for the twisted factors: L y = b in elimination order, y / d, and
  /// the transposed sweeps in reverse order. The top and bottom sweeps run interleaved
  /// (two independent chains), each with its moving window of B unknowns in registers as
  /// solve_run: the chain from one unknown to the next is then one multiply-add, never a
  /// store and reload. Forward, the middle unknowns receive updates from both sides: the
  /// top window brings b and its own updates, the bottom window starts them at zero and
  /// brings its updates only, and the two are added at the end.
  template <int B>
  void solve_twisted() const {
    constexpr int w = B + 1;
    const int n = n_, m = (n - B) / 2, nb = n - B - m, end = m + B;
    const double* band = band_.data();
    const double* inv_d = inv_d_.data();
    double* x = work_.data();
    auto U = [&](int i, int p) { return band[(i - p) * w + p]; };  // U(i - p, i)
    double yt[B], yb[B];  // yt[k] = x[j + k] (top), yb[k] = x[i - k] (bottom)
    for (int k = 0; k < B; ++k) {
      yt[k] = x[k];
      yb[k] = x[n - 1 - k];
    }
    auto bottom_step = [&](int i) {
      const double xi = yb[0];
      x[i] = xi;
      for (int k = 0; k + 1 < B; ++k) yb[k] = yb[k + 1] - U(i, k + 1) * xi;
      yb[B - 1] = (i - B >= end ? x[i - B] : 0.0) - U(i, B) * xi;
    };
    for (int k = 0; k < m; ++k) {
      const int j = k;
      const double* cj = band + j * w;
      const double xj = yt[0];
      x[j] = xj;
      for (int p = 0; p + 1 < B; ++p) yt[p] = yt[p + 1] - cj[p + 1] * xj;
      yt[B - 1] = x[j + B] - cj[B] * xj;
      bottom_step(n - 1 - k);
    }
    if (nb > m) bottom_step(end);
    for (int k = 0; k < B; ++k) x[m + k] = yt[k] + yb[B - 1 - k];  // the middle: both sides' updates
    for (int j = m; j < end; ++j) {
      const double* cj = band + j * w;
      for (int p = 1; j + p < end; ++p) x[j + p] -= cj[p] * x[j];
    }
    for (int k = 0; k < n; ++k) x[k] *= inv_d[k];
    for (int j = end - 1; j >= m; --j) {
      const double* cj = band + j * w;
      double s = x[j];
      for (int p = 1; j + p < end; ++p) s -= cj[p] * x[j + p];
      x[j] = s;
    }
    double zt[B], zb[B];  // zt[p] = x[j + 1 + p] (top), zb[p] = x[i - 1 - p] (bottom), final
    for (int p = 0; p < B; ++p) {
      zt[p] = x[m + p];
      zb[p] = x[end - 1 - p];
    }
    auto bottom_back = [&](int i) {
      double s = x[i];
      for (int p = B; p >= 1; --p) s -= U(i, p) * zb[p - 1];
      x[i] = s;
      for (int p = B - 1; p > 0; --p) zb[p] = zb[p - 1];
      zb[0] = s;
    };
    if (nb > m) bottom_back(end);  // the last bottom row eliminated: back-substituted first
    for (int k = m - 1; k >= 0; --k) {  // top columns m - 1 .. 0 with bottom rows n - 1 - k
      const int j = k;
      const double* cj = band + j * w;
      double s = x[j];
      for (int p = B; p >= 1; --p) s -= cj[p] * zt[p - 1];
      x[j] = s;
      for (int p = B - 1; p > 0; --p) zt[p] = zt[p - 1];
      zt[0] = s;
      bottom_back(n - 1 - k);
    }
  }
  int n_ = 0, b_ = 0, w_ = 1;
  bool twisted_ = false;
  std::vector<double> band_, aii_, inv_d_;
  mutable std::vector<double> work_;
  struct Run {
    int src, dst, len;
  };
  std::vector<int> src_, dst_, fill_, nonpattern_;
  std::vector<Run> runs_;
  bool dirty_ = true;
};

}  // namespace detail
}  // namespace slidebeam
