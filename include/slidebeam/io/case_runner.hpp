#pragma once
// Runs a parsed case and produces its result table. Rows are handed to `on_row` as soon
// as a state has converged (the CLI writes them to the CSV immediately).
#include <functional>
#include <string>

#include "slidebeam/core/beam_system.hpp"
#include "slidebeam/io/case_file.hpp"
#include "slidebeam/io/result_table.hpp"

namespace slidebeam::io {

struct RunOutcome {
  ResultTable table;
  bool completed = false;
  bool interrupted = false;  ///< stopped by a cancellation request (Ctrl-C); `table` holds the converged states
  std::string message;       ///< why the run stopped early
};

inline std::vector<std::string> result_columns(const CaseSpec& c) {
  std::vector<std::string> cols = {"load_factor", "tip_u1", "tip_u2", "tip_theta", "iterations"};
  for (int n : c.record_nodes)
    for (const char* d : {"u1", "u2", "theta"}) cols.push_back("n" + std::to_string(n) + "_" + d);
  return cols;
}

inline RunOutcome run_case(const CaseSpec& c, const std::function<void(const std::vector<std::string>&)>& on_header = {},
                           const std::function<void(const std::vector<double>&)>& on_row = {}) {
  RunOutcome out;
  out.table.columns = result_columns(c);
  if (on_header) on_header(out.table.columns);
  const Model2D model = build_model(c);
  BeamSystem2D system(model);
  const DofMap& dofs = system.dofs();
  double load_norm = 0.0;
  for (const auto& l : c.loads) load_norm += l.fx * l.fx + l.fy * l.fy + l.moment * l.moment;
  load_norm = std::sqrt(load_norm);
  Eigen::VectorXd full;
  auto record = [&](const StaticStep& s) {
    full = system.expand(s.u);
    std::vector<double> row = {s.load_factor, full[dofs.index(c.tip_node, U1)], full[dofs.index(c.tip_node, U2)],
                               full[dofs.index(c.tip_node, THETA)], static_cast<double>(s.iterations)};
    for (int n : c.record_nodes)
      for (int d = 0; d < 3; ++d) row.push_back(full[dofs.index(n, d)]);
    out.table.rows.push_back(row);
    if (on_row) on_row(row);
  };
  const StaticResult res = solve_static(system, c.analysis, record, [&](double l) { return std::abs(l) * load_norm; });
  out.completed = res.completed;
  out.interrupted = res.interrupted;
  out.message = res.message;
  return out;
}

}  // namespace slidebeam::io
