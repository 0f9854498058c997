// The four truss examples of dissertation section 2.2.2.4 as built-in case files
// (examples/bathe-pendulum.toml, snap-through.toml, bifurcation-1dof.toml, truss-2dof.toml).
// Every expected value is independent of the code: energy conservation (exact for the
// continuous problem), the elliptic-integral period of the rigid pendulum, the tension
// m (g cos + v^2/l) of a pendulum, and the exact energy barriers of the potentials (2.2.42)
// and (2.2.44) and of the two-DOF truss potential. The figures are lost; the geometries
// (documented in each case file) are: pendulum L = 3.0443 m, m = 6.57 kg (as recalled from
// Crisfield & Shi 1994, not verified), EA = 1e8 N (our choice); snap-through mapped exactly
// onto (2.2.42); bifurcation models L = 10 in, K_s = 100 lb/in, m = 1, A = 1.2 in^2.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "slidebeam/io/case_runner.hpp"

using namespace slidebeam;
using namespace slidebeam::io;

namespace {
CaseSpec example(const char* name) { return load_case_file(std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/" + name + ".toml"); }
enum Col { cT = 0, cU1 = 1, cU2 = 2, cV1 = 4, cV2 = 5, KE = 10, SE = 11, WEXT = 12 };
double min_col(const RunOutcome& r, int c) {
  double m = 1e300;
  for (const auto& row : r.table.rows) m = std::min(m, row[c]);
  return m;
}
double max_col(const RunOutcome& r, int c) {
  double m = -1e300;
  for (const auto& row : r.table.rows) m = std::max(m, row[c]);
  return m;
}
double max_energy_error(const RunOutcome& r) {  // |T + U - W_ext - (T0 + U0)|
  const double e0 = r.table.rows.front()[KE] + r.table.rows.front()[SE];
  double w = 0.0;
  for (const auto& row : r.table.rows) w = std::max(w, std::abs(row[KE] + row[SE] - row[WEXT] - e0));
  return w;
}
double elliptic_K(double k) {  // complete elliptic integral of the first kind, by the AGM
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return M_PI / (2.0 * a);
}
}  // namespace

TEST_CASE("Bathe pendulum: energy, elliptic quarter period, tension; large step and no iteration go wrong", "[dynamics][truss][examples]") {
  const CaseSpec c = example("bathe-pendulum");
  const double L = 3.0443, m = 6.57, g = 9.81, EA = 1.0e8;
  REQUIRE(c.frame().dyn.trusses.size() == 1);
  REQUIRE(c.frame().dyn.trusses[0].E * c.frame().dyn.trusses[0].A == EA);
  const RunOutcome r = run_case(c);  // dt = 0.01 s, full Newton, tight tolerance
  INFO(r.message);
  REQUIRE(r.completed);
  const double mgL = m * g * L;
  const double err = max_energy_error(r);
  WARN("pendulum dt = 0.01: max energy error " << err << " J of mgL = " << mgL << " J");
  CHECK(err < 1e-3 * mgL);               // measured 0.047 J = 2.4e-4 mgL
  CHECK(max_col(r, cU2) < 1e-6 * L);      // released at rest at y = 0: can never rise above the pivot

  // Quarter period: first passage under the pivot (x = L + u1 = 0), against the rigid
  // pendulum released at 90 degrees, T/4 = sqrt(L/g) K(sin 45 deg) (the stretch is ~2e-6).
  const double Tq = std::sqrt(L / g) * elliptic_K(std::sqrt(0.5));
  double tq = -1.0, N_fe = 0.0, N_ex = 0.0;
  for (std::size_t i = 1; i < r.table.rows.size(); ++i) {
    const auto &a = r.table.rows[i - 1], &b = r.table.rows[i];
    if (L + a[cU1] > 0 && L + b[cU1] <= 0) {
      const double s = (L + a[cU1]) / (a[cU1] - b[cU1]);
      tq = a[cT] + s * (b[cT] - a[cT]);
      // Tension at the bottom from the FE stretch (Green strain, N = EA eps l/L) vs
      // m (g + v^2/l): the quasi-static radial balance (axial mode 2.8 ms << swing).
      const double x = L + b[cU1], y = b[cU2], l = std::hypot(x, y);
      const double eps = (l * l - L * L) / (2 * L * L);
      N_fe = EA * eps * l / L;
      const double v2 = b[cV1] * b[cV1] + b[cV2] * b[cV2];
      N_ex = m * (g * (-y / l) + v2 / l);
      break;
    }
  }
  WARN("quarter period " << tq << " s, rigid elliptic " << Tq << " s; bottom tension FE " << N_fe << " N, m(g + v^2/l) " << N_ex << " N");
  CHECK(std::abs(tq - Tq) < 2e-3 * Tq);
  CHECK(std::abs(N_fe - N_ex) < 0.02 * N_ex);  // ~3 m g: the exact rigid value at the bottom

  SECTION("dt = 0.05 s: the solution converges to a wrong path (energy no longer conserved)") {
    CaseSpec big = c;
    big.frame().dyn.settings.dt = 0.05;
    const RunOutcome rb = run_case(big);
    const double eb = max_energy_error(rb);
    WARN("dt = 0.05: completed " << rb.completed << ", max energy error " << eb << " J, max u2 " << max_col(rb, cU2) << " m; " << rb.message);
    // Measured: energy error grows to ~2.7e3 J, the mass rises 0.5 m above the pivot
    // (impossible), and Newton fails at t = 8.5 s.
    CHECK((!rb.completed || eb > 0.05 * mgL));
    CHECK(max_col(rb, cU2) > 0.01 * L);
  }
  SECTION("no iteration (one Newton correction per step): the swing decays, energy is lost") {
    CaseSpec one = c;
    one.frame().dyn.settings.newton.max_iterations = 1;
    one.frame().dyn.settings.newton.energy_tolerance = 1.0;    // the first correction is accepted
    one.frame().dyn.settings.newton.residual_tolerance = 100;  // (not huge: see the docs on the equilibrium shortcut)
    const RunOutcome r1 = run_case(one);
    REQUIRE(r1.completed);
    const double e1 = max_energy_error(r1);
    WARN("no iteration: max energy error " << e1 << " J of mgL " << mgL);
    CHECK(e1 > 0.3 * mgL);             // measured 181 J = 0.92 mgL
    CHECK(min_col(r1, cU1) > -1.9 * L);  // never reaches the opposite horizontal (x = -L)
  }
}

namespace {
// (2.2.42) with P = 0 and the mass Y = u2 / Y0 (Y0 = 1, L^3/EA = 1).
double snap_Pi(double Y, double K) { return 0.5 * (Y * Y + Y * Y * Y + 0.25 * Y * Y * Y * Y) + 0.5 * K * Y * Y; }
RunOutcome snap_run(double K, double T0, double t_end = 30.0) {
  CaseSpec c = example("snap-through");
  REQUIRE(c.frame().dyn.springs.size() == 1);
  c.frame().dyn.springs[0].stiffness = K;
  REQUIRE(c.frame().dyn.initial_velocity.size() == 1);
  c.frame().dyn.initial_velocity[0].value = -std::sqrt(2.0 * T0);
  c.frame().dyn.settings.t_end = t_end;
  return run_case(c);
}
}  // namespace

TEST_CASE("snap-through truss: FE potential is (2.2.42); escape thresholds are the exact barriers", "[dynamics][truss][examples]") {
  // The FE model reproduces (2.2.42) exactly (mapping in examples/snap-through.toml); the
  // barriers are Pi at the unstable (K = 0) and neutral (K = 0.125) equilibria.
  SECTION("K = 0: critical kinetic energy Pi(B) = Pi(-1) = 0.125") {
    const double Eb = snap_Pi(-1.0, 0.0);
    REQUIRE(Eb == 0.125);
    const RunOutcome lo = snap_run(0.0, 0.98 * Eb), hi = snap_run(0.0, 1.02 * Eb);
    REQUIRE(lo.completed);
    REQUIRE(hi.completed);
    WARN("K = 0: min Y at 0.98 barrier " << min_col(lo, cU2) << ", at 1.02 barrier " << min_col(hi, cU2));
    CHECK(min_col(lo, cU2) > -1.0);  // stays in the well of A
    CHECK(min_col(hi, cU2) < -2.0);  // passes B and C (Y = -2)
    CHECK(max_energy_error(hi) < 1e-4 * Eb);
  }
  SECTION("K = 0.125: critical kinetic energy Pi(D) = Pi(-1.5) = 0.2109375 (neutral point)") {
    const double Eb = snap_Pi(-1.5, 0.125);
    REQUIRE(std::abs(Eb - 0.2109375) < 1e-15);
    const RunOutcome lo = snap_run(0.125, 0.98 * Eb), hi = snap_run(0.125, 1.02 * Eb);
    REQUIRE(lo.completed);
    REQUIRE(hi.completed);
    WARN("K = 0.125: min Y at 0.98 barrier " << min_col(lo, cU2) << ", at 1.02 barrier " << min_col(hi, cU2));
    CHECK(min_col(lo, cU2) > -1.5);
    CHECK(min_col(hi, cU2) < -1.5);
  }
  SECTION("K = 0.5: always bounded; turning points are the exact roots of Pi(Y) = T0") {
    for (double T0 : {0.5, 5.0}) {
      const RunOutcome r = snap_run(0.5, T0, 15.0);
      REQUIRE(r.completed);
      auto root = [&](double lo, double hi) {  // Pi - T0 changes sign once on [lo, hi] (monotone branch)
        for (int i = 0; i < 200; ++i) {
          const double mid = 0.5 * (lo + hi);
          ((snap_Pi(mid, 0.5) - T0) * (snap_Pi(lo, 0.5) - T0) > 0 ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
      };
      const double ymin = root(-20.0, 0.0), ymax = root(0.0, 20.0);
      WARN("K = 0.5, T0 = " << T0 << ": FE Y in [" << min_col(r, cU2) << ", " << max_col(r, cU2) << "], exact [" << ymin << ", " << ymax << "]");
      CHECK(std::abs(min_col(r, cU2) - ymin) < 2e-3 * (1 + std::abs(ymin)));
      CHECK(std::abs(max_col(r, cU2) - ymax) < 2e-3 * (1 + std::abs(ymax)));
    }
  }
}

TEST_CASE("one-d.o.f. bifurcation: critical kinetic energy 1.0 of (2.2.44)", "[dynamics][truss][examples]") {
  // T_bar = 2T/(K_s L^2) = m v^2/(K_s L^2); critical 1.0 -> v = L sqrt(K_s/m) = 100 in/s
  // (the exact saddle with the axial flexibility: 100 sqrt(1 - K_s L/EA) = 99.9917 in/s).
  const double L = 10.0, vc = 100.0;
  for (double f : {0.98, 1.02}) {
    CaseSpec c = example("bifurcation-1dof");
    c.frame().dyn.initial_velocity[0].value = f * vc;
    const RunOutcome r = run_case(c);
    INFO(r.message);
    REQUIRE(r.completed);
    const double ymin = L + min_col(r, cU2);
    WARN("1-dof, v = " << f * vc << " in/s: min tip y " << ymin << " in");
    if (f < 1) {
      CHECK(ymin > 0.0);  // oscillates about the y axis
    } else {
      CHECK(ymin < 0.0);  // passes the horizontal ...
      double x_at_cross = 0.0;
      for (const auto& row : r.table.rows)
        if (L + row[cU2] < 0) { x_at_cross = row[cU1]; break; }
      CHECK(x_at_cross > 0.0);  // ... on the side of the positive initial velocity
    }
  }
}

TEST_CASE("two-d.o.f. truss: 70 in/s bounded, exact barrier 91.287 in/s, generalized-alpha at dt = 0.1", "[dynamics][truss][examples]") {
  const double L = 10.0, Ks = 100.0, EA = 5e3 * 1.2, m = 1.0;
  // Saddle of U = EA/(8 L^3)(r^2 - L^2)^2 + Ks x^2/2: y = 0, x^2 = L^2 (1 - 2 Ks L/EA),
  // energy (Ks L^2/2)(1 - Ks L/EA). Below it the mass cannot reach y = 0 (exact).
  const double vb = std::sqrt(Ks * L * L * (1 - Ks * L / EA) / m);
  CHECK(std::abs(vb - 100.0 * std::sqrt(5.0 / 6.0)) < 1e-12);
  WARN("two-dof exact barrier velocity " << vb << " in/s (dissertation: 91.269)");
  CHECK(std::abs(vb - 91.269) < 0.03);  // tests/REFERENCES.md; this geometry misses it by 0.02 %

  const CaseSpec c = example("truss-2dof");
  const RunOutcome r = run_case(c);  // 70 in/s, Newmark, dt = 0.01
  REQUIRE(r.completed);
  WARN("70 in/s dt = 0.01: min tip y " << L + min_col(r, cU2) << ", energy error " << max_energy_error(r) << " of " << 0.5 * 70 * 70);
  CHECK(L + min_col(r, cU2) > 0.0);
  CHECK(max_energy_error(r) < 0.02 * 0.5 * m * 70 * 70);

  SECTION("91.0 in/s (below the exact barrier) stays; 100 in/s escapes") {
    for (double v : {91.0, 100.0}) {
      CaseSpec k = c;
      k.frame().dyn.initial_velocity[0].value = v;
      k.frame().dyn.settings.dt = 0.002;
      k.frame().dyn.settings.t_end = 8.0;
      const RunOutcome rk = run_case(k);
      REQUIRE(rk.completed);
      WARN("v = " << v << ": min tip y " << L + min_col(rk, cU2));
      if (v < vb) CHECK(L + min_col(rk, cU2) > 0.0);
      else CHECK(L + min_col(rk, cU2) < 0.0);
    }
  }
  SECTION("generalized-alpha (rho_inf = 0.85) at dt = 0.1 does not escape") {
    CaseSpec k = c;
    k.frame().dyn.settings.dt = 0.1;
    k.frame().dyn.settings.t_end = 40.0;
    k.frame().dyn.settings.scheme = TimeScheme::GeneralizedAlpha;
    k.frame().dyn.settings.rho_inf = 0.85;
    // Its first step overshoots: 179 J (6.8 % of the energy scale) created at t = 0.1 s, more
    // than the default energy balance check allows (docs/integrators.md); warned, not stopped.
    k.frame().dyn.balance.action = BalanceAction::Warn;
    const RunOutcome rk = run_case(k);
    REQUIRE(rk.completed);
    REQUIRE(rk.warnings.size() == 1);
    CHECK_THAT(rk.warnings[0], Catch::StartsWith("energy balance violated at t = 0.1 s"));
    CHECK(L + min_col(rk, cU2) > 0.0);
  }
}
