// The perturbed law (4.1.34)/(6.1.4) with omega_hat = k omega_1 of the instantaneous mean
// length (the text's reading in 4.1.4.3, 4.2.3.1 and 6.1.3; `[motion] omega = "instantaneous"`).
// References: the phase phi(t) = int_0^t k omega_1(L0 + V0 s) ds by an independent composite
// Gauss-Legendre quadrature of omega_1 evaluated through first_cantilever_frequency (beta_1
// from (4.1.31), not the closed form's constant K); V, dV/dt, d2V/dt2 against 4th-order central
// differences of the next-lower quantity; V0 = 0 against the fixed-frequency law.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <toml++/toml.h>

#include "slidebeam/fem/axial_motion.hpp"
#include "slidebeam/io/motion_spec.hpp"

using slidebeam::AxialMotion;
using slidebeam::InputError;
using slidebeam::io::first_cantilever_frequency;
using slidebeam::io::MotionBeam;
using slidebeam::io::parse_motion;

// (unique names: the test build may batch this file with others into one unity TU)
namespace {
// Aluminium strip of sections 4.1.4 and 6.1.
const MotionBeam kInstBeam{68.96e9 * 1.059e-11, 3144.3858 * 4.3434e-5};

// int_0^t k omega_1(L0 + V0 s) ds: 5-point Gauss-Legendre on `panels` equal panels.
double inst_phase_quadrature(double L0, double V0, double k, double t, int panels) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  const double h = t / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (int i = 0; i < 5; ++i) {
      const double s = (p + 0.5) * h + 0.5 * h * x[i];
      sum += w[i] * k * first_cantilever_frequency(L0 + V0 * s, kInstBeam);
    }
  return 0.5 * h * sum;
}

double inst_d1(const std::function<double(double)>& f, double t, double h) {
  return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h);
}

AxialMotion inst_parse(const std::string& text) {
  const toml::table t = toml::parse(text);
  return parse_motion(t, "motion", kInstBeam).motion;
}

std::string inst_error_of(const std::string& text) {
  try {
    inst_parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("perturbed law with instantaneous omega_hat: phase, derivatives, parsing", "[sliding][axial]") {
  const double k = 11.0;
  SECTION("phase = the quadrature of k omega_1(L0 + V0 t), extrusion and retraction") {
    // reverse spaghetti of 6.1.3 (L0 = 0.4255, V0 = 0.041, eps = 0.0165) and spaghetti (0.525, -0.1145, 0.0133)
    const double cases[2][4] = {{0.4255, 0.041, 0.0165, 5.0}, {0.525, -0.1145, 0.0133, 2.0}};
    for (const auto& c : cases) {
      const double L0 = c[0], V0 = c[1], eps = c[2], t_end = c[3];
      const double K = k * first_cantilever_frequency(L0, kInstBeam) * L0 * L0;
      const auto m = AxialMotion::perturbed_instantaneous(L0, eps, K, V0);
      for (double t : {0.37 * t_end, t_end}) {
        const double phi = inst_phase_quadrature(L0, V0, k, t, 400);
        // GL5 on 400 panels of a smooth 1/L^2: relative error far below 1e-12; phi ~ 1e3 rad
        CHECK(m.perturbation_phase(t) == Approx(phi).epsilon(1e-12));
        CHECK(m.L(t) == Approx(L0 * (1.0 + eps * std::sin(phi)) + V0 * t).epsilon(1e-12));
        // the instantaneous frequency is k omega_1 of the mean length
        const double wq = k * first_cantilever_frequency(L0 + V0 * t, kInstBeam);
        const double dt = 1e-6;
        CHECK((m.perturbation_phase(t + dt) - m.perturbation_phase(t - dt)) / (2 * dt) == Approx(wq).epsilon(1e-8));
      }
      // derivatives (h = 1e-6: omega_hat reaches 1.5e3 rad/s, the O(h^4 omega^5) term is ~1e-12 relative;
      // round-off eps |f| / h is ~1e-10 relative)
      const double h = 1e-6;
      auto L = [&](double s) { return m.at(s).L; };
      auto V = [&](double s) { return m.at(s).V; };
      auto A = [&](double s) { return m.at(s).dV; };
      for (double t : {0.11, 0.6 * t_end}) {
        const auto s = m.at(t);
        const double a = L0 * eps;  // amplitude scale of L's ripple
        const double w = k * first_cantilever_frequency(L0 + V0 * t, kInstBeam);
        CHECK(s.V == Approx(inst_d1(L, t, h)).margin(1e-8 * a * w));
        CHECK(s.dV == Approx(inst_d1(V, t, h)).margin(1e-8 * a * w * w));
        CHECK(s.d2V == Approx(inst_d1(A, t, h)).margin(1e-7 * a * w * w * w));
      }
    }
  }
  SECTION("V0 = 0 is the fixed-frequency law") {
    const double L0 = 0.4255, K = k * first_cantilever_frequency(L0, kInstBeam) * L0 * L0;
    const auto a = AxialMotion::perturbed_instantaneous(L0, 0.0133, K, 0.0);
    const auto b = AxialMotion::perturbed(L0, 0.0133, K / (L0 * L0), 0.0);
    for (double t : {0.0, 0.013, 0.7, 3.1}) {
      CHECK(a.at(t).L == Approx(b.at(t).L).epsilon(1e-14));
      CHECK(a.at(t).dV == Approx(b.at(t).dV).epsilon(1e-11).margin(1e-12));
    }
  }
  SECTION("the mean length reaching zero is reported by check_bounds") {
    const double L0 = 0.525, K = k * first_cantilever_frequency(L0, kInstBeam) * L0 * L0;
    const auto m = AxialMotion::perturbed_instantaneous(L0, 0.0133, K, -0.1145);  // Lbar = 0 at 4.585 s
    CHECK_FALSE(std::isfinite(m.L(5.0)));
    CHECK_THROWS_AS(m.check_bounds(0.0, 5.0, 1e-3 * L0, 10.0), InputError);
    CHECK_NOTHROW(m.check_bounds(0.0, 3.0, 1e-3 * L0, 10.0));
  }
  SECTION("[motion] omega = \"instantaneous\" builds it from omega_hat_over_omega1; bad values by name") {
    const std::string base = "kind = \"perturbed\"\nL0 = 0.4255\neps = 0.0165\nV0 = 0.041\nomega_hat_over_omega1 = 11.0\n";
    const auto inst = inst_parse(base + "omega = \"instantaneous\"\n");
    CHECK(inst.kind() == AxialMotion::Kind::PerturbedInstantaneous);
    CHECK(inst.perturbation_phase(5.0) == Approx(inst_phase_quadrature(0.4255, 0.041, 11.0, 5.0, 400)).epsilon(1e-12));
    const auto fixed = inst_parse(base + "omega = \"fixed\"\n");
    CHECK(fixed.kind() == AxialMotion::Kind::Perturbed);
    CHECK(fixed.perturbation_phase(2.0) == Approx(2.0 * 11.0 * first_cantilever_frequency(0.4255, kInstBeam)).epsilon(1e-14));
    CHECK(inst_parse(base).kind() == AxialMotion::Kind::Perturbed);  // default: fixed, as before
    std::string e = inst_error_of(base + "omega = \"instantanous\"\n");
    CHECK(e.find("motion.omega") != std::string::npos);
    CHECK(e.find("instantaneous") != std::string::npos);  // the did-you-mean / the choices
    e = inst_error_of(base + "omega = 40.0\n");
    CHECK(e.find("motion.omega") != std::string::npos);
    CHECK(e.find("\"fixed\" or \"instantaneous\"") != std::string::npos);
    e = inst_error_of("kind = \"perturbed\"\nL0 = 0.4255\neps = 0.0165\nomega_hat = 500.0\nomega = \"instantaneous\"\n");
    CHECK(e.find("motion.omega_hat") != std::string::npos);
    CHECK(e.find("omega_hat_over_omega1") != std::string::npos);
    e = inst_error_of("kind = \"quadratic\"\nL0 = 0.4255\nomega = \"instantaneous\"\n");
    CHECK(e.find("motion.omega") != std::string::npos);
    CHECK(e.find("does not apply") != std::string::npos);
  }
}
