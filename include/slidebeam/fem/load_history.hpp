#pragma once
// Load histories f(t) that scale nodal loads in dynamic analyses (section 2.2.2.4 uses a
// rectangular pulse, a ramp to an infinite-duration load, a ramp-ramp (triangular) load
// after Simo & Vu-Quoc 1986, and suddenly applied loads of finite or infinite duration).
#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

enum class HistoryKind {
  Constant,         ///< f = 1 for t >= 0 (suddenly applied, infinite duration)
  Step,             ///< f = 0 before t1, 1 after
  Ramp,             ///< f = t / t1 (unbounded)
  RampConstant,     ///< f = min(t / t1, 1): ramp then infinite-duration load
  RampRamp,         ///< triangle: 0 -> 1 at t1 -> 0 at t2, 0 after
  RectangularPulse, ///< f = 1 for t1 <= t < t2, else 0
  FiniteDuration,   ///< f = 1 for 0 <= t < t1, else 0
  Table             ///< piecewise-linear through (times, values); constant beyond the ends
};

struct LoadHistory {
  HistoryKind kind = HistoryKind::Constant;
  double t1 = 0.0, t2 = 0.0;
  std::vector<double> times, values;

  double operator()(double t) const {
    switch (kind) {
      case HistoryKind::Constant: return t >= 0.0 ? 1.0 : 0.0;
      case HistoryKind::Step: return t >= t1 ? 1.0 : 0.0;
      case HistoryKind::Ramp: return t / t1;
      case HistoryKind::RampConstant: return std::clamp(t / t1, 0.0, 1.0);
      case HistoryKind::RampRamp:
        if (t <= 0.0 || t >= t2) return 0.0;
        return t <= t1 ? t / t1 : (t2 - t) / (t2 - t1);
      case HistoryKind::RectangularPulse: return (t >= t1 && t < t2) ? 1.0 : 0.0;
      case HistoryKind::FiniteDuration: return (t >= 0.0 && t < t1) ? 1.0 : 0.0;
      case HistoryKind::Table: {
        if (t <= times.front()) return values.front();
        if (t >= times.back()) return values.back();
        const auto it = std::upper_bound(times.begin(), times.end(), t);
        const std::size_t i = static_cast<std::size_t>(it - times.begin());
        const double w = (t - times[i - 1]) / (times[i] - times[i - 1]);
        return values[i - 1] + w * (values[i] - values[i - 1]);
      }
    }
    return 0.0;
  }

  /// Checks the parameters; `field` names the history in errors.
  void validate(const std::string& field) const {
    switch (kind) {
      case HistoryKind::Ramp:
      case HistoryKind::RampConstant:
      case HistoryKind::FiniteDuration: require_positive(field + ".t1", t1); break;
      case HistoryKind::Step: require_finite(field + ".t1", t1); break;
      case HistoryKind::RampRamp:
        require_positive(field + ".t1", t1);
        require_finite(field + ".t2", t2);  // t2 = inf: a ramp inf/inf (use a step or ramp-constant history)
        if (!(t2 > t1)) throw InputError(field + ".t2", "must be greater than t1 = " + detail::format_value(t1) + ", got " + detail::format_value(t2));
        break;
      case HistoryKind::RectangularPulse:
        require_finite(field + ".t1", t1);
        require_finite(field + ".t2", t2);  // t2 = inf: a ramp inf/inf (use a step or ramp-constant history)
        if (!(t2 > t1)) throw InputError(field + ".t2", "must be greater than t1 = " + detail::format_value(t1) + ", got " + detail::format_value(t2));
        break;
      case HistoryKind::Table:
        if (times.size() < 2 || times.size() != values.size())
          throw InputError(field, "a table needs at least two (time, value) pairs of equal length");
        for (std::size_t i = 0; i < times.size(); ++i) {
          require_finite(field + ".times", times[i]);
          require_finite(field + ".values", values[i]);
          if (i > 0 && !(times[i] > times[i - 1]))
            throw InputError(field + ".times", "must increase strictly, got " + detail::format_value(times[i - 1]) + " then " + detail::format_value(times[i]));
        }
        break;
      case HistoryKind::Constant: break;
    }
  }

  /// The times where f jumps or its slope does (0 for the histories that switch on at
  /// t = 0, t1, t2, a table's times). An adaptive integrator stops there and restarts
  /// (IdaSettings::breakpoints): stepping over a jump fails its error test, and a kink
  /// costs it error-test failures and order drops.
  std::vector<double> breakpoints() const {
    switch (kind) {
      case HistoryKind::Constant: return {0.0};
      case HistoryKind::Step: return {t1};
      case HistoryKind::Ramp: return {};
      case HistoryKind::RampConstant:
      case HistoryKind::FiniteDuration: return {0.0, t1};
      case HistoryKind::RampRamp: return {0.0, t1, t2};
      case HistoryKind::RectangularPulse: return {t1, t2};
      case HistoryKind::Table: return times;
    }
    return {};
  }

  std::function<double(double)> function() const {
    LoadHistory copy = *this;
    return [copy](double t) { return copy(t); };
  }
};

inline const std::vector<std::pair<std::string, HistoryKind>>& history_names() {
  static const std::vector<std::pair<std::string, HistoryKind>> names = {
      {"constant", HistoryKind::Constant},          {"step", HistoryKind::Step},
      {"ramp", HistoryKind::Ramp},                  {"ramp-constant", HistoryKind::RampConstant},
      {"ramp-ramp", HistoryKind::RampRamp},         {"rectangular-pulse", HistoryKind::RectangularPulse},
      {"finite-duration", HistoryKind::FiniteDuration}, {"table", HistoryKind::Table}};
  return names;
}

}  // namespace slidebeam
