// Galerkin-model benchmark (issue #8): the reverse spaghetti case of section 4.1.4.1 / 6.1.1
// (examples/galerkin-reverse-spaghetti.toml: L0 = 0.4255 m extruding at 0.041 m/s, 10 s,
// adaptive Dormand-Prince 5(4), rtol 1e-8) with N = 4 ... 16 cantilever modes, linear
// (4.1.27)-(4.1.29) or nonlinear model, run through the case layer as a user runs it.
// One JSON line per N (medians of --reps) with the wall and CPU time, the recorded rows,
// the tip deflection at t_end and max |tip| over the last 2 s, and their change relative to
// the largest N (modal convergence). The nonlinear model's cubic terms are evaluated on Gauss
// points (modal/galerkin_quadrature.hpp); --cubic both also runs the 4-index tensor form
// (the form before issue #21) and reports the CPU-time ratio tensor / quadrature and the
// largest tip difference of the two histories relative to max |tip|. Usage:
//   bench_galerkin [--modes 4,6,8,10,12,16] [--model linear|nonlinear] [--reps 3] [--case file.toml]
//                  [--cubic quadrature|tensor|both]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam_bench;

int main(int argc, char** argv) {
  slidebeam_bench::print_machine_context("galerkin");
  const std::vector<long> modes = arg_list(argc, argv, "--modes", {4, 6, 8, 10, 12, 16});
  const std::string model = arg_string(argc, argv, "--model", "linear");
  const int reps = static_cast<int>(arg_long(argc, argv, "--reps", 3));
  const std::string path =
      arg_string(argc, argv, "--case", std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/galerkin-reverse-spaghetti.toml");
  const std::string cubic = arg_string(argc, argv, "--cubic", "quadrature");
  if (model != "linear" && model != "nonlinear") {
    std::cerr << "--model must be linear or nonlinear, got '" << model << "'\n";
    return 2;
  }
  if (cubic != "quadrature" && cubic != "tensor" && cubic != "both") {
    std::cerr << "--cubic must be quadrature, tensor or both, got '" << cubic << "'\n";
    return 2;
  }
  std::vector<GalerkinCubicTerms> forms;
  if (cubic != "tensor") forms.push_back(GalerkinCubicTerms::Quadrature);
  if (cubic != "quadrature") forms.push_back(GalerkinCubicTerms::Tensor);
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  struct Row {
    long n;
    GalerkinCubicTerms form;
    double wall, cpu, tip_end, tip_max;
    std::size_t rows;
    std::vector<double> tip;
  };
  std::vector<Row> out;
  bool ok = true;
  for (long n : modes)
    for (GalerkinCubicTerms form : forms) {
      std::vector<double> walls, cpus;
      Row row{n, form, 0, 0, 0, 0, 0, {}};
      for (int r = 0; r < reps; ++r) {
        CaseSpec c;
        try {
          c = parse_case_with_overrides(
              text, path, {parse_override("galerkin.modes=" + std::to_string(n)), parse_override("galerkin.model=\"" + model + "\"")});
        } catch (const std::exception& e) {  // e.g. --modes 0 or 40: the case layer's InputError names the field
          std::cerr << "N = " << n << ": " << e.what() << "\n";
          return 2;
        }
        if (auto* g = std::get_if<GalerkinCase>(&c.model)) g->options.cubic_terms = form;
        const double w0 = wall_seconds(), c0 = cpu_seconds();
        const RunOutcome res = run_case(c);
        walls.push_back(wall_seconds() - w0);
        cpus.push_back(cpu_seconds() - c0);
        if (!res.completed) {
          std::cerr << "N = " << n << ": " << res.message << "\n";
          ok = false;
        }
        const auto& cols = res.table.columns;
        const std::size_t it = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "t") - cols.begin());
        const std::size_t iw = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "tip_deflection") - cols.begin());
        if (res.table.rows.empty() || iw >= cols.size()) continue;
        const double t_end = res.table.rows.back()[it];
        row.tip_end = res.table.rows.back()[iw];
        row.tip_max = 0.0;
        row.tip.clear();
        for (const auto& x : res.table.rows) {
          row.tip.push_back(x[iw]);
          if (x[it] >= t_end - 2.0) row.tip_max = std::max(row.tip_max, std::abs(x[iw]));
        }
        row.rows = res.table.rows.size();
      }
      row.wall = median(walls);
      row.cpu = median(cpus);
      out.push_back(row);
    }
  const Row& ref = out.front().form == out.back().form ? out.back() : out[out.size() - forms.size()];
  for (const Row& r : out) {
    std::printf(
        "{\"benchmark\":\"galerkin\",\"model\":\"%s\",\"cubic\":\"%s\",\"modes\":%ld,\"reps\":%d,\"wall_s_median\":%.6f,"
        "\"cpu_s_median\":%.6f,\"rows\":%zu,\"tip_end_m\":%.10g,\"tip_max_last_2s_m\":%.10g,\"tip_max_rel_to_largest_N\":%.3g}\n",
        model.c_str(), r.form == GalerkinCubicTerms::Tensor ? "tensor" : "quadrature", r.n, reps, r.wall, r.cpu, r.rows, r.tip_end,
        r.tip_max, ref.tip_max != 0.0 ? (r.tip_max - ref.tip_max) / ref.tip_max : 0.0);
  }
  if (forms.size() == 2)
    for (std::size_t i = 0; i + 1 < out.size(); i += 2) {
      const Row &qd = out[i], &tn = out[i + 1];
      double amp = 0.0, diff = 0.0;
      for (std::size_t k = 0; k < std::min(qd.tip.size(), tn.tip.size()); ++k) {
        amp = std::max(amp, std::abs(tn.tip[k]));
        diff = std::max(diff, std::abs(qd.tip[k] - tn.tip[k]));
      }
      std::printf(
          "{\"benchmark\":\"galerkin_cubic_forms\",\"model\":\"%s\",\"modes\":%ld,\"cpu_ratio_tensor_over_quadrature\":%.3f,"
          "\"wall_ratio_tensor_over_quadrature\":%.3f,\"max_tip_difference_rel\":%.3g}\n",
          model.c_str(), qd.n, tn.cpu / qd.cpu, tn.wall / qd.wall, amp > 0.0 ? diff / amp : 0.0);
    }
  std::printf("{\"benchmark\":\"galerkin_summary\",\"model\":\"%s\",\"peak_rss_mib\":%.2f,\"completed\":%s}\n", model.c_str(),
              peak_rss_mib(), ok ? "true" : "false");
  return ok ? 0 : 1;
}
