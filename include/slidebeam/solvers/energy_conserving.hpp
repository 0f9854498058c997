#pragma once
// Energy-consistent time integration (docs/derivations/energy-conserving.md): analysis.integrator =
// "energy-conserving". A one-step discrete-gradient scheme on the DiscreteStepSystem seam
// (fem/discrete_step.hpp):
//   u1 - u0 = h [(1/2 - xi) v0 + (1/2 + xi) v1]                                     (D1)
//   M (v1 - v0)/h + f_bar_xi(u0, u1) + C v_bar = (F(t0) + F(t1))/2                  (D2)
// with f_bar the element discrete gradients (elements/discrete_gradient2d.hpp). Per step
//   E1 - E0 = W_load - W_damping - W_numerical + (u1 - u0) . R(u1)                  (D3)
// for ANY h: with xi = 0 (rho_inf = 1) an undamped, unloaded system keeps its energy to the
// Newton tolerance; xi > 0 only removes energy (W_numerical >= 0), with spectral radius
// rho_inf = (1 - 2 xi)/(1 + 2 xi) at infinite frequency in the linear limit (D21) (first-
// order accurate for xi > 0, like Newmark with gamma > 1/2).
//
// Newton on du = u1 - u0 (newton_solve, criterion 2.1.35) with the exact, unsymmetric
// step Jacobian dR/du1 (D17): always the general LU. Symmetric approximations (K(u_mid)/2,
// the symmetric part of dR/du1) do not converge at the step sizes of interest (measured:
// docs/derivations/energy-conserving.md). Failed steps are halved up to max_cutbacks times, as in TimeIntegrator.
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/base/error.hpp"
#include "slidebeam/linalg/linear_solver.hpp"
#include "slidebeam/solvers/newton.hpp"
#include "slidebeam/solvers/time_integration.hpp"  // DynamicState, DynamicResult

namespace slidebeam {

struct EnergyConservingSettings {
  double dt = 0.0, t_start = 0.0, t_end = 0.0;
  /// Spectral radius at infinite frequency in [0, 1]: 1 is the energy-conserving scheme,
  /// < 1 the energy-decaying variant with xi = (1 - rho_inf) / (2 (1 + rho_inf)) (D21).
  double rho_inf = 1.0;
  NewtonSettings newton{};
  int max_cutbacks = 4;
  int record_every = 1;
  bool store_states = true;
};

/// The energy-conserving settings of a case's [analysis] (the same keys as Newmark's).
inline EnergyConservingSettings energy_conserving_settings(const TimeIntegrationSettings& t) {
  EnergyConservingSettings s;
  s.dt = t.dt;
  s.t_start = t.t_start;
  s.t_end = t.t_end;
  s.rho_inf = t.rho_inf;
  s.newton = t.newton;
  s.max_cutbacks = t.max_cutbacks;
  s.record_every = t.record_every;
  s.store_states = t.store_states;
  return s;
}

inline double energy_decay_xi(double rho_inf) { return (1.0 - rho_inf) / (2.0 * (1.0 + rho_inf)); }

class EnergyConservingIntegrator {
 public:
  using Vector = Eigen::VectorXd;
  using BalanceObserver = std::function<void(double t1, const StepBalance&)>;

  EnergyConservingIntegrator(DiscreteStepSystem& system, const EnergyConservingSettings& s)
      : sys_(system), s_(s), solver_(LinearSolverKind::GeneralLU) {
    const std::string why = sys_.discrete_step_unsupported();
    if (!why.empty()) throw InputError("analysis.integrator", "\"energy-conserving\" is not available for this model: " + why);
    require_positive("analysis.dt", s_.dt);
    if (!(s_.t_end > s_.t_start)) throw InputError("analysis.t_end", "must be greater than the start time");
    if (!(s_.rho_inf >= 0.0 && s_.rho_inf <= 1.0))
      throw InputError("analysis.rho_inf", "must be in [0, 1], got " + detail::format_value(s_.rho_inf));
    xi_ = energy_decay_xi(s_.rho_inf);
    J_ = sys_.make_step_jacobian();
  }

  double xi() const noexcept { return xi_; }

  /// Integrates from (u0, v0). `observer` sees every recorded state (a = (v1 - v0)/h, the
  /// step-average acceleration); `balance` (optional) every accepted step's energy audit.
  DynamicResult run(const Vector& u0, const Vector& v0, const std::function<void(const DynamicState&)>& observer = {},
                    const BalanceObserver& balance = {}) {
    DynamicResult res;
    DynamicState cur;
    cur.t = s_.t_start;
    cur.u = u0;
    cur.v = v0;
    cur.a = Vector::Zero(u0.size());
    record(res, cur, observer);
    const long nominal = std::lround((s_.t_end - s_.t_start) / s_.dt);
    long step = 0;
    auto interrupted = [&] {
      std::ostringstream os;
      os.precision(10);
      os << "energy-conserving integration interrupted at t = " << cur.t << "; " << res.steps << " steps computed, results up to t = "
         << cur.t << " kept";
      res.message = os.str();
      res.interrupted = true;
      if (res.states.back().t != cur.t) record(res, cur, observer);
      return res;
    };
    while (cur.t < s_.t_end - 1e-12 * s_.dt) {
      if (cancel_requested()) return interrupted();
      double target = s_.t_start + static_cast<double>(step + 1) * s_.dt;
      if (step + 1 >= nominal) target = s_.t_end;
      double h = target - cur.t;
      int cut = 0;
      DynamicState next;
      std::string reason;
      while (!attempt(cur, h, next, reason, balance)) {
        if (cancel_requested()) return interrupted();  // Newton stopped for a signal
        if (cut >= s_.max_cutbacks) {
          std::ostringstream os;
          os.precision(10);
          os << "energy-conserving integration stopped at t = " << cur.t << " (dt = " << h << "): " << reason;
          res.message = os.str();
          if (res.states.back().t != cur.t) record(res, cur, observer);
          return res;
        }
        ++cut;
        h *= 0.5;
      }
      sys_.commit_step(next.t, next.u, next.v);
      res.total_iterations += next.iterations;
      ++res.steps;
      const bool on_grid = std::abs(next.t - target) <= 1e-12 * s_.dt;
      if (on_grid) {
        ++step;
        next.t = target;
      }
      next.step = static_cast<int>(step);
      cur = std::move(next);
      if (on_grid && (step % s_.record_every == 0 || cur.t >= s_.t_end - 1e-12 * s_.dt)) record(res, cur, observer);
    }
    res.completed = true;
    return res;
  }

 private:
  void record(DynamicResult& res, const DynamicState& st, const std::function<void(const DynamicState&)>& obs) const {
    if (s_.store_states || res.states.empty())
      res.states.push_back(st);
    else
      res.states.back() = st;
    if (obs) obs(st);
  }

  bool attempt(const DynamicState& cur, double h, DynamicState& next, std::string& reason, const BalanceObserver& balance) {
    DiscreteStep st;
    st.t0 = cur.t;
    st.h = h;
    st.u0 = &cur.u;
    st.v0 = &cur.v;
    st.xi = xi_;
    const JacobianCoefficients c = st.coefficients();
    Vector du = Vector::Zero(cur.u.size());  // last-state predictor (fewer iterations than h v0, measured)
    auto evaluate = [&](const Vector& d, Vector* R, ResidualSystem::Matrix* Jm) {
      u1_ = cur.u + d;
      sys_.evaluate_step(st, u1_, c, R, Jm);
    };
    const double un = cur.u.norm();
    const NewtonReport rep =
        newton_solve(evaluate, du, J_, solver_, s_.newton, 1.0, ws_, [&](const Vector& d) { return un + d.norm(); });
    if (!rep.converged) {
      reason = rep.reason;
      return false;
    }
    next.t = cur.t + h;
    next.u = cur.u + du;
    st.end_velocity(next.u, next.v);
    next.a = (next.v - cur.v) / h;
    next.iterations = rep.iterations;
    if (!next.u.allFinite() || !next.v.allFinite()) {
      reason = "the state became NaN or Inf";
      return false;
    }
    if (balance) balance(next.t, sys_.step_balance(st, next.u));
    return true;
  }

  DiscreteStepSystem& sys_;
  EnergyConservingSettings s_;
  double xi_ = 0.0;
  LinearSolver solver_;
  ResidualSystem::Matrix J_;
  NewtonWorkspace ws_;
  Vector u1_;
};

}  // namespace slidebeam
