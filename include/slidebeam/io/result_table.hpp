#pragma once
// A result table: named columns, one row per recorded state; and its CSV writer,
// which writes and flushes each row as it arrives so an interrupted run keeps its rows.
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"

namespace slidebeam::io {

struct ResultTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
};

/// Shortest decimal that reads back to the same double (bitwise-reproducible CSVs).
inline std::string format_number(double v) { return slidebeam::detail::format_value(v); }

/// Throws InputError unless `path` can be written, without truncating or leaving behind
/// a file: the CLI checks its output before a run and creates the CSV only at the run's
/// first row, so bad input found during setup leaves an existing file untouched and
/// creates none.
inline void require_writable(const std::string& path) {
  const bool existed = std::ifstream(path).good();
  {
    std::ofstream probe(path, std::ios::binary | std::ios::app);
    if (!probe) throw InputError("output", "cannot write CSV file '" + path + "'");
  }
  if (!existed) std::remove(path.c_str());
}

class CsvWriter {
 public:
  CsvWriter() = default;
  explicit CsvWriter(const std::string& path) : out_(path, std::ios::binary | std::ios::trunc), path_(path) {
    if (!out_) throw InputError("output", "cannot write CSV file '" + path + "'");
  }
  bool is_open() const { return out_.is_open(); }
  void header(const std::vector<std::string>& columns) {
    if (!out_.is_open()) return;
    for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
    out_ << '\n';
    out_.flush();
  }
  void row(const std::vector<double>& values) {
    if (!out_.is_open()) return;
    for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << format_number(values[i]);
    out_ << '\n';
    out_.flush();
  }

 private:
  std::ofstream out_;
  std::string path_;
};

}  // namespace slidebeam::io
