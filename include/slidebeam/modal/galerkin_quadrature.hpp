#pragma once
// The cubic terms of the nonlinear Galerkin sliding beam (chapter 4) evaluated on Q Gauss
// points of S in [0, 1] instead of by contracting the 4-index tensors of mode_integrals.hpp:
// O(Q N^2) per right-hand side instead of O(N^4).
//
// The quartic Lagrangian (docs/derivations/galerkin.md, from (4.1.16)) is an integral of the
// fields p = eta' = sum phi_k' q_k, d = eta'', r = eta_tau' and of the cumulative functions
//   A(S) = int_0^S p^2 = q^T A_S q,   B(S) = int_0^S p r = q^T A_S q',   P(S) = int_0^S s p d = (S p^2 - A)/2
// (the last by parts), with the mode-pair cumulatives A_S(k,l) = int_0^S phi_k' phi_l' tabulated
// once at the Q nodes:
//   L4 = int l4,  l4 = al [p^4/8 + (1-S) p^4/2 + (1-S) S p^3 d/2 - p^2 P/2 - p^2 A/2 + P^2/2 + P A + A^2/2]
//                    + wd d^2 p^2 + ww (1-S) p^4 + g0 [p^2 B/2 - P B - A B - (1-S) p^3 r/2] + m0 B^2
// (al = v^2/l^3, wd = -1/(2 l^5), ww = -Gr/(8 l^2), g0 = v/l^2, m0 = 1/(2 l); the tensors W, Gt, M
// of galerkin_sliding_beam.hpp are these integrals with the fields expanded in modes).
// Lagrange's cubic terms E = d/dtau dL4/dq' - dL4/dq follow by the chain rule through
// dA_S/dq = 2 A_S q, dB_S/dq = A_S q', dB_S/dq' = A_S q (the A_S q' terms cancel):
//   E = Phi1^T W (dLr/dtau - Lp) - Phi2^T W Ld + (A_S q)^T W (dLB/dtau - 2 LA)
// with Lx the partial derivatives of l4 (P eliminated); the q'' term 2 m0 int (A_S q)(A_S q)^T q''
// is the nonlinear mass matrix.
//
// Quadrature: one Gauss-Legendre rule of Q points on [0, 1]. The integrands are products of
// four modes (and of A_S, a product of two integrated once) with polynomial weights of degree
// <= 2, so their highest frequency is 4 beta_N; the rule integrates them to round-off when
// Q >= galerkin_quadrature_points(N) (convergence study: tests/modal/galerkin_quadrature.test.cpp,
// docs/galerkin.md "Speed"). A_S is integrated node to node by 16-point Gauss rules, exact to
// round-off for a product of two modes over a node spacing (phase <= 2 beta_N / Q per interval).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "slidebeam/modal/beam_modes.hpp"
#include "slidebeam/modal/mode_integrals.hpp"

namespace slidebeam {

/// Time-dependent coefficients of the quartic Lagrangian (header comment) and their tau-derivatives:
/// W = w_v Wv + w_d Wd + w_w Ww, Gt = g0 Gs, M = m0 MAA; g0d = d g0/dtau, m0d = d m0/dtau.
struct QuarticCoefficients {
  double w_v, w_d, w_w, g0, g0d, m0, m0d;
};

/// Gauss points of the cubic terms for N modes: Q = 4 N + 12. A Gauss rule of Q points is exact
/// for polynomials of degree 2Q - 1, and e^{i w S} with w = 4 beta_N ~ 4 pi (N - 1/2) needs a
/// degree of about w/2 + O(w^(1/3)): measured, 3 N + 8 points leave 1e-8 relative, 4 N + 8 reach
/// round-off (1e-15) for N = 2 ... 20 (tests/modal/galerkin_quadrature.test.cpp); + 4 is margin.
inline int galerkin_quadrature_points(int modes) { return 4 * modes + 12; }

class GalerkinQuadrature {
 public:
  GalerkinQuadrature() = default;
  GalerkinQuadrature(BeamSupport support, int modes, int points = 0) : N_(modes) {
    Q_ = points > 0 ? points : galerkin_quadrature_points(modes);
    const BeamModes m(support, modes);
    Eigen::VectorXd xr, wr;
    gauss_legendre(Q_, xr, wr);
    S_ = 0.5 * (xr.array() + 1.0);
    W_ = 0.5 * wr;
    Phi1_.resize(Q_, N_);
    Phi2_.resize(Q_, N_);
    Eigen::MatrixXd tmp(N_, 3);
    for (int g = 0; g < Q_; ++g) {
      m.evaluate(S_(g), 2, tmp);
      Phi1_.row(g) = tmp.col(1).transpose();
      Phi2_.row(g) = tmp.col(2).transpose();
    }
    // A_S at the nodes, accumulated over [S_{g-1}, S_g] with 16-point Gauss rules.
    Eigen::VectorXd xs, ws;
    gauss_legendre(16, xs, ws);
    AmatT_.setZero(static_cast<Eigen::Index>(N_) * Q_, N_);
    Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(N_, N_), F(N_, 16), dm(N_, 2);
    double a = 0.0;
    for (int g = 0; g < Q_; ++g) {
      const double b = S_(g), h = b - a;
      for (int k = 0; k < 16; ++k) {
        m.evaluate(a + 0.5 * h * (xs(k) + 1.0), 1, dm);
        F.col(k) = dm.col(1) * std::sqrt(0.5 * h * ws(k));
      }
      acc.noalias() += F * F.transpose();
      AmatT_.middleRows(static_cast<Eigen::Index>(N_) * g, N_) = acc;  // symmetric: rows = columns
      a = b;
    }
    p_.resize(Q_), d_.resize(Q_), r_.resize(Q_), A_.resize(Q_), B_.resize(Q_), dB_.resize(Q_);
    f1_.resize(Q_), f2_.resize(Q_), f3_.resize(Q_);
    AqT_.resize(N_, Q_);
    AuT_.resize(N_, Q_);
    Aq_.resize(Q_, N_);
    WAq_.resize(Q_, N_);
  }

  int points() const noexcept { return Q_; }
  const Eigen::VectorXd& nodes() const noexcept { return S_; }
  const Eigen::VectorXd& weights() const noexcept { return W_; }

  /// E += the cubic terms E(q, q', q'') (header comment, not divided by l); *mass += mass_scale dE/dq''
  /// (the nonlinear part of the mass matrix, 2 m0 int (A_S q)(A_S q)^T) when mass is given.
  void cubic_terms(const QuarticCoefficients& k, const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& a,
                   Eigen::VectorXd& E, Eigen::MatrixXd* mass = nullptr, double mass_scale = 1.0) {
    fields(q, u, true);
    dB_.noalias() = AqT_.transpose() * a;  // dB/dtau = int_0^S (r^2 + p eta_tautau') = u^T A_S u + a^T A_S q
    for (int g = 0; g < Q_; ++g) {
      const double S = S_(g), om = 1.0 - S, w = W_(g);
      const double p = p_(g), d = d_(g), r = r_(g), A = A_(g), B = B_(g), dB = dB_(g) + AuT_.col(g).dot(u);
      const double p2 = p * p, p3 = p2 * p;
      const double P = 0.5 * (S * p2 - A), dP = S * p * r - B;  // P = int_0^S s p d by parts
      const double fa = k.w_v * (-0.5 * p2 + P + A) - k.g0 * B;  // dl4/dA = dl4/dP
      // Lp = dl4/dp + (dl4/dP) S p (P eliminated), Ld = dl4/dd, LA = dl4/dA - (dl4/dP)/2 = fa/2.
      const double Lp = k.w_v * (0.5 * p3 + 2.0 * om * p3 + 1.5 * om * S * p2 * d - p * P - p * A) + 2.0 * k.w_d * d * d * p +
                        4.0 * k.w_w * om * p3 + k.g0 * (p * B - 1.5 * om * p2 * r) + fa * S * p;
      const double Ld = 0.5 * k.w_v * om * S * p3 + 2.0 * k.w_d * d * p2;
      const double dLr = -0.5 * k.g0d * om * p3 - 1.5 * k.g0 * om * p2 * r;  // d/dtau of dl4/dr = -g0 (1-S) p^3/2
      const double dLB = k.g0d * (0.5 * p2 - P - A) + k.g0 * (p * r - dP - 2.0 * B) + 2.0 * k.m0d * B + 2.0 * k.m0 * dB;
      f1_(g) = w * (dLr - Lp);
      f2_(g) = -w * Ld;
      f3_(g) = w * (dLB - fa);
    }
    E.noalias() += Phi1_.transpose() * f1_;
    E.noalias() += Phi2_.transpose() * f2_;
    E.noalias() += AqT_ * f3_;
    if (mass) {  // 2 m0 sum_g w_g (A_Sg q)(A_Sg q)^T: dot products of contiguous columns, lower triangle mirrored
      Aq_ = AqT_.transpose();
      WAq_.noalias() = W_.asDiagonal() * Aq_;
      const double c = 2.0 * k.m0 * mass_scale;
      for (int j = 0; j < N_; ++j)
        for (int i = j; i < N_; ++i) {
          const double m = c * Aq_.col(i).dot(WAq_.col(j));
          (*mass)(i, j) += m;
          if (i != j) (*mass)(j, i) += m;
        }
    }
  }

  /// The quartic part of the energy function, H4 = M(q,q,q',q') - W(q,q,q,q) = int (m0 B^2 - l4_W)
  /// (the term linear in q' drops out of q'.dL/dq' - L).
  double quartic_energy(const QuarticCoefficients& k, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
    fields(q, u, false);
    double H = 0.0;
    for (int g = 0; g < Q_; ++g) {
      const double S = S_(g), om = 1.0 - S;
      const double p = p_(g), d = d_(g), A = A_(g), B = B_(g);
      const double p2 = p * p, p4 = p2 * p2, P = 0.5 * (S * p2 - A);
      const double lw = k.w_v * (0.125 * p4 + 0.5 * om * p4 + 0.5 * om * S * p2 * p * d - 0.5 * p2 * P - 0.5 * p2 * A + 0.5 * P * P +
                                 P * A + 0.5 * A * A) +
                        k.w_d * d * d * p2 + k.w_w * om * p4;
      H += W_(g) * (k.m0 * B * B - lw);
    }
    return H;
  }

 private:
  // p, d, r, A, B at the nodes and A_S q (columns of AqT), A_S q' (AuT).
  void fields(const Eigen::VectorXd& q, const Eigen::VectorXd& u, bool need_au) {
    p_.noalias() = Phi1_ * q;
    d_.noalias() = Phi2_ * q;
    r_.noalias() = Phi1_ * u;
    // AmatT = [A_S1 ... A_SQ]^T (NQ x N), A_S symmetric: AmatT q stacks the A_Sg q (column-major GEMV).
    const Eigen::Index nq = static_cast<Eigen::Index>(N_) * Q_;
    Eigen::Map<Eigen::VectorXd>(AqT_.data(), nq).noalias() = AmatT_ * q;
    if (need_au) Eigen::Map<Eigen::VectorXd>(AuT_.data(), nq).noalias() = AmatT_ * u;
    A_.noalias() = AqT_.transpose() * q;
    B_.noalias() = AqT_.transpose() * u;
  }

  int N_ = 0, Q_ = 0;
  Eigen::VectorXd S_, W_;
  Eigen::MatrixXd Phi1_, Phi2_, AmatT_;
  // workspace
  Eigen::VectorXd p_, d_, r_, A_, B_, dB_, f1_, f2_, f3_;
  Eigen::MatrixXd AqT_, AuT_, Aq_, WAq_;
};

}  // namespace slidebeam
