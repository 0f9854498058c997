// The nonlinear Galerkin model of the axially inextensible sliding beam (section 4.2,
// fourth order in eta; modal/galerkin_sliding_beam.hpp) against an independent method: the
// finite-element co-rotational sliding beam (section 5.2, exact kinematics, axially
// flexible; SlidingBeamSystem<SlidingCorotationalBeam2D>), for the reverse spaghetti
// extrusion (L0 = 0.4255 m, V = 0.041 m/s, 4.1.4.1) released from the first cantilever
// mode with a 10 % tip deflection. The linear Galerkin model (4.1.27) gives the size of the
// nonlinear effect; the nonlinear model must account for it, and the remaining difference
// must be explained (printed as warnings: the table of docs/galerkin.md).
#include <catch2/catch.hpp>

#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/modal/galerkin_run.hpp"
#include "slidebeam/sliding/sliding_run.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::test;

namespace {

struct Tip {
  std::vector<double> t, tip;
};

Tip galerkin_tip(const AxialMotion& motion, double q1, double t_end, double out, int modes, GalerkinModel model) {
  GalerkinOptions o;
  o.modes = modes;
  o.model = model;
  GalerkinSlidingBeam beam(BeamProperties{kE, kI, kRho, kA, 0.0}, motion, o);
  GalerkinRunSettings rs;
  rs.t_end = t_end;
  rs.output_dt = out;
  rs.rtol = 1e-11;  // RK error << the differences measured (< 1e-7 of the amplitude)
  rs.atol = 1e-13;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(modes), qd0 = Eigen::VectorXd::Zero(modes);
  q0[0] = q1;
  const ModalHistory h = run_galerkin(beam, rs, q0, qd0);
  REQUIRE(h.completed);
  return {h.t, h.tip_deflection};
}

// FE beam with the Galerkin initial state: eta = q1 phi_1(S) at rest (dq/dt = 0 at fixed
// S = s/L), S the arc length over L (the inextensible kinematics of chapter 4). At node k
// (mesh point s_k = S_k L): u2 = L0 q1 phi_1(S_k); theta = asin(x2') with x2' = q1 phi_1'(S) L0/L;
// u1 = x1 - s_k = L int_0^S_k (cos theta - 1) dS (no axial strain). Rates at fixed S (the
// nodal DOFs sit at fixed S): du2/dt = 0, dx2'/dt = -(V/L) x2', and
// du1/dt = V int (cos theta - 1) dS + V int tan(theta) sin(theta) dS.
// `ea_factor` scales EA (A by f, rho by 1/f: rho A and EI unchanged).
Tip fe_tip(const AxialMotion& motion, double q1, double t_end, double dt, double out, int n, double ea_factor) {
  BeamSection2D s;
  s.E = kE;
  s.I = kI;
  s.A = kA * ea_factor;
  s.rho = kRho / ea_factor;
  SlidingBeamOptions opt;
  opt.elements = n;
  SlidingBeamSystem<SlidingCorotationalBeam2D> sys(SlidingCorotationalBeam2D(s), motion, opt);
  sys.check_motion(0.0, t_end);
  const BeamModes modes(BeamSupport::Cantilever, 1);
  const AxialState st = motion.at(0.0);
  const double L = st.L, V = st.V;
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(sys.size()), v0 = Eigen::VectorXd::Zero(sys.size());
  const auto& d = sys.dofs();
  Eigen::VectorXd x, w;
  gauss_legendre(8, x, w);
  double i_cos = 0.0, i_tan = 0.0;  // running integrals of cos(theta) - 1 and tan(theta) sin(theta) over S
  for (int k = 1; k <= n; ++k) {
    const int panels = 16;
    for (int p = 0; p < panels; ++p)
      for (Eigen::Index g = 0; g < x.size(); ++g) {
        const double S = (k - 1 + (p + 0.5 * (x(g) + 1.0)) / panels) / n, wg = w(g) * 0.5 / panels / n;
        const double sl = q1 * modes.value(0, 1, S), c = std::sqrt(1.0 - sl * sl);
        i_cos += (c - 1.0) * wg;
        i_tan += sl * sl / c * wg;
      }
    const double S = static_cast<double>(k) / n, sl = q1 * modes.value(0, 1, S);
    u0[d.equation(d.index(k, 0))] = L * i_cos;
    v0[d.equation(d.index(k, 0))] = V * (i_cos + i_tan);
    u0[d.equation(d.index(k, 1))] = L * q1 * modes.value(0, 0, S);
    u0[d.equation(d.index(k, 2))] = std::asin(sl);
    v0[d.equation(d.index(k, 2))] = -V / L * sl / std::sqrt(1.0 - sl * sl);
  }
  TimeIntegrationSettings ts;  // Newmark, average acceleration
  ts.dt = dt;
  ts.t_end = t_end;
  ts.record_every = static_cast<int>(std::lround(out / dt));
  ts.store_states = false;
  ts.newton.residual_tolerance = 1e-10;
  TimeIntegrator ti(sys, ts);
  Tip h;
  const auto res = ti.run(u0, v0, [&](const DynamicState& y) {
    h.t.push_back(y.t);
    h.tip.push_back(sys.outputs(y.t, y.u, y.v, y.a).tip_deflection);
  });
  REQUIRE(res.completed);
  return h;
}

double max_difference(const Tip& a, const Tip& b) {
  REQUIRE(a.t.size() == b.t.size());
  double m = 0.0;
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    REQUIRE(a.t[k] == Approx(b.t[k]).margin(1e-9));
    m = std::max(m, std::abs(a.tip[k] - b.tip[k]));
  }
  return m;
}

}  // namespace

TEST_CASE("nonlinear Galerkin model vs the co-rotational FE sliding beam", "[galerkin][sliding]") {
  const AxialMotion motion = AxialMotion::quadratic(0.4255, 0.041);
  const double t_end = 0.3, out = 1e-3, dt = 5e-5;  // two first-mode periods (T1 = 0.14 s)
  auto run = [&](double ratio, std::vector<int> meshes, bool stiff) {
    const double amp = ratio * motion.at(0.0).L, q1 = amp / (2.0 * motion.at(0.0).L);  // |phi_1(1)| = 2
    const Tip lin = galerkin_tip(motion, q1, t_end, out, 8, GalerkinModel::Linear);
    const Tip g4 = galerkin_tip(motion, q1, t_end, out, 4, GalerkinModel::Nonlinear);
    const Tip g8 = galerkin_tip(motion, q1, t_end, out, 8, GalerkinModel::Nonlinear);
    struct R {
      double effect, modes, slope;
      std::vector<double> d4, d8, dlin;
      double stiff8 = 0.0;
    } r;
    r.slope = q1 * BeamModes(BeamSupport::Cantilever, 1).value(0, 1, 1.0);  // tip slope of the release shape
    r.effect = max_difference(lin, g8) / amp;
    r.modes = max_difference(g4, g8) / amp;
    WARN("tip " << ratio * 100 << " % of L0: nonlinear effect max|linear - nonlinear| / amp = " << r.effect
                << ", modes max|N=4 - N=8| / amp = " << r.modes);
    for (int n : meshes) {
      const Tip f = fe_tip(motion, q1, t_end, dt, out, n, 1.0);
      r.d4.push_back(max_difference(f, g4) / amp);
      r.d8.push_back(max_difference(f, g8) / amp);
      r.dlin.push_back(max_difference(f, lin) / amp);
      WARN("  FE n = " << n << ": max|FE - Galerkin| / amp = " << r.d4.back() << " (N = 4), " << r.d8.back()
                       << " (N = 8); vs the linear model " << r.dlin.back());
    }
    if (stiff) {
      const Tip f = fe_tip(motion, q1, t_end, dt, out, meshes.back(), 100.0);
      r.stiff8 = max_difference(f, g8) / amp;
      WARN("  FE n = " << meshes.back() << ", EA x 100: max|FE - Galerkin N = 8| / amp = " << r.stiff8);
    }
    return r;
  };
  const auto big = run(0.10, {8, 16, 32}, true);
  const auto small = run(0.05, {16}, false);
  // Measured (Release, t_end = 0.3 s, dt = 5e-5 s), tip 10 %: nonlinear effect 2.59e-3;
  // FE - Galerkin N = 8: 7.05e-5, 4.69e-5, 4.67e-5 for n = 8, 16, 32 (N = 4: 6.86e-5,
  // 4.59e-5, 4.55e-5); EA x 100: 4.71e-5; N = 4 vs 8: 4.3e-6. Tip 5 %: effect 6.52e-4,
  // FE (n = 16) - Galerkin 1.50e-6.
  // 1. The nonlinear model accounts for the nonlinear effect: the FE beam is as far from the
  //    linear model as the nonlinear model is, and agrees with the nonlinear one to a residual
  //    bounded by the next order of the expansion: the Lagrangian is kept to 4th order in eta,
  //    so the neglected terms are O(theta^2) relative to the cubic ones (theta: the largest
  //    slope, at the tip); bound 2 theta^2 x effect (theta = 0.138: 0.038; measured 0.018).
  const double fine = big.d8.back();
  CHECK(big.dlin.back() == Approx(big.effect).epsilon(0.05));
  CHECK(fine < 2.0 * big.slope * big.slope * big.effect);
  // 2. The residual is that truncation: it scales like the amplitude^4 (relative), a factor
  //    16 from 10 % to 5 % (measured 31, the time-step error of ~1e-6 included); an error in
  //    the cubic coefficients would scale like amplitude^2 (a factor 4).
  CHECK(small.d8[0] < fine / 8.0);
  // 3. Not the mesh: converged by n = 16 (n = 16 vs 32 within 5 %), after falling from n = 8.
  CHECK(big.d8[1] < big.d8[0]);
  CHECK(std::abs(big.d8[2] - big.d8[1]) < 0.05 * fine);
  // 4. Not the axial flexibility of the FE beam: EA x 100 changes it by < 5 % (measured
  //    +0.9 %). The cantilever's free end lets it foreshorten freely, so the axial strain
  //    from the bending motion is of order (omega_bending / omega_axial)^2 ~ 1e-5 of the
  //    foreshortening strain, far below this residual.
  CHECK(std::abs(big.stiff8 - fine) < 0.05 * fine);
  // 5. Not the modal truncation: N = 4 and N = 8 differ by < 20 % of the residual.
  CHECK(big.modes < 0.2 * fine);
  CHECK(std::abs(big.d4.back() - fine) < 0.1 * fine);
}
