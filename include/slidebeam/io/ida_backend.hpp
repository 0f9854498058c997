#pragma once
// How the case runners reach SUNDIALS IDA without depending on it: a slot holding the
// IDA run function, empty unless a program registers it (io/case_ida.hpp:
// register_ida_backend(), called once from the CLI's, the Python module's and the tests'
// main translation unit when the CMake target slidebeam::ida is linked). Every inline
// function of io/ is therefore the same in every translation unit, whatever the build
// (no SLIDEBEAM_HAVE_IDA #if in the library), and io/ needs no SUNDIALS headers.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/load_history.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam::io {

/// [analysis] integrator = "ida": SUNDIALS IDA (variable-order BDF, docs/ida.md) instead of
/// the fixed-step TimeIntegrator; dt is then the output interval (IDA picks its own steps).
struct IdaCaseSettings {
  bool enabled = false;
  double rtol = 1e-6, atol = 1e-9;  ///< IDA's local error test (atol on every u and v component)
  int max_order = 5;                ///< BDF order 1..5 (1, 2: A-stable, dissipative)
  long max_steps = 1000000;         ///< internal IDA steps allowed over the whole run
  /// Where the case's load histories jump or kink ([[loads]], [gravity]: LoadHistory::breakpoints);
  /// filled by the case runners, IDA stops and restarts there (IdaSettings::breakpoints).
  std::vector<double> breakpoints;

  void add_breakpoints(const LoadHistory& h) {
    const std::vector<double> b = h.breakpoints();
    breakpoints.insert(breakpoints.end(), b.begin(), b.end());
  }
};

/// Integrates `sys` with IDA from (u0, v0) over the span of `time` (dt = output interval);
/// `observer` sees the initial state, every `every`-th output, the last one and, after a
/// failure, the state IDA reached past the last output.
using IdaRunFunction = DynamicResult (*)(ResidualSystem& sys, const IdaCaseSettings& ida, const TimeIntegrationSettings& time,
                                         int every, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                         const std::function<void(const DynamicState&)>& observer);

inline IdaRunFunction& ida_backend_slot() noexcept {
  static IdaRunFunction run = nullptr;
  return run;
}

/// True when this program can run integrator = "ida" (its main registered the backend).
inline bool case_ida_available() noexcept { return ida_backend_slot() != nullptr; }

inline DynamicResult run_ida_backend(ResidualSystem& sys, const IdaCaseSettings& ida, const TimeIntegrationSettings& time, int every,
                                     const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                     const std::function<void(const DynamicState&)>& observer) {
  if (!case_ida_available()) throw InputError("analysis.integrator", "\"ida\" needs SUNDIALS IDA, and this build has no SUNDIALS IDA");
  return ida_backend_slot()(sys, ida, time, every, u0, v0, observer);
}

}  // namespace slidebeam::io
