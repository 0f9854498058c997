#pragma once
// Closed-form first and second derivatives of the deformational increment u_bar(z) of the 3D
// updated Lagrangian beam (incremental_corotation3d.hpp) with respect to the increment's
// nine quantities z = [c, w1, w2] (chord, the nodes' increment rotation vectors):
//   B = d u_bar / dz (12 x 9) and H(f) = sum_i f_i d^2 u_bar_i / dz^2 (9 x 9)
// for the element force B^T f_bar and tangent B^T K_bar B + H(f_bar) (ul_beam3d.hpp).
//
// Notation: Q = [e1 e2 e3] (columns: the chord frame), R_n = exp([w_n]x), abar_n = R_n a_n,
// a = abar_1 + abar_2 = p e1 + q e2 (p = a.e1, q = a.e2 = |e1 x a| > 0), lc = |c|,
// D_n = Q^T R_n L_t^T, theta_n = log D_n. J(x) = I + b [x]x + c [x]x^2 is the left Jacobian
// of SO(3) (d exp(x) exp(x)^T = [J(x) dx]x; b = (1 - cos t)/t^2, c = (t - sin t)/t^3, t = |x|),
// J^-1(x) = I - 1/2 [x]x + beta [x]x^2, beta = 1/t^2 - (1 + cos t)/(2 t sin t).
//
// First derivatives. The frame turns with the spin omega = Omega dz (dQ = [omega]x Q):
//   omega = e1 x dc / lc + e1 X,  X = (sum_n (abar_n x e3) . J(w_n) dw_n - p e3 . dc / lc) / q
// (omega.e2 = -e3.de1, omega.e3 = e2.de1 from e1 = c/lc; omega.e1 = de2.e3 = -e2.dn/|n| with
// n = e1 x a, da = sum_n (J(w_n) dw_n) x abar_n). Then dD_n D_n^T = [sigma_n]x with
//   sigma_n = S_n dz,  S_n = Q^T A_n,  A_n dz = J(w_n) dw_n - omega,
// and d theta_n = J^-1(theta_n) sigma_n, d lc = e1 . dc.
//
// Second derivatives. grad (f_n . theta_n) = A_n^T gamma_n with g_n = J^-T(theta_n) f_n and
// gamma_n = Q g_n; differentiating along delta (the frame turns by omega' = Omega delta):
//   (1) S_n^T [d g_n / d theta] J^-1 S_n                        (g_n through theta_n)
//   (2) (omega' x gamma_n) . A_n dz                             (Q in gamma_n)
//   (3) gamma_n . (DJ(w_n)[delta w_n]) dw_n                     (J(w_n) in A_n)
//   (4) -gamma . DOmega[delta] dz, gamma = gamma_1 + gamma_2    (Omega in A_n)
// with (4) from varying every factor of omega (delta e_i = omega' x e_i, delta abar_n =
// (J(w_n) delta w_n) x abar_n, delta lc = e1 . delta c), plus f_l (I - e1 e1^T)/lc for the
// chord length. Each term is a bilinear form in (delta, dz); the sum is symmetric, and the
// code takes its symmetric part. Everything is fixed-size (3 x 3, 3 x 9, 9 x 9), no
// allocation. Checked against the nested-dual derivatives of deformation_from_chord and
// against central differences in tests/elements/ul_beam3d_derivatives.test.cpp.
#include <Eigen/Core>
#include <cmath>

#include "slidebeam/elements/incremental_corotation3d.hpp"

namespace slidebeam {
namespace corotation_detail {

using Vec3d = Eigen::Vector3d;
using Mat3d = Eigen::Matrix3d;
using Mat39 = Eigen::Matrix<double, 3, 9>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

inline Mat3d skew(const Vec3d& v) {
  Mat3d W;
  W << 0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0;
  return W;
}

/// Horner's rule for sum_k c[k] s^k.
template <int N>
double power_series(const double (&c)[N], double s) {
  double r = c[N - 1];
  for (int k = N - 2; k >= 0; --k) r = r * s + c[k];
  return r;
}

/// b, c of the left Jacobian J(x) and their derivatives b', c' in s = |x|^2. Below s = 1
/// their Taylor series in s (b_k = (-1)^k/(2k+2)!, c_k = (-1)^k/(2k+3)!, through k = 9; the
/// first omitted term is below 1e-21 there), where the closed forms cancel (c' loses
/// ~1e-12 relative at s = 0.1); above, the closed forms lose at most ~30 eps.
struct LeftJacobianCoefficients {
  double b, c, db, dc;
};
inline LeftJacobianCoefficients left_jacobian_coefficients(double s) {
  static constexpr double kB[10] = {1.0 / 2, -1.0 / 24, 1.0 / 720, -1.0 / 40320, 1.0 / 3628800, -1.0 / 479001600,
                                    1.0 / 87178291200, -1.0 / 20922789888000, 1.0 / 6402373705728000,
                                    -1.0 / 2432902008176640000};
  static constexpr double kC[10] = {1.0 / 6, -1.0 / 120, 1.0 / 5040, -1.0 / 362880, 1.0 / 39916800, -1.0 / 6227020800,
                                    1.0 / 1307674368000, -1.0 / 355687428096000, 1.0 / 121645100408832000,
                                    -1.0 / 51090942171709440000.0};
  static constexpr double kDB[9] = {1 * kB[1], 2 * kB[2], 3 * kB[3], 4 * kB[4], 5 * kB[5], 6 * kB[6], 7 * kB[7], 8 * kB[8], 9 * kB[9]};
  static constexpr double kDC[9] = {1 * kC[1], 2 * kC[2], 3 * kC[3], 4 * kC[4], 5 * kC[5], 6 * kC[6], 7 * kC[7], 8 * kC[8], 9 * kC[9]};
  LeftJacobianCoefficients k;
  if (s < 1.0) {
    k.b = power_series(kB, s);
    k.c = power_series(kC, s);
    k.db = power_series(kDB, s);
    k.dc = power_series(kDC, s);
  } else {
    const double t = std::sqrt(s), sn = std::sin(t), cs = std::cos(t);
    k.b = (1.0 - cs) / s;
    k.c = (t - sn) / (s * t);
    k.db = (t * sn - 2.0 * (1.0 - cs)) / (2.0 * s * s);
    k.dc = (t * (1.0 - cs) - 3.0 * (t - sn)) / (2.0 * s * s * t);
  }
  return k;
}

/// beta of J^-1(x) and d beta / ds, s = |x|^2, t < pi. Below s = 1 the Taylor series
/// (beta_k = |B_2k+2| / (2k+2)!, B the Bernoulli numbers; from sympy, through s^13;
/// they fall like pi^-2k, the first omitted term below 1e-21); above, the closed form,
/// whose d beta / ds cancels 1/s^2 against ~1/720 (~1e-13 relative at s = 1; it enters the
/// tangent times |x|^3, so below 1e-16 of it).
inline void inverse_jacobian_coefficients(double s, double& beta, double& dbeta) {
  static constexpr double kBeta[14] = {
      0.083333333333333333,   0.0013888888888888889,  3.3068783068783069e-5,  8.2671957671957672e-7,
      2.0876756987868099e-8,  5.2841901386874932e-10, 1.3382536530684679e-11, 3.3896802963225829e-13,
      8.5860620562778446e-15, 2.1748686985580619e-16, 5.5090028283602295e-18, 1.3954464685812523e-19,
      3.5347070396294675e-21, 8.9535174270375468e-23};
  static constexpr double kDBeta[13] = {
      1 * kBeta[1], 2 * kBeta[2], 3 * kBeta[3], 4 * kBeta[4],   5 * kBeta[5],   6 * kBeta[6],  7 * kBeta[7],
      8 * kBeta[8], 9 * kBeta[9], 10 * kBeta[10], 11 * kBeta[11], 12 * kBeta[12], 13 * kBeta[13]};
  if (s < 1.0) {
    beta = power_series(kBeta, s);
    dbeta = power_series(kDBeta, s);
  } else {
    // beta = 1/s - h, h = cot(t/2) / (2t); d h / dt = -(t / (2 sin^2(t/2)) + cot(t/2)) / (2 t^2).
    const double t = std::sqrt(s), half = 0.5 * t, sh = std::sin(half), cot = std::cos(half) / sh;
    beta = 1.0 / s - cot / (2.0 * t);
    const double dh = -(t / (2.0 * sh * sh) + cot) / (2.0 * s);
    dbeta = (-2.0 / (s * t) - dh) / (2.0 * t);
  }
}

/// The bilinear form (delta, dv) -> u . (DJ(w)[delta]) dv as a 3 x 3 matrix (rows delta):
/// DJ(w)[delta] = 2 (w.delta)(b' W + c' W^2) + b [delta]x + c ([delta]x W + W [delta]x).
inline Mat3d left_jacobian_derivative_form(const Vec3d& u, const Vec3d& w, const LeftJacobianCoefficients& k) {
  const Vec3d uw = u.cross(w);
  const Mat3d Su = skew(u);
  return (2.0 * w) * (k.db * uw + k.dc * uw.cross(w)).transpose() - k.b * Su - k.c * (Su * skew(w)) - k.c * skew(uw);
}

}  // namespace corotation_detail

/// Values, B = d u_bar / dz, and the intermediates that the second derivatives take.
struct DeformationalIncrementDerivatives {
  Eigen::Matrix<double, 12, 1> ub;
  Eigen::Matrix<double, 12, 9> B;  ///< rows 0-2, 7, 8 are zero
  Eigen::Matrix3d Q;               ///< columns e1, e2, e3
  Eigen::Vector3d a, abar[2], w[2], theta[2];
  Eigen::Matrix3d T[2], Jinv[2];   ///< J(w_n), J^-1(theta_n)
  corotation_detail::LeftJacobianCoefficients kw[2];
  double beta[2], dbeta[2];
  double lc = 0.0, p = 0.0, q = 0.0;
  corotation_detail::Mat39 Omega, A[2], S[2];
};

/// u_bar(z) and B (see the header).
inline void deformational_increment_derivatives(const Eigen::Matrix<double, 9, 1>& z, const CorotationReference& ref,
                                                DeformationalIncrementDerivatives& d) {
  using namespace corotation_detail;
  const ChordFrame<double> F = chord_frame<double>(z, ref);
  d.lc = F.lc;
  d.Q.col(0) = F.e1;
  d.Q.col(1) = F.e2;
  d.Q.col(2) = F.e3;
  d.a = F.a;
  d.abar[0] = F.R1 * ref.a1;
  d.abar[1] = F.R2 * ref.a2;
  d.w[0] = z.segment<3>(3);
  d.w[1] = z.segment<3>(6);
  d.p = F.a.dot(F.e1);
  d.q = F.a.dot(F.e2);
  d.ub.setZero();
  d.ub[6] = F.lc - ref.length;
  d.B.setZero();
  d.B.block<1, 3>(6, 0) = F.e1.transpose();
  // Omega (the frame's spin per dz).
  d.Omega.block<3, 3>(0, 0) = skew(F.e1) / F.lc - F.e1 * ((d.p / (d.q * F.lc)) * F.e3.transpose());
  for (int n = 0; n < 2; ++n) {
    const double s = d.w[n].squaredNorm();
    d.kw[n] = left_jacobian_coefficients(s);
    const Mat3d W = skew(d.w[n]);
    d.T[n] = Mat3d::Identity() + d.kw[n].b * W + d.kw[n].c * (W * W);
    d.Omega.block<3, 3>(0, 3 + 3 * n) = F.e1 * ((d.abar[n].cross(F.e3)).transpose() * d.T[n] / d.q);
  }
  for (int n = 0; n < 2; ++n) {
    const Mat3d& R = n == 0 ? F.R1 : F.R2;
    const Mat3d D = d.Q.transpose() * R * ref.L.transpose();
    const Vec3d th = rotation_log<double>(D);
    d.theta[n] = th;
    d.ub.segment<3>(3 + 6 * n) = th;
    inverse_jacobian_coefficients(th.squaredNorm(), d.beta[n], d.dbeta[n]);
    const Mat3d Th = skew(th);
    d.Jinv[n] = Mat3d::Identity() - 0.5 * Th + d.beta[n] * (Th * Th);
    d.A[n] = -d.Omega;
    d.A[n].block<3, 3>(0, 3 + 3 * n) += d.T[n];
    d.S[n].noalias() = d.Q.transpose() * d.A[n];
    d.B.block<3, 9>(3 + 6 * n, 0).noalias() = d.Jinv[n] * d.S[n];
  }
}

/// H(f) = sum_i f_i d^2 u_bar_i / dz^2 (see the header), for the derivatives d at z.
inline Eigen::Matrix<double, 9, 9> deformational_increment_hessian(const DeformationalIncrementDerivatives& d,
                                                                   const Eigen::Matrix<double, 12, 1>& f) {
  using namespace corotation_detail;
  const Vec3d e1 = d.Q.col(0), e2 = d.Q.col(1), e3 = d.Q.col(2);
  const double lc = d.lc, p = d.p, q = d.q;
  Mat9 H = Mat9::Zero();
  H.block<3, 3>(0, 0) = f[6] / lc * (Mat3d::Identity() - e1 * e1.transpose());
  Vec3d gamma = Vec3d::Zero();
  for (int n = 0; n < 2; ++n) {
    const Vec3d fn = f.segment<3>(3 + 6 * n), th = d.theta[n];
    const double s = th.squaredNorm(), tf = th.dot(fn), beta = d.beta[n];
    const Vec3d ttf = th * tf - s * fn;  // theta x (theta x f)
    const Vec3d g = fn + 0.5 * th.cross(fn) + beta * ttf;  // J^-T(theta) f
    const Mat3d N = -0.5 * skew(fn) + (2.0 * d.dbeta[n]) * ttf * th.transpose() +
                    beta * (tf * Mat3d::Identity() + th * fn.transpose() - 2.0 * fn * th.transpose());
    const Eigen::Matrix<double, 3, 9> NB = N * d.B.block<3, 9>(3 + 6 * n, 0);
    H.noalias() += d.S[n].transpose() * NB;                       // (1)
    const Vec3d gn = d.Q * g;
    // (2) with A_n = J(w_n) on the w_n columns - Omega: the Omega part summed over n below.
    H.block<9, 3>(0, 3 + 3 * n).noalias() += d.Omega.transpose() * (skew(gn) * d.T[n]);
    H.block<3, 3>(3 + 3 * n, 3 + 3 * n) += left_jacobian_derivative_form(gn, d.w[n], d.kw[n]);  // (3)
    gamma += gn;
  }
  H.noalias() -= d.Omega.transpose() * (skew(gamma) * d.Omega);  // (2), the Omega part
  // (4): -Y, Y(delta, dz) = gamma . DOmega[delta] dz, term by term of
  //   gamma . omega = gamma . (e1 x dc) / lc + (gamma . e1) X(dz).
  const Mat39 E1d = -skew(e1) * d.Omega, E2d = -skew(e2) * d.Omega, E3d = -skew(e3) * d.Omega;  // delta e_i
  // delta abar_n = (J(w_n) delta w_n) x abar_n = Ab_n delta w_n; delta a = Ad delta.
  Mat3d Ab[2];
  Mat39 Ad = Mat39::Zero();
  Eigen::Matrix<double, 1, 9> X;  // q X as a row in dz
  X.segment<3>(0) = -(p / lc) * e3.transpose();
  for (int n = 0; n < 2; ++n) {
    Ab[n].noalias() = -skew(d.abar[n]) * d.T[n];
    Ad.block<3, 3>(0, 3 + 3 * n) = Ab[n];
    X.segment<3>(3 + 3 * n) = d.abar[n].cross(e3).transpose() * d.T[n];
  }
  const double ge = gamma.dot(e1);
  Mat9 Y = Mat9::Zero();
  // delta e1 x dc / lc and delta (1/lc)
  Y.block<9, 3>(0, 0) -= E1d.transpose() * skew(gamma) / lc;
  Y.block<3, 3>(0, 0) -= e1 * gamma.cross(e1).transpose() / (lc * lc);
  // delta (gamma . e1) X / q and delta (1/q)
  Y.noalias() += (E1d.transpose() * gamma) * X / q;
  const Eigen::Matrix<double, 1, 9> dq = e2.transpose() * Ad + d.a.transpose() * E2d;
  Y.noalias() -= (ge / (q * q)) * dq.transpose() * X;
  // (gamma . e1) / q delta (q X)
  Mat9 dX = Mat9::Zero();
  for (int n = 0; n < 2; ++n) {
    const int j = 3 + 3 * n;
    dX.block<3, 3>(j, j).noalias() += Ab[n].transpose() * (skew(e3) * d.T[n]);
    dX.block<9, 3>(0, j).noalias() -= E3d.transpose() * (skew(d.abar[n]) * d.T[n]);
    dX.block<3, 3>(j, j) += left_jacobian_derivative_form(d.abar[n].cross(e3), d.w[n], d.kw[n]);
  }
  const Eigen::Matrix<double, 1, 9> dp = e1.transpose() * Ad + d.a.transpose() * E1d;
  dX.block<9, 3>(0, 0) -= dp.transpose() * e3.transpose() / lc;
  dX.block<9, 3>(0, 0) -= (p / lc) * E3d.transpose();
  dX.block<3, 3>(0, 0) += (p / (lc * lc)) * e1 * e3.transpose();
  Y.noalias() += (ge / q) * dX;
  H -= Y;
  return 0.5 * (H + H.transpose());
}

}  // namespace slidebeam
