#pragma once
// Variable-domain updated Lagrangian sliding-beam element (dissertation section 5.1.1),
// displacement form. Frame and DOFs: sliding_element.hpp; here the 3rd nodal DOF is the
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
#include <Eigen/Core>
#include <cmath>

#include "slidebeam/core/error.hpp"
#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/elements/membrane_strain.hpp"
#include "slidebeam/elements/sliding_ul_beam2d_generated.hpp"
#include "slidebeam/sliding/sliding_element.hpp"

namespace slidebeam {

class SlidingULBeam2D {
 public:
  static constexpr int num_dofs = 6;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;

  /// membrane: how EA/2 eps^2 is integrated (membrane_strain.hpp); Pointwise is the printed
  /// (3.1.64) and membrane-locks, Averaged (default) uses the effective strain (2.1.110).
  explicit SlidingULBeam2D(const BeamSection2D& section, Eigen::Vector2d gravity_channel = {0, 0},
                           MembraneStrain membrane = MembraneStrain::Averaged)
      : section_(section), EA_(section.EA()), EI_(section.EI()), rhoA_(section.rho * section.A), g_(gravity_channel),
        avg_(membrane == MembraneStrain::Averaged) {
    section.validate("section");
    require_finite("gravity.g1", g_(0));
    require_finite("gravity.g2", g_(1));
  }

  /// Element residual R(q, qd, qdd; m) and its Jacobians (any pointer may be null).
  /// dynamic = false: statics at this L (Pi and gravity only); C and M are zero.
  void evaluate(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd, bool dynamic, Vec6& R,
                Mat6* K, Mat6* C, Mat6* M) const {
    Vec6 fg;
    if (avg_)
      sliding_gen::ul_avg_elastic(m, EA_, EI_, q, R);
    else
      sliding_gen::ul_elastic(m, EA_, EI_, q, R);
    sliding_gen::ul_gravity_load(m, rhoA_, g_(0), g_(1), fg);
    R -= fg;
    if (K) tangent(m, q, *K);
    if (!dynamic) {
      if (C) C->setZero();
      if (M) M->setZero();
      return;
    }
    Mat6 Mi, Ci, Ki;
    Vec6 feq;
    sliding_gen::ul_inertia(m, rhoA_, Mi, Ci, Ki, feq);
    R.noalias() += Mi * qdd + Ci * qd + Ki * q;
    R -= feq;
    if (K) *K += Ki;
    if (C) *C = Ci;
    if (M) *M = Mi;
  }

  /// Material kinetic energy of the element, transport V J1 included.
  double kinetic_energy(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd) const {
    return sliding_gen::ul_kinetic(m, rhoA_, q, qd);
  }
  /// Elastic strain energy Pi_e ((3.1.64), membrane term per membrane_strain()).
  double strain_energy(const SlidingElementMotion& m, const Vec6& q) const {
    return avg_ ? sliding_gen::ul_avg_strain(m, EA_, EI_, q) : sliding_gen::ul_strain(m, EA_, EI_, q);
  }
  /// -rhoA int g.r ds over the element (r includes the mesh position s J1).
  double gravity_energy(const SlidingElementMotion& m, const Vec6& q) const {
    return sliding_gen::ul_gravity_energy(m, rhoA_, g_(0), g_(1), q);
  }
  /// The element's part of the force that drives L: d/dt dL_e/dV - dL_e/dL (L_e = T - Pi - G).
  /// Identity: d/dt (T + Pi + G) = qd.R + F V for any trajectory.
  double drive_force(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd) const {
    return avg_ ? sliding_gen::ul_avg_drive(m, rhoA_, EA_, EI_, g_(0), g_(1), q, qd, qdd)
                : sliding_gen::ul_drive(m, rhoA_, EA_, EI_, g_(0), g_(1), q, qd, qdd);
  }
  /// Small-displacement elastic stiffness at length lo (textbook Euler-Bernoulli + bar; the
  /// same for both membrane options: they differ from 3rd order in q on).
  Mat6 linear_stiffness(const SlidingElementMotion& m) const {
    Mat6 K;
    tangent(m, Vec6::Zero(), K);
    return K;
  }
  /// The membrane option chosen at construction.
  MembraneStrain membrane_strain() const noexcept { return avg_ ? MembraneStrain::Averaged : MembraneStrain::Pointwise; }
  /// Consistent mass (5.1.13) at length lo.
  Mat6 mass_matrix(const SlidingElementMotion& m) const {
    Mat6 M, C, K;
    Vec6 f;
    sliding_gen::ul_inertia(m, rhoA_, M, C, K, f);
    return M;
  }

  /// Stiffness-proportional (Rayleigh) damping matrix: the bending part of the linear
  /// stiffness (axial rows and columns dropped). The axial nodes of a bending beam move
  /// without straining (foreshortening); damping them with EA/lo would over-damp every
  /// bending vibration (measured: 2-3 times faster decay than the linear element).
  Mat6 stiffness_damping_matrix(const SlidingElementMotion& m, const Vec6&) const {
    Mat6 K = linear_stiffness(m);
    for (int i : {0, 3}) {
      K.row(i).setZero();
      K.col(i).setZero();
    }
    return K;
  }
  /// Interface shared with SlidingCorotationalBeam2D (sliding_beam_system.hpp).
  const BeamSection2D& section() const noexcept { return section_; }
  const Eigen::Vector2d& gravity() const noexcept { return g_; }
  Mat6 mass_matrix(const SlidingElementMotion& m, const Vec6&) const { return mass_matrix(m); }
  /// Section rotation from the third nodal DOF (the slope du2/ds), neglecting the axial strain.
  static double rotation(const SlidingElementMotion& m, double slope) {
    (void)m;
    return std::atan(slope);
  }

 private:
  void tangent(const SlidingElementMotion& m, const Vec6& q, Mat6& K) const {
    if (avg_)
      sliding_gen::ul_avg_tangent(m, EA_, EI_, q, K);
    else
      sliding_gen::ul_tangent(m, EA_, EI_, q, K);
  }

  BeamSection2D section_;
  double EA_, EI_, rhoA_;
  Eigen::Vector2d g_;
  bool avg_ = true;  ///< MembraneStrain::Averaged
};

}  // namespace slidebeam
