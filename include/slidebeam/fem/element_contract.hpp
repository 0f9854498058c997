#pragma once
// The element kernel contract of DESIGN.md. An element is a small struct with its
// data and a kernel templated on the scalar type:
//   template <class Scalar> void evaluate(const ElementInput<Scalar, N>&, ElementOutput<Scalar, N>&) const;
// `in` holds the element's slice of t, u, v, a; `out` receives the element residual
// R_e = inertia + internal + damping - element loads and whichever of
// K = dR/du, C = dR/dv, M = dR/da were requested.
#include <Eigen/Core>

namespace slidebeam {

/// Which Jacobians an evaluation must fill.
struct EvalRequest {
  bool K = true;
  bool C = false;
  bool M = false;
  bool inertia = false;  ///< include inertia (and damping) terms in the residual
};

template <class Scalar, int N>
struct ElementInput {
  double t = 0.0;
  Eigen::Matrix<Scalar, N, 1> u = Eigen::Matrix<Scalar, N, 1>::Zero();
  Eigen::Matrix<Scalar, N, 1> v = Eigen::Matrix<Scalar, N, 1>::Zero();
  Eigen::Matrix<Scalar, N, 1> a = Eigen::Matrix<Scalar, N, 1>::Zero();
  EvalRequest request{};
};

template <class Scalar, int N>
struct ElementOutput {
  Eigen::Matrix<Scalar, N, 1> residual;
  Eigen::Matrix<Scalar, N, N> K, C, M;
  void set_zero() {
    residual.setZero();
    K.setZero();
    C.setZero();
    M.setZero();
  }
};

}  // namespace slidebeam
