// The linear, axially inextensible finite-element sliding beam (section 6.1; element
// sliding_linear_beam2d.hpp with the axial force of the inextensible beam, i.e. (3.1.54))
// against the independent linear Galerkin modal model of chapter 4 ((4.1.25)-(4.1.29),
// modal/galerkin_sliding_beam.hpp, adaptive Runge-Kutta), for an extrusion and an
// accelerated retraction released from the first-mode shape. Both discretize the same PDE;
// the difference must fall with the mesh (printed as warnings: the convergence table).
#include <catch2/catch.hpp>

#include "slidebeam/elements/sliding_linear_beam2d.hpp"
#include "slidebeam/modal/galerkin_run.hpp"
#include "slidebeam/sliding/sliding_run.hpp"

using namespace slidebeam;

namespace {

struct Histories {
  std::vector<double> t, tip;
};

BeamSection2D strip() {
  BeamSection2D s;
  s.E = 68.96e9;
  s.A = 4.3434e-5;
  s.I = 1.059e-11;
  s.rho = 3144.3858;
  return s;
}

Histories galerkin(const AxialMotion& motion, double q1, double t_end, double out_dt,
                   BeamSupport support = BeamSupport::Cantilever) {
  const BeamSection2D s = strip();
  BeamProperties p{s.E, s.I, s.rho, s.A, 0.0};
  GalerkinOptions o;
  o.modes = 10;
  o.support = support;
  GalerkinSlidingBeam beam(p, motion, o);
  GalerkinRunSettings rs;
  rs.t_end = t_end;
  rs.output_dt = out_dt;
  rs.rtol = 1e-11;
  rs.atol = 1e-13;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(o.modes), qd0 = Eigen::VectorXd::Zero(o.modes);
  q0[0] = q1;
  const ModalHistory h = run_galerkin(beam, rs, q0, qd0);
  REQUIRE(h.completed);
  return {h.t, h.tip_deflection};
}

Histories finite_elements(const AxialMotion& motion, double q1, double t_end, double dt, int n, int every,
                          BeamSupport support = BeamSupport::Cantilever) {
  const BeamSection2D s = strip();
  SlidingBeamOptions opt;
  opt.elements = n;
  opt.axially_rigid = true;
  opt.far_end_clamped = support == BeamSupport::ClampedClamped;
  SlidingBeamSystem<SlidingLinearBeam2D> sys(SlidingLinearBeam2D(s, {0.0, 0.0}, true), motion, opt);
  sys.check_motion(0.0, t_end);
  // Initial shape: x2 = L0 q1 phi_1(s / L0) (the Galerkin state), slopes phi_1'; rates: the
  // Galerkin state has d(eta)/dt = 0 at fixed S = s/L, so nodal deflections are at rest and
  // the slopes L0 q1 phi'(S)/L change as -V/L times themselves.
  const BeamModes modes(support, 1);
  const AxialState st = motion.at(0.0);
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(sys.size()), v0 = Eigen::VectorXd::Zero(sys.size());
  const auto& d = sys.dofs();
  for (int k = 1; k <= n; ++k) {
    const double S = static_cast<double>(k) / n;
    if (d.equation(d.index(k, 1)) < 0) continue;  // clamped far end
    u0[d.equation(d.index(k, 1))] = st.L * q1 * modes.value(0, 0, S);
    const double slope = q1 * modes.value(0, 1, S);
    u0[d.equation(d.index(k, 2))] = slope;
    v0[d.equation(d.index(k, 2))] = -st.V / st.L * slope;
  }
  TimeIntegrationSettings ts;
  ts.dt = dt;
  ts.t_end = t_end;
  ts.record_every = every;
  ts.store_states = false;
  ts.newton.residual_tolerance = 1e-10;
  TimeIntegrator ti(sys, ts);
  Histories h;
  const auto res = ti.run(u0, v0, [&](const DynamicState& x) {
    h.t.push_back(x.t);
    h.tip.push_back(sys.outputs(x.t, x.u, x.v, x.a).tip_deflection);
  });
  REQUIRE(res.completed);
  return h;
}

double max_difference(const Histories& a, const Histories& b) {
  REQUIRE(a.t.size() == b.t.size());
  double m = 0.0;
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    REQUIRE(a.t[k] == Approx(b.t[k]).margin(1e-9));
    m = std::max(m, std::abs(a.tip[k] - b.tip[k]));
  }
  return m;
}

}  // namespace

TEST_CASE("linear FE sliding beam converges to the linear Galerkin model", "[sliding][galerkin]") {
  struct Case {
    const char* name;
    AxialMotion motion;
    double t_end;
  };
  // Reverse spaghetti (6.1.1 test case #2) and the accelerated spaghetti (test case #3).
  const Case cases[] = {{"extrusion V = 0.041 m/s", AxialMotion::quadratic(0.4255, 0.041), 1.0},
                        {"retraction V0 = -0.03 m/s, a0 = -0.054 m/s^2", AxialMotion::quadratic(0.525, -0.03, -0.054), 1.0}};
  for (const auto& c : cases) {
    const double amp = 0.01;                       // tip amplitude [m]
    const double q1 = amp / (c.motion.at(0).L * 2.0);  // |phi_1(1)| = 2 (orthonormal cantilever mode)
    const double dt = 5e-5, out = 1e-3;
    const Histories ref = galerkin(c.motion, q1, c.t_end, out);
    double prev = 0.0;
    for (int n : {4, 8, 16}) {
      const Histories fe = finite_elements(c.motion, q1, c.t_end, dt, n, static_cast<int>(std::lround(out / dt)));
      const double diff = max_difference(fe, ref) / amp;
      WARN(c.name << ": n = " << n << ", max |tip FE - tip Galerkin| / amplitude = " << diff);
      // Measured (dt = 5e-5 s, 1 s, 10 modes): extrusion 1.33e-3, 7.1e-5, 9.2e-6; retraction
      // 9.2e-4, 5.3e-5, 2.5e-6 for n = 4, 8, 16: fourth order in the mesh until the time-step
      // error (~1e-5) shows at n = 16.
      if (n == 16) CHECK(diff < 3e-5);
      if (prev > 0.0) CHECK(diff < 0.2 * prev);  // converges with the mesh
      prev = diff;
    }
  }
}

TEST_CASE("linear FE sliding beam, clamped-clamped, converges to the Galerkin model", "[sliding][galerkin]") {
  // Far end held by a second channel moving with the motion (section 4.2.3.2): FE with
  // far_end_clamped (u2 = theta = 0 at the far end) vs the Galerkin clamped-clamped modes
  // (4.2.22)-(4.2.23); mid-span deflection, released from the first mode.
  const AxialMotion motion = AxialMotion::quadratic(0.8, 0.1, 0.2);
  const double amp = 0.01;
  const BeamModes modes(BeamSupport::ClampedClamped, 1);
  const double q1 = amp / (motion.at(0).L * std::abs(modes.value(0, 0, 0.5)));
  const double dt = 5e-5, out = 1e-3, t_end = 0.5;
  const Histories ref = galerkin(motion, q1, t_end, out, BeamSupport::ClampedClamped);
  double prev = 0.0;
  for (int n : {4, 8, 16}) {
    const Histories fe = finite_elements(motion, q1, t_end, dt, n, static_cast<int>(std::lround(out / dt)), BeamSupport::ClampedClamped);
    const double diff = max_difference(fe, ref) / amp;
    WARN("clamped-clamped: n = " << n << ", max |mid-span FE - Galerkin| / amplitude = " << diff);
    if (prev > 0.0) CHECK(diff < 0.2 * prev);
    prev = diff;
  }
  // measured: 5.0e-2, 3.1e-3, 1.56e-4 for n = 4, 8, 16 (fourth order; the clamped-clamped
  // first mode is 6.4 times stiffer than the cantilever's, hence the larger mesh error)
  CHECK(prev < 3e-4);
}
