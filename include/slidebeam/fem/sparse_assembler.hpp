#pragma once
// The cached-pattern sparse tangent assembler (docs/architecture.md "The assembler"). Built once per mesh: from
// the element equation lists it computes one CSC pattern shared by K, C, M (and any
// combination a K + b C + c M) and, per element, the position of each of its entries
// in the value array. Assembly then writes values in place: no triplets, no sorting,
// no allocation. On request (build_band) also the positions in the lower band storage of
// LinearSolver's band LDL^T, so that a symmetric banded Jacobian is assembled where it is
// factorized (no upper triangle, no copy).
#include <Eigen/SparseCore>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "slidebeam/base/cancellation.hpp"

namespace slidebeam {

class SparseAssembler {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  SparseAssembler() = default;

  /// `element_equations[e]` lists the equation number of each element DOF (-1 when
  /// prescribed). Element-local ordering is kept: position(e, i, j) is entry (i, j).
  SparseAssembler(int num_equations, const std::vector<std::vector<int>>& element_equations)
      : n_(num_equations) {
    // Column-wise sorted row sets from connectivity (each column touched by its elements).
    std::vector<std::vector<int>> rows(static_cast<std::size_t>(n_));
    for (const auto& eqs : element_equations)
      for (int c : eqs)
        if (c >= 0)
          for (int r : eqs)
            if (r >= 0) rows[c].push_back(r);
    throw_if_cancel_requested();  // each phase takes about a second at 10^6 elements
    std::vector<int> outer(n_ + 1, 0);
    for (int c = 0; c < n_; ++c) {
      auto& v = rows[c];
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
      outer[c + 1] = outer[c] + static_cast<int>(v.size());
    }
    nnz_ = outer[n_];
    // Build the compressed pattern once (construction may allocate; assembly never does).
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(static_cast<std::size_t>(nnz_));
    for (int c = 0; c < n_; ++c)
      for (int r : rows[c]) entries.emplace_back(r, c, 0.0);
    pattern_.resize(n_, n_);
    pattern_.setFromTriplets(entries.begin(), entries.end());
    pattern_.makeCompressed();
    throw_if_cancel_requested();

    // Scatter positions: for element e, local (i, j) -> value index, -1 if prescribed.
    offsets_.reserve(element_equations.size() + 1);
    offsets_.push_back(0);
    for (const auto& eqs : element_equations) {
      const std::size_t m = eqs.size();
      for (std::size_t j = 0; j < m; ++j)
        for (std::size_t i = 0; i < m; ++i) {
          const int r = eqs[i], c = eqs[j];
          int pos = -1;
          if (r >= 0 && c >= 0) {
            const int* begin = pattern_.innerIndexPtr() + outer[c];
            const int* end = pattern_.innerIndexPtr() + outer[c + 1];
            pos = static_cast<int>(std::lower_bound(begin, end, r) - pattern_.innerIndexPtr());
          }
          positions_.push_back(pos);
        }
      offsets_.push_back(static_cast<int>(positions_.size()));
    }
    throw_if_cancel_requested();
    // The same positions for scatter_ordered: the first contribution to each entry in
    // element order (e = 0, 1, ...) is marked (encoded -2 - pos) to assign instead of add.
    for (const auto& eqs : element_equations) {
      equation_offsets_.push_back(static_cast<int>(equations_.size()));
      equations_.insert(equations_.end(), eqs.begin(), eqs.end());
    }
    equation_offsets_.push_back(static_cast<int>(equations_.size()));
    ordered_positions_ = positions_;
    std::vector<char> touched(static_cast<std::size_t>(nnz_), 0);
    for (int& p : ordered_positions_)
      if (p >= 0 && !touched[static_cast<std::size_t>(p)]) {
        touched[static_cast<std::size_t>(p)] = 1;
        p = -2 - p;
      }
  }

  int num_equations() const noexcept { return n_; }
  int nnz() const noexcept { return nnz_; }

  /// A zero matrix with the shared pattern (allocate once, reuse every iteration).
  Matrix make_matrix() const { return pattern_; }

  /// Adds the element matrix `Ke` (column-major, local ordering) of element `e` into `A`.
  template <class ElementMatrix>
  void scatter(int e, const ElementMatrix& Ke, Matrix& A) const noexcept {
    const int* pos = positions_.data() + offsets_[e];
    double* values = A.valuePtr();
    const int m = static_cast<int>(Ke.rows());
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i, ++pos)
        if (*pos >= 0) values[*pos] += Ke(i, j);
  }

  /// As scatter, for a complete assembly that visits every element once in index order
  /// (e = 0, 1, ..., the order the positions were built in) without zeroing A first: the
  /// first contribution to each entry assigns, the later ones add. Saves the pass that
  /// zeroes the values (4 MB per Newton iteration at 16000 beam elements).
  template <class ElementMatrix>
  void scatter_ordered(int e, const ElementMatrix& Ke, Matrix& A) const noexcept {
    const int* pos = ordered_positions_.data() + offsets_[e];
    double* values = A.valuePtr();
    const int m = static_cast<int>(Ke.rows());
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i, ++pos) {
        const int p = *pos;
        if (p >= 0)
          values[p] += Ke(i, j);
        else if (p <= -2)
          values[-2 - p] = Ke(i, j);
      }
  }

  static void set_zero(Matrix& A) noexcept { std::fill(A.valuePtr(), A.valuePtr() + A.nonZeros(), 0.0); }

  /// Prepares scatter_band_ordered for a lower band storage of half-bandwidth b, the
  /// layout of LinearSolver's band LDL^T (column-major, w = b + 1 values per column: entry
  /// (r, c), r >= c, at c w + r - c). Returns false when an element couples equations
  /// farther apart than b. Per element only its lower-triangle entries are listed (21 of
  /// 36 for a beam), first touches in element order encoded -2 - pos as scatter_ordered.
  bool build_band(int b) {
    band_local_.clear();
    band_pos_.clear();
    band_offsets_.assign(1, 0);
    band_base_.clear();
    band_first_.clear();
    band_width_ = -1;
    if (b < 0) return false;
    const int w = b + 1;
    std::vector<char> touched(static_cast<std::size_t>(n_ + 1) * static_cast<std::size_t>(w), 0);
    for (std::size_t e = 0; e + 1 < equation_offsets_.size(); ++e) {
      const int m = equation_offsets_[e + 1] - equation_offsets_[e];
      const int* eqs = equations_.data() + equation_offsets_[e];
      // Consecutive free equations k0 .. k0 + m - 1 (every element of a chain but the
      // clamped one): entry (i, j) sits at k0 w + j w + i - j, scatter_band_contiguous.
      bool consecutive = eqs[0] >= 0 && m * (m + 1) / 2 <= 32;
      for (int i = 1; i < m && consecutive; ++i) consecutive = eqs[i] == eqs[0] + i;
      band_base_.push_back(consecutive ? eqs[0] * w : -1);
      std::uint32_t first = 0;
      int lower = 0;
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
          const int r = eqs[i], c = eqs[j];
          if (r < 0 || c < 0 || r < c) continue;
          if (r - c > b) return false;
          int pos = c * w + (r - c);
          if (!touched[static_cast<std::size_t>(pos)]) {
            touched[static_cast<std::size_t>(pos)] = 1;
            if (consecutive) first |= std::uint32_t(1) << lower;  // (lower-triangle order when consecutive)
            pos = -2 - pos;
          }
          ++lower;
          band_local_.push_back(j * m + i);
          band_pos_.push_back(pos);
        }
      band_first_.push_back(first);
      band_offsets_.push_back(static_cast<int>(band_pos_.size()));
    }
    band_width_ = b;
    return true;
  }
  /// scatter_band_ordered for an element on consecutive free equations: offsets known at
  /// compile time but for the base, first touches from a bit mask (bit k: the k-th entry
  /// of the lower triangle, column by column), so no index array is read.
  template <int M, class ElementMatrix>
  void scatter_band_contiguous(int base, std::uint32_t first, const ElementMatrix& Ke, double* band) const noexcept {
    const int w = band_width_ + 1;
    int k = 0;
    for (int j = 0; j < M; ++j) {
      double* col = band + base + j * w - j;  // col[i] = entry (i, j), i >= j
      for (int i = j; i < M; ++i, ++k) {
        const double v = Ke(i, j);
        col[i] = (first >> k) & 1u ? v : col[i] + v;
      }
    }
  }
  /// First-touch mask of a chain link: an M-DOF two-node element on consecutive equations
  /// whose first node the previous element of the chain has touched already (every beam of
  /// a chain but the first): its first node's block adds, all the rest assigns.
  template <int M>
  static constexpr std::uint32_t chain_link_mask() noexcept {
    std::uint32_t mask = 0;
    int k = 0;
    for (int j = 0; j < M; ++j)
      for (int i = j; i < M; ++i, ++k)
        if (i >= M / 2) mask |= std::uint32_t(1) << k;
    return mask;
  }
  /// scatter_band_contiguous for the chain_link_mask pattern, decided at compile time: no
  /// mask tests, and the assigned entries (15 of 21 for a beam) are stored without being
  /// read. The same values as the general path.
  template <int M, class ElementMatrix>
  void scatter_band_chain_link(int base, const ElementMatrix& Ke, double* band) const noexcept {
    const int w = band_width_ + 1;
    for (int j = 0; j < M; ++j) {
      double* col = band + base + j * w - j;
      for (int i = j; i < M; ++i) {
        if (i < M / 2)
          col[i] += Ke(i, j);
        else
          col[i] = Ke(i, j);
      }
    }
  }
  /// Half-bandwidth build_band prepared (-1: none).
  int band_width() const noexcept { return band_width_; }

  /// As scatter_ordered, into the lower band storage of build_band (the upper triangle,
  /// which a symmetric band factorization never reads, is not written).
  template <class ElementMatrix>
  void scatter_band_ordered(int e, const ElementMatrix& Ke, double* band) const noexcept {
    constexpr int M = ElementMatrix::RowsAtCompileTime;
    if constexpr (M > 0 && M * (M + 1) / 2 <= 32) {
      if (band_base_[e] >= 0) {
        if constexpr (M % 2 == 0) {
          if (band_first_[e] == chain_link_mask<M>()) {
            scatter_band_chain_link<M>(band_base_[e], Ke, band);
            return;
          }
        }
        scatter_band_contiguous<M>(band_base_[e], band_first_[e], Ke, band);
        return;
      }
    }
    const double* ke = Ke.data();
    const int end = band_offsets_[e + 1];
    for (int k = band_offsets_[e]; k < end; ++k) {
      const int p = band_pos_[k];
      const double v = ke[band_local_[k]];
      if (p >= 0)
        band[p] += v;
      else
        band[-2 - p] = v;
    }
  }

 private:
  int n_ = 0;
  int nnz_ = 0;
  Matrix pattern_;
  std::vector<int> offsets_;
  std::vector<int> positions_;
  std::vector<int> ordered_positions_;  ///< positions_ with first touches encoded -2 - pos
  std::vector<int> equations_;          ///< the element equation lists, concatenated
  std::vector<int> band_local_, band_pos_, band_offsets_{0};  ///< build_band's lists
  std::vector<int> band_base_;             ///< k0 w for consecutive equations k0.., else -1
  std::vector<std::uint32_t> band_first_;  ///< first-touch mask of a consecutive element
  int band_width_ = -1;

  std::vector<int> equation_offsets_;   ///< start of element e's list in equations_
};

}  // namespace slidebeam
