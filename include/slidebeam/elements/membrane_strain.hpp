#pragma once
// How the displacement-form sliding elements (SlidingULBeam2D, SlidingStretchedBeam2D)
// evaluate the membrane part EA/2 eps^2 of the strain energy (3.1.64).
//
// With linear u1 and cubic u2 per element, eps = u1' + u2'^2/2 has a constant u1' but a
// quadratic u2'^2/2: an element cannot bend without stretching (membrane locking; the
// cantilever of docs/derivations/sliding-ul.md is 23 % too stiff with 8 elements).
// Averaged replaces eps by its element mean, the effective strain of the dissertation's
// co-rotational element (2.1.110)-(2.1.111) (section 2.1.3, after Cole 1990).
#include <string>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

enum class MembraneStrain {
  Averaged,   ///< Pi_m = EA lo eps_bar^2 / 2, eps_bar = (1/lo) int (u1' + u2'^2/2) ds (locking-free; default)
  Pointwise,  ///< Pi_m = int EA/2 (u1' + u2'^2/2)^2 ds, as printed in (3.1.64) / Appendix F (locks)
};

/// "averaged" / "pointwise" (case-sensitive) -> MembraneStrain; anything else is an InputError on `field`.
inline MembraneStrain parse_membrane_strain(const std::string& field, const std::string& value) {
  if (value == "averaged") return MembraneStrain::Averaged;
  if (value == "pointwise") return MembraneStrain::Pointwise;
  throw InputError(field, "must be \"averaged\" or \"pointwise\", got \"" + value + "\"");
}

}  // namespace slidebeam
