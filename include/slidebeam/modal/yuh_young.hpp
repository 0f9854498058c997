#pragma once
// Yuh & Young's damping law for sliding beams (6.1.1): mode i of the cantilever of free
// length L is damped with 2 zeta_i omega_i = k_i / (2 L^2), the k_i measured by Yuh & Young
// for the aluminium strip of chapter 6. A modal law, used by the Galerkin model directly
// and by the finite-element sliding beam through the Rayleigh pair that matches modes 1, 2.
namespace slidebeam {

constexpr double kYuhYoungK1 = 0.4874;  ///< [m^2/s], mode 1 (6.1.1)
constexpr double kYuhYoungK2 = 3.124;   ///< [m^2/s], mode 2 and, in the Galerkin model, the higher ones

/// 2 zeta omega [1/s] of a mode with coefficient k at free length L (6.1.1).
inline double yuh_young_rate(double k, double L) { return k / (2.0 * L * L); }

}  // namespace slidebeam
