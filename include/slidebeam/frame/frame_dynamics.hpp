#pragma once
// One entry for the fixed-step dynamics of a planar frame: Newmark and generalized-alpha
// through TimeIntegrator, "energy-conserving" through EnergyConservingIntegrator on the
// system's discrete-step seam (the CLI, the case runner and the Python module all call it);
// with `adaptive.enabled`, Newmark and generalized-alpha with adaptive steps through
// AdaptiveTimeIntegrator (solvers/adaptive_time_integration.hpp).
#include <Eigen/Core>
#include <functional>

#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/adaptive_time_integration.hpp"
#include "slidebeam/solvers/energy_conserving.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam {

/// `audit` (optional) sees every accepted step's energy audit of the energy-conserving
/// scheme (the other schemes have none). With `adaptive.enabled` the observer sees every
/// accepted step, on the output grid with step = k adaptive.output_every, between output
/// times with step = -1 (solvers/adaptive_time_integration.hpp).
inline DynamicResult run_frame_dynamics(BeamSystem2D& system, const TimeIntegrationSettings& s, const Eigen::VectorXd& u0,
                                        const Eigen::VectorXd& v0, const std::function<void(const DynamicState&)>& observer,
                                        const std::function<void(double, const StepBalance&)>& audit = {},
                                        const AdaptiveStepSettings& adaptive = {}) {
  if (adaptive.enabled) return AdaptiveTimeIntegrator(system, s, adaptive).run(u0, v0, observer);
  if (s.scheme == TimeScheme::EnergyConserving) {
    EnergyConservingIntegrator ec(system, energy_conserving_settings(s));
    return ec.run(u0, v0, observer, audit);
  }
  return TimeIntegrator(system, s).run(u0, v0, observer);
}

}  // namespace slidebeam
