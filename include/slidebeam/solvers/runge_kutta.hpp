#pragma once
// Adaptive explicit Runge-Kutta for first-order systems y' = f(t, y): the embedded
// Dormand-Prince 5(4) pair (Dormand & Prince 1980; the method of MATLAB ode45), local
// extrapolation (the 5th-order solution is propagated), FSAL, standard step control
// err = ||(y5 - y4) / (atol + rtol max(|y_n|, |y_n+1|))||_rms <= 1 with factor
// 0.9 err^-1/5 limited to [0.2, 5]. The dissertation integrated the linear Galerkin
// model with IMSL's DIVPRK (a Runge-Kutta-Verner 5(6) code); any well-controlled
// embedded pair serves. Steps are shortened to land exactly on the output grid.
//
// `SecondOrderODE` turns any ResidualSystem R(t, u, v, a) = M(t,u) a + r(t, u, v) into
// y = [u; v], y' = [v; -M^-1 r] (R must be linear in a, as it is for every model here).
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/residual_system.hpp"

namespace slidebeam {

struct RungeKuttaSettings {
  double t_start = 0.0;
  double t_end = 0.0;
  double output_dt = 0.0;  ///< observer sees t_start + k output_dt (and t_end); 0: every accepted step
  double rtol = 1e-8;
  double atol = 1e-10;
  double h_initial = 0.0;  ///< 0: estimated from f
  double h_max = 0.0;      ///< 0: unlimited
  long max_steps = 50'000'000;
};

struct RungeKuttaReport {
  bool completed = false;
  long accepted = 0, rejected = 0, evaluations = 0;
  std::string message;
};

inline void validate(const RungeKuttaSettings& s) {
  require_finite("analysis.t_start", s.t_start);
  require_finite("analysis.t_end", s.t_end);
  if (!(s.t_end > s.t_start))
    throw InputError("analysis.t_end", "must be greater than t_start " + detail::format_value(s.t_start) + ", got " + detail::format_value(s.t_end));
  require_non_negative("analysis.output_dt", s.output_dt);
  require_relative_tolerance("analysis.rtol", s.rtol);
  require_positive("analysis.atol", s.atol);
  require_non_negative("analysis.h_initial", s.h_initial);
  require_non_negative("analysis.h_max", s.h_max);
}

/// Integrates y' = f(t, y) (f(t, y, dydt)) from s.t_start to s.t_end; `observer(t, y)`
/// sees the initial state and every output time. y holds the final state on return.
template <class F, class Observer>
RungeKuttaReport dormand_prince(F&& f, Eigen::VectorXd& y, const RungeKuttaSettings& s, Observer&& observer) {
  validate(s);
  // Butcher tableau of Dormand-Prince 5(4).
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  // error coefficients b - b* (b* the 4th-order weights)
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                   e7 = -1.0 / 40;
  const Eigen::Index n = y.size();
  Eigen::VectorXd k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), yt(n), y5(n), err(n);
  RungeKuttaReport rep;
  double t = s.t_start;
  f(t, y, k1);
  ++rep.evaluations;
  observer(t, y);
  double h = s.h_initial;
  if (!(h > 0.0)) {  // Hairer-Norsett-Wanner starting step
    const Eigen::ArrayXd sc = s.atol + s.rtol * y.array().abs();
    const double d0 = std::sqrt((y.array() / sc).square().mean()), d1 = std::sqrt((k1.array() / sc).square().mean());
    h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h = std::min(h, s.t_end - s.t_start);
  }
  if (s.h_max > 0.0) h = std::min(h, s.h_max);
  long k_out = 1;
  auto next_output = [&]() {
    if (!(s.output_dt > 0.0)) return s.t_end;
    return std::min(s.t_end, s.t_start + static_cast<double>(k_out) * s.output_dt);
  };
  double t_out = next_output();
  while (t < s.t_end) {
    if (rep.accepted + rep.rejected >= s.max_steps) {
      std::ostringstream os;
      os << "Runge-Kutta stopped at t = " << t << ": more than " << s.max_steps << " steps (stiff problem or tolerance too tight)";
      rep.message = os.str();
      return rep;
    }
    bool lands = false;
    double hs = h;
    if (t + hs >= t_out - 1e-12 * std::abs(t_out)) hs = t_out - t, lands = true;
    yt = y + hs * a21 * k1;
    f(t + c2 * hs, yt, k2);
    yt = y + hs * (a31 * k1 + a32 * k2);
    f(t + c3 * hs, yt, k3);
    yt = y + hs * (a41 * k1 + a42 * k2 + a43 * k3);
    f(t + c4 * hs, yt, k4);
    yt = y + hs * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    f(t + c5 * hs, yt, k5);
    yt = y + hs * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    f(t + hs, yt, k6);
    y5 = y + hs * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    f(t + hs, y5, k7);
    rep.evaluations += 6;
    err = hs * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const double en =
        std::sqrt((err.array() / (s.atol + s.rtol * y.array().abs().max(y5.array().abs()))).square().mean());
    if (!std::isfinite(en)) {
      std::ostringstream os;
      os << "Runge-Kutta: the state became NaN or Inf at t = " << t;
      rep.message = os.str();
      return rep;
    }
    const double fac = std::clamp(0.9 * std::pow(std::max(en, 1e-10), -0.2), 0.2, 5.0);
    if (en <= 1.0) {
      t = lands ? t_out : t + hs;
      y = y5;
      k1 = k7;  // FSAL
      ++rep.accepted;
      if (lands || !(s.output_dt > 0.0)) {
        observer(t, y);
        if (lands) {
          ++k_out;
          t_out = next_output();
        }
      }
      // keep the controller's step, not the one shortened to hit an output time
      h = (lands ? std::max(h, hs) : hs) * std::min(fac, 5.0);
    } else {
      ++rep.rejected;
      h = hs * std::max(fac, 0.2);
    }
    if (s.h_max > 0.0) h = std::min(h, s.h_max);
    if (h < 1e-14 * std::max(1.0, std::abs(t))) {
      std::ostringstream os;
      os << "Runge-Kutta: step size underflow at t = " << t;
      rep.message = os.str();
      return rep;
    }
  }
  rep.completed = true;
  return rep;
}

/// y = [u; v] form of a residual system (see the header comment). No allocation per call.
class SecondOrderODE {
 public:
  explicit SecondOrderODE(ResidualSystem& sys)
      : sys_(sys), n_(sys.size()), J_(sys.make_jacobian()), u_(n_), v_(n_), zero_(Eigen::VectorXd::Zero(n_)), R_(n_), M_(n_, n_),
        lu_(n_) {}
  int size() const noexcept { return 2 * n_; }
  void operator()(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    u_ = y.head(n_);
    v_ = y.tail(n_);
    sys_.evaluate(t, u_, v_, zero_, true, JacobianCoefficients{0.0, 0.0, 1.0}, &R_, &J_);
    if (J_.nonZeros() == static_cast<Eigen::Index>(n_) * n_)
      M_ = Eigen::Map<const Eigen::MatrixXd>(J_.valuePtr(), n_, n_);
    else
      M_ = Eigen::MatrixXd(J_);
    lu_.compute(M_);
    dy.head(n_) = v_;
    dy.tail(n_).noalias() = lu_.solve(-R_);
  }

 private:
  ResidualSystem& sys_;
  int n_;
  ResidualSystem::Matrix J_;
  Eigen::VectorXd u_, v_, zero_, R_;
  Eigen::MatrixXd M_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace slidebeam
