#pragma once
// The IDA backend of the case runners (io/ida_backend.hpp): the IDA settings from a case's
// keys and a run whose observer sees the output grid t_start + k dt thinned like
// TimeIntegrator's record_every. IDA is adaptive: dt is only the output interval (each
// output time is an IDA stop time, so rows are computed steps, not interpolants).
// Needs SUNDIALS (CMake target slidebeam::ida). A program that links it calls
// register_ida_backend() once from its main translation unit.
#include <cmath>
#include <functional>

#include "slidebeam/io/ida_backend.hpp"
#include "slidebeam/solvers/ida.hpp"

namespace slidebeam::io {

inline IdaSettings ida_settings(const IdaCaseSettings& c, const TimeIntegrationSettings& s) {
  IdaSettings is;
  is.rtol = c.rtol;
  is.atol = c.atol;
  is.max_order = c.max_order;
  is.max_steps = c.max_steps;
  is.dt_out = s.dt;
  is.t_start = s.t_start;
  is.t_end = s.t_end;
  is.breakpoints = c.breakpoints;
  return is;
}

/// Integrates with IDA; `observer` sees the initial state, every `every`-th output, the last
/// one (t_end) and, after a failure, the state IDA reached past the last output.
inline DynamicResult run_ida(ResidualSystem& sys, const IdaSettings& s, int every, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                             const std::function<void(const DynamicState&)>& observer) {
  IdaIntegrator ida(sys, s);
  return ida.run(u0, v0, [&](const DynamicState& st) {
    if (!observer) return;
    const bool last = st.t >= s.t_end - 1e-12 * s.dt_out;
    const bool on_grid = std::abs(st.t - (s.t_start + st.step * s.dt_out)) <= 1e-9 * s.dt_out;
    if (st.step == 0 || last || !on_grid || st.step % every == 0) observer(st);
  });
}

inline DynamicResult run_ida_case_backend(ResidualSystem& sys, const IdaCaseSettings& ida, const TimeIntegrationSettings& time, int every,
                                          const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                          const std::function<void(const DynamicState&)>& observer) {
  return run_ida(sys, ida_settings(ida, time), every, u0, v0, observer);
}

/// Makes integrator = "ida" available to the case runners of this program.
inline void register_ida_backend() noexcept { ida_backend_slot() = &run_ida_case_backend; }

}  // namespace slidebeam::io
