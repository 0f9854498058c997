#pragma once
// Prescribed axial motion L(t) of a sliding beam (length outside the channel) with its
// derivatives V = dL/dt, dV/dt and d2V/dt2. Shared by the Galerkin modal models
// (chapter 4) and the variable-domain finite elements (chapter 5); it knows nothing
// of either. Laws of the dissertation:
//   quadratic    (4.1.32)/(6.1.2): L = L0 + V0 t + a0 t^2 / 2
//   repositional (4.1.33)/(6.1.3): L = L0 + (c0/t0) [t - t0/(2 pi) sin(2 pi t / t0)]
//   perturbed    (4.1.34)/(6.1.4): L = L0 (1 + eps sin(omega_hat t)) + V0 t
//   perturbed, instantaneous omega_hat (the text's "omega_hat = 11 omega_1, omega_1 the
//                instantaneous fundamental frequency", 4.1.4.3 / 4.2.3.1 / 6.1.3):
//                L = L0 (1 + eps sin phi(t)) + V0 t, phi = int_0^t omega_hat, omega_hat(t) =
//                K / Lbar(t)^2 with Lbar = L0 + V0 t (K = k beta_1^2 sqrt(EI / rho A), so
//                omega_hat = k omega_1(Lbar), (4.1.31)); phi = K t / (L0 Lbar) in closed form
//   parabolic    (6.1.5):          L = alpha sqrt(t)  (V infinite at t = 0: rejected there)
//   periodic     (6.5.1):          L = L0 (1 - a cos(omega t))
//   point-to-point (not in the text): L0 -> L1 over [t0, t0 + T] along the septic smooth step
//                L = L0 + (L1 - L0) f(s), s = (t - t0) / T, f = 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7,
//                f' = 140 s^3 (1 - s)^3: V, dV/dt and the jerk d2V/dt2 continuous (zero at both
//                ends), |V| <= 2.1875 |dL| / T, |dV/dt| <= 7.5132 |dL| / T^2, |d2V/dt2| <= 52.5 |dL| / T^3
//   table        (not in the text): L(t) tabulated, a not-a-knot cubic spline (base/cubic_spline.hpp):
//                V, dV/dt continuous and the derivatives of the same interpolant
//   user-defined: L, V, dV/dt as std::function (d2V/dt2 by central differences of dV/dt
//                 unless given).
// The perturbed law's omega_hat is a constant; the dissertation's "11 omega_1" is either the
// caller's choice of constant (e.g. 11 beta_1^2 sqrt(EI / (rho A L0^4))) or, with
// perturbed_instantaneous, 11 omega_1 of the mean length L0 + V0 t. The mean length, not
// L(t) itself: the eps-ripple of L is the perturbation, and omega_1(L(t)) would make the
// phase an implicit ODE whose frequency follows its own ripple.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "slidebeam/base/cubic_spline.hpp"
#include "slidebeam/base/error.hpp"

namespace slidebeam {

/// Axial state at one instant: length, velocity and its first two time derivatives.
struct AxialState {
  double L = 0.0;    ///< free length outside the channel [m]
  double V = 0.0;    ///< dL/dt [m/s]
  double dV = 0.0;   ///< dV/dt [m/s^2]
  double d2V = 0.0;  ///< d2V/dt2 [m/s^3]
};

class AxialMotion {
 public:
  enum class Kind { Quadratic, Repositional, Perturbed, PerturbedInstantaneous, Parabolic, Periodic, PointToPoint, Table, User };
  using Function = std::function<double(double)>;

  /// (4.1.32)/(6.1.2): L = L0 + V0 t + a0 t^2 / 2.
  static AxialMotion quadratic(double L0, double V0, double a0 = 0.0) {
    require_positive("axial_motion.L0", L0);
    require_finite("axial_motion.V0", V0);
    require_finite("axial_motion.a0", a0);
    AxialMotion m(Kind::Quadratic);
    m.p_[0] = L0, m.p_[1] = V0, m.p_[2] = a0;
    return m;
  }
  /// (4.1.33)/(6.1.3): L = L0 + (c0/t0) [t - t0/(2 pi) sin(2 pi t/t0)]; c0 < 0 retracts.
  static AxialMotion repositional(double L0, double c0, double t0) {
    require_positive("axial_motion.L0", L0);
    require_finite("axial_motion.c0", c0);
    require_positive("axial_motion.t0", t0);
    AxialMotion m(Kind::Repositional);
    m.p_[0] = L0, m.p_[1] = c0, m.p_[2] = t0;
    return m;
  }
  /// (4.1.34)/(6.1.4): L = L0 (1 + eps sin(omega_hat t)) + V0 t.
  static AxialMotion perturbed(double L0, double eps, double omega_hat, double V0) {
    require_positive("axial_motion.L0", L0);
    require_finite("axial_motion.eps", eps);
    require_non_negative("axial_motion.omega_hat", omega_hat);
    require_finite("axial_motion.V0", V0);
    AxialMotion m(Kind::Perturbed);
    m.p_[0] = L0, m.p_[1] = eps, m.p_[2] = omega_hat, m.p_[3] = V0;
    return m;
  }
  /// (4.1.34)/(6.1.4) with omega_hat tracking omega_1 of the mean length Lbar = L0 + V0 t:
  /// omega_hat(t) = K / Lbar^2 (K [m^2/s] = k beta_1^2 sqrt(EI / rho A) for omega_hat = k omega_1),
  /// phase phi(t) = int_0^t omega_hat = K t / (L0 Lbar), L = L0 (1 + eps sin phi) + V0 t.
  /// With V0 = 0 it is perturbed(L0, eps, K / L0^2, 0). Lbar must stay positive: at(t) is not
  /// finite where it is not (check_bounds reports the time).
  static AxialMotion perturbed_instantaneous(double L0, double eps, double K, double V0) {
    require_positive("axial_motion.L0", L0);
    require_finite("axial_motion.eps", eps);
    require_non_negative("axial_motion.K", K);
    require_finite("axial_motion.V0", V0);
    AxialMotion m(Kind::PerturbedInstantaneous);
    m.p_[0] = L0, m.p_[1] = eps, m.p_[2] = K, m.p_[3] = V0;
    return m;
  }
  /// Phase phi(t) of the perturbed laws (omega_hat t for the fixed one); 0 for the others.
  double perturbation_phase(double t) const {
    if (kind_ == Kind::Perturbed) return p_[2] * t;
    if (kind_ == Kind::PerturbedInstantaneous) return p_[2] * t / (p_[0] * (p_[0] + p_[3] * t));
    return 0.0;
  }
  /// (6.1.5): L = alpha sqrt(t), the similarity solution of Tabarrok et al. (1974).
  /// V = alpha / (2 sqrt t) is infinite at t = 0: evaluating at t <= 0 throws; start the
  /// analysis at some t_start > 0 (L(t_start) = alpha sqrt(t_start)).
  static AxialMotion parabolic(double alpha) {
    require_positive("axial_motion.alpha", alpha);
    AxialMotion m(Kind::Parabolic);
    m.p_[0] = alpha;
    return m;
  }
  /// (6.5.1): L = L0 (1 - a cos(omega t)), |a| < 1.
  static AxialMotion periodic(double L0, double a, double omega) {
    require_positive("axial_motion.L0", L0);
    require_finite("axial_motion.a", a);
    if (!(std::abs(a) < 1.0))
      throw InputError("axial_motion.a", "must satisfy |a| < 1 (L would reach zero), got " + detail::format_value(a));
    require_non_negative("axial_motion.omega", omega);
    AxialMotion m(Kind::Periodic);
    m.p_[0] = L0, m.p_[1] = a, m.p_[2] = omega;
    return m;
  }
  /// From L0 to L1 over [t0, t0 + T] along the septic smooth step (header comment); L0 before,
  /// L1 after.
  static AxialMotion point_to_point(double L0, double L1, double T, double t0 = 0.0) {
    require_positive("axial_motion.L0", L0);
    require_positive("axial_motion.L1", L1);
    require_positive("axial_motion.duration", T);
    require_finite("axial_motion.t0", t0);
    AxialMotion m(Kind::PointToPoint);
    m.p_[0] = L0, m.p_[1] = L1, m.p_[2] = T, m.p_[3] = t0;
    return m;
  }
  /// L(t) through the points (times[i], lengths[i]) (times strictly increasing), the
  /// not-a-knot cubic spline; outside the table the end cubics continue (validate the
  /// analysis span against table_span()).
  static AxialMotion table(std::vector<double> times, std::vector<double> lengths) {
    AxialMotion m(Kind::Table);
    m.spline_ = std::make_shared<const CubicSpline>(std::move(times), std::move(lengths), "axial_motion.times");
    return m;
  }
  /// The first and last tabulated time of a table law ({-inf, inf} for the others).
  std::pair<double, double> table_span() const {
    if (kind_ == Kind::Table) return {spline_->front(), spline_->back()};
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
  /// A user law with its derivatives; d2V (optional) defaults to central differences of dV.
  static AxialMotion user(Function L, Function V, Function dV, Function d2V = {}) {
    if (!L) throw InputError("axial_motion.L", "the user-defined length function is empty");
    if (!V) throw InputError("axial_motion.V", "the user-defined velocity function is empty");
    if (!dV) throw InputError("axial_motion.dV", "the user-defined acceleration function is empty");
    AxialMotion m(Kind::User);
    m.L_ = std::move(L), m.V_ = std::move(V), m.dV_ = std::move(dV), m.d2V_ = std::move(d2V);
    return m;
  }
  /// Constant length (V = 0): the fixed beam.
  static AxialMotion constant(double L0) { return quadratic(L0, 0.0, 0.0); }

  Kind kind() const noexcept { return kind_; }

  /// L, V, dV/dt, d2V/dt2 at time t [s].
  AxialState at(double t) const {
    AxialState s;
    constexpr double two_pi = 6.283185307179586476925286766559;
    switch (kind_) {
      case Kind::Quadratic:
        s.L = p_[0] + p_[1] * t + 0.5 * p_[2] * t * t;
        s.V = p_[1] + p_[2] * t;
        s.dV = p_[2];
        s.d2V = 0.0;
        break;
      case Kind::Repositional: {
        const double c0 = p_[1], t0 = p_[2], w = two_pi / t0, r = c0 / t0;
        s.L = p_[0] + r * (t - std::sin(w * t) / w);
        s.V = r * (1.0 - std::cos(w * t));
        s.dV = r * w * std::sin(w * t);
        s.d2V = r * w * w * std::cos(w * t);
        break;
      }
      case Kind::Perturbed: {
        const double L0 = p_[0], e = p_[1], w = p_[2];
        s.L = L0 * (1.0 + e * std::sin(w * t)) + p_[3] * t;
        s.V = L0 * e * w * std::cos(w * t) + p_[3];
        s.dV = -L0 * e * w * w * std::sin(w * t);
        s.d2V = -L0 * e * w * w * w * std::cos(w * t);
        break;
      }
      case Kind::PerturbedInstantaneous: {
        const double L0 = p_[0], e = p_[1], K = p_[2], V0 = p_[3];
        const double lb = L0 + V0 * t;
        if (!(lb > 0.0)) {  // omega_1 of a zero mean length: no finite state (check_bounds names the time)
          s.L = s.V = s.dV = s.d2V = std::numeric_limits<double>::quiet_NaN();
          break;
        }
        const double ph = K * t / (L0 * lb);             // int_0^t K / lb^2
        const double w = K / (lb * lb);                   // d phi / dt
        const double w1 = -2.0 * V0 * w / lb;             // d2 phi / dt2
        const double w2 = 6.0 * V0 * V0 * w / (lb * lb);  // d3 phi / dt3
        const double sn = std::sin(ph), cs = std::cos(ph), a = L0 * e;
        s.L = L0 + a * sn + V0 * t;
        s.V = a * cs * w + V0;
        s.dV = a * (cs * w1 - sn * w * w);
        s.d2V = a * (cs * w2 - cs * w * w * w - 3.0 * sn * w * w1);
        break;
      }
      case Kind::Parabolic: {
        if (!(t > 0.0))
          throw InputError("axial_motion.t", "the parabolic law L = alpha sqrt(t) (6.1.5) has an infinite velocity at t = 0; "
                                             "evaluate it only for t > 0 (start the analysis at t_start > 0), got t = " +
                                                 detail::format_value(t));
        const double a = p_[0], r = std::sqrt(t);
        s.L = a * r;
        s.V = 0.5 * a / r;
        s.dV = -0.25 * a / (r * t);
        s.d2V = 0.375 * a / (r * t * t);
        break;
      }
      case Kind::Periodic: {
        const double L0 = p_[0], a = p_[1], w = p_[2];
        s.L = L0 * (1.0 - a * std::cos(w * t));
        s.V = L0 * a * w * std::sin(w * t);
        s.dV = L0 * a * w * w * std::cos(w * t);
        s.d2V = -L0 * a * w * w * w * std::sin(w * t);
        break;
      }
      case Kind::PointToPoint: {
        const double L0 = p_[0], dL = p_[1] - p_[0], T = p_[2];
        const double x = (t - p_[3]) / T;
        if (!(x > 0.0)) {
          s.L = L0;
        } else if (!(x < 1.0)) {
          s.L = p_[1];
        } else {
          const double u = 1.0 - x, x2 = x * x;
          s.L = L0 + dL * x2 * x2 * (35.0 + x * (-84.0 + x * (70.0 - 20.0 * x)));
          s.V = dL * 140.0 * x2 * x * u * u * u / T;
          s.dV = dL * 420.0 * x2 * u * u * (1.0 - 2.0 * x) / (T * T);
          s.d2V = dL * 840.0 * x * u * (5.0 * x2 - 5.0 * x + 1.0) / (T * T * T);
        }
        break;
      }
      case Kind::Table: {
        const auto d = spline_->at(t);
        s.L = d[0], s.V = d[1], s.dV = d[2], s.d2V = d[3];
        break;
      }
      case Kind::User: {
        s.L = L_(t);
        s.V = V_(t);
        s.dV = dV_(t);
        if (d2V_) {
          s.d2V = d2V_(t);
        } else {
          const double h = 1e-5 * std::max(1.0, std::abs(t));
          s.d2V = (dV_(t + h) - dV_(t - h)) / (2 * h);
        }
        break;
      }
    }
    return s;
  }
  double L(double t) const { return at(t).L; }
  double V(double t) const { return at(t).V; }
  double dV(double t) const { return at(t).dV; }

  /// Throws InputError naming the first time in [t0, t1] at which L(t) leaves
  /// [L_min, L_max] (or is not finite). The span is sampled densely (at least 4096
  /// samples and 64 per period of the oscillating laws) and the crossing is located by
  /// bisection to 1e-9 of the span.
  void check_bounds(double t0, double t1, double L_min, double L_max) const {
    require_finite("analysis.t_start", t0);
    require_finite("analysis.t_end", t1);
    if (!(t1 >= t0)) throw InputError("analysis.t_end", "must be >= t_start " + detail::format_value(t0) + ", got " + detail::format_value(t1));
    if (!std::isfinite(t1 - t0))  // e.g. t_end = 1e308: the samples below would overflow to inf
      throw InputError("analysis.t_end", "the analysis span t_end - t_start is not a finite number of seconds, got " +
                                             detail::format_value(t1));
    require_non_negative("axial_motion.L_min", L_min);
    if (!(L_max > L_min))
      throw InputError("axial_motion.L_max", "must exceed L_min " + detail::format_value(L_min) + ", got " + detail::format_value(L_max));
    if (kind_ == Kind::Parabolic && !(t0 > 0.0))
      throw InputError("analysis.t_start", "the parabolic law L = alpha sqrt(t) (6.1.5) is singular at t = 0: t_start must be > 0, got " +
                                               detail::format_value(t0));
    auto bad = [&](double t) {
      const double l = at(t).L;
      return !std::isfinite(l) || l < L_min || l > L_max;
    };
    double period = std::numeric_limits<double>::infinity();
    constexpr double two_pi = 6.283185307179586476925286766559;
    if (kind_ == Kind::Repositional) period = p_[2];
    if (kind_ == Kind::Perturbed && p_[2] > 0) period = two_pi / p_[2];
    if (kind_ == Kind::PerturbedInstantaneous && p_[2] > 0) {  // shortest period: at the smallest mean length
      const double lb = std::min(p_[0] + p_[3] * t0, p_[0] + p_[3] * t1);
      if (lb > 0.0) period = two_pi * lb * lb / p_[2];
    }
    if (kind_ == Kind::Periodic && p_[2] > 0) period = two_pi / p_[2];
    if (kind_ == Kind::PointToPoint) period = p_[2];
    double n = 4096.0;
    if (std::isfinite(period)) n = std::max(n, 64.0 * (t1 - t0) / period);
    if (kind_ == Kind::Table) n = std::max(n, 64.0 * static_cast<double>(spline_->size()));
    n = std::min(n, 1e7);
    const long ns = static_cast<long>(std::ceil(n));
    double prev = t0;
    for (long k = 0; k <= ns; ++k) {
      const double t = (k == ns) ? t1 : t0 + (t1 - t0) * (static_cast<double>(k) / static_cast<double>(ns));
      if (bad(t)) {
        double lo = prev, hi = t;  // lo is inside (or t0 itself is outside)
        if (k > 0) {
          while (hi - lo > 1e-9 * std::max(t1 - t0, 1e-300)) {
            const double mid = lo + 0.5 * (hi - lo);  // no overflow for huge times
            (bad(mid) ? hi : lo) = mid;
          }
        }
        const double l = at(hi).L;
        throw InputError("axial_motion", "the free length L(t) leaves [" + detail::format_value(L_min) + ", " +
                                             detail::format_value(L_max) + "] at t = " + detail::format_value(hi) +
                                             " s (L = " + detail::format_value(l) + " m) inside the analysis span [" +
                                             detail::format_value(t0) + ", " + detail::format_value(t1) + "] s");
      }
      prev = t;
    }
  }

 private:
  explicit AxialMotion(Kind k) : kind_(k) {}
  Kind kind_;
  double p_[4] = {0, 0, 0, 0};
  Function L_, V_, dV_, d2V_;
  std::shared_ptr<const CubicSpline> spline_;  ///< the table law (shared: motions are copied by value)
};

}  // namespace slidebeam
