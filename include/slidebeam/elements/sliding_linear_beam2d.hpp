#pragma once
// Linear, axially inextensible sliding-beam element (section 6.1; equation (3.1.54)).
// Same DOFs and interface as SlidingULBeam2D (th = du2/ds), but
//   T_e = 1/2 rhoA int V^2 + (D u2/Dt)^2 ds  (+ 1/2 rhoA int (N1 qd)^2: placeholder),
//   Pi_e = EI/2 int u2''^2 ds                (+ EA/2 int u1'^2: placeholder),
//   G_e = -rhoA int g1 s + g2 u2 ds.
// Lagrange's equations give the Galerkin form of the kinematic equation
//   rhoA (u_tt + 2V u_ts + V_t u_s + V^2 u_ss) + EI u_ssss = rhoA g2.
// With axial_tension = true the element adds the geometric stiffness of the axial force of
// the inextensible beam, N(s) = rhoA (g1 - dV/dt)(L - s) (int N u2' dN2' ds), which turns it
// into Tabarrok's (3.1.54) (+ the gravity terms of (3.1.55)); that force is prescribed by
// the motion, so it is not in T, Pi, G or F (the energy identity holds with it off).
// The axial DOFs u1 are placeholders with a plain bar mass and EA stiffness (decoupled
// from u2, so the matrices stay regular and their rows vanish at u1 = 0): the system must
// fix every axial DOF (u1 = 0).
#include <Eigen/Core>
#include <cmath>

#include "slidebeam/base/error.hpp"
#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/elements/generated/sliding_linear_beam2d.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

class SlidingLinearBeam2D {
 public:
  static constexpr int num_dofs = 6;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;

  explicit SlidingLinearBeam2D(const BeamSection2D& section, Eigen::Vector2d gravity_channel = {0, 0},
                               bool axial_tension = false)
      : section_(section), EA_(section.EA()), EI_(section.EI()), rhoA_(section.rho * section.A), g_(gravity_channel),
        tension_(axial_tension) {
    section.validate("section");
    require_finite("gravity.g1", g_(0));
    require_finite("gravity.g2", g_(1));
  }

  /// Element residual R(q, qd, qdd; m) and its Jacobians (any pointer may be null).
  /// dynamic = false: statics at this L (Pi and gravity only); C and M are zero.
  void evaluate(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd, bool dynamic, Vec6& R,
                Mat6* K, Mat6* C, Mat6* M) const {
    Vec6 fg;
    sliding_gen::linear_elastic(m, EA_, EI_, q, R);
    sliding_gen::linear_gravity_load(m, rhoA_, g_(0), g_(1), fg);
    R -= fg;
    if (K) sliding_gen::linear_tangent(m, EA_, EI_, q, *K);
    if (tension_) {
      SlidingElementMotion ms = m;
      if (!dynamic) ms.dV = 0.0;  // statics: gravity tension only
      Mat6 KG;
      sliding_gen::linear_tension(ms, rhoA_, g_(0), KG);
      R.noalias() += KG * q;
      if (K) *K += KG;
    }
    if (!dynamic) {
      if (C) C->setZero();
      if (M) M->setZero();
      return;
    }
    Mat6 Mi, Ci, Ki;
    Vec6 feq;
    sliding_gen::linear_inertia(m, rhoA_, Mi, Ci, Ki, feq);
    R.noalias() += Mi * qdd + Ci * qd + Ki * q;
    R -= feq;
    if (K) *K += Ki;
    if (C) *C = Ci;
    if (M) *M = Mi;
  }

  /// Kinetic energy, transport V J1 included (+ placeholder axial part).
  double kinetic_energy(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd) const {
    return sliding_gen::linear_kinetic(m, rhoA_, q, qd);
  }
  /// Elastic strain energy EI/2 int u2''^2 (+ placeholder EA/2 int u1'^2).
  double strain_energy(const SlidingElementMotion& m, const Vec6& q) const { return sliding_gen::linear_strain(m, EA_, EI_, q); }
  /// -rhoA int g.r ds over the element (r includes the mesh position s J1).
  double gravity_energy(const SlidingElementMotion& m, const Vec6& q) const {
    return sliding_gen::linear_gravity_energy(m, rhoA_, g_(0), g_(1), q);
  }
  /// The element's part of the force that drives L: d/dt dL_e/dV - dL_e/dL (L_e = T - Pi - G).
  /// Identity: d/dt (T + Pi + G) = qd.R + F V for any trajectory.
  double drive_force(const SlidingElementMotion& m, const Vec6& q, const Vec6& qd, const Vec6& qdd) const {
    return sliding_gen::linear_drive(m, rhoA_, EA_, EI_, g_(0), g_(1), q, qd, qdd);
  }
  /// Small-displacement elastic stiffness at length lo (textbook Euler-Bernoulli + bar).
  Mat6 linear_stiffness(const SlidingElementMotion& m) const {
    Mat6 K;
    sliding_gen::linear_tangent(m, EA_, EI_, Vec6::Zero(), K);
    return K;
  }
  /// Consistent mass at length lo (bending + placeholder bar).
  Mat6 mass_matrix(const SlidingElementMotion& m) const {
    Mat6 M, C, K;
    Vec6 f;
    sliding_gen::linear_inertia(m, rhoA_, M, C, K, f);
    return M;
  }

  /// Stiffness-proportional (Rayleigh) damping matrix: the linear stiffness (the axial
  /// DOFs are fixed by the system).
  Mat6 stiffness_damping_matrix(const SlidingElementMotion& m, const Vec6&) const { return linear_stiffness(m); }
  /// Interface shared with SlidingCorotationalBeam2D (sliding_beam_system.hpp).
  const BeamSection2D& section() const noexcept { return section_; }
  const Eigen::Vector2d& gravity() const noexcept { return g_; }
  Mat6 mass_matrix(const SlidingElementMotion& m, const Vec6&) const { return mass_matrix(m); }
  /// Section rotation from the third nodal DOF (the slope du2/ds), neglecting the axial strain.
  static double rotation(const SlidingElementMotion& m, double slope) {
    (void)m;
    return std::atan(slope);
  }
  /// Linear theory: a tip moment is the generalized force on the slope itself (theta = u2').
  static Eigen::Vector2d rotation_derivatives(const SlidingElementMotion&, double) { return {1.0, 0.0}; }

 private:
  BeamSection2D section_;
  double EA_, EI_, rhoA_;
  Eigen::Vector2d g_;
  bool tension_;
};

}  // namespace slidebeam
