#pragma once
// The energy account of a sliding run over the states it reports: E = T + Pi + V_g (the
// kinetic energy with the rigid part in the channel) and the work W = int (F V + tip-load
// power - damping power) dt, by the trapezoidal rule over the reported states or, when the
// runner passes each step's mid-step outputs, by the step-midpoint rule. Exact dynamics keep
// E - E0 = W (docs/sliding-beams.md "Drive force and energy"). With the energy-conserving
// integrator the work comes from the step audits instead (add_step).
//
// Why the midpoint: the drive force F depends on the acceleration (F = d/dt dT/dV - dL/dL),
// and at a step that does not resolve the axial mode (period ~0.4 ms for the 6.1 strip) the
// step states carry its aliased oscillation in both q and qddot. The trapezoid of F V on the
// end states then sums products of two oscillating samples, a rectified power that is not
// the work of the discrete motion: 5.4 % of the energy scale "created" by 0.45 s of the
// undamped large-amplitude repositional extrusion at dt = 5e-4 with generalized-alpha (whose
// energy is within 0.8 % of the dt -> 0 run's), which the check stopped; 5.5 % of E0 on the
// energy-conserving trajectory, whose own audit closes to 1e-14 (the mid-step rule: 0.05 %).
// The mid-step state ((u0 + u1)/2, (v0 + v1)/2, (v1 - v0)/h) averages that oscillation out
// and its acceleration is the step's velocity increment (docs/integrators.md).
#include <algorithm>
#include <cmath>

#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"

namespace slidebeam {

class SlidingEnergyBalance {
 public:
  /// The state at t; `mid`: the outputs at the mid-step state of the step that ended at t,
  /// whose power times the step then is the step's work (else the trapezoid of the end states).
  void add(double t, const SlidingOutputs& o, const SlidingOutputs* mid = nullptr) {
    const double P = power(o), P_abs = absolute_power(o);
    if (started_) {  // both quadratures, for the energy-conserving run's cross-check of its audit
      W_trapezoid_ += 0.5 * (P + P_prev_) * (t - t_prev_);
      if (mid) W_midpoint_ += power(*mid) * (t - t_prev_);
    }
    if (started_ && !audited_) {
      if (mid) {
        W_ += power(*mid) * (t - t_prev_);
        W_abs_ += absolute_power(*mid) * (t - t_prev_);
      } else {
        W_ += 0.5 * (P + P_prev_) * (t - t_prev_);
        W_abs_ += 0.5 * (P_abs + P_abs_prev_) * (t - t_prev_);
      }
    }
    E_ = o.kinetic + o.strain + o.gravity;
    P_prev_ = P;
    P_abs_prev_ = P_abs;
    t_prev_ = t;
    started_ = true;
  }
  /// A step that ended at t whose state is not reported: only its work, at the mid-step
  /// outputs (the end state's energy is not needed: the balance is checked at reported states).
  void add_step_work(double t, const SlidingOutputs& mid) {
    if (started_ && !audited_) {
      W_ += power(mid) * (t - t_prev_);
      W_abs_ += absolute_power(mid) * (t - t_prev_);
    }
    if (started_) W_midpoint_ += power(mid) * (t - t_prev_);
    every_state_ = false;
    t_prev_ = t;
  }
  /// The energy of a state whose step's work is already in (add_step_work).
  void set_energy(const SlidingOutputs& o) { E_ = o.kinetic + o.strain + o.gravity; }
  /// The energy-conserving integrator's audit of one step (fem/discrete_step.hpp): its drive,
  /// load and damping work and (rho_inf < 1) its numerical dissipation W_num >= 0, by which
  /// E - E0 = W closes to the Newton tolerance (W net of W_num, so that the balance check
  /// still sees any energy the step creates). Once used, the account takes its work from the
  /// audits only (as FrameEnergyBalance::add_step); the largest per-step defect
  /// |E1 - E0 - W| / max(E0, E1) is kept.
  void add_step(const StepBalance& b) {
    audited_ = true;
    W_ += b.drive_work + b.load_work - b.damping_work - b.numerical_dissipation;
    W_num_ += b.numerical_dissipation;
    W_abs_ += std::abs(b.drive_work) + std::abs(b.load_work) + std::abs(b.damping_work) + std::abs(b.numerical_dissipation);
    const double scale = std::max(std::abs(b.E0), std::abs(b.E1));
    if (scale > 0.0) max_step_defect_ = std::max(max_step_defect_, std::abs(b.defect()) / scale);
  }
  /// The largest relative per-step defect of the audited steps (0 without audits).
  double max_step_defect() const noexcept { return max_step_defect_; }
  /// The audited steps' numerical dissipation (energy-decaying variant; 0 for rho_inf = 1).
  double numerical_dissipation() const noexcept { return W_num_; }
  double energy() const noexcept { return E_; }
  double work() const noexcept { return W_; }
  double absolute_work() const noexcept { return W_abs_; }
  /// The work by the step-midpoint rule (the steps that came with their mid-step outputs)
  /// and by the trapezoid of the states, whatever the account uses.
  double midpoint_work() const noexcept { return W_midpoint_; }
  double trapezoid_work() const noexcept { return every_state_ ? W_trapezoid_ : std::nan(""); }  // needs every state

 private:
  static double power(const SlidingOutputs& o) noexcept { return o.drive_power + o.load_power - o.damping_power; }
  static double absolute_power(const SlidingOutputs& o) noexcept {
    return std::abs(o.drive_power) + std::abs(o.load_power) + std::abs(o.damping_power);
  }
  bool started_ = false, audited_ = false, every_state_ = true;
  double max_step_defect_ = 0.0;
  double E_ = 0.0, W_ = 0.0, W_num_ = 0.0, W_abs_ = 0.0, W_midpoint_ = 0.0, W_trapezoid_ = 0.0, P_prev_ = 0.0, P_abs_prev_ = 0.0, t_prev_ = 0.0;
};

}  // namespace slidebeam
