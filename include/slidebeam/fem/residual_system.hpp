#pragma once
// The one seam every integrator shares (docs/architecture.md "The residual-form seam"): given time and
// state, a system returns
//   R(t, u, v, a) = inertia + internal + damping - external
// and the combined Jacobian  J = cK dR/du + cC dR/dv + cM dR/da  on one fixed sparse
// pattern. Vectors are over the free equations only (prescribed DOFs are eliminated).
// Static Newton uses (cK, cC, cM) = (1, 0, 0) with t the load factor; Newmark uses
// (1, a1, a0); IDA evaluates K and C + cj M.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <stdexcept>

namespace slidebeam {

struct JacobianCoefficients {
  double K = 1.0;
  double C = 0.0;
  double M = 0.0;
};

class ResidualSystem {
 public:
  using Vector = Eigen::VectorXd;
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  virtual ~ResidualSystem() = default;

  /// Number of free equations.
  virtual int size() const = 0;
  /// True when the static Jacobian (dynamic = false) is symmetric (selects LDL^T).
  virtual bool symmetric() const = 0;
  /// True when the dynamic Jacobian cK K + cC C + cM M is symmetric too (gyroscopic and
  /// rotating-frame inertia terms make it unsymmetric).
  virtual bool symmetric_dynamic() const { return symmetric(); }
  /// A zero matrix with the system's fixed pattern.
  virtual Matrix make_jacobian() const = 0;
  /// True when the combined Jacobian cK K + cC C + cM M depends on u alone (not on v, a, t
  /// or committed state) for fixed coefficients: a Newmark stepper may then start a step
  /// with the Jacobian of the accepted state of the previous step instead of re-forming it.
  virtual bool jacobian_depends_on_u_only() const { return false; }
  /// Residual (when R != nullptr) and combined Jacobian (when J != nullptr, values
  /// overwritten in place, pattern unchanged). `dynamic` adds inertia and damping.
  virtual void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic,
                        const JacobianCoefficients& coeffs, Vector* R, Matrix* J) = 0;
  /// Optional fast path of the band LDL^T solver: the system prepares to assemble its
  /// Jacobian straight into that solver's lower band storage of half-bandwidth b (see
  /// evaluate_band). Returns false when it cannot (the default): then evaluate is used.
  virtual bool prepare_band_assembly(int half_bandwidth) {
    (void)half_bandwidth;
    return false;
  }
  /// As evaluate, with the Jacobian written into `band` (LinearSolver::band_storage(),
  /// after prepare_band_assembly returned true) instead of a sparse matrix. Saves the
  /// upper triangle and the sparse-to-band copy (docs/performance.md).
  virtual void evaluate_band(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic,
                             const JacobianCoefficients& coeffs, Vector* R, double* band) {
    (void)t, (void)u, (void)v, (void)a, (void)dynamic, (void)coeffs, (void)R, (void)band;
    throw std::logic_error("evaluate_band called on a system without band assembly");
  }
  /// Called by every solver once a state has converged (a load increment or a time step),
  /// before the next one starts. Path-dependent systems update their reference here
  /// (updated Lagrangian: the last equilibrium configuration and its stresses; sliding
  /// beams: the channel state). Stateless systems ignore it.
  virtual void commit_state(double t, const Vector& u, const Vector& v, const Vector& a) {
    (void)t;
    (void)u;
    (void)v;
    (void)a;
  }
};

}  // namespace slidebeam
