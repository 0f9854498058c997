#pragma once
// Runs a parsed case and produces its result table. Rows are handed to `on_row` as soon
// as a state has converged (the CLI writes them to the CSV immediately).
#include <functional>
#include <sstream>
#include <string>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/frame/energy_balance.hpp"
#include "slidebeam/frame/frame_dynamics.hpp"
#include "slidebeam/io/case_file.hpp"
#include "slidebeam/io/result_table.hpp"
#include "slidebeam/solvers/arc_length.hpp"
#include "slidebeam/solvers/time_integration.hpp"
#include "slidebeam/io/ida_backend.hpp"
#include "slidebeam/fem/element_forces.hpp"
#include "slidebeam/fem/nodal_shape.hpp"

namespace slidebeam::io {

/// A case's result: the table of converged states and how the run ended.
struct RunOutcome : RunStatus {
  ResultTable table;
};

inline std::vector<std::string> result_columns(const GalerkinCase& c) { return galerkin_columns(c); }
inline std::vector<std::string> result_columns(const SlidingCase& c) { return sliding_columns(c); }
inline std::vector<std::string> result_columns(const Frame3DCase& c) { return frame3d_columns(c); }
namespace detail {
/// [output] reactions: r<node>_f1, r<node>_f2, r<node>_moment of every supported node.
inline void append_reaction_columns(const FrameCase& c, std::vector<std::string>& cols) {
  if (!c.reactions) return;
  for (int n : c.supported_nodes())
    for (const char* d : {"f1", "f2", "moment"}) cols.push_back("r" + std::to_string(n) + "_" + d);
}
/// The values of those columns at a state (BeamSystem2D::support_reactions, full length).
inline void append_reactions(const FrameCase& c, const DofMap& dofs, const Eigen::VectorXd& reactions, std::vector<double>& row) {
  for (int n : c.supported_nodes())
    for (int d = 0; d < 3; ++d) row.push_back(reactions[dofs.index(n, d)]);
}
}  // namespace detail

inline std::vector<std::string> result_columns(const FrameCase& c) {
  if (c.dynamic) {
    std::vector<std::string> cols = {"t",      "tip_u1", "tip_u2", "tip_theta", "tip_v1", "tip_v2", "tip_vtheta", "tip_a1", "tip_a2",
                                     "tip_atheta", "kinetic_energy", "strain_energy", "external_work", "damping_work", "iterations"};
    for (int n : c.record_nodes)
      for (const char* d : {"u1", "u2", "theta"}) cols.push_back("n" + std::to_string(n) + "_" + d);
    detail::append_reaction_columns(c, cols);
    if (c.dyn.adaptive.enabled) {  // analysis.adaptive only: the fixed-step columns stay as they were
      cols.push_back("dt");     // the step that reached the row (0 in the first row)
      cols.push_back("steps");  // accepted steps so far
    }
    return cols;
  }
  std::vector<std::string> cols = {"load_factor", "tip_u1", "tip_u2", "tip_theta", "iterations"};
  for (int n : c.record_nodes)
    for (const char* d : {"u1", "u2", "theta"}) cols.push_back("n" + std::to_string(n) + "_" + d);
  detail::append_reaction_columns(c, cols);
  return cols;
}
/// Column names of a case's rows, in order.
inline std::vector<std::string> result_columns(const CaseSpec& c) {
  return std::visit([](const auto& model) { return result_columns(model); }, c.model);
}

/// Free-DOF vector from nodal values; a value on a support is an input error.
inline Eigen::VectorXd initial_vector(const BeamSystem2D& system, const std::vector<InitialValue>& values, const char* what) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(system.size());
  for (const auto& iv : values) {
    const int eq = system.dofs().equation(system.dofs().index(iv.node, iv.dof));
    if (eq < 0)
      throw InputError(std::string("initial.") + what, "node " + std::to_string(iv.node) + " " + dof2d_name(iv.dof) +
                                                           " is prescribed (a support or an eliminated rotation): it cannot have an initial " + what);
    x[eq] = iv.value;
  }
  return x;
}

/// A dynamic frame needs mass on every free DOF (the integrators solve M a0 = -R at the
/// start): a free DOF whose row of M is zero is an input error found before the run,
/// naming the node, the DOF and what gives it mass.
inline void require_mass_on_free_dofs(BeamSystem2D& system, const FrameCase& c, const Eigen::VectorXd& u0) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  Eigen::VectorXd R(system.size());
  ResidualSystem::Matrix M = system.make_jacobian();
  system.evaluate(c.dyn.settings.t_start, u0, zero, zero, true, JacobianCoefficients{0.0, 0.0, 1.0}, &R, &M);
  Eigen::VectorXd row_size = Eigen::VectorXd::Zero(system.size());
  for (int k = 0; k < M.outerSize(); ++k)
    for (ResidualSystem::Matrix::InnerIterator it(M, k); it; ++it) row_size[it.row()] += std::abs(it.value());
  for (int eq = 0; eq < system.size(); ++eq) {
    if (row_size[eq] > 0.0) continue;
    const int g = system.dofs().global_of_equation(eq);
    const int node = g / 3, dof = g % 3;
    const std::string where = "node " + std::to_string(node) + " " + dof2d_name(dof);
    const std::string fix = dof == THETA ? "rotary inertia (mass.rotary_inertia = true, or a [[point_masses]] rotary_inertia), or fix it in [[supports]]"
                                         : "a density (material.rho > 0, trusses[i].rho > 0), a [[point_masses]] entry at the node, or fix it in [[supports]]";
    throw InputError(c.section.rho == 0.0 ? "material.rho" : "mass",
                     (c.section.rho == 0.0 ? std::string("is 0 and ") : std::string()) + "the free DOF " + where +
                         " has no mass, which a dynamic analysis needs: give it " + fix);
  }
}

/// Dynamic run: time history with energies and the work of external and damping forces,
/// accumulated every step (trapezoidal in time), recorded every `record_every` steps.
/// Fills `out` as it goes, so that the rows survive an AnalysisError (see run_case).
inline void run_dynamic_case_into(const FrameCase& c, RunOutcome& out, const std::function<void(const std::vector<std::string>&)>& on_header,
                                  const std::function<void(const std::vector<double>&)>& on_row, const ShapeObserver& on_shape = {},
                                  const ForcesObserver& on_forces = {}) {
  out.table.columns = result_columns(c);
  if (on_header) on_header(out.table.columns);
  BeamSystem2D system(build_model(c));
  throw_if_cancel_requested();
  const DofMap& dofs = system.dofs();
  const Eigen::VectorXd u0 = initial_vector(system, c.dyn.initial_displacement, "displacement");
  const Eigen::VectorXd v0 = initial_vector(system, c.dyn.initial_velocity, "velocity");
  require_mass_on_free_dofs(system, c, u0);
  TimeIntegrationSettings s = c.dyn.settings;
  s.record_every = 1;
  s.store_states = false;
  FrameEnergyBalance balance(system);
  BalanceMonitor monitor(c.dyn.balance);
  Eigen::VectorXd full_u, full_v, full_a;
  NodalShape2D shape;  // [output] shape: filled at the written rows only
  ElementForces2D forces;  // [output] forces: likewise
  bool first = true;
  double t_prev = s.t_start, h_last = 0.0;
  long accepted = 0;
  auto observer = [&](const DynamicState& st) {
    balance.add(st);
    if (!first && st.t != t_prev) {
      h_last = st.t - t_prev;
      ++accepted;
    }
    t_prev = st.t;
    const bool last = st.t >= s.t_end - 1e-12 * s.dt;
    // Adaptive runs: every accepted step comes here (the work integrals use it), step = -1
    // between output times (solvers/adaptive_time_integration.hpp).
    if (first || last || (st.step >= 0 && st.step % c.record_every == 0)) {
      full_u = system.expand(st.u);
      full_v = system.expand(st.v);
      full_a = system.expand(st.a);
      const int tip = dofs.index(c.tip_node, 0);
      std::vector<double> row = {st.t,
                                 full_u[tip],
                                 full_u[tip + 1],
                                 full_u[tip + 2],
                                 full_v[tip],
                                 full_v[tip + 1],
                                 full_v[tip + 2],
                                 full_a[tip],
                                 full_a[tip + 1],
                                 full_a[tip + 2],
                                 system.kinetic_energy(st.u, st.v),
                                 system.strain_energy(st.u),
                                 balance.external_work(),
                                 balance.damping_work(),
                                 static_cast<double>(st.iterations)};
      for (int n : c.record_nodes)
        for (int d = 0; d < 3; ++d) row.push_back(full_u[dofs.index(n, d)]);
      if (c.reactions) detail::append_reactions(c, dofs, system.support_reactions(st.t, st.u, st.v, st.a, true), row);
      if (c.dyn.adaptive.enabled) {
        row.push_back(h_last);
        row.push_back(static_cast<double>(accepted));
      }
      out.table.add(row);
      if (on_row) on_row(row);
      if (c.shape && on_shape) {
        system.nodal_shape(st.t, full_u, shape);
        on_shape(shape);
      }
      if (c.forces && on_forces) {
        system.element_forces(st.t, full_u, forces);
        on_forces(forces);
      }
      // T + U, W_ext - W_damp: the row's own columns (a violation stops after writing it).
      // Not with IDA (docs/integrators.md): its work columns are the trapezoidal rule on the
      // output grid, too coarse a quadrature for the test (a step load with dt = 0.5 s
      // "created" 14 % of the energy scale).
      if (!c.dyn.ida.enabled) monitor.energy(st.t, row[10] + row[11], row[12] - row[13], balance.absolute_work());
    }
    first = false;
  };
  // integrator = "ida": the observer sees the output grid k dt (st.step = k) and the work
  // integrals use it (trapezoidal, as with the fixed-step schemes' steps).
  DynamicResult r;
  if (c.dyn.ida.enabled) {
    IdaCaseSettings ida = c.dyn.ida;  // IDA stops and restarts where a load history jumps or kinks
    for (const auto& l : c.loads) ida.add_breakpoints(l.history);
    if (c.dyn.gravity.squaredNorm() > 0.0) ida.add_breakpoints(c.dyn.gravity_history);
    r = run_ida_backend(system, ida, s, 1, u0, v0, observer);
  } else {
    AdaptiveStepSettings adaptive = c.dyn.adaptive;
    adaptive.output_every = c.record_every;  // rows on t_start + k every dt, no interpolation
    r = run_frame_dynamics(system, s, u0, v0, observer, [&](double, const StepBalance& b) { balance.add_step(b); }, adaptive);
  }
  out.status() = r.status();
  out.warnings = monitor.warnings();
}

inline RunOutcome run_dynamic_case(const FrameCase& c, const std::function<void(const std::vector<std::string>&)>& on_header,
                                   const std::function<void(const std::vector<double>&)>& on_row, const ShapeObserver& on_shape = {},
                                   const ForcesObserver& on_forces = {}) {
  RunOutcome out;
  run_dynamic_case_into(c, out, on_header, on_row, on_shape, on_forces);
  return out;
}

namespace detail {
// A solver or element that throws AnalysisError (a singular mass matrix, an element that
// inverts on commit) ends the run like a failed step: a message naming where, and the
// rows streamed so far (CLI exit 3, Python AnalysisError with .partial), not an internal error.
inline void stopped_by(RunOutcome& out, const AnalysisError& e) {
  const ResultTable& t = out.table;
  const bool time_history = !t.columns.empty() && t.columns[0] == "t";
  stop_on_error(out, e, kept_states(t.row_count, time_history, t.empty() ? 0.0 : t.last_row[0]));
  out.interrupted = cancel_requested();  // a signal seen while the model was set up (Cancelled)
}
}  // namespace detail

/// A static or dynamic run of a planar frame case; with [output] shape = true each row's
/// nodal shape reaches `on_shape` right after the row, with [output] forces = true its
/// element forces reach `on_forces`.
inline RunOutcome run_frame_case(const FrameCase& c, const std::function<void(const std::vector<std::string>&)>& on_header,
                                 const std::function<void(const std::vector<double>&)>& on_row, bool keep_rows = true,
                                 const ShapeObserver& on_shape = {}, const ForcesObserver& on_forces = {}) {
  RunOutcome out;
  out.table.keep_rows = keep_rows;
  try {
    if (c.dynamic) {
      run_dynamic_case_into(c, out, on_header, on_row, on_shape, on_forces);
      return out;
    }
    out.table.columns = result_columns(c);
    if (on_header) on_header(out.table.columns);
    const Model2D model = build_model(c);
    throw_if_cancel_requested();
    BeamSystem2D system(model);
    throw_if_cancel_requested();
    const DofMap& dofs = system.dofs();
    double load_norm = 0.0;
    for (const auto& l : c.loads) load_norm += l.fx * l.fx + l.fy * l.fy + l.moment * l.moment;
    load_norm = std::sqrt(load_norm);
    Eigen::VectorXd full;
    NodalShape2D shape;  // [output] shape: filled at the written rows only
    ElementForces2D forces;  // [output] forces: likewise
    auto record = [&](const StaticStep& s) {
      full = system.expand(s.u);
      std::vector<double> row = {s.load_factor, full[dofs.index(c.tip_node, U1)], full[dofs.index(c.tip_node, U2)],
                                 full[dofs.index(c.tip_node, THETA)], static_cast<double>(s.iterations)};
      for (int n : c.record_nodes)
        for (int d = 0; d < 3; ++d) row.push_back(full[dofs.index(n, d)]);
      if (c.reactions) {
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
        detail::append_reactions(c, dofs, system.support_reactions(s.load_factor, s.u, zero, zero, false), row);
      }
      out.table.add(row);
      if (on_row) on_row(row);
      if (c.shape && on_shape) {
        system.nodal_shape(s.load_factor, full, shape);
        on_shape(shape);
      }
      if (c.forces && on_forces) {
        system.element_forces(s.load_factor, full, forces);
        on_forces(forces);
      }
    };
    StaticSettings settings = c.analysis;
    settings.store_states = false;  // the rows are the record
    const StaticResult res = settings.control == StaticControl::ArcLength
                                 ? solve_arc_length(system, settings, record)
                                 : solve_static(system, settings, record, [&](double l) { return std::abs(l) * load_norm; });
    out.status() = res.status();
  } catch (const AnalysisError& e) {
    detail::stopped_by(out, e);
  }
  return out;
}

namespace detail {
/// A model runner's run as an outcome; an AnalysisError before the first step (a failed
/// preload, a singular start) ends it like a failed step, with the rows so far.
template <class Model, class Runner>
RunOutcome model_run(const Model& m, Runner&& runner, const std::function<void(const std::vector<std::string>&)>& on_header,
                     const std::function<void(const std::vector<double>&)>& on_row, bool keep_rows) {
  RunOutcome out;
  out.table.keep_rows = keep_rows;
  try {
    out.status() = runner(m, out.table, on_header, on_row);
  } catch (const AnalysisError& e) {
    stopped_by(out, e);
  }
  return out;
}
}  // namespace detail

/// Runs a parsed case: rows reach `on_row` as soon as a state has converged. With
/// keep_rows = false the outcome's table only counts them and holds the last (memory
/// independent of the run length; the CLI streams the rows to its CSV). Planar frame and
/// sliding cases with [output] shape = true hand each row's nodal shape to `on_shape`
/// right after the row (case_wants_shape), and with [output] forces = true the element
/// forces to `on_forces` (case_wants_forces).
inline RunOutcome run_case(const CaseSpec& c, const std::function<void(const std::vector<std::string>&)>& on_header = {},
                           const std::function<void(const std::vector<double>&)>& on_row = {}, bool keep_rows = true,
                           const ShapeObserver& on_shape = {}, const ForcesObserver& on_forces = {}) {
  const auto sliding = [&](const SlidingCase& m, ResultTable& table, const std::function<void(const std::vector<std::string>&)>& header,
                           const std::function<void(const std::vector<double>&)>& row) {
    return run_sliding_case(m, table, header, row, on_shape, on_forces);
  };
  return std::visit(overloaded{[&](const FrameCase& m) { return run_frame_case(m, on_header, on_row, keep_rows, on_shape, on_forces); },
                               [&](const GalerkinCase& m) { return detail::model_run(m, run_galerkin_case, on_header, on_row, keep_rows); },
                               [&](const SlidingCase& m) { return detail::model_run(m, sliding, on_header, on_row, keep_rows); },
                               [&](const Frame3DCase& m) { return detail::model_run(m, run_frame3d_case, on_header, on_row, keep_rows); }},
                    c.model);
}

/// Whether a case records the nodal shape ([output] shape = true; planar frames and sliding beams).
inline bool case_wants_shape(const CaseSpec& c) {
  return std::visit(overloaded{[](const FrameCase& m) { return m.shape; }, [](const SlidingCase& m) { return m.shape; },
                               [](const auto&) { return false; }},
                    c.model);
}

/// Whether a case records the element forces ([output] forces = true; planar frames and sliding beams).
inline bool case_wants_forces(const CaseSpec& c) {
  return std::visit(overloaded{[](const FrameCase& m) { return m.forces; }, [](const SlidingCase& m) { return m.forces; },
                               [](const auto&) { return false; }},
                    c.model);
}

}  // namespace slidebeam::io
