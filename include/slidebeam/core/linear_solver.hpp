#pragma once
// Sparse linear solver wrapper: symbolic analysis once per pattern, numeric
// factorization per Newton iteration. LDL^T for symmetric tangents (conservative
// static problems), LU otherwise (sliding beams, updated Lagrangian, gyroscopic terms).
//
// Symmetric path, allocation free after the first factorization: the AMD fill-reducing
// permutation P is computed once, together with the pattern of P A P^T (upper triangle,
// exactly the matrix Eigen's SimplicialLDLT<Lower, AMD> builds internally) and a map from
// each of its entries to the entry of A it comes from. Every factorization copies the
// values through that map and runs Eigen's numeric LDL^T on the pre-permuted matrix in
// place (no per-call permuted copy). The factors are bitwise those of
// SimplicialLDLT<Lower, AMD>. Remaining allocation: Eigen's factorize_preordered takes
// three work vectors of n entries on the stack up to EIGEN_STACK_ALLOCATION_LIMIT
// (128 KiB: n <= 16384 equations), on the heap beyond.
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
#include <Eigen/SparseCholesky>
#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <memory>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "slidebeam/core/error.hpp"

// GCC vectorizes the band update into 16-byte reloads of values stored as 8-byte scalars
// one column earlier: every such reload misses store forwarding (measured 47 vs 37 ns per
// element and factorization at n = 1000). Scalar code for that one kernel.
#if defined(__GNUC__) && !defined(__clang__)
#define SLIDEBEAM_NO_VECTORIZE __attribute__((optimize("no-tree-vectorize")))
#else
#define SLIDEBEAM_NO_VECTORIZE
#endif

namespace slidebeam {

enum class LinearSolverKind { SymmetricLDLT, GeneralLU };

namespace detail {
/// SimplicialLDLT on a matrix that is already permuted and stored as its upper triangle:
/// exposes Eigen's in-place symbolic and numeric steps (no ordering, no copy).
class PreorderedLDLT
    : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double, Eigen::ColMajor, int>, Eigen::Upper,
                                   Eigen::NaturalOrdering<int>> {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  void analyze_preordered(const Matrix& ap) { this->analyzePattern_preordered(ap, true); }
  void factorize_in_place(const Matrix& ap) { this->template factorize_preordered<true>(ap); }
  /// D by reference (SimplicialLDLT::vectorD() returns a copy: an allocation).
  const Eigen::VectorXd& diagonal() const noexcept { return this->m_diag; }
};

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

class LinearSolver {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  explicit LinearSolver(LinearSolverKind kind = LinearSolverKind::SymmetricLDLT) : kind_(kind) {}

  LinearSolverKind kind() const noexcept { return kind_; }

  /// Numeric factorization; the symbolic analysis is done on the first call only
  /// (the pattern never changes; a changed size or nonzero count redoes it). Returns
  /// false when the matrix is singular.
  /// Chooses the path for A's pattern now (factorize does it on its first call).
  void analyse_pattern(const Matrix& A) {
    if (!analysed_ || A.rows() != n_ || A.nonZeros() != nnz_) choose_path(A);
    analysed_ = true;
  }
  /// Half-bandwidth of the band LDL^T path once chosen, -1 on any other path.
  int band_ldlt_half_bandwidth() const noexcept { return path_ == Path::BandLDLT ? band_ldlt_.half_bandwidth() : -1; }
  /// Band LDL^T path: the storage a system assembles into (ResidualSystem::evaluate_band).
  /// With set_band_storage_input(true), factorize(A) then factorizes that storage and reads
  /// only A's pattern; the caller assembles into it before every factorization.
  double* band_ldlt_storage() noexcept { return path_ == Path::BandLDLT ? band_ldlt_.storage() : nullptr; }
  void set_band_storage_input(bool on) noexcept { band_storage_input_ = on && path_ == Path::BandLDLT; }
  bool band_storage_input() const noexcept { return band_storage_input_; }

  bool factorize(const Matrix& A) {
    if (!analysed_ || A.rows() != n_ || A.nonZeros() != nnz_) {
      choose_path(A);
      band_storage_input_ = false;  // a new pattern: the assembled storage is not A's
    }
    if (path_ == Path::BandLDLT) {
      ok_ = band_storage_input_ ? band_ldlt_.factorize_storage() : band_ldlt_.factorize(A);
    } else if (path_ == Path::BandLU) {
      ok_ = band_lu_.factorize(A);
    } else if (kind_ == LinearSolverKind::SymmetricLDLT) {
      if (!symmetric_analysed_) analyse_symmetric(A);
      const double* a = A.valuePtr();
      double* ap = ap_.valuePtr();
      for (std::size_t k = 0; k < map_.size(); ++k) ap[k] = a[map_[k]];
      ldlt_.factorize_in_place(ap_);
      ok_ = ldlt_.info() == Eigen::Success;
      if (ok_) {
        const Eigen::VectorXd& d = ldlt_.diagonal();
        for (Eigen::Index i = 0; i < d.size() && ok_; ++i) {
          const double aii = diag_[i] >= 0 ? std::abs(ap[diag_[i]]) : 0.0;
          ok_ = std::isfinite(d[i]) && std::abs(d[i]) > 1e-13 * aii && d[i] != 0.0;
        }
      }
    } else if (A.rows() <= kDenseLimit) {
      // Small unsymmetric systems (sliding beams of a few elements, modal models): a dense
      // partial-pivoting LU in preallocated storage beats the supernodal sparse LU's
      // overhead by far and allocates nothing after the first call.
      const Eigen::Index n = A.rows();
      if (dense_.rows() != n) {
        dense_.resize(n, n);
        colmax_.resize(n);
        dense_lu_ = std::make_unique<Eigen::PartialPivLU<Eigen::MatrixXd>>(n);
      }
      dense_.setZero();
      for (Eigen::Index j = 0; j < A.outerSize(); ++j)
        for (Matrix::InnerIterator it(A, j); it; ++it) dense_(it.row(), j) = it.value();
      for (Eigen::Index j = 0; j < n; ++j) colmax_[j] = dense_.col(j).cwiseAbs().maxCoeff();
      dense_lu_->compute(dense_);  // same size every time: no reallocation
      ok_ = true;
      const Eigen::MatrixXd& lu = dense_lu_->matrixLU();
      for (Eigen::Index i = 0; i < n && ok_; ++i) {
        const double u = lu(i, i);
        ok_ = std::isfinite(u) && std::abs(u) > 1e-13 * colmax_[i] && u != 0.0;  // per-pivot test, as LDL^T
      }
      n_ = n;
    } else {
      if (!lu_analysed_) {
        lu_.analyzePattern(A);
        lu_analysed_ = true;
      }
      lu_.factorize(A);
      ok_ = lu_.info() == Eigen::Success;
    }
    analysed_ = true;
    return ok_;
  }

  bool ok() const noexcept { return ok_; }

  template <class Rhs, class Sol>
  void solve(const Rhs& b, Sol& x) const {
    if (path_ == Path::BandLDLT || path_ == Path::BandLU) {
      if (path_ == Path::BandLDLT) {
        band_ldlt_.solve(b, x);
      } else {
        x = b;
        band_lu_.solve_in_place(x.data());
      }
    } else if (kind_ == LinearSolverKind::SymmetricLDLT) {
      // x = P^T L^-T D^-1 L^-1 P b, through member work vectors (no temporaries).
      bp_ = b;
      for (Eigen::Index i = 0; i < n_; ++i) xp_[perm_[i]] = bp_[i];  // xp = P b
      ldlt_.matrixL().solveInPlace(xp_);
      xp_ = ldlt_.diagonal().asDiagonal().inverse() * xp_;  // as Eigen: times 1/d (bitwise the same)
      ldlt_.matrixU().solveInPlace(xp_);
      x.resize(n_);
      for (Eigen::Index i = 0; i < n_; ++i) x[i] = xp_[perm_[i]];  // x = P^T xp
    } else if (dense_lu_ && n_ == dense_.rows() && n_ <= kDenseLimit) {
      x = dense_lu_->solve(b);  // evaluated into x: P b, then the two triangular solves in place
    } else {
      x = lu_.solve(b);
    }
  }

  /// Allow (default) or forbid the banded factorizations (false: Eigen's sparse LDL^T / LU
  /// as before, e.g. for bitwise comparison). Takes effect at the next factorize.
  void set_band(bool allow) {
    allow_band_ = allow;
    analysed_ = false;
  }
  /// Which factorization the last factorize used: "band-ldlt", "band-lu", "sparse-ldlt",
  /// "dense-lu", "sparse-lu" (empty before the first call).
  const char* method() const noexcept {
    switch (path_) {
      case Path::BandLDLT: return "band-ldlt";
      case Path::BandLU: return "band-lu";
      case Path::Sparse: return kind_ == LinearSolverKind::SymmetricLDLT ? "sparse-ldlt" : (n_ <= kDenseLimit ? "dense-lu" : "sparse-lu");
      default: return "";
    }
  }

 private:
  enum class Path { None, BandLDLT, BandLU, Sparse };
  /// Band storage at most this multiple of the matrix's nonzeros (and a bandwidth that
  /// keeps the O(n b^2) work small): otherwise the fill-reducing sparse path.
  static constexpr double kBandStorageFactor = 4.0;
  static constexpr int kMaxBand = 64;

  void choose_path(const Matrix& A) {
    n_ = A.rows();
    nnz_ = A.nonZeros();
    symmetric_analysed_ = lu_analysed_ = false;
    path_ = Path::Sparse;
    if (allow_band_ && n_ > 0) {
      int kl = 0, ku = 0;
      detail::bandwidths(A, kl, ku);
      const double nnz = static_cast<double>(std::max<Eigen::Index>(nnz_, 1));
      if (kind_ == LinearSolverKind::SymmetricLDLT) {
        const int b = std::max(kl, ku);  // symmetric pattern: kl == ku
        if (b <= kMaxBand && double(n_) * (b + 1) <= kBandStorageFactor * nnz) {
          band_ldlt_.analyse(A, b);
          path_ = Path::BandLDLT;
        }
      } else if (n_ > kBandLuMin && (n_ > kDenseLimit || 2 * (kl + ku + 1) <= n_) && kl <= kMaxBand && ku <= kMaxBand &&
                 double(n_) * (2 * kl + ku + 1) <= kBandStorageFactor * nnz) {
        band_lu_.analyse(A, kl, ku);
        path_ = Path::BandLU;
      }
    }
  }

  void analyse_symmetric(const Matrix& A) {
    symmetric_analysed_ = true;
    // The ordering exactly as SimplicialLDLT<Lower, AMD> computes it (inverse permutation
    // from AMD on the full symmetric pattern).
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Pinv, P;
    {
      Matrix C;
      C = A.selfadjointView<Eigen::Lower>();
      Eigen::AMDOrdering<int> amd;
      amd(C, Pinv);
    }
    if (Pinv.size() > 0)
      P = Pinv.inverse();
    else
      P.setIdentity(n_);
    // Pattern of P A P^T (upper) with, as values, 1 + the position of the source entry in A.
    Matrix idx = A;
    idx.makeCompressed();
    for (Eigen::Index k = 0; k < idx.nonZeros(); ++k) idx.valuePtr()[k] = double(k + 1);
    ap_.resize(n_, n_);
    ap_.selfadjointView<Eigen::Upper>() = idx.selfadjointView<Eigen::Lower>().twistedBy(P);
    ap_.makeCompressed();
    // Map to positions in A's own value array (A may be uncompressed).
    std::vector<int> compressed_to_A(static_cast<std::size_t>(idx.nonZeros()));
    {
      std::size_t c = 0;
      for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
        const int begin = A.outerIndexPtr()[j];
        const int end = A.isCompressed() ? A.outerIndexPtr()[j + 1] : begin + A.innerNonZeroPtr()[j];
        for (int p = begin; p < end; ++p) compressed_to_A[c++] = p;
      }
    }
    map_.resize(static_cast<std::size_t>(ap_.nonZeros()));
    for (Eigen::Index k = 0; k < ap_.nonZeros(); ++k)
      map_[static_cast<std::size_t>(k)] = compressed_to_A[static_cast<std::size_t>(ap_.valuePtr()[k]) - 1];
    diag_.assign(static_cast<std::size_t>(n_), -1);
    for (Eigen::Index j = 0; j < n_; ++j)
      for (int p = ap_.outerIndexPtr()[j]; p < ap_.outerIndexPtr()[j + 1]; ++p)
        if (ap_.innerIndexPtr()[p] == j) diag_[static_cast<std::size_t>(j)] = p;
    perm_.resize(n_);
    for (Eigen::Index i = 0; i < n_; ++i) perm_[i] = P.indices()[i];
    bp_.resize(n_);
    xp_.resize(n_);
    ldlt_.analyze_preordered(ap_);
  }

  LinearSolverKind kind_;
  bool analysed_ = false;
  bool allow_band_ = true;
  bool band_storage_input_ = false;  ///< factorize() reads the band storage, not A (set_band_storage_input)
  bool symmetric_analysed_ = false, lu_analysed_ = false;
  Path path_ = Path::None;
  detail::BandLDLT band_ldlt_;
  detail::BandLU band_lu_;
  bool ok_ = false;
  // Symmetric path.
  Eigen::Index n_ = 0, nnz_ = -1;
  Matrix ap_;                  ///< P A P^T, upper triangle
  std::vector<int> map_;       ///< ap_ value k = A value map_[k]
  std::vector<int> diag_;      ///< position of ap_(j, j) in ap_'s values (-1: structural zero)
  Eigen::VectorXi perm_;       ///< (P b)[perm_[i]] = b[i]
  mutable Eigen::VectorXd bp_, xp_;
  detail::PreorderedLDLT ldlt_;
  Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> lu_;
  // Dense path of the unsymmetric solver (n <= kDenseLimit).
  static constexpr Eigen::Index kDenseLimit = 60;
  // Narrow-banded unsymmetric systems (bandwidth at most half the size) above this size
  // take the band LU even below kDenseLimit (dense modal matrices keep the dense LU):
  // sliding beam, 16 elements (48 equations): 104 -> 73 us per step; the fixed beam with
  // the co-rotational mass 84 -> 47 us (helper measurement, session 4, same iterations).
  static constexpr Eigen::Index kBandLuMin = 12;
  Eigen::MatrixXd dense_;
  Eigen::VectorXd colmax_;
  std::unique_ptr<Eigen::PartialPivLU<Eigen::MatrixXd>> dense_lu_;
};

}  // namespace slidebeam
