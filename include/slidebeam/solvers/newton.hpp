#pragma once
// Newton-Raphson on a residual R(x) = 0 with a sparse Jacobian, shared by the static
// load-control solver and the implicit time integrators.
//
// Convergence (dissertation 2.1.35): the residual energy E_k = |dx_k . R_k| of iteration
// k relative to that of the first iteration, E_k <= energy_tolerance * E_1 (or below an
// optional absolute energy), AND a residual-norm guard ||R|| <= residual_tolerance * scale
// on the updated state, so that a tiny step on a large residual is never taken for
// convergence. Near round-off two more tests end the iteration:
//  * a correction below `increment_tolerance` relative to the state;
//  * the round-off floor: the iteration has stopped improving after the energy fell below
//    sqrt(energy_tolerance) * E_1: either the energy test (2.1.35) holds and the residual norm no
//    longer halves, or the energy no longer decreases. Both floors grow with the mesh
//    (measured on the tip-load cantilever, docs/reliability.md: ||R|| at round-off about
//    n^3.5, from 4e-6 of the load at 1000 elements to 0.1 at 16000; E_k / E_1 about n^6, above
//    1e-14 from 8000 elements on), so "E_k <= 1e-14 E_1 and ||R|| <= 1e-6 scale" asks
//    for more than double precision gives once n is large. The floor test only ever
//    accepts a state whose energy has dropped 7 orders (at the default tolerance) below
//    E_1 and whose residual is not above the scale, so a diverging iteration (E_k growing,
//    newton_options.test.cpp) is never called converged.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/linalg/linear_solver.hpp"
#include "slidebeam/fem/residual_system.hpp"

namespace slidebeam {

/// Sets `solver` up to factorize a band the system assembles into directly
/// (ResidualSystem::evaluate_band) when its analysis of J's pattern takes the band LDL^T
/// path and the system supports it: returns that band storage, or nullptr (then the
/// Jacobian goes through J as usual). Used by the time integrator and the static solver.
inline double* enable_band_assembly(LinearSolver& solver, ResidualSystem& system, const ResidualSystem::Matrix& J) {
  solver.set_band_storage_input(false);
  solver.analyse_pattern(J);
  const int b = solver.band_ldlt_half_bandwidth();
  if (b < 0 || !system.prepare_band_assembly(b)) return nullptr;
  solver.set_band_storage_input(true);
  return solver.band_ldlt_storage();
}

/// Which residual the energy test (2.1.35) multiplies the increment dx_k with.
enum class EnergyResidual {
  /// R(x_k), the residual dx_k was solved from (-dx_k . R_k = dx_k^T J dx_k: the energy
  /// error of the iterate before the update). Conservative: the accepted x_{k+1} is one
  /// Newton step better than the test says.
  Current,
  /// R(x_k + dx_k), the residual at the updated state, as OpenSees' EnergyIncr test
  /// (CTestEnergyIncr multiplies the solution vector with the unbalance formed after the
  /// update; checked with OpenSeesPy 3.7.1.2: iteration 1 reports 0.5 |dx| |R(x + dx)|).
  /// Near quadratic convergence this is about |dx_k|^3: typically one iteration fewer.
  Updated
};

enum class NewtonMethod {
  Full,     ///< tangent re-formed and factorized every iteration (quadratic convergence)
  Modified  ///< tangent of the start state (last converged) kept for the whole increment
};

struct NewtonSettings {
  NewtonMethod method = NewtonMethod::Full;
  double energy_tolerance = 1e-14;          ///< relative residual energy, E_k / E_1
  double absolute_energy_tolerance = 0.0;   ///< absolute residual energy (0: off), e.g. 1e-6 lb-in
  EnergyResidual energy_residual = EnergyResidual::Current;  ///< which R the energy test uses
  double residual_tolerance = 1e-6;         ///< ||R|| relative to the load scale
  double increment_tolerance = 1e-13;       ///< ||dx|| / max(||x||, 1): converged at round-off
  int max_iterations = 30;                  ///< per increment / time step
  double divergence_factor = 1e12;          ///< ||R|| above this times the scale: diverged
  /// Energy line search (off by default: then the iteration is plain Newton, bitwise as
  /// before). Triggered only when a full step increases ||R||: then the step length a in
  /// (0, 1] is sought by regula falsi (Illinois) on s(a) = dx . R(x + a dx), the slope of
  /// the potential along dx (R is the gradient of the step's incremental potential for
  /// conservative systems), until |s(a)| <= line_search_tolerance |s(0)| (Crisfield 1991,
  /// section 9.3; OpenSees NewtonLineSearch). Each trial costs one residual evaluation.
  bool line_search = false;
  double line_search_tolerance = 0.8;
  int line_search_max_trials = 8;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double energy = 0.0;         ///< last residual energy |dx . R|
  double first_energy = 0.0;   ///< residual energy of iteration 1
  double residual_norm = 0.0;  ///< ||R|| at the returned state
  bool jacobian_current = false;  ///< J holds the Jacobian at the returned state
  std::string reason;          ///< why it failed, empty on success
};

struct NewtonWorkspace {
  Eigen::VectorXd R, dx, x0;
  /// Set by the caller when J already holds the Jacobian at the start state (then the
  /// first evaluation forms R only); newton_solve clears it.
  bool start_jacobian_current = false;
  /// When set, receives the first Newton step (the tangent predictor of the increment,
  /// before any line search): statics compares it with the converged increment.
  Eigen::VectorXd* first_step = nullptr;
};

namespace detail {
/// Step length along ws.dx from ws.x0 (see NewtonSettings::line_search). On entry ws.R is
/// the residual at a = 1 (x = x0 + dx); x is used as scratch. Returns a in (0, 1].
template <class Evaluate>
double line_search_step(Evaluate& evaluate, Eigen::VectorXd& x, NewtonWorkspace& ws, double s0, const NewtonSettings& st) {
  double s1 = ws.dx.dot(ws.R);
  if (!std::isfinite(s1)) s1 = std::numeric_limits<double>::max();
  if (std::abs(s1) <= st.line_search_tolerance * std::abs(s0) || s1 < 0.0) return 1.0;  // still descending at a = 1
  // Bracket [0, 1]: s(0) < 0 < s(1). Illinois regula falsi.
  double alo = 0.0, slo = s0, ahi = 1.0, shi = s1, a = 1.0;
  int side = 0;
  for (int trial = 0; trial < st.line_search_max_trials; ++trial) {
    a = alo - slo * (ahi - alo) / (shi - slo);
    a = std::min(std::max(a, alo + 0.01 * (ahi - alo)), ahi - 0.01 * (ahi - alo));
    x = ws.x0 + a * ws.dx;
    evaluate(x, &ws.R, nullptr);
    double sa = ws.dx.dot(ws.R);
    if (!std::isfinite(sa)) sa = std::numeric_limits<double>::max();
    if (std::abs(sa) <= st.line_search_tolerance * std::abs(s0)) return a;
    if (sa > 0.0) {
      ahi = a;
      shi = sa;
      if (side == 1) slo *= 0.5;
      side = 1;
    } else {
      alo = a;
      slo = sa;
      if (side == -1) shi *= 0.5;
      side = -1;
    }
  }
  return a;
}
}  // namespace detail

/// Solves R(x) = 0 starting from x. `evaluate(x, R*, J*)` fills the residual and, when J
/// is non-null, the Jacobian (values in place); R is always requested, together with J
/// whenever the next iteration needs the tangent at that state (one element pass). `scale` is the force scale of the
/// residual guard (e.g. ||external load||). On failure x holds the last iterate; callers
/// restore their converged state.
/// `state_norm(x)` measures the state the round-off test is relative to (default ||x||;
/// time steppers iterate on an increment and pass the norm of the full state).
template <class Evaluate, class StateNorm>
NewtonReport newton_solve(Evaluate&& evaluate, Eigen::VectorXd& x, ResidualSystem::Matrix& J, LinearSolver& solver,
                          const NewtonSettings& settings, double scale, NewtonWorkspace& ws, StateNorm&& state_norm) {
  NewtonReport rep;
  const Eigen::Index n = x.size();
  ws.R.resize(n);
  ws.dx.resize(n);
  // R and J in one element pass: the first iteration always needs J at the start state
  // (wasted only when that state is already in equilibrium).
  evaluate(x, &ws.R, ws.start_jacobian_current ? nullptr : &J);
  ws.start_jacobian_current = false;
  rep.residual_norm = ws.R.norm();
  if (!std::isfinite(rep.residual_norm)) {
    rep.reason = "the residual is not finite (NaN or Inf) at the start state";
    return rep;
  }
  // The guard's force scale: the given load scale, or the start residual (the
  // out-of-balance force of the increment or time step) when that is larger or no load
  // scale is known, so that small physical forces are never mistaken for equilibrium.
  const bool have_scale = scale > 0.0 && std::isfinite(scale);
  if (!have_scale) scale = 0.0;
  // (An infinite residual_tolerance switches the guard off; it must not make every start
  // state "in equilibrium".)
  if (rep.residual_norm == 0.0 || (have_scale && std::isfinite(settings.residual_tolerance) &&
                                   rep.residual_norm <= 1e-3 * settings.residual_tolerance * scale)) {
    rep.converged = true;  // already in equilibrium
    rep.jacobian_current = true;
    return rep;
  }
  const double start_residual = rep.residual_norm;
  scale = std::max(scale, rep.residual_norm);
  const double guard = settings.residual_tolerance * scale;
  const double floor_energy = std::sqrt(settings.energy_tolerance);  // relative to E_1
  double previous_energy = 0.0;
  for (int k = 1; k <= settings.max_iterations; ++k) {
    if (cancel_requested()) {  // the caller sees the flag and reports the interruption
      rep.reason = "interrupted";
      rep.iterations = k - 1;
      return rep;
    }
    if (settings.method == NewtonMethod::Full || k == 1) {
      // J was evaluated together with R at the current x (start state or previous update).
      if (!solver.factorize(J)) {
        std::ostringstream os;
        os << "the tangent matrix is singular (iteration " << k;
        if (k > 1 && rep.residual_norm > start_residual)
          os << ", after Newton diverged: residual norm " << rep.residual_norm << " against " << start_residual
             << " at the start; the increment is too large for Newton from this start, reduce it";
        else
          os << "; a limit or bifurcation point, or a mechanism";
        os << ")";
        rep.reason = os.str();
        rep.iterations = k;
        return rep;
      }
    }
    solver.solve(-ws.R, ws.dx);
    if (k == 1 && ws.first_step) *ws.first_step = ws.dx;
    double E = std::abs(ws.dx.dot(ws.R));
    const double previous_norm = rep.residual_norm;
    const double s0 = settings.line_search ? ws.dx.dot(ws.R) : 0.0;  // slope at a = 0 (< 0: descent)
    if (settings.line_search) ws.x0 = x;
    x += ws.dx;
    // The next iteration of full Newton re-forms J at this x: evaluate both in one pass.
    const bool next_needs_J = settings.method == NewtonMethod::Full && k < settings.max_iterations;
    evaluate(x, &ws.R, next_needs_J ? &J : nullptr);
    rep.residual_norm = ws.R.norm();
    if (settings.line_search && !(rep.residual_norm <= previous_norm) && s0 < 0.0) {
      const double a = detail::line_search_step(evaluate, x, ws, s0, settings);
      if (a != 1.0) {  // a = 1: no trial was evaluated, R (and J) at x0 + dx are current
        x = ws.x0 + a * ws.dx;
        ws.dx *= a;  // the step actually taken (round-off test below)
        evaluate(x, &ws.R, next_needs_J ? &J : nullptr);
        rep.residual_norm = ws.R.norm();
      }
    }

    if (settings.energy_residual == EnergyResidual::Updated) E = std::abs(ws.dx.dot(ws.R));  // R(x + dx)
    if (k == 1) rep.first_energy = E;
    rep.energy = E;
    rep.iterations = k;
    if (!std::isfinite(rep.residual_norm) || !std::isfinite(E)) {
      rep.reason = "the residual became NaN or Inf at iteration " + std::to_string(k);
      return rep;
    }
    if (rep.residual_norm > settings.divergence_factor * scale) {
      std::ostringstream os;
      os << "diverged at iteration " << k << ": residual norm " << rep.residual_norm << " exceeds "
         << settings.divergence_factor << " x the load scale " << scale;
      rep.reason = os.str();
      return rep;
    }
    const bool energy_ok = E <= settings.energy_tolerance * rep.first_energy ||
                           (settings.absolute_energy_tolerance > 0.0 && E <= settings.absolute_energy_tolerance) ||
                           rep.first_energy == 0.0;
    // A norm that overflowed to inf is divergence, not round-off (inf <= tol * inf held:
    // a Newton run on atan(x) from x0 = 3 "converged" at x = -3.8e292, newton_options.test.cpp).
    const double dx_norm = ws.dx.norm();
    const bool at_roundoff = k > 1 && std::isfinite(dx_norm) && dx_norm <= settings.increment_tolerance * state_norm(x);
    // The round-off floor (see the header). previous_norm is ||R|| before this update.
    const bool relative_energy_ok = rep.first_energy > 0.0 && E <= settings.energy_tolerance * rep.first_energy;
    // Full Newton only: modified Newton contracts linearly and its energy need not fall
    // monotonically, so a stall there is not the floor (static_cantilever.test.cpp).
    const bool at_floor = settings.method == NewtonMethod::Full && k > 1 && rep.residual_norm <= scale &&
                          E <= floor_energy * rep.first_energy &&
                          ((relative_energy_ok && rep.residual_norm > 0.5 * previous_norm) || E >= previous_energy);
    previous_energy = E;
    if ((energy_ok && rep.residual_norm <= guard) || at_roundoff || at_floor) {
      rep.converged = true;
      rep.jacobian_current = next_needs_J;  // J was formed with R at this x
      return rep;
    }
  }
  std::ostringstream os;
  os << "no convergence in " << settings.max_iterations << " iterations (residual energy " << rep.energy
     << ", first " << rep.first_energy << ", residual norm " << rep.residual_norm << ")";
  rep.reason = os.str();
  return rep;
}

template <class Evaluate>
NewtonReport newton_solve(Evaluate&& evaluate, Eigen::VectorXd& x, ResidualSystem::Matrix& J, LinearSolver& solver,
                          const NewtonSettings& settings, double scale, NewtonWorkspace& ws) {
  return newton_solve(evaluate, x, J, solver, settings, scale, ws, [](const Eigen::VectorXd& y) { return y.norm(); });
}

}  // namespace slidebeam
