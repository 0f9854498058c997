#pragma once
// The rigid rotation of an increment removed from the local DOFs of the 3D updated
// Lagrangian beam (ul_beam3d.hpp): the increment's deformational DOFs
//   u_bar = [0, 0, 0, theta1, l - l_t, 0, 0, theta2]   (local axes of the CURRENT chord frame)
// with theta_i = log(L_c R_i L_t^T), the rotation of node i relative to the element frame
// that follows the chord (L_c: e1 along the current chord, e2 from the nodal section
// vectors turned by the nodes' increment rotations R_i = exp([r_i - r_it]x), as at commit).
//
// Why: the Hermite field (2.1.5)-(2.1.6) takes nodal rotation components as slopes; fed the
// raw increment (a rigid rotation psi of the element gives end slopes psi but a chord at
// sin psi), it sees a spurious bend, end shear 2 EI psi^3 / l^2 in a stress-free element.
// That grows as the square of the element count at a fixed increment rotation and stops
// the 45-degree bend at 32 elements (docs/updated-lagrangian.md, "Mesh refinement").
// With the rigid part removed, every remaining local rotation is a deformation of the
// increment (small), and the element force is exact under rigid motion.
//
// The global force B^T f_bar and its tangent B^T K_bar B + sum_i f_bar_i d^2 u_bar_i / dq^2
// need B = d u_bar / dq and the second derivatives: the element takes them in closed form
// (incremental_corotation3d_derivatives.hpp). The functions here are generic in the scalar
// so that nested dual numbers over the increment's nine independent quantities (chord, two
// rotation vectors), NestedDual<Dual<9>, 9>, give the same derivatives as a reference
// (tests/elements/ul_beam3d_derivatives.test.cpp).
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "slidebeam/base/dual.hpp"
#include "slidebeam/base/nested_dual.hpp"

namespace slidebeam {
namespace corotation_detail {

inline double value_of(double x) { return x; }
template <int N>
double value_of(const Dual<N>& x) {
  return x.v;
}
template <class T, int N>
double value_of(const NestedDual<T, N>& x) {
  return x.value();
}

template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;

template <class S>
S dot(const V3<S>& a, const V3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class S>
V3<S> cross(const V3<S>& a, const V3<S>& b) {
  V3<S> c;
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
  return c;
}

/// exp([w]x) (Rodrigues), series in |w|^2 near 0 so that the derivatives stay finite at w = 0
/// (every increment starts there).
template <class S>
M3<S> rotation_exp(const V3<S>& w) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t2 = dot(w, w);
  S a, b;  // sin t / t, (1 - cos t) / t^2
  if (value_of(t2) < 1e-6) {
    a = 1.0 - t2 * (1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 / 5040.0));
    b = 0.5 - t2 * (1.0 / 24.0 - t2 * (1.0 / 720.0 - t2 / 40320.0));
  } else {
    const S t = sqrt(t2);
    a = sin(t) / t;
    b = (1.0 - cos(t)) / t2;
  }
  M3<S> R;
  // I + a W + b W^2, W^2 = w w^T - t^2 I.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = b * (w[i] * w[j]) + (i == j ? 1.0 - b * t2 : S(0.0));
  R(0, 1) -= a * w[2];
  R(1, 0) += a * w[2];
  R(0, 2) += a * w[1];
  R(2, 0) -= a * w[1];
  R(1, 2) -= a * w[0];
  R(2, 1) += a * w[0];
  return R;
}

/// Rotation vector of a rotation matrix (through its unit quaternion, Shepperd's choice of
/// the largest component; series near the identity, where the deformational rotations live).
template <class S>
V3<S> rotation_log(const M3<S>& R) {
  using std::atan2;
  using std::sqrt;
  const S tr = R(0, 0) + R(1, 1) + R(2, 2);
  S w;
  V3<S> v;
  const double t = value_of(tr), d0 = value_of(R(0, 0)), d1 = value_of(R(1, 1)), d2 = value_of(R(2, 2));
  if (t >= d0 && t >= d1 && t >= d2) {
    w = 0.5 * sqrt(1.0 + tr);
    const S f = 0.25 / w;
    v[0] = (R(2, 1) - R(1, 2)) * f;
    v[1] = (R(0, 2) - R(2, 0)) * f;
    v[2] = (R(1, 0) - R(0, 1)) * f;
  } else {
    const int i = (d0 >= d1 && d0 >= d2) ? 0 : (d1 >= d2 ? 1 : 2), j = (i + 1) % 3, k = (i + 2) % 3;
    v[i] = 0.5 * sqrt(1.0 + R(i, i) - R(j, j) - R(k, k));
    const S f = 0.25 / v[i];
    w = (R(k, j) - R(j, k)) * f;
    v[j] = (R(j, i) + R(i, j)) * f;
    v[k] = (R(k, i) + R(i, k)) * f;
    if (value_of(w) < 0.0) {
      w = -w;
      v = -v;
    }
  }
  // theta = 2 atan(s / w) / s * v, s = |v|.
  const S s2 = dot(v, v);
  S g;
  if (value_of(s2) < 1e-6 * value_of(w * w)) {
    const S x2 = s2 / (w * w);
    g = (2.0 / w) * (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0 - x2 / 9.0))));
  } else {
    const S s = sqrt(s2);
    g = 2.0 * atan2(s, w) / s;
  }
  return v * g;
}

}  // namespace corotation_detail

/// The committed (reference) configuration of one element that the increment is measured
/// from: node positions, frame rows e1, e2, e3, chord length, nodal section vectors, DOFs.
struct CorotationReference {
  Eigen::Vector3d x1, x2, a1, a2;
  Eigen::Matrix3d L;
  double length = 0.0;
  Eigen::Matrix<double, 12, 1> q;
};

/// The frame that follows the current chord (see the header) for the increment's nine
/// quantities z: e1 along the chord c, e3 normal to e1 and to a = R1 a1 + R2 a2 (the nodal
/// section vectors turned by the increment's nodal rotations), e2 = e3 x e1.
template <class S>
struct ChordFrame {
  corotation_detail::V3<S> e1, e2, e3, a;
  corotation_detail::M3<S> R1, R2;
  S lc;  ///< chord length
};

template <class S>
ChordFrame<S> chord_frame(const Eigen::Matrix<S, 9, 1>& z, const CorotationReference& ref) {
  using namespace corotation_detail;
  using std::sqrt;
  V3<S> c, w1, w2;
  for (int i = 0; i < 3; ++i) {
    c[i] = z[i];
    w1[i] = z[3 + i];
    w2[i] = z[6 + i];
  }
  ChordFrame<S> F;
  F.lc = sqrt(dot(c, c));
  F.e1 = c / F.lc;
  F.R1 = rotation_exp(w1);
  F.R2 = rotation_exp(w2);
  for (int i = 0; i < 3; ++i) {
    F.a[i] = S(0.0);
    for (int k = 0; k < 3; ++k) F.a[i] += F.R1(i, k) * ref.a1[k] + F.R2(i, k) * ref.a2[k];
  }
  F.e3 = cross(F.e1, F.a);
  F.e3 = F.e3 / sqrt(dot(F.e3, F.e3));
  F.e2 = cross(F.e3, F.e1);
  return F;
}

/// Deformational local DOFs (see the header), in the element's ordering
/// [u1, v1, w1, tx1, ty1, tz1, u2, v2, w2, tx2, ty2, tz2], from the increment's nine
/// independent quantities z = [chord c = x2 - x1 (3), w1 = r1 - r1t (3), w2 = r2 - r2t (3)]:
/// translations enter only through the chord. Generic in the scalar: with the nested duals
/// of the header's last paragraph it is the reference for the closed-form derivatives
/// (incremental_corotation3d_derivatives.hpp) that the element uses.
template <class S>
Eigen::Matrix<S, 12, 1> deformation_from_chord(const Eigen::Matrix<S, 9, 1>& z, const CorotationReference& ref) {
  using namespace corotation_detail;
  const ChordFrame<S> F = chord_frame(z, ref);
  const V3<S>* E[3] = {&F.e1, &F.e2, &F.e3};
  Eigen::Matrix<S, 12, 1> ub;
  for (int i = 0; i < 12; ++i) ub[i] = S(0.0);
  ub[6] = F.lc - ref.length;
  for (int n = 0; n < 2; ++n) {
    const M3<S>& R = n == 0 ? F.R1 : F.R2;
    // D = L_c R L_t^T: rows of L_c are e1, e2, e3; (R L_t^T)(k, j) = sum_m R(k, m) L_t(j, m).
    M3<S> RLt;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) {
        RLt(k, j) = S(0.0);
        for (int m = 0; m < 3; ++m) RLt(k, j) += R(k, m) * ref.L(j, m);
      }
    M3<S> D;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        D(i, j) = S(0.0);
        for (int k = 0; k < 3; ++k) D(i, j) += (*E[i])[k] * RLt(k, j);
      }
    const V3<S> th = rotation_log(D);
    for (int i = 0; i < 3; ++i) ub[6 * n + 3 + i] = th[i];
  }
  return ub;
}

/// The increment's nine quantities z (see deformation_from_chord) for the global DOFs q.
inline Eigen::Matrix<double, 9, 1> increment_chord_and_rotations(const Eigen::Matrix<double, 12, 1>& q, const CorotationReference& ref) {
  Eigen::Matrix<double, 9, 1> z;
  for (int i = 0; i < 3; ++i) {
    z[i] = (ref.x2[i] - ref.x1[i]) + ((q[6 + i] - ref.q[6 + i]) - (q[i] - ref.q[i]));
    z[3 + i] = q[3 + i] - ref.q[3 + i];
    z[6 + i] = q[9 + i] - ref.q[9 + i];
  }
  return z;
}

/// Rows of dz/dq: z = [c, w1, w2] (dc/dd1 = -I, dc/dd2 = I, dw_i/dr_i = I), as the global
/// DOF each z component moves with and the sign (the chord also moves with d1, negatively).
/// The 12-DOF derivative of any function of z: d/dq_j = sum_k dz_k/dq_j d/dz_k.
inline Eigen::Matrix<double, 9, 12> chord_jacobian() {
  Eigen::Matrix<double, 9, 12> Z = Eigen::Matrix<double, 9, 12>::Zero();
  for (int i = 0; i < 3; ++i) {
    Z(i, i) = -1.0;
    Z(i, 6 + i) = 1.0;
    Z(3 + i, 3 + i) = 1.0;
    Z(6 + i, 9 + i) = 1.0;
  }
  return Z;
}

/// Deformational local DOFs of the increment q - ref.q (see the header).
inline Eigen::Matrix<double, 12, 1> deformational_increment(const Eigen::Matrix<double, 12, 1>& q, const CorotationReference& ref) {
  return deformation_from_chord<double>(increment_chord_and_rotations(q, ref), ref);
}

}  // namespace slidebeam
