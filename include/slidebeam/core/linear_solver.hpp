#pragma once
// Sparse linear solver wrapper: symbolic analysis once per pattern, numeric
// factorization per Newton iteration. LDL^T for symmetric tangents (conservative
// static problems), LU otherwise (sliding beams, updated Lagrangian, gyroscopic terms).
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <cmath>
#include <string>

#include "slidebeam/core/error.hpp"

namespace slidebeam {

enum class LinearSolverKind { SymmetricLDLT, GeneralLU };

class LinearSolver {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  explicit LinearSolver(LinearSolverKind kind = LinearSolverKind::SymmetricLDLT) : kind_(kind) {}

  LinearSolverKind kind() const noexcept { return kind_; }

  /// Numeric factorization; the symbolic analysis is done on the first call only
  /// (the pattern never changes). Returns false when the matrix is singular.
  bool factorize(const Matrix& A) {
    if (kind_ == LinearSolverKind::SymmetricLDLT) {
      if (!analysed_) ldlt_.analyzePattern(A);
      ldlt_.factorize(A);
      ok_ = ldlt_.info() == Eigen::Success;
      if (ok_) {  // a zero pivot makes D singular without Eigen noticing
        const auto& d = ldlt_.vectorD();
        const double dmax = d.cwiseAbs().maxCoeff();
        ok_ = d.size() == 0 || (std::isfinite(dmax) && d.cwiseAbs().minCoeff() > 1e-14 * dmax);
      }
    } else {
      if (!analysed_) lu_.analyzePattern(A);
      lu_.factorize(A);
      ok_ = lu_.info() == Eigen::Success;
    }
    analysed_ = true;
    return ok_;
  }

  bool ok() const noexcept { return ok_; }

  template <class Rhs, class Sol>
  void solve(const Rhs& b, Sol& x) const {
    if (kind_ == LinearSolverKind::SymmetricLDLT)
      x = ldlt_.solve(b);
    else
      x = lu_.solve(b);
  }

 private:
  LinearSolverKind kind_;
  bool analysed_ = false;
  bool ok_ = false;
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> lu_;
};

}  // namespace slidebeam
