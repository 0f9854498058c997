#pragma once
// Galerkin modal model of the axially inextensible sliding beam in the fixed domain
// S = S_bar / L(t) in [0, 1] (chapter 4), as a ResidualSystem in the nondimensional
// time tau = sqrt(EI/(rho A)) t / L0^2 (4.1.24). State u = q (modal coordinates of
// eta = x2_hat / L0 = sum phi_j(S) q_j (4.1.26)), v = dq/dtau, a = d2q/dtau2.
//
// Linear model (4.1.27)-(4.1.29), with gravity (4.3.6) and modal damping:
//   R = a + A q' + B q + C_d q'
//   A = (2v/l) G                                                       (4.1.28)
//   B = (v/l)^2 B1 + (dv/l) B2 - (dv/l) B3 - 2 (v/l)^2 B4 + B5 / l^4   (4.1.29)
//     + (Gr/l) BG                                                      (4.3.6)
// (v = V L0 sqrt(rho A/EI), dv = dv/dtau, l = L/L0, Gr = rho A g L0^3/EI (4.3.3);
// the integrals G, B1..B5, BG are in modal/mode_integrals.hpp).
//
// Nonlinear model: Lagrange's equations of the fixed-domain Lagrangian (4.1.16)
// expanded to fourth order in eta (derivation: tools/derive/galerkin_lagrangian.py,
// docs/derivations/galerkin.md). Dividing by l so that the linear part is exactly
// (4.1.27), the cubic part is (1/l) E(q, q', q'') with
//   Lagrangian quartic part  L4 = W(q,q,q,q) + Gt(q,q,q,q') + M(q,q,q',q')
//   W  = v^2/(8 l^3) pppp - ddpp/(2 l^5) + (v^2/(2 l^3) - Gr/(8 l^2)) w + v^2/(2 l^3) wsd
//        - v^2/(2 l^3) (ppP + ppA) + v^2/(2 l^3) (PP + 2 PA + AA)   (fully symmetrized)
//   Gt = (v/l^2) (ppA/2 - PA - AA - w/2)                             (symmetrized in q slots)
//   M  = AA (pairs (q,q)(q',q'))/(2 l)                               (axial kinetic energy)
//   E_m = d/dtau dL4/dq'_m - dL4/dq_m
// which contains the printed c_ijkl q q q, d_ijkl q q q', e_ijkl q q' q' terms (4.2.16)
// plus the inertia term f_ijkl q q q'' that (4.2.11) eliminates approximately; here it is
// kept exactly (the residual form takes a), so with V = 0 the model conserves energy.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/modal/beam_modes.hpp"
#include "slidebeam/modal/galerkin_quadrature.hpp"
#include "slidebeam/modal/mode_integrals.hpp"
#include "slidebeam/modal/tensor_contraction.hpp"
#include "slidebeam/modal/yuh_young.hpp"
#include "slidebeam/fem/axial_motion.hpp"

namespace slidebeam {

/// Section and material of a uniform beam (SI units).
struct BeamProperties {
  double E = 0.0;    ///< Young's modulus [Pa]
  double I = 0.0;    ///< second moment of area [m^4]
  double rho = 0.0;  ///< density [kg/m^3]
  double A = 0.0;    ///< cross-section area [m^2]
  double g = 0.0;    ///< gravity along the beam axis x1 (away from the channel) [m/s^2], section 4.3
};

enum class GalerkinModel { Linear, Nonlinear };

/// How the cubic terms of the nonlinear model are evaluated: on Gauss points of S from the
/// mode sums (modal/galerkin_quadrature.hpp, O(Q N^2) per evaluation), or by contracting the
/// 4-index tensors of mode_integrals.hpp (O(N^4); the reference form). Automatic takes the
/// tensors up to 4 modes, where they are cheaper (measured per evaluation, N = 4: 1.28 us
/// tensor, 1.44 us quadrature; N = 5: 2.39 against 1.87 us; docs/galerkin.md "Speed"). The
/// stiffness and damping parts of the Jacobian (implicit solvers) always come from the tensors.
enum class GalerkinCubicTerms { Automatic, Quadrature, Tensor };

/// Modal damping added to the discretized equations (section 4.1.4): c_i q'_i.
struct ModalDamping {
  enum class Kind { None, Constant, YuhYoung };
  Kind kind = Kind::None;
  std::vector<double> zeta;  ///< Constant: zeta_i (the last value repeats for higher modes); c_i = 2 zeta_i beta_i^2 / l^2
  /// YuhYoung (6.1.1): zeta_i = k_i / (4 L^2 omega_i), i.e. 2 zeta_i omega_i = k_i / (2 L^2) [1/s, L in m];
  /// k_1 = 0.4874, k_2 = 3.124 m^2/s; modes >= 3 use k_higher (default: k_2).
  double k1 = kYuhYoungK1, k2 = kYuhYoungK2, k_higher = kYuhYoungK2;
};

struct GalerkinOptions {
  BeamSupport support = BeamSupport::Cantilever;
  int modes = 4;
  GalerkinModel model = GalerkinModel::Linear;
  ModalDamping damping{};
  double t_ref = 0.0;  ///< L0 = L(t_ref) is the length scale of (4.1.24) (t_ref > 0 for the parabolic law)
  GalerkinCubicTerms cubic_terms = GalerkinCubicTerms::Automatic;
  int quadrature_points = 0;  ///< Gauss points of the quadrature form (0: galerkin_quadrature_points(modes))
};

class GalerkinSlidingBeam : public ResidualSystem {
 public:
  struct Scalars {
    double l, v, dv;
  };

  GalerkinSlidingBeam(const BeamProperties& p, AxialMotion motion, const GalerkinOptions& opt)
      : prop_(p), motion_(std::move(motion)), opt_(opt) {
    require_positive("beam.E", p.E);
    require_positive("beam.I", p.I);
    require_positive("beam.rho", p.rho);
    require_positive("beam.A", p.A);
    require_finite("beam.g", p.g);
    if (opt.modes < 1 || opt.modes > 30)
      throw InputError("modal.modes", "must be in 1..30, got " + std::to_string(opt.modes));
    for (double z : opt.damping.zeta) require_non_negative("modal.damping.zeta", z);
    if (opt.damping.kind == ModalDamping::Kind::Constant && opt.damping.zeta.empty())
      throw InputError("modal.damping.zeta", "constant modal damping needs at least one zeta value");
    L0_ = motion_.at(opt.t_ref).L;
    require_positive("axial_motion.L(t_ref)", L0_);
    EI_ = p.E * p.I;
    rhoA_ = p.rho * p.A;
    c_ = std::sqrt(EI_ / rhoA_) / (L0_ * L0_);
    grav_ = rhoA_ * p.g * L0_ * L0_ * L0_ / EI_;  // (4.3.3)
    N_ = opt.modes;
    const bool nl = opt.model == GalerkinModel::Nonlinear;
    if (opt.quadrature_points < 0 || opt.quadrature_points > 2000)
      throw InputError("modal.quadrature_points", "must be in 0..2000 (0: the default), got " + std::to_string(opt.quadrature_points));
    I_ = ModeIntegrals(opt.support, N_, false);
    const int n = N_;
    A_.setZero(n, n);
    B_.setZero(n, n);
    Cd_.setZero(n);
    dense_.setZero(n, n);
    E_.setZero(n);
    cubic_ = opt.cubic_terms != GalerkinCubicTerms::Automatic ? opt.cubic_terms
             : N_ <= 4                                       ? GalerkinCubicTerms::Tensor
                                                             : GalerkinCubicTerms::Quadrature;
    if (nl && cubic_ == GalerkinCubicTerms::Tensor) ensure_tensors();
    if (nl && cubic_ == GalerkinCubicTerms::Quadrature) quad_ = GalerkinQuadrature(opt.support, N_, opt.quadrature_points);
  }

  // --- ResidualSystem ---
  int size() const override { return N_; }
  bool symmetric() const override { return false; }
  Matrix make_jacobian() const override {
    Matrix J(N_, N_);
    J.reserve(Eigen::VectorXi::Constant(N_, N_));
    for (int j = 0; j < N_; ++j)
      for (int i = 0; i < N_; ++i) J.insert(i, j) = 0.0;
    J.makeCompressed();
    return J;
  }

  void evaluate(double tau, const Vector& q, const Vector& qd_in, const Vector& a_in, bool dynamic,
                const JacobianCoefficients& cf, Vector* R, Matrix* J) override {
    const Scalars s = scalars(tau);
    assemble_linear(s);
    const int n = N_;
    if (R) {
      R->resize(n);
      R->noalias() = B_ * q;
      if (dynamic) {
        R->noalias() += A_ * qd_in;
        R->array() += Cd_.array() * qd_in.array() + a_in.array();
      }
    }
    if (J) {
      dense_.noalias() = cf.K * B_;
      if (dynamic) {
        dense_.noalias() += cf.C * A_;
        dense_.diagonal().array() += cf.C * Cd_.array() + cf.M;
      }
    }
    if (opt_.model == GalerkinModel::Nonlinear) {
      // q' and q'' are zero in a static evaluation.
      qd_.setZero(n);
      a_.setZero(n);
      if (dynamic) qd_ = qd_in, a_ = a_in;
      const bool stiffness = J && (cf.K != 0.0 || (dynamic && cf.C != 0.0));
      if (cubic_ == GalerkinCubicTerms::Tensor || stiffness) {
        ensure_tensors();
        nonlinear(s, q, R ? R->data() : nullptr, J ? &cf : nullptr, dynamic);
      } else {
        // (1/l) E and, for the explicit solver, (1/l) dE/dq'' (the only Jacobian part it asks for).
        E_.setZero();
        const double il = 1.0 / s.l;
        quad_.cubic_terms(coefficients(s), q, qd_, a_, E_, J && dynamic && cf.M != 0.0 ? &dense_ : nullptr, cf.M * il);
        if (R) R->noalias() += il * E_;
      }
    }
    if (J) {
      if (J->nonZeros() != n * n) throw AnalysisError("GalerkinSlidingBeam: the Jacobian does not have the dense pattern of make_jacobian()");
      std::copy(dense_.data(), dense_.data() + n * n, J->valuePtr());
    }
  }

  // --- scaling (4.1.24) ---
  double L0() const noexcept { return L0_; }
  /// d tau / dt = sqrt(EI/(rho A)) / L0^2.
  double time_scale() const noexcept { return c_; }
  double tau(double t) const noexcept { return c_ * t; }
  double time(double tau) const noexcept { return tau / c_; }
  double gravity_parameter() const noexcept { return grav_; }
  const AxialMotion& motion() const noexcept { return motion_; }
  /// The mode integrals; for the nonlinear model this builds the 4-index tensors on first use.
  const ModeIntegrals& integrals() {
    if (opt_.model == GalerkinModel::Nonlinear) ensure_tensors();
    return I_;
  }
  const GalerkinOptions& options() const noexcept { return opt_; }
  /// The form of the cubic terms in use (Automatic resolved).
  GalerkinCubicTerms cubic_terms() const noexcept { return cubic_; }
  const BeamProperties& properties() const noexcept { return prop_; }

  /// l, v, dv/dtau at tau.
  Scalars scalars(double tau) const {
    const AxialState st = motion_.at(tau / c_);
    return {st.L / L0_, st.V / (c_ * L0_), st.dV / (c_ * c_ * L0_)};
  }
  /// Matrices a_ij (4.1.28) and b_ij (4.1.29) + b^G_ij (4.3.6) at tau (no damping).
  const Eigen::MatrixXd& a_matrix(double tau) { assemble_linear(scalars(tau)); return A_; }
  const Eigen::MatrixXd& b_matrix(double tau) { assemble_linear(scalars(tau)); return B_; }
  /// Damping coefficients c_i (nondimensional) at tau.
  const Eigen::VectorXd& damping(double tau) { assemble_linear(scalars(tau)); return Cd_; }

  /// Physical deflection x2 = L0 eta at the output point: tip S = 1 (cantilever) or mid-span
  /// S = 1/2 (clamped-clamped) [m].
  double tip_deflection(const Vector& q) const {
    return L0_ * (opt_.support == BeamSupport::Cantilever ? I_.phi_tip : I_.phi_mid).dot(q);
  }
  /// Deflected shape mapped to the physical domain: for each S in `S`, the distance
  /// S_bar = L(t) S from the channel exit and x2 = L0 eta(S) [m]. Columns (S_bar, x2).
  Eigen::MatrixXd shape(double tau, const Vector& q, const Eigen::VectorXd& S) const {
    const BeamModes modes(opt_.support, N_);
    const double L = scalars(tau).l * L0_;
    Eigen::MatrixXd out(S.size(), 2);
    for (Eigen::Index k = 0; k < S.size(); ++k) {
      double eta = 0.0;
      for (int i = 0; i < N_; ++i) eta += modes.value(i, 0, S(k)) * q(i);
      out(k, 0) = L * S(k);
      out(k, 1) = L0_ * eta;
    }
    return out;
  }

  /// Energy function H = q'.dL/dq' - L of the modal Lagrangian (4.1.16) (+ gravity),
  /// in joules (x EI/L0). With V = 0 it is the total mechanical energy and is conserved
  /// by the undamped model; with V != 0 its change is the work of the axial drive.
  double energy(double tau, const Vector& q, const Vector& qd) {
    const Scalars s = scalars(tau);
    const double l = s.l, v = s.v;
    // Quadratic Lagrangian: 1/2 l q'q' + v q'^T G q + v^2/(2l) q^T H q - v q^T D2 q' - q^T K q/(2 l^3) - Gr/2 q^T D2 q
    // H2 = 1/2 l q'q' - v^2/(2l) q^T H q + q^T K q/(2 l^3) + Gr/2 q^T D2 q (terms linear in q' drop out).
    double H = 0.5 * l * qd.squaredNorm() - 0.5 * v * v / l * q.dot(I_.H * q) + 0.5 / (l * l * l) * q.dot(I_.K * q) +
               0.5 * grav_ * q.dot(I_.D2 * q);
    if (opt_.model == GalerkinModel::Nonlinear && cubic_ == GalerkinCubicTerms::Quadrature) {
      H += quad_.quartic_energy(coefficients(s), q, qd);
    } else if (opt_.model == GalerkinModel::Nonlinear) {
      // H4 = M(q,q,q',q') - W(q,q,q,q)  (the term linear in q' drops out)
      ensure_tensors();
      const QuarticCoefficients k = coefficients(s);
      w_matrix(k, q);
      contract_first(MAA_, q, Ym_);
      first3(Ym_, q, P1_);
      H += k.m0 * qd.dot(P1_ * qd) - q.dot(ZW_ * q);
    }
    return H * EI_ / L0_;
  }

 private:
  void assemble_linear(const Scalars& s) {
    const double l = s.l, v = s.v, dv = s.dv;
    A_.noalias() = (2.0 * v / l) * I_.G;
    const double vl2 = v * v / (l * l);
    B_.noalias() = vl2 * I_.B1;
    B_.noalias() += (dv / l) * (I_.B2 - I_.B3);
    B_.noalias() -= (2.0 * vl2) * I_.B4;
    B_.noalias() += (1.0 / (l * l * l * l)) * I_.B5;
    if (grav_ != 0.0) B_.noalias() += (grav_ / l) * I_.BG;
    const auto& d = opt_.damping;
    switch (d.kind) {
      case ModalDamping::Kind::None: Cd_.setZero(); break;
      case ModalDamping::Kind::Constant:
        for (int i = 0; i < N_; ++i) {
          const double z = d.zeta[std::min<std::size_t>(i, d.zeta.size() - 1)];
          Cd_(i) = 2.0 * z * I_.beta(i) * I_.beta(i) / (l * l);
        }
        break;
      case ModalDamping::Kind::YuhYoung: {
        const double L = l * L0_;
        for (int i = 0; i < N_; ++i) {
          const double k = i == 0 ? d.k1 : (i == 1 ? d.k2 : d.k_higher);
          Cd_(i) = yuh_young_rate(k, L) / c_;  // 2 zeta omega [1/s] -> per unit tau
        }
        break;
      }
    }
  }

  // Fully symmetrize over the slots in `slots` (a subset of 0..3) by averaging permutations.
  Eigen::VectorXd symmetrize(const Eigen::VectorXd& T, std::vector<int> slots) const {
    const int n = N_;
    Eigen::VectorXd S = Eigen::VectorXd::Zero(T.size());
    std::vector<int> perm = slots;
    std::sort(perm.begin(), perm.end());
    int count = 0;
    do {
      ++count;
      for (int l = 0; l < n; ++l)
        for (int k = 0; k < n; ++k)
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
              int idx[4] = {i, j, k, l}, src[4] = {i, j, k, l};
              for (std::size_t r = 0; r < slots.size(); ++r) src[slots[r]] = idx[perm[r]];
              S(i + n * (j + n * (k + n * l))) += T(src[0] + n * (src[1] + n * (src[2] + n * src[3])));
            }
    } while (std::next_permutation(perm.begin(), perm.end()));
    return S / count;
  }

  void ensure_tensors() {
    if (tensors_) return;
    I_ = ModeIntegrals(opt_.support, N_, true);
    build_tensors();
    tensors_ = true;
  }

  // Time-independent parts of the quartic Lagrangian (see the header comment):
  //   W = (v^2/l^3) Wv - Wd/(2 l^5) - Gr/(8 l^2) Ww,  Gt = (v/l^2) Gs,  M = MAA/(2 l).
  void build_tensors() {
    const int n = N_;
    const std::vector<int> all = {0, 1, 2, 3}, first3 = {0, 1, 2};
    Wv_ = symmetrize(I_.pppp / 8.0 + I_.w / 2.0 + I_.wsd / 2.0 - I_.ppP / 2.0 - I_.ppA / 2.0 + I_.PP / 2.0 + I_.PA + I_.AA / 2.0, all);
    Wd_ = symmetrize(I_.ddpp, all);
    Ww_ = symmetrize(I_.w, all);
    Gs_ = symmetrize(0.5 * I_.ppA - I_.PA - I_.AA - 0.5 * I_.w, first3);
    // M(a,b,c,d) = 1/2 [AA(a,c,b,d) + AA(a,d,b,c)]: q slots (a,b), q' slots (c,d).
    MAA_.setZero(static_cast<Eigen::Index>(n) * n * n * n);
    for (int d = 0; d < n; ++d)
      for (int c = 0; c < n; ++c)
        for (int b = 0; b < n; ++b)
          for (int a = 0; a < n; ++a)
            MAA_(a + n * (b + n * (c + n * d))) =
                0.5 * (I_.AA(a + n * (c + n * (b + n * d))) + I_.AA(a + n * (d + n * (b + n * c))));
    const Eigen::Index n3 = static_cast<Eigen::Index>(n) * n * n;
    Yg_.setZero(n3);
    Ym_.setZero(n3);
    Ymd_.setZero(n3);
    for (auto* m : {&ZW_, &Z1_, &Z2_, &Z3_, &P1_, &P2_, &P3_, &P5_, &Q1_, &Q2_}) m->setZero(n, n);
    E_.setZero(n);
  }

  QuarticCoefficients coefficients(const Scalars& s) const {
    const double l = s.l, v = s.v, dv = s.dv, l2 = l * l, l3 = l2 * l;
    return {v * v / l3, -0.5 / (l3 * l2), -grav_ / (8.0 * l2), v / l2, dv / l2 - 2.0 * v * v / l3, 0.5 / l, -0.5 * v / l2};
  }

  // Y(b,c,d) = sum_a T(a,b,c,d) x_a (first slot contracted).
  void contract_first(const Eigen::VectorXd& T, const Vector& x, Eigen::VectorXd& Y) const {
    const int n = N_;
    Eigen::Map<const Eigen::MatrixXd> Tm(T.data(), n, static_cast<Eigen::Index>(n) * n * n);
    Y.noalias() = Tm.transpose() * x;
  }
  // Z(a,b) = sum_c Y(a,b,c) x_c  (last slot of an N^3 array)
  void last(const Eigen::VectorXd& Y, const Vector& x, Eigen::MatrixXd& Z) const {
    const int n = N_;
    Eigen::Map<const Eigen::MatrixXd> Ym(Y.data(), static_cast<Eigen::Index>(n) * n, n);
    Eigen::Map<Eigen::VectorXd>(Z.data(), static_cast<Eigen::Index>(n) * n).noalias() = Ym * x;
  }
  // Z(c,d) = sum_b Y(b,c,d) x_b  (first slot of an N^3 array)
  void first3(const Eigen::VectorXd& Y, const Vector& x, Eigen::MatrixXd& Z) const {
    const int n = N_;
    Eigen::Map<const Eigen::MatrixXd> Ym(Y.data(), n, static_cast<Eigen::Index>(n) * n);
    Eigen::Map<Eigen::VectorXd>(Z.data(), static_cast<Eigen::Index>(n) * n).noalias() = Ym.transpose() * x;
  }
  // Z(a,c) = sum_b Y(a,b,c) x_b  (middle slot)
  void middle(const Eigen::VectorXd& Y, const Vector& x, Eigen::MatrixXd& Z) const {
    const int n = N_;
    for (int c = 0; c < n; ++c) {
      Eigen::Map<const Eigen::MatrixXd> Yc(Y.data() + static_cast<Eigen::Index>(n) * n * c, n, n);
      Z.col(c).noalias() = Yc * x;
    }
  }
  // W(q,q,q,q) part: ZW(m,n) = sum_t c_t W_t(m,n,q,q).
  void w_matrix(const QuarticCoefficients& k, const Vector& q) {
    ZW_.setZero();
    const int n = N_;
    auto add = [&](const Eigen::VectorXd& T, double c) {
      if (c == 0.0) return;
      modal_detail::contract2(T.data(), n, 0, 1, q.data(), q.data(), c, ZW_.data());
    };
    add(Wv_, k.w_v);
    add(Wd_, k.w_d);
    add(Ww_, k.w_w);
  }

  // Adds (1/l) E(q, q', q'') to R and (1/l) times its Jacobian parts to dense_, with
  //   E_m = d/dtau dL4/dq'_m - dL4/dq_m
  //       = Gt'(q,q,q,m) + 3 Gt(q,q,q',m) - 3 Gt(m,q,q,q') - 4 W(m,q,q,q)
  //       + 2 M'(q,q,q',m) + 4 M(q,q',q',m) - 2 M(m,q,q',q') + 2 M(q,q,q'',m)
  // (' on a tensor: its coefficient differentiated in tau with dl/dtau = v).
  void nonlinear(const Scalars& s, const Vector& q, double* R, const JacobianCoefficients* cf, bool dynamic) {
    const int n = N_;
    const QuarticCoefficients k = coefficients(s);
    const double il = 1.0 / s.l;
    const bool gy = s.v != 0.0 || s.dv != 0.0;
    const Vector &qd = qd_, &qa = a_;
    w_matrix(k, q);
    if (gy) {
      contract_first(Gs_, q, Yg_);  // Yg(b,c,m) = Gs(q,b,c,m)
      first3(Yg_, q, Z1_);          // Z1(c,m) = Gs(q,q,c,m)
      first3(Yg_, qd, Z2_);         // Z2(c,m) = Gs(q,q',c,m)
      last(Yg_, qd, Z3_);           // Z3(b,c) = Gs(q,b,c,q')
    }
    if (dynamic) {
      contract_first(MAA_, q, Ym_);  // Ym(b,c,d) = MAA(q,b,c,d)
      first3(Ym_, q, P1_);           // P1(c,d) = MAA(q,q,c,d)
      last(Ym_, qd, P2_);            // P2(b,c) = MAA(q,b,c,q') = MAA(q,b,q',c)
      first3(Ym_, qd, P3_);          // P3(c,d) = MAA(q,q',c,d)
    }
    if (R) {
      E_.noalias() = -4.0 * (ZW_ * q);
      if (gy) {
        E_.noalias() += (k.g0d * Z1_.transpose()) * q;     // Gt'(q,q,q,m)
        E_.noalias() += (3.0 * k.g0 * Z1_.transpose()) * qd;  // 3 Gt(q,q,q',m)
        E_.noalias() -= (3.0 * k.g0 * Z1_) * qd;              // 3 Gt(m,q,q,q') (Gs symmetric in its first 3 slots)
      }
      if (dynamic) {
        E_.noalias() += (2.0 * k.m0d * P1_.transpose()) * qd;  // 2 M'(q,q,q',m)
        E_.noalias() += (4.0 * k.m0 * P3_.transpose()) * qd;   // 4 M(q,q',q',m)
        E_.noalias() -= (2.0 * k.m0 * P2_) * qd;               // 2 M(m,q,q',q') = 2 MAA(q,m,q',q')
        E_.noalias() += (2.0 * k.m0 * P1_.transpose()) * qa;   // 2 M(q,q,q'',m)
      }
      for (int i = 0; i < n; ++i) R[i] += il * E_(i);
    }
    if (cf) {
      const double kK = cf->K * il, kC = cf->C * il, kM = cf->M * il;
      if (kK != 0.0) {
        dense_.noalias() += (-12.0 * kK) * ZW_;
        if (gy) {
          dense_.noalias() += (3.0 * k.g0d * kK) * Z1_.transpose();
          dense_.noalias() += (6.0 * k.g0 * kK) * Z2_.transpose();
          dense_.noalias() -= (6.0 * k.g0 * kK) * Z3_;
        }
        if (dynamic) {
          contract_first(MAA_, qd, Ymd_);  // Ymd(b,c,d) = MAA(q',b,c,d)
          first3(Ymd_, qd, Q1_);           // Q1(c,d) = MAA(q',q',c,d) = MAA(c,d,q',q')
          middle(Ym_, qa, P5_);            // P5(n,m) = MAA(q,n,q'',m)
          middle(Ymd_, qd, Q2_);           // Q2(n,m) = MAA(q',n,q',m)
          // 2 M' q q q': d/dq_n = 4 M'(n,q,q',m) = 4 m0d MAA(q,n,q',m) = 4 m0d P2(n,m)
          dense_.noalias() += (4.0 * k.m0d * kK) * P2_.transpose();
          // 4 M(q,q',q',m): d/dq_n = 4 MAA(n,q',q',m) = 4 MAA(q',n,q',m) = 4 Q2(n,m)
          dense_.noalias() += (4.0 * k.m0 * kK) * Q2_.transpose();
          // -2 M(m,q,q',q'): d/dq_n = -2 MAA(m,n,q',q') = -2 Q1(m,n)
          dense_.noalias() -= (2.0 * k.m0 * kK) * Q1_;
          // 2 M(q,q,q'',m): d/dq_n = 4 MAA(n,q,q'',m) = 4 MAA(q,n,q'',m): Ym(n,c,m) a_c
          dense_.noalias() += (4.0 * k.m0 * kK) * P5_.transpose();
        }
      }
      if (dynamic && kC != 0.0) {
        if (gy) {
          dense_.noalias() += (3.0 * k.g0 * kC) * Z1_.transpose();  // 3 Gt(q,q,n,m)
          dense_.noalias() -= (3.0 * k.g0 * kC) * Z1_;              // 3 Gt(m,q,q,n)
        }
        dense_.noalias() += (2.0 * k.m0d * kC) * P1_.transpose();               // 2 M'(q,q,n,m)
        dense_.noalias() += (4.0 * k.m0 * kC) * (P2_.transpose() + P3_.transpose());  // 4 [M(q,n,q',m) + M(q,q',n,m)]
        dense_.noalias() -= (4.0 * k.m0 * kC) * P2_;                            // 4 M(m,q,n,q') = 4 MAA(q,m,n,q')
      }
      if (dynamic && kM != 0.0) dense_.noalias() += (2.0 * k.m0 * kM) * P1_.transpose();  // 2 M(q,q,n,m)
    }
  }
  BeamProperties prop_;
  AxialMotion motion_;
  GalerkinOptions opt_;
  double L0_ = 0, EI_ = 0, rhoA_ = 0, c_ = 0, grav_ = 0;
  int N_ = 0;
  ModeIntegrals I_;
  GalerkinCubicTerms cubic_ = GalerkinCubicTerms::Tensor;
  bool tensors_ = false;       // the 4-index tensors below are built (on first use)
  GalerkinQuadrature quad_;    // the quadrature form of the cubic terms
  Eigen::MatrixXd A_, B_, dense_;
  Eigen::VectorXd Cd_;
  Eigen::VectorXd Wv_, Wd_, Ww_, Gs_, MAA_;         // time-independent quartic tensors
  Eigen::VectorXd Yg_, Ym_, Ymd_, E_, qd_, a_;      // workspace (N^3, N)
  Eigen::MatrixXd ZW_, Z1_, Z2_, Z3_, P1_, P2_, P3_, P5_, Q1_, Q2_;  // workspace (N x N)
};

}  // namespace slidebeam
