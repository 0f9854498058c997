#pragma once
// The Galerkin sliding beam as a first-order system in physical time, for outside integrators
// (scipy's solve_ivp through the Python bindings): y = [q, dq/dt], t in seconds,
//   dy/dt = [dq/dt, d2q/dt2],  d2q/dt2 = c^2 q'',  q'' = -M(q)^-1 r(tau, q, q')
// with tau = c t, q' = (dq/dt)/c, c = sqrt(EI/(rho A))/L0^2 (4.1.24), and R = M q'' + r the
// residual of galerkin_sliding_beam.hpp (linear (4.1.27)-(4.1.29) or with the cubic terms).
// Jacobian: with R(q, q', q''(q, q')) = 0, dq''/dq = -M^-1 dR/dq and dq''/dq' = -M^-1 dR/dq'
// (both at the current q''), so
//   d(dy/dt)/dy = [[0, I], [c^2 dq''/dq, c dq''/dq']].
#include <Eigen/Core>
#include <Eigen/LU>

#include "slidebeam/base/error.hpp"
#include "slidebeam/modal/galerkin_sliding_beam.hpp"

namespace slidebeam {

class GalerkinFirstOrder {
 public:
  explicit GalerkinFirstOrder(GalerkinSlidingBeam& beam)
      : beam_(beam), n_(beam.size()), J_(beam.make_jacobian()), zero_(Eigen::VectorXd::Zero(n_)), lu_(n_) {}

  int size() const noexcept { return 2 * n_; }

  /// dy/dt at (t, y), y = [q, dq/dt] [-, 1/s].
  Eigen::VectorXd rhs(double t, const Eigen::VectorXd& y) {
    check(y);
    accelerate(t, y);
    Eigen::VectorXd dy(2 * n_);
    const double c = beam_.time_scale();
    dy << y.tail(n_), c * c * qdd_;
    return dy;
  }

  /// d(dy/dt)/dy at (t, y) (2N x 2N).
  Eigen::MatrixXd jacobian(double t, const Eigen::VectorXd& y) {
    check(y);
    accelerate(t, y);
    const double c = beam_.time_scale(), tau = beam_.tau(t);
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(2 * n_, 2 * n_);
    out.topRightCorner(n_, n_).setIdentity();
    beam_.evaluate(tau, q_, u_, qdd_, true, JacobianCoefficients{1.0, 0.0, 0.0}, nullptr, &J_);
    out.bottomLeftCorner(n_, n_) = -(c * c) * lu_.solve(Eigen::MatrixXd(J_));
    beam_.evaluate(tau, q_, u_, qdd_, true, JacobianCoefficients{0.0, 1.0, 0.0}, nullptr, &J_);
    out.bottomRightCorner(n_, n_) = -c * lu_.solve(Eigen::MatrixXd(J_));
    return out;
  }

 private:
  void check(const Eigen::VectorXd& y) const {
    if (y.size() != 2 * n_)
      throw InputError("y", "needs " + std::to_string(2 * n_) + " entries ([q, dq/dt] for " + std::to_string(n_) + " modes), got " +
                                std::to_string(y.size()));
  }
  // q'' from R(q, q', q'') = M q'' + r = 0; leaves M factored in lu_.
  void accelerate(double t, const Eigen::VectorXd& y) {
    const double c = beam_.time_scale();
    q_ = y.head(n_);
    u_ = y.tail(n_) / c;
    beam_.evaluate(beam_.tau(t), q_, u_, zero_, true, JacobianCoefficients{0.0, 0.0, 1.0}, &R_, &J_);
    lu_.compute(Eigen::MatrixXd(J_));
    qdd_ = lu_.solve(-R_);
  }

  GalerkinSlidingBeam& beam_;
  int n_;
  ResidualSystem::Matrix J_;
  Eigen::VectorXd zero_, q_, u_, qdd_, R_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace slidebeam
