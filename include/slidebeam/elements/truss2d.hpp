#pragma once
// Large-displacement planar truss (section 2.2.2.4's pendulum and truss examples).
// Green-Lagrange strain eps = (l^2 - L^2) / (2 L^2) with a St. Venant-Kirchhoff law
// S = E eps: energy U = E A L eps^2 / 2, force f2 = -f1 = (E A eps / L) d with d the
// current chord, tangent (E A / L)(d d^T / L^2 + eps I) in +-blocks. This total form is
// the converged limit of the updated Lagrangian iteration (both measure the same strain
// and stress). DOFs [u1, v1, u2, v2]; consistent mass rho A L/6 [2 1; 1 2] per direction
// (exact: translations only) or lumped.
#include <Eigen/Core>
#include <array>

#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

class Truss2D {
 public:
  static constexpr int num_dofs = 4;
  Truss2D(const Eigen::Vector2d& X1, const Eigen::Vector2d& X2, double E, double A, double rho, bool lumped_mass = false)
      : x21_(X2 - X1), EA_(E * A), rhoA_(rho * A), lumped_(lumped_mass) {
    require_positive("truss.E", E);
    require_positive("truss.A", A);
    require_non_negative("truss.rho", rho);
    L_ = x21_.norm();
    require_positive("truss length", L_);
  }

  template <class S>
  void evaluate(const ElementInput<S, 4>& in, ElementOutput<S, 4>& out) const {
    const Eigen::Matrix<S, 2, 1> d(x21_.x() + in.u[2] - in.u[0], x21_.y() + in.u[3] - in.u[1]);
    const S eps = (d.squaredNorm() - L_ * L_) / (2.0 * L_ * L_);
    const Eigen::Matrix<S, 2, 1> f = (EA_ * eps / L_) * d;
    out.residual << -f, f;
    if (in.request.K) {
      const Eigen::Matrix<S, 2, 2> k = (EA_ / L_) * (d * d.transpose() / (L_ * L_) + eps * Eigen::Matrix<S, 2, 2>::Identity());
      out.K << k, -k, -k, k;
    }
    Eigen::Matrix<double, 4, 4> Mm = mass_matrix();
    if (in.request.inertia && rhoA_ > 0.0) out.residual.noalias() += Mm * in.a;
    if (in.request.C) out.C.setZero();
    if (in.request.M) out.M = in.request.inertia ? Mm : Eigen::Matrix<double, 4, 4>::Zero();
  }

  Eigen::Matrix<double, 4, 4> mass_matrix() const {
    Eigen::Matrix<double, 4, 4> M = Eigen::Matrix<double, 4, 4>::Zero();
    const double m = rhoA_ * L_;
    if (lumped_) {
      M.diagonal().setConstant(m / 2);
    } else {
      for (int d = 0; d < 2; ++d) {
        M(d, d) = M(2 + d, 2 + d) = m / 3;
        M(d, 2 + d) = M(2 + d, d) = m / 6;
      }
    }
    return M;
  }
  double strain_energy(const Eigen::Vector4d& u) const {
    const Eigen::Vector2d d(x21_.x() + u[2] - u[0], x21_.y() + u[3] - u[1]);
    const double eps = (d.squaredNorm() - L_ * L_) / (2.0 * L_ * L_);
    return 0.5 * EA_ * L_ * eps * eps;
  }
  const Eigen::Vector2d& initial_chord() const noexcept { return x21_; }
  double axial_stiffness() const noexcept { return EA_; }
  double kinetic_energy(const Eigen::Vector4d& /*u*/, const Eigen::Vector4d& v) const { return 0.5 * v.dot(mass_matrix() * v); }
  /// The end sections (N1, V1, M1, N2, V2, M2) of fem/element_forces.hpp: N = axial_force
  /// at both ends (the bar's force along its current chord), no shear, no moment.
  std::array<double, 6> end_sections(const Eigen::Vector4d& u) const {
    const double N = axial_force(u);
    return {N, 0.0, 0.0, N, 0.0, 0.0};
  }
  double axial_force(const Eigen::Vector4d& u) const {  // current (Cauchy-like) force S A l / L
    const Eigen::Vector2d d(x21_.x() + u[2] - u[0], x21_.y() + u[3] - u[1]);
    const double eps = (d.squaredNorm() - L_ * L_) / (2.0 * L_ * L_);
    return EA_ * eps * d.norm() / L_;
  }

 private:
  Eigen::Vector2d x21_;
  double EA_, rhoA_;
  bool lumped_;
  double L_ = 0.0;
};

}  // namespace slidebeam
