#pragma once
// The slidebeam command line: parses arguments, loads a case (file or built-in
// example), runs it through the library's case runner and writes the CSV. Shared by the
// native executable and the Python console script, so both behave identically.
// `--set key=value` overrides case fields before validation (io/case_overrides.hpp); the
// progress line of long runs lives in progress.hpp.
//
// Exit codes (docs/reliability.md): 0 success; 1 internal error; 2 bad input or usage;
// 3 the analysis stopped early (the CSV holds every converged state); 4 the CSV could not
// be written (disk full, I/O error: the OS reason and the rows that reached the file);
// 128 + signal when SIGINT (130), SIGTERM (143) or SIGHUP (129) stopped `run` (the CSV
// holds every converged state, as for 3). The CSV is created at the run's first row.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/io/csv_writer.hpp"
#include "slidebeam/io/forces_csv.hpp"
#include "slidebeam/io/shape_csv.hpp"
#include "modes_command.hpp"
#include "progress.hpp"
#include "run_summary.hpp"
#include "stop_signals.hpp"
#include "slidebeam_builtin_examples.hpp"

#ifndef SLIDEBEAM_VERSION  // set by the CMake target slidebeam_cli
#define SLIDEBEAM_VERSION "unknown"
#endif

namespace slidebeam::app {

enum ExitCode : int {
  kOk = 0,
  kInternalError = 1,
  kBadInput = 2,
  kAnalysisFailed = 3,
  kOutputFailed = 4,
  kHangup = 128 + 1,     // SIGHUP
  kInterrupted = 128 + 2,  // SIGINT (Ctrl-C)
  kTerminated = 128 + 15,  // SIGTERM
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

/// A note before a planar frame run beyond 10^5 elements: the memory and the time per
/// Newton iteration it will take, from the per-element costs measured on a 2-core AVX2
/// machine (docs/reliability.md "Limits": 2.3 KB static, 3.2 KB dynamic, 0.25 us).
inline void print_size_note(std::ostream& err, const io::CaseSpec& c) {
  if (c.kind() != io::CaseModel::Frame) return;
  const io::FrameCase& f = c.frame();
  const double n = f.straight ? f.elements : static_cast<double>(f.connectivity.size());
  if (n < 1e5) return;
  char buf[256];
  std::snprintf(buf, sizeof buf, "slidebeam: note: %.0f elements: about %.1f GB of memory and %.2g s per Newton iteration (estimates)\n", n,
                n * (f.dynamic ? 3.2e3 : 2.3e3) / 1e9, n * 0.25e-6);
  err << buf;
}

/// The case of `slidebeam run|validate`: a file, or a built-in example by name.
inline io::CaseSpec load_cli_case(const std::string& path, const std::string& example, const std::vector<io::CaseOverride>& overrides) {
  if (example.empty()) return io::load_case_file(path, overrides);
  const char* text = find_example(example);
  if (!text)
    throw InputError("example", "unknown example '" + example + "'" + did_you_mean(example, example_names()) + "; available: " + join(example_names()));
  return io::parse_case_with_overrides(text, example, overrides);
}

inline int run_cli(int argc, const char* const* argv, std::ostream& out = std::cout, std::ostream& err = std::cerr) {
  CLI::App app{"slidebeam: geometrically nonlinear and sliding beams"};
  app.set_version_flag("--version", std::string("slidebeam ") + SLIDEBEAM_VERSION);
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
  CLI::App* validate = app.add_subcommand("validate", "Check a case file or a built-in example without running it");
  validate->add_option("case", case_path, "Case file (TOML)");
  validate->add_option("--example,-e", example, "Check a built-in example instead");
  validate->add_option("--set", set_args, set_help)->type_name("KEY=VALUE")->allow_extra_args(false);
  // modes (docs/modes.md): the lowest eigenfrequencies and, with -o, the mode shapes
  int mode_count = 6;
  double mode_time = 0.0;
  bool unloaded = false, loaded = false;
  CLI::App* modes = app.add_subcommand("modes", "Eigenfrequencies and mode shapes of a case: frames about their static equilibrium, "
                                                "sliding beams frozen at a length");
  modes->add_option("case", case_path, "Case file (TOML)");
  modes->add_option("--example,-e", example, "A built-in example instead");
  modes->add_option("--count,-k", mode_count, "Number of lowest modes (default 6)");
  modes->add_option("-o,--output", csv_path, "Write the mode shapes to this CSV (one row per mode and node)");
  CLI::Option* time_opt = modes->add_option("--time,-t", mode_time, "Sliding cases: freeze the free length L(t) at this time (default analysis.t_start)");
  modes->add_flag("--unloaded", unloaded, "Static frame cases: about the undeformed state instead of the loaded equilibrium");
  modes->add_flag("--loaded", loaded, "Sliding cases: about the static equilibrium at the frozen length under gravity and the [initial] tip preload");
  modes->add_option("--set", set_args, set_help)->type_name("KEY=VALUE")->allow_extra_args(false);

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
    const char* command = *validate ? "validate" : *modes ? "modes" : "run";
    if (case_path.empty() == example.empty()) {
      err << "slidebeam " << command << ": give either a case file or --example NAME\n";
      return kBadInput;
    }
    std::vector<io::CaseOverride> overrides;
    for (const auto& s : set_args) overrides.push_back(io::parse_override(s));
    const io::CaseSpec c = load_cli_case(case_path, example, overrides);
    const std::string name = example.empty() ? case_path : example;
    if (*validate) {
      std::visit(overloaded{
                     [&](const io::GalerkinCase& g) {  // parsing checked every key and the motion over the span
                       out << name << ": ok (Galerkin modal model, " << g.options.modes << " modes, motion " << g.motion.kind << ")\n";
                     },
                     [&](const io::SlidingCase& s) {
                       static const char* names[] = {"cc", "ul", "stretched", "linear"};
                       out << name << ": ok (sliding beam, formulation " << names[static_cast<int>(s.formulation)] << ", "
                           << s.options.elements << " elements, " << sliding_free_dofs(s.options) << " free DOFs, motion " << s.motion.kind
                           << ")\n";
                     },
                     [&](const io::Frame3DCase& f) {  // building the system checks supports and connectivity
                       out << name << ": ok (3D frame, " << f.nodes.size() << " nodes, " << f.elements.size()
                           << " updated Lagrangian elements, " << io::frame3d_free_dofs(f) << " free DOFs)\n";
                     },
                     [&](const io::FrameCase& f) {
                       BeamSystem2D system(io::build_model(f));  // also checks supports and connectivity
                       out << name << ": ok (" << f.num_nodes() << " nodes, " << system.size() << " free DOFs)\n";
                     }},
                 c.model);
      return kOk;
    }
    if (*modes) {
      io::ModesOptions mo;
      mo.modal.count = mode_count;
      if (time_opt->count() > 0) mo.time = mode_time;
      mo.unloaded = unloaded;
      mo.loaded = loaded;
      if (!csv_path.empty()) io::require_writable(csv_path, case_path);
      io::CaseModes m;
      try {
        m = io::case_modes(c, mo);
      } catch (const AnalysisError& e) {  // the static analysis before it failed (exit 3, as `run`)
        err << "slidebeam: " << e.what() << "\n";
        return kAnalysisFailed;
      }
      if (!c.title.empty()) out << c.title << "\n";
      print_modes_table(out, m);
      if (m.modes.unstable_count() > 0)
        err << "slidebeam: warning: " << m.modes.unstable_count() << " mode(s) with omega^2 < 0: the state is unstable (past a buckling load)\n";
      if (!csv_path.empty()) {
        try {
          io::write_mode_shapes(csv_path, m);
        } catch (const io::OutputError& e) {
          err << "slidebeam: " << e.what() << "\n";
          return kOutputFailed;
        }
        out << m.modes.count() << " mode shapes written to " << csv_path << "\n";
      }
      return kOk;
    }
    // run
    std::string stem = name;
    if (example.empty()) {
      const auto slash = stem.find_last_of('/');
      if (slash != std::string::npos) stem = stem.substr(slash + 1);
      const auto dot = stem.rfind('.');
      if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    }
    if (csv_path.empty()) csv_path = stem + ".csv";
    // Checked now, created (truncated) at the run's first row: a run that ends before its
    // first row (bad input or an analysis failure found while it is set up, a signal)
    // leaves an existing file untouched and creates none; the case file is never the output.
    io::require_writable(csv_path, case_path);
    std::optional<io::ShapeCsv> shape;  // [output] shape = true: <stem>-shape.csv beside the CSV
    if (io::case_wants_shape(c)) {
      const std::string shape_path = io::shape_csv_path(csv_path);
      io::require_writable(shape_path, case_path);
      shape.emplace(shape_path, io::result_columns(c).front());
    }
    std::optional<io::ForcesCsv> forces;  // [output] forces = true: <stem>-forces.csv beside the CSV
    if (io::case_wants_forces(c)) {
      const std::string forces_path = io::forces_csv_path(csv_path);
      io::require_writable(forces_path, case_path);
      forces.emplace(forces_path, io::result_columns(c).front());
    }
    std::optional<io::CsvWriter> csv;
    RunSummary summary;
    if (!quiet && !c.title.empty()) out << c.title << "\n";
    if (!quiet) print_size_note(err, c);
    io::RunOutcome r;
    try {
      const StopSignalGuard signals;  // SIGINT/SIGTERM/SIGHUP stop the run cleanly; the CSV keeps every converged row
      ProgressMeter meter(err, !quiet && (progress || is_terminal(err)), progress, progress_span(c));  // erased on exit
      r = io::run_case(
          c,
          [&](const std::vector<std::string>& cols) {
            summary.columns(cols);
            meter.header(cols);
          },
          [&](const std::vector<double>& row) {
            if (!csv) csv.emplace(csv_path).header(summary.columns());
            csv->row(row);
            summary.add(row);
            meter.row(row);
          },
          /*keep_rows=*/false, [&](const NodalShape2D& s) { shape->write(s); },
          [&](const ElementForces2D& f) { forces->write(f); });
      if (csv) csv->close();  // every stop path: the buffered rows reach the file, or the failure is reported
      if (shape) shape->close();
      if (forces) forces->close();
    } catch (const io::OutputError& e) {
      err << "slidebeam: " << e.what() << "; the run was stopped\n";
      return kOutputFailed;
    }
    if (!quiet) {
      if (c.kind() == io::CaseModel::Sliding)
        summary.print_sliding(out);
      else
        summary.print_table(out);
      if (csv)
        out << summary.count() << " states written to " << csv_path << "\n";
      else
        out << "no state computed: " << csv_path << " not written\n";
      if (shape && shape->written()) out << shape->rows() << " nodal shapes written to " << shape->path() << "\n";
      if (forces && forces->written()) out << forces->rows() << " element force sets written to " << forces->path() << "\n";
    }
    for (const auto& w : r.warnings) err << "slidebeam: warning: " << w << "\n";
    for (const auto& m : r.notes) err << "slidebeam: note: " << m << "\n";
    if (r.interrupted) {
      const int sig = received_stop_signal();
      err << "slidebeam: " << r.message << (sig ? std::string(" (stopped by ") + stop_signal_name(sig) + ")" : std::string()) << "\n";
      return sig ? 128 + sig : kInterrupted;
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
