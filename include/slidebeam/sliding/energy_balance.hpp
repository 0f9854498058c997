#pragma once
// The energy account of a sliding run over the states it reports: E = T + Pi + V_g (the
// kinetic energy with the rigid part in the channel) and the work W = int (F V + tip-load
// power - damping power) dt by the trapezoidal rule over the reported states. Exact
// dynamics keep E - E0 = W (docs/sliding-beams.md "Drive force and energy").
#include <cmath>

#include "slidebeam/sliding/sliding_beam_system.hpp"

namespace slidebeam {

class SlidingEnergyBalance {
 public:
  void add(double t, const SlidingOutputs& o) {
    const double P = o.drive_power + o.load_power - o.damping_power;
    const double P_abs = std::abs(o.drive_power) + std::abs(o.load_power) + std::abs(o.damping_power);
    if (started_) {
      W_ += 0.5 * (P + P_prev_) * (t - t_prev_);
      W_abs_ += 0.5 * (P_abs + P_abs_prev_) * (t - t_prev_);
    }
    E_ = o.kinetic + o.strain + o.gravity;
    P_prev_ = P;
    P_abs_prev_ = P_abs;
    t_prev_ = t;
    started_ = true;
  }
  double energy() const noexcept { return E_; }
  double work() const noexcept { return W_; }
  double absolute_work() const noexcept { return W_abs_; }

 private:
  bool started_ = false;
  double E_ = 0.0, W_ = 0.0, W_abs_ = 0.0, P_prev_ = 0.0, P_abs_prev_ = 0.0, t_prev_ = 0.0;
};

}  // namespace slidebeam
