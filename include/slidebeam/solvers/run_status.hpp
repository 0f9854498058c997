#pragma once
// How every run ends, in one type: the results of statics, dynamics, sliding, Galerkin
// and 3D runs derive from it, so a runner passes its status on with one assignment
// (`out.status() = result.status()`) instead of copying field by field.
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace slidebeam {

struct RunStatus {
  bool completed = false;
  bool interrupted = false;  ///< stopped by a cancellation request (Ctrl-C); the converged states are kept
  std::string message;       ///< why the run stopped early (empty if completed)
  std::vector<std::string> warnings;  ///< balances violated in a run told to go on (analysis.balance_check = "warn")
  std::vector<std::string> notes;     ///< facts about a run that completed (e.g. the energy-conserving step audit)

  RunStatus& status() noexcept { return *this; }
  const RunStatus& status() const noexcept { return *this; }
};

/// What a run that stopped early kept, for its message: "no state kept", "results up to
/// t = T kept" (a time history) or "N converged states kept, the last at load factor L"
/// (statics: `count` includes the unloaded first state). 10 significant digits.
inline std::string kept_states(std::size_t count, bool time_history, double last) {
  std::ostringstream os;
  os.precision(10);
  if (count == 0)
    os << "no state kept";
  else if (time_history)
    os << "results up to t = " << last << " kept";
  else
    os << count - 1 << " converged states kept, the last at load factor " << last;
  return os.str();
}

/// Ends a run that an error thrown from inside it stopped (an AnalysisError of a solver or
/// element, a load history that turns NaN) like a failed step: not completed, the error's
/// message and what was kept (kept_states). The caller keeps the converged states.
inline void stop_on_error(RunStatus& status, const std::exception& e, const std::string& kept) {
  status.completed = false;
  status.interrupted = false;
  status.message = std::string(e.what()) + "; " + kept;
}

}  // namespace slidebeam
