#pragma once
// The energy account of a fixed-length dynamic run: the work of the external loads and of
// the damping forces along the converged states, trapezoidal in the states seen (every
// step of a fixed-step scheme, every output time of IDA), beside the kinetic and strain
// energy of the state. For a run that is right, E - E0 = W_ext - W_damp to the accuracy of
// the scheme and of the quadrature.
#include <Eigen/Core>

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
    if (started_) {
      W_ext_ += 0.5 * (F_ + F_prev_).dot(st.u - u_prev_);
      W_damp_ += 0.5 * (P + P_prev_) * (st.t - t_prev_);
    }
    F_prev_ = F_;
    u_prev_ = st.u;
    P_prev_ = P;
    t_prev_ = st.t;
    started_ = true;
  }
  double external_work() const noexcept { return W_ext_; }
  double damping_work() const noexcept { return W_damp_; }

 private:
  BeamSystem2D& system_;
  double W_ext_ = 0.0, W_damp_ = 0.0, t_prev_ = 0.0, P_prev_ = 0.0;
  Eigen::VectorXd F_, F_prev_, u_prev_;
  bool started_ = false;
};

}  // namespace slidebeam
