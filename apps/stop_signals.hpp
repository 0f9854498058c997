#pragma once
// The signals that stop a CLI run cleanly: SIGINT (Ctrl-C), SIGTERM and SIGHUP (how batch
// schedulers and closed terminals end a job). Each only sets the solvers' cancellation
// flag and records which signal came; the run stops at the next iteration, the CSV keeps
// every converged row and the exit code is 128 + the signal number (130, 143, 129).
#include <atomic>
#include <csignal>

#include "slidebeam/base/cancellation.hpp"

namespace slidebeam::app {

namespace detail {
inline std::atomic<int>& stop_signal() noexcept {
  static std::atomic<int> s{0};
  return s;
}
extern "C" inline void on_stop_signal(int sig) {  // async-signal-safe: two lock-free stores
  stop_signal().store(sig, std::memory_order_relaxed);
  request_cancel();
}
}  // namespace detail

/// The signal that stopped the run (0: none).
inline int received_stop_signal() noexcept { return detail::stop_signal().load(std::memory_order_relaxed); }

inline const char* stop_signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT, Ctrl-C";
    case SIGTERM: return "SIGTERM";
#if defined(SIGHUP)
    case SIGHUP: return "SIGHUP";
#endif
    default: return "a signal";
  }
}

/// Routes SIGINT, SIGTERM and SIGHUP to the cancellation flag while alive and restores the
/// previous dispositions (e.g. Python's handlers when the CLI runs as the console script)
/// afterwards. One-shot (SA_RESETHAND): a second signal, should the run not stop promptly,
/// ends the process the default way. A signal ignored when the guard is made (nohup, a
/// background job) stays ignored.
class StopSignalGuard {
 public:
  StopSignalGuard() {
    clear_cancel();
    detail::stop_signal().store(0, std::memory_order_relaxed);
    for (int i = 0; i < kCount; ++i) install(i);
  }
  ~StopSignalGuard() {
    for (int i = 0; i < kCount; ++i) restore(i);
    clear_cancel();
  }
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
#if defined(__unix__) || defined(__APPLE__)
  static constexpr int kCount = 3;
  static constexpr int kSignals[kCount] = {SIGINT, SIGTERM, SIGHUP};
  void install(int i) {
    struct sigaction sa {};
    sa.sa_handler = &detail::on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    if (sigaction(kSignals[i], nullptr, &old_[i]) == 0 && old_[i].sa_handler != SIG_IGN)
      installed_[i] = sigaction(kSignals[i], &sa, nullptr) == 0;
  }
  void restore(int i) {
    if (installed_[i]) sigaction(kSignals[i], &old_[i], nullptr);
  }
  struct sigaction old_[kCount] {};
#else
  static constexpr int kCount = 2;
  static constexpr int kSignals[kCount] = {SIGINT, SIGTERM};
  void install(int i) {
    old_[i] = std::signal(kSignals[i], &detail::on_stop_signal);
    installed_[i] = old_[i] != SIG_ERR;
    if (installed_[i] && old_[i] == SIG_IGN) std::signal(kSignals[i], SIG_IGN), installed_[i] = false;
  }
  void restore(int i) {
    if (installed_[i]) std::signal(kSignals[i], old_[i]);
  }
  void (*old_[kCount])(int) = {};
#endif
  bool installed_[kCount] = {};
};

}  // namespace slidebeam::app
