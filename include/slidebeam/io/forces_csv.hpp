#pragma once
// The CLI's element-forces file ([output] forces = true): beside the run's CSV,
// <stem>-forces.csv in long format, one line per written row and element:
//
//   t,element,N1,V1,M1,N2,V2,M2       (load_factor instead of t for statics)
//
// N, V [N] and M [N m] at end 1 and end 2 of the element, in its co-rotated local axes, as
// fem/element_forces.hpp defines them (the part beyond the section acting on the part
// before it: N > 0 tension). Numbers as the main CSV writes them (shortest round trip).
// Lines of one row are consecutive, elements in order 0..n-1.
#include <optional>
#include <string>
#include <vector>

#include "slidebeam/fem/element_forces.hpp"
#include "slidebeam/io/csv_writer.hpp"
#include "slidebeam/io/shape_csv.hpp"

namespace slidebeam::io {

/// out.csv -> out-forces.csv (dir/run -> dir/run-forces.csv).
inline std::string forces_csv_path(const std::string& csv_path) { return companion_csv_path(csv_path, "-forces"); }

/// The columns of the forces file; `time` is the main table's first column (t or load_factor).
inline std::vector<std::string> forces_columns(const std::string& time) {
  return {time, "element", "N1", "V1", "M1", "N2", "V2", "M2"};
}

/// Writes element forces as they come; the file is created at the first row (as the main CSV).
class ForcesCsv {
 public:
  ForcesCsv(std::string path, std::string time_column) : path_(std::move(path)), time_(std::move(time_column)) {}

  void write(const ElementForces2D& f) {
    if (!csv_) csv_.emplace(path_).header(forces_columns(time_));
    line_.resize(8);
    for (int e = 0; e < f.elements(); ++e) {
      line_[0] = f.time;
      line_[1] = e;
      line_[2] = f.N1[e];
      line_[3] = f.V1[e];
      line_[4] = f.M1[e];
      line_[5] = f.N2[e];
      line_[6] = f.V2[e];
      line_[7] = f.M2[e];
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
