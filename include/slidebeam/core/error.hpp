#pragma once
// Error types shared by every layer. Bad input names the field, the value and what
// is allowed; a failed analysis names where (increment/time) and why.
#include <cmath>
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
inline std::string format_value(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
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

/// Throws InputError unless `value` is finite.
inline void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value))
    throw InputError(field, "must be a finite number, got " + detail::format_value(value));
}

}  // namespace slidebeam
