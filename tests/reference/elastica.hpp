#pragma once
// Independent reference solutions for the planar, inextensible, unshearable cantilever elastica
// (Euler-Bernoulli / Kirchhoff rod). Used by the tests to check the finite elements; it shares no
// code with the FE library and depends on the C++17 standard library only.
//
// Setting (everything nondimensional): length L = 1, bending stiffness EI = 1, clamped at the origin
// with the tangent along +x. Arc length s in [0, 1], tangent angle theta(s), position
// x' = cos(theta), y' = sin(theta). Loads are given in units of EI/L^2 (forces) and EI/L (moments),
// so a force component equals the usual load parameter k = P L^2 / EI.
//
// Dead tip load (fx, fy), fixed direction. Moment balance of the piece [s, 1] gives the bending
// moment M(s) = EI theta'(s) = (x(1) - x(s)) fy - (y(1) - y(s)) fx; differentiating once,
//
//     EI theta''(s) = fx sin(theta) - fy cos(theta),      theta(0) = 0,   theta'(1) = 0,
//
// (theta'(1) = M(1) = 0: no moment at the free end). Written with P = |F| and the load direction
// alpha = atan2(fy, fx) this is the pendulum equation theta'' = P sin(theta - alpha).
//
// Closed-form solutions (complete/incomplete elliptic integrals) follow
//   S. P. Timoshenko, J. M. Gere, "Theory of Elastic Stability", 2nd ed., McGraw-Hill 1961, sec. 2.7
//     (large deflections of buckled bars; the elastica);
//   K. Mattiasson, "Numerical results from large deflection beam and frame problems analysed by means
//     of elliptic integrals", Int. J. Numer. Methods Eng. 17 (1981) 145-153.
// The elliptic integrals are computed here with the arithmetic-geometric mean (complete K, E) and
// with Carlson's symmetric forms R_F, R_D (incomplete F, E); B. C. Carlson, "Numerical computation of
// real or complex elliptic integrals", Numer. Algorithms 10 (1995) 13-26.
//
// Elliptic-integral convention: the second argument is the MODULUS p (as in std::comp_ellint_1),
// the parameter is m = p^2, and K(p) = int_0^{pi/2} dphi / sqrt(1 - p^2 sin^2 phi).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace slidebeam::reference {

/// Tip of the cantilever: position relative to the clamp and the tip rotation [rad] (L = EI = 1).
struct ElasticaTip {
  double x;      ///< tip position along the undeformed axis (1 when unloaded)
  double y;      ///< tip position transverse to it
  double theta;  ///< tip rotation (tangent angle), counter-clockwise positive
};

namespace detail {

inline constexpr double kPi = 3.141592653589793238462643383279502884;
inline constexpr double kEps = std::numeric_limits<double>::epsilon();

inline std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

inline void require_finite(const char* function, const char* name, double v) {
  if (!std::isfinite(v))
    throw std::invalid_argument(std::string(function) + ": " + name + " must be finite, got " +
                                fmt(v));
}

/// Complete elliptic integrals by the arithmetic-geometric mean, from the modulus p and the
/// complementary modulus pc = sqrt(1 - p^2) (passed separately so that p -> 1 keeps full precision):
///   a0 = 1, b0 = pc, c0 = p;  a_{n+1} = (a_n + b_n)/2, b_{n+1} = sqrt(a_n b_n),
///   c_{n+1} = (a_n - b_n)/2 = c_n^2 / (4 a_{n+1})   (second form: no cancellation),
///   K = pi / (2 AGM(1, pc)),   E / K = 1 - sum_{n>=0} 2^{n-1} c_n^2.
/// Converges quadratically; accurate to a few ulp.
struct CompleteElliptic {
  double K;         ///< K(p)
  double E_over_K;  ///< E(p) / K(p)
};

inline CompleteElliptic complete_elliptic_agm(double p, double pc) {
  double a = 1.0, b = pc, c = p;
  double weight = 0.5;            // 2^{n-1}
  double sum = weight * c * c;    // n = 0 term
  for (int n = 0; a - b > kEps * a; ++n) {
    if (n > 64) throw std::runtime_error("complete_elliptic_agm: AGM did not converge");
    const double a_next = 0.5 * (a + b);
    b = std::sqrt(a * b);
    c = c * c / (4.0 * a_next);
    a = a_next;
    weight *= 2.0;
    sum += weight * c * c;
  }
  return {kPi / (2.0 * a), 1.0 - sum};
}

inline void require_modulus(const char* function, double p, bool allow_one) {
  require_finite(function, "modulus p", p);
  const double ap = std::abs(p);
  if (ap > 1.0 || (!allow_one && ap == 1.0))
    throw std::invalid_argument(std::string(function) + ": modulus p must satisfy |p| " +
                                (allow_one ? "<= 1" : "< 1") + ", got " + fmt(p));
}

/// Carlson's R_F(x, y, z) by duplication (x, y, z >= 0, at most one zero). Truncation error of the
/// final 5th-order expansion ~ ERRTOL^6 / 4 < 1e-16 relative.
inline double carlson_rf(double x, double y, double z) {
  if (!(x >= 0.0 && y >= 0.0 && z >= 0.0) || (x + y == 0.0) || (x + z == 0.0) || (y + z == 0.0))
    throw std::invalid_argument("carlson_rf: arguments must be >= 0 with at most one zero");
  constexpr double errtol = 0.0025;
  double xt = x, yt = y, zt = z, ave = 0.0, dx = 0.0, dy = 0.0, dz = 0.0;
  for (int it = 0;; ++it) {
    if (it > 200) throw std::runtime_error("carlson_rf: duplication did not converge");
    const double sx = std::sqrt(xt), sy = std::sqrt(yt), sz = std::sqrt(zt);
    const double lambda = sx * (sy + sz) + sy * sz;
    xt = 0.25 * (xt + lambda);
    yt = 0.25 * (yt + lambda);
    zt = 0.25 * (zt + lambda);
    ave = (xt + yt + zt) / 3.0;
    dx = (ave - xt) / ave;
    dy = (ave - yt) / ave;
    dz = (ave - zt) / ave;
    if (std::max(std::abs(dx), std::max(std::abs(dy), std::abs(dz))) <= errtol) break;
  }
  const double e2 = dx * dy - dz * dz;
  const double e3 = dx * dy * dz;
  return (1.0 + (e2 / 24.0 - 0.1 - 3.0 / 44.0 * e3) * e2 + e3 / 14.0) / std::sqrt(ave);
}

/// Carlson's R_D(x, y, z) by duplication (x, y >= 0, at most one zero, z > 0).
inline double carlson_rd(double x, double y, double z) {
  if (!(x >= 0.0 && y >= 0.0 && z > 0.0) || (x + y == 0.0))
    throw std::invalid_argument("carlson_rd: need x, y >= 0 (not both zero) and z > 0");
  constexpr double errtol = 0.0015;
  constexpr double c1 = 3.0 / 14.0, c2 = 1.0 / 6.0, c3 = 9.0 / 22.0, c4 = 3.0 / 26.0;
  constexpr double c5 = 0.25 * c3, c6 = 1.5 * c4;
  double xt = x, yt = y, zt = z, sum = 0.0, fac = 1.0, ave = 0.0, dx = 0.0, dy = 0.0, dz = 0.0;
  for (int it = 0;; ++it) {
    if (it > 200) throw std::runtime_error("carlson_rd: duplication did not converge");
    const double sx = std::sqrt(xt), sy = std::sqrt(yt), sz = std::sqrt(zt);
    const double lambda = sx * (sy + sz) + sy * sz;
    sum += fac / (sz * (zt + lambda));
    fac *= 0.25;
    xt = 0.25 * (xt + lambda);
    yt = 0.25 * (yt + lambda);
    zt = 0.25 * (zt + lambda);
    ave = 0.2 * (xt + yt + 3.0 * zt);
    dx = (ave - xt) / ave;
    dy = (ave - yt) / ave;
    dz = (ave - zt) / ave;
    if (std::max(std::abs(dx), std::max(std::abs(dy), std::abs(dz))) <= errtol) break;
  }
  const double ea = dx * dy, eb = dz * dz, ec = ea - eb, ed = ea - 6.0 * eb, ee = ed + ec + ec;
  return 3.0 * sum + fac *
                         (1.0 + ed * (-c1 + c5 * ed - c6 * dz * ee) +
                          dz * (c2 * ee + dz * (-c3 * ec + dz * c4 * ea))) /
                         (ave * std::sqrt(ave));
}

/// Brent's method (zeroin: inverse quadratic interpolation / secant, safeguarded by bisection) for a
/// root of f in [a, b], given fa = f(a), fb = f(b) of opposite sign (or one of them zero). Converges
/// to a bracket of width ~ 4 eps |root| + xtol.
template <class F>
double brent_root(const char* who, F&& f, double a, double b, double fa, double fb, double xtol) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  if ((fa > 0.0) == (fb > 0.0))
    throw std::runtime_error(std::string(who) + ": root is not bracketed (f(" + fmt(a) +
                             ") = " + fmt(fa) + ", f(" + fmt(b) + ") = " + fmt(fb) + ")");
  double c = a, fc = fa, d = b - a, e = d;
  for (int iter = 0; iter < 300; ++iter) {
    if ((fb > 0.0) == (fc > 0.0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate so far
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * kEps * std::abs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return b;
    if (std::abs(e) < tol || std::abs(fa) <= std::abs(fb)) {
      d = e = m;  // bisection
    } else {
      double p, q;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < 3.0 * m * q - std::abs(tol * q) && p < std::abs(0.5 * e * q)) {
        e = d;
        d = p / q;
      } else {
        d = e = m;  // interpolation not acceptable: bisection
      }
    }
    a = b;
    fa = fb;
    b += (std::abs(d) > tol) ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
    if (!std::isfinite(fb))
      throw std::runtime_error(std::string(who) + ": function is not finite at " + fmt(b));
  }
  throw std::runtime_error(std::string(who) + ": Brent iteration did not converge");
}

/// Result of one shot from the tip (s = 1) towards the clamp (s = 0).
struct Shot {
  double phi_end;  ///< angle variable where the shot ended (theta - offset, see shoot())
  bool turned;     ///< the shot met a turning point (theta' = 0, an inflection) and stopped early
  double x, y;     ///< tip position relative to the clamp, = int_0^1 (cos, sin)(theta) ds
};

/// Number of RK4 steps for a load of magnitude P. The solution varies on the length scale
/// 1/sqrt(P), and the global RK4 error behaves like (h sqrt(P))^4: 20000 steps keep it below 1e-15
/// up to P = 25 (measured), beyond that h is scaled with 1/sqrt(P).
inline int shooting_steps(double P) {
  const double n = 20000.0 * std::max(1.0, std::sqrt(P) / 5.0);
  return static_cast<int>(std::ceil(n));
}

/// One shot with classical fixed-step RK4, written for an angle variable phi = theta - offset:
///   phi'' = A sin(phi) + B cos(phi),   (x', y') = (C cos(phi) - D sin(phi), D cos(phi) + C sin(phi)),
/// started at the tip with phi(1) = phi_tip, phi'(1) = 0 and integrated in t = 1 - s to the clamp.
/// State (phi, kappa = phi'(s) = theta'(s), X = x(1) - x(s), Y = y(1) - y(s)):
///   dphi/dt = -kappa,  dkappa/dt = -(A sin phi + B cos phi),  dX/dt = x',  dY/dt = y';
/// at t = 1, (X, Y) is the tip position relative to the clamp. Two formulations are used:
///   theta form (offset 0):     A = fx, B = -fy, C = 1, D = 0  (exact near theta = 0);
///   psi form (offset alpha):   A = P,  B = 0,   C = cos(alpha), D = sin(alpha), i.e.
///     psi = theta - alpha, psi'' = P sin(psi)  (exact near the load direction theta = alpha, where
///     the theta form would evaluate P sin(theta - alpha) with absolute error P eps).
/// The curvature starts at 0 and (for the loads used, fy > 0) becomes positive; the shot stops as soon
/// as it turns negative (a turning point of theta, i.e. an inflection of the beam) and reports
/// turned = true with phi_end at that point. The state updates use compensated (Kahan) summation so
/// that round-off does not grow with the step count.
inline Shot shoot(double phi_tip, double A, double B, double C, double D, int steps) {
  const double h = 1.0 / steps;
  double st[4] = {phi_tip, 0.0, 0.0, 0.0};
  double comp[4] = {0.0, 0.0, 0.0, 0.0};
  auto rhs = [A, B, C, D](double phi, double kap, double out[4]) {
    const double sn = std::sin(phi), cs = std::cos(phi);
    out[0] = -kap;
    out[1] = -(A * sn + B * cs);
    out[2] = C * cs - D * sn;
    out[3] = D * cs + C * sn;
  };
  double k1[4], k2[4], k3[4], k4[4];
  for (int i = 0; i < steps; ++i) {
    rhs(st[0], st[1], k1);
    rhs(st[0] + 0.5 * h * k1[0], st[1] + 0.5 * h * k1[1], k2);
    rhs(st[0] + 0.5 * h * k2[0], st[1] + 0.5 * h * k2[1], k3);
    rhs(st[0] + h * k3[0], st[1] + h * k3[1], k4);
    for (int j = 0; j < 4; ++j) {
      const double incr = (h / 6.0) * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]) - comp[j];
      const double next = st[j] + incr;
      comp[j] = (next - st[j]) - incr;
      st[j] = next;
    }
    if (st[1] < 0.0) return {st[0], true, st[2], st[3]};  // turning point: stop
  }
  return {st[0], false, st[2], st[3]};
}

/// Shooting problem for a dead tip load with fy > 0 (load direction alpha in (0, pi)). The unknown
/// tip rotation is parametrised either directly (theta_tip, theta form) or by its distance to the
/// load direction (delta = alpha - theta_tip, psi form). Both residuals are
///   r = min of theta over the shot up to its first turning point,
/// which equals theta(0) for inflection-free shots and is < 0 for shots that swing back (see
/// cantilever_dead_tip_load()).
struct DeadLoadShooting {
  double fx, fy, P, alpha;
  int steps;

  Shot shot_theta(double theta_tip) const { return shoot(theta_tip, fx, -fy, 1.0, 0.0, steps); }
  Shot shot_delta(double delta) const { return shoot(-delta, P, 0.0, fx / P, fy / P, steps); }
  double residual_theta(double theta_tip) const { return shot_theta(theta_tip).phi_end; }
  double residual_delta(double delta) const { return shot_delta(delta).phi_end + alpha; }
};

}  // namespace detail

// ------------------------------------------------------------------------------------------------
// Elliptic integrals (modulus convention, see top of file)
// ------------------------------------------------------------------------------------------------

/// Complete elliptic integral of the first kind K(p), |p| < 1 (AGM).
inline double elliptic_k(double p) {
  detail::require_modulus("elliptic_k", p, false);
  return detail::complete_elliptic_agm(p, std::sqrt((1.0 - p) * (1.0 + p))).K;
}

/// Complete elliptic integral of the second kind E(p), |p| <= 1 (AGM; E(1) = 1).
inline double elliptic_e(double p) {
  detail::require_modulus("elliptic_e", p, true);
  if (std::abs(p) == 1.0) return 1.0;
  const auto r = detail::complete_elliptic_agm(p, std::sqrt((1.0 - p) * (1.0 + p)));
  return r.K * r.E_over_K;
}

/// Incomplete elliptic integral of the first kind F(phi | p) = int_0^phi dt / sqrt(1 - p^2 sin^2 t),
/// |p| < 1, any finite phi (Carlson: F = sin(phi) R_F(cos^2, 1 - p^2 sin^2, 1), plus 2 j K(p) for
/// the reduction phi = phi_r + j pi).
inline double elliptic_f(double phi, double p) {
  detail::require_finite("elliptic_f", "amplitude phi", phi);
  detail::require_modulus("elliptic_f", p, false);
  const double j = std::round(phi / detail::kPi);
  const double phr = phi - j * detail::kPi;
  const double sn = std::sin(phr), cs = std::cos(phr);
  const double f = sn * detail::carlson_rf(cs * cs, 1.0 - p * p * sn * sn, 1.0);
  return j == 0.0 ? f : f + 2.0 * j * elliptic_k(p);
}

/// Incomplete elliptic integral of the second kind E(phi | p) = int_0^phi sqrt(1 - p^2 sin^2 t) dt,
/// |p| < 1, any finite phi (Carlson: E = sin R_F - p^2 sin^3 R_D / 3, plus 2 j E(p)).
inline double elliptic_e(double phi, double p) {
  detail::require_finite("elliptic_e", "amplitude phi", phi);
  detail::require_modulus("elliptic_e", p, false);
  const double j = std::round(phi / detail::kPi);
  const double phr = phi - j * detail::kPi;
  const double sn = std::sin(phr), cs = std::cos(phr);
  const double c2 = cs * cs, d2 = 1.0 - p * p * sn * sn;
  const double e = sn * detail::carlson_rf(c2, d2, 1.0) -
                   p * p * sn * sn * sn * detail::carlson_rd(c2, d2, 1.0) / 3.0;
  return j == 0.0 ? e : e + 2.0 * j * elliptic_e(p);
}

// ------------------------------------------------------------------------------------------------
// Cantilever solutions
// ------------------------------------------------------------------------------------------------

/// Cantilever under a tip moment m (units EI/L): the exact circular arc theta(s) = m s,
///   x = sin(m)/m,  y = (1 - cos m)/m = 2 sin^2(m/2)/m,  theta = m   (x -> 1, y -> 0 as m -> 0).
inline ElasticaTip cantilever_end_moment(double m) {
  detail::require_finite("cantilever_end_moment", "m", m);
  if (std::abs(m) < 1e-8) {  // Taylor series; truncation error < 1e-33
    return {1.0 - m * m / 6.0, 0.5 * m - m * m * m / 24.0, m};
  }
  const double sh = std::sin(0.5 * m);
  return {std::sin(m) / m, 2.0 * sh * sh / m, m};
}

/// Cantilever under a dead (fixed-direction) tip force (fx, fy), in units of EI/L^2.
///
/// Method: shooting on  theta'' = fx sin(theta) - fy cos(theta), theta(0) = 0, theta'(1) = 0 (see top
/// of file). Each shot integrates from the tip (theta = theta_tip, theta' = 0) to the clamp with RK4
/// (>= 20000 steps, detail::shooting_steps); the tip rotation theta_tip is found by Brent's method
/// (safeguarded inverse quadratic / secant / bisection) so that theta(0) = 0, on the bracket and with
/// the residual described next.
///
/// Branch selection. By the mirror symmetry (fy, y, theta) -> (-fy, -y, -theta) it suffices to treat
/// fy > 0, i.e. a load direction alpha = atan2(fy, fx) in (0, pi). The wanted solution is the
/// fundamental (primary) one, continuously connected to the unloaded state along the ray of
/// proportional loading: the beam bends towards the load, 0 < theta(s) <= theta_tip < alpha, with no
/// inflection point (theta' = M/EI >= 0 on [0, 1]). In the pendulum picture (psi = theta - alpha,
/// psi'' = P sin psi, a pendulum hanging at psi = -pi) a shot starts at rest at psi = theta_tip - alpha
/// and the primary root is the one that reaches psi = -alpha (theta = 0) exactly at s = 0 within its
/// first half swing. Higher modes (S-shaped, with inflection points; they exist for large loads,
/// e.g. P > 9 pi^2/4 in compression) are roots of theta(0) = 0 after one or more turning points.
/// To exclude them by construction, the residual is not theta(0) but
///     r(theta_tip) = min of theta over the shot up to its first turning point (or up to s = 0),
/// which is continuous, equals theta(0) near the primary root, and is negative for every shot that
/// swings past theta = 0 before s = 0 (theta_tip below the root), positive for every shot that does
/// not reach theta = 0 (theta_tip above the root; r -> alpha as theta_tip -> alpha, where
/// theta == alpha is an exact equilibrium), and r(0) <= 0. So r has a single sign change in
/// [0, alpha] and any bracket contains the primary root only; Brent's method converges to it. (A
/// scan of load directions alpha in (0, pi) and magnitudes 0.25..300 on a 2000-point grid found
/// exactly one inflection-free root of theta(0) every time, varying continuously along each ray.)
/// The converged shot is checked to be inflection-free (else std::runtime_error).
///
/// Precision near theta_tip = alpha: for large loads the root approaches the load direction
/// exponentially (alpha - theta_tip ~ exp(-sqrt(P))). If r(alpha/2) <= 0 the root is therefore
/// solved for delta = alpha - theta_tip with the psi form of the ODE (see detail::shoot), after
/// narrowing the bracket geometrically (factors of 16) towards delta = 0.
///
/// Compression with a tiny transverse perturbation (fx < 0, |fx| > pi^2/4, 0 < |fy| << |fx|): the
/// rule above returns the post-buckled configuration deflected in the direction of fy, i.e. the
/// branch continuously connected to the imperfect (perturbed) loading path, not the unstable
/// near-straight solution (which has theta_tip of the opposite sign) nor the mirrored buckled one.
/// It differs from the perfect buckled solution by O(fy/|fx|) (see the tests).
///
/// fy == 0 exactly: for fx >= -pi^2/4 the straight configuration (1, 0, 0) is the unique solution and
/// is returned; for fx < -pi^2/4 the problem is at a bifurcation (straight, or buckled either way)
/// and std::invalid_argument is thrown - give fy a tiny sign, or use
/// cantilever_axial_postbuckling_exact().
///
/// Accuracy: ~1e-15 absolute in x, y, theta over the validated range |F| <= 1e4 (measured for
/// transverse loads k = 1 ... 1e4 against 80-digit elliptic-integral solutions, and for compression
/// via the closed form); larger loads throw std::invalid_argument. Cost: ~20-40 shots of >= 20000
/// RK4 steps: ~30 ms per call for |F| <= 25 at -O2, ~0.3 s at |F| = 1e3, ~1.5 s at |F| = 1e4.
inline ElasticaTip cantilever_dead_tip_load(double fx, double fy) {
  constexpr const char* who = "cantilever_dead_tip_load";
  detail::require_finite(who, "fx", fx);
  detail::require_finite(who, "fy", fy);
  const double P = std::hypot(fx, fy);
  if (P > 1e4)
    throw std::invalid_argument(std::string(who) + ": |F| = " + detail::fmt(P) +
                                " exceeds the validated range |F| <= 1e4");
  constexpr double kcr = detail::kPi * detail::kPi / 4.0;  // Euler load of the cantilever
  if (fy == 0.0) {
    if (fx >= -kcr) return {1.0, 0.0, 0.0};
    throw std::invalid_argument(std::string(who) + ": pure compression fx = " + detail::fmt(fx) +
                                " beyond the Euler load pi^2/4 is a bifurcation; give fy a tiny "
                                "nonzero value to select the branch or use "
                                "cantilever_axial_postbuckling_exact()");
  }
  const double sgn = fy > 0.0 ? 1.0 : -1.0;
  const double gy = std::abs(fy);           // solve the mirrored problem with fy > 0
  const double alpha = std::atan2(gy, fx);  // in (0, pi)
  const detail::DeadLoadShooting sh{fx, gy, P, alpha, detail::shooting_steps(P)};
  auto fail = [&](const std::string& why) {
    return std::runtime_error(std::string(who) + ": " + why + " for F = (" + detail::fmt(fx) +
                              ", " + detail::fmt(fy) + ")");
  };

  const double mid = 0.5 * alpha;  // alpha - mid == mid exactly
  const double r_mid = sh.residual_theta(mid);
  double theta_tip = 0.0;
  detail::Shot shot{};
  if (r_mid > 0.0) {  // root in [0, alpha/2]: theta form, r(0) <= 0
    theta_tip = detail::brent_root(
        who, [&](double t) { return sh.residual_theta(t); }, 0.0, mid, sh.residual_theta(0.0),
        r_mid, 1e-300);
    shot = sh.shot_theta(theta_tip);
  } else {  // root in [alpha/2, alpha): psi form, unknown delta in (0, alpha/2]
    double d_hi = mid, f_hi = std::min(0.0, sh.residual_delta(mid));  // > 0 only by round-off
    double d_lo = d_hi / 16.0, f_lo = sh.residual_delta(d_lo);
    while (f_lo <= 0.0) {  // r(delta -> 0) -> alpha > 0
      d_hi = d_lo;
      f_hi = f_lo;
      d_lo /= 16.0;
      if (d_lo < 1e-290) throw fail("tip rotation indistinguishable from the load direction");
      f_lo = sh.residual_delta(d_lo);
    }
    const double delta = detail::brent_root(
        who, [&](double d) { return sh.residual_delta(d); }, d_hi, d_lo, f_hi, f_lo, 1e-300);
    shot = sh.shot_delta(delta);
    theta_tip = alpha - delta;
  }
  // Primary branch: no turning point, theta' >= 0 everywhere.
  if (shot.turned)
    throw fail("converged to a configuration with an inflection point (not the primary branch)");
  return {shot.x, sgn * shot.y, sgn * theta_tip};
}

/// Buckled cantilever under a pure axial compressive tip load k = P L^2 / EI > pi^2/4 (load along -x,
/// no imperfection), exact elliptic-integral solution (Timoshenko & Gere 1961, sec. 2.7): with the
/// tip rotation theta_tip and p = sin(theta_tip / 2),
///   sqrt(k) = K(p),   y = 2 p / sqrt(k),   x = 2 E(p) / K(p) - 1.
/// (First integral of theta'' = -k sin(theta): theta'^2 = 2k (cos theta - cos theta_tip); the
/// substitution sin(theta/2) = p sin(phi) turns the length, int_0^1 ds = 1, into K(p)/sqrt(k), and
/// int sin(theta) ds, int cos(theta) ds into the expressions above.)
/// Returns the branch deflected towards +y (theta_tip in (0, pi)); the mirrored one is (x, -y, -theta).
/// K(p) = sqrt(k) is solved for the complementary modulus pc = cos(theta_tip/2) through
/// AGM(1, pc) = pi / (2 sqrt(k)), which keeps full precision when theta_tip -> pi.
inline ElasticaTip cantilever_axial_postbuckling_exact(double k) {
  constexpr const char* who = "cantilever_axial_postbuckling_exact";
  detail::require_finite(who, "k", k);
  constexpr double kcr = detail::kPi * detail::kPi / 4.0;
  if (!(k > kcr))
    throw std::invalid_argument(std::string(who) + ": k = " + detail::fmt(k) +
                                " must exceed the Euler load pi^2/4 = " + detail::fmt(kcr) +
                                " (below it only the straight configuration exists)");
  const double sk = std::sqrt(k);
  const double target = detail::kPi / (2.0 * sk);  // AGM(1, pc), in (0, 1)
  auto agm_residual = [&](double pc) {
    double a = 1.0, b = pc;
    for (int n = 0; a - b > detail::kEps * a; ++n) {
      if (n > 64) throw std::runtime_error(std::string(who) + ": AGM did not converge");
      const double a_next = 0.5 * (a + b);
      b = std::sqrt(a * b);
      a = a_next;
    }
    return a - target;
  };
  const double pc = detail::brent_root(who, agm_residual, 0.0, 1.0, -target, 1.0 - target, 1e-300);
  if (!(pc > 0.0))
    throw std::runtime_error(std::string(who) + ": k = " + detail::fmt(k) +
                             " is too large (cos(theta_tip/2) underflows)");
  const double p = std::sqrt((1.0 - pc) * (1.0 + pc));
  const detail::CompleteElliptic ke = detail::complete_elliptic_agm(p, pc);
  return {2.0 * ke.E_over_K - 1.0, 2.0 * p / sk, 2.0 * std::atan2(p, pc)};
}

}  // namespace slidebeam::reference
