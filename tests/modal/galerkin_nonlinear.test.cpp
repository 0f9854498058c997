// Nonlinear Galerkin model: Lagrange's equations of the fixed-domain Lagrangian (4.1.16)
// to 4th order (docs/derivations/galerkin.md), with gravity (4.3.1)-(4.3.7).
// References: (1) central finite differences of the residual (independent of the hand-derived
// Jacobian); (2) energy conservation with V = 0 (with and without gravity); (3) with V != 0 the
// energy balance dH/dtau = -dL/dtau|explicit of the quartic Lagrangian, evaluated here directly
// from the raw (unsymmetrized) mode tensors; (4) small amplitude: the linear frequency beta_1^2.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "modal/galerkin_fixture.hpp"

using namespace slidebeam;
using galerkin_test::form4;
using galerkin_test::section;

TEST_CASE("nonlinear residual: Jacobians equal central differences", "[modal][galerkin][nonlinear]") {
  for (auto sup : {BeamSupport::Cantilever, BeamSupport::ClampedClamped}) {
    GalerkinOptions o;
    o.modes = 5;
    o.support = sup;
    o.model = GalerkinModel::Nonlinear;
    o.damping.kind = ModalDamping::Kind::YuhYoung;
    GalerkinSlidingBeam b(section(9.81), AxialMotion::repositional(1.5, 0.7, 0.875), o);
    const int n = 5;
    Eigen::VectorXd q(n), qd(n), a(n);
    q << 0.05, -0.02, 0.01, 0.004, -0.002;
    qd << 0.3, 0.1, -0.2, 0.05, 0.02;
    a << -1.0, 2.0, 0.5, -3.0, 1.0;
    const double tau = b.tau(0.31);
    auto J = b.make_jacobian();
    Eigen::VectorXd Rp(n), Rm(n);
    for (int w = 0; w < 3; ++w) {
      const JacobianCoefficients c{w == 0 ? 1.0 : 0.0, w == 1 ? 1.0 : 0.0, w == 2 ? 1.0 : 0.0};
      b.evaluate(tau, q, qd, a, true, c, nullptr, &J);
      const Eigen::MatrixXd Ja(J);
      Eigen::MatrixXd Jf(n, n);
      for (int j = 0; j < n; ++j) {
        const double h = 1e-6;
        Eigen::VectorXd u1 = q, u2 = q, v1 = qd, v2 = qd, a1 = a, a2 = a;
        Eigen::VectorXd& x1 = w == 0 ? u1 : (w == 1 ? v1 : a1);
        Eigen::VectorXd& x2 = w == 0 ? u2 : (w == 1 ? v2 : a2);
        x1(j) += h;
        x2(j) -= h;
        b.evaluate(tau, u1, v1, a1, true, c, &Rp, nullptr);
        b.evaluate(tau, u2, v2, a2, true, c, &Rm, nullptr);
        Jf.col(j) = (Rp - Rm) / (2 * h);
      }
      INFO("support " << to_string(sup) << ", derivative " << w);
      CHECK((Ja - Jf).norm() <= 1e-7 * Ja.norm());  // central differences: O(h^2) + round-off/h ~ 1e-9
    }
  }
}

TEST_CASE("nonlinear model with V = 0 conserves its energy (with and without gravity)", "[modal][galerkin][nonlinear]") {
  for (double g : {0.0, 9.81}) {
    GalerkinOptions o;
    o.modes = 4;
    o.model = GalerkinModel::Nonlinear;
    GalerkinSlidingBeam b(section(g), AxialMotion::constant(1.5), o);
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(4), qd0 = q0;
    q0(0) = 0.25;  // tip 0.5 L0: a large deflection, nonlinear terms ~10 % of the linear ones
    q0(1) = 0.02;
    GalerkinRunSettings rs;
    rs.t_end = 1.0;
    rs.output_dt = 0.01;
    rs.rtol = 1e-11;
    rs.atol = 1e-13;
    const auto h = run_galerkin(b, rs, q0, qd0);
    REQUIRE(h.completed);
    double dev = 0.0;
    for (double e : h.energy) dev = std::max(dev, std::abs(e - h.energy.front()));
    INFO("g = " << g << ": H0 = " << h.energy.front() << " J, max |H - H0| = " << dev);
    CHECK(dev <= 1e-9 * h.energy.front());  // RK tolerance 1e-11 over ~1.5 periods
  }
}

TEST_CASE("nonlinear model with sliding satisfies the Lagrangian energy balance", "[modal][galerkin][nonlinear]") {
  // Test case #6 of 4.2.3.1 (repositional extrusion L0 = 1.5, c0 = 0.7, t0 = 0.875), 0.875 s.
  const int n = 4;
  GalerkinOptions o;
  o.modes = n;
  o.model = GalerkinModel::Nonlinear;
  GalerkinSlidingBeam b(section(), AxialMotion::repositional(1.5, 0.7, 0.875), o);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n), qd0 = q0;
  q0(0) = 0.2;
  GalerkinRunSettings rs;
  rs.t_end = 0.875;
  rs.output_dt = 0.875 / 2000;
  rs.rtol = 1e-11;
  rs.atol = 1e-13;
  const auto h = run_galerkin(b, rs, q0, qd0);
  REQUIRE(h.completed);
  const auto& I = b.integrals();
  // explicit tau-derivative of L2 + L4 (dl/dtau = v); L4 from the raw tensors:
  //   L4 = v^2/l^3 [pppp/8 + w/2 + wsd/2 - ppP/2 - ppA/2 + PP/2 + PA + AA/2](qqqq) - ddpp(qqqq)/(2 l^5)
  //      + v/l^2 [ppA/2 - PA - AA - w/2](q,q,q,q') + AA(q,q',q,q')/(2 l)
  std::vector<double> rate(h.t.size());
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    const auto s = b.scalars(b.tau(h.t[k]));
    const double l = s.l, v = s.v, dv = s.dv;
    const Eigen::VectorXd &q = h.q[k], &qd = h.qdot[k];
    const double Wv = form4(I.pppp, q, q, q, q) / 8 + form4(I.w, q, q, q, q) / 2 + form4(I.wsd, q, q, q, q) / 2 -
                      form4(I.ppP, q, q, q, q) / 2 - form4(I.ppA, q, q, q, q) / 2 + form4(I.PP, q, q, q, q) / 2 +
                      form4(I.PA, q, q, q, q) + form4(I.AA, q, q, q, q) / 2;
    const double Wd = form4(I.ddpp, q, q, q, q);
    const double Gs = form4(I.ppA, q, q, q, qd) / 2 - form4(I.PA, q, q, q, qd) - form4(I.AA, q, q, q, qd) - form4(I.w, q, q, q, qd) / 2;
    const double Mq = form4(I.AA, q, qd, q, qd);
    const double dL2 = 0.5 * v * qd.squaredNorm() + dv * qd.dot(I.G * q) + (v * dv / l - 0.5 * v * v * v / (l * l)) * q.dot(I.H * q) -
                       dv * q.dot(I.D2 * qd) + 1.5 * v / std::pow(l, 4) * q.dot(I.K * q);
    const double dL4 = (2 * v * dv / std::pow(l, 3) - 3 * std::pow(v, 3) / std::pow(l, 4)) * Wv + 2.5 * v / std::pow(l, 6) * Wd +
                       (dv / (l * l) - 2 * v * v / std::pow(l, 3)) * Gs - 0.5 * v / (l * l) * Mq;
    rate[k] = -(dL2 + dL4) * section().E * section().I / b.L0();
  }
  double work = 0.0;
  const double dtau = b.tau(rs.output_dt);
  for (std::size_t k = 0; k + 2 < h.t.size(); k += 2) work += dtau / 3 * (rate[k] + 4 * rate[k + 1] + rate[k + 2]);
  const double dH = h.energy.back() - h.energy.front();
  INFO("H0 = " << h.energy.front() << " J, H1 = " << h.energy.back() << " J, work = " << work);
  CHECK(std::abs(dH) > 0.05 * h.energy.front());
  CHECK(dH == Approx(work).epsilon(1e-6));
}

TEST_CASE("nonlinear model: small amplitude gives the linear frequency; 10 s run well under a second", "[modal][galerkin][nonlinear][speed]") {
  const double L = 1.5;
  GalerkinOptions o;
  o.modes = 8;
  o.model = GalerkinModel::Nonlinear;
  GalerkinSlidingBeam b(section(), AxialMotion::constant(L), o);
  const auto p = section();
  const double omega = std::pow(1.875104068711961, 2) * std::sqrt(p.E * p.I / (p.rho * p.A * std::pow(L, 4)));
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(8), qd0 = q0;
  q0(0) = 1e-4;  // cubic terms ~ q^2 ~ 1e-8 relative
  GalerkinRunSettings rs;
  rs.solver = GalerkinSolver::Newmark;
  rs.t_end = 10.0;
  rs.dt = 5e-3;
  const auto t0 = std::chrono::steady_clock::now();
  const auto h = run_galerkin(b, rs, q0, qd0);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(h.completed);
  const double wh = 2.0 / b.tau(rs.dt) * std::atan(omega / b.time_scale() * b.tau(rs.dt) / 2.0) * b.time_scale();  // trapezoidal
  double err = 0.0;
  for (std::size_t k = 0; k < h.t.size(); ++k) err = std::max(err, std::abs(h.q[k](0) - 1e-4 * std::cos(wh * h.t[k])));
  INFO("10 s nonlinear Newmark run, N = 8, 2000 steps: " << ms << " ms");
  CHECK(err <= 1e-4 * 1e-6);
#if defined(__OPTIMIZE__) && !defined(__SANITIZE_ADDRESS__)
  CHECK(ms < 1000.0);  // measured ~130 ms at -O2; timing only in optimized builds
#endif
}
