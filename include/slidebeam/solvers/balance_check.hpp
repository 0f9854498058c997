#pragma once
// No silent garbage: every dynamic run checks its own energy balance, and a sliding run its
// reach, at every state it reports. A run that creates energy (the trapezoidal rule's
// growth in large-rotation dynamics, a Newton iterate on a spurious branch) or whose tip
// leaves the reach of its free length is stopped (or warned about), naming the time, the
// balance and the key that sets the threshold (docs/reliability.md "Balances").
//
// Energy: r(t) = E(t) - E(t0) - W(t), E the mechanical energy the run writes (kinetic +
// strain + gravity), W the work of loads and drive minus the damping work, integrated by
// the runner. Numerical dissipation (generalized-alpha, BDF, rho_inf < 1) makes r < 0 and
// is allowed; energy creation r > tol * scale is a violation, scale = max(|E(t0)|, max |E|,
// the work done in either direction so far) so that the test means the same for a free
// vibration and a driven run.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

enum class BalanceAction { Stop, Warn, Off };

struct BalanceCheckSettings {
  BalanceAction action = BalanceAction::Stop;
  double energy_tolerance = 0.05;  ///< energy created, as a fraction of the energy scale
  double reach_tolerance = 0.05;   ///< sliding runs: |tip - exit| <= L (1 + reach_tolerance)
};

class BalanceMonitor {
 public:
  explicit BalanceMonitor(const BalanceCheckSettings& s = {}) : s_(s) {}

  /// The next reported state: E its mechanical energy, W the net work done on the
  /// system since t0, W_abs the work in either direction (the integral of |power|).
  /// Throws AnalysisError on a violation (action Stop); with Warn the first one is kept.
  void energy(double t, double E, double W, double W_abs) {
    if (s_.action == BalanceAction::Off) return;
    if (!started_) {
      E0_ = E;
      started_ = true;
    }
    E_max_ = std::max(E_max_, std::abs(E));
    const double r = E - E0_ - W;
    const double scale = std::max({std::abs(E0_), E_max_, std::abs(W_abs)});
    if (std::isfinite(r) && !(r > s_.energy_tolerance * scale && r > 0.0)) return;
    std::ostringstream os;
    os << "energy balance violated at t = " << detail::format_value(t) << " s: E - E0 - W = " << detail::format_value(r)
       << " J was created by the time integration (" << detail::format_value(std::isfinite(r) && scale > 0 ? 100.0 * r / scale : r)
       << " % of the energy scale " << detail::format_value(scale)
       << " J; allowed: analysis.balance_tolerance = " << detail::format_value(s_.energy_tolerance)
       << "). The history is not physical from here on: use a smaller analysis.dt, integrator = \"energy-conserving\" (planar frames) "
          "or \"generalized-alpha\" with rho_inf < 1; analysis.balance_check = \"warn\" or \"off\" to go on";
    violated(os.str());
  }

  /// Sliding runs: the tip's distance from the channel exit against the free length L.
  void reach(double t, double distance, double L) {
    if (s_.action == BalanceAction::Off) return;
    if (std::isfinite(distance) && distance <= L * (1.0 + s_.reach_tolerance)) return;
    std::ostringstream os;
    os << "reach violated at t = " << detail::format_value(t) << " s: the tip is " << detail::format_value(distance)
       << " m from the channel exit, more than the free length L = " << detail::format_value(L)
       << " m allows (analysis.reach_tolerance = " << detail::format_value(s_.reach_tolerance)
       << " of axial strain): the solution has left the physical branch; use a smaller analysis.dt or a dissipative integrator; "
          "analysis.balance_check = \"warn\" or \"off\" to go on";
    violated(os.str());
  }

  /// The first violation when the action is Warn (empty: none).
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }

 private:
  void violated(const std::string& message) {
    if (s_.action == BalanceAction::Stop) throw AnalysisError(message);
    if (warnings_.empty()) warnings_.push_back(message);
  }

  BalanceCheckSettings s_;
  bool started_ = false;
  double E0_ = 0.0, E_max_ = 0.0;
  std::vector<std::string> warnings_;
};

}  // namespace slidebeam
