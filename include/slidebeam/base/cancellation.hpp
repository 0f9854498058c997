#pragma once
// Cooperative cancellation: a process-wide flag that front ends set (the CLI's SIGINT
// handler, the Python module on KeyboardInterrupt) and solvers poll between Newton
// iterations, increments and time steps. A cancelled run stops cleanly and keeps every
// converged state, like any other early stop.
#include <atomic>

namespace slidebeam {

inline std::atomic<bool>& cancellation_flag() noexcept {
  static std::atomic<bool> flag{false};
  return flag;
}
/// Async-signal-safe: only stores to a lock-free atomic.
inline void request_cancel() noexcept { cancellation_flag().store(true, std::memory_order_relaxed); }
inline void clear_cancel() noexcept { cancellation_flag().store(false, std::memory_order_relaxed); }
inline bool cancel_requested() noexcept { return cancellation_flag().load(std::memory_order_relaxed); }

}  // namespace slidebeam
