// Dynamics of the co-rotational beam (section 2.2.2) through the residual-form integrators.
// References: Euler-Bernoulli cantilever frequencies beta_i^2 sqrt(EI/(rho A L^4)) with
// 1 + cos(beta) cosh(beta) = 0 (tests/REFERENCES.md), energy conservation of the trapezoidal rule
// for a conservative system, and agreement between independent integrators.
#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/time_integration.hpp"

using namespace slidebeam;

namespace {

const double kBeta[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};  // tests/REFERENCES.md

Model2D cantilever(int n, BeamMassModel mass, double EA = 1e4) {
  Model2D m;
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = EA;
  s.rho = 1.0 / EA;  // rho A = 1
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, n, s, StrainMeasure::GreenLagrange);
  m.clamp(ids.front());
  m.set_mass_model(mass);
  return m;
}

// Dense K and M of the linearised system at rest (dynamic Jacobian pieces).
void linear_matrices(BeamSystem2D& sys, Eigen::MatrixXd& K, Eigen::MatrixXd& M) {
  const int n = sys.size();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  auto J = sys.make_jacobian();
  sys.evaluate(0.0, z, z, z, true, {1.0, 0.0, 0.0}, nullptr, &J);
  K = Eigen::MatrixXd(J);
  sys.evaluate(0.0, z, z, z, true, {0.0, 0.0, 1.0}, nullptr, &J);
  M = Eigen::MatrixXd(J);
}

// First time t > t0 at which f changes sign from + to - (linear interpolation).
double downward_crossing(const std::vector<double>& t, const std::vector<double>& f, std::size_t& start) {
  for (std::size_t i = start + 1; i < f.size(); ++i)
    if (f[i - 1] > 0 && f[i] <= 0) {
      start = i;
      return t[i - 1] + (t[i] - t[i - 1]) * f[i - 1] / (f[i - 1] - f[i]);
    }
  return NAN;
}

}  // namespace

TEST_CASE("beam dynamics: linearised frequencies converge to the Euler-Bernoulli values", "[dynamics][beam]") {
  for (auto mass : {BeamMassModel::Corotational, BeamMassModel::Conventional, BeamMassModel::Lumped}) {
    BeamSystem2D sys(cantilever(32, mass));
    Eigen::MatrixXd K, M;
    linear_matrices(sys, K, M);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
    REQUIRE(es.info() == Eigen::Success);
    for (int i = 0; i < 3; ++i) {
      const double w = std::sqrt(es.eigenvalues()[i]), exact = kBeta[i] * kBeta[i];
      INFO("mass model " << int(mass) << " mode " << i + 1 << " omega " << w << " exact " << exact);
      // Consistent Hermite mass: error ~ (h beta)^4, < 1e-5 at 32 elements for mode 3;
      // lumped mass: second order, measured 3.5e-3 for mode 3 at 32 elements.
      CHECK(std::abs(w / exact - 1) < (mass == BeamMassModel::Lumped ? 5e-3 : 1e-5));
    }
  }
}

TEST_CASE("beam dynamics: small free vibration has the cantilever periods (time integration)", "[dynamics][beam]") {
  // Initial velocity along FE mode i (amplitude 1e-6 L: linear range), average acceleration,
  // 400 steps per period (period elongation (w dt)^2/12 = 2e-5); the measured period over
  // 5 cycles must match 2 pi / (beta_i^2) to 1e-3 (the 0.1 %).
  BeamSystem2D sys(cantilever(24, BeamMassModel::Corotational));
  Eigen::MatrixXd K, M;
  linear_matrices(sys, K, M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  const int tip_v = sys.dofs().equation(sys.dofs().index(24, 1));
  for (int i = 0; i < 2; ++i) {
    const double w = kBeta[i] * kBeta[i], T = 2 * M_PI / w;
    Eigen::VectorXd v0 = es.eigenvectors().col(i);
    v0 *= 1e-6 * w / std::abs(v0[tip_v]);
    TimeIntegrationSettings s;
    s.dt = T / 400;
    s.t_end = 5.2 * T;
    TimeIntegrator ti(sys, s);
    std::vector<double> ts, vs;
    const DynamicResult r = ti.run(Eigen::VectorXd::Zero(sys.size()), v0, [&](const DynamicState& st) {
      ts.push_back(st.t);
      vs.push_back(st.v[tip_v] * (v0[tip_v] > 0 ? 1 : -1));
    });
    REQUIRE(r.completed);
    std::size_t k = 0;
    std::vector<double> crossings;
    for (double tc = downward_crossing(ts, vs, k); !std::isnan(tc); tc = downward_crossing(ts, vs, k)) crossings.push_back(tc);
    REQUIRE(crossings.size() == 5);
    const double period = (crossings.back() - crossings.front()) / 4;
    INFO("mode " << i + 1 << " period " << period << " exact " << T);
    CHECK(std::abs(period / T - 1) < 1e-3);
  }
}

TEST_CASE("beam dynamics: trapezoidal rule keeps the energy of a large-rotation free vibration bounded", "[dynamics][beam]") {
  // Released from a large velocity field (the tip swings through +-2.2 rad). Undamped and
  // conservative: T + U is constant in exact time. The trapezoidal rule conserves the energy
  // of linear systems exactly; for the nonlinear beam its error is second order in dt
  // (measured over 5 periods: 1.6e-2, 1.1e-3, 6.8e-5 at 100, 400, 1600 steps per period).
  // Over 100 periods at 200 steps per period the energy stays within -0.54 %, never above E0.
  // (At 100 steps per period, or with a softer axial stiffness EA = 100 EI/L^2, plain
  // trapezoidal Newmark gains energy and blows up after ~20 periods: the nonlinear
  // instability that motivates generalized-alpha.)
  const int n = 8;
  BeamSystem2D sys(cantilever(n, BeamMassModel::Corotational, 1e3));
  const int nf = sys.size();
  Eigen::VectorXd v0 = Eigen::VectorXd::Zero(nf);
  for (int node = 1; node <= n; ++node) {
    const double x = double(node) / n;
    v0[sys.dofs().equation(sys.dofs().index(node, 1))] = 6.0 * x * x;  // quadratic velocity profile
    v0[sys.dofs().equation(sys.dofs().index(node, 2))] = 12.0 * x;
  }
  TimeIntegrationSettings s;
  const double T1 = 2 * M_PI / (kBeta[0] * kBeta[0]);
  s.dt = T1 / 200;
  s.t_end = 100 * T1;
  TimeIntegrator ti(sys, s);
  double e0 = -1, emin = 1e300, emax = -1e300, max_rot = 0;
  const int tip_theta = sys.dofs().equation(sys.dofs().index(n, 2));
  const DynamicResult r = ti.run(Eigen::VectorXd::Zero(nf), v0, [&](const DynamicState& st) {
    const double E = sys.kinetic_energy(st.u, st.v) + sys.strain_energy(st.u);
    if (e0 < 0) e0 = E;
    emin = std::min(emin, E);
    emax = std::max(emax, E);
    max_rot = std::max(max_rot, std::abs(st.u[tip_theta]));
  });
  REQUIRE(r.completed);
  WARN("energy over 100 periods: min " << emin / e0 << " max " << emax / e0 << " of E0 = " << e0 << ", max tip rotation "
                                       << max_rot << " rad, " << r.total_iterations / double(r.steps) << " Newton iterations/step");
  CHECK(max_rot > 1.0);  // truly large rotation
  CHECK((emax - emin) / e0 < 1e-2);
}

TEST_CASE("beam dynamics: Newmark, generalized-alpha and small steps agree on a large-rotation history", "[dynamics][beam]") {
  // A suddenly applied tip load k = 3 on a cantilever; references: the same equations with a
  // 4x smaller step (self-convergence, second order) and an independent scheme.
  auto run = [](TimeScheme scheme, double dt, double rho) {
    Model2D m = cantilever(8, BeamMassModel::Corotational, 1e3);
    m.add_load(8, U2, 3.0, [](double) { return 1.0; });
    BeamSystem2D sys(m);
    TimeIntegrationSettings s;
    s.scheme = scheme;
    s.rho_inf = rho;
    s.dt = dt;
    s.t_end = 2.0;
    TimeIntegrator ti(sys, s);
    const DynamicResult r = ti.run(Eigen::VectorXd::Zero(sys.size()), Eigen::VectorXd::Zero(sys.size()));
    REQUIRE(r.completed);
    return sys.expand(r.states.back().u).segment<3>(3 * 8).eval();
  };
  const Eigen::Vector3d fine = run(TimeScheme::Newmark, 0.0025, 1.0);
  const Eigen::Vector3d nm = run(TimeScheme::Newmark, 0.01, 1.0);
  const Eigen::Vector3d ga = run(TimeScheme::GeneralizedAlpha, 0.01, 0.9);
  WARN("tip at t = 2: fine " << fine.transpose() << " | Newmark dt=0.01 " << nm.transpose() << " | gen-alpha " << ga.transpose());
  CHECK(std::abs(fine[2]) > 0.3);  // large rotation
  CHECK((nm - fine).norm() < 2e-2 * fine.norm());
  CHECK((ga - fine).norm() < 2e-2 * fine.norm());
}
