#pragma once
// The element class around a set of sympy-generated sliding-beam kernels
// (tools/derive/sliding_ul_elements.py, docs/derivations/sliding-ul.md). The updated
// Lagrangian (5.1.1) and the stretched (5.1.2) elements differ only in their generated
// functions and in what the third nodal DOF means; Kernels supplies both:
//   elastic, avg_elastic, tangent, avg_tangent   dPi/dq, d2Pi/dq2 (pointwise / averaged membrane)
//   strain, avg_strain, drive, avg_drive         Pi_e and the element's drive force
//   inertia, kinetic, gravity_load, gravity_energy
//   rotation(m, dof3)                            section rotation from the third nodal DOF
// Residual (5.1.19)-(5.1.21) / (5.1.53):
//   R = m qdd + c_eq qd + (k_m + dc2/dt) q + dPi/dq - (f2^T - df1/dt^T) - f_gravity,
// with the exact Jacobians K = dR/dq, C = dR/dqd = c_eq, M = dR/dqdd = m.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "slidebeam/base/error.hpp"
#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/elements/membrane_strain.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

/// Section rotation of an inextensible beam from its slope s = du2/ds: with 1 + u1' = cos
/// theta and u2' = sin theta, theta = asin(s) (not atan(s): an end moment M through
/// atan(u2') put the tip 5.6e-3 L off the exact arc at ML/EI = 0.2, through asin 8e-5 L,
/// 16 UL elements). Returns (theta, dtheta/ds, d2theta/ds2); beyond |s| = 0.999 (87.4
/// degrees, far outside the moderate-rotation theory) continued linearly so that Newton
/// iterates never see a NaN.
inline Eigen::Vector3d inextensible_rotation(double s) {
  constexpr double s_max = 0.999;
  const double a = std::min(std::abs(s), s_max), c2 = 1.0 - a * a, c = std::sqrt(c2);
  const double sign = s < 0.0 ? -1.0 : 1.0;
  if (std::abs(s) <= s_max) return {std::asin(s), 1.0 / c, s / (c2 * c)};
  return {sign * (std::asin(s_max) + (std::abs(s) - s_max) / c), 1.0 / c, 0.0};
}

template <class Kernels>
class SlidingGeneratedBeam2D {
 public:
  static constexpr int num_dofs = 6;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;

  /// membrane: how EA/2 eps^2 is integrated (membrane_strain.hpp); Pointwise is the printed
  /// (3.1.64) and membrane-locks, Averaged (default) uses the effective strain (2.1.110).
  explicit SlidingGeneratedBeam2D(const BeamSection2D& section, Eigen::Vector2d gravity_channel = {0, 0},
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
      Kernels::avg_elastic(m, EA_, EI_, q, R);
    else
      Kernels::elastic(m, EA_, EI_, q, R);
    Kernels::gravity_load(m, rhoA_, g_(0), g_(1), fg);
    R -= fg;
    if (K) tangent(m, q, *K);
    if (!dynamic) {
      if (C) C->setZero();
      if (M) M->setZero();
      return;
    }
    Mat6 Mi, Ci, Ki;
    Vec6 feq;
    Kernels::inertia(m, rhoA_, Mi, Ci, Ki, feq);
    R.noalias() += Mi * qdd + Ci * qd + Ki * q;
    R -= feq;
    if (K) *K += Ki;
    if (C) *C = Ci;
    if (M) *M = Mi;
  }

  /// Material kinetic energy of the element, transport V J1 included.
  double kinetic_energy(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd) const {
    return Kernels::kinetic(m, rhoA_, q, qd);
  }
  /// Elastic strain energy Pi_e ((3.1.64), membrane term per membrane_strain()).
  double strain_energy(const SlidingElementMotion& m, const Vec6& q) const {
    return avg_ ? Kernels::avg_strain(m, EA_, EI_, q) : Kernels::strain(m, EA_, EI_, q);
  }
  /// -rhoA int g.r ds over the element (r includes the mesh position s J1).
  double gravity_energy(const SlidingElementMotion& m, const Vec6& q) const {
    return Kernels::gravity_energy(m, rhoA_, g_(0), g_(1), q);
  }
  /// The element's part of the force that drives L: d/dt dL_e/dV - dL_e/dL (L_e = T - Pi - G).
  /// Identity: d/dt (T + Pi + G) = qd.R + F V for any trajectory.
  double drive_force(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd) const {
    return avg_ ? Kernels::avg_drive(m, rhoA_, EA_, EI_, g_(0), g_(1), q, qd, qdd)
                : Kernels::drive(m, rhoA_, EA_, EI_, g_(0), g_(1), q, qd, qdd);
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
  /// Consistent mass at length lo ((5.1.13), (5.1.47)).
  Mat6 mass_matrix(const SlidingElementMotion& m) const {
    Mat6 M, C, K;
    Vec6 f;
    Kernels::inertia(m, rhoA_, M, C, K, f);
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
  /// Section rotation from the third nodal DOF, neglecting the axial strain.
  static double rotation(const SlidingElementMotion& m, double dof3) { return Kernels::rotation(m, dof3); }
  /// d(rotation)/d(dof3) and d2(rotation)/d(dof3)2: the moment's generalized force is M times
  /// the first (virtual work M d(rotation)), its tangent -M times the second.
  static Eigen::Vector2d rotation_derivatives(const SlidingElementMotion& m, double dof3) {
    return Kernels::rotation_derivatives(m, dof3);
  }

 private:
  void tangent(const SlidingElementMotion& m, const Vec6& q, Mat6& K) const {
    if (avg_)
      Kernels::avg_tangent(m, EA_, EI_, q, K);
    else
      Kernels::tangent(m, EA_, EI_, q, K);
  }

  BeamSection2D section_;
  double EA_, EI_, rhoA_;
  Eigen::Vector2d g_;
  bool avg_ = true;  ///< MembraneStrain::Averaged
};

}  // namespace slidebeam
