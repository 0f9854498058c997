// The energy-conserving (discrete-gradient) integrator (docs/derivations/energy-conserving.md).
//  * kernel: the step identity (q1 - q0) . f_bar = U(q1) - U(q0) on random large-rotation
//    state pairs, consistency f_bar(q, q) = f(q), the exact step tangent d f_bar / d q1;
//  * system: a free, undamped, large-rotation cantilever keeps T + U over 1000+ large steps
//    to the Newton tolerance (the per-step defect IS (u1 - u0) . R(u1), (D3)), where the
//    trapezoidal rule of the same model gains energy;
//  * linear limit: for a linear spring-mass-damper system the scheme is the trapezoidal
//    rule (same states to round-off); a small-amplitude cantilever has the Euler-Bernoulli
//    period within the mesh error, and exactly the midpoint dispersion of the FE frequency;
//  * energy-decaying variant: never creates energy, spectral radius rho_inf at high frequency.
#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/elements/discrete_gradient2d.hpp"
#include "slidebeam/solvers/energy_conserving.hpp"
#include "slidebeam/solvers/time_integration.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

using namespace slidebeam::test;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

BeamSection2D kernel_section() {
  BeamSection2D s;
  s.E = 2.1e5;
  s.A = 3.0;
  s.I = 0.7;
  return s;
}

// As tests/elements/corotational_beam2d.test.cpp: rigid rotation up to ~2 turns, local
// rotations up to 0.6 rad, axial strain up to 5 %.
Vec6 random_state(std::mt19937& rng, const Eigen::Vector2d& x21) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double rigid = 6.0 * U(rng);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(rigid).toRotationMatrix();
  const Eigen::Vector2d t(3.0 * U(rng), 3.0 * U(rng));
  const Eigen::Vector2d d = R * (x21 * (1.0 + 0.05 * U(rng)));
  Vec6 q;
  q << t.x(), t.y(), rigid + 0.6 * U(rng), t.x() + d.x() - x21.x(), t.y() + d.y() - x21.y(), rigid + 0.6 * U(rng);
  return q;
}

// Unit cantilever (L = EI = rho A = 1) of n co-rotational elements with the lumped mass.
Model2D cantilever(int n, StrainMeasure measure, double EA) {
  Model2D m;
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = EA;
  s.rho = 1.0 / EA;
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, n, s, measure);
  m.clamp(ids.front());
  m.set_mass_model(BeamMassModel::Lumped);
  return m;
}

// The large-rotation release of tests/solvers/beam_dynamics.test.cpp: quadratic velocity
// profile, the tip swings through about +-2 rad.
Eigen::VectorXd swing_velocity(const BeamSystem2D& sys, int n) {
  Eigen::VectorXd v0 = Eigen::VectorXd::Zero(sys.size());
  for (int node = 1; node <= n; ++node) {
    const double x = double(node) / n;
    v0[sys.dofs().equation(sys.dofs().index(node, 1))] = 6.0 * x * x;
    v0[sys.dofs().equation(sys.dofs().index(node, 2))] = 12.0 * x;
  }
  return v0;
}

}  // namespace

TEST_CASE("discrete gradient: step identity on random large-rotation states", "[energy-conserving][kernel]") {
  // (q1 - q0) . f_bar = U1 - U0 is an algebraic identity (docs/derivations/energy-conserving.md (D12)); in floating
  // point each side carries O(10) roundings of the magnitudes |U0|, |U1|, |dq| |f_bar|, so
  // 1e-13 of their sum (450 ulp) is a safe bound. Measured (proto.py identity): <= 2e-14.
  std::mt19937 rng(20240917);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::Vector2d X1(0.3, -0.2), X2(1.9, 0.7);
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el(X1, X2, kernel_section(), measure);
    double worst = 0.0;
    for (int trial = 0; trial < 3000; ++trial) {
      const Vec6 q0 = random_state(rng, X2 - X1);
      Vec6 q1;
      if (trial % 3 == 0) {
        // An independent end state, reached continuously: rotations on the chord's sheet.
        q1 = random_state(rng, X2 - X1);
        const Eigen::Vector2d w0 = X2 - X1 + q0.segment<2>(3) - q0.head<2>(), w1 = X2 - X1 + q1.segment<2>(3) - q1.head<2>();
        const double dphi = std::atan2(w0.x() * w1.y() - w0.y() * w1.x(), w0.dot(w1));
        if (std::abs(dphi) > 2.5) continue;  // no time step turns a chord by ~pi
        const double k = std::round((q1[2] - q0[2] - dphi) / (2 * M_PI));
        q1[2] -= 2 * M_PI * k;
        q1[5] -= 2 * M_PI * k;
      } else {
        const double s = trial % 3 == 1 ? 0.3 : 1e-4;
        for (int i = 0; i < 6; ++i) q1[i] = q0[i] + s * U(rng) * (i % 3 == 2 ? 1.0 : el.initial_length());
      }
      Vec6 f;
      corotational_discrete_force(el, q0, q1, 0.0, f, nullptr);
      const double U0 = el.strain_energy(q0), U1 = el.strain_energy(q1);
      const double err = std::abs((q1 - q0).dot(f) - (U1 - U0)) / (std::abs(U0) + std::abs(U1) + (q1 - q0).norm() * f.norm());
      worst = std::max(worst, err);
    }
    INFO("measure " << int(measure) << " worst relative identity error " << worst);
    CHECK(worst < 1e-13);
  }
  // Truss: Green-Lagrange strain quadratic in the chord (D16).
  double worst = 0.0;
  const Eigen::Vector2d x21(1.3, -0.4);
  for (int trial = 0; trial < 3000; ++trial) {
    Eigen::Vector4d q0, q1;
    for (int i = 0; i < 4; ++i) {
      q0[i] = 2.0 * U(rng);
      q1[i] = q0[i] + (trial % 2 ? 0.3 : 2.0) * U(rng);
    }
    Eigen::Vector4d f;
    DiscreteStepEnergy en;
    truss2d_discrete_force(x21, 7.0e3, q0, q1, 0.0, f, nullptr, 1.0, &en);
    const Truss2D t(Eigen::Vector2d::Zero(), x21, 7.0e3, 1.0, 0.0);
    const double U0 = t.strain_energy(q0), U1 = t.strain_energy(q1);
    worst = std::max(worst, std::abs((q1 - q0).dot(f) - (U1 - U0)) / (U0 + U1 + (q1 - q0).norm() * f.norm()));
  }
  INFO("truss worst relative identity error " << worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("discrete gradient: consistent with the element force, exact step tangent", "[energy-conserving][kernel]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::Vector2d X1(0.3, -0.2), X2(1.9, 0.7);
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el(X1, X2, kernel_section(), measure);
    double worst_same = 0.0, worst_K = 0.0, worst_half = 0.0, worst_order = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
      const Vec6 q0 = random_state(rng, X2 - X1);
      Vec6 d;
      for (int i = 0; i < 6; ++i) d[i] = 0.3 * U(rng);
      // f_bar(q, q) = f(q), K_bar(q, q) = K(q)/2 (the linear limit is the midpoint rule).
      Vec6 f, fb;
      Mat6 K, Kb;
      el.internal_force(q0, f, &K);
      corotational_discrete_force(el, q0, q0, 0.0, fb, &Kb);
      worst_same = std::max(worst_same, (fb - f).norm() / f.norm());
      worst_half = std::max(worst_half, (Kb - 0.5 * K).norm() / K.norm());
      // Second order: f_bar(q0, q0 + s d) - f(q0 + s d / 2) = O(s^2): ratio 4 when s halves.
      Vec6 fa, fm, fc, fmc;
      const Vec6 qa = q0 + 1e-2 * d, qc = q0 + 0.5e-2 * d;
      corotational_discrete_force(el, q0, qa, 0.0, fa, nullptr);
      corotational_discrete_force(el, q0, qc, 0.0, fc, nullptr);
      el.internal_force(Vec6(0.5 * (q0 + qa)), fm, static_cast<Mat6*>(nullptr));
      el.internal_force(Vec6(0.5 * (q0 + qc)), fmc, static_cast<Mat6*>(nullptr));
      worst_order = std::max(worst_order, std::abs((fa - fm).norm() / (fc - fmc).norm() - 4.0));
      // d f_bar / d q1 against central differences (truncation ~ (1e-6)^2 |f'''|, round-off
      // ~ eps |f| / 1e-6 ~ 1e-10 relative: 1e-6 is a safe bound), with and without kappa.
      const Vec6 q1 = q0 + d;
      for (double kappa : {0.0, 0.3}) {
        corotational_discrete_force(el, q0, q1, kappa, fb, &Kb);
        Mat6 Kfd;
        for (int j = 0; j < 6; ++j) {
          Vec6 e = Vec6::Zero();
          e[j] = 1e-6;
          Vec6 fp, fmn;
          corotational_discrete_force(el, q0, Vec6(q1 + e), kappa, fp, nullptr);
          corotational_discrete_force(el, q0, Vec6(q1 - e), kappa, fmn, nullptr);
          Kfd.col(j) = (fp - fmn) / 2e-6;
        }
        worst_K = std::max(worst_K, (Kb - Kfd).cwiseAbs().maxCoeff() / Kb.cwiseAbs().maxCoeff());
      }
    }
    INFO("measure " << int(measure) << ": |fbar(q,q) - f| " << worst_same << ", |Kbar(q,q) - K/2| " << worst_half
                    << ", order-2 ratio deviation " << worst_order << ", K_bar vs FD " << worst_K);
    CHECK(worst_same < 1e-13);
    CHECK(worst_half < 1e-13);
    CHECK(worst_order < 0.05);
    CHECK(worst_K < 1e-6);
  }
}

TEST_CASE("energy-conserving: free large-rotation cantilever conserves T + U at a large step", "[energy-conserving][dynamics]") {
  // The case of beam_dynamics.test.cpp's trapezoidal test at its failing settings (soft
  // axial stiffness EA = 100 EI / L^2, 100 steps per first period), lumped mass, 1200 steps.
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const int n = 8;
    BeamSystem2D sys(cantilever(n, measure, 100.0));
    const Eigen::VectorXd v0 = swing_velocity(sys, n), u0 = Eigen::VectorXd::Zero(sys.size());
    const double T1 = 2 * M_PI / (kBeta1 * kBeta1);
    EnergyConservingSettings s;
    s.dt = T1 / 100;
    s.t_end = 12 * T1;
    s.store_states = false;
    EnergyConservingIntegrator ec(sys, s);
    const double E0 = sys.kinetic_energy(u0, v0) + sys.strain_energy(u0);
    double worst_defect = 0.0, worst_identity = 0.0, worst_audit = 0.0, max_rot = 0.0, E_last = E0;
    const int tip_theta = sys.dofs().equation(sys.dofs().index(n, 2));
    Eigen::VectorXd u_prev = u0, v_prev = v0, R;
    double t_prev = 0.0;
    const DynamicResult r = ec.run(
        u0, v0,
        [&](const DynamicState& st) {
          if (st.step == 0) return;
          // (D3): the balance defect of the accepted step equals (u1 - u0) . R(u1), the
          // work of the residual Newton left; both are evaluated here independently. The
          // step is h = t1 - t0 of the grid values (not s.dt: they differ by an ulp of t,
          // and v1 = 2 (u1 - u0)/h - v0 turns that into a 1e-13 E0 kinetic-energy shift).
          DiscreteStep step{t_prev, st.t - t_prev, &u_prev, &v_prev, 0.0};
          t_prev = st.t;
          sys.evaluate_step(step, st.u, step.coefficients(), &R, nullptr);
          const StepBalance b = sys.step_balance(step, st.u);
          worst_defect = std::max(worst_defect, std::abs(b.defect()) / E0);
          worst_identity = std::max(worst_identity, std::abs(b.defect() - (st.u - u_prev).dot(R)) / E0);
          // The audit's energies agree with BeamSystem2D's energy columns (case_runner.hpp).
          E_last = sys.kinetic_energy(st.u, st.v) + sys.strain_energy(st.u);
          worst_audit = std::max(worst_audit, std::abs(b.E1 - E_last) / E0);
          max_rot = std::max(max_rot, std::abs(st.u[tip_theta]));
          u_prev = st.u;
          v_prev = st.v;
        });
    REQUIRE(r.completed);
    INFO("EC measure " << int(measure) << ": " << r.steps << " steps, E_end/E0 - 1 = " << E_last / E0 - 1 << ", worst step defect "
                       << worst_defect << " E0, " << double(r.total_iterations) / r.steps << " Newton iterations/step, max tip rotation "
                       << max_rot);
    CHECK(r.steps >= 1000);
    CHECK(max_rot > 1.5);  // truly large rotation
    // The defect is (u1 - u0) . R(u1) (checked next): Newton stops at the energy criterion
    // 1e-14 of (2.1.35), leaving |R| ~ 1e-12 (measured) with |u1 - u0| < 0.3, so the Newton-
    // tolerance level is ~1e-13 E0; measured 4.7e-15 (CESM), 3.0e-15 (CGSM). Bound 1e-12.
    CHECK(worst_defect < 1e-12);
    // (D3) to round-off: E ~ 10 carries ~1e-15 relative per evaluation, and v1 = 2 (u1 - u0)/h
    // - v0 amplifies the round-off of u by 2/h ~ 100: 1e-12 E0 is a safe bound (measured 5e-16).
    CHECK(worst_identity < 1e-12);
    CHECK(worst_audit < 1e-12);
    CHECK(std::abs(E_last / E0 - 1) < 1e-10);  // 1200 steps of round-off-level defects

    // The trapezoidal rule on the same model and step gains energy.
    TimeIntegrationSettings ts;
    ts.dt = s.dt;
    ts.t_end = s.t_end;
    ts.store_states = false;
    BeamSystem2D base(cantilever(n, measure, 100.0));
    TimeIntegrator tr(base, ts);
    double emax = 0.0;
    const DynamicResult rt = tr.run(u0, v0, [&](const DynamicState& st) {
      emax = std::max(emax, base.kinetic_energy(st.u, st.v) + base.strain_energy(st.u));
    });
    INFO("trapezoidal measure " << int(measure) << ": completed " << rt.completed << ", max E/E0 " << emax / E0 << " "
                                << rt.message);
    CHECK((!rt.completed || emax / E0 > 1.01));
  }
}

TEST_CASE("energy-conserving: 10 steps per period, 1000 steps", "[energy-conserving][dynamics]") {
  // A very large step (the first period resolved by 10 steps, the axial modes not at all):
  // the energy is still kept to the Newton tolerance. The defect is the residual's work
  // (u1 - u0) . R(u1) ((D3), checked in the test above); Newton stops at 1e-14 of the
  // step's first residual energy |dx_1 . R_1| (2.1.35), the initial out-of-balance work of
  // the step, which grows with h: measured worst defect 2.8e-12 E0 here against 5e-15 E0 at
  // T1/100 (tools/ec_cantilever; 1e-8 E0 scale with energy_tolerance = 1e-8). Bound 1e-10.
  const int n = 8;
  BeamSystem2D sys(cantilever(n, StrainMeasure::GreenLagrange, 100.0));
  const Eigen::VectorXd v0 = swing_velocity(sys, n), u0 = Eigen::VectorXd::Zero(sys.size());
  const double T1 = 2 * M_PI / (kBeta1 * kBeta1);
  EnergyConservingSettings s;
  s.dt = T1 / 10;
  s.t_end = 100 * T1;
  s.store_states = false;
  EnergyConservingIntegrator ec(sys, s);
  const double E0 = sys.kinetic_energy(u0, v0) + sys.strain_energy(u0);
  double worst = 0.0, E_end = E0;
  const DynamicResult r = ec.run(u0, v0, {}, [&](double, const StepBalance& b) {
    worst = std::max(worst, std::abs(b.defect()) / E0);
    E_end = b.E1;
  });
  REQUIRE(r.completed);
  INFO("dt = T1/10: " << r.steps << " steps, E_end/E0 - 1 = " << E_end / E0 - 1 << ", worst defect " << worst << " E0, "
                      << double(r.total_iterations) / r.steps << " iterations/step");
  CHECK(r.steps >= 1000);
  CHECK(worst < 1e-10);
  CHECK(std::abs(E_end / E0 - 1) < 1e-9);
}

TEST_CASE("energy-conserving: the balance closes with loads, gravity and Rayleigh damping", "[energy-conserving][dynamics]") {
  // (D3) with every term: a time-varying tip force, gravity, Rayleigh alpha M + beta K_m
  // (beta enters as kappa = beta/h, (D19)) and a damped ground spring on the tip.
  const int n = 8;
  Model2D m = cantilever(n, StrainMeasure::GreenLagrange, 100.0);
  m.set_rayleigh_damping(0.05, 2e-3);
  m.add_load(n, U2, -3.0, [](double t) { return std::sin(5.0 * t); });
  m.set_gravity(Eigen::Vector2d(0.0, -2.0));
  m.add_spring(n, U1, 5.0, 0.4);
  BeamSystem2D sys(m);
  const Eigen::VectorXd v0 = swing_velocity(sys, n), u0 = Eigen::VectorXd::Zero(sys.size());
  EnergyConservingSettings s;
  const double T1 = 2 * M_PI / (kBeta1 * kBeta1);
  s.dt = T1 / 100;
  s.t_end = 5 * T1;
  EnergyConservingIntegrator ec(sys, s);
  double scale = 0.0, worst = 0.0, Wl = 0.0, Wd = 0.0, min_step_damp = 1e300, E0 = -1.0, E_end = 0.0;
  const DynamicResult r = ec.run(u0, v0, {}, [&](double, const StepBalance& b) {
    if (E0 < 0) E0 = b.E0;
    Wl += b.load_work;
    Wd += b.damping_work;
    min_step_damp = std::min(min_step_damp, b.damping_work);
    scale = std::max({scale, std::abs(b.E1), std::abs(Wl), Wd});
    worst = std::max(worst, std::abs(b.defect()));
    E_end = b.E1;
  });
  REQUIRE(r.completed);
  INFO("loads + damping: E0 " << E0 << " E_end " << E_end << " W_load " << Wl << " W_damp " << Wd << " (E_end - E0 - W_load + W_damp = "
                               << E_end - E0 - Wl + Wd << "), worst step defect " << worst / scale << " of the energy scale");
  CHECK(min_step_damp >= 0.0);
  CHECK(Wd > 0.0);
  CHECK(worst < 1e-12 * scale);  // as in the undamped test: the Newton-tolerance level
  CHECK(std::abs(E_end - E0 - Wl + Wd) < 1e-11 * scale);  // 500 steps of such defects
}

TEST_CASE("energy-conserving: linear spring-mass-damper system is the trapezoidal rule", "[energy-conserving][linear]") {
  // For constant M, C, K and dead loads the discrete-gradient step (D1)-(D2) is the average
  // of the trapezoidal rule's two end equilibria (docs/derivations/energy-conserving.md section 6): the same (u, v)
  // sequence from the same (u0, v0). Agreement to 1e-12 of the amplitude after 500 steps
  // (both solve the same linear equations by Newton to round-off).
  Model2D m;
  const double k[3] = {4.0, 90.0, 2.5e3}, c[3] = {0.0, 0.3, 2.0}, mass[3] = {1.0, 0.5, 2.0};
  for (int i = 0; i < 3; ++i) {
    const int nd = m.add_node(i, 0.0);
    m.add_point_mass(nd, mass[i]);
    m.add_spring(nd, U1, k[i], c[i]);
    m.add_spring(nd, U2, 0.5 * k[i], 0.0);
    m.add_load(nd, U2, 1.0 + i, [](double t) { return std::sin(3.0 * t); });
  }
  BeamSystem2D ecs(m);
  BeamSystem2D base(m);
  Eigen::VectorXd u0(ecs.size()), v0(ecs.size());
  for (int i = 0; i < ecs.size(); ++i) {
    u0[i] = 0.1 * (i + 1);
    v0[i] = -0.3 * i;
  }
  EnergyConservingSettings s;
  s.dt = 0.05;  // omega h up to 1.8: well beyond the accuracy range, any h must agree
  s.t_end = 25.0;
  TimeIntegrationSettings ts;
  ts.dt = s.dt;
  ts.t_end = s.t_end;
  EnergyConservingIntegrator ec(ecs, s);
  TimeIntegrator tr(base, ts);
  const DynamicResult a = ec.run(u0, v0), b = tr.run(u0, v0);
  REQUIRE(a.completed);
  REQUIRE(b.completed);
  REQUIRE(a.states.size() == b.states.size());
  double worst = 0.0, amp = 0.0;
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    worst = std::max({worst, (a.states[i].u - b.states[i].u).cwiseAbs().maxCoeff(),
                      s.dt * (a.states[i].v - b.states[i].v).cwiseAbs().maxCoeff()});
    amp = std::max(amp, a.states[i].u.cwiseAbs().maxCoeff());
  }
  INFO("max |u_ec - u_tr| " << worst << " of amplitude " << amp);
  CHECK(worst < 1e-12 * amp);
}

TEST_CASE("energy-conserving: small-amplitude cantilever period", "[energy-conserving][linear]") {
  // Release from the first FE mode at amplitude 1e-6 L (nonlinear effects ~1e-12). The
  // scheme is the midpoint rule in the linear limit, whose discrete frequency obeys
  // tan(omega_h h / 2) = omega h / 2 exactly: the measured period must match it to 1e-7
  // (zero crossings by cubic interpolation). The FE frequency itself matches beta1^2 within
  // the lumped-mass mesh error: second order, -8.03e-3, -2.02e-3, -5.06e-4 at 8, 16, 32
  // elements (proto.py and this system agree), so 16 elements are checked against 3e-3.
  const int n = 16;
  BeamSystem2D sys(cantilever(n, StrainMeasure::GreenLagrange, 1e4));
  const int nf = sys.size();
  auto J = sys.make_jacobian();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(nf);
  sys.evaluate(0.0, z, z, z, true, {1.0, 0.0, 0.0}, nullptr, &J);
  const Eigen::MatrixXd K(J);
  sys.evaluate(0.0, z, z, z, true, {0.0, 0.0, 1.0}, nullptr, &J);
  const Eigen::MatrixXd M(J);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  REQUIRE(es.info() == Eigen::Success);
  const double w_fe = std::sqrt(es.eigenvalues()[0]), w_eb = kBeta1 * kBeta1;
  INFO("FE omega1 " << w_fe << " Euler-Bernoulli " << w_eb);
  CHECK(std::abs(w_fe / w_eb - 1) < 3e-3);
  const int tip = sys.dofs().equation(sys.dofs().index(n, 1));
  Eigen::VectorXd u0 = es.eigenvectors().col(0);
  u0 *= 1e-6 / u0[tip];
  const double h = 2 * M_PI / w_fe / 40;  // 40 steps per period: elongation ~ (w h)^2 / 12 = 2 %
  EnergyConservingSettings s;
  s.dt = h;
  s.t_end = 20.5 * 40 * h;
  EnergyConservingIntegrator ec(sys, s);
  std::vector<double> y;
  REQUIRE(ec.run(u0, Eigen::VectorXd::Zero(nf), [&](const DynamicState& st) { y.push_back(st.u[tip]); }).completed);
  // Downward zero crossings, cubic (4-point Lagrange) interpolation with a Newton solve.
  std::vector<double> cr;
  for (std::size_t i = 2; i + 1 < y.size(); ++i)
    if (y[i - 1] > 0 && y[i] <= 0) {
      double x = y[i - 1] / (y[i - 1] - y[i]);  // in [0, 1] between i-1 and i
      for (int it = 0; it < 20; ++it) {
        const double p[4] = {y[i - 2], y[i - 1], y[i], y[i + 1]}, xs[4] = {-1, 0, 1, 2};
        double f = 0, df = 0;
        for (int a = 0; a < 4; ++a) {
          double L = 1, dL = 0;
          for (int b = 0; b < 4; ++b) {
            if (b == a) continue;
            double dprod = 1.0 / (xs[a] - xs[b]);
            for (int c2 = 0; c2 < 4; ++c2)
              if (c2 != a && c2 != b) dprod *= (x - xs[c2]) / (xs[a] - xs[c2]);
            dL += dprod;
            L *= (x - xs[b]) / (xs[a] - xs[b]);
          }
          f += p[a] * L;
          df += p[a] * dL;
        }
        x -= f / df;
      }
      cr.push_back((double(i - 1) + x) * h);
    }
  REQUIRE(cr.size() >= 20);
  const double T_measured = (cr.back() - cr.front()) / double(cr.size() - 1);
  const double T_midpoint = 2 * M_PI / (2.0 / h * std::atan(w_fe * h / 2));
  INFO("measured period " << T_measured << " midpoint theory " << T_midpoint << " FE " << 2 * M_PI / w_fe);
  CHECK(std::abs(T_measured / T_midpoint - 1) < 1e-7);
}

TEST_CASE("energy-decaying variant: never creates energy, rho_inf at high frequency", "[energy-conserving][dissipative]") {
  SECTION("large-rotation cantilever: E decreases every step, balance closes") {
    const int n = 8;
    BeamSystem2D sys(cantilever(n, StrainMeasure::GreenLagrange, 100.0));
    const Eigen::VectorXd v0 = swing_velocity(sys, n), u0 = Eigen::VectorXd::Zero(sys.size());
    EnergyConservingSettings s;
    const double T1 = 2 * M_PI / (kBeta1 * kBeta1);
    s.dt = T1 / 100;
    s.t_end = 5 * T1;
    s.rho_inf = 0.8;
    EnergyConservingIntegrator ec(sys, s);
    const double E0 = sys.kinetic_energy(u0, v0) + sys.strain_energy(u0);
    double worst_increase = -1e300, worst_defect = 0.0, min_diss = 1e300, E_end = E0;
    ec.run(u0, v0, {}, [&](double, const StepBalance& b) {
      worst_increase = std::max(worst_increase, (b.E1 - b.E0) / E0);
      worst_defect = std::max(worst_defect, std::abs(b.defect()) / E0);
      min_diss = std::min(min_diss, b.numerical_dissipation);
      E_end = b.E1;
    });
    INFO("rho_inf 0.8: E_end/E0 " << E_end / E0 << ", worst step increase " << worst_increase << ", worst defect " << worst_defect);
    CHECK(min_diss >= 0.0);
    CHECK(worst_increase <= 1e-12);  // never above the Newton-tolerance level (as above)
    CHECK(worst_defect < 1e-12);
    CHECK(E_end < E0);
  }
  SECTION("spring-mass at omega h = 1e4: spectral radius -> rho_inf") {
    // The one-step amplification matrix G of (u, v / omega) from two single steps; its
    // spectral radius at omega h -> inf is rho_inf = (1 - 2 xi)/(1 + 2 xi) (D21); at
    // omega h = 1e4 the linear analysis (proto.py spectral) gives rho_inf + O(1e-4).
    for (double rho : {0.0, 0.5, 0.8, 1.0}) {
      Model2D m;
      const int nd = m.add_node(0.0, 0.0);
      m.add_point_mass(nd, 1.0);
      m.add_spring(nd, U1, 1e8, 0.0);
      m.fix(nd, U2);
      BeamSystem2D sys(m);
      REQUIRE(sys.size() == 1);
      EnergyConservingSettings s;
      s.dt = 1.0;  // omega = 1e4
      s.t_end = 1.0;
      s.rho_inf = rho;
      Eigen::Matrix2d G;
      for (int col = 0; col < 2; ++col) {
        EnergyConservingIntegrator ec(sys, s);
        Eigen::VectorXd u0(1), v0(1);
        u0 << (col == 0 ? 1.0 : 0.0);
        v0 << (col == 1 ? 1e4 : 0.0);
        const DynamicResult r = ec.run(u0, v0);
        REQUIRE(r.completed);
        G(0, col) = r.states.back().u[0];
        G(1, col) = r.states.back().v[0] / 1e4;
      }
      const double radius = G.eigenvalues().cwiseAbs().maxCoeff();
      INFO("rho_inf " << rho << ": spectral radius " << radius);
      CHECK(std::abs(radius - rho) < 1e-3);
    }
  }
}
