#pragma once
// Adaptive time steps for Newmark-beta and generalized-alpha (issue #17 item 2).
//
// The step is TimeIntegrator's (solvers/time_integration.hpp): the same Newmark kinematics,
// the same generalized-alpha blends (detail::alpha_states), the same Newton solve. It is
// repeated here rather than called because TimeIntegrator::attempt() is private and
// time_integration.hpp is included by every test translation unit; the fixed-step mode
// (TimeIntegrator::run) is untouched and stays the reference for the dissertation.
//
// Local error estimate (Zienkiewicz & Xie 1991, "A simple error estimator and adaptive
// time stepping procedure for dynamic analysis", Earthquake Eng. Struct. Dyn. 20, 871-887):
// the displacement of a Newmark step differs from its Taylor expansion by
//   e_{n+1} = (beta - 1/6) dt^2 (a_{n+1} - a_n)                        (O(dt^3))
// with beta the scheme's beta (generalized-alpha: beta = (1 - alpha_m + alpha_f)^2 / 4).
// For beta = 1/6 (|beta - 1/6| < 1e-3) the factor vanishes; then the difference between
// the Newmark update and the second-order Taylor predictor u_n + dt v_n + dt^2/2 a_n,
// which is beta dt^2 (a_{n+1} - a_n), is used.
// Norm: ||e||_wrms = sqrt(mean_i (e_i / (atol + rtol max(|u_n,i|, |u_n+1,i|)))^2);
// accepted when <= 1. Controller (order 2): h_new = h clamp(0.9 err^(-1/3), 0.2, 2),
// no growth right after a rejection, dt_min <= h <= dt_max. A Newton failure halves h and
// counts as a rejection. Below dt_min the run stops with the last accepted state kept.
//
// Output: the steps land exactly on the output grid t_start + k dt_out, dt_out = every dt
// (every = AdaptiveStepSettings::output_every, dt the initial step; computed as t_start +
// (k every) dt, the fixed-step run's times bit for bit): a step that would cross an
// output time is shortened to it (and a remainder below two steps split in two halves, so
// no sliver step follows). The observer sees every accepted step; a state on the grid
// carries step = k every (the step number of the same time in the fixed-step run), a
// state between output times step = -1. DynamicResult::states keeps the grid states.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam {

struct AdaptiveStepSettings {
  bool enabled = false;  ///< analysis.adaptive
  double rtol = 1e-3;    ///< analysis.rtol (relative to |u_i|)
  double atol = 1e-6;    ///< analysis.atol (model units: length, rad)
  double dt_min = 0.0;   ///< analysis.dt_min; 0: 1e-6 dt
  double dt_max = 0.0;   ///< analysis.dt_max; 0: the output stride every dt
  int output_every = 1;  ///< output grid t_start + k output_every dt ([output] every)
  double safety = 0.9, min_factor = 0.2, max_factor = 2.0;
};

struct AdaptiveResult : DynamicResult {
  long rejected_error = 0;   ///< steps rejected by the error test
  long rejected_newton = 0;  ///< steps whose Newton solve failed (halved)
  double h_min = 0.0, h_max = 0.0;  ///< smallest and largest accepted step
};

/// Resolves the defaults (dt_min, dt_max) and checks the keys; names the fields.
inline AdaptiveStepSettings resolve_adaptive(const AdaptiveStepSettings& a, const TimeIntegrationSettings& s) {
  AdaptiveStepSettings r = a;
  require_relative_tolerance("analysis.rtol", r.rtol);
  require_positive("analysis.atol", r.atol);
  if (r.output_every < 1) throw InputError("output.every", "must be >= 1, got " + std::to_string(r.output_every));
  if (r.dt_min == 0.0) r.dt_min = 1e-6 * s.dt;
  if (r.dt_max == 0.0) r.dt_max = s.dt * r.output_every;
  require_positive("analysis.dt_min", r.dt_min);
  require_positive("analysis.dt_max", r.dt_max);
  if (!(r.dt_min <= s.dt))
    throw InputError("analysis.dt_min", "must be <= analysis.dt = " + detail::format_value(s.dt) + " (the initial step), got " +
                                            detail::format_value(r.dt_min));
  if (!(r.dt_max >= s.dt))
    throw InputError("analysis.dt_max", "must be >= analysis.dt = " + detail::format_value(s.dt) + " (the initial step), got " +
                                            detail::format_value(r.dt_max));
  if (s.scheme == TimeScheme::EnergyConserving)
    throw InputError("analysis.adaptive", "is available for integrator = \"newmark\" and \"generalized-alpha\" only so far");
  return r;
}

class AdaptiveTimeIntegrator {
 public:
  using Vector = Eigen::VectorXd;

  AdaptiveTimeIntegrator(ResidualSystem& system, const TimeIntegrationSettings& settings, const AdaptiveStepSettings& adaptive)
      : sys_(system),
        s_(settings),
        a_(resolve_adaptive(adaptive, settings)),
        fixed_(system, settings),  // validates the settings, computes the scheme's coefficients
        solver_(system.symmetric_dynamic() ? LinearSolverKind::SymmetricLDLT : LinearSolverKind::GeneralLU) {
    am_ = fixed_.alpha_m();
    af_ = fixed_.alpha_f();
    beta_ = fixed_.beta();
    gamma_ = fixed_.gamma();
    J_ = sys_.make_jacobian();
  }

  /// The factor of dt^2 (a_{n+1} - a_n) in the error estimate.
  double error_factor() const { return std::abs(beta_ - 1.0 / 6.0) < 1e-3 ? beta_ : beta_ - 1.0 / 6.0; }

  /// Weighted RMS norm of the local error estimate of the step cur -> next (h = next.t - cur.t).
  double error_norm(const DynamicState& cur, const DynamicState& next, double h) const {
    const int n = static_cast<int>(cur.u.size());
    if (n == 0) return 0.0;
    const double f = error_factor() * h * h;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double e = f * (next.a[i] - cur.a[i]);
      const double w = a_.atol + a_.rtol * std::max(std::abs(cur.u[i]), std::abs(next.u[i]));
      sum += (e / w) * (e / w);
    }
    return std::sqrt(sum / n);
  }

  const AdaptiveStepSettings& settings() const { return a_; }

  AdaptiveResult run(const Vector& u0, const Vector& v0, const std::function<void(const DynamicState&)>& observer = {},
                     const std::function<double(double)>& load_scale = {}) {
    AdaptiveResult res;
    solver_.set_band_storage_input(false);
    band_ = s_.band_assembly ? enable_band_assembly(solver_, sys_, J_) : nullptr;
    DynamicState cur;
    cur.t = s_.t_start;
    cur.u = u0;
    cur.v = v0;
    cur.a = fixed_.initial_acceleration(u0, v0);
    cur.step = 0;
    record(res, cur, observer, true);
    const double T = s_.t_end, eps = 1e-12 * s_.dt;
    // The fixed-step run's rows: steps k every of its lround((T - t_start) / dt) steps, and t_end.
    const long nominal = std::max(1L, std::lround((T - s_.t_start) / s_.dt));
    const long n_out = (nominal + a_.output_every - 1) / a_.output_every;
    long k = 0;           // index of the last output time reached
    double h = s_.dt;     // the controller's proposal
    auto stop = [&](const std::string& why) {
      std::ostringstream os;
      os.precision(10);
      os << "time integration " << why << "; " << res.steps << " steps computed (" << res.rejected_error + res.rejected_newton
         << " rejected), results up to t = " << cur.t << " kept";
      res.message = os.str();
      if (res.states.empty() || res.states.back().t != cur.t) {
        // The last accepted state, between output times or not, is reported once more as a
        // kept state (the observer saw it already with step = -1).
        if (cur.step < 0) cur.step = static_cast<int>(k * a_.output_every);
        record(res, cur, observer, true);
      }
      return res;
    };
    while (k < n_out) {
      if (cancel_requested()) {
        res.interrupted = true;
        std::ostringstream os;
        os.precision(10);
        os << "interrupted at t = " << cur.t;
        return stop(os.str());
      }
      // t_start + (k every) dt: the fixed-step run's times to the last bit (TimeIntegrator::run)
      const double target = k + 1 >= n_out ? T : s_.t_start + static_cast<double>((k + 1) * a_.output_every) * s_.dt;
      const double remaining = target - cur.t;
      double hs = std::min(h, a_.dt_max);
      bool lands = false;
      if (hs >= remaining - eps) {
        hs = remaining;
        lands = true;
      } else if (hs > 0.5 * remaining) {
        hs = 0.5 * remaining;  // two even steps instead of one and a sliver
      }
      DynamicState next;
      std::string reason;
      if (!attempt(cur, hs, next, reason, load_scale)) {
        ++res.rejected_newton;
        if (cancel_requested()) continue;
        if (0.5 * hs < a_.dt_min) {
          std::ostringstream os;
          os.precision(10);
          os << "stopped at t = " << cur.t << " (dt = " << hs << "): " << reason << "; the halved step would be below dt_min = " << a_.dt_min;
          return stop(os.str());
        }
        h = 0.5 * hs;
        rejected_last_ = true;
        continue;
      }
      const double err = error_norm(cur, next, hs);
      double factor = err > 0.0 ? a_.safety * std::pow(err, -1.0 / 3.0) : a_.max_factor;
      factor = std::min(std::max(factor, a_.min_factor), a_.max_factor);
      if (err > 1.0) {
        ++res.rejected_error;
        if (hs <= a_.dt_min * (1 + 1e-12)) {
          std::ostringstream os;
          os.precision(10);
          os << "stopped at t = " << cur.t << ": the local error estimate " << err << " > 1 (analysis.rtol, analysis.atol) at dt_min = "
             << a_.dt_min;
          return stop(os.str());
        }
        h = std::max(hs * factor, a_.dt_min);
        rejected_last_ = true;
        continue;
      }
      // accepted
      if (rejected_last_) factor = std::min(factor, 1.0);
      rejected_last_ = false;
      const double proposal = std::min(std::max(hs * factor, a_.dt_min), a_.dt_max);
      // A step shortened for the grid does not shrink the next one.
      h = (hs < h && factor >= 1.0) ? std::max(proposal, std::min(h, a_.dt_max)) : proposal;
      sys_.commit_state(next.t, next.u, next.v, next.a);
      res.total_iterations += next.iterations;
      ++res.steps;
      res.h_min = res.steps == 1 ? hs : std::min(res.h_min, hs);
      res.h_max = std::max(res.h_max, hs);
      if (lands) {
        ++k;
        next.t = target;
        next.step = static_cast<int>(k >= n_out ? nominal : k * a_.output_every);
      } else {
        next.step = -1;
      }
      cur = std::move(next);
      record(res, cur, observer, lands);
    }
    res.completed = true;
    return res;
  }

 private:
  void record(DynamicResult& res, const DynamicState& st, const std::function<void(const DynamicState&)>& obs, bool keep) const {
    if (keep) {
      if (s_.store_states || res.states.empty())
        res.states.push_back(st);
      else
        res.states.back() = st;
    }
    if (obs) obs(st);
  }

  // TimeIntegrator::attempt (solvers/time_integration.hpp) without its Jacobian reuse
  // across equal steps (h changes here).
  bool attempt(const DynamicState& cur, double h, DynamicState& next, std::string& reason,
               const std::function<double(double)>& load_scale) {
    const int n = sys_.size();
    const double b = beta_, g = gamma_, am = am_, af = af_;
    const double t_alpha = cur.t + (1 - af) * h;
    Vector du;
    if (s_.predictor == StepPredictor::ConstantAcceleration)
      du = h * cur.v + (0.5 * h * h) * cur.a;
    else if (s_.predictor == StepPredictor::ConstantVelocity)
      du = h * cur.v;
    else
      du = Vector::Zero(n);
    ua_.resize(n);
    va_.resize(n);
    aa_.resize(n);
    const double inv_cb = 1.0 / (b * h * h);
    const JacobianCoefficients c{1 - af, (1 - af) * g / (b * h), (1 - am) / (b * h * h)};
    const detail::AlphaStateCoefficients kc{h, h * h * (0.5 - b), inv_cb, 1 - g, g, 1 - af, af, 1 - am, am};
    auto evaluate = [&](const Vector& d, Vector* R, ResidualSystem::Matrix* Jm) {
      detail::alpha_states(kc, n, d.data(), cur.u.data(), cur.v.data(), cur.a.data(), ua_.data(), va_.data(), aa_.data());
      if (Jm && band_)
        sys_.evaluate_band(t_alpha, ua_, va_, aa_, true, c, R, band_);
      else
        sys_.evaluate(t_alpha, ua_, va_, aa_, true, c, R, Jm);
    };
    double scale = load_scale ? load_scale(t_alpha) : 0.0;
    if (!(scale > 0.0)) scale = 1.0;
    const double un = cur.u.norm();
    ws_.start_jacobian_current = false;
    const NewtonReport rep =
        newton_solve(evaluate, du, J_, solver_, s_.newton, scale, ws_, [&](const Vector& d) { return un + d.norm(); });
    if (!rep.converged) {
      reason = rep.reason;
      return false;
    }
    next.a = (du - h * cur.v - h * h * (0.5 - b) * cur.a) * inv_cb;
    next.v = cur.v + h * ((1 - g) * cur.a + g * next.a);
    next.t = cur.t + h;
    next.u = cur.u + du;
    next.iterations = rep.iterations;
    if (!next.u.allFinite() || !next.v.allFinite() || !next.a.allFinite()) {
      reason = "the state became NaN or Inf";
      return false;
    }
    return true;
  }

  ResidualSystem& sys_;
  TimeIntegrationSettings s_;
  AdaptiveStepSettings a_;
  TimeIntegrator fixed_;
  double am_ = 0, af_ = 0, gamma_ = 0.5, beta_ = 0.25;
  LinearSolver solver_;
  ResidualSystem::Matrix J_;
  NewtonWorkspace ws_;
  Vector ua_, va_, aa_;
  double* band_ = nullptr;
  bool rejected_last_ = false;
};

}  // namespace slidebeam
