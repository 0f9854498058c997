// [initial] mode = k, amplitude = a: a sliding run that starts in a mode shape of the beam
// frozen at its initial length. Expected values: the Euler-Bernoulli frequencies
// omega_k = beta_k^2 sqrt(EI / (rho A L^4)) with beta_k of the cantilever (1.875104068711961,
// 4.694091132974175) and the clamped-clamped beam (4.730040744862704) (tests/REFERENCES.md).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "slidebeam/io/case_runner.hpp"
#include "support/reference_strip.hpp"

using namespace slidebeam;
using namespace slidebeam::io;
using namespace slidebeam::test;

namespace {

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

std::string frozen_case(int mode, double amplitude, double dt, double t_end, const std::string& far_end) {
  return "[beam]\nE = 68.96e9\nA = 4.3434e-5\nI = 1.059e-11\nrho = 3144.3858\n[motion]\nkind = \"constant\"\nL0 = 0.5\n"
         "[sliding]\nelements = 16\nfar_end = \"" + far_end + "\"\n[damping]\nkind = \"none\"\n[initial]\nmode = " + std::to_string(mode) +
         "\namplitude = " + num(amplitude) + "\n[analysis]\ndt = " + num(dt) + "\nt_end = " + num(t_end) + "\n";
}

/// Mean period from the upward zero crossings of a column (linear interpolation).
double period_of(const RunOutcome& r, const char* column) {
  const int ct = r.table.column("t"), cw = r.table.column(column);
  std::vector<double> up;
  for (std::size_t i = 1; i < r.table.rows.size(); ++i) {
    const double w0 = r.table.rows[i - 1][cw], w1 = r.table.rows[i][cw];
    if (w0 < 0.0 && w1 >= 0.0) {
      const double t0 = r.table.rows[i - 1][ct], t1 = r.table.rows[i][ct];
      up.push_back(t0 + (t1 - t0) * (-w0) / (w1 - w0));
    }
  }
  REQUIRE(up.size() >= 3);
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

}  // namespace

TEST_CASE("initial mode: a frozen beam started in mode k vibrates at that mode's frequency", "[sliding][initial]") {
  // Amplitude 1e-6 L (linear). 2000 steps per period: the trapezoidal rule lengthens the
  // period by (omega h)^2/12 = 8e-7, the 16-element FE shortens it (a stiffer discrete
  // beam). Measured period error: +6.9e-7 (cantilever 1), -4.3e-6 (cantilever 2), -4.5e-6
  // (clamped-clamped 1), so 2e-5.
  struct Case {
    int mode;
    double beta;
    const char* far_end;
    const char* column;
  };
  for (const Case& k : {Case{1, 1.875104068711961, "free", "tip_deflection"}, Case{2, 4.694091132974175, "free", "tip_deflection"},
                        Case{1, 4.730040744862704, "clamped", "tip_deflection"}}) {
    INFO("mode " << k.mode << ", far end " << k.far_end);
    const double omega = k.beta * k.beta * std::sqrt(kE * kI / (kRho * kA * std::pow(kStripL0, 4))), T = 2.0 * M_PI / omega;
    const RunOutcome r = run_case(parse_case(frozen_case(k.mode, 5e-7, T / 2000.0, 4.3 * T, k.far_end)));
    INFO(r.message);
    REQUIRE(r.completed);
    if (std::string(k.far_end) == "free") CHECK(r.table.rows[0][r.table.column("tip_deflection")] == Approx(5e-7).epsilon(1e-14));
    const double period = period_of(r, k.column);
    INFO("period " << period << " s against " << T << " s");
    CHECK(period == Approx(T).epsilon(2e-5));
  }
}

TEST_CASE("initial mode: bad keys name the field", "[sliding][initial]") {
  const std::string ok = frozen_case(1, 1e-3, 1e-3, 0.01, "free");
  auto field_of = [](const std::string& text) {
    try {
      (void)parse_case(text);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string();
  };
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  CHECK(field_of(ok).empty());
  CHECK(field_of(with("mode = 1", "mode = 17")) == "initial.mode");  // 16 elements
  CHECK(field_of(with("mode = 1", "mode = 0")) == "initial.mode");
  CHECK(field_of(with("amplitude = 0.001", "amplitude = 0.0")) == "initial.amplitude");
  CHECK(field_of(with("amplitude = 0.001", "amplitude = 0.6")) == "initial.amplitude");  // beyond L0
  CHECK(field_of(with("mode = 1", "mode = 1\ntip_deflection = 0.01")) == "initial");
}
