#pragma once
// Cooperative cancellation: a process-wide flag that front ends set (the CLI's SIGINT
// handler, the Python module on KeyboardInterrupt) and solvers poll between Newton
// iterations, increments and time steps. A cancelled run stops cleanly and keeps every
// converged state, like any other early stop.
#include <atomic>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

inline std::atomic<bool>& cancellation_flag() noexcept {
  static std::atomic<bool> flag{false};
  return flag;
}
/// Async-signal-safe: only stores to a lock-free atomic.
inline void request_cancel() noexcept { cancellation_flag().store(true, std::memory_order_relaxed); }
inline void clear_cancel() noexcept { cancellation_flag().store(false, std::memory_order_relaxed); }
inline bool cancel_requested() noexcept { return cancellation_flag().load(std::memory_order_relaxed); }

/// A cancellation seen while a large model is set up (between the phases of a mesh of a
/// million elements, seconds apart). An AnalysisError, so that every run path ends it as
/// a stopped run; the case runner reports it as interrupted.
class Cancelled : public AnalysisError {
 public:
  Cancelled() : AnalysisError("interrupted while the model was set up") {}
};
inline void throw_if_cancel_requested() {
  if (cancel_requested()) throw Cancelled();
}

}  // namespace slidebeam
