// Tests of the independent elastica reference solver (tests/reference/elastica.hpp). No FE code:
// the shooting solver is checked against closed-form elliptic-integral solutions (Mattiasson 1981;
// Timoshenko & Gere 1961), linear beam(-column) theory and first integrals of the equilibrium ODE.
// High-precision reference constants below were computed with 30-40 significant digits (mpmath)
// from the same closed-form expressions.
#include "reference/elastica.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

namespace ref = slidebeam::reference;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

/// Mattiasson's (1981) elliptic-integral solution for a cantilever under a transverse dead tip load
/// k = P L^2 / EI, independent of the shooting solver. From theta'' = -k cos(theta), theta'(1) = 0:
/// theta'^2 = 2k (sin theta_tip - sin theta). Substituting 1 + sin(theta) = 2 m sin^2(phi) with
/// m = p^2 = (1 + sin theta_tip)/2 (phi runs from phi0, sin(phi0) = 1/sqrt(2m), to pi/2):
///   sqrt(k) = K(p) - F(phi0|p),   y = 1 - 2 [E(p) - E(phi0|p)] / sqrt(k),   x = sqrt(2 sin(theta_tip)/k).
/// The unknown is beta = pi/2 - theta_tip, so that the complementary modulus
/// pc = sqrt(1 - m) = sin(beta/2) and p = cos(beta/2) keep full precision as theta_tip -> pi/2.
ref::ElasticaTip transverse_exact(double k) {
  const double sk = std::sqrt(k);
  struct Pieces {
    double K, E, F0, E0;
  };
  auto pieces = [](double beta) {
    const double p = std::cos(0.5 * beta), pc = std::sin(0.5 * beta);
    const auto ke = ref::detail::complete_elliptic_agm(p, pc);
    const double phi0 = std::asin(1.0 / (std::sqrt(2.0) * p));
    return Pieces{ke.K, ke.K * ke.E_over_K, ref::elliptic_f(phi0, p), ref::elliptic_e(phi0, p)};
  };
  // h(beta) = K - F(phi0) - sqrt(k) decreases from +inf (beta -> 0) to -sqrt(k) (beta = pi/2).
  double lo = 0.0, hi = 0.5 * kPi;
  for (int i = 0; i < 200 && hi - lo > 1e-17; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Pieces q = pieces(mid);
    (q.K - q.F0 - sk > 0.0 ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  const Pieces q = pieces(beta);
  return {std::sqrt(2.0 * std::cos(beta) / k), 1.0 - 2.0 * (q.E - q.E0) / sk, 0.5 * kPi - beta};
}

/// Residual of Mattiasson's implicit equation sqrt(k) = K(m) - F(phi0|m) at a given tip rotation.
double mattiasson_residual(double k, double theta_tip) {
  const double m = 0.5 * (1.0 + std::sin(theta_tip));
  const double p = std::sqrt(m);
  const double phi0 = std::asin(1.0 / std::sqrt(2.0 * m));
  return ref::elliptic_k(p) - ref::elliptic_f(phi0, p) - std::sqrt(k);
}

}  // namespace

TEST_CASE("elliptic integrals (AGM, Carlson) match high-precision values", "[reference][elastica]") {
  struct Complete {
    double p, K, E;
  };
  const Complete complete[] = {
      {0.29999999999999999, 1.6080486199305127984, 1.5348334649232490444},
      {0.69999999999999996, 1.845693998374723466, 1.3556611355719554954},
      {0.98999999999999999, 3.3566005233611919425, 1.0284758090288040219},
      {0.99999899999999997, 7.9474797735479670327, 1.0000074474777243921},
  };
  for (const auto& c : complete) {
    CAPTURE(c.p);
    CHECK_THAT(ref::elliptic_k(c.p), WithinRel(c.K, 1e-14));
    CHECK_THAT(ref::elliptic_e(c.p), WithinRel(c.E, 1e-14));
    CHECK_THAT(ref::elliptic_k(-c.p), WithinRel(c.K, 1e-14));  // even in p
  }
  CHECK(ref::elliptic_k(0.0) == Approx(kPi / 2).epsilon(1e-15));
  CHECK(ref::elliptic_e(0.0) == Approx(kPi / 2).epsilon(1e-15));
  CHECK(ref::elliptic_e(1.0) == 1.0);

  struct Incomplete {
    double phi, p, F, E;
  };
  const Incomplete incomplete[] = {
      {0.40000000000000002, 0.29999999999999999, 0.40093555561516649879, 0.39906832517132151485},
      {1.2, 0.90000000000000002, 1.4952054317574197215, 0.99580326334732984256},
      {-1.8300000000000001, 0.98640000000000005, -4.4511590280373908965, -1.0926838944897252222},
      {2.5, 0.5, 2.7193320071060864362, 2.3036092459599243326},
      {7.0, 0.80000000000000004, 8.7389623207503466023, 5.7850790134910589867},
  };
  for (const auto& c : incomplete) {
    CAPTURE(c.phi, c.p);
    CHECK_THAT(ref::elliptic_f(c.phi, c.p), WithinRel(c.F, 1e-14));
    CHECK_THAT(ref::elliptic_e(c.phi, c.p), WithinRel(c.E, 1e-14));
  }
  CHECK_THAT(ref::elliptic_f(0.5 * kPi, 0.7), WithinRel(ref::elliptic_k(0.7), 1e-15));
  CHECK_THAT(ref::elliptic_e(0.5 * kPi, 0.7), WithinRel(ref::elliptic_e(0.7), 1e-15));

  CHECK_THROWS_AS(ref::elliptic_k(1.0), std::invalid_argument);
  CHECK_THROWS_AS(ref::elliptic_e(1.5), std::invalid_argument);
  CHECK_THROWS_AS(ref::elliptic_f(NAN, 0.5), std::invalid_argument);
}

TEST_CASE("dead transverse tip load reproduces Mattiasson's table", "[reference][elastica]") {
  // Mattiasson (1981), Table I, cantilever with a transverse end load, recomputed to 8 decimals from
  // the elliptic-integral solution: v/L (deflection along the load), u/L = 1 - x (shortening), theta.
  // NOTE: the table as quoted is not uniformly rounded - some entries are truncated in the 8th
  // decimal (k = 5 theta: true 1.2153681176..; k = 10 u: 0.5549955977..., theta: 1.4302855388...),
  // so agreement with the table is required to one unit in the 8th decimal (1e-8); the
  // 16-digit values (mpmath, 40 digits, same elliptic solution) are then required to 1e-12.
  struct Row {
    double k, v8, u8, theta8, v, u, theta;
  };
  const Row rows[] = {
      {1.0, 0.30172077, 0.05643324, 0.46135195,  //
       0.3017207737998135, 0.05643323628337688, 0.461351949711879},
      {2.0, 0.49345748, 0.16064172, 0.78174983,  //
       0.4934574803967118, 0.1606417208251672, 0.781749831556543},
      {5.0, 0.71379152, 0.38762836, 1.21536811,  //
       0.7137915236119127, 0.3876283607244299, 1.215368117611681},
      {10.0, 0.81060902, 0.55499559, 1.43028553,  //
       0.8106090248802965, 0.5549955977537513, 1.430285538803858},
  };
  for (const Row& r : rows) {
    CAPTURE(r.k);
    const ref::ElasticaTip tip = ref::cantilever_dead_tip_load(0.0, r.k);
    CHECK_THAT(tip.y, WithinAbs(r.v8, 1e-8));
    CHECK_THAT(1.0 - tip.x, WithinAbs(r.u8, 1e-8));
    CHECK_THAT(tip.theta, WithinAbs(r.theta8, 1e-8));
    CHECK_THAT(tip.y, WithinAbs(r.v, 1e-12));
    CHECK_THAT(1.0 - tip.x, WithinAbs(r.u, 1e-12));
    CHECK_THAT(tip.theta, WithinAbs(r.theta, 1e-12));
    // The table's implicit equation for the tip rotation, and the closed form x = sqrt(2 sin/k).
    CHECK(std::abs(mattiasson_residual(r.k, tip.theta)) < 1e-11);
    CHECK_THAT(tip.x, WithinAbs(std::sqrt(2.0 * std::sin(tip.theta) / r.k), 1e-12));
  }
}

TEST_CASE("dead transverse tip load agrees with the elliptic solution up to large loads",
          "[reference][elastica]") {
  CHECK_THAT(transverse_exact(1.0).y, WithinAbs(0.3017207737998135, 1e-13));  // helper sanity
  for (double k : {0.1, 0.5, 3.0, 7.5, 15.0, 20.0, 50.0, 100.0}) {
    CAPTURE(k);
    const ref::ElasticaTip a = ref::cantilever_dead_tip_load(0.0, k);
    const ref::ElasticaTip b = transverse_exact(k);
    CHECK_THAT(a.x, WithinAbs(b.x, 1e-12));
    CHECK_THAT(a.y, WithinAbs(b.y, 1e-12));
    CHECK_THAT(a.theta, WithinAbs(b.theta, 1e-12));
  }
  // Very large load: the tip rotation is within 1e-13 of pi/2 (80-digit reference values).
  const ref::ElasticaTip big = ref::cantilever_dead_tip_load(0.0, 1000.0);
  CHECK_THAT(big.y, WithinAbs(0.98147580634662821, 1e-13));
  CHECK_THAT(1.0 - big.x, WithinAbs(0.95527864045000421, 1e-13));
  CHECK_THAT(0.5 * kPi - big.theta, WithinAbs(6.1195138365287605e-14, 1e-15));
  // Mirror symmetry: a downward load gives the mirrored configuration.
  const ref::ElasticaTip up = ref::cantilever_dead_tip_load(0.0, 4.0);
  const ref::ElasticaTip down = ref::cantilever_dead_tip_load(0.0, -4.0);
  CHECK(down.x == up.x);
  CHECK(down.y == -up.y);
  CHECK(down.theta == -up.theta);
}

TEST_CASE("inclined dead loads satisfy the first integrals of the elastica", "[reference][elastica]") {
  // Independent consistency check for general load directions, using only the returned tip state.
  // Clamp moment from statics: M(0) = x fy - y fx; from the first integral of
  // theta'' = fx sin - fy cos with theta'(1) = 0: M(0)^2 = 2 [fx (cos theta_tip - 1) + fy sin theta_tip].
  // Plus the primary-branch bound: theta_tip lies between 0 and the load direction atan2(fy, fx).
  const double loads[][2] = {{3.0, 4.0}, {-3.0, 4.0}, {-8.0, 1.0}, {-30.0, 2.0}, {20.0, -5.0},
                             {0.5, 0.01}, {-60.0, -0.5}, {-1.0, 25.0}};
  for (const auto& f : loads) {
    const double fx = f[0], fy = f[1];
    CAPTURE(fx, fy);
    const ref::ElasticaTip t = ref::cantilever_dead_tip_load(fx, fy);
    const double m0 = t.x * fy - t.y * fx;
    const double rhs = 2.0 * (fx * (std::cos(t.theta) - 1.0) + fy * std::sin(t.theta));
    CHECK_THAT(m0 * m0, WithinAbs(rhs, 1e-11 * (1.0 + std::abs(rhs))));
    CHECK(m0 * fy >= 0.0);  // bends towards the load
    const double alpha = std::atan2(fy, fx);
    CHECK(t.theta * alpha > 0.0);
    CHECK(std::abs(t.theta) < std::abs(alpha));
  }
}

TEST_CASE("perturbed compression follows the exact post-buckled branch", "[reference][elastica]") {
  // A tiny transverse load fy = eps * k selects the branch deflected towards +y. The imperfect
  // solution differs from the perfect one (eps = 0) by O(eps): the buckled state is an isolated
  // solution for k > pi^2/4, so by the implicit-function theorem the shift is C(k) eps with C(k) of
  // order 1 for k >= 3 (measured |d theta_tip / d eps| ~ 2 at k = 3, ~0.4-1 for k = 5..60) and
  // growing like 1/(k - pi^2/4) towards the Euler load, where the response becomes ~eps^(1/3).
  // With eps = 1e-9 the shift is ~1e-9, far inside the 1e-6 tolerance.
  for (double k : {3.0, 5.0, 10.0, 30.0, 60.0}) {  // 30, 60 > 9 pi^2/4: higher modes also exist
    CAPTURE(k);
    const ref::ElasticaTip exact = ref::cantilever_axial_postbuckling_exact(k);
    const ref::ElasticaTip shot = ref::cantilever_dead_tip_load(-k, 1e-9 * k);
    CHECK_THAT(shot.x, WithinAbs(exact.x, 1e-6));
    CHECK_THAT(shot.y, WithinAbs(exact.y, 1e-6));
    CHECK_THAT(shot.theta, WithinAbs(exact.theta, 1e-6));
    CHECK(shot.y > 0.0);
    // Removing the O(eps) term by Richardson extrapolation, 2 f(eps) - f(2 eps) = f(0) + O(eps^2),
    // checks shooting and closed form against each other to near round-off.
    const ref::ElasticaTip s1 = ref::cantilever_dead_tip_load(-k, 1e-7 * k);
    const ref::ElasticaTip s2 = ref::cantilever_dead_tip_load(-k, 2e-7 * k);
    CHECK_THAT(2.0 * s1.x - s2.x, WithinAbs(exact.x, 1e-11));
    CHECK_THAT(2.0 * s1.y - s2.y, WithinAbs(exact.y, 1e-11));
    CHECK_THAT(2.0 * s1.theta - s2.theta, WithinAbs(exact.theta, 1e-11));
    // A perturbation of the other sign selects the mirrored branch.
    const ref::ElasticaTip mirrored = ref::cantilever_dead_tip_load(-k, -1e-9 * k);
    CHECK_THAT(mirrored.y, WithinAbs(-exact.y, 1e-6));
    CHECK_THAT(mirrored.theta, WithinAbs(-exact.theta, 1e-6));
  }
  // Closed form against 40-digit values of the same elliptic solution (Timoshenko & Gere 1961).
  struct Row {
    double k, x, y, theta;
  };
  const Row rows[] = {
      {2.6, 0.8986594809001191, 0.3922775285127751, 0.6435780334966176},
      {3.0, 0.6531780573992787, 0.6636293494490895, 1.224523605457117},
      {5.0, 0.05978447904560132, 0.795217245870607, 2.190662418589972},
      {10.0, -0.3425503545188661, 0.6230221778802661, 2.795729453550626},
      {60.0, -0.7417983107298551, 0.2581985033909635, 3.138132767473371},
  };
  for (const Row& r : rows) {
    CAPTURE(r.k);
    const ref::ElasticaTip e = ref::cantilever_axial_postbuckling_exact(r.k);
    CHECK_THAT(e.x, WithinAbs(r.x, 1e-14));
    CHECK_THAT(e.y, WithinAbs(r.y, 1e-14));
    CHECK_THAT(e.theta, WithinAbs(r.theta, 1e-14));
    // Defining relations: sqrt(k) = K(sin(theta/2)), y = 2 sin(theta/2) / sqrt(k). (K from the
    // modulus and its complement cos(theta/2): 1 - sin^2 would lose digits as theta -> pi.)
    const double K = ref::detail::complete_elliptic_agm(std::sin(0.5 * e.theta), std::cos(0.5 * e.theta)).K;
    CHECK_THAT(K, WithinRel(std::sqrt(r.k), 1e-14));
    CHECK_THAT(e.y, WithinAbs(2.0 * std::sin(0.5 * e.theta) / std::sqrt(r.k), 1e-15));
  }
  // Just above the Euler load the buckled shape tends to the straight one.
  const ref::ElasticaTip near = ref::cantilever_axial_postbuckling_exact(kPi * kPi / 4.0 * (1.0 + 1e-8));
  CHECK(near.theta < 1e-3);
  CHECK(near.x > 1.0 - 1e-6);
}

TEST_CASE("end moment gives the exact circular arc", "[reference][elastica]") {
  const ref::ElasticaTip full = ref::cantilever_end_moment(2.0 * kPi);  // closed circle
  CHECK(std::abs(full.x) < 1e-15);
  CHECK(std::abs(full.y) < 1e-15);
  CHECK(full.theta == 2.0 * kPi);

  const ref::ElasticaTip half = ref::cantilever_end_moment(kPi);  // half circle, diameter 2/pi
  CHECK(std::abs(half.x) < 1e-15);
  CHECK_THAT(half.y, WithinRel(2.0 / kPi, 1e-15));

  const ref::ElasticaTip neg = ref::cantilever_end_moment(-1.3);
  const ref::ElasticaTip pos = ref::cantilever_end_moment(1.3);
  CHECK(neg.x == pos.x);
  CHECK(neg.y == -pos.y);
  CHECK_THAT(pos.x, WithinRel(std::sin(1.3) / 1.3, 1e-15));
  CHECK_THAT(pos.y, WithinRel((1.0 - std::cos(1.3)) / 1.3, 1e-14));

  // m -> 0: continuous through the series branch.
  const ref::ElasticaTip zero = ref::cantilever_end_moment(0.0);
  CHECK(zero.x == 1.0);
  CHECK(zero.y == 0.0);
  CHECK(zero.theta == 0.0);
  for (double m : {1e-9, 1e-8, 1.0000001e-8, 1e-6}) {
    CAPTURE(m);
    const ref::ElasticaTip t = ref::cantilever_end_moment(m);
    CHECK_THAT(t.y, WithinRel(0.5 * m, 1e-11));
    CHECK_THAT(1.0 - t.x, WithinAbs(m * m / 6.0, 1e-16));
  }
  CHECK_THROWS_AS(ref::cantilever_end_moment(INFINITY), std::invalid_argument);
}

TEST_CASE("small loads reproduce linear beam theory", "[reference][elastica]") {
  // Cantilever, tip force Q: y = Q/3, theta = Q/2, and the second-order shortening 1 - x = Q^2/15
  // (int_0^1 w'^2/2 ds with w' = Q (s - s^2/2)). Relative corrections are O(Q^2).
  {
    const double q = 1e-6;
    const ref::ElasticaTip t = ref::cantilever_dead_tip_load(0.0, q);
    CHECK_THAT(t.y, WithinRel(q / 3.0, 1e-10));
    CHECK_THAT(t.theta, WithinRel(q / 2.0, 1e-10));
    CHECK(t.x <= 1.0);
  }
  {
    const double q = 1e-3;
    const ref::ElasticaTip t = ref::cantilever_dead_tip_load(0.0, q);
    CHECK_THAT(1.0 - t.x, WithinRel(q * q / 15.0, 1e-5));
  }
  // Linear beam-column (Timoshenko & Gere, ch. 1) with lambda = sqrt(|fx|):
  //   compression: y = Q (tan l - l) / l^3,   theta = Q (1/cos l - 1) / l^2;
  //   tension:     y = Q (l - tanh l) / l^3,  theta = Q (1 - 1/cosh l) / l^2.
  const double q = 1e-7;
  for (double fx : {-2.0, -0.5, 1.0, 10.0}) {
    CAPTURE(fx);
    const double l = std::sqrt(std::abs(fx));
    const double y = fx < 0.0 ? q * (std::tan(l) - l) / (l * l * l) : q * (l - std::tanh(l)) / (l * l * l);
    const double th = fx < 0.0 ? q * (1.0 / std::cos(l) - 1.0) / (l * l) : q * (1.0 - 1.0 / std::cosh(l)) / (l * l);
    const ref::ElasticaTip t = ref::cantilever_dead_tip_load(fx, q);
    CHECK_THAT(t.y, WithinRel(y, 1e-8));
    CHECK_THAT(t.theta, WithinRel(th, 1e-8));
  }
}

TEST_CASE("degenerate and invalid input", "[reference][elastica]") {
  const ref::ElasticaTip none = ref::cantilever_dead_tip_load(0.0, 0.0);
  CHECK(none.x == 1.0);
  CHECK(none.y == 0.0);
  CHECK(none.theta == 0.0);
  CHECK(ref::cantilever_dead_tip_load(5.0, 0.0).x == 1.0);   // pure tension: straight
  CHECK(ref::cantilever_dead_tip_load(-2.0, 0.0).x == 1.0);  // below the Euler load: straight
  CHECK_THROWS_AS(ref::cantilever_dead_tip_load(-3.0, 0.0), std::invalid_argument);  // bifurcation
  CHECK_THROWS_AS(ref::cantilever_dead_tip_load(NAN, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(ref::cantilever_dead_tip_load(0.0, INFINITY), std::invalid_argument);
  CHECK_THROWS_AS(ref::cantilever_dead_tip_load(0.0, 2e4), std::invalid_argument);
  CHECK_THROWS_AS(ref::cantilever_axial_postbuckling_exact(2.0), std::invalid_argument);
  CHECK_THROWS_AS(ref::cantilever_axial_postbuckling_exact(kPi * kPi / 4.0), std::invalid_argument);
  CHECK_THROWS_AS(ref::cantilever_axial_postbuckling_exact(NAN), std::invalid_argument);
}
