#pragma once
// Time-independent mode integrals of the Galerkin sliding-beam models (chapter 4),
// computed once per (support, N) by composite Gauss-Legendre quadrature on S in [0, 1].
// Nested integrals int_0^S f are evaluated at every quadrature node exactly for the
// panel's degree-(m-1) interpolant (spectral integration matrix), so the double
// integrals of (4.2.19)-(4.2.21) are as accurate as the single ones (~1e-14 relative).
// Panels: 8 N of 16 points, i.e. a phase change below 2 rad per panel for the highest
// product of four modes (frequency ~ 4 beta_N); see tests/modal/mode_integrals.test.cpp.
//
// Matrices (i row, j column; ' = d/dS):
//   G   = int (1-S) phi_i phi_j'           gyroscopic integral of a_ij (4.1.28)
//   B1  = int (1-S)^2 phi_i phi_j''        b_ij (4.1.29) parts
//   B2  = int (1-S) phi_i phi_j''
//   B3  = int S phi_i phi_j'
//   B4  = int (1-S) phi_i phi_j'
//   B5  = int phi_i phi_j''''              (= beta_i^4 delta_ij)
//   BG  = int phi_i [phi_j' - (1-S) phi_j'']   gravity (4.3.6)
//   D1  = int phi_i' phi_j',  D2 = int (1-S) phi_i' phi_j',  H = int (1-S)^2 phi_i' phi_j',
//   K   = int phi_i'' phi_j''
// Cumulative functions A_kl(S) = int_0^S phi_k' phi_l',  P_kl(S) = int_0^S s phi_k' phi_l'' ds.
// Four-index tensors T(i,j,k,l), stored flat with strides (1, N, N^2, N^3):
//   pppp = int phi_i' phi_j' phi_k' phi_l'          ddpp = int phi_i'' phi_j'' phi_k' phi_l'
//   w    = int (1-S) phi_i' phi_j' phi_k' phi_l'    wsd  = int (1-S) S phi_i' phi_j' phi_k' phi_l''
//   ppA  = int phi_i' phi_j' A_kl                   ppP  = int phi_i' phi_j' P_kl
//   AA   = int A_ij A_kl     PA = int P_ij A_kl     PP   = int P_ij P_kl
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "slidebeam/modal/beam_modes.hpp"

namespace slidebeam {

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_m, Golub-Welsch-free).
inline void gauss_legendre(int m, Eigen::VectorXd& x, Eigen::VectorXd& w) {
  constexpr double pi = 3.14159265358979323846264338327950288;
  x.resize(m);
  w.resize(m);
  for (int i = 0; i < m; ++i) {
    double z = std::cos(pi * (i + 0.75) / (m + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= m; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (m == 1) p0 = 1.0;
      dp = m * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x(m - 1 - i) = z;
    w(m - 1 - i) = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

/// Composite Gauss rule on [0, 1] with a cumulative-integration operator.
class CompositeQuadrature {
 public:
  CompositeQuadrature(int panels, int points) : P_(panels), m_(points) {
    Eigen::VectorXd xr, wr;
    gauss_legendre(m_, xr, wr);
    const double h = 1.0 / P_;
    x_.resize(P_ * m_);
    w_.resize(P_ * m_);
    for (int p = 0; p < P_; ++p)
      for (int r = 0; r < m_; ++r) {
        x_(p * m_ + r) = h * (p + 0.5 * (xr(r) + 1.0));
        w_(p * m_ + r) = 0.5 * h * wr(r);
      }
    // Q(r, s) = int_{-1}^{x_r} l_s(x) dx for the Lagrange basis l_s on the Gauss nodes,
    // integrated exactly by an m-point Gauss rule mapped onto [-1, x_r]; scaled by h/2.
    Q_.resize(m_, m_);
    for (int r = 0; r < m_; ++r)
      for (int s = 0; s < m_; ++s) {
        double acc = 0.0;
        for (int g = 0; g < m_; ++g) {
          const double y = -1.0 + 0.5 * (x_ref(xr, r) + 1.0) * (xr(g) + 1.0);
          double l = 1.0;
          for (int t = 0; t < m_; ++t)
            if (t != s) l *= (y - xr(t)) / (xr(s) - xr(t));
          acc += 0.5 * (xr(r) + 1.0) * wr(g) * l;
        }
        Q_(r, s) = 0.5 * h * acc;
      }
  }
  int size() const noexcept { return P_ * m_; }
  const Eigen::VectorXd& nodes() const noexcept { return x_; }
  const Eigen::VectorXd& weights() const noexcept { return w_; }

  /// F(n, c) = int_0^{x_n} f(s, c) ds for every column c of f (f sampled at the nodes).
  Eigen::MatrixXd cumulative(const Eigen::MatrixXd& f) const {
    Eigen::MatrixXd F(f.rows(), f.cols());
    Eigen::RowVectorXd base = Eigen::RowVectorXd::Zero(f.cols());
    for (int p = 0; p < P_; ++p) {
      const auto fp = f.middleRows(p * m_, m_);
      F.middleRows(p * m_, m_) = (Q_ * fp).rowwise() + base;
      base += w_.segment(p * m_, m_).transpose() * fp;
    }
    return F;
  }

 private:
  static double x_ref(const Eigen::VectorXd& xr, int r) { return xr(r); }
  int P_, m_;
  Eigen::VectorXd x_, w_;
  Eigen::MatrixXd Q_;
};

/// All mode integrals of the linear, nonlinear and gravity Galerkin models for N modes.
struct ModeIntegrals {
  int N = 0;
  BeamSupport support = BeamSupport::Cantilever;
  Eigen::VectorXd beta;                    ///< eigenvalues beta_i
  Eigen::VectorXd phi_tip, phi_mid;        ///< phi_i(1), phi_i(1/2)
  Eigen::MatrixXd G, B1, B2, B3, B4, B5, BG, D1, D2, H, K;
  // four-index tensors, flat N^4 (strides 1, N, N^2, N^3)
  Eigen::VectorXd pppp, ddpp, w, wsd, ppA, ppP, AA, PA, PP;

  ModeIntegrals() = default;
  ModeIntegrals(BeamSupport sup, int n, bool with_tensors = true) : N(n), support(sup) {
    const BeamModes modes(sup, n);
    const CompositeQuadrature quad(8 * n, 16);
    const int nq = quad.size();
    const Eigen::VectorXd& x = quad.nodes();
    const Eigen::VectorXd& wq = quad.weights();
    std::vector<Eigen::MatrixXd> d(6, Eigen::MatrixXd(nq, n));  // d[k](node, mode)
    Eigen::MatrixXd tmp(n, 6);
    for (int q = 0; q < nq; ++q) {
      modes.evaluate(x(q), 5, tmp);
      for (int k = 0; k < 6; ++k) d[k].row(q) = tmp.col(k).transpose();
    }
    beta.resize(n);
    phi_tip.resize(n);
    phi_mid.resize(n);
    for (int i = 0; i < n; ++i) {
      beta(i) = modes.beta(i);
      phi_tip(i) = modes.value(i, 0, 1.0);
      phi_mid(i) = modes.value(i, 0, 0.5);
    }
    const Eigen::ArrayXd one_m = 1.0 - x.array();
    auto mat = [&](const Eigen::ArrayXd& weight, int ki, int kj) -> Eigen::MatrixXd {
      return d[ki].transpose() * ((wq.array() * weight).matrix().asDiagonal() * d[kj]);
    };
    const Eigen::ArrayXd ones = Eigen::ArrayXd::Ones(nq);
    G = mat(one_m, 0, 1);
    B1 = mat(one_m * one_m, 0, 2);
    B2 = mat(one_m, 0, 2);
    B3 = mat(x.array(), 0, 1);
    B4 = mat(one_m, 0, 1);
    B5 = mat(ones, 0, 4);
    BG = mat(ones, 0, 1) - mat(one_m, 0, 2);
    D1 = mat(ones, 1, 1);
    D2 = mat(one_m, 1, 1);
    H = mat(one_m * one_m, 1, 1);
    K = mat(ones, 2, 2);
    if (!with_tensors) return;
    // Pair functions at the nodes: column (i + N j).
    const int n2 = n * n;
    auto pair = [&](int ki, int kj, const Eigen::ArrayXd& weight) {
      Eigen::MatrixXd F(nq, n2);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) F.col(i + n * j) = (d[ki].col(i).array() * d[kj].col(j).array() * weight).matrix();
      return F;
    };
    const Eigen::MatrixXd pp = pair(1, 1, ones);
    const Eigen::MatrixXd dd = pair(2, 2, ones);
    const Eigen::MatrixXd pd_s = pair(1, 2, x.array());  // s phi_k' phi_l''
    const Eigen::MatrixXd Acum = quad.cumulative(pp);
    const Eigen::MatrixXd Pcum = quad.cumulative(pd_s);
    auto tensor = [&](const Eigen::MatrixXd& F1, const Eigen::ArrayXd& weight, const Eigen::MatrixXd& F2) {
      const Eigen::MatrixXd T = F1.transpose() * ((wq.array() * weight).matrix().asDiagonal() * F2);
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(T.data(), T.size()));
    };
    pppp = tensor(pp, ones, pp);
    ddpp = tensor(dd, ones, pp);
    w = tensor(pp, one_m, pp);
    wsd = tensor(pp, one_m * x.array(), pair(1, 2, ones));
    ppA = tensor(pp, ones, Acum);
    ppP = tensor(pp, ones, Pcum);
    AA = tensor(Acum, ones, Acum);
    PA = tensor(Pcum, ones, Acum);
    PP = tensor(Pcum, ones, Pcum);
  }
};

}  // namespace slidebeam
