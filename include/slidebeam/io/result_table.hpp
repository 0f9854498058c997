#pragma once
// A result table: named columns, one row per recorded state. A table that does not keep
// its rows (keep_rows = false: the CLI, which streams them to the CSV) still counts them
// and holds the last, so memory does not grow with the run length.
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"

namespace slidebeam::io {

struct ResultTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  ///< every row (empty when keep_rows is false)
  bool keep_rows = true;
  std::size_t row_count = 0;              ///< rows added, kept or not
  std::vector<double> last_row;           ///< the last row added (empty before the first)

  void add(const std::vector<double>& row) {
    ++row_count;
    last_row = row;
    if (keep_rows) rows.push_back(row);
  }
  bool empty() const { return row_count == 0; }
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
};

/// Shortest decimal that reads back to the same double (bitwise-reproducible CSVs).
inline std::string format_number(double v) { return slidebeam::detail::format_value(v); }

}  // namespace slidebeam::io
