#pragma once
// The CLI's shape file ([output] shape = true): beside the run's CSV, <stem>-shape.csv in
// long format, one line per written row and node, so that any table tool can filter a
// node or a time without knowing the mesh:
//
//   t,node,x,y,theta,u1,u2            planar frames (load_factor instead of t for statics)
//   t,node,x,y,theta,u1,u2,x1,x2      sliding beams (x1, x2: channel frame)
//
// Units and frames as fem/nodal_shape.hpp says; numbers as the main CSV writes them
// (shortest round trip). Lines of one row are consecutive, nodes in order 0..n.
#include <optional>
#include <string>
#include <vector>

#include "slidebeam/fem/nodal_shape.hpp"
#include "slidebeam/io/csv_writer.hpp"

namespace slidebeam::io {

/// A file beside the main CSV named by its stem and a suffix: (out.csv, "-shape") ->
/// out-shape.csv, (dir/run, "-shape") -> dir/run-shape.csv.
inline std::string companion_csv_path(const std::string& csv_path, const std::string& suffix) {
  const auto slash = csv_path.find_last_of('/');
  const auto dot = csv_path.rfind('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (has_ext ? csv_path.substr(0, dot) : csv_path) + suffix + ".csv";
}

/// out.csv -> out-shape.csv (dir/run -> dir/run-shape.csv): the folder of the main CSV.
inline std::string shape_csv_path(const std::string& csv_path) { return companion_csv_path(csv_path, "-shape"); }

/// The columns of the shape file; `time` is the main table's first column (t or load_factor).
inline std::vector<std::string> shape_columns(const std::string& time, bool channel) {
  std::vector<std::string> cols = {time, "node", "x", "y", "theta", "u1", "u2"};
  if (channel) cols.insert(cols.end(), {"x1", "x2"});
  return cols;
}

/// Writes shapes as they come; the file is created at the first one (as the main CSV).
class ShapeCsv {
 public:
  ShapeCsv(std::string path, std::string time_column) : path_(std::move(path)), time_(std::move(time_column)) {}

  void write(const NodalShape2D& s) {
    if (!csv_) csv_.emplace(path_).header(shape_columns(time_, s.in_channel()));
    line_.resize(s.in_channel() ? 9 : 7);
    for (int k = 0; k < s.nodes(); ++k) {
      line_[0] = s.time;
      line_[1] = k;
      line_[2] = s.x[k];
      line_[3] = s.y[k];
      line_[4] = s.theta[k];
      line_[5] = s.u1[k];
      line_[6] = s.u2[k];
      if (s.in_channel()) {
        line_[7] = s.x1[k];
        line_[8] = s.x2[k];
      }
      csv_->row(line_);
    }
    ++rows_;
  }
  void close() {
    if (csv_) csv_->close();
  }
  bool written() const { return csv_.has_value(); }
  std::size_t rows() const { return rows_; }  ///< written rows (states), not lines
  const std::string& path() const { return path_; }

 private:
  std::string path_, time_;
  std::optional<CsvWriter> csv_;
  std::vector<double> line_;
  std::size_t rows_ = 0;
};

}  // namespace slidebeam::io
