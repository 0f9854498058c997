#pragma once
// The aluminium strip of the dissertation's sliding examples (sections 4.1.4 and 6.1.1:
// E = 68.96 GPa, A = 4.3434e-5 m², I = 1.059e-11 m⁴, ρ = 3144.3858 kg/m³, L0 = 0.5 m for
// the reverse spaghetti problem) and the roots of the cantilever frequency equation.
#include "slidebeam/elements/beam_section.hpp"

namespace slidebeam::test {

constexpr double kE = 68.96e9, kA = 4.3434e-5, kI = 1.059e-11, kRho = 3144.3858;
constexpr double kStripL0 = 0.5;
/// first two roots of 1 + cos b cosh b = 0 (4.1.31), tests/REFERENCES.md
constexpr double kBeta1 = 1.875104068711961, kBeta2 = 4.694091132974175;

inline BeamSection2D spaghetti_section() {
  BeamSection2D s;
  s.E = kE;
  s.A = kA;
  s.I = kI;
  s.rho = kRho;
  return s;
}

}  // namespace slidebeam::test
