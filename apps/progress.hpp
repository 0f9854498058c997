#pragma once
// A one-line progress display for long runs of the CLI (issue #7): t / t_end, the step,
// Newton iterations per step, elapsed and estimated remaining time, on stderr, redrawn
// in place ('\r') at most 4 times a second and erased when the run ends. It is fed the
// rows the case runner streams, so it costs nothing per step beyond what the CSV does.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

#include "slidebeam/io/case_file.hpp"

namespace slidebeam::app {

/// True when `err` is the process's stderr and that is a terminal.
inline bool is_terminal(const std::ostream& err) {
#if defined(__unix__) || defined(__APPLE__)
  return &err == &std::cerr && isatty(STDERR_FILENO) == 1;
#else
  (void)err;
  return false;
#endif
}

class ProgressMeter {
 public:
  using Clock = std::chrono::steady_clock;

  /// What the first column runs over: time (t0 -> t1, fixed step dt or 0) or the load factor.
  struct Span {
    bool known = false;
    bool load_factor = false;  ///< statics: the first column is the load factor
    bool adaptive = false;     ///< IDA: rows are output times and iterations are per output
    double t0 = 0.0, t1 = 0.0, dt = 0.0;
  };

  /// `immediate`: draw from the first row (--progress); otherwise only once the run has
  /// taken 0.5 s, so that short runs on a terminal never flicker.
  ProgressMeter(std::ostream& os, bool enabled, bool immediate, Span span)
      : os_(os), enabled_(enabled), immediate_(immediate), span_(span), start_(Clock::now()) {}
  ~ProgressMeter() { finish(); }
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;

  void header(const std::vector<std::string>& cols) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (ix_t_ < 0 && (cols[i] == "t" || cols[i] == "load_factor")) ix_t_ = static_cast<int>(i);
      if (cols[i] == "iterations") ix_it_ = static_cast<int>(i);
    }
  }

  void row(const std::vector<double>& r) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    ++rows_;
    if (ix_t_ >= 0 && ix_t_ < static_cast<int>(r.size())) t_ = r[static_cast<std::size_t>(ix_t_)];
    if (rows_ == 1) {
      t_first_ = t_;
      first_ = now;
    } else if (ix_it_ >= 0 && ix_it_ < static_cast<int>(r.size())) {
      iterations_ += r[static_cast<std::size_t>(ix_it_)];  // the initial state has none
    }
    if (!immediate_ && now - start_ < std::chrono::milliseconds(500)) return;
    if (drawn_ && now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    draw(now);
  }

  /// Erases the line (idempotent).
  void finish() {
    if (!drawn_) return;
    os_ << '\r' << std::string(width_, ' ') << '\r' << std::flush;
    drawn_ = false;
    width_ = 0;
  }

  static std::string format_duration(double s) {
    char buf[64];
    if (!(s >= 0.0) || !std::isfinite(s)) return "?";
    if (s < 60.0) std::snprintf(buf, sizeof buf, "%.1f s", s);
    else if (s < 3600.0) std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60.0)));
    else std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600.0) / 60));
    return buf;
  }

  /// The progress line for the current state (without '\r').
  std::string line(Clock::time_point now) const {
    std::string s;
    char buf[160];
    const double span = span_.t1 - span_.t0;
    if (span_.known && span != 0.0) {
      const double frac = std::min(1.0, std::max(0.0, (t_ - span_.t0) / span));
      std::snprintf(buf, sizeof buf, span_.load_factor ? "load factor %.4g / %.4g (%.0f%%)" : "t = %.6g / %.6g s (%.0f%%)", t_, span_.t1,
                    100.0 * frac);
      s += buf;
      if (span_.dt > 0.0) {
        const long k = std::lround((t_ - span_.t0) / span_.dt);
        const long n = static_cast<long>(std::ceil(span / span_.dt - 1e-9));
        std::snprintf(buf, sizeof buf, "  %s %ld/%ld", span_.load_factor ? "increment" : span_.adaptive ? "output" : "step", k, n);
        s += buf;
      }
    } else {
      std::snprintf(buf, sizeof buf, "%ld rows", rows_);
      s += buf;
    }
    if (ix_it_ >= 0 && rows_ > 1) {
      std::snprintf(buf, sizeof buf, "  %.2f it/%s", iterations_ / static_cast<double>(rows_ - 1), span_.adaptive ? "output" : "step");
      s += buf;
    }
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    s += "  elapsed " + format_duration(elapsed);
    // Remaining: the rate since the first row (a sliding preload or setup is not extrapolated).
    const double done = t_ - t_first_, run = std::chrono::duration<double>(now - first_).count();
    if (span_.known && rows_ > 1 && done != 0.0 && run > 0.0) s += "  ~" + format_duration((span_.t1 - t_) / done * run) + " left";
    return s;
  }

 private:
  void draw(Clock::time_point now) {
    std::string s = line(now);
    const std::size_t w = s.size();
    if (w < width_) s += std::string(width_ - w, ' ');  // overwrite a longer previous line
    width_ = std::max(width_, w);
    os_ << '\r' << s << std::flush;
    drawn_ = true;
  }

  std::ostream& os_;
  bool enabled_, immediate_;
  Span span_;
  Clock::time_point start_, first_, last_;
  int ix_t_ = -1, ix_it_ = -1;
  long rows_ = 0;
  double t_ = 0.0, t_first_ = 0.0, iterations_ = 0.0;
  bool drawn_ = false;
  std::size_t width_ = 0;
};

/// The span of a case's first output column, for the progress line.
inline ProgressMeter::Span progress_span(const io::CaseSpec& c) {
  ProgressMeter::Span s;
  s.known = true;
  std::visit(overloaded{[&](const io::SlidingCase& m) {
                          const TimeIntegrationSettings& t = m.run.time;
                          s.t0 = t.t_start;
                          s.t1 = t.t_end;
                          s.dt = t.dt;
                          s.adaptive = m.ida.enabled;
                        },
                        [&](const io::GalerkinCase& m) {
                          s.t0 = m.run.t_start;
                          s.t1 = m.run.t_end;
                          s.dt = m.run.dt;  // 0 for the adaptive Runge-Kutta solver
                        },
                        [&](const io::FrameCase& m) {
                          if (m.dynamic) {
                            s.t0 = m.dyn.settings.t_start;
                            s.t1 = m.dyn.settings.t_end;
                            s.dt = m.dyn.settings.dt;
                            s.adaptive = m.dyn.ida.enabled;
                          } else {
                            s.load_factor = true;
                            s.t1 = m.analysis.final_load_factor;
                            s.dt = m.analysis.increments > 0 ? s.t1 / m.analysis.increments : 0.0;
                          }
                        },
                        [&](const io::Frame3DCase&) { s.known = false; }},  // rows and elapsed time only
             c.model);
  return s;
}

}  // namespace slidebeam::app
