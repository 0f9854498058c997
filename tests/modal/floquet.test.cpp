// Floquet analysis of the linear Galerkin sliding cantilever under L = L0 (1 - a cos omega t) (6.5.1).
// References: (a) a = 0: exact multipliers exp(+-i beta_k^2 T_tau) of the constant-length cantilever
// (beta_k from tests/REFERENCES.md); (b) Liouville/Abel det Y(tau) = exp(int tr S) in closed form (floquet.hpp);
// (c) first-order averaging (Mathieu) theory of the single-mode equation at omega = 2 omega1_bar;
// (d) the dissertation's verdicts of section 6.5 (Zajaczkowski & Lipinski 1979, linear analysis).
#include <catch2/catch.hpp>

#include <cmath>

#include "modal/galerkin_fixture.hpp"
#include "slidebeam/modal/floquet.hpp"

using namespace slidebeam;
using galerkin_test::section;

namespace {
constexpr double L0 = 0.525;  // section 6.5: initial length 0.525 m
constexpr double kPi = 3.14159265358979323846;
FloquetSettings tight(int modes = 4) {
  FloquetSettings s;
  s.modes = modes;
  s.rtol = 1e-12;
  s.atol = 1e-14;
  return s;
}
}  // namespace

TEST_CASE("Floquet a = 0: multipliers exp(+-i beta_k^2 T) on the unit circle", "[modal][floquet]") {
  const double beta[4] = {1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547};  // tests/REFERENCES.md
  const auto p = section();
  for (double ratio : {0.67, 1.3}) {
    const double omega = omega_from_ratio(p, L0, ratio);
    const auto r = floquet_periodic(p, L0, 0.0, omega, tight());
    // T_tau = c T with c = sqrt(EI/(rho A))/L0^2 and omega1 = beta_1^2 c: T_tau = 2 pi / (2 beta_1^2 ratio^2).
    const double Ttau = 2 * kPi / (2 * beta[0] * beta[0] * ratio * ratio);
    CHECK(r.period_tau == Approx(Ttau).epsilon(1e-14));
    REQUIRE(r.multipliers.size() == 8);
    for (int k = 0; k < 4; ++k)
      for (double sign : {1.0, -1.0}) {
        const std::complex<double> exact = std::polar(1.0, sign * beta[k] * beta[k] * Ttau);
        double best = 1e300;
        for (int j = 0; j < 8; ++j) best = std::min(best, std::abs(r.multipliers(j) - exact));
        CHECK(best <= 1e-9);  // RK rtol 1e-12 over <= 60 cycles of mode 4
      }
    for (int j = 0; j < 8; ++j) CHECK(std::abs(std::abs(r.multipliers(j)) - 1.0) <= 1e-9);
    CHECK(r.stable);
  }
}

TEST_CASE("Floquet: Liouville det Y = (l(0)/l(tau))^N exp(-sum int c_i) (floquet.hpp)", "[modal][floquet]") {
  const auto p = section();
  const double a = 0.2, omega = omega_from_ratio(p, L0, 1.0);
  SECTION("undamped full period: det = 1 although the monodromy is not orthogonal") {
    const auto r = floquet_periodic(p, L0, a, omega, tight());
    CHECK(r.liouville_determinant == 1.0);
    CHECK(std::abs(r.determinant - 1.0) <= 1e-8);
    CHECK(r.spectral_radius > 1.3);  // unstable: |mu| far from 1 while det = 1 (multipliers mu, 1/mu)
  }
  SECTION("undamped half period: det = ((1 - a)/(1 + a))^N, the varying mass l(tau)") {
    GalerkinOptions o;
    o.modes = 4;
    o.t_ref = kPi / (2 * omega);
    GalerkinSlidingBeam beam(p, AxialMotion::periodic(L0, a, omega), o);
    Eigen::MatrixXd Y;
    fundamental_matrix(beam, 0.0, beam.tau(kPi / omega), 1e-12, 1e-14, Y);
    CHECK(Y.determinant() == Approx(std::pow((1 - a) / (1 + a), 4)).epsilon(1e-8));
  }
  SECTION("constant modal damping: det = exp(-T (1 - a^2)^-3/2 sum 2 zeta beta_i^2)") {
    FloquetSettings s = tight();
    s.damping.kind = ModalDamping::Kind::Constant;
    s.damping.zeta = {0.01, 0.02};
    const auto r = floquet_periodic(p, L0, a, omega, s);
    const double beta[4] = {1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547};
    double csum = 2 * 0.01 * beta[0] * beta[0];
    for (int i = 1; i < 4; ++i) csum += 2 * 0.02 * beta[i] * beta[i];
    const double expected = std::exp(-r.period_tau * csum / std::pow(1 - a * a, 1.5));
    CHECK(r.liouville_determinant == Approx(expected).epsilon(1e-12));
    CHECK(r.determinant == Approx(expected).epsilon(1e-7));
    CHECK(expected < 1e-3);  // the identity is tested far from det = 1
  }
}

TEST_CASE("Floquet: principal parametric resonance of mode 1 at omega = 2 omega1_bar (small a)", "[modal][floquet]") {
  const auto p = section();
  // First-order averaging of the mode-1 equation q'' + (v/l) q' + b11 q = 0 (G11 = 1/2): removing the
  // q' term (q = x / sqrt(l), periodic) and expanding in a gives a Mathieu equation
  //   x'' + beta1^4 [1 + h cos(Omega tau)] x = 0,  h = a (4 + 4 (B2 - B3)_11 - 2)   at Omega = 2 beta1^2,
  // whose growth per period at the tongue centre is |mu| = exp(pi |h| / 4) (+ O(a^2)).
  const ModeIntegrals I(BeamSupport::Cantilever, 1, false);
  const double d = I.B2(0, 0) - I.B3(0, 0);
  const double a = 0.002;
  const double h = a * (2.0 + 4.0 * d);
  const auto r = floquet_periodic(p, L0, a, omega_from_ratio(p, L0, 1.0), tight());
  CHECK(!r.stable);
  CHECK(std::log(r.spectral_radius) == Approx(kPi * std::abs(h) / 4).epsilon(1e-4));  // O(a^2) ~ 2e-5 measured
  // Far outside the tongue (|Omega/beta1^2 - 2| >> |h|/2 and away from the tongues at 2 beta_k^2 / n
  // and the combinations): stable.
  for (double ratio : {0.85, 1.2}) CHECK(floquet_periodic(p, L0, 0.02, omega_from_ratio(p, L0, ratio), tight()).stable);
  CHECK(!floquet_periodic(p, L0, 0.02, omega_from_ratio(p, L0, 1.0), tight()).stable);
}

TEST_CASE("Floquet: the dissertation's three points with a = 0.2 (section 6.5)", "[modal][floquet]") {
  // Section 6.5 reports (from the linear analysis of Zajaczkowski & Lipinski 1979, reproduced by the
  // dissertation's linear runs, Figs. 6.5.1, 6.5.2, 6.5.4): sqrt(omega/(2 omega1_bar)) = 0.67 stable,
  // 1.0 and 1.7 unstable. The verdicts are the dissertation's; the multipliers are ours (N = 4 and 6
  // agree, see docs/stability.md).
  const auto p = section();
  for (int modes : {4, 6}) {
    FloquetSettings s;
    s.modes = modes;
    s.convergence_check = true;
    const auto r067 = floquet_periodic(p, L0, 0.2, omega_from_ratio(p, L0, 0.67), s);
    const auto r100 = floquet_periodic(p, L0, 0.2, omega_from_ratio(p, L0, 1.0), s);
    const auto r170 = floquet_periodic(p, L0, 0.2, omega_from_ratio(p, L0, 1.7), s);
    CHECK(r067.stable);
    CHECK(!r100.stable);
    CHECK(!r170.stable);
    for (const auto* r : {&r067, &r100, &r170}) CHECK(r->convergence_change <= 1e-8);
  }
}

TEST_CASE("Floquet: chart layout and input errors", "[modal][floquet]") {
  const auto p = section();
  const Eigen::MatrixXd rho = stability_chart(p, L0, {0.67, 1.0}, {0.0, 0.2});
  REQUIRE(rho.rows() == 2);
  REQUIRE(rho.cols() == 2);
  CHECK(std::abs(rho(0, 0) - 1.0) <= 1e-8);
  CHECK(rho(1, 1) > 1.1);
  CHECK_THROWS_AS(floquet_periodic(p, L0, 1.0, 100.0), InputError);
  CHECK_THROWS_AS(floquet_periodic(p, L0, 0.1, 0.0), InputError);
  CHECK_THROWS_AS(stability_chart(p, L0, {}, {0.1}), InputError);
  CHECK_THROWS_AS(omega_from_ratio(p, L0, -1.0), InputError);
}

TEST_CASE("Floquet: the monodromy matrix propagates the residual-form time history period by period", "[modal][floquet]") {
  // Independent path: run_galerkin integrates the GalerkinSlidingBeam residual (SecondOrderODE, state
  // vector) from one initial state; M^k y0 must reproduce its state at t = k T.
  const auto p = section();
  const double a = 0.2, omega = omega_from_ratio(p, L0, 1.0), T = 2 * kPi / omega;
  const auto r = floquet_periodic(p, L0, a, omega, tight());
  GalerkinOptions o;
  o.modes = 4;
  o.t_ref = kPi / (2 * omega);
  GalerkinSlidingBeam beam(p, AxialMotion::periodic(L0, a, omega), o);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(4), qd0 = q0;
  q0 << 0.01, -0.002, 0.0005, 0.0;
  GalerkinRunSettings rs;
  rs.t_end = 5 * T;
  rs.output_dt = T;
  rs.rtol = 1e-12;
  rs.atol = 1e-15;
  const auto h = run_galerkin(beam, rs, q0, qd0);
  REQUIRE(h.completed);
  REQUIRE(h.t.size() == 6);
  Eigen::VectorXd y(8);
  y << q0, qd0;
  for (std::size_t k = 1; k < h.t.size(); ++k) {
    y = r.monodromy * y;
    Eigen::VectorXd yk(8);
    yk << h.q[k], h.qdot[k];
    CHECK((yk - y).norm() <= 1e-8 * y.norm());
  }
  CHECK(y.norm() > 3.0 * 0.01);  // grew by ~rho^5 = 4.2: the test is not trivial
}
