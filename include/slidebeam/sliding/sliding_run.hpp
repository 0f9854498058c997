#pragma once
// Running a sliding beam in time: initial conditions (at rest, or the static deflection
// under a tip load released at t_start, section 6.3), time integration with any of the
// residual-form integrators, and the outputs of every recorded step for an observer.
//
// Initial velocity conventions (the nodes of the variable-domain mesh are not material
// points, so "at rest" needs saying):
//  * Mesh: the nodal DOF rates are zero: the displacements at the moving mesh points s_k(t)
//    stay put, i.e. the deflected shape is held at fixed S = s/L and stretches with the mesh
//    while the material streams along it with V (what a fixed-number-of-elements code gets
//    from zero initial rates, and the Galerkin model's dq/dt = 0; the default).
//  * Material: the material does not deform at t_start: du/dt|_s = -V du/ds, every material
//    point moves with V J1 (the shape is carried along J1). The nodal DOF u_k = u(s_k(t), t)
//    then has du_k/dt = -(V - ds_k/dt) du/ds = -V (1 - k/n) du/ds; du/ds at the nodes by
//    central differences on the mesh (one-sided at the tip, where the rate is zero anyway).
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/sliding/energy_balance.hpp"
#include "slidebeam/sliding/preload.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/solvers/energy_conserving.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam {

enum class InitialVelocity { Mesh, Material };

struct SlidingInitialCondition {
  bool static_preload = false;   ///< start from the static deflection under `preload`, released at t_start
  SlidingTipLoad preload{};      ///< f1, f2, moment (its history is ignored)
  Eigen::VectorXd preload_state; ///< that deflection when already solved (find_tip_preload); empty: solved here
  Eigen::VectorXd displacement;  ///< without a preload: a given initial state (free DOFs), e.g. a mode shape; empty: straight
  int preload_increments = 10;
  InitialVelocity velocity = InitialVelocity::Mesh;
};

struct SlidingRunSettings {
  TimeIntegrationSettings time{};
  SlidingInitialCondition initial{};
};

struct SlidingRunOutcome {
  DynamicResult result;  ///< states are not stored (they are streamed to the observer)
  double preload_tip_deflection = 0.0;
};

/// A converged state of a sliding run with its outputs (energies, drive force, tip).
using SlidingObserver = std::function<void(const DynamicState&, const SlidingOutputs&)>;

/// Channel geometry for global output: exit point and the angle of J1 from the global x axis.
struct ChannelPlacement {
  Eigen::Vector2d exit = Eigen::Vector2d::Zero();
  double angle = 0.0;  ///< [rad]

  /// Global position of the tip (the tip material point at s = L in the channel frame).
  Eigen::Vector2d tip_position(const SlidingOutputs& o) const {
    const double ca = std::cos(angle), sa = std::sin(angle);
    const double x = o.L + o.tip_u1, y = o.tip_u2;
    return {exit.x() + ca * x - sa * y, exit.y() + sa * x + ca * y};
  }
  /// The global x, y of a channel-frame shape (SlidingBeamSystem::nodal_shape), placed as
  /// tip_position places the tip: x = exit + R(angle) (x1, x2).
  void place(NodalShape2D& shape) const {
    const double ca = std::cos(angle), sa = std::sin(angle);
    for (int k = 0; k < shape.nodes(); ++k) {
      shape.x[k] = exit.x() + ca * shape.x1[k] - sa * shape.x2[k];
      shape.y[k] = exit.y() + sa * shape.x1[k] + ca * shape.x2[k];
    }
  }
};

/// Another integrator for run_sliding: (u0, v0, observer) -> result, e.g. SUNDIALS IDA
/// (io/case_ida.hpp); empty: TimeIntegrator with rs.time.
using SlidingIntegrate = std::function<DynamicResult(const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                     const std::function<void(const DynamicState&)>&)>;

/// The energy-conserving run of a co-rotational sliding beam, registered by the program
/// (sliding/sliding_step_system.hpp: register_sliding_energy_conserving()); empty until then.
using SlidingEnergyConservingRun = DynamicResult (*)(SlidingBeamSystem<SlidingCorotationalBeam2D>&, const EnergyConservingSettings&,
                                                     const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                     const std::function<void(const DynamicState&)>&,
                                                     const std::function<void(double, const StepBalance&)>&);
inline SlidingEnergyConservingRun& sliding_energy_conserving_slot() noexcept {
  static SlidingEnergyConservingRun run = nullptr;
  return run;
}

namespace detail {
template <class E>
DynamicResult run_sliding_energy_conserving(SlidingBeamSystem<E>& sys, const EnergyConservingSettings& s, const Eigen::VectorXd& u0,
                                            const Eigen::VectorXd& v0, const std::function<void(const DynamicState&)>& observer,
                                            const std::function<void(double, const StepBalance&)>& audit) {
  if constexpr (std::is_same_v<E, SlidingCorotationalBeam2D>) {
    const std::string why = sys.discrete_step_unsupported();
    if (!why.empty()) throw InputError("analysis.integrator", "\"energy-conserving\" is not available for this model: " + why);
    if (!sliding_energy_conserving_slot())
      throw InputError("analysis.integrator", "\"energy-conserving\" for sliding beams is not registered in this program: call "
                                              "slidebeam::register_sliding_energy_conserving() (sliding/sliding_step_system.hpp) once "
                                              "in its main translation unit, as the CLI and the Python module do");
    return sliding_energy_conserving_slot()(sys, s, u0, v0, observer, audit);
  } else {
    (void)s, (void)u0, (void)v0, (void)observer, (void)audit;
    throw InputError("sliding.formulation", "integrator = \"energy-conserving\" needs the consistent co-rotational element (formulation = \"cc\"): " +
                                                sys.discrete_step_unsupported());
  }
}
}  // namespace detail

/// Runs the sliding beam from its initial condition; `on_state` sees every recorded state.
/// With `balance`, every step (not only the recorded ones) is added to that energy account
/// before the recorded states are handed on, so that its work integral has the accuracy of
/// the step (fixed-step integrators; `integrate` must be empty), each step's work at its
/// mid-step state (SlidingEnergyBalance::add).
/// rs.time.scheme = EnergyConserving runs EnergyConservingIntegrator on the system's
/// discrete-step seam; `balance` then takes the step audits (SlidingEnergyBalance::add_step),
/// and each state is handed on one step late with the acceleration (v_{k+1} - v_{k-1}) /
/// (t_{k+1} - t_{k-1}) (one-sided at the two ends), so that the drive-force column, which
/// depends on it, is second-order accurate like the states (the scheme's own (v1 - v0)/h is
/// the acceleration of the mid-step, first order at the step ends).
template <class E>
SlidingRunOutcome run_sliding(SlidingBeamSystem<E>& sys, const SlidingRunSettings& rs, const SlidingObserver& on_state = {},
                              const SlidingIntegrate& integrate = {}, SlidingEnergyBalance* balance = nullptr) {
  validate(rs.time);
  sys.check_motion(rs.time.t_start, rs.time.t_end);
  const int n = sys.size();
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n), v0 = Eigen::VectorXd::Zero(n);
  SlidingRunOutcome out;
  if (rs.initial.static_preload) {
    u0 = rs.initial.preload_state.size() == n
             ? rs.initial.preload_state
             : static_preload_state(sys, rs.time.t_start, rs.initial.preload, rs.initial.preload_increments, rs.time.newton);
    out.preload_tip_deflection = sys.full(u0)[sys.dofs().index(sys.elements(), 1)];
  } else if (rs.initial.displacement.size() > 0) {
    if (rs.initial.displacement.size() != n)
      throw InputError("initial.displacement", "has " + std::to_string(rs.initial.displacement.size()) + " entries, the model " +
                                                   std::to_string(n) + " free DOFs");
    u0 = rs.initial.displacement;
  }
  if (rs.initial.velocity == InitialVelocity::Material) {
    const AxialState st = sys.motion().at(rs.time.t_start);
    const Eigen::VectorXd full = sys.full(u0);
    const auto& d = sys.dofs();
    const int ne = sys.elements();
    const double lo = st.L / ne;
    for (int k = 1; k <= ne; ++k)
      for (int c = 0; c < 3; ++c) {
        const int eq = d.equation(d.index(k, c));
        if (eq < 0) continue;
        const double slope = (k < ne) ? (full[d.index(k + 1, c)] - full[d.index(k - 1, c)]) / (2.0 * lo)
                                      : (full[d.index(k, c)] - full[d.index(k - 1, c)]) / lo;
        v0[eq] = -st.V * (1.0 - static_cast<double>(k) / ne) * slope;  // relative to the moving mesh point
      }
  }
  TimeIntegrationSettings ts = rs.time;
  ts.store_states = false;
  if (ts.scheme == TimeScheme::EnergyConserving && !integrate) {
    const int every = ts.record_every;
    EnergyConservingSettings es = energy_conserving_settings(ts);
    es.record_every = 1;
    es.store_states = false;
    std::vector<StepBalance> pending;  // audits of the steps after the state not yet handed on
    bool have_prev = false, have_before = false;
    DynamicState prev;
    Eigen::VectorXd v_before;
    double t_before = 0.0;
    SlidingOutputs mid;  // the mid-step outputs of the step that ended at `prev` (a cross-check of the audit)
    bool have_mid = false;
    auto emit = [&](DynamicState s, const Eigen::VectorXd& a, bool last) {
      s.a = a;
      const SlidingOutputs o = sys.outputs(s.t, s.u, s.v, s.a);
      if (balance) balance->add(s.t, o, have_mid ? &mid : nullptr);
      if (on_state && (last || s.step % every == 0 || s.t >= ts.t_end - 1e-12 * ts.dt)) on_state(s, o);
    };
    auto each_step = [&](const DynamicState& s) {
      if (have_prev) {
        const bool step = balance && s.t > prev.t;
        SlidingOutputs next_mid;
        if (step) {
          const double h = s.t - prev.t;
          next_mid = sys.outputs(prev.t + 0.5 * h, Eigen::VectorXd(0.5 * (prev.u + s.u)), Eigen::VectorXd(0.5 * (prev.v + s.v)),
                                 Eigen::VectorXd((s.v - prev.v) / h));
        }
        const Eigen::VectorXd a = have_before ? Eigen::VectorXd((s.v - v_before) / (s.t - t_before)) : Eigen::VectorXd((s.v - prev.v) / (s.t - prev.t));
        emit(prev, a, false);
        mid = next_mid;
        have_mid = step;
        v_before = prev.v;
        t_before = prev.t;
        have_before = true;
      }
      if (balance)
        for (const auto& b : pending) balance->add_step(b);
      pending.clear();
      prev = s;
      have_prev = true;
    };
    out.result = detail::run_sliding_energy_conserving(sys, es, u0, v0, each_step, [&](double, const StepBalance& b) { pending.push_back(b); });
    if (have_prev)
      emit(prev, have_before ? Eigen::VectorXd((prev.v - v_before) / (prev.t - t_before)) : Eigen::VectorXd::Zero(n), true);
    return out;
  }
  if (balance && !integrate) {
    const int every = ts.record_every;
    ts.record_every = 1;
    DynamicState last;
    bool last_handed_on = true;
    bool have_prev = false;
    double t_prev = 0.0;
    Eigen::VectorXd u_prev, v_prev;
    auto each_step = [&](const DynamicState& s) {
      // The step's work at its mid-step state (SlidingEnergyBalance: the trapezoid of the end
      // states' drive power rectifies an unresolved axial oscillation into false work); the end
      // state's outputs only where it is handed on (the balance is checked there).
      SlidingOutputs mid;
      const bool step = have_prev && s.t > t_prev;
      if (step) {
        const double h = s.t - t_prev;
        mid = sys.outputs(t_prev + 0.5 * h, Eigen::VectorXd(0.5 * (u_prev + s.u)), Eigen::VectorXd(0.5 * (v_prev + s.v)),
                          Eigen::VectorXd((s.v - v_prev) / h));
      }
      have_prev = true;
      t_prev = s.t;
      u_prev = s.u;
      v_prev = s.v;
      // the thinning of TimeIntegrator's record_every: every k-th grid step and t_end
      last_handed_on = s.step % every == 0 || s.t >= ts.t_end - 1e-12 * ts.dt;
      if (last_handed_on || !step) {
        const SlidingOutputs o = sys.outputs(s.t, s.u, s.v, s.a);
        balance->add(s.t, o, step ? &mid : nullptr);
        if (last_handed_on && on_state) on_state(s, o);
      } else {
        balance->add_step_work(s.t, mid);
      }
      if (!last_handed_on) last = s;
    };
    out.result = TimeIntegrator(sys, ts).run(u0, v0, each_step);
    if (!out.result.completed && !last_handed_on) {  // the last converged state
      const SlidingOutputs o = sys.outputs(last.t, last.u, last.v, last.a);
      balance->set_energy(o);
      if (on_state) on_state(last, o);
    }
    return out;
  }
  auto observer = [&](const DynamicState& s) {
    const SlidingOutputs o = sys.outputs(s.t, s.u, s.v, s.a);
    if (balance) balance->add(s.t, o);
    if (on_state) on_state(s, o);
  };
  out.result = integrate ? integrate(u0, v0, observer) : TimeIntegrator(sys, ts).run(u0, v0, observer);
  return out;
}

}  // namespace slidebeam
