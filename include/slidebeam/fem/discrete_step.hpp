#pragma once
// The discrete-step seam of the energy-conserving integrator (solvers/energy_conserving.hpp,
// docs/derivations/energy-conserving.md): where the residual-form seam evaluates R(t, u, v,
// a) at one state, a discrete-gradient step needs the pair (start, end): the internal force
// is f_bar(u0, u1), not f(u) at any single state. A system offers one residual for the
// whole step and the energy audit of the step.
//
// Step kinematics (D1), h = t1 - t0, a = 1/2 + xi (xi = 0: energy-conserving):
//   u1 - u0 = h [(1/2 - xi) v0 + (1/2 + xi) v1]   =>   v1 = ((u1 - u0)/h - (1/2 - xi) v0) / a
//   R(u1) = M (v1 - v0)/h + f_bar_xi(u0, u1) + C v_bar - (F(t0) + F(t1))/2,  v_bar = (u1 - u0)/h  (D2)
// with the Jacobian coefficients (1, 1/h, 1/(a h^2)) so that J = dR/du1 exactly (D17).
// Balance (D3), exact for any converged u1 up to the work (u1 - u0) . R(u1) Newton leaves:
//   E1 - E0 = W_load - W_damping - W_numerical.
#include <Eigen/Core>
#include <string>

#include "slidebeam/fem/residual_system.hpp"

namespace slidebeam {

struct DiscreteStep {
  double t0 = 0.0, h = 0.0;
  const Eigen::VectorXd* u0 = nullptr;  ///< free-DOF state at t0
  const Eigen::VectorXd* v0 = nullptr;
  double xi = 0.0;  ///< 0: energy-conserving; > 0: energy-decaying, rho_inf = (1 - 2 xi)/(1 + 2 xi) (D21)
  double a() const noexcept { return 0.5 + xi; }
  /// v1 of the step kinematics (D1).
  void end_velocity(const Eigen::VectorXd& u1, Eigen::VectorXd& v1) const { v1 = ((u1 - *u0) / h - (0.5 - xi) * *v0) / a(); }
  /// The Jacobian coefficients that make J = dR/du1 (D17).
  JacobianCoefficients coefficients() const noexcept { return {1.0, 1.0 / h, 1.0 / (a() * h * h)}; }
};

/// The energy audit of one step (D3): E1 - E0 = load_work + drive_work - damping_work - numerical.
struct StepBalance {
  double E0 = 0.0, E1 = 0.0;           ///< total mechanical energy T + U at the two ends
  double load_work = 0.0;              ///< (u1 - u0) . (F(t0) + F(t1))/2
  double drive_work = 0.0;             ///< prescribed-motion systems (sliding beams); 0 for fixed structures
  double damping_work = 0.0;           ///< h v_bar^T C v_bar (Rayleigh alpha, dampers) + beta/h dy^T D_m dy
  double numerical_dissipation = 0.0;  ///< xi dv^T M dv + xi dy^T D_m dy (0 for xi = 0)
  /// E1 - E0 - (W_load + W_drive - W_damp - W_num): the step's balance defect.
  double defect() const noexcept { return E1 - E0 - (load_work + drive_work - damping_work - numerical_dissipation); }
};

/// One element's slice of a step (the optional element hook
/// `evaluate_step(const Element&, const ElementStepInput<N>&, ElementStepOutput<N>&)`,
/// elements/discrete_gradient2d.hpp).
template <int N>
struct ElementStepInput {
  Eigen::Matrix<double, N, 1> q0, q1, v0, v1;  ///< element DOFs at the two ends (v1 from (D1))
  double h = 0.0, xi = 0.0;
  JacobianCoefficients c{};  ///< J = c.K (stiffness part) + c.C (damping) + c.M (mass) = dR/du1
  bool jacobian = false;     ///< fill out.J
  bool balance = false;      ///< fill the energy audit
};
template <int N>
struct ElementStepOutput {
  Eigen::Matrix<double, N, 1> residual;  ///< M (v1 - v0)/h + f_bar + C v_bar (no external loads)
  Eigen::Matrix<double, N, N> J;
  double T0 = 0.0, T1 = 0.0, U0 = 0.0, U1 = 0.0;      ///< kinetic and strain energy at both ends
  double damping_work = 0.0, numerical_dissipation = 0.0;
  void reset() {
    residual.setZero();
    J.setZero();
    T0 = T1 = U0 = U1 = damping_work = numerical_dissipation = 0.0;
  }
};

class DiscreteStepSystem {
 public:
  using Vector = Eigen::VectorXd;
  using Matrix = ResidualSystem::Matrix;
  virtual ~DiscreteStepSystem() = default;
  virtual int step_size() const = 0;
  /// Empty when the system can take discrete steps, else why not (naming the input field).
  virtual std::string discrete_step_unsupported() const { return {}; }
  /// Zero matrix with the pattern evaluate_step writes.
  virtual Matrix make_step_jacobian() const = 0;
  /// Residual of the step at the end state u1 (R != nullptr) and J = dR/du1 (J != nullptr).
  virtual void evaluate_step(const DiscreteStep& step, const Vector& u1, const JacobianCoefficients& coeffs, Vector* R, Matrix* J) = 0;
  /// Energy audit of the step ending at u1 (after convergence).
  virtual StepBalance step_balance(const DiscreteStep& step, const Vector& u1) = 0;
  /// Called once a step is accepted.
  virtual void commit_step(double t1, const Vector& u1, const Vector& v1) { (void)t1, (void)u1, (void)v1; }
};

}  // namespace slidebeam
