#pragma once
// The summary the CLI prints after a run, gathered while the rows stream to the CSV, so
// that memory does not grow with the run length: about `max_rows` rows spread evenly over
// the run (kept at a stride that doubles whenever the sample fills), the last row, and for
// sliding runs the first row and the row of the largest |tip deflection|.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "slidebeam/io/result_table.hpp"

namespace slidebeam::app {

class RunSummary {
 public:
  explicit RunSummary(std::size_t max_rows = 12) : max_rows_(max_rows < 3 ? 3 : max_rows) {}

  void columns(const std::vector<std::string>& cols) {
    columns_ = cols;
    deflection_ = column("tip_deflection");
  }
  void add(const std::vector<double>& row) {
    if (count_ == 0) first_ = row;
    if (count_ % stride_ == 0) {
      sample_.emplace_back(count_, row);
      if (sample_.size() > 2 * max_rows_) thin();
    }
    if (deflection_ >= 0 && (count_ == 0 || std::abs(row[deflection_]) > std::abs(largest_[deflection_]))) largest_ = row;
    last_ = row;
    ++count_;
  }
  std::size_t count() const { return count_; }
  const std::vector<std::string>& columns() const { return columns_; }

  /// At most max_rows rows, evenly spread over the run, the first and the last included.
  io::ResultTable table() const {
    io::ResultTable t;
    t.columns = columns_;
    if (count_ == 0) return t;
    const std::size_t m = sample_.size(), picks = std::min(m, max_rows_ - 1);
    for (std::size_t k = 0; k < picks; ++k) {
      const std::size_t i = picks > 1 ? k * (m - 1) / (picks - 1) : 0;
      if (sample_[i].first + 1 < count_) t.add(sample_[i].second);
    }
    t.add(last_);
    return t;
  }

  void print_table(std::ostream& out) const { print(out, table()); }

  /// A sliding run: a few columns of the history and the tip-deflection line.
  void print_sliding(std::ostream& out) const {
    const io::ResultTable full = table();
    io::ResultTable brief;
    std::vector<int> idx;
    for (const char* k : {"t", "L", "tip_deflection", "tip_theta", "drive_force", "iterations"})
      if (const int i = full.column(k); i >= 0) brief.columns.push_back(k), idx.push_back(i);
    for (const auto& row : full.rows) {
      std::vector<double> r;
      for (int i : idx) r.push_back(row[static_cast<std::size_t>(i)]);
      brief.add(r);
    }
    print(out, brief);
    const int it = column("t"), iL = column("L");
    if (count_ == 0 || it < 0 || deflection_ < 0 || iL < 0) return;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "tip deflection: initial %.6g m, max |.| %.6g m at t = %.6g s (L = %.6g m), final %.6g m at t = %.6g s "
                  "(L = %.6g m)\n",
                  first_[deflection_], std::abs(largest_[deflection_]), largest_[it], largest_[iL], last_[deflection_], last_[it], last_[iL]);
    out << buf;
  }

 private:
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (columns_[i] == name) return static_cast<int>(i);
    return -1;
  }
  void thin() {  // keep every other sampled row: the stride doubles
    stride_ *= 2;
    std::size_t j = 0;
    for (std::size_t i = 0; i < sample_.size(); ++i)
      if (sample_[i].first % stride_ == 0) {
        if (i != j) sample_[j] = std::move(sample_[i]);
        ++j;
      }
    sample_.resize(j);
  }
  static void print(std::ostream& out, const io::ResultTable& t) {
    char buf[64];
    std::vector<int> width;
    for (const auto& c : t.columns) {
      width.push_back(std::max(14, static_cast<int>(c.size()) + 2));  // names never run together
      std::snprintf(buf, sizeof buf, "%*s", width.back(), c.c_str());
      out << buf;
    }
    out << '\n';
    for (const auto& row : t.rows) {
      for (std::size_t j = 0; j < row.size(); ++j) {
        std::snprintf(buf, sizeof buf, "%*.7g", j < width.size() ? width[j] : 14, row[j]);
        out << buf;
      }
      out << '\n';
    }
  }

  std::size_t max_rows_;
  std::vector<std::string> columns_;
  int deflection_ = -1;
  std::size_t count_ = 0, stride_ = 1;
  std::vector<std::pair<std::size_t, std::vector<double>>> sample_;
  std::vector<double> first_, last_, largest_;
};

}  // namespace slidebeam::app
