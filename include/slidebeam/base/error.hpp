#pragma once
// Error types shared by every layer. Bad input names the field, the value and what
// is allowed; a failed analysis names where (increment/time) and why.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace slidebeam {

/// Base of all slidebeam exceptions.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Invalid user input (case file, API argument). `field` is the dotted path of the input.
class InputError : public Error {
 public:
  InputError(std::string field, const std::string& message)
      : Error(field.empty() ? message : field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

/// A run that could not continue (Newton divergence, singular tangent, NaN).
class AnalysisError : public Error {
 public:
  using Error::Error;
};

namespace detail {
/// The shortest decimal (15 to 17 significant digits, %g style) that reads back as `v`:
/// "0.1", not "0.10000000000000001", so that a message shows the value as the user wrote
/// it; also the CSV number format (io::format_number: bitwise-reproducible files).
inline std::string format_value(double v) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (!std::isfinite(v) || std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
}  // namespace detail

/// Throws InputError unless `value` is finite and > 0.
inline void require_positive(const std::string& field, double value) {
  if (!std::isfinite(value) || !(value > 0.0))
    throw InputError(field, "must be a finite number > 0, got " + detail::format_value(value));
}

/// Throws InputError unless `value` is finite and >= 0.
inline void require_non_negative(const std::string& field, double value) {
  if (!std::isfinite(value) || value < 0.0)
    throw InputError(field, "must be a finite number >= 0, got " + detail::format_value(value));
}

/// Throws InputError unless `value` is a usable relative error tolerance: finite, in
/// [1e-15, 1). Below ~1e-15 an error test asks for less than double precision's round-off
/// (2.2e-16 relative): the integrator could only fail mid-run with an obscure code.
inline void require_relative_tolerance(const std::string& field, double value) {
  if (!std::isfinite(value) || !(value >= 1e-15 && value < 1.0))
    throw InputError(field, "must be a finite number in [1e-15, 1) (below 1e-15 the error test asks for less than double "
                            "precision's round-off), got " + detail::format_value(value));
}

/// Throws InputError unless `value` is finite.
inline void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value))
    throw InputError(field, "must be a finite number, got " + detail::format_value(value));
}

}  // namespace slidebeam
