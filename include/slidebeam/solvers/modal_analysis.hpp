#pragma once
// Eigenfrequencies and mode shapes about a state (issue #18): the small vibrations
// u = u0 + phi e^{i omega t} of a system in the residual form linearize to
//   K phi = omega^2 M phi,   K = dR/du at (t, u0, v = a = 0) (static tangent, with the
//   geometric stiffness of the state's stresses),  M = dR/da there.
// The lowest `count` eigenpairs: dense (Eigen's GeneralizedSelfAdjointEigenSolver) up to
// `dense_limit` free DOFs, above it sparse shift-invert Lanczos (Spectra's
// SymGEigsShiftSolver) when <Spectra/...> is available (Debian: libspectra-dev), else dense
// up to kDenseFallbackLimit DOFs.
// M must be positive definite: a free DOF without mass is refused by name (statically
// condensing it would be a different model). A negative omega^2 is reported, not hidden:
// the state is past a stability limit (a compressed column beyond its buckling load).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/residual_system.hpp"

// -DSLIDEBEAM_NO_SPECTRA builds the fallback even where Spectra is installed (to test it).
#if !defined(SLIDEBEAM_NO_SPECTRA) && __has_include(<Spectra/SymGEigsShiftSolver.h>)
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#define SLIDEBEAM_HAVE_SPECTRA 1
#else
#define SLIDEBEAM_HAVE_SPECTRA 0
#endif

namespace slidebeam {

/// Without Spectra, a larger system is refused rather than left to exhaust memory (n^2 doubles).
inline constexpr int kDenseFallbackLimit = 8000;

/// M is singular or indefinite (a free DOF without mass): the model must change, not the solver.
class MassMatrixError : public AnalysisError {
 public:
  using AnalysisError::AnalysisError;
};

enum class ModalMethod { Automatic, Dense, Sparse };

struct ModalSettings {
  int count = 6;            ///< lowest modes wanted (fewer if the system has fewer DOFs)
  int dense_limit = 2000;   ///< Automatic: dense up to this many free DOFs, sparse above
  ModalMethod method = ModalMethod::Automatic;
  /// Sparse path: the eigenvalues nearest this shift [rad^2/s^2] are found. NaN (default):
  /// 0, or a small negative shift when K itself is singular (free rigid-body motion, a
  /// state exactly at a limit point). All omega^2 >= shift: these are the lowest ones.
  double shift = std::numeric_limits<double>::quiet_NaN();
};

enum class ModeStability { Stable, Neutral, Unstable };

inline const char* stability_name(ModeStability s) {
  return s == ModeStability::Stable ? "stable" : s == ModeStability::Neutral ? "neutral" : "unstable";
}

struct ModalResult {
  Eigen::VectorXd omega2;   ///< eigenvalues omega^2 [rad^2/s^2], ascending (negative: unstable)
  Eigen::MatrixXd shapes;   ///< free-DOF mode shapes as columns, phi^T M phi = 1, largest entry > 0
  /// Per mode: Neutral when |omega^2| <= error_bound (not distinguishable from 0: a rigid-body
  /// mode, a state at a stability limit, or a mesh so fine that round-off swamps the mode).
  std::vector<ModeStability> stability;
  /// Per mode, the residual bound |K phi - omega^2 M phi| in the diag(M)^-1 norm (phi^T M phi = 1),
  /// an estimate of the absolute error of omega^2: the round-off floor of a fine or slender mesh.
  Eigen::VectorXd error_bound;
  std::string method;                    ///< "dense" or "sparse (Spectra shift-invert, sigma = ...)"

  int count() const { return static_cast<int>(omega2.size()); }
  /// omega [rad/s]; NaN for an unstable mode (omega^2 < 0: growth rate sqrt(-omega^2)).
  double omega(int i) const {
    const double l = omega2[i];
    if (stability[i] == ModeStability::Unstable) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(std::max(l, 0.0));
  }
  /// f = omega / 2 pi [Hz].
  double frequency(int i) const { return omega(i) / (2.0 * M_PI); }
  /// T = 1 / f [s]; infinite for a neutral mode.
  double period(int i) const {
    const double w = omega(i);
    return w > 0.0 ? 2.0 * M_PI / w : (std::isnan(w) ? w : std::numeric_limits<double>::infinity());
  }
  /// e-folding rate sqrt(-omega^2) [1/s] of an unstable mode, 0 otherwise.
  double growth_rate(int i) const { return stability[i] == ModeStability::Unstable ? std::sqrt(-omega2[i]) : 0.0; }
  int unstable_count() const { return static_cast<int>(std::count(stability.begin(), stability.end(), ModeStability::Unstable)); }
};

/// Names a free equation for messages ("node 3 theta"); default "equation i".
using EquationNamer = std::function<std::string(int)>;

inline void validate(const ModalSettings& s) {
  if (s.count < 1 || s.count > 100000) throw InputError("modes.count", "must be in 1..100000, got " + std::to_string(s.count));
  if (s.dense_limit < 1) throw InputError("modes.dense_limit", "must be >= 1, got " + std::to_string(s.dense_limit));
  if (!std::isnan(s.shift) && !std::isfinite(s.shift)) throw InputError("modes.shift", "must be finite, got " + detail::format_value(s.shift));
}

namespace detail {

inline std::string equation_name(const EquationNamer& name, int eq) { return name ? name(eq) : "equation " + std::to_string(eq); }

/// The symmetric part of A; AnalysisError when A is not symmetric to round-off (a follower
/// load, a gyroscopic term): the real symmetric eigenproblem would not describe it.
inline ResidualSystem::Matrix symmetric_part(const ResidualSystem::Matrix& A, const char* what) {
  const ResidualSystem::Matrix At = A.transpose();
  const ResidualSystem::Matrix S = 0.5 * (A + At);
  const double asym = (A - At).norm(), scale = A.norm();
  if (asym > 1e-8 * scale)
    throw AnalysisError(std::string("modes: ") + what + " is not symmetric (|A - A^T| / |A| = " + format_value(asym / scale) +
                        "): the symmetric eigenproblem does not apply (follower loads or gyroscopic terms)");
  return S;
}

/// AnalysisError naming the free DOFs without mass, or where M stops being positive definite.
inline void require_positive_definite_mass(const ResidualSystem::Matrix& M, const EquationNamer& name) {
  const int n = static_cast<int>(M.rows());
  Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < M.outerSize(); ++k)
    for (ResidualSystem::Matrix::InnerIterator it(M, k); it; ++it) row[it.row()] += std::abs(it.value());
  const double top = n > 0 ? row.maxCoeff() : 0.0;
  std::vector<int> massless;
  for (int i = 0; i < n; ++i)
    if (!(row[i] > 1e-13 * top)) massless.push_back(i);
  if (!massless.empty()) {
    std::string list;
    const std::size_t shown = std::min<std::size_t>(massless.size(), 8);
    for (std::size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + equation_name(name, massless[i]);
    if (massless.size() > shown) list += " and " + std::to_string(massless.size() - shown) + " more";
    throw MassMatrixError("modes: the mass matrix is singular: " + std::to_string(massless.size()) + " free DOF" +
                        (massless.size() > 1 ? "s have" : " has") + " no mass (" + list +
                        "); give them mass (a density, rotary inertia, a point mass) or fix them");
  }
  // Natural ordering: the first non-positive pivot names the DOF where definiteness is lost.
  Eigen::SimplicialLDLT<ResidualSystem::Matrix, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt(M);
  if (ldlt.info() != Eigen::Success) throw AnalysisError("modes: the mass matrix could not be factorized");
  const Eigen::VectorXd D = ldlt.vectorD();
  for (int i = 0; i < n; ++i)
    if (!(D[i] > 1e-13 * top))
      throw MassMatrixError("modes: the mass matrix is not positive definite (pivot " + format_value(D[i]) + " at " + equation_name(name, i) +
                          "): a negative mass, or masses that leave a motion without inertia");
}

/// Sign convention: the entry of largest magnitude is positive (reproducible output).
inline void fix_sign(Eigen::MatrixXd& shapes) {
  for (int j = 0; j < shapes.cols(); ++j) {
    Eigen::Index i = 0;
    shapes.col(j).cwiseAbs().maxCoeff(&i);
    if (shapes(i, j) < 0.0) shapes.col(j) *= -1.0;
  }
}

inline void dense_modes(const ResidualSystem::Matrix& K, const ResidualSystem::Matrix& M, int k, ModalResult& r) {
  const Eigen::MatrixXd Kd(K), Md(M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(Kd, Md, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (ges.info() != Eigen::Success) throw AnalysisError("modes: the dense generalized eigensolver did not converge");
  r.omega2 = ges.eigenvalues().head(k);       // ascending
  r.shapes = ges.eigenvectors().leftCols(k);  // M-orthonormal
  r.method = "dense";
}

#if SLIDEBEAM_HAVE_SPECTRA
inline void sparse_modes(const ResidualSystem::Matrix& K, const ResidualSystem::Matrix& M, int k, double shift, double scale, ModalResult& r) {
  using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOp = Spectra::SparseSymMatProd<double>;
  const int n = static_cast<int>(K.rows());
  const int ncv = std::min(n, std::max(2 * k + 1, k + 20));
  // Shift 0 unless K - 0 M is singular (rigid-body motion, exactly at a limit point).
  std::vector<double> shifts;
  if (std::isnan(shift))
    shifts = {0.0, -1e-6 * scale, -1e-3 * scale};
  else
    shifts = {shift};
  std::string failure;
  for (double sigma : shifts) {
    try {
      Op op(K, M);
      BOp bop(M);
      Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> eig(op, bop, k, ncv, sigma);
      eig.init();
      eig.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
      if (eig.info() != Spectra::CompInfo::Successful) {
        failure = "Lanczos did not converge (shift " + format_value(sigma) + ")";
        continue;
      }
      r.omega2 = eig.eigenvalues();
      r.shapes = eig.eigenvectors();
      // Ascending, and M-normalized explicitly (Spectra's scaling is not part of its contract).
      std::vector<int> order(static_cast<std::size_t>(r.omega2.size()));
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return r.omega2[a] < r.omega2[b]; });
      Eigen::VectorXd w(r.omega2.size());
      Eigen::MatrixXd s(r.shapes.rows(), r.shapes.cols());
      for (std::size_t i = 0; i < order.size(); ++i) {
        w[static_cast<Eigen::Index>(i)] = r.omega2[order[i]];
        const Eigen::VectorXd phi = r.shapes.col(order[i]);
        s.col(static_cast<Eigen::Index>(i)) = phi / std::sqrt(phi.dot(M * phi));
      }
      r.omega2 = w;
      r.shapes = s;
      r.method = "sparse (Spectra shift-invert Lanczos, shift " + format_value(sigma) + ")";
      return;
    } catch (const std::exception& e) {  // K - sigma M singular at this shift: the next one
      failure = e.what();
    }
  }
  throw AnalysisError("modes: the sparse eigensolver failed: " + failure);
}
#endif

}  // namespace detail

/// The lowest modes of K phi = omega^2 M phi (K, M symmetric to round-off, M positive
/// definite, both over the same free equations). `name` names an equation in messages.
inline ModalResult solve_modes(const ResidualSystem::Matrix& K_in, const ResidualSystem::Matrix& M_in, const ModalSettings& settings,
                               const EquationNamer& name = {}) {
  validate(settings);
  const int n = static_cast<int>(K_in.rows());
  if (n < 1 || K_in.cols() != n || M_in.rows() != n || M_in.cols() != n)
    throw InputError("modes", "K and M must be square and of one size, got " + std::to_string(K_in.rows()) + "x" + std::to_string(K_in.cols()) +
                                  " and " + std::to_string(M_in.rows()) + "x" + std::to_string(M_in.cols()));
  const ResidualSystem::Matrix K = detail::symmetric_part(K_in, "the tangent stiffness K");
  const ResidualSystem::Matrix M = detail::symmetric_part(M_in, "the mass matrix M");
  detail::require_positive_definite_mass(M, name);
  double scale = 0.0;  // ~ the largest omega^2
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(K.coeff(i, i)) / M.coeff(i, i));
  if (!(scale > 0.0)) scale = 1.0;

  const int k = std::min(settings.count, n);
  bool sparse = settings.method == ModalMethod::Sparse || (settings.method == ModalMethod::Automatic && n > settings.dense_limit);
  // Lanczos needs k < n - 1 (ARPACK's rule); a request for (nearly) every mode is dense.
  if (k >= n - 1) sparse = false;
  ModalResult r;
#if SLIDEBEAM_HAVE_SPECTRA
  if (sparse)
    detail::sparse_modes(K, M, k, settings.shift, scale, r);
  else
    detail::dense_modes(K, M, k, r);
#else
  if (settings.method == ModalMethod::Sparse)
    throw InputError("modes.method", "\"sparse\" needs Spectra (Debian: apt-get install libspectra-dev), which this build was compiled without");
  if (sparse && n > kDenseFallbackLimit)
    throw InputError("modes", std::to_string(n) + " free DOFs are too many for the dense eigensolver (limit " +
                                  std::to_string(kDenseFallbackLimit) + "); build with Spectra (libspectra-dev) for the sparse one");
  detail::dense_modes(K, M, k, r);
#endif
  detail::fix_sign(r.shapes);
  // The eigen-residual bounds the error of omega^2 (rigorously for a diagonal M); it includes
  // the round-off of K phi itself, so it is pessimistic (measured 10-1000x the true error).
  const Eigen::VectorXd dinv = M.diagonal().cwiseSqrt().cwiseInverse();
  r.error_bound.resize(r.omega2.size());
  r.stability.resize(static_cast<std::size_t>(r.omega2.size()));
  for (int i = 0; i < r.omega2.size(); ++i) {
    const Eigen::VectorXd phi = r.shapes.col(i);
    const Eigen::VectorXd res = K * phi - r.omega2[i] * (M * phi);
    r.error_bound[i] = dinv.cwiseProduct(res).norm();
    r.stability[static_cast<std::size_t>(i)] = std::abs(r.omega2[i]) <= r.error_bound[i] ? ModeStability::Neutral
                                               : r.omega2[i] < 0.0                       ? ModeStability::Unstable
                                                                                         : ModeStability::Stable;
  }
  return r;
}

/// K = dR/du (static tangent) and M = dR/da of `system` at (t, u, v = a = 0).
inline void modal_matrices(ResidualSystem& system, double t, const Eigen::VectorXd& u, ResidualSystem::Matrix& K, ResidualSystem::Matrix& M) {
  const int n = system.size();
  if (u.size() != n) throw InputError("modes.u", "must have " + std::to_string(n) + " entries (the free DOFs), got " + std::to_string(u.size()));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  K = system.make_jacobian();
  M = system.make_jacobian();
  system.evaluate(t, u, zero, zero, false, JacobianCoefficients{1.0, 0.0, 0.0}, nullptr, &K);
  system.evaluate(t, u, zero, zero, true, JacobianCoefficients{0.0, 0.0, 1.0}, nullptr, &M);
}

/// The lowest modes of `system` about the state (t, u) (v = a = 0): for a statically loaded
/// state pass the converged u and its load factor t (solve_static), so that K carries the
/// geometric stiffness of the state's stresses.
inline ModalResult modal_analysis(ResidualSystem& system, double t, const Eigen::VectorXd& u, const ModalSettings& settings = {},
                                  const EquationNamer& name = {}) {
  ResidualSystem::Matrix K, M;
  modal_matrices(system, t, u, K, M);
  return solve_modes(K, M, settings, name);
}

}  // namespace slidebeam
