// A rigid body at the free end of a sliding beam ([tip] mass, rotary_inertia): an antenna, a
// gripper. Expected values are independent of the code: linear beam theory for the static
// deflection, the frequency equation of a cantilever carrying a tip mass (e.g. Blevins,
// "Formulas for natural frequency and mode shape", table 8-8) for the period, and the energy
// balance E - E0 = integral of (drive + load - damping) power for a deploying beam.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/sliding/preload.hpp"
#include "slidebeam/solvers/time_integration.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::test;

namespace {

// The aluminium strip of chapters 4 and 6 at a frozen free length.

BeamSection2D strip() { return spaghetti_section(); }

SlidingBeamSystem<SlidingCorotationalBeam2D> frozen_beam(double tip_mass, double g2, int n = 16) {
  SlidingBeamOptions o;
  o.elements = n;
  o.tip_mass = tip_mass;
  return SlidingBeamSystem<SlidingCorotationalBeam2D>(SlidingCorotationalBeam2D(strip(), StrainMeasure::GreenLagrange, Eigen::Vector2d(0.0, g2)),
                                                       AxialMotion::constant(kStripL0), o);
}

/// Root of f on [a, b] by bisection (f(a), f(b) of opposite signs).
template <class F>
double bisect(F f, double a, double b) {
  double fa = f(a);
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

TEST_CASE("tip body: the static deflection under gravity and a tip load is linear beam theory's", "[sliding][tip]") {
  // Superposition at 1e-5 L: w = P L^3/(3EI) + rhoA g L^4/(8EI) + m g L^3/(3EI). The
  // co-rotational element reduces to the Hermite beam at small rotations, whose nodal values
  // are exact for a tip force and a uniform load (consistent loads), so what is left is the
  // geometric nonlinearity, O((w/L)^2) = 1e-10.
  const double m = 0.05, g = -1e-3, P = 1e-5, EI = kE * kI, rhoA = kRho * kA;
  auto sys = frozen_beam(m, g);
  SlidingTipLoad load;
  load.f2 = P;
  const Eigen::VectorXd u = static_preload_state(sys, 0.0, load, 1, NewtonSettings{});
  const double w = sys.full(u)[sys.dofs().index(sys.elements(), 1)];
  const double expected = (P + m * g) * kStripL0 * kStripL0 * kStripL0 / (3.0 * EI) + rhoA * g * std::pow(kStripL0, 4) / (8.0 * EI);
  CHECK(w == Approx(expected).epsilon(1e-8));
  // Without the body the same beam deflects by its own weight and P only.
  auto bare = frozen_beam(0.0, g);
  const Eigen::VectorXd u0 = static_preload_state(bare, 0.0, load, 1, NewtonSettings{});
  CHECK(bare.full(u0)[bare.dofs().index(bare.elements(), 1)] == Approx(expected - m * g * std::pow(kStripL0, 3) / (3.0 * EI)).epsilon(1e-8));
}

TEST_CASE("tip body: the period of the first mode is the tip-mass cantilever's", "[sliding][tip][dynamics]") {
  // 1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0, mu = m / (rhoA L), omega =
  // b^2 sqrt(EI / (rhoA L^4)). Started from that mode's exact shape phi(x) = cosh bx - cos bx
  // - sigma (sinh bx - sin bx), sigma = (cosh b + cos b) / (sinh b + sin b) (no moment at the
  // tip), at 1e-6 L, so the FE response is mode 1 up to the FE's mode error. Measured period
  // error: 8.1e-7 (16 elements, 2000 steps per period: the trapezoidal rule's (omega h)^2/12 =
  // 8.2e-7 dominates), so 2e-5.
  const double m = 0.05, EI = kE * kI, rhoA = kRho * kA, mu = m / (rhoA * kStripL0);
  const double b = bisect([&](double x) { return 1.0 + std::cos(x) * std::cosh(x) + mu * x * (std::cos(x) * std::sinh(x) - std::sin(x) * std::cosh(x)); },
                          0.5, 1.875104068711961);  // below the bare cantilever's root
  const double omega = b * b * std::sqrt(EI / (rhoA * std::pow(kStripL0, 4))), T = 2.0 * M_PI / omega;
  auto sys = frozen_beam(m, 0.0);
  const int n = sys.elements();
  const double sigma = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b)), amp = 1e-6 * kStripL0;
  Eigen::VectorXd full = Eigen::VectorXd::Zero(3 * (n + 1));
  const double tip_phi = std::cosh(b) - std::cos(b) - sigma * (std::sinh(b) - std::sin(b));
  for (int k = 1; k <= n; ++k) {
    const double x = b * k / n;
    const double phi = std::cosh(x) - std::cos(x) - sigma * (std::sinh(x) - std::sin(x));
    const double dphi = b / kStripL0 * (std::sinh(x) + std::sin(x) - sigma * (std::cosh(x) - std::cos(x)));
    full[3 * k + 1] = amp * phi / tip_phi;
    full[3 * k + 2] = amp * dphi / tip_phi;
  }
  Eigen::VectorXd u0(sys.size());
  for (int eq = 0; eq < sys.size(); ++eq) u0[eq] = full[sys.dofs().global_of_equation(eq)];
  TimeIntegrationSettings s;
  s.dt = T / 2000.0;
  s.t_end = 5.2 * T;
  s.store_states = false;
  const int tip = sys.dofs().equation(sys.dofs().index(n, 1));
  std::vector<double> up_crossings;
  double t_prev = 0.0, w_prev = u0[tip];
  const DynamicResult r = TimeIntegrator(sys, s).run(u0, Eigen::VectorXd::Zero(sys.size()), [&](const DynamicState& st) {
    const double w = st.u[tip];
    if (w_prev < 0.0 && w >= 0.0) up_crossings.push_back(t_prev + (st.t - t_prev) * (-w_prev) / (w - w_prev));
    t_prev = st.t;
    w_prev = w;
  });
  REQUIRE(r.completed);
  REQUIRE(up_crossings.size() == 5);
  const double period = (up_crossings.back() - up_crossings.front()) / 4.0;
  INFO("FE period " << period << " s against " << T << " s");
  CHECK(period == Approx(T).epsilon(2e-5));
  // the body slows the beam: the bare cantilever's period is shorter
  CHECK(T > 2.0 * M_PI / (1.875104068711961 * 1.875104068711961 * std::sqrt(EI / (rhoA * std::pow(kStripL0, 4)))));
}

TEST_CASE("tip body: a deploying beam with a tip body keeps its energy balance, the drive paying the body's share", "[sliding][tip][dynamics]") {
  // Reverse spaghetti (0.041 m/s) with a 20 g body and gravity across the channel, 1 s: the
  // balance defect |E - E0 - integral of (drive + load - damping) power| must converge to
  // zero at second order in dt; a body missing from the drive force (m (dV + u1'') - m g1) or
  // from the energies would leave a defect that does not.
  const std::string text = R"(
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "repositional"
L0 = 0.4255
c0 = 0.3
t0 = 1.0
[sliding]
elements = 8
gravity = [0.0, -9.81]
[tip]
mass = 0.02
rotary_inertia = 1e-6
[initial]
tip_deflection = 0.02
[damping]
kind = "none"
[analysis]
t_end = 1.0
dt = DT
balance_check = "off"
)";
  auto defect = [&](const char* dt) {
    std::string t = text;
    t.replace(t.find("DT"), 2, dt);
    const io::RunOutcome r = io::run_case(io::parse_case(t, "tip-body.toml"));
    REQUIRE(r.completed);
    const auto& tab = r.table;
    const int cT = tab.column("kinetic_energy"), cU = tab.column("strain_energy"), cG = tab.column("gravity_energy");
    const int cD = tab.column("drive_power"), cP = tab.column("load_power"), cW = tab.column("damping_power"), ct = tab.column("t");
    double W = 0.0, worst = 0.0, scale = 0.0;
    const double E0 = tab.rows[0][cT] + tab.rows[0][cU] + tab.rows[0][cG];
    for (std::size_t i = 1; i < tab.rows.size(); ++i) {
      const auto &a = tab.rows[i - 1], &b = tab.rows[i];
      W += 0.5 * (b[ct] - a[ct]) * (a[cD] + a[cP] - a[cW] + b[cD] + b[cP] - b[cW]);
      const double E = b[cT] + b[cU] + b[cG];
      worst = std::max(worst, std::abs(E - E0 - W));
      scale = std::max(scale, std::abs(b[cT]) + std::abs(b[cU]));
    }
    return worst / scale;
  };
  const double d1 = defect("1e-3"), d2 = defect("5e-4");
  INFO("balance defect / energy: " << d1 << " at dt = 1e-3, " << d2 << " at 5e-4");
  CHECK(d1 < 1e-3);
  CHECK(d1 / d2 == Approx(4.0).epsilon(0.25));
}

TEST_CASE("tip body: accepted with the energy-conserving step, which contains it ((D36))", "[sliding][tip]") {
  // its step balance and energy: tests/sliding/sliding_energy_decaying.test.cpp
  const std::string text = "[beam]\nE = 68.96e9\nA = 4.3434e-5\nI = 1.059e-11\nrho = 3144.3858\n[motion]\nkind = \"constant\"\nL0 = 0.5\n"
                           "[sliding]\nelements = 4\n[tip]\nmass = 0.01\n[analysis]\nt_end = 0.01\ndt = 0.001\nintegrator = \"energy-conserving\"\n";
  CHECK_NOTHROW(io::parse_case(text));
}
