#pragma once
// Shared data of the Galerkin tests: the sliding-beam section of chapters 4 and 6
// (tests/REFERENCES.md "Sliding-beam properties") and quartic-form helpers.
#include <Eigen/Core>

#include "slidebeam/modal/galerkin_run.hpp"

namespace galerkin_test {
inline slidebeam::BeamProperties section(double g = 0.0) { return {68.96e9, 1.059e-11, 3144.3858, 4.3434e-5, g}; }
/// sum T(i,j,k,l) a_i b_j c_k d_l for a flat N^4 tensor.
inline double form4(const Eigen::VectorXd& T, const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                    const Eigen::VectorXd& d) {
  const int n = static_cast<int>(a.size());
  double s = 0.0;
  for (int l = 0; l < n; ++l)
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) s += T(i + n * (j + n * (k + n * l))) * a(i) * b(j) * c(k) * d(l);
  return s;
}
}  // namespace galerkin_test
