// Linear Galerkin model (4.1.25)-(4.1.29) of the sliding cantilever.
// References: (1) V = 0: exact solution q_i = q0 cos(omega_i t), omega_i = beta_i^2 sqrt(EI/(rho A L^4))
// (tests/REFERENCES.md eigenvalues); (2) energy balance dH/dtau = -dL/dtau|explicit of the quadratic
// fixed-domain Lagrangian (4.1.16)+(4.1.22) (an identity the printed (4.1.27)-(4.1.29) must satisfy
// if it is the Lagrangian's equation); (3) the skew-symmetry of the gyroscopic part of a_ij.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "modal/galerkin_fixture.hpp"

using namespace slidebeam;
using galerkin_test::section;

TEST_CASE("linear Galerkin model with V = 0 vibrates at beta_i^2 sqrt(EI/(rho A L^4))", "[modal][galerkin][linear]") {
  const double L = 0.4255;
  GalerkinOptions o;
  o.modes = 4;
  GalerkinSlidingBeam beam(section(), AxialMotion::constant(L), o);
  const auto p = section();
  const double beta[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};  // tests/REFERENCES.md
  for (int mode = 0; mode < 3; mode += 2) {
    const double omega = beta[mode] * beta[mode] * std::sqrt(p.E * p.I / (p.rho * p.A * std::pow(L, 4)));
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(4), qd0 = q0;
    q0(mode) = 0.01;
    const double T = 2 * M_PI / omega;
    GalerkinRunSettings rs;
    rs.t_end = 4 * T;
    rs.output_dt = T / 8;
    rs.rtol = 1e-11;
    rs.atol = 1e-14;
    const auto h = run_galerkin(beam, rs, q0, qd0);
    REQUIRE(h.completed);
    double err = 0.0;
    for (std::size_t k = 0; k < h.t.size(); ++k) err = std::max(err, std::abs(h.q[k](mode) - 0.01 * std::cos(omega * h.t[k])));
    CHECK(err <= 1e-10);  // RK tolerance 1e-11 over 4 periods
    // Newmark average acceleration is the trapezoidal rule: for q'' + w^2 q = 0 its exact discrete
    // solution is q_n = q0 cos(w_h n dt) with tan(w_h dt / 2) = w dt / 2.
    GalerkinRunSettings rn = rs;
    rn.solver = GalerkinSolver::Newmark;
    rn.dt = T / 64;
    rn.output_dt = 0.0;
    const auto hn = run_galerkin(beam, rn, q0, qd0);
    REQUIRE(hn.completed);
    const double wh = 2.0 / rn.dt * std::atan(omega * rn.dt / 2.0);
    double errn = 0.0;
    for (std::size_t k = 0; k < hn.t.size(); ++k) errn = std::max(errn, std::abs(hn.q[k](mode) - 0.01 * std::cos(wh * hn.t[k])));
    CHECK(errn <= 1e-11);
  }
}

TEST_CASE("a_ij (4.1.28) = (v/l) I + skew part; b_ij (4.1.29) reduces to beta^4/l^4 at V = 0", "[modal][galerkin][linear]") {
  GalerkinOptions o;
  o.modes = 8;
  GalerkinSlidingBeam beam(section(), AxialMotion::repositional(0.35, 0.7, 1.2), o);
  const double tau = beam.tau(0.3);
  const auto s = beam.scalars(tau);
  const Eigen::MatrixXd A = beam.a_matrix(tau);
  CHECK((A + A.transpose() - (2 * s.v / s.l) * Eigen::MatrixXd::Identity(8, 8)).cwiseAbs().maxCoeff() <= 1e-12 * A.norm());
  GalerkinSlidingBeam fixed(section(), AxialMotion::constant(0.7), o);
  const Eigen::MatrixXd B = fixed.b_matrix(0.0);
  for (int i = 0; i < 8; ++i) CHECK(B(i, i) == Approx(std::pow(beam_eigenvalue(BeamSupport::Cantilever, i + 1), 4)).epsilon(1e-12));
}

TEST_CASE("spaghetti problem (4.1.4.1): linear model satisfies the Lagrangian energy balance", "[modal][galerkin][linear]") {
  // Constant-acceleration retraction L0 = 0.521 m, V0 = -0.03 m/s, a0 = -0.054 m/s^2, 2 s.
  // Energy function of the quadratic Lagrangian (derivation in docs/derivations/galerkin.md):
  //   L2 = 1/2 l q'q' + v q'Gq + v^2/(2l) qHq - v qD2q' - qKq/(2 l^3)
  //   dH/dtau = -dL2/dtau|explicit = -[v/2 q'q' + dv q'Gq + (v dv/l - v^3/(2 l^2)) qHq - dv qD2q' + 3v/(2 l^4) qKq]
  GalerkinOptions o;
  o.modes = 4;
  GalerkinSlidingBeam beam(section(), AxialMotion::quadratic(0.521, -0.03, -0.054), o);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(4), qd0 = q0;
  q0(0) = 0.02;
  q0(1) = 0.002;
  GalerkinRunSettings rs;
  rs.t_end = 2.0;
  rs.output_dt = 2.0 / 2000;
  rs.rtol = 1e-11;
  rs.atol = 1e-14;
  const auto h = run_galerkin(beam, rs, q0, qd0);
  REQUIRE(h.completed);
  const auto& I = beam.integrals();
  const double EI_L0 = section().E * section().I / beam.L0();
  std::vector<double> rate(h.t.size());
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    const auto s = beam.scalars(beam.tau(h.t[k]));
    const Eigen::VectorXd &q = h.q[k], &qd = h.qdot[k];
    rate[k] = -(0.5 * s.v * qd.squaredNorm() + s.dv * qd.dot(I.G * q) + (s.v * s.dv / s.l - 0.5 * std::pow(s.v, 3) / (s.l * s.l)) * q.dot(I.H * q) -
                s.dv * q.dot(I.D2 * qd) + 1.5 * s.v / std::pow(s.l, 4) * q.dot(I.K * q)) * EI_L0;
  }
  double work = 0.0;  // Simpson on the uniform output grid (2000 intervals)
  const double dtau = beam.tau(rs.output_dt);
  for (std::size_t k = 0; k + 2 < h.t.size(); k += 2) work += dtau / 3 * (rate[k] + 4 * rate[k + 1] + rate[k + 2]);
  const double dH = h.energy.back() - h.energy.front();
  INFO("H0 = " << h.energy.front() << " J, H1 = " << h.energy.back() << " J, work = " << work);
  CHECK(std::abs(dH) > 0.1 * h.energy.front());  // retraction pumps energy in: the check is not trivial
  CHECK(dH == Approx(work).epsilon(1e-6));
}

TEST_CASE("linear model: a 10 s run with N = 8 takes milliseconds", "[modal][galerkin][linear][speed]") {
  // Reverse spaghetti (4.1.4.1): L0 = 0.4255 m extruding at V0 = 0.041 m/s.
  GalerkinOptions o;
  o.modes = 8;
  GalerkinSlidingBeam beam(section(), AxialMotion::quadratic(0.4255, 0.041), o);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(8), qd0 = q0;
  q0(0) = 0.01;
  GalerkinRunSettings rs;
  rs.solver = GalerkinSolver::Newmark;
  rs.t_end = 10.0;
  rs.dt = 5e-3;  // 17 steps per period of mode 1 at the final length 0.8355 m
  rs.output_dt = 1e-2;
  const auto t0 = std::chrono::steady_clock::now();
  const auto h = run_galerkin(beam, rs, q0, qd0);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(h.completed);
  INFO("10 s linear Newmark run, N = 8, 2000 steps: " << ms << " ms");
#if defined(__OPTIMIZE__) && !defined(__SANITIZE_ADDRESS__)
  CHECK(ms < 200.0);  // measured ~20 ms at -O2 on a shared 2-core machine; timing only in optimized builds
#endif
}
