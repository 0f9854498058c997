// Tests for include/slidebeam/elements/corotational_beam2d_inertia.hpp (Catch2 v2, no main).
//
//  1. M, C, K == AutoDiff derivatives of force (random states, |alpha|, |beta| <= 10 rad), all models
//  2. total mass: rigid translation with acceleration a -> translational forces sum to rhoA lo a
//  3. reference configuration: M == textbook consistent frame mass (+ rotary inertia), (a) and (b)
//  4. rigid rotation at constant omega about node 1 -> centripetal force int rhoA omega^2 r dx~
//  5. force/M == independent Gauss quadrature of int rhoA J^T r_ddot + rhoI grad(psi) psi_ddot built
//     from the spec kinematics with a second-order jet type; plus values printed by the sympy script
//  6. Lagrange structure: d/dt (1/2 qd^T M qd) == qd^T f along a trajectory (finite differences)
//  7. exact (a) mass == conventional (b) mass in rigid-body configurations, differs when deformed
//  8. velocity terms are quadratic: C qd = 2 (f - M qdd); no velocity -> f = M qdd, C = 0
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "slidebeam/elements/corotational_beam2d_inertia.hpp"

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
using Vec6AD = Eigen::Matrix<AD, 6, 1>;
using slidebeam::BeamInertiaResult;
using slidebeam::BeamMassModel;
using slidebeam::corotational_beam2d_inertia;

const double kPi = 3.14159265358979323846;

struct State {
  Eigen::Vector2d x21;
  double rhoA, rhoI;
  Vec6 q, qd, qdd;
};

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max(1.0, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

// physical == true: moderately deformed element at an arbitrary rigid rotation, local rotations
// |th| <= 0.5 but total rotations alpha, beta = phi - phio + th + 2 pi k up to +-10 rad.
// physical == false: everything random (alpha, beta uniform in [-10, 10]).
State random_state(std::mt19937& gen, bool physical) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s;
  s.x21 = Eigen::Vector2d(2.0 * U(gen), 2.0 * U(gen));
  if (s.x21.norm() < 0.3) s.x21 += Eigen::Vector2d(0.5, 0.3);
  s.rhoA = 1.5 + U(gen);
  s.rhoI = 0.1 * (1.0 + U(gen));
  const double lo = s.x21.norm();
  const double phio = std::atan2(s.x21(1), s.x21(0));
  if (physical) {
    const double phi = kPi * U(gen);
    const double lc = lo * (1.0 + 0.05 * U(gen));
    s.q(0) = 0.5 * U(gen);
    s.q(1) = 0.5 * U(gen);
    s.q(3) = s.q(0) + lc * std::cos(phi) - s.x21(0);
    s.q(4) = s.q(1) + lc * std::sin(phi) - s.x21(1);
    for (int k : {2, 5}) {
      double a = phi - phio + 0.5 * U(gen);
      a += 2.0 * kPi * std::round(1.4 * U(gen));
      if (std::abs(a) > 10.0) a -= 2.0 * kPi * (a > 0 ? 1 : -1);
      s.q(k) = a;
    }
  } else {
    for (int k : {0, 1, 3, 4}) s.q(k) = 0.4 * lo * U(gen);
    s.q(2) = 10.0 * U(gen);
    s.q(5) = 10.0 * U(gen);
  }
  for (int k = 0; k < 6; ++k) {
    s.qd(k) = 3.0 * U(gen);
    s.qdd(k) = 8.0 * U(gen);
  }
  return s;
}

BeamInertiaResult<double> eval(const State& s, BeamMassModel model) {
  BeamInertiaResult<double> r;
  corotational_beam2d_inertia<double>(s.x21, s.rhoA, s.rhoI, model, s.q, s.qd, s.qdd, r);
  return r;
}

Vec6AD seed(const Vec6& v, bool active) {
  Vec6AD out;
  for (int i = 0; i < 6; ++i) out(i) = active ? AD(v(i), 6, i) : AD(v(i));
  return out;
}

// Jacobian of force w.r.t. q (which == 0), qd (1) or qdd (2) by forward-mode AutoDiff
Mat6 ad_jacobian(const State& s, BeamMassModel model, int which) {
  BeamInertiaResult<AD> r;
  corotational_beam2d_inertia<AD>(s.x21, s.rhoA, s.rhoI, model, seed(s.q, which == 0),
                                  seed(s.qd, which == 1), seed(s.qdd, which == 2), r);
  Mat6 J;
  for (int i = 0; i < 6; ++i) J.row(i) = r.force(i).derivatives().transpose();
  return J;
}

// ---- second-order jet (value, d/dt, d2/dt2) for the independent reference --------------------
struct Jet {
  double v, d, dd;
};
Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
Jet operator*(Jet a, Jet b) { return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2 * a.d * b.d + a.v * b.dd}; }
Jet operator*(double c, Jet a) { return {c * a.v, c * a.d, c * a.dd}; }
Jet operator+(Jet a, double c) { return {a.v + c, a.d, a.dd}; }
Jet inv(Jet a) {
  const double i = 1.0 / a.v;
  return {i, -a.d * i * i, -a.dd * i * i + 2 * a.d * a.d * i * i * i};
}
Jet operator/(Jet a, Jet b) { return a * inv(b); }
Jet jsqrt(Jet a) {
  const double r = std::sqrt(a.v);
  return {r, a.d / (2 * r), a.dd / (2 * r) - a.d * a.d / (4 * r * r * r)};
}
Jet jsin(Jet a) { return {std::sin(a.v), std::cos(a.v) * a.d, std::cos(a.v) * a.dd - std::sin(a.v) * a.d * a.d}; }
Jet jcos(Jet a) { return {std::cos(a.v), -std::sin(a.v) * a.d, -std::sin(a.v) * a.dd - std::cos(a.v) * a.d * a.d}; }
Jet jatan2(Jet y, Jet x) {
  const double r2 = x.v * x.v + y.v * y.v;
  const double n = x.v * y.d - y.v * x.d;
  return {std::atan2(y.v, x.v), n / r2, (x.v * y.dd - y.v * x.dd) / r2 - 2 * n * (x.v * x.d + y.v * y.d) / (r2 * r2)};
}

// Spec kinematics at natural coordinate zeta: position r = X1 + u1 + T(phi) R~ and section angle
// psi = phi + dU~2/dx~, with u_bar from (2.1.44), th from atan2(e1 x a1, e1 . a1), Hermite (2.1.39).
void spec_point(const Eigen::Vector2d& X1, const Eigen::Vector2d& x21, const Jet q[6], double zeta,
                Jet r[2], Jet& psi) {
  const double lo = x21.norm();
  const double phio = std::atan2(x21(1), x21(0));
  const Jet dx = (q[3] - q[0]) + x21(0), dy = (q[4] - q[1]) + x21(1);
  const Jet lc = jsqrt(dx * dx + dy * dy);
  const Jet phi = jatan2(dy, dx);
  const Jet c = jcos(phi), s = jsin(phi);
  const Jet ubar = (lc * lc + (-lo * lo)) / (lc + lo);
  auto local_rot = [&](Jet ang) {
    const Jet a1x = jcos(ang + phio), a1y = jsin(ang + phio);
    return jatan2(c * a1y - s * a1x, c * a1x + s * a1y);
  };
  const Jet th1 = local_rot(q[2]), th2 = local_rot(q[5]);
  const double z = zeta;
  const double xt = lo * (1 + z) / 2;
  const double h3 = lo / 8 * (z * z * z - z * z - z + 1), h6 = lo / 8 * (z * z * z + z * z - z - 1);
  const double dh3 = (3 * z * z - 2 * z - 1) / 4, dh6 = (3 * z * z + 2 * z - 1) / 4;  // (2.1.51)
  const Jet R1 = 0.5 * (1 + z) * ubar + xt;
  const Jet R2 = h3 * th1 + h6 * th2;
  r[0] = (c * R1 - s * R2) + q[0] + X1(0);
  r[1] = (s * R1 + c * R2) + q[1] + X1(1);
  psi = phi + (dh3 * th1 + dh6 * th2);
}

// f_ref = int rhoA J^T r_ddot + rhoI grad(psi) psi_ddot dx~ (4-point Gauss, exact), M_ref = int J^T J ...
void reference_inertia(const State& s, Vec6& f, Mat6& M) {
  const double gz[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const double lo = s.x21.norm();
  const Eigen::Vector2d X1(0.3, -0.7);
  f.setZero();
  M.setZero();
  for (int g = 0; g < 4; ++g) {
    Jet qt[6], r[2], psi;
    for (int k = 0; k < 6; ++k) qt[k] = {s.q(k), s.qd(k), s.qdd(k)};  // q(t) = q + t qd + t^2/2 qdd
    spec_point(X1, s.x21, qt, gz[g], r, psi);
    const Eigen::Vector2d rdd(r[0].dd, r[1].dd);
    const double psidd = psi.dd;
    Eigen::Matrix<double, 2, 6> J;
    Vec6 gpsi;
    for (int k = 0; k < 6; ++k) {
      Jet qk[6];
      for (int j = 0; j < 6; ++j) qk[j] = {s.q(j), j == k ? 1.0 : 0.0, 0.0};
      spec_point(X1, s.x21, qk, gz[g], r, psi);
      J(0, k) = r[0].d;
      J(1, k) = r[1].d;
      gpsi(k) = psi.d;
    }
    const double w = gw[g] * lo / 2;
    f += w * (s.rhoA * J.transpose() * rdd + s.rhoI * gpsi * psidd);
    M += w * (s.rhoA * J.transpose() * J + s.rhoI * gpsi * gpsi.transpose());
  }
}

Mat6 textbook_mass(double lo, double rhoA, double rhoI) {
  const double l = lo;
  Mat6 Mt;
  Mt << 140, 0, 0, 70, 0, 0,                     //
      0, 156, 22 * l, 0, 54, -13 * l,            //
      0, 22 * l, 4 * l * l, 0, 13 * l, -3 * l * l,  //
      70, 0, 0, 140, 0, 0,                       //
      0, 54, 13 * l, 0, 156, -22 * l,            //
      0, -13 * l, -3 * l * l, 0, -22 * l, 4 * l * l;
  Mat6 Mr;
  Mr << 0, 0, 0, 0, 0, 0,                        //
      0, 36, 3 * l, 0, -36, 3 * l,               //
      0, 3 * l, 4 * l * l, 0, -3 * l, -l * l,    //
      0, 0, 0, 0, 0, 0,                          //
      0, -36, -3 * l, 0, 36, -3 * l,             //
      0, 3 * l, -l * l, 0, -3 * l, 4 * l * l;
  return rhoA * lo / 420.0 * Mt + rhoI / (30.0 * lo) * Mr;
}

Mat6 rot6(double phi) {
  Mat6 R = Mat6::Identity();
  const double c = std::cos(phi), s = std::sin(phi);
  for (int b : {0, 3}) {
    R(b, b) = c;
    R(b, b + 1) = -s;
    R(b + 1, b) = s;
    R(b + 1, b + 1) = c;
  }
  return R;
}

const BeamMassModel kModels[3] = {BeamMassModel::Corotational, BeamMassModel::Conventional,
                                  BeamMassModel::Lumped};

}  // namespace

TEST_CASE("corotational_beam2d_inertia: M, C, K are the exact derivatives of force (AutoDiff)",
          "[elements][inertia]") {
  std::mt19937 gen(12345);
  for (int trial = 0; trial < 40; ++trial) {
    const State s = random_state(gen, trial % 2 == 0);
    for (BeamMassModel model : kModels) {
      const auto r = eval(s, model);
      INFO("trial " << trial << " model " << static_cast<int>(model));
      CHECK(rel_err(r.K, ad_jacobian(s, model, 0)) < 1e-12);
      CHECK(rel_err(r.C, ad_jacobian(s, model, 1)) < 1e-12);
      CHECK(rel_err(r.M, ad_jacobian(s, model, 2)) < 1e-12);
      CHECK(rel_err(r.M, r.M.transpose()) < 1e-14);
      // the AutoDiff instantiation returns the same values
      BeamInertiaResult<AD> ra;
      corotational_beam2d_inertia<AD>(s.x21, s.rhoA, s.rhoI, model, seed(s.q, false), seed(s.qd, false),
                                      seed(s.qdd, false), ra);
      for (int i = 0; i < 6; ++i) CHECK(ra.force(i).value() == Approx(r.force(i)).margin(1e-13));
    }
  }
  // central finite differences of K as an AutoDiff-independent spot check
  const State s = random_state(gen, true);
  const auto r = eval(s, BeamMassModel::Corotational);
  const double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    State sp = s, sm = s;
    sp.q(k) += h;
    sm.q(k) -= h;
    const Vec6 fd = (eval(sp, BeamMassModel::Corotational).force - eval(sm, BeamMassModel::Corotational).force) / (2 * h);
    CHECK(rel_err(fd, r.K.col(k)) < 1e-7);
  }
}

TEST_CASE("corotational_beam2d_inertia: rigid translation carries the total mass rhoA lo",
          "[elements][inertia]") {
  std::mt19937 gen(777);
  for (int trial = 0; trial < 10; ++trial) {
    State s = random_state(gen, trial % 2 == 0);
    const Eigen::Vector2d a(3.0 * std::cos(trial), -2.0 + trial * 0.4);
    const Eigen::Vector2d v(0.7 * trial - 2.0, 1.3);
    s.qd << v(0), v(1), 0, v(0), v(1), 0;
    s.qdd << a(0), a(1), 0, a(0), a(1), 0;
    const double lo = s.x21.norm();
    for (BeamMassModel model : kModels) {
      INFO("trial " << trial << " model " << static_cast<int>(model));
      const auto r = eval(s, model);
      CHECK(r.force(0) + r.force(3) == Approx(s.rhoA * lo * a(0)).epsilon(1e-12).margin(1e-12));
      CHECK(r.force(1) + r.force(4) == Approx(s.rhoA * lo * a(1)).epsilon(1e-12).margin(1e-12));
    }
  }
}

TEST_CASE("corotational_beam2d_inertia: reference mass equals the textbook consistent frame mass",
          "[elements][inertia]") {
  const Vec6 zero = Vec6::Zero();
  for (double phio : {0.0, 0.7, -2.4}) {
    const double lo = 1.7, rhoA = 2.5;
    const Eigen::Vector2d x21(lo * std::cos(phio), lo * std::sin(phio));
    for (double rhoI : {0.0, 0.3}) {
      const Mat6 Mtext = rot6(phio) * textbook_mass(lo, rhoA, rhoI) * rot6(phio).transpose();
      for (BeamMassModel model : {BeamMassModel::Corotational, BeamMassModel::Conventional}) {
        INFO("phio " << phio << " rhoI " << rhoI << " model " << static_cast<int>(model));
        BeamInertiaResult<double> r;
        corotational_beam2d_inertia<double>(x21, rhoA, rhoI, model, zero, zero, zero, r);
        CHECK(rel_err(r.M, Mtext) < 1e-14);
        CHECK(r.C.cwiseAbs().maxCoeff() < 1e-14);
        CHECK(r.K.cwiseAbs().maxCoeff() < 1e-14);
        CHECK(r.force.cwiseAbs().maxCoeff() < 1e-14);
      }
    }
  }
  // the textbook matrix itself (horizontal element, entries as printed in the literature)
  BeamInertiaResult<double> r;
  corotational_beam2d_inertia<double>(Eigen::Vector2d(2.0, 0.0), 420.0, 0.0, BeamMassModel::Corotational,
                                      zero, zero, zero, r);
  CHECK(r.M(0, 0) == Approx(2 * 140.0));
  CHECK(r.M(0, 3) == Approx(2 * 70.0));
  CHECK(r.M(1, 1) == Approx(2 * 156.0));
  CHECK(r.M(1, 2) == Approx(2 * 22.0 * 2));
  CHECK(r.M(1, 4) == Approx(2 * 54.0));
  CHECK(r.M(1, 5) == Approx(2 * -13.0 * 2));
  CHECK(r.M(2, 2) == Approx(2 * 4.0 * 4));
  CHECK(r.M(2, 5) == Approx(2 * -3.0 * 4));
  CHECK(r.M(4, 5) == Approx(2 * -22.0 * 2));
  // lumped: rhoA lo / 2 and the HRZ rotational inertia rhoA lo^3 / 78 (+ rhoI lo / 2)
  corotational_beam2d_inertia<double>(Eigen::Vector2d(0.0, 2.0), 3.0, 0.5, BeamMassModel::Lumped, zero,
                                      zero, zero, r);
  CHECK(r.M(0, 0) == Approx(3.0));
  CHECK(r.M(4, 4) == Approx(3.0));
  CHECK(r.M(2, 2) == Approx(3.0 * 8.0 / 78.0 + 0.5));
  CHECK((r.M - Mat6(r.M.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("corotational_beam2d_inertia: rigid rotation about node 1 gives the centripetal force",
          "[elements][inertia]") {
  for (double phio : {0.0, 1.1, -2.9}) {
    for (double gamma : {0.0, 0.8, 4.0, -7.5}) {  // current rigid rotation angle
      const double lo = 1.3, rhoA = 2.0, rhoI = 0.15, w = 2.7;
      const Eigen::Vector2d x21(lo * std::cos(phio), lo * std::sin(phio));
      const Eigen::Vector2d e1(std::cos(phio + gamma), std::sin(phio + gamma));
      const Eigen::Vector2d e2(-e1(1), e1(0));
      Vec6 q, qd, qdd;
      const Eigen::Vector2d u2 = lo * e1 - x21;
      q << 0, 0, gamma, u2(0), u2(1), gamma;
      qd << 0, 0, w, lo * w * e2(0), lo * w * e2(1), w;
      qdd << 0, 0, 0, -lo * w * w * e1(0), -lo * w * w * e1(1), 0;
      BeamInertiaResult<double> r;
      corotational_beam2d_inertia<double>(x21, rhoA, rhoI, BeamMassModel::Corotational, q, qd, qdd, r);
      INFO("phio " << phio << " gamma " << gamma);
      // resultant = int rhoA r_ddot dx~ = -rhoA w^2 int x~ e1 dx~ = -rhoA w^2 lo^2/2 e1 (inward)
      const Eigen::Vector2d resultant(r.force(0) + r.force(3), r.force(1) + r.force(4));
      const Eigen::Vector2d expected = -rhoA * w * w * lo * lo / 2 * e1;
      CHECK((resultant - expected).norm() < 1e-12);
      // consistent distribution: node 1 gets 1/3, node 2 gets 2/3 of it, no transverse force,
      // no nodal moments (radial field, psi_ddot = 0)
      const Eigen::Vector2d f1(r.force(0), r.force(1)), f2(r.force(3), r.force(4));
      CHECK((f1 - expected / 3).norm() < 1e-12);
      CHECK((f2 - 2 * expected / 3).norm() < 1e-12);
      CHECK(std::abs(r.force(2)) < 1e-12);
      CHECK(std::abs(r.force(5)) < 1e-12);
      // the generalized force is the projection of the centripetal field rho A w^2 (r - X1)
      State s{x21, rhoA, rhoI, q, qd, qdd};
      Vec6 fref;
      Mat6 Mref;
      reference_inertia(s, fref, Mref);
      CHECK(rel_err(r.force, fref) < 1e-12);
    }
  }
}

TEST_CASE("corotational_beam2d_inertia: force equals an independent Gauss-quadrature evaluation",
          "[elements][inertia]") {
  std::mt19937 gen(4242);
  for (int trial = 0; trial < 30; ++trial) {
    const State s = random_state(gen, trial % 3 != 0);
    Vec6 fref;
    Mat6 Mref;
    reference_inertia(s, fref, Mref);
    const auto r = eval(s, BeamMassModel::Corotational);
    INFO("trial " << trial);
    CHECK(rel_err(r.force, fref) < 1e-11);
    CHECK(rel_err(r.M, Mref) < 1e-12);
  }
}

TEST_CASE("corotational_beam2d_inertia: agrees with the sympy derivation's printed check values",
          "[elements][inertia]") {
  // Values printed by `python tools/derive/corotational_inertia.py --print-check-values` (force from the
  // un-rotated sympy expression of Lagrange's equations, M, C, K from the generated local ones).
  struct Case {
    double x21[2], rhoA, rhoI, q[6], qd[6], qdd[6], force[6], M[36], C[36], K[36];
  };
  const Case cases[2] = {
      {{1.3, 0.40000000000000002}, 1.7, 0.05,
       {0.11, -0.070000000000000007, 7.9000000000000004, -0.20999999999999999, 0.93000000000000005, -9.5999999999999996},
       {0.5, -1.2, 2.5, 0.80000000000000004, 1.8999999999999999, -3.1000000000000001},
       {-2, 4, 1.5, 3.5, -1, 6},
       {-2.3186796975240549, 1.9182341283640534, 0.28235588477450302, 1.8250372738180194, -3.1934043914010539, 0.44804027929976153},
       {0.91297289896721501, -0.046067339842308708, -0.13696690689813074, 0.34038670739946936, 0.18497393001969686, 0.07774012560456782, -0.046067339842308708, 0.76555504857285939, 0.095876834828691526, -0.021996889344611498, 0.29333533154548153, -0.054418087923197481, -0.13696690689813074, 0.095876834828691526, 0.04980728962484552, -0.07774012560456782, 0.054418087923197481, -0.032821643715722319, 0.34038670739946941, -0.021996889344611525, -0.07774012560456782, 0.7185036727188715, -0.11690970083277663, 0.13696690689813074, 0.18497393001969689, 0.29333533154548158, 0.054418087923197481, -0.11690970083277663, 0.96002427482120289, -0.095876834828691526, 0.07774012560456782, -0.054418087923197481, -0.032821643715722319, 0.13696690689813074, -0.095876834828691526, 0.04980728962484552},
       {-0.73475697266616635, 0.77214534322026951, -0.18875816216737068, 0.73475697266616635, -0.77214534322026951, 0.16340325198602534, -0.31872755397712266, 0.18552968576479167, -0.21201398715145164, 0.31872755397712266, -0.18552968576479167, 0.11504752405552295, 0.04270122463410151, -0.051643465003123459, 0, -0.04270122463410151, 0.051643465003123459, 0, -0.50778698889065221, 0.35739075350121929, -0.08070636855749258, 0.50778698889065221, -0.35739075350121929, 0.10606127873883789, -0.92622234287605543, 1.0570142757920269, -0.17293534245549588, 0.92622234287605543, -1.0570142757920269, 0.26990180555142457, -0.039995658794431267, 0.0062443533968494832, 0, 0.039995658794431267, -0.0062443533968494832, 0},
       {0.16214833784284899, -3.0113109725937841, 0.91016725739592863, -0.16214833784284899, 3.0113109725937841, -0.92514213993484895, -0.55176939870008379, 0.64171898614847711, 0.73711673704711411, 0.55176939870008379, -0.64171898614847711, -0.26855638019511513, -0.21769947873667894, 0.3099386070357158, -0.032739483208252609, 0.21769947873667894, -0.3099386070357158, 0.024554612406189461, 2.830840634860381, -1.9437171865035587, 0.33839914943474914, -2.830840634860381, 1.9437171865035587, -0.32342426689582876, 0.0024060705550299488, -3.6347079588517079, 0.67927647354518506, -0.0024060705550299488, 3.6347079588517079, -1.147836830397184, 0.27848457944952587, -0.14784964227416789, 0.024554612406189461, -0.27848457944952587, 0.14784964227416789, -0.032739483208252609}},
      {{-0.80000000000000004, 1.1000000000000001}, 2.3, 0.0,
       {-0.29999999999999999, 0.20000000000000001, -4.4000000000000004, 0.25, -0.59999999999999998, 3.2999999999999998},
       {-1, 0.29999999999999999, -1.7, 0.59999999999999998, -0.40000000000000002, 2.2000000000000002},
       {0.69999999999999996, -0.20000000000000001, -3, 1.1000000000000001, 2.3999999999999999, -0.5},
       {-49.306591069979063, -21.45878013748527, -1.1844205192894546, 38.394453830919943, 53.539294871596383, 1.9240205215066659},
       {7.8872706159328203, 3.6062773237879053, -0.19054645756908145, -4.1500000793102672, -6.2139990375294776, 0.081852004488154745, 3.6062773237879062, 2.3001227159668485, -0.15878871464090125, -1.7953594670229238, -2.9090550355802494, 0.068210003740128977, -0.19054645756908145, -0.15878871464090125, 0.055118340013970785, -0.081852004488154745, -0.068210003740128977, -0.041338755010478082, -4.1500000793102672, -1.7953594670229243, -0.081852004488154745, 3.5410677596968658, 4.4030811807644961, 0.19054645756908145, -6.2139990375294776, -2.9090550355802494, -0.068210003740128977, 4.4030811807644961, 6.6463255722028025, 0.15878871464090125, 0.081852004488154745, 0.068210003740128977, -0.041338755010478082, 0.19054645756908145, 0.15878871464090125, 0.055118340013970785},
       {51.351594338752321, 4.1205019274341659, -2.3248144562952131, -51.351594338752321, -4.1205019274341659, 2.2767880718394871, 21.019310021158066, -0.49483206282757308, -0.8295916345465848, -21.019310021158066, 0.49483206282757308, 1.1588208960666218, 1.4728005550536909, 1.4110615959246451, 0, -1.4728005550536909, -1.4110615959246451, 0, -40.637126217200851, -9.920577061163101, 1.4168195827710928, 40.637126217200851, 9.920577061163101, -1.3687931983153667, -55.086141705451283, -10.219636058723911, 1.9191854827755288, 55.086141705451283, 10.219636058723911, -2.248414744295566, -2.2208070995568892, -1.6669447829175055, 0, 2.2208070995568892, 1.6669447829175055, 0},
       {334.4610158314369, -176.82798070289195, -19.668644930381319, -334.4610158314369, 176.82798070289195, 20.308585116279488, 44.02174019231235, -218.0318539145095, -10.561210353959586, -44.02174019231235, 218.0318539145095, 13.037602871549677, 8.7624786917639756, 2.971525038427242, -0.22047336005588292, -8.7624786917639756, -2.971525038427242, 0.16535502004191216, -360.08922823584618, 66.201708409454881, 15.980101821212843, 360.08922823584618, -66.201708409454881, -16.620042007111014, -228.06770694056692, 243.66006631891869, 17.202969576360609, 228.06770694056692, -243.66006631891869, -19.679362093950701, -11.792858605464151, -1.6406967686381293, 0.16535502004191216, 11.792858605464151, 1.6406967686381293, -0.22047336005588292}},
  };
  for (const Case& c : cases) {
    State s;
    s.x21 = Eigen::Vector2d(c.x21[0], c.x21[1]);
    s.rhoA = c.rhoA;
    s.rhoI = c.rhoI;
    for (int i = 0; i < 6; ++i) {
      s.q(i) = c.q[i];
      s.qd(i) = c.qd[i];
      s.qdd(i) = c.qdd[i];
    }
    const auto r = eval(s, BeamMassModel::Corotational);
    const Vec6 f = Eigen::Map<const Vec6>(c.force);
    // the script prints row-major 6x6 matrices
    const Mat6 M = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(c.M);
    const Mat6 C = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(c.C);
    const Mat6 K = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(c.K);
    CHECK(rel_err(r.force, f) < 1e-13);
    CHECK(rel_err(r.M, M) < 1e-13);
    CHECK(rel_err(r.C, C) < 1e-13);
    CHECK(rel_err(r.K, K) < 1e-13);
    Vec6 fref;
    Mat6 Mref;
    reference_inertia(s, fref, Mref);
    CHECK(rel_err(fref, f) < 1e-11);
  }
}

TEST_CASE("corotational_beam2d_inertia: Lagrange structure, dT/dt = qd^T f", "[elements][inertia]") {
  // T*(q, qd) = 1/2 qd^T M(q) qd; along q(t) = q + t qd + t^2/2 qdd, qd(t) = qd + t qdd:
  // d/dt T* = qd^T (M qdd + h) = qd^T f (Lagrange's equations without potential).
  std::mt19937 gen(99);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = random_state(gen, true);
    auto energy = [&](double t) {
      State st = s;
      st.q = s.q + t * s.qd + 0.5 * t * t * s.qdd;
      st.qd = s.qd + t * s.qdd;
      const auto r = eval(st, BeamMassModel::Corotational);
      return 0.5 * st.qd.dot(r.M * st.qd);
    };
    const double h = 1e-4;
    const double dTdt = (energy(-2 * h) - 8 * energy(-h) + 8 * energy(h) - energy(2 * h)) / (12 * h);
    const auto r = eval(s, BeamMassModel::Corotational);
    INFO("trial " << trial);
    CHECK(dTdt == Approx(s.qd.dot(r.force)).epsilon(1e-8).margin(1e-8));
  }
}

TEST_CASE("corotational_beam2d_inertia: exact mass vs conventional Q^T F2 Q", "[elements][inertia]") {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    State s = random_state(gen, true);
    const double lo = s.x21.norm();
    const double phio = std::atan2(s.x21(1), s.x21(0));
    // rigid-body configuration: lc = lo, th1 = th2 = 0, any rotation gamma (+ 2 pi k)
    const double gamma = 10.0 * U(gen);
    const Eigen::Vector2d e1(std::cos(phio + gamma), std::sin(phio + gamma));
    s.q(3) = s.q(0) + lo * e1(0) - s.x21(0);
    s.q(4) = s.q(1) + lo * e1(1) - s.x21(1);
    s.q(2) = gamma;
    s.q(5) = gamma - 2.0 * kPi;
    const auto ra = eval(s, BeamMassModel::Corotational);
    const auto rb = eval(s, BeamMassModel::Conventional);
    CHECK(rel_err(ra.M, rb.M) < 1e-13);
    // deformed: the exact mass picks up -w e1 dphi/dq terms and 1/lc scaling
    s.q(2) += 0.3;
    s.q(3) += 0.1 * lo * e1(0);
    s.q(4) += 0.1 * lo * e1(1);
    const auto ra2 = eval(s, BeamMassModel::Corotational);
    const auto rb2 = eval(s, BeamMassModel::Conventional);
    CHECK(rel_err(ra2.M, rb2.M) > 1e-4);
  }
}

TEST_CASE("corotational_beam2d_inertia: velocity terms are quadratic, C qd = 2 h", "[elements][inertia]") {
  // f = M qdd + h(q, qd) with h quadratic in qd, so the exact tangent satisfies C qd = 2 h
  // (a secant "c_eq" with c_eq qd = h, as in (2.2.37), is half of it along qd).
  std::mt19937 gen(31);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = random_state(gen, trial % 2 == 0);
    const auto r = eval(s, BeamMassModel::Corotational);
    const Vec6 h = r.force - r.M * s.qdd;
    CHECK(rel_err(r.C * s.qd, 2.0 * h) < 1e-12);
    State s0 = s;
    s0.qd.setZero();
    const auto r0 = eval(s0, BeamMassModel::Corotational);
    CHECK(rel_err(r0.force, r0.M * s.qdd) < 1e-13);  // no velocity -> no gyroscopic force
    CHECK(r0.C.cwiseAbs().maxCoeff() < 1e-13);
  }
}
