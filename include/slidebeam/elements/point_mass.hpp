#pragma once
// A point mass (and rotary inertia) at a planar node: R = [m a1, m a2, J a3].
#include <Eigen/Core>

#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

class PointMass2D {
 public:
  static constexpr int num_dofs = 3;
  PointMass2D(double mass, double rotary_inertia) : m_(mass), J_(rotary_inertia) {
    require_non_negative("point_mass.mass", mass);
    require_non_negative("point_mass.rotary_inertia", rotary_inertia);
  }
  template <class S>
  void evaluate(const ElementInput<S, 3>& in, ElementOutput<S, 3>& out) const {
    out.residual.setZero();
    if (in.request.K) out.K.setZero();
    if (in.request.C) out.C.setZero();
    if (in.request.M) out.M.setZero();
    if (!in.request.inertia) return;
    out.residual << m_ * in.a[0], m_ * in.a[1], J_ * in.a[2];
    if (in.request.M) out.M.diagonal() << m_, m_, J_;
  }
  double kinetic_energy(const Eigen::Vector3d& /*u*/, const Eigen::Vector3d& v) const {
    return 0.5 * (m_ * (v[0] * v[0] + v[1] * v[1]) + J_ * v[2] * v[2]);
  }
  double mass() const noexcept { return m_; }
  double rotary_inertia() const noexcept { return J_; }

 private:
  double m_, J_;
};

/// A linear spring and viscous damper from one DOF to ground: R = k u + c v.
class GroundSpring {
 public:
  static constexpr int num_dofs = 1;
  GroundSpring(double stiffness, double damping) : k_(stiffness), c_(damping) {
    require_non_negative("spring.stiffness", stiffness);
    require_non_negative("spring.damping", damping);
  }
  template <class S>
  void evaluate(const ElementInput<S, 1>& in, ElementOutput<S, 1>& out) const {
    out.residual[0] = k_ * in.u[0] + (in.request.inertia ? c_ * in.v[0] : S(0.0));
    if (in.request.K) out.K(0, 0) = k_;
    if (in.request.C) out.C(0, 0) = in.request.inertia ? c_ : 0.0;
    if (in.request.M) out.M(0, 0) = 0.0;
  }
  double strain_energy(const Eigen::Matrix<double, 1, 1>& u) const { return 0.5 * k_ * u[0] * u[0]; }
  /// Power dissipated by the damper, c v^2.
  double damping_power(const Eigen::Matrix<double, 1, 1>& /*u*/, const Eigen::Matrix<double, 1, 1>& v) const { return c_ * v[0] * v[0]; }
  double stiffness() const noexcept { return k_; }
  double damping() const noexcept { return c_; }

 private:
  double k_, c_;
};

}  // namespace slidebeam
