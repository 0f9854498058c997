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
//
// Banded path: linalg/band_ldlt.hpp and linalg/band_lu.hpp.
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

#include "slidebeam/base/error.hpp"
#include "slidebeam/linalg/band_ldlt.hpp"
#include "slidebeam/linalg/band_lu.hpp"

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
  // take the band LU even below kDenseLimit (dense modal matrices keep the dense LU): it is
  // faster from about this size on (measurements in docs/performance.md).
  static constexpr Eigen::Index kBandLuMin = 12;
  Eigen::MatrixXd dense_;
  Eigen::VectorXd colmax_;
  std::unique_ptr<Eigen::PartialPivLU<Eigen::MatrixXd>> dense_lu_;
};

}  // namespace slidebeam
