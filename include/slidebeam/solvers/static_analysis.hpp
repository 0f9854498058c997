#pragma once
// Load-control static analysis (dissertation section 2.1.1.6): the reference loads are
// scaled by the load factor lambda, applied in equal increments, each brought to
// equilibrium by full or modified Newton-Raphson. A failed increment is cut back
// (halved) up to `max_cutbacks` times; if it still fails the analysis stops with a
// message naming the increment and the load factor, and every converged state is kept.
// A converged increment that points against its own tangent predictor has jumped to
// another equilibrium branch (branch_check); solvers/arc_length.hpp follows a path through
// limit points instead (control = ArcLength).
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/base/error.hpp"
#include "slidebeam/linalg/linear_solver.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/solvers/newton.hpp"
#include "slidebeam/solvers/run_status.hpp"

namespace slidebeam {

/// How the load factor advances: equal increments (load control, 2.1.1.6), or by the arc
/// length of the path in (u, lambda) (Crisfield's cylindrical arc-length method,
/// solvers/arc_length.hpp), which passes limit points and snap-backs.
enum class StaticControl { Load, ArcLength };

struct StaticSettings {
  StaticControl control = StaticControl::Load;
  int increments = 10;             ///< equal load increments from 0 to final_load_factor
  double final_load_factor = 1.0;  ///< lambda at the end of the analysis
  NewtonSettings newton{};
  /// Halvings of a failing increment before giving up: on by default, so that a fine mesh
  /// or a stiff path does not fail where a smaller step converges (a run that converges
  /// is unchanged; 10: down to 1/1024 of an increment).
  int max_cutbacks = 10;
  /// Assemble the tangent straight into the band LDL^T storage when the solver takes that
  /// path and the system supports it (ResidualSystem::evaluate_band), as the time
  /// integrator does; false: always the sparse tangent and its copy. The same numbers.
  bool band_assembly = true;
  /// Keep every converged state in StaticResult::steps; false: on_step alone sees them
  /// (memory independent of the number of increments, as the case runner streams rows).
  bool store_states = true;
  /// A failed increment of full Newton is tried once more with the energy line search
  /// before it is cut back (when newton.line_search is off): a run that converges is
  /// unchanged, a fine mesh whose first iterates diverge (16 000 elements:
  /// docs/reliability.md) is rescued. (Modified Newton fails by slow contraction, not
  /// divergence; searched, it stops 1e-5 away: static_cantilever.test.cpp.)
  bool line_search_retry = true;
  /// Load control: a converged increment u1 - u0 with (u1 - u0) . du_pred < 0, du_pred the
  /// first Newton step (the tangent's prediction of the increment), has jumped branches
  /// (e.g. to the mirror image of a bifurcation, against the imperfection): it is cut back
  /// like a failed increment; with no cutback left the state is kept with a warning.
  bool branch_check = true;
  /// Arc-length control: the arc length of the first step in the free DOFs' units (0: the
  /// length of the tangent predictor of the first load increment, final_load_factor /
  /// increments); later steps adapt to Newton's iteration count (x1/2 to x2 per step, never
  /// below 2^-max_cutbacks times the first).
  double arc_length = 0.0;
  /// Arc-length control: steps allowed before the final load factor must be reached
  /// (0: 100 x increments).
  int max_steps = 0;
};

/// One converged equilibrium state.
struct StaticStep {
  int increment = 0;        ///< 1-based increment number (a cut-back sub-step keeps its increment's number)
  double load_factor = 0.0;
  int iterations = 0;
  Eigen::VectorXd u;        ///< free-DOF displacement vector
};

struct StaticResult : RunStatus {
  std::vector<StaticStep> steps;  ///< converged states, the first is the unloaded state (if StaticSettings::store_states)
  bool band_assembly = false;     ///< the tangent went straight into the band storage (StaticSettings::band_assembly)
  int converged_states = 0;       ///< converged states, the unloaded one included, stored or not
  int iterations = 0;             ///< Newton iterations of the converged states
  int total_iterations() const { return iterations; }
};

inline void validate(const StaticSettings& s) {
  if (s.increments < 1) throw InputError("analysis.increments", "must be >= 1, got " + std::to_string(s.increments));
  require_finite("analysis.load_factor", s.final_load_factor);
  if (s.newton.max_iterations < 1)
    throw InputError("analysis.max_iterations", "must be >= 1, got " + std::to_string(s.newton.max_iterations));
  require_positive("analysis.energy_tolerance", s.newton.energy_tolerance);
  require_positive("analysis.residual_tolerance", s.newton.residual_tolerance);
  if (s.max_cutbacks < 0 || s.max_cutbacks > 30)
    throw InputError("analysis.max_cutbacks", "must be in 0..30, got " + std::to_string(s.max_cutbacks));
  if (!(s.arc_length >= 0.0) || !std::isfinite(s.arc_length))
    throw InputError("analysis.arc_length", "must be a finite number > 0 (or 0: from the first increment), got " + detail::format_value(s.arc_length));
  if (s.max_steps < 0) throw InputError("analysis.max_steps", "must be >= 1 (or 0: 100 x increments), got " + std::to_string(s.max_steps));
  if (s.control == StaticControl::ArcLength && s.final_load_factor == 0.0)
    throw InputError("analysis.load_factor", "must not be 0 with control = \"arc-length\" (the path's target)");
}

/// Runs the load-control analysis. `external(lambda, F)` gives the external load vector
/// (used for the residual guard's scale); `on_step` is called after every converged
/// state (e.g. to write a CSV row immediately).
inline StaticResult solve_static(ResidualSystem& system, const StaticSettings& settings,
                                 const std::function<void(const StaticStep&)>& on_step = {},
                                 const std::function<double(double)>& load_scale = {}) {
  validate(settings);
  StaticResult result;
  const int n = system.size();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), u_trial(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  ResidualSystem::Matrix J = system.make_jacobian();
  LinearSolver solver(system.symmetric() ? LinearSolverKind::SymmetricLDLT : LinearSolverKind::GeneralLU);
  NewtonWorkspace ws;
  Eigen::VectorXd predictor(n), increment(n);
  if (settings.branch_check) ws.first_step = &predictor;
  // The band LDL^T storage the tangent is assembled into, if any.
  double* band = settings.band_assembly ? enable_band_assembly(solver, system, J) : nullptr;
  result.band_assembly = band != nullptr;

  auto keep = [&](StaticStep&& st) {
    ++result.converged_states;
    result.iterations += st.iterations;
    if (on_step) on_step(st);
    if (settings.store_states) result.steps.push_back(std::move(st));
  };
  StaticStep start;
  start.u = u;
  keep(std::move(start));

  const double d_lambda = settings.final_load_factor / settings.increments;
  double lambda = 0.0;
  for (int inc = 1; inc <= settings.increments; ++inc) {
    const double target = settings.final_load_factor * static_cast<double>(inc) / settings.increments;
    double step = d_lambda;
    int cutbacks = 0;
    NewtonSettings newton = settings.newton;
    while (true) {
      if (cancel_requested()) {
        std::ostringstream os;
        os.precision(10);
        os << "static analysis interrupted at load factor " << lambda << " (increment " << inc << " of " << settings.increments
           << "); " << result.converged_states - 1 << " converged states kept";
        result.message = os.str();
        result.interrupted = true;
        return result;
      }
      const double trial = (std::abs(target - lambda) <= std::abs(step) * (1 + 1e-12)) ? target : lambda + step;
      u_trial = u;
      auto evaluate = [&](const Eigen::VectorXd& x, Eigen::VectorXd* R, ResidualSystem::Matrix* Jm) {
        const JacobianCoefficients c{1.0, 0.0, 0.0};
        if (Jm && band)
          system.evaluate_band(trial, x, zero, zero, false, c, R, band);  // J itself is not written
        else
          system.evaluate(trial, x, zero, zero, false, c, R, Jm);
      };
      double scale = load_scale ? load_scale(trial) : 0.0;
      if (!(scale > 0.0)) scale = 1.0;
      predictor.setZero();
      const NewtonReport rep = newton_solve(evaluate, u_trial, J, solver, newton, scale, ws);
      if (rep.converged && settings.branch_check) {
        increment = u_trial - u;
        const double along = predictor.dot(increment), norms = predictor.norm() * increment.norm();
        if (along < 0.0 && norms > 0.0) {
          if (cutbacks < settings.max_cutbacks) {
            ++cutbacks;
            step *= 0.5;
            continue;
          }
          std::ostringstream os;
          os.precision(6);
          os << "static analysis: the increment to load factor " << trial << " (increment " << inc << " of " << settings.increments
             << ") converged on another equilibrium branch: its displacement points against the tangent's prediction (cosine "
             << along / norms << "; e.g. the mirror image of a bifurcation, against the imperfection)";
          if (settings.max_cutbacks > 0) os << ", also after " << cutbacks << " cutbacks";
          os << "; the state is kept. Use more increments or analysis.control = \"arc-length\"";
          result.warnings.push_back(os.str());
        }
      }
      if (rep.converged) {
        newton.line_search = settings.newton.line_search;  // the next sub-step as configured
        u = u_trial;
        lambda = trial;
        system.commit_state(lambda, u, zero, zero);
        StaticStep st;
        st.increment = inc;
        st.load_factor = lambda;
        st.iterations = rep.iterations;
        st.u = u;
        keep(std::move(st));
        if (lambda == target) break;
        continue;  // a cut-back sub-step: keep the reduced step until the target
      }
      if (cancel_requested()) continue;  // Newton stopped for a signal: reported at the loop's head
      if (settings.line_search_retry && !newton.line_search && newton.method == NewtonMethod::Full) {
        newton.line_search = true;
        continue;
      }
      newton.line_search = settings.newton.line_search;
      if (cutbacks < settings.max_cutbacks) {
        ++cutbacks;
        step *= 0.5;
        continue;
      }
      std::ostringstream os;
      os.precision(10);
      os << "static analysis stopped at increment " << inc << " of " << settings.increments << ": Newton failed going from load factor "
         << lambda << " to " << trial << " (" << rep.reason << ")";
      if (settings.max_cutbacks > 0) os << " after " << cutbacks << " cutbacks";
      os << "; " << result.converged_states - 1 << " converged states kept, the last at load factor " << lambda;
      result.message = os.str();
      return result;
    }
  }
  result.completed = true;
  return result;
}

}  // namespace slidebeam
