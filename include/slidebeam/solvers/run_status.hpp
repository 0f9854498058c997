#pragma once
// How every run ends, in one type: the results of statics, dynamics, sliding, Galerkin
// and 3D runs derive from it, so a runner passes its status on with one assignment
// (`out.status() = result.status()`) instead of copying field by field.
#include <string>
#include <vector>

namespace slidebeam {

struct RunStatus {
  bool completed = false;
  bool interrupted = false;  ///< stopped by a cancellation request (Ctrl-C); the converged states are kept
  std::string message;       ///< why the run stopped early (empty if completed)
  std::vector<std::string> warnings;  ///< balances violated in a run told to go on (analysis.balance_check = "warn")

  RunStatus& status() noexcept { return *this; }
  const RunStatus& status() const noexcept { return *this; }
};

}  // namespace slidebeam
