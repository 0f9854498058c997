#pragma once
// Section and material data of a planar beam.
#include <string>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

struct BeamSection2D {
  double E = 0.0;    ///< Young's modulus [force/length^2]
  double A = 0.0;    ///< cross-section area [length^2]
  double I = 0.0;    ///< second moment of area about the bending axis [length^4]
  double rho = 0.0;  ///< mass density [mass/length^3]; 0 for statics

  double EA() const noexcept { return E * A; }
  double EI() const noexcept { return E * I; }

  /// Throws InputError naming `prefix`.E etc. when a value is not allowed.
  void validate(const std::string& prefix = "section") const {
    require_positive(prefix + ".E", E);
    require_positive(prefix + ".A", A);
    require_positive(prefix + ".I", I);
    require_non_negative(prefix + ".rho", rho);
  }
};

}  // namespace slidebeam
