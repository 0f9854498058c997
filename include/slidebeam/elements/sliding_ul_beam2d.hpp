#pragma once
// Variable-domain updated Lagrangian sliding-beam element (dissertation section 5.1.1),
// displacement form. Frame and DOFs: fem/element_contract.hpp; here the 3rd nodal DOF is the
// slope du2/ds (the Hermite DOF of (5.1.10)). q = [u1_a, u2_a, th_a, u1_b, u2_b, th_b].
//
// Derived in tools/derive/sliding_ul_elements.py (docs/derivations/sliding-ul.md) from
//   T_e  = 1/2 rhoA int |D r/Dt|^2 ds,  r = (s + u1, u2),  D/Dt = d/dt|_xi + g d/dxi,
//   Pi_e = (3.1.64) = Appendix F: int EA/2 (u1' + u2'^2/2)^2
//                               + EI/2 (u2''^2 - 2 u2''^2 u1' - 2 u2''^2 u2'^2) ds
//          (MembraneStrain::Pointwise, as printed: membrane-locks), or by default
//          (MembraneStrain::Averaged) with the membrane term EA lo eps_bar^2 / 2,
//          eps_bar = (1/lo) int (u1' + u2'^2/2) ds, the effective strain (2.1.110)-(2.1.111),
//   G_e  = -rhoA int g.r ds (uniform gravity, channel-frame components),
// Lagrange's equations (5.1.19)-(5.1.21):
//   R = m qdd + c_eq qd + (k_m + dc2/dt) q + dPi/dq - (f2^T - df1/dt^T) - f_gravity,
// with the exact Jacobians K = dR/dq, C = dR/dqd = c_eq, M = dR/dqdd = m. The V J1
// transport is inside D r/Dt (the rigid slot of (5.1.5) carries V, not v_i; see the docs).
#include <cmath>

#include "slidebeam/elements/sliding_generated_beam2d.hpp"
#include "slidebeam/elements/generated/sliding_ul_beam2d.hpp"

namespace slidebeam {

/// The generated ul kernels under the names SlidingGeneratedBeam2D expects.
struct SlidingULKernels {
  static constexpr auto elastic = &sliding_gen::ul_elastic;
  static constexpr auto avg_elastic = &sliding_gen::ul_avg_elastic;
  static constexpr auto tangent = &sliding_gen::ul_tangent;
  static constexpr auto avg_tangent = &sliding_gen::ul_avg_tangent;
  static constexpr auto strain = &sliding_gen::ul_strain;
  static constexpr auto avg_strain = &sliding_gen::ul_avg_strain;
  static constexpr auto drive = &sliding_gen::ul_drive;
  static constexpr auto avg_drive = &sliding_gen::ul_avg_drive;
  static constexpr auto inertia = &sliding_gen::ul_inertia;
  static constexpr auto kinetic = &sliding_gen::ul_kinetic;
  static constexpr auto gravity_load = &sliding_gen::ul_gravity_load;
  static constexpr auto gravity_energy = &sliding_gen::ul_gravity_energy;
  /// The third nodal DOF is the slope du2/ds.
  /// The third nodal DOF is the slope du2/ds: theta = asin(slope) (inextensible).
  static double rotation(const SlidingElementMotion&, double slope) { return inextensible_rotation(slope)[0]; }
  static Eigen::Vector2d rotation_derivatives(const SlidingElementMotion&, double slope) {
    return inextensible_rotation(slope).tail<2>();
  }
};

using SlidingULBeam2D = SlidingGeneratedBeam2D<SlidingULKernels>;

}  // namespace slidebeam
