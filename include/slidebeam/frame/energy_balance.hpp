#pragma once
// The energy account of a fixed-length dynamic run: the work of the external loads and of
// the damping forces along the converged states, trapezoidal in the states seen (every
// step of a fixed-step scheme, every output time of IDA), beside the kinetic and strain
// energy of the state. For a run that is right, E - E0 = W_ext - W_damp to the accuracy of
// the scheme and of the quadrature.
#include <Eigen/Core>
#include <cmath>

#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam {

class FrameEnergyBalance {
 public:
  explicit FrameEnergyBalance(BeamSystem2D& system) : system_(system) {}

  /// Accounts for the next converged state (the first one starts the account).
  void add(const DynamicState& st) {
    system_.external_load(st.t, F_);
    const double P = system_.damping_power(st.u, st.v);
    if (started_ && !audited_) {
      const double dW = 0.5 * (F_ + F_prev_).dot(st.u - u_prev_), dD = 0.5 * (P + P_prev_) * (st.t - t_prev_);
      W_ext_ += dW;
      W_damp_ += dD;
      W_abs_ += std::abs(dW) + std::abs(dD);
    }
    F_prev_ = F_;
    u_prev_ = st.u;
    P_prev_ = P;
    t_prev_ = st.t;
    started_ = true;
  }
  /// The energy-conserving integrator's own audit of a step (fem/discrete_step.hpp): its
  /// load work is the same trapezoid, its damping work the scheme's dissipation h v_bar^T C
  /// v_bar, so that E - E0 = W_ext - W_damp closes to the Newton tolerance. Once used, the
  /// account takes its work from the audits only.
  void add_step(const StepBalance& b) {
    audited_ = true;
    W_ext_ += b.load_work;
    W_damp_ += b.damping_work;
    W_abs_ += std::abs(b.load_work) + std::abs(b.damping_work);
  }
  double external_work() const noexcept { return W_ext_; }
  double damping_work() const noexcept { return W_damp_; }
  /// The work done in either direction (the scale of the balance check).
  double absolute_work() const noexcept { return W_abs_; }

 private:
  BeamSystem2D& system_;
  double W_abs_ = 0.0;
  double W_ext_ = 0.0, W_damp_ = 0.0, t_prev_ = 0.0, P_prev_ = 0.0;
  Eigen::VectorXd F_, F_prev_, u_prev_;
  bool started_ = false, audited_ = false;
};

}  // namespace slidebeam
