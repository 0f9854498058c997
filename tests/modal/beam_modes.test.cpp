// Stable beam modes (4.1.30)-(4.1.31), (4.2.22)-(4.2.23).
// References: eigenvalues from tests/REFERENCES.md (roots of the characteristic equations);
// mode values and derivatives from mpmath at 50 digits of the textbook formula
// (tools/derive/galerkin_reference_values.py prints them); exact properties (boundary
// conditions, phi'''' = beta^4 phi, |phi(1)| = 2 for the normalized cantilever modes).
#include <catch2/catch.hpp>

#include <cmath>

#include "slidebeam/modal/beam_modes.hpp"

using namespace slidebeam;

TEST_CASE("beam eigenvalues are the roots of the characteristic equations", "[modal][modes]") {
  // tests/REFERENCES.md "Free vibration" table
  const double cant[5] = {1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547, 14.13716839104647};
  const double cc[5] = {4.730040744862704, 7.853204624095838, 10.99560783800167, 14.13716549125746, 17.27875965739948};
  for (int i = 0; i < 5; ++i) {
    CHECK(beam_eigenvalue(BeamSupport::Cantilever, i + 1) == Approx(cant[i]).epsilon(1e-14));
    CHECK(beam_eigenvalue(BeamSupport::ClampedClamped, i + 1) == Approx(cc[i]).epsilon(1e-14));
  }
  // mpmath, 20 digits: cantilever beta_20 = 61.261056745000968150, clamped beta_20 = 64.402649398590761388
  CHECK(beam_eigenvalue(BeamSupport::Cantilever, 20) == Approx(61.261056745000968150).epsilon(1e-15));
  CHECK(beam_eigenvalue(BeamSupport::ClampedClamped, 20) == Approx(64.402649398590761388).epsilon(1e-15));
  CHECK_THROWS_AS(beam_eigenvalue(BeamSupport::Cantilever, 0), InputError);
  CHECK_THROWS_AS(BeamModes(BeamSupport::Cantilever, 0), InputError);
}

TEST_CASE("stable mode evaluation matches 50-digit mpmath values up to the 20th mode", "[modal][modes]") {
  struct Ref {
    int mode;
    double d0, d1, d3, d5;
  };
  // phi, phi', phi''', phi^(5) at S = 0.7 (mpmath, 50 digits, textbook formula)
  const Ref cant[] = {{1, -1.1817525961565883983, -2.6532235013773022149, 5.8916642679716527049, -32.800113021408914002},
                      {4, -0.79478123241572553103, -12.16942649415198556, 1570.7112814089918783, -177883.8330315730497},
                      {10, -1.3448677459495044576, -13.038941784597088531, 11621.073592455973615, -10345137.282985427202},
                      {20, 1.3449970343606533516, 26.772064111354555459, -100473.33169958684178, 377068099.97148093296}};
  const Ref cc[] = {{1, 1.0959998785043307475, -4.4149375804320315445, 141.88544040367511416, -2209.958381201522669},
                    {4, 0.42267605816263992748, -19.218618294683083928, 3759.415520823874084, -767664.62633026885954},
                    {10, -0.43706639928854937302, -44.368705786517419054, 48275.032236327513862, -52533150.603601265966},
                    {20, 0.43701602038358824385, 86.62137151236571211, -359279.57303208390583, 1490184324.9976498904}};
  const BeamModes mc(BeamSupport::Cantilever, 20), mk(BeamSupport::ClampedClamped, 20);
  for (int set = 0; set < 2; ++set) {
    const BeamModes& m = set == 0 ? mc : mk;
    for (const Ref& r : set == 0 ? cant : cc) {
      const int i = r.mode - 1;
      const double b = m.beta(i);
      // relative to the derivative's scale beta^k (the values themselves may be small)
      CHECK(std::abs(m.value(i, 0, 0.7) - r.d0) <= 5e-14);
      CHECK(std::abs(m.value(i, 1, 0.7) - r.d1) <= 5e-14 * b);
      CHECK(std::abs(m.value(i, 3, 0.7) - r.d3) <= 5e-14 * b * b * b);
      CHECK(std::abs(m.value(i, 5, 0.7) - r.d5) <= 5e-14 * std::pow(b, 5));
    }
  }
  // The textbook formula loses the digits the stable form keeps: at mode 20 its error is O(1).
  CHECK(std::abs(mc.value_textbook(19, 0.7) - 1.3449970343606533516) > 1e-3);
}

TEST_CASE("modes satisfy their boundary conditions and phi'''' = beta^4 phi", "[modal][modes]") {
  for (auto sup : {BeamSupport::Cantilever, BeamSupport::ClampedClamped}) {
    const BeamModes m(sup, 25);
    for (int i = 0; i < 25; ++i) {
      const double b = m.beta(i);
      CHECK(std::abs(m.value(i, 0, 0.0)) <= 1e-13);
      CHECK(std::abs(m.value(i, 1, 0.0)) <= 1e-13 * b);
      if (sup == BeamSupport::Cantilever) {
        CHECK(std::abs(m.value(i, 2, 1.0)) <= 1e-13 * b * b);
        CHECK(std::abs(m.value(i, 3, 1.0)) <= 1e-13 * b * b * b);
        CHECK(std::abs(std::abs(m.value(i, 0, 1.0)) - 2.0) <= 1e-13);  // normalized cantilever modes: |phi(1)| = 2
      } else {
        CHECK(std::abs(m.value(i, 0, 1.0)) <= 1e-13);
        CHECK(std::abs(m.value(i, 1, 1.0)) <= 1e-13 * b);
      }
      for (double S : {0.13, 0.5, 0.91}) CHECK(m.value(i, 4, S) == Approx(std::pow(b, 4) * m.value(i, 0, S)).margin(1e-12 * std::pow(b, 4)));
    }
  }
}
