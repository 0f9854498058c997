#pragma once
// One-DOF residual systems for solver tests: the boilerplate of a 1 x 1 symmetric system
// (ScalarSystem) and the forced Duffing oscillator R = m a + c v + k u + k3 u^3 - f0 cos(w t)
// with its exact Jacobian (Oscillator; k3 = c = f0 = 0: u = cos(sqrt(k/m) t) from u0 = 1).
#include <cmath>

#include "slidebeam/fem/residual_system.hpp"

namespace slidebeam::testing {

class ScalarSystem : public ResidualSystem {
 public:
  int size() const override { return 1; }
  bool symmetric() const override { return true; }
  Matrix make_jacobian() const override {
    Matrix J(1, 1);
    J.insert(0, 0) = 0.0;
    J.makeCompressed();
    return J;
  }
};

class Oscillator : public ScalarSystem {
 public:
  double m = 2.0, c = 0.0, k = 8.0, k3 = 0.0, f0 = 0.0, w = 0.0;
  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool, const JacobianCoefficients& cf, Vector* R,
                Matrix* J) override {
    if (R) {
      R->resize(1);
      (*R)[0] = m * a[0] + c * v[0] + k * u[0] + k3 * u[0] * u[0] * u[0] - f0 * std::cos(w * t);
    }
    if (J) J->valuePtr()[0] = cf.K * (k + 3 * k3 * u[0] * u[0]) + cf.C * c + cf.M * m;
  }
};

}  // namespace slidebeam::testing
