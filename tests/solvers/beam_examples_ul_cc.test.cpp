// The four beam examples of dissertation section 2.2.2.4 (examples/clamped-pulse,
// cantilever-ramp, damped-cantilever-ramp-ramp, damped-cantilever), co-rotational (CC,
// "cgsm") and updated Lagrangian (UL, "ul"), against independent references:
//  * the linear clamped-clamped beam by modal superposition of its exact modes
//    (tests/REFERENCES.md betas, cos b cosh b = 1) at a load scaled down 1e4 times;
//  * the static solver (load control, a different solution path) for the late time of the
//    damped infinite-duration load and for the mean of the undamped ramp-constant response;
//  * energy balance T + U + W_damp = W_ext;
//  * CC vs UL on each history at a converged dt.
// Tolerances come from the dt / mesh study of docs/examples-dynamics.md
// (python examples/ul_cc_dynamics.py and the measurements quoted at each check).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

CaseSpec example(const std::string& name, const std::vector<CaseOverride>& sets = {}) {
  return load_case_file(example_path(name), sets);
}

RunOutcome run_ok(const CaseSpec& c) {
  RunOutcome r = run_case(c);
  INFO(r.message);
  REQUIRE(r.completed);
  return r;
}

std::vector<double> column_values(const RunOutcome& r, const char* name) {
  const int k = r.table.column(name);
  std::vector<double> v;
  for (const auto& row : r.table.rows) v.push_back(row[k]);
  return v;
}

double peak(const std::vector<double>& v) {
  double p = 0.0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

/// max |a - b| over the common rows (same time grid) with t <= t_max, relative to peak(a).
double rel_diff(const RunOutcome& a, const RunOutcome& b, const char* col, double t_max = 1e300) {
  const auto ta = column_values(a, "t"), va = column_values(a, col), vb = column_values(b, col);
  REQUIRE(va.size() == vb.size());
  double d = 0.0;
  for (std::size_t i = 0; i < va.size(); ++i)
    if (ta[i] <= t_max) d = std::max(d, std::abs(va[i] - vb[i]));
  return d / peak(va);
}

/// Static solution of a dynamic case (same model and loads at load factor 1).
RunOutcome static_of(CaseSpec c, int increments) {
  c.frame().dynamic = false;
  c.frame().analysis.increments = increments;
  c.frame().analysis.max_cutbacks = 6;
  return run_ok(c);
}

/// Worst |T + U - W_ext + W_damp| relative to the largest |W_ext|.
double energy_error(const RunOutcome& r) {
  const auto T = column_values(r, "kinetic_energy"), U = column_values(r, "strain_energy"), W = column_values(r, "external_work"),
             D = column_values(r, "damping_work");
  double worst = 0.0;
  for (std::size_t i = 0; i < T.size(); ++i) worst = std::max(worst, std::abs(T[i] + U[i] - W[i] + D[i]));
  return worst / peak(W);
}

// Exact clamped-clamped modes phi = cosh bS - cos bS - s (sinh bS - sin bS),
// s = (cosh b - cos b)/(sinh b - sin b), on S in [0, 1] (tests/REFERENCES.md). Only the symmetric
// ones (i odd) respond to a central load. Evaluated without cancellation as
// phi = (1-s)/2 e^{bS} + (1+s)/2 e^{-bS} - cos bS + s sin bS with
// (1-s)/2 e^{bS} = (cos b - sin b - e^-b) e^{b(S-1)} / (1 - e^-2b - 2 sin b e^-b), and
// normalized here by Simpson's rule (int phi^2 dS = 1).
struct ClampedMode {
  double beta, mid2;  // eigenvalue, phi(1/2)^2 of the normalized mode
};
ClampedMode clamped_mode(double b) {
  const double e = std::exp(-b), s = (std::cosh(b) - std::cos(b)) / (std::sinh(b) - std::sin(b));
  const double c3 = (std::cos(b) - std::sin(b) - e) / (1.0 - e * e - 2.0 * std::sin(b) * e);
  auto phi = [&](double S) { return c3 * std::exp(b * (S - 1.0)) + 0.5 * (1.0 + s) * std::exp(-b * S) - std::cos(b * S) + s * std::sin(b * S); };
  const int n = 8000;
  double I = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    I += w * phi(double(k) / n) * phi(double(k) / n);
  }
  I /= 3.0 * n;
  return {b, phi(0.5) * phi(0.5) / I};
}

}  // namespace

TEST_CASE("clamped pulse: small load, CC and UL mid-span = modal superposition of the linear beam", "[dynamics][ul]") {
  // Mondkar & Powell's beam (examples/clamped-pulse.toml): L = 20, E = 30e6, I = bh^3/12,
  // rho A = 2.5e-4 * 0.125; the 640 lb pulse scaled to 0.064 lb (mid-span peak 8.3e-4 in =
  // 7e-3 h: the membrane stiffening, ~ (w/h)^2, is 5e-5).
  const double L = 20.0, EI = 30e6 * 0.125 * 0.125 * 0.125 / 12.0, rhoA = 2.5e-4 * 0.125, P = 0.064, t2 = 2.5e-3;
  // i = 1, 3, 5 from tests/REFERENCES.md; i = 7 ... 39 from the asymptote (2i + 1) pi / 2, whose
  // error ~ 2 e^-b (< 1e-10 for i >= 7) is far below anything checked here.
  std::vector<double> betas = {4.730040744862704, 10.99560783800167, 17.27875965739948};
  for (int i = 7; i <= 39; i += 2) betas.push_back((2 * i + 1) * 3.14159265358979323846 / 2);
  std::vector<ClampedMode> modes;
  for (double b : betas) modes.push_back(clamped_mode(b));
  // Mode-acceleration correction: the static flexibility of the modes left out, from the
  // exact mid-span flexibility L^3 / (192 EI) of the clamped-clamped beam.
  double truncated = 0.0;
  for (const auto& m : modes) truncated += m.mid2 * L * L * L / (std::pow(m.beta, 4) * EI);
  const double residual_flex = L * L * L / (192.0 * EI) - truncated;
  // 20 symmetric modes carry all but ~ 192 sum_{i >= 41 odd} 2 / b_i^4 ~ 1e-5 of it (measured
  // 9.9e-6); the correction treats those modes as quasi-static (error < that share of the peak).
  CHECK(std::abs(residual_flex) < 3e-5 * L * L * L / (192.0 * EI));
  auto w_mid = [&](double t) {
    double w = 0.0;
    for (const auto& m : modes) {
      const double om = m.beta * m.beta * std::sqrt(EI / (rhoA * std::pow(L, 4)));
      const double g = t < t2 ? 1.0 - std::cos(om * t) : std::cos(om * (t - t2)) - std::cos(om * t);
      w += m.mid2 * P * L * L * L / (std::pow(m.beta, 4) * EI) * g;
    }
    return w + residual_flex * P * (t < t2 ? 1.0 : 0.0);
  };
  for (const char* form : {"cgsm", "ul"}) {
    const RunOutcome r = run_ok(example("clamped-pulse", {{"loads.0.force", "[0.0, 0.064]"}, {"mesh.formulation", form}}));
    const auto t = column_values(r, "t"), w = column_values(r, "tip_u2");
    double err = 0.0, pk = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      err = std::max(err, std::abs(w[i] - w_mid(t[i])));
      pk = std::max(pk, std::abs(w_mid(t[i])));
    }
    WARN(form << ": modal superposition vs FE, max |dw| / peak = " << err / pk << " (peak " << pk << " in)");
    // The trapezoidal rule sees the load switched off at t2 as a half impulse over the step
    // that ends there: a first-order error dt / (2 t2) = 1e-3 of the impulse at dt = 5e-6 (the
    // total error falls with dt: 1.35e-3 at dt = 2.5e-6). While the pulse acts the error is
    // the FE mesh error of 20 elements, 3.8e-4 (9e-5 with 40 elements) at any small dt.
    CHECK(err / pk < 2.5e-3);
  }
}

TEST_CASE("damped infinite-duration load: CC settles on the static solution, UL with an offset that shrinks with dt",
          "[dynamics][ul]") {
  const CaseSpec dyn = example("damped-cantilever");
  const RunOutcome r = run_ok(dyn);
  const RunOutcome s = static_of(dyn, 10);
  const auto& last = r.table.rows.back();
  const auto& st = s.table.rows.back();
  REQUIRE(last[0] == 3.0);
  // The co-rotational equilibrium is path independent: the late-time state is the static
  // one to the decay of the transient (measured: the last 0.3 s move the tip by 2e-9 in).
  for (int k = 1; k <= 3; ++k) {
    INFO("component " << k << " dynamic " << last[k] << " static " << st[k]);
    CHECK(std::abs(last[k] - st[k]) < 1e-7);
  }
  // The static answer is the elastica k = 1 (tests/REFERENCES.md: v/L = 0.30172077, u/L = 0.05643324)
  // up to the axial stretch (EA = 7.5e8 lb: + 4.1e-3 in measured, converged in the mesh: 4, 8,
  // 16, 32 elements give 30.17552, 30.17613, 30.17618, 30.17618 in).
  CHECK(std::abs(st[2] - 30.172077) < 6e-3);
  CHECK(std::abs(-st[1] - 5.643324) < 6e-3);

  // UL: the late-time offset from its own static solution (converged in increments, 400)
  // is a path error of the incremental stress update; it must shrink as dt is halved
  // (measured ratio 0.57 for u1 from dt = 1e-3 to 5e-4).
  const RunOutcome su = static_of(example("damped-cantilever", {{"mesh.formulation", "ul"}}), 400);
  const double u1s = su.table.rows.back()[1];
  double off[2];
  int i = 0;
  for (const char* dt : {"1e-3", "5e-4"}) {
    const RunOutcome ru = run_ok(example("damped-cantilever", {{"mesh.formulation", "ul"}, {"analysis.dt", dt}}));
    off[i++] = std::abs(ru.table.rows.back()[1] - u1s);
    // CC vs UL at rest: within the UL 8-element static error + the path error (< 0.1 % of v).
    CHECK(std::abs(ru.table.rows.back()[2] - st[2]) < 1e-3 * st[2]);
  }
  WARN("UL late-time offset in u1 from the UL static solution: " << off[0] << " (dt 1e-3), " << off[1] << " (dt 5e-4)");
  CHECK(off[1] < 0.7 * off[0]);
}

TEST_CASE("cantilever ramp-constant: mean tip deflection = static solution, energy conserved", "[dynamics][ul]") {
  const CaseSpec c = example("cantilever-ramp");
  const RunOutcome r = run_ok(c);
  const RunOutcome s = static_of(c, 20);
  const double v_static = s.table.rows.back()[2];
  // Elastica k = 2 (tests/REFERENCES.md v/L = 0.49345748) to the 4-element CGSM accuracy.
  CHECK(std::abs(v_static / 100.0 - 0.49345748) < 2e-3);
  const auto t = column_values(r, "t"), v = column_values(r, "tip_u2");
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > c.frame().loads[0].history.t1) {
      sum += v[i];
      ++n;
    }
  const double mean = sum / n;
  WARN("mean tip deflection in the constant phase " << mean << " vs static " << v_static);
  // The oscillation (22.7 to 69.2 in) is not symmetric about the static state of this
  // stiffening, nonlinear spring: the mean is 3.6 % below it, converged in dt (47.589,
  // 47.602, 47.605 in at dt = 1e-3, 5e-4, 2.5e-4). 5 % checks the centre, not the shape.
  CHECK(std::abs(mean - v_static) < 0.05 * v_static);
  const double e = energy_error(r);
  WARN("energy balance error " << e);
  // Second order in dt: measured 3.5e-4, 8.4e-5, 2.1e-5 of the work at dt = 1e-3, 5e-4, 2.5e-4.
  CHECK(e < 5e-4);
}

TEST_CASE("damped cantilever ramp-ramp: energy balance with the damper work", "[dynamics][ul]") {
  const RunOutcome r = run_ok(example("damped-cantilever-ramp-ramp"));
  const double e = energy_error(r);
  WARN("energy balance error " << e);
  // Second order in dt: measured 2.8e-4, 7.1e-5 at dt = 1e-3, 5e-4.
  CHECK(e < 5e-4);
  // UL: its strain energy is the energy of the stored stresses (not a potential of its
  // internal force); the balance still converges, measured 1.4e-2, 3.8e-3 at 1e-3, 5e-4.
  const RunOutcome u = run_ok(example("damped-cantilever-ramp-ramp", {{"mesh.formulation", "ul"}, {"analysis.dt", "5e-4"}}));
  const double eu = energy_error(u);
  WARN("UL energy balance error " << eu);
  CHECK(eu < 5e-3);
  // The dampers took most of the work: after 0.4 s of free decay the beam is at rest.
  const auto& last = r.table.rows.back();
  CHECK(std::abs(last[2]) < 1e-3 * peak(column_values(r, "tip_u2")));
}

TEST_CASE("CC and UL agree on every history at a converged dt", "[dynamics][ul]") {
  // dt from the study (docs/examples-dynamics.md): each run within ~0.4 % of its own finest
  // run, except the clamped beam, compared only while the pulse acts (after it the
  // large-amplitude free vibration is sensitive and the histories part, see the doc).
  // UL runs at a quarter of the CC step where it needs more steps; `every` aligns the rows.
  struct Case {
    const char* name;
    const char* dt_cc;
    const char* dt_ul;
    const char* every_ul;
    double t_max, tol;
  };
  const Case cases[] = {
      // UL 20-element mesh error: the forced phase differs by 4.3 % (dt-converged: 4.24, 4.26,
      // 4.34 % at dt = 5e-6, 2.5e-6, 1.25e-6) and by 1.5 % with 40 elements.
      {"clamped-pulse", "2.5e-6", "2.5e-6", "1", 2.5e-3, 0.05},
      // measured 1.0 % between the finest runs of the study
      {"cantilever-ramp", "1.5625e-4", "3.90625e-5", "4", 1e300, 0.02},
      // measured 0.63 %
      {"damped-cantilever-ramp-ramp", "2.5e-4", "2.5e-4", "1", 1e300, 0.01},
      // measured 0.07 - 0.09 % (the UL 8-element static error is 4e-4 of v)
      {"damped-cantilever", "2.5e-4", "2.5e-4", "1", 1e300, 0.002},
  };
  for (const auto& k : cases) {
    const RunOutcome cc = run_ok(example(k.name, {{"analysis.dt", k.dt_cc}, {"output.every", "1"}}));
    const RunOutcome ul =
        run_ok(example(k.name, {{"analysis.dt", k.dt_ul}, {"output.every", k.every_ul}, {"mesh.formulation", "ul"}}));
    const double d = rel_diff(cc, ul, "tip_u2", k.t_max);
    WARN(k.name << ": CC vs UL max |dv| / peak = " << d);
    CHECK(d < k.tol);
  }
}
