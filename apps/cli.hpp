#pragma once
// The slidebeam command line: parses arguments, loads a case (file or built-in
// example), runs it through the library's case runner and writes the CSV. Shared by the
// native executable and the Python console script, so both behave identically.
// `--set key=value` overrides case fields before validation (io/case_overrides.hpp); the
// progress line of long runs lives in progress.hpp.
//
// Exit codes: 0 success; 1 internal error; 2 bad input or usage; 3 the analysis stopped
// early (the CSV holds every converged state); 130 interrupted by Ctrl-C (SIGINT) during
// `run` (the CSV holds every converged state, as for 3).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "progress.hpp"
#include "slidebeam_builtin_examples.hpp"

namespace slidebeam::app {

enum ExitCode : int { kOk = 0, kInternalError = 1, kBadInput = 2, kAnalysisFailed = 3, kInterrupted = 130 };

namespace detail {
/// SIGINT handler: only sets the lock-free cancellation flag (async-signal-safe). The
/// solvers poll it and stop cleanly at the next iteration, keeping every converged state.
extern "C" inline void on_sigint(int) { request_cancel(); }
}  // namespace detail

/// Routes SIGINT to slidebeam::request_cancel() while alive and restores the previous
/// disposition (e.g. Python's handler when the CLI runs as the console script) afterwards.
/// The handler is one-shot (SA_RESETHAND): a second Ctrl-C, should the run not stop
/// promptly, terminates the process the default way. If SIGINT was ignored when the
/// guard was made (a background job), it stays ignored.
class SigintGuard {
 public:
  SigintGuard() {
    clear_cancel();
#if defined(__unix__) || defined(__APPLE__)
    struct sigaction sa {};
    sa.sa_handler = &detail::on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    if (sigaction(SIGINT, nullptr, &old_) == 0 && old_.sa_handler != SIG_IGN) installed_ = sigaction(SIGINT, &sa, nullptr) == 0;
#else
    old_ = std::signal(SIGINT, &detail::on_sigint);
    installed_ = old_ != SIG_ERR;
    if (installed_ && old_ == SIG_IGN) std::signal(SIGINT, SIG_IGN), installed_ = false;
#endif
  }
  ~SigintGuard() {
#if defined(__unix__) || defined(__APPLE__)
    if (installed_) sigaction(SIGINT, &old_, nullptr);
#else
    if (installed_) std::signal(SIGINT, old_);
#endif
    clear_cancel();
  }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
#if defined(__unix__) || defined(__APPLE__)
  struct sigaction old_ {};
#else
  void (*old_)(int) = nullptr;
#endif
  bool installed_ = false;
};

inline const char* find_example(const std::string& name) {
  for (const auto& [n, text] : builtin_examples())
    if (name == n) return text;
  return nullptr;
}

inline std::vector<std::string> example_names() {
  std::vector<std::string> names;
  for (const auto& e : builtin_examples()) names.emplace_back(e.first);
  return names;
}

inline void print_table(std::ostream& out, const io::ResultTable& t, std::size_t max_rows = 12) {
  char buf[64];
  std::vector<int> width;
  for (const auto& c : t.columns) {
    width.push_back(std::max(14, static_cast<int>(c.size()) + 2));  // names never run together
    std::snprintf(buf, sizeof buf, "%*s", width.back(), c.c_str());
    out << buf;
  }
  out << '\n';
  const std::size_t n = t.rows.size();
  std::vector<std::size_t> pick;
  if (n <= max_rows) {
    for (std::size_t i = 0; i < n; ++i) pick.push_back(i);
  } else {
    for (std::size_t k = 0; k + 1 < max_rows; ++k) pick.push_back(k * (n - 1) / (max_rows - 1));
    pick.push_back(n - 1);
  }
  for (std::size_t i : pick) {
    for (std::size_t j = 0; j < t.rows[i].size(); ++j) {
      std::snprintf(buf, sizeof buf, "%*.7g", j < width.size() ? width[j] : 14, t.rows[i][j]);
      out << buf;
    }
    out << '\n';
  }
}

/// A sliding-beam run: a few columns of the history and the tip-deflection summary.
inline void print_sliding_summary(std::ostream& out, const io::ResultTable& t) {
  io::ResultTable brief;
  const std::vector<std::string> keep = {"t", "L", "tip_deflection", "tip_theta", "drive_force", "iterations"};
  std::vector<int> idx;
  for (const auto& k : keep) {
    const int i = t.column(k);
    if (i >= 0) {
      brief.columns.push_back(k);
      idx.push_back(i);
    }
  }
  for (const auto& row : t.rows) {
    std::vector<double> r;
    for (int i : idx) r.push_back(row[static_cast<std::size_t>(i)]);
    brief.rows.push_back(r);
  }
  print_table(out, brief);
  const int it = t.column("t"), id = t.column("tip_deflection"), iL = t.column("L");
  if (t.rows.empty() || it < 0 || id < 0 || iL < 0) return;
  std::size_t kmax = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    if (std::abs(t.rows[k][id]) > std::abs(t.rows[kmax][id])) kmax = k;
  const auto& first = t.rows.front();
  const auto& last = t.rows.back();
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "tip deflection: initial %.6g m, max |.| %.6g m at t = %.6g s (L = %.6g m), final %.6g m at t = %.6g s "
                "(L = %.6g m)\n",
                first[id], std::abs(t.rows[kmax][id]), t.rows[kmax][it], t.rows[kmax][iL], last[id], last[it], last[iL]);
  out << buf;
}

inline int run_cli(int argc, const char* const* argv, std::ostream& out = std::cout, std::ostream& err = std::cerr) {
  CLI::App app{"slidebeam: geometrically nonlinear and sliding beams"};
  app.require_subcommand(1);
  std::string case_path, example, csv_path;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run", "Run a case file or a built-in example and write a CSV");
  run->add_option("case", case_path, "Case file (TOML)");
  run->add_option("--example,-e", example, "Run a built-in example instead (see 'slidebeam examples')");
  run->add_option("-o,--output", csv_path, "CSV output file (default: <example or case name>.csv)");
  run->add_flag("-q,--quiet", quiet, "Print nothing but errors");
  std::vector<std::string> set_args;  // --set key=value (io/case_overrides.hpp)
  bool progress = false;
  const char* set_help = "Override a case field before validation: dotted key, TOML value (repeatable), e.g. --set sliding.elements=16 "
                         "--set loads.0.f2=2.0 --set analysis.integrator=ida";
  run->add_option("--set", set_args, set_help)->type_name("KEY=VALUE")->allow_extra_args(false);
  run->add_flag("--progress", progress, "Show a progress line on stderr (default: only when stderr is a terminal; --quiet: never)");
  CLI::App* examples = app.add_subcommand("examples", "List the built-in examples");
  std::string validate_path;
  CLI::App* validate = app.add_subcommand("validate", "Check a case file without running it");
  validate->add_option("case", validate_path, "Case file (TOML)")->required();
  validate->add_option("--set", set_args, set_help)->type_name("KEY=VALUE")->allow_extra_args(false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err) == 0 ? kOk : kBadInput;
  }

  try {
    if (*examples) {
      for (const auto& [name, text] : builtin_examples()) {
        const io::CaseSpec c = io::parse_case(text, name);
        char buf[256];
        std::snprintf(buf, sizeof buf, "%-16s %s\n", name, c.title.c_str());
        out << buf;
      }
      return kOk;
    }
    std::vector<io::CaseOverride> overrides;
    for (const auto& s : set_args) overrides.push_back(io::parse_override(s));
    if (*validate) {
      const io::CaseSpec c = io::load_case_file(validate_path, overrides);
      std::visit(overloaded{
                     [&](const io::GalerkinCase& g) {  // parsing checked every key and the motion over the span
                       out << validate_path << ": ok (Galerkin modal model, " << g.options.modes << " modes, motion " << g.motion.kind << ")\n";
                     },
                     [&](const io::SlidingCase& s) {
                       static const char* names[] = {"cc", "ul", "stretched", "linear"};
                       out << validate_path << ": ok (sliding beam, formulation " << names[static_cast<int>(s.formulation)] << ", "
                           << s.options.elements << " elements, " << sliding_free_dofs(s.options) << " free DOFs, motion " << s.motion.kind
                           << ")\n";
                     },
                     [&](const io::Frame3DCase& f) {  // building the system checks supports and connectivity
                       out << validate_path << ": ok (3D frame, " << f.nodes.size() << " nodes, " << f.elements.size()
                           << " updated Lagrangian elements, " << io::frame3d_free_dofs(f) << " free DOFs)\n";
                     },
                     [&](const io::FrameCase& f) {
                       BeamSystem2D system(io::build_model(f));  // also checks supports and connectivity
                       out << validate_path << ": ok (" << f.num_nodes() << " nodes, " << system.size() << " free DOFs)\n";
                     }},
                 c.model);
      return kOk;
    }
    // run
    if (case_path.empty() == example.empty()) {
      err << "slidebeam run: give either a case file or --example NAME\n";
      return kBadInput;
    }
    io::CaseSpec c;
    std::string stem;
    if (!example.empty()) {
      const char* text = find_example(example);
      if (!text) {
        err << "slidebeam run: unknown example '" << example << "'" << did_you_mean(example, example_names())
            << "; available: " << join(example_names()) << "\n";
        return kBadInput;
      }
      c = io::parse_case_with_overrides(text, example, overrides);
      stem = example;
    } else {
      c = io::load_case_file(case_path, overrides);
      stem = case_path;
      const auto slash = stem.find_last_of('/');
      if (slash != std::string::npos) stem = stem.substr(slash + 1);
      const auto dot = stem.rfind('.');
      if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    }
    if (csv_path.empty()) csv_path = stem + ".csv";
    // Checked now, created (truncated) at the run's first row, or at its end when it ended
    // before any: bad input found while the run is set up (e.g. every DOF fixed) leaves no
    // header-only file and an existing file intact.
    io::require_writable(csv_path);
    std::optional<io::CsvWriter> csv;
    std::vector<std::string> columns;
    auto open_csv = [&] {
      if (csv) return;
      csv.emplace(csv_path);
      csv->header(columns);
    };
    if (!quiet && !c.title.empty()) out << c.title << "\n";
    io::RunOutcome r;
    {
      const SigintGuard sigint;  // Ctrl-C stops the run cleanly; the CSV keeps every converged row
      ProgressMeter meter(err, !quiet && (progress || is_terminal(err)), progress, progress_span(c));  // erased on exit
      r = io::run_case(
          c,
          [&](const std::vector<std::string>& cols) {
            columns = cols;
            meter.header(cols);
          },
          [&](const std::vector<double>& row) {
            open_csv();
            csv->row(row);
            meter.row(row);
          });
    }
    open_csv();  // a run that failed or was interrupted before its first row: the header
    if (!quiet) {
      if (c.kind() == io::CaseModel::Sliding)
        print_sliding_summary(out, r.table);
      else
        print_table(out, r.table);
      out << r.table.rows.size() << " states written to " << csv_path << "\n";
    }
    for (const auto& w : r.warnings) err << "slidebeam: warning: " << w << "\n";
    if (r.interrupted) {
      err << "slidebeam: " << r.message << "\n";
      return kInterrupted;
    }
    if (!r.completed) {
      err << "slidebeam: " << r.message << "\n";
      return kAnalysisFailed;
    }
    return kOk;
  } catch (const InputError& e) {
    err << "slidebeam: invalid input: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    err << "slidebeam: internal error: " << e.what() << "\n";
    return kInternalError;
  }
}

}  // namespace slidebeam::app
