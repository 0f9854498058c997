#pragma once
// The energy account of a sliding run over the states it reports: E = T + Pi + V_g (the
// kinetic energy with the rigid part in the channel) and the work W = int (F V + tip-load
// power - damping power) dt by the trapezoidal rule over the reported states. Exact
// dynamics keep E - E0 = W (docs/sliding-beams.md "Drive force and energy"). With the
// energy-conserving integrator the work comes from the step audits instead (add_step).
#include <algorithm>
#include <cmath>

#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"

namespace slidebeam {

class SlidingEnergyBalance {
 public:
  void add(double t, const SlidingOutputs& o) {
    const double P = o.drive_power + o.load_power - o.damping_power;
    const double P_abs = std::abs(o.drive_power) + std::abs(o.load_power) + std::abs(o.damping_power);
    if (started_ && !audited_) {
      W_ += 0.5 * (P + P_prev_) * (t - t_prev_);
      W_abs_ += 0.5 * (P_abs + P_abs_prev_) * (t - t_prev_);
    }
    E_ = o.kinetic + o.strain + o.gravity;
    P_prev_ = P;
    P_abs_prev_ = P_abs;
    t_prev_ = t;
    started_ = true;
  }
  /// The energy-conserving integrator's audit of one step (fem/discrete_step.hpp): its drive,
  /// load and damping work, by which E - E0 = W closes to the Newton tolerance. Once used,
  /// the account takes its work from the audits only (as FrameEnergyBalance::add_step);
  /// the largest per-step defect |E1 - E0 - W| / max(E0, E1) is kept.
  void add_step(const StepBalance& b) {
    audited_ = true;
    W_ += b.drive_work + b.load_work - b.damping_work;
    W_abs_ += std::abs(b.drive_work) + std::abs(b.load_work) + std::abs(b.damping_work);
    const double scale = std::max(std::abs(b.E0), std::abs(b.E1));
    if (scale > 0.0) max_step_defect_ = std::max(max_step_defect_, std::abs(b.defect()) / scale);
  }
  /// The largest relative per-step defect of the audited steps (0 without audits).
  double max_step_defect() const noexcept { return max_step_defect_; }
  double energy() const noexcept { return E_; }
  double work() const noexcept { return W_; }
  double absolute_work() const noexcept { return W_abs_; }

 private:
  bool started_ = false, audited_ = false;
  double max_step_defect_ = 0.0;
  double E_ = 0.0, W_ = 0.0, W_abs_ = 0.0, P_prev_ = 0.0, P_abs_prev_ = 0.0, t_prev_ = 0.0;
};

}  // namespace slidebeam
