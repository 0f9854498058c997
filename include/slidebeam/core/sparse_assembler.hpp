#pragma once
// The cached-pattern sparse tangent assembler (DESIGN.md). Built once per mesh: from
// the element equation lists it computes one CSC pattern shared by K, C, M (and any
// combination a K + b C + c M) and, per element, the position of each of its entries
// in the value array. Assembly then writes values in place: no triplets, no sorting,
// no allocation.
#include <Eigen/SparseCore>
#include <algorithm>
#include <vector>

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
    // The same positions for scatter_ordered: the first contribution to each entry in
    // element order (e = 0, 1, ...) is marked (encoded -2 - pos) to assign instead of add.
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

 private:
  int n_ = 0;
  int nnz_ = 0;
  Matrix pattern_;
  std::vector<int> offsets_;
  std::vector<int> positions_;
  std::vector<int> ordered_positions_;  ///< positions_ with first touches encoded -2 - pos
};

}  // namespace slidebeam
