#pragma once
// Arc-length path following for statics (analysis.control = "arc-length"): Crisfield's
// cylindrical arc-length method (Crisfield 1981; Non-linear Finite Element Analysis of
// Solids and Structures, vol. 1, 1991, section 9.3). The load factor is an unknown beside
// u; each step keeps the length of its displacement increment,
//   (u - u_n) . (u - u_n) = dl^2,
// so the path passes limit points (where load control must fail or snap) and snap-backs.
// Per iteration, with the tangent K, the residual R(lambda, u) = f_int(u) - lambda q - f_0
// and q = -dR/dlambda:
//   du_R = -K^-1 R,  du_q = K^-1 q,  du = du_R + dlambda du_q,
// dlambda the root of the constraint's quadratic whose increment turns least from the
// last one (Crisfield's angle test). The first step's direction follows final_load_factor,
// later ones the previous increment (du_q . du_n > 0). Loads must be affine in lambda
// (checked); a step that fails (no real root, no convergence, a singular tangent) is
// retried with half the arc length up to max_cutbacks times. The step that crosses the
// final load factor is followed by a load-controlled Newton solve at exactly that factor.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/linalg/linear_solver.hpp"
#include "slidebeam/solvers/newton.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

namespace slidebeam {

namespace detail {
/// The Newton iterations an arc-length step aims at: the next arc length scales by
/// sqrt(target / iterations) (Crisfield 1991, eq. 9.40), at most x2 and at least x1/2 per step.
inline constexpr int kArcTargetIterations = 5;
}  // namespace detail

inline StaticResult solve_arc_length(ResidualSystem& system, const StaticSettings& settings,
                                     const std::function<void(const StaticStep&)>& on_step = {}) {
  validate(settings);
  StaticResult result;
  const int n = system.size();
  using Vector = Eigen::VectorXd;
  const Vector zero = Vector::Zero(n);
  Vector u = Vector::Zero(n), R(n), R1(n), R2(n), q(n), du_q(n), du_R(n), du(n), du_prev = Vector::Zero(n), u_trial(n), cand1(n), cand2(n);
  ResidualSystem::Matrix J = system.make_jacobian();
  LinearSolver solver(system.symmetric() ? LinearSolverKind::SymmetricLDLT : LinearSolverKind::GeneralLU);
  double* band = settings.band_assembly ? enable_band_assembly(solver, system, J) : nullptr;
  result.band_assembly = band != nullptr;
  const JacobianCoefficients c{1.0, 0.0, 0.0};
  auto evaluate = [&](double lambda, const Vector& x, Vector* r, bool with_jacobian) {
    if (with_jacobian && band)
      system.evaluate_band(lambda, x, zero, zero, false, c, r, band);
    else
      system.evaluate(lambda, x, zero, zero, false, c, r, with_jacobian ? &J : nullptr);
  };

  // q = -dR/dlambda, and the loads' affinity in lambda (a load history would break the constraint).
  evaluate(0.0, u, &R, false);
  evaluate(1.0, u, &R1, false);
  evaluate(2.0, u, &R2, false);
  q = R - R1;
  const double q_norm = q.norm();
  if (!(q_norm > 0.0) || !std::isfinite(q_norm))
    throw InputError("analysis.control", "\"arc-length\" needs loads that the load factor scales; this case has none");
  if ((R - 2.0 * R1 + R2).norm() > 1e-10 * (q_norm + R.norm()))
    throw InputError("analysis.control", "\"arc-length\" needs loads proportional to the load factor (a load history or a "
                                          "gravity history makes them nonlinear in it)");

  const double d_lambda0 = settings.final_load_factor / settings.increments;
  // The residual guard's force scale: the reference load at the current factor, never
  // below that of the first increment (the path may cross lambda = 0 on a snap-back).
  auto guard_scale = [&](double lambda) { return q_norm * std::max(std::abs(lambda), std::abs(d_lambda0)); };

  auto keep = [&](StaticStep&& st) {
    ++result.converged_states;
    result.iterations += st.iterations;
    if (on_step) on_step(st);
    if (settings.store_states) result.steps.push_back(std::move(st));
  };
  auto stop = [&](const std::string& why, double lambda) {
    std::ostringstream os;
    os.precision(10);
    os << "arc-length analysis stopped: " << why << "; " << result.converged_states - 1 << " converged states kept, the last at load factor "
       << lambda;
    result.message = os.str();
    return result;
  };

  // The unloaded state must be in equilibrium (dead loads the factor does not scale: one Newton solve).
  double lambda = 0.0;
  int start_iterations = 0;
  NewtonWorkspace ws;
  if (R.norm() > 0.0) {
    auto at_zero = [&](const Vector& x, Vector* r, ResidualSystem::Matrix* Jm) { evaluate(0.0, x, r, Jm != nullptr); };
    const NewtonReport rep = newton_solve(at_zero, u, J, solver, settings.newton, R.norm(), ws);
    if (!rep.converged) {
      result.message = "arc-length analysis stopped: the loads the load factor does not scale (e.g. gravity) found no equilibrium at load "
                       "factor 0 in one Newton solve (" + rep.reason + "); apply them with load control first";
      return result;
    }
    start_iterations = rep.iterations;
    system.commit_state(0.0, u, zero, zero);
  }
  StaticStep start;
  start.u = u;
  start.iterations = start_iterations;
  keep(std::move(start));

  // The first arc length: the tangent's displacement for the first load increment.
  double dl = settings.arc_length;
  if (dl == 0.0) {
    evaluate(lambda, u, &R, true);
    if (!solver.factorize(J)) return stop("the tangent is singular at the start state", lambda);
    solver.solve(q, du_q);
    dl = std::abs(d_lambda0) * du_q.norm();
    if (!(dl > 0.0)) return stop("the first load increment moves no degree of freedom", lambda);
  }
  const double dl_min = std::ldexp(dl, -settings.max_cutbacks);
  const double target = settings.final_load_factor, direction = target > 0 ? 1.0 : -1.0;
  const int max_steps = settings.max_steps > 0 ? settings.max_steps : 100 * settings.increments;
  double d_lambda_prev = d_lambda0;
  const NewtonSettings& nt = settings.newton;

  for (int step = 1; step <= max_steps; ++step) {
    int cutbacks = 0;
    while (true) {
      if (cancel_requested()) {
        std::ostringstream os;
        os.precision(10);
        os << "arc-length analysis interrupted at load factor " << lambda << " (step " << step << "); " << result.converged_states - 1
           << " converged states kept";
        result.message = os.str();
        result.interrupted = true;
        return result;
      }
      std::string failure;
      int iterations = 0;
      double d_lambda = 0.0;
      // Predictor along the tangent at the converged state.
      evaluate(lambda, u, &R, true);
      if (!solver.factorize(J)) {
        failure = "the tangent is singular at the start of the step";
      } else {
        solver.solve(q, du_q);
        const double along = du_prev.squaredNorm() > 0.0 ? du_q.dot(du_prev) : direction;
        const double sign = along != 0.0 ? (along > 0.0 ? 1.0 : -1.0) : (d_lambda_prev >= 0.0 ? 1.0 : -1.0);
        d_lambda = sign * dl / du_q.norm();
        du = d_lambda * du_q;
        double first_energy = 0.0, previous_energy = 0.0;
        bool converged = false;
        for (int k = 1; k <= nt.max_iterations && failure.empty(); ++k) {
          u_trial = u + du;
          const bool full = nt.method == NewtonMethod::Full;
          evaluate(lambda + d_lambda, u_trial, &R, full);
          const double r_norm = R.norm();
          if (!std::isfinite(r_norm)) {
            failure = "the residual became NaN or Inf";
            break;
          }
          const double guard = nt.residual_tolerance * guard_scale(lambda + d_lambda);
          if (k == 1 && r_norm <= 1e-3 * guard) {  // the predictor is in equilibrium (a linear system)
            converged = true;
            break;
          }
          if (r_norm > nt.divergence_factor * guard_scale(lambda + d_lambda)) {
            failure = "Newton diverged";
            break;
          }
          if (full && !solver.factorize(J)) {
            failure = "the tangent is singular at iteration " + std::to_string(k);
            break;
          }
          solver.solve(-R, du_R);
          if (full) solver.solve(q, du_q);
          // (du + du_R + x du_q)^2 = dl^2
          const Vector& a_vec = du_q;
          cand1 = du + du_R;
          const double a = a_vec.squaredNorm(), b = 2.0 * a_vec.dot(cand1), cc = cand1.squaredNorm() - dl * dl;
          const double disc = b * b - 4.0 * a * cc;
          if (!(disc >= 0.0)) {
            failure = "the arc-length constraint has no real root";
            break;
          }
          const double sq = std::sqrt(disc), x1 = (-b + sq) / (2.0 * a), x2 = (-b - sq) / (2.0 * a);
          cand2 = cand1 + x2 * du_q;
          cand1 += x1 * du_q;
          const bool first = cand1.dot(du) >= cand2.dot(du);
          const double x = first ? x1 : x2;
          const double E = std::abs(du_R.dot(R));
          du = first ? cand1 : cand2;
          d_lambda += x;
          iterations = k;
          if (k == 1) first_energy = E;
          // Converged as newton_solve is (criterion 2.1.35 and the residual guard), judged at the
          // state this iteration started from; the update just computed is then the last.
          const bool energy_ok = E <= nt.energy_tolerance * first_energy || first_energy == 0.0 ||
                                 (nt.absolute_energy_tolerance > 0.0 && E <= nt.absolute_energy_tolerance);
          const bool at_floor = k > 2 && r_norm <= guard_scale(lambda + d_lambda) && E <= std::sqrt(nt.energy_tolerance) * first_energy &&
                                E >= previous_energy;
          previous_energy = E;
          if (k > 1 && ((energy_ok && r_norm <= guard) || at_floor)) {
            converged = true;
            break;
          }
        }
        if (failure.empty() && !converged) failure = "no convergence in " + std::to_string(nt.max_iterations) + " iterations";
        if (converged) u_trial = u + du;
      }
      if (failure.empty()) {
        const double lambda_new = lambda + d_lambda;
        const bool crosses = (lambda_new - target) * direction >= 0.0 && (lambda - target) * direction < 0.0;
        if (crosses && lambda_new != target) {
          // Land on the final load factor: load control from the interpolated state.
          const double theta = (target - lambda) / d_lambda;
          Vector u_land = u + theta * du;
          auto at_target = [&](const Vector& x, Vector* r, ResidualSystem::Matrix* Jm) { evaluate(target, x, r, Jm != nullptr); };
          const NewtonReport rep = newton_solve(at_target, u_land, J, solver, nt, guard_scale(target), ws);
          if (rep.converged) {
            u = u_land;
            lambda = target;
            system.commit_state(lambda, u, zero, zero);
            StaticStep st;
            st.increment = step;
            st.load_factor = lambda;
            st.iterations = iterations + rep.iterations;
            st.u = u;
            keep(std::move(st));
            result.completed = true;
            return result;
          }
          failure = "the landing on the final load factor failed (" + rep.reason + ")";
        } else {
          du_prev = du;
          d_lambda_prev = d_lambda;
          u = u_trial;
          lambda = lambda_new;
          system.commit_state(lambda, u, zero, zero);
          StaticStep st;
          st.increment = step;
          st.load_factor = lambda;
          st.iterations = iterations;
          st.u = u;
          keep(std::move(st));
          if (lambda == target) {
            result.completed = true;
            return result;
          }
          const double grow = std::sqrt(static_cast<double>(detail::kArcTargetIterations) / std::max(iterations, 1));
          dl = std::max(dl * std::clamp(grow, 0.5, 2.0), dl_min);
          break;
        }
      }
      if (cutbacks >= settings.max_cutbacks) {
        std::ostringstream os;
        os.precision(10);
        os << "step " << step << " from load factor " << lambda << " failed (" << failure << ")";
        if (settings.max_cutbacks > 0) os << " after " << cutbacks << " halvings of the arc length";
        return stop(os.str(), lambda);
      }
      ++cutbacks;
      dl *= 0.5;
    }
  }
  std::ostringstream os;
  os.precision(10);
  os << "the final load factor " << target << " was not reached in " << max_steps << " steps (analysis.max_steps)";
  return stop(os.str(), lambda);
}

}  // namespace slidebeam
