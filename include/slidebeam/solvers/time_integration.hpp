#pragma once
// Implicit time integration of any residual-form system R(t, u, v, a) = 0
// (docs/architecture.md): Newmark-beta for nonlinear systems (dissertation 2.2.1)-(2.2.7) and the
// generalized-alpha method of Chung & Hulbert (1993), both with full or modified Newton
// on the displacement increment and the residual-energy criterion of 2.1.35.
//
// Newmark (2.2.3)-(2.2.5): with du = u_{n+1} - u_n,
//   a_{n+1} = (du - dt v_n - dt^2 (1/2 - beta) a_n) / (beta dt^2)
//   v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1})
//   J = K + gamma/(beta dt) C + 1/(beta dt^2) M.
// Generalized-alpha: the residual is evaluated at u, v interpolated at 1 - alpha_f and a
// at 1 - alpha_m, time t_{n+1-alpha_f}; alpha_m = (2 rho - 1)/(rho + 1),
// alpha_f = rho/(rho + 1), gamma = 1/2 - alpha_m + alpha_f, beta = (1 - alpha_m + alpha_f)^2/4
// (rho = rho_inf, the spectral radius at infinite frequency; 1 gives no numerical damping).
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

/// EnergyConserving runs through EnergyConservingIntegrator (solvers/energy_conserving.hpp).
enum class TimeScheme { Newmark, GeneralizedAlpha, EnergyConserving };

/// First Newton iterate of a time step (the displacement increment du).
enum class StepPredictor {
  LastState,             ///< du = 0: the last equilibrium state (dissertation; OpenSees' Newmark)
  ConstantAcceleration,  ///< du = dt v_n + dt^2/2 a_n: a_{n+1} = a_n, v_{n+1} = v_n + dt a_n
  ConstantVelocity       ///< du = dt v_n
};

namespace detail {
/// Coefficients of alpha_states: the Newmark (2.2.3)-(2.2.5) and generalized-alpha blends.
struct AlphaStateCoefficients {
  double h, ch, inv_cb, cg, g, cf, af, cm, am;  // ch = h^2 (1/2 - beta), inv_cb = 1 / (beta h^2), cx = 1 - x
};
/// The states at t_alpha of the iterate d = u_{n+1} - u_n in one pass (one instead of five
/// matters once the vectors leave the cache, n >~ 4000 elements). The coefficients by
/// value and the outputs __restrict: with the scalars captured by reference and the
/// pointers free to alias, the compiler reloaded every coefficient per DOF and could not
/// vectorize (11 % of a whole run at n = 1000).
inline void alpha_states(const AlphaStateCoefficients k, int n, const double* d, const double* u, const double* v,
                         const double* a, double* __restrict qu, double* __restrict qv,
                         double* __restrict qa) noexcept {
  for (int i = 0; i < n; ++i) {
    const double ai = (d[i] - k.h * v[i] - k.ch * a[i]) * k.inv_cb;  // (2.2.3)-(2.2.5)
    const double vi = v[i] + k.h * (k.cg * a[i] + k.g * ai);
    qu[i] = u[i] + k.cf * d[i];
    qv[i] = k.cf * vi + k.af * v[i];
    qa[i] = k.cm * ai + k.am * a[i];
  }
}
}  // namespace detail

struct TimeIntegrationSettings {
  TimeScheme scheme = TimeScheme::Newmark;
  double beta = 0.25;       ///< Newmark beta (the dissertation's alpha); 1/4: average acceleration
  double gamma = 0.5;       ///< Newmark gamma (the dissertation's delta)
  double rho_inf = 1.0;     ///< generalized-alpha spectral radius in [0, 1]
  double dt = 0.0;          ///< time step
  double t_end = 0.0;       ///< end time
  double t_start = 0.0;
  NewtonSettings newton{};  ///< full or modified (tangent kept from the start of the step)
  StepPredictor predictor = StepPredictor::LastState;
  int max_cutbacks = 4;     ///< halvings of a failing step before the run stops
  int record_every = 1;     ///< report every k-th step to the observer (the last is always reported)
  bool store_states = true; ///< keep the recorded states in DynamicResult (false: the observer takes them)
  /// Assemble the Jacobian straight into the band LDL^T storage when the solver takes that
  /// path and the system supports it (ResidualSystem::evaluate_band); false: always the
  /// sparse Jacobian and its copy into the band. The same numbers either way.
  bool band_assembly = true;
};

struct DynamicState {
  double t = 0.0;
  int step = 0;
  int iterations = 0;
  Eigen::VectorXd u, v, a;
};

struct DynamicResult : RunStatus {
  std::vector<DynamicState> states;  ///< recorded states, the first is the initial state
  long total_iterations = 0;
  long steps = 0;
};

inline void validate(const TimeIntegrationSettings& s) {
  require_positive("analysis.dt", s.dt);
  require_finite("analysis.t_start", s.t_start);
  require_finite("analysis.t_end", s.t_end);
  if (!(s.t_end > s.t_start))
    throw InputError("analysis.t_end", "must be greater than the start time " + detail::format_value(s.t_start) + ", got " +
                                           detail::format_value(s.t_end));
  if ((s.t_end - s.t_start) / s.dt > 1e9) throw InputError("analysis.dt", "more than 1e9 steps to reach t_end: increase dt");
  if (s.scheme == TimeScheme::Newmark) {
    require_positive("analysis.beta", s.beta);
    require_positive("analysis.gamma", s.gamma);
  } else if (!(s.rho_inf >= 0.0 && s.rho_inf <= 1.0)) {
    throw InputError("analysis.rho_inf", "must be in [0, 1], got " + detail::format_value(s.rho_inf));
  }
  if (s.max_cutbacks < 0 || s.max_cutbacks > 30)
    throw InputError("analysis.max_cutbacks", "must be in 0..30, got " + std::to_string(s.max_cutbacks));
  if (s.record_every < 1) throw InputError("output.every", "must be >= 1, got " + std::to_string(s.record_every));
}

class TimeIntegrator {
 public:
  using Vector = Eigen::VectorXd;

  TimeIntegrator(ResidualSystem& system, const TimeIntegrationSettings& settings)
      : sys_(system),
        s_(settings),
        solver_(system.symmetric_dynamic() ? LinearSolverKind::SymmetricLDLT : LinearSolverKind::GeneralLU) {
    validate(s_);
    if (s_.scheme == TimeScheme::EnergyConserving)
      throw InputError("analysis.integrator", "\"energy-conserving\" runs through EnergyConservingIntegrator (solvers/energy_conserving.hpp), not TimeIntegrator");
    if (s_.scheme == TimeScheme::GeneralizedAlpha) {
      const double r = s_.rho_inf;
      am_ = (2 * r - 1) / (r + 1);
      af_ = r / (r + 1);
      gamma_ = 0.5 - am_ + af_;
      beta_ = 0.25 * (1 - am_ + af_) * (1 - am_ + af_);
    } else {
      am_ = af_ = 0.0;
      gamma_ = s_.gamma;
      beta_ = s_.beta;
    }
    J_ = sys_.make_jacobian();
    reuse_jacobian_ = sys_.jacobian_depends_on_u_only();
  }

  /// Consistent initial acceleration: M a0 = -R(t0, u0, v0, 0).
  Vector initial_acceleration(const Vector& u0, const Vector& v0) {
    const Vector zero = Vector::Zero(sys_.size());
    Vector R(sys_.size());
    sys_.evaluate(s_.t_start, u0, v0, zero, true, JacobianCoefficients{0.0, 0.0, 1.0}, &R, &J_);
    LinearSolver mass_solver(sys_.symmetric_dynamic() ? LinearSolverKind::SymmetricLDLT : LinearSolverKind::GeneralLU);
    if (!mass_solver.factorize(J_))
      throw AnalysisError("the mass matrix is singular: every free DOF needs mass (rotational inertia or a point mass)");
    Vector a0;
    mass_solver.solve(-R, a0);
    return a0;
  }

  /// Integrates from (u0, v0) to t_end. `observer` sees every recorded state.
  DynamicResult run(const Vector& u0, const Vector& v0, const std::function<void(const DynamicState&)>& observer = {},
                    const std::function<double(double)>& load_scale = {}) {
    DynamicResult res;
    jacobian_current_ = false;  // J_ may hold another run's state
    solver_.set_band_storage_input(false);
    band_ = s_.band_assembly ? enable_band_assembly(solver_, sys_, J_) : nullptr;
    DynamicState cur;
    cur.t = s_.t_start;
    cur.u = u0;
    cur.v = v0;
    cur.a = initial_acceleration(u0, v0);
    record(res, cur, observer);
    const double T = s_.t_end;
    const long nominal_steps = std::lround((T - s_.t_start) / s_.dt);
    long step = 0;
    auto interrupted = [&] {
      std::ostringstream os;
      os.precision(10);
      os << "time integration interrupted at t = " << cur.t << "; " << res.steps << " steps computed, results up to t = " << cur.t
         << " kept";
      res.message = os.str();
      res.interrupted = true;
      if (res.states.back().t != cur.t) record(res, cur, observer);
      return res;
    };
    while (cur.t < T - 1e-12 * s_.dt) {
      if (cancel_requested()) return interrupted();
      // Land exactly on the nominal grid t0 + k dt (no drift from repeated additions).
      double target = s_.t_start + static_cast<double>(step + 1) * s_.dt;
      if (step + 1 >= nominal_steps) target = T;
      double h = target - cur.t;
      int cut = 0;
      DynamicState next;
      std::string reason;
      while (true) {
        if (attempt(cur, h, next, reason, load_scale)) break;
        if (cancel_requested()) return interrupted();  // Newton stopped for a signal
        if (cut >= s_.max_cutbacks) {
          std::ostringstream os;
          os.precision(10);
          os << "time integration stopped at t = " << cur.t << " (step " << step + 1 << ", dt = " << h << "): " << reason;
          if (s_.max_cutbacks > 0) os << " after " << cut << " step halvings";
          os << "; " << res.steps << " steps computed, results up to t = " << cur.t << " kept";
          res.message = os.str();
          if (res.states.back().t != cur.t) record(res, cur, observer);  // the last converged (sub-)step, on the output grid or not
          return res;
        }
        ++cut;
        h *= 0.5;
      }
      sys_.commit_state(next.t, next.u, next.v, next.a);
      res.total_iterations += next.iterations;
      ++res.steps;
      const bool on_grid = std::abs(next.t - target) <= 1e-12 * s_.dt;
      if (on_grid) {
        ++step;
        next.t = target;
      }
      next.step = step;
      cur = std::move(next);
      if (on_grid && (step % s_.record_every == 0 || cur.t >= T - 1e-12 * s_.dt)) record(res, cur, observer);
    }
    res.completed = true;
    return res;
  }

  /// True while run() assembles the Jacobian straight into the band LDL^T storage.
  bool band_assembly_active() const noexcept { return band_ != nullptr; }

  double alpha_m() const { return am_; }
  double alpha_f() const { return af_; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }

 private:
  void record(DynamicResult& res, const DynamicState& st, const std::function<void(const DynamicState&)>& obs) const {
    if (s_.store_states || res.states.empty()) {
      res.states.push_back(st);
    } else {
      res.states.back() = st;  // keep the latest state only
    }
    if (obs) obs(st);
  }

  bool attempt(const DynamicState& cur, double h, DynamicState& next, std::string& reason,
               const std::function<double(double)>& load_scale) {
    const int n = sys_.size();
    const double b = beta_, g = gamma_, am = am_, af = af_;
    const double t_alpha = cur.t + (1 - af) * h;
    // du = 0 is the dissertation's predictor (last equilibrium state as the first iterate).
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
    // 1 / (beta h^2) once: a division per DOF and Newton iteration costs more than the
    // rest of this loop (the result differs from dividing by at most one rounding).
    const double inv_cb = 1.0 / (b * h * h);
    auto kinematics = [&](const Vector& d, Vector& a1, Vector& v1) {
      a1 = (d - h * cur.v - h * h * (0.5 - b) * cur.a) * inv_cb;
      v1 = cur.v + h * ((1 - g) * cur.a + g * a1);
    };
    Vector a1(n), v1(n);
    const JacobianCoefficients c{1 - af, (1 - af) * g / (b * h), (1 - am) / (b * h * h)};
    // The states at t_alpha in one pass over the vectors (the same operations, in the same
    // order, as `kinematics` followed by the three alpha blends; one pass instead of five
    // matters once the vectors leave the cache, n >~ 4000 elements).
    const detail::AlphaStateCoefficients k{h, h * h * (0.5 - b), inv_cb, 1 - g, g, 1 - af, af, 1 - am, am};
    auto evaluate = [&](const Vector& d, Vector* R, ResidualSystem::Matrix* Jm) {
      detail::alpha_states(k, n, d.data(), cur.u.data(), cur.v.data(), cur.a.data(), ua_.data(), va_.data(), aa_.data());
      if (Jm && band_)
        sys_.evaluate_band(t_alpha, ua_, va_, aa_, true, c, R, band_);  // J_ itself is not written
      else
        sys_.evaluate(t_alpha, ua_, va_, aa_, true, c, R, Jm);
    };
    double scale = load_scale ? load_scale(t_alpha) : 0.0;
    if (!(scale > 0.0)) scale = 1.0;
    const double un = cur.u.norm();
    // Newmark from du = 0 starts at u_n, the state the previous step accepted: when the
    // Jacobian depends on u alone and h is unchanged, J_ (formed there with the last R)
    // is this step's first Jacobian bitwise; only R is evaluated.
    ws_.start_jacobian_current = jacobian_current_ && h == jacobian_h_ && af == 0.0 && am == 0.0 &&
                                 s_.predictor == StepPredictor::LastState && reuse_jacobian_;
    const NewtonReport rep =
        newton_solve(evaluate, du, J_, solver_, s_.newton, scale, ws_, [&](const Vector& d) { return un + d.norm(); });
    jacobian_current_ = rep.converged && rep.jacobian_current;
    jacobian_h_ = h;
    if (!rep.converged) {
      reason = rep.reason;
      return false;
    }
    kinematics(du, a1, v1);
    next.t = cur.t + h;
    next.u = cur.u + du;
    next.v = v1;
    next.a = a1;
    next.iterations = rep.iterations;
    if (!next.u.allFinite() || !next.v.allFinite() || !next.a.allFinite()) {
      reason = "the state became NaN or Inf";
      return false;
    }
    return true;
  }

  ResidualSystem& sys_;
  TimeIntegrationSettings s_;
  double am_ = 0, af_ = 0, gamma_ = 0.5, beta_ = 0.25;
  LinearSolver solver_;
  ResidualSystem::Matrix J_;
  NewtonWorkspace ws_;
  bool reuse_jacobian_ = false;    ///< the system's Jacobian depends on u alone
  bool jacobian_current_ = false;  ///< J_ is the Jacobian at the last accepted state
  double jacobian_h_ = 0.0;        ///< the step J_ was formed with
  Vector ua_, va_, aa_;
  double* band_ = nullptr;  ///< the solver's band storage when the system assembles into it
};

}  // namespace slidebeam
