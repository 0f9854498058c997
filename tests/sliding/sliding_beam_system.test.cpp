// The assembled sliding-beam system (co-rotational variable-domain elements).
//  * V = 0: the run is the fixed-length co-rotational cantilever of BeamSystem2D (section
//    2.2.2, Corotational mass model) step by step (the dissertation's check of section 6.2).
//  * Energy balance in a deploying run without damping: E(t) - E(0) = int F V dt + load work,
//    with the error falling like dt^2 (average-acceleration Newmark is second order).
#include <catch2/catch.hpp>

#include <iomanip>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/solvers/time_integration.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::test;

namespace {

}  // namespace

TEST_CASE("sliding system: V = 0 reproduces the fixed-length co-rotational cantilever", "[sliding][system]") {
  const BeamSection2D sec = spaghetti_section();
  const double L = 0.525, P = 1.0;
  const int n = 4;
  SlidingTipLoad load;
  load.f2 = P;  // suddenly applied, infinite duration
  SlidingBeamSystem<SlidingCorotationalBeam2D> sliding(SlidingCorotationalBeam2D(sec), AxialMotion::constant(L),
                                                       SlidingBeamOptions{n}, {load});
  Model2D model;
  const auto ids = model.add_straight_beam({0, 0}, {L, 0}, n, sec, StrainMeasure::GreenLagrange);
  model.clamp(ids.front());
  model.add_load(ids.back(), U2, P, [](double) { return 1.0; });
  model.set_mass_model(BeamMassModel::Corotational);
  BeamSystem2D fixed(model);
  TimeIntegrationSettings ts;
  ts.dt = 1e-3;
  ts.t_end = 0.2;
  TimeIntegrator a(sliding, ts), b(fixed, ts);
  const auto ra = a.run(Eigen::VectorXd::Zero(sliding.size()), Eigen::VectorXd::Zero(sliding.size()));
  const auto rb = b.run(Eigen::VectorXd::Zero(fixed.size()), Eigen::VectorXd::Zero(fixed.size()));
  REQUIRE(ra.completed);
  REQUIRE(rb.completed);
  REQUIRE(ra.states.size() == rb.states.size());
  double max_tip = 0.0, max_diff = 0.0;
  for (std::size_t k = 0; k < ra.states.size(); ++k) {
    const double ya = sliding.full(ra.states[k].u)[sliding.dofs().index(n, 1)];
    const double yb = fixed.expand(rb.states[k].u)[fixed.dofs().index(ids.back(), 1)];
    max_tip = std::max(max_tip, std::abs(yb));
    max_diff = std::max(max_diff, std::abs(ya - yb));
  }
  INFO("max tip " << max_tip << " max difference " << max_diff);
  CHECK(max_tip > 0.05);                   // a large deflection (~20 % of L)
  CHECK(max_diff <= 1e-10 * max_tip);      // same equations: round-off and Newton tolerance only
}

TEST_CASE("sliding system: energy balance with the drive force", "[sliding][system]") {
  // Reverse spaghetti (extrusion with acceleration, section 6.1.1) from a large initial tip
  // velocity field, no damping, no loads: T + Pi changes only by the drive's work.
  const BeamSection2D sec = spaghetti_section();
  auto run = [&](double dt) {
    SlidingBeamOptions opt;
    opt.elements = 4;
    opt.total_length = 1.0;
    SlidingBeamSystem<SlidingCorotationalBeam2D> sys(SlidingCorotationalBeam2D(sec), AxialMotion::quadratic(0.44, 0.2, 0.5), opt);
    sys.check_motion(0.0, 0.4);
    TimeIntegrationSettings ts;
    ts.dt = dt;
    ts.t_end = 0.4;
    TimeIntegrator ti(sys, ts);
    Eigen::VectorXd v0 = Eigen::VectorXd::Zero(sys.size());
    for (int k = 1; k <= 4; ++k) v0[sys.dofs().equation(sys.dofs().index(k, 1))] = 1.5 * k / 4.0;  // transverse velocity
    double work = 0.0, E0 = 0.0, last_t = 0.0, last_p = 0.0, err = 0.0, Emax = 0.0;
    bool first = true;
    const auto res = ti.run(Eigen::VectorXd::Zero(sys.size()), v0, [&](const DynamicState& s) {
      const SlidingOutputs o = sys.outputs(s.t, s.u, s.v, s.a);
      const double E = o.kinetic + o.strain + o.gravity;
      if (first) {
        E0 = E;
        first = false;
      } else {
        work += 0.5 * (s.t - last_t) * (o.drive_power + last_p);
      }
      last_t = s.t;
      last_p = o.drive_power;
      Emax = std::max(Emax, std::abs(E - E0));
      err = std::max(err, std::abs(E - E0 - work));
    });
    REQUIRE(res.completed);
    return std::make_pair(err, Emax);
  };
  // The axial modes (period ~ 2 lo / sqrt(E/rho) ~ 50 us) make the drive force oscillate; the
  // trapezoidal work integral converges at second order once dt resolves them (measured:
  // dt = 1e-3, 5e-4, 2.5e-4, 1.25e-4, 6.25e-5 -> error 9.9e-5, 4.9e-5, 2.0e-5, 5.9e-6, 1.6e-6 J
  // for an energy change of 1.3e-3 J), so the check uses the two finest steps.
  const auto [e1, m1] = run(1.25e-4);
  const auto [e2, m2] = run(6.25e-5);
  INFO("energy change " << m1 << " J; balance error dt=1.25e-4: " << e1 << ", dt=6.25e-5: " << e2);
  CHECK(m1 > 1e-3);            // the drive does substantial work
  CHECK(e1 < 1e-2 * m1);       // balance holds
  CHECK(e2 < 0.35 * e1);       // and converges (second order: ratio 1/4)
}

#include "slidebeam/elements/sliding_linear_beam2d.hpp"
#include "slidebeam/modal/beam_modes.hpp"

namespace {

// Tip history of a sliding beam released from the first cantilever mode shape of tip
// amplitude `amp` (nodal rates as in the Galerkin state: deflections at rest in the mesh).
template <class E>
std::vector<double> first_mode_release(const E& e, bool axially_rigid, bool rotation_dof, double amp, const AxialMotion& mo,
                                       double t_end) {
  SlidingBeamOptions opt;
  opt.elements = 8;
  opt.axially_rigid = axially_rigid;
  SlidingBeamSystem<E> sys(e, mo, opt);
  sys.check_motion(0.0, t_end);
  const BeamModes modes(BeamSupport::Cantilever, 1);
  const AxialState st = mo.at(0.0);
  const double q1 = amp / (st.L * 2.0);
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(sys.size()), v0 = u0;
  const auto& d = sys.dofs();
  for (int k = 1; k <= 8; ++k) {
    const double S = k / 8.0, slope = q1 * modes.value(0, 1, S);
    u0[d.equation(d.index(k, 1))] = st.L * q1 * modes.value(0, 0, S);
    u0[d.equation(d.index(k, 2))] = rotation_dof ? std::atan(slope) : slope;
    v0[d.equation(d.index(k, 2))] = -st.V / st.L * slope;
  }
  TimeIntegrationSettings ts;
  ts.dt = 5e-5;
  ts.t_end = t_end;
  ts.record_every = 20;
  ts.store_states = false;
  TimeIntegrator ti(sys, ts);
  std::vector<double> tip;
  const auto r = ti.run(u0, v0, [&](const DynamicState& x) { tip.push_back(sys.outputs(x.t, x.u, x.v, x.a).tip_deflection); });
  REQUIRE(r.completed);
  return tip;
}

}  // namespace

TEST_CASE("sliding system: co-rotational element tends to the linear inextensible one at small amplitude",
          "[sliding][system]") {
  // Same mesh (8 elements) and time step; the co-rotational beam is extensible and
  // geometrically nonlinear, so the difference must vanish like amp^2 (measured over 1 s:
  // amp = 1e-3, 1e-4, 1e-5 m -> 3.9e-5, 2.0e-7, 2.0e-9 of amp for the extrusion; 5.5e-5,
  // 4.7e-7, 7.4e-8 for the accelerated retraction, whose axial acceleration excites axial waves).
  const BeamSection2D s = spaghetti_section();
  const AxialMotion motions[] = {AxialMotion::quadratic(0.4255, 0.041), AxialMotion::quadratic(0.525, -0.03, -0.054)};
  for (const auto& mo : motions) {
    double rel[2];
    int k = 0;
    for (double amp : {1e-3, 1e-4}) {
      const auto a = first_mode_release(SlidingCorotationalBeam2D(s), false, true, amp, mo, 0.5);
      const auto b = first_mode_release(SlidingLinearBeam2D(s, {0.0, 0.0}, true), true, false, amp, mo, 0.5);
      double m = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
      rel[k++] = m / amp;
    }
    INFO("max |cc - linear| / amp: " << rel[0] << " (1 mm), " << rel[1] << " (0.1 mm)");
    CHECK(rel[1] < 2e-6);
    CHECK(rel[1] < 0.05 * rel[0]);  // quadratic in the amplitude: ratio ~ 1/100
  }
}

TEST_CASE("sliding system: free DOFs known without building the system", "[sliding][system]") {
  // sliding_free_dofs (validation front ends) must count what the system builds: checked
  // against DofMap of the built system for each support/axial option; hand count for one.
  for (int n : {1, 3, 8}) {
    for (bool rigid : {false, true}) {
      for (bool far_end : {false, true}) {
        SlidingBeamOptions o{n};
        o.axially_rigid = rigid;
        o.far_end_clamped = far_end;
        if (sliding_free_dofs(o) == 0) {  // n = 1, rigid, far end clamped: everything fixed
          CHECK_THROWS_AS(SlidingBeamSystem<SlidingCorotationalBeam2D>(SlidingCorotationalBeam2D(spaghetti_section()),
                                                                       AxialMotion::constant(0.5), o),
                          InputError);
          continue;
        }
        SlidingBeamSystem<SlidingCorotationalBeam2D> s(SlidingCorotationalBeam2D(spaghetti_section()),
                                                      AxialMotion::constant(0.5), o);
        INFO("n " << n << " rigid " << rigid << " far_end " << far_end);
        CHECK(sliding_free_dofs(o) == s.size());
      }
    }
  }
  SlidingBeamOptions o{4};
  o.axially_rigid = true;
  o.far_end_clamped = true;
  CHECK(sliding_free_dofs(o) == 3 * 5 - 3 - 4 - 2);  // 15 DOFs, clamp 3, axial of nodes 1..4, far-end u2, theta
}

#include "slidebeam/elements/sliding_stretched_beam2d.hpp"
#include "slidebeam/elements/sliding_ul_beam2d.hpp"
#include "slidebeam/sliding/sliding_run.hpp"
#include "support/reference_strip.hpp"

TEST_CASE("sliding system: a tip moment does the work M dtheta in every formulation", "[sliding][system][moment]") {
  // The UL element's third DOF is the slope u2' (theta = atan u2'), the stretched one's
  // L u2': the moment's generalized force is M dtheta/ddof3. (1) UL and stretched are the
  // same model in other coordinates (T = diag(1, 1, L, ...)), so a beam under a ramped tip
  // moment must give the same tip rotation history in both (before, the moment was applied
  // to dof3 directly and the stretched beam felt M/L: 5.2 vs 9.8 cm in forced-spaghetti-moment). (2) Statics at V = 0: the CC cantilever under M is the exact
  // arc theta = ML/EI (CC: 1e-9 at 8 elements); the UL model agrees at moderate rotation.
  const BeamSection2D sec = spaghetti_section();
  SlidingTipLoad load;
  load.moment = 0.3;  // N m: ML/EI ~ 0.25 rad at L ~ 0.6 m (EI = 0.73 N m^2)
  load.history.kind = HistoryKind::RampConstant;
  load.history.t1 = 0.2;
  double max_theta = 0.0;
  auto difference = [&](double V) {
    const AxialMotion motion = AxialMotion::quadratic(0.5, V);
    SlidingBeamSystem<SlidingULBeam2D> ul(SlidingULBeam2D(sec), motion, SlidingBeamOptions{8}, {load});
    SlidingBeamSystem<SlidingStretchedBeam2D> st(SlidingStretchedBeam2D(sec), motion, SlidingBeamOptions{8}, {load});
    TimeIntegrationSettings ts;
    ts.dt = 1e-3;
    ts.t_end = 0.6;
    ts.newton.residual_tolerance = 1e-10;
    const auto ra = TimeIntegrator(ul, ts).run(Eigen::VectorXd::Zero(ul.size()), Eigen::VectorXd::Zero(ul.size()));
    const auto rb = TimeIntegrator(st, ts).run(Eigen::VectorXd::Zero(st.size()), Eigen::VectorXd::Zero(st.size()));
    REQUIRE(ra.completed);
    REQUIRE(rb.completed);
    REQUIRE(ra.states.size() == rb.states.size());
    double d = 0.0;
    for (std::size_t k = 0; k < ra.states.size(); ++k) {
      const double ta = ul.outputs(ra.states[k].t, ra.states[k].u, ra.states[k].v, ra.states[k].a).tip_theta;
      const double tb = st.outputs(rb.states[k].t, rb.states[k].u, rb.states[k].v, rb.states[k].a).tip_theta;
      max_theta = std::max(max_theta, std::abs(ta));
      d = std::max(d, std::abs(ta - tb));
    }
    return d;
  };
  const double d0 = difference(0.0), d1 = difference(0.2);
  INFO("max tip rotation " << max_theta << " UL - stretched " << d0 << " (V = 0), " << d1 << " (V = 0.2 m/s)");
  CHECK(max_theta > 0.2);
  // V = 0: T is constant and the two discretizations coincide: round-off (measured 3e-13).
  CHECK(d0 <= 1e-10 * max_theta);
  // Extruding: Newmark in q and in q^ = T(t) q differ at O(dt^p): tip-rotation difference
  // 1.3e-6, 7.3e-7, 9.4e-7, 5.6e-7 and tip u2 difference 5.9e-8, 2.2e-8, 1.3e-8, 6.3e-9 at
  // dt = 2e-3 ... 2.5e-4 (throwaway driver): falling, not yet asymptotic (unresolved axial
  // content). Before the fix the stretched beam felt M/L: an O(1) difference.
  CHECK(d1 <= 1e-5 * max_theta);

  // Statics at V = 0 (constant L = 0.6 m), end moment M: the exact arc, tip rotation
  // ML/EI and tip position (L sin a / a, L (1 - cos a) / a).
  const double L = 0.6;
  for (double a : {0.02, 0.2}) {
    SlidingTipLoad pm;
    pm.moment = a * sec.EI() / L;
    auto tip = [&](auto element) {
      using E = decltype(element);
      SlidingBeamSystem<E> s(element, AxialMotion::constant(L), SlidingBeamOptions{8});
      NewtonSettings ns;
      const Eigen::VectorXd u = static_preload_state(s, 0.0, pm, 4, ns);
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(s.size());
      const SlidingOutputs o = s.outputs(0.0, u, z, z);
      return Eigen::Vector3d(L + o.tip_u1, o.tip_u2, o.tip_theta);
    };
    const Eigen::Vector3d exact(L * std::sin(a) / a, L * (1.0 - std::cos(a)) / a, a);
    const Eigen::Vector3d cc = tip(SlidingCorotationalBeam2D(sec)), ul = tip(SlidingULBeam2D(sec)),
                          stc = tip(SlidingStretchedBeam2D(sec));
    const double pos_cc = (cc - exact).head<2>().norm() / L, pos_ul = (ul - exact).head<2>().norm() / L;
    INFO(std::setprecision(10) << "a " << a << " CC " << cc.transpose() << " UL " << ul.transpose() << " exact "
                               << exact.transpose() << " position errors/L CC " << pos_cc << " UL " << pos_ul);
    CHECK(std::abs(cc[2] - a) <= 1e-9 * a);  // CGSM reproduces the arc (docs/verification.md)
    CHECK(pos_cc <= 1e-6 * a);
    // UL, moderate-rotation energy (3.1.64) with theta = asin(u2'): measured at 8 elements
    // 1.2e-5 / 8.0e-5 (rotation, position) at a = 0.2; the energy is exact to O(a^2)
    // (the atan conjugate gave 7e-3 at a = 0.2: the moment's work was wrong at O(a^2)).
    CHECK(std::abs(ul[2] - a) <= 2.0 * a * a * a);
    CHECK(pos_ul <= 2.0 * a * a * a);
    CHECK((stc - ul).norm() <= 1e-12);
  }
}