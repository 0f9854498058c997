// Displacement-form sliding-beam elements of section 5.1 (variable-domain UL, constant-domain
// stretched) and the linear inextensible element of section 6.1.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "slidebeam/elements/sliding_linear_beam2d.hpp"
#include "slidebeam/elements/sliding_stretched_beam2d.hpp"
#include "slidebeam/elements/sliding_ul_beam2d.hpp"
#include "slidebeam/sliding/sliding_run.hpp"
#include "reference/elastica.hpp"

using namespace slidebeam;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

namespace {

BeamSection2D section(double E, double A, double I, double rho) {
  BeamSection2D s;
  s.E = E, s.A = A, s.I = I, s.rho = rho;
  return s;
}

SlidingElementMotion motion(double L, double V, double dV, int i, int n) {
  AxialState st;
  st.L = L, st.V = V, st.dV = dV;
  return SlidingElementMotion::at(st, i, n);
}

double max_abs(const Mat6& A) { return A.cwiseAbs().maxCoeff(); }

// A state with displacements of a few % of lo: the nonlinear terms matter.
void state(Vec6& q, Vec6& qd, Vec6& qdd) {
  q << 0.013, -0.041, 0.09, -0.007, 0.062, -0.15;
  qd << 0.2, -0.35, 0.4, 0.05, 0.6, -0.8;
  qdd << -1.1, 0.7, 2.0, 0.3, -1.6, 1.2;
}

// Central finite differences of R in q, qd, qdd vs the analytic K, C, M.
template <class El>
void check_jacobians(const El& el, const SlidingElementMotion& m) {
  Vec6 q, qd, qdd;
  state(q, qd, qdd);
  Vec6 R;
  Mat6 K, C, M;
  el.evaluate(m, q, qd, qdd, true, R, &K, &C, &M);
  const double h = 1e-6;
  Mat6 Kf, Cf, Mf;
  for (int j = 0; j < 6; ++j) {
    Vec6 Rp, Rm;
    Vec6 e = Vec6::Zero();
    e(j) = h;
    el.evaluate(m, q + e, qd, qdd, true, Rp, nullptr, nullptr, nullptr);
    el.evaluate(m, q - e, qd, qdd, true, Rm, nullptr, nullptr, nullptr);
    Kf.col(j) = (Rp - Rm) / (2 * h);
    el.evaluate(m, q, qd + e, qdd, true, Rp, nullptr, nullptr, nullptr);
    el.evaluate(m, q, qd - e, qdd, true, Rm, nullptr, nullptr, nullptr);
    Cf.col(j) = (Rp - Rm) / (2 * h);
    el.evaluate(m, q, qd, qdd + e, true, Rp, nullptr, nullptr, nullptr);
    el.evaluate(m, q, qd, qdd - e, true, Rm, nullptr, nullptr, nullptr);
    Mf.col(j) = (Rp - Rm) / (2 * h);
  }
  // central differences: truncation h^2 |R'''| ~ 1e-10, rounding eps |R| / h ~ 1e-8
  CHECK(max_abs(K - Kf) <= 1e-6 * max_abs(K));
  CHECK(max_abs(C - Cf) <= 1e-6 * max_abs(C));
  CHECK(max_abs(M - Mf) <= 1e-6 * max_abs(M));
  // statics: only Pi and gravity, tangent = d2Pi/dq2
  Vec6 Rs;
  Mat6 Ks, Cs, Ms;
  el.evaluate(m, q, qd, qdd, false, Rs, &Ks, &Cs, &Ms);
  CHECK(Cs.isZero(0.0));
  CHECK(Ms.isZero(0.0));
  for (int j = 0; j < 6; ++j) {
    Vec6 Rp, Rm, e = Vec6::Zero();
    e(j) = h;
    el.evaluate(m, q + e, qd, qdd, false, Rp, nullptr, nullptr, nullptr);
    el.evaluate(m, q - e, qd, qdd, false, Rm, nullptr, nullptr, nullptr);
    Kf.col(j) = (Rp - Rm) / (2 * h);
  }
  CHECK(max_abs(Ks - Kf) <= 1e-6 * max_abs(Ks));
}

// Textbook consistent mass and stiffness of a bar + Euler-Bernoulli beam of length l
// (Przemieniecki, Theory of Matrix Structural Analysis, 1968, eqs. 5.22, 11.35 / Cook et al.,
// Concepts and Applications of FEA, 4th ed., (2.3-5), (11.3-5)); DOFs [u, v, v'] per node.
Mat6 textbook_mass(double rhoA, double l) {
  Mat6 M = Mat6::Zero();
  const double a = rhoA * l / 6.0, c = rhoA * l / 420.0;
  M(0, 0) = M(3, 3) = 2 * a;
  M(0, 3) = M(3, 0) = a;
  const int ix[4] = {1, 2, 4, 5};
  const double B[4][4] = {{156, 22 * l, 54, -13 * l},
                          {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                          {54, 13 * l, 156, -22 * l},
                          {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 4; ++s) M(ix[r], ix[s]) = c * B[r][s];
  return M;
}
Mat6 textbook_stiffness(double EA, double EI, double l) {
  Mat6 K = Mat6::Zero();
  K(0, 0) = K(3, 3) = EA / l;
  K(0, 3) = K(3, 0) = -EA / l;
  const int ix[4] = {1, 2, 4, 5};
  const double c = EI / (l * l * l);
  const double B[4][4] = {{12, 6 * l, -12, 6 * l},
                          {6 * l, 4 * l * l, -6 * l, 2 * l * l},
                          {-12, -6 * l, 12, -6 * l},
                          {6 * l, 2 * l * l, -6 * l, 4 * l * l}};
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 4; ++s) K(ix[r], ix[s]) = c * B[r][s];
  return K;
}

// Hermite value/slope functions on [0,1] with the slope ones scaled by lo:
// phi, d/dxi, d2/dxi2, d/dlo, d2/(dlo dxi) for the bending DOFs (1, 2, 4, 5).
struct HermiteLo {
  double p[6] = {0}, px[6] = {0}, pxx[6] = {0}, pl[6] = {0}, plx[6] = {0};
  HermiteLo(double x, double lo) {
    const double H[4] = {1 - 3 * x * x + 2 * x * x * x, x - 2 * x * x + x * x * x, 3 * x * x - 2 * x * x * x, x * x * x - x * x};
    const double Hx[4] = {-6 * x + 6 * x * x, 1 - 4 * x + 3 * x * x, 6 * x - 6 * x * x, 3 * x * x - 2 * x};
    const double Hxx[4] = {-6 + 12 * x, -4 + 6 * x, 6 - 12 * x, 6 * x - 2};
    const int ix[4] = {1, 2, 4, 5};
    for (int k = 0; k < 4; ++k) {
      const bool slope = (k == 1 || k == 3);
      const double s = slope ? lo : 1.0;
      p[ix[k]] = s * H[k], px[ix[k]] = s * Hx[k], pxx[ix[k]] = s * Hxx[k];
      pl[ix[k]] = slope ? H[k] : 0.0, plx[ix[k]] = slope ? Hx[k] : 0.0;
    }
  }
};

constexpr double gx[5] = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155, 0.95308992296933200};
constexpr double gw[5] = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444, 0.23931433524968324,
                          0.11846344252809454};

}  // namespace

TEST_CASE("sliding elements: exact Jacobians vs central finite differences", "[sliding]") {
  const auto sec = section(100.0, 1.0, 0.02, 3.0);  // EA 100, EI 2, rhoA 3: every term matters
  const Eigen::Vector2d grav(-1.5, -9.81);
  for (int i : {1, 2, 3}) {
    const auto m = motion(1.3, 0.4, -0.7, i, 3);
    for (auto ms : {MembraneStrain::Averaged, MembraneStrain::Pointwise}) {
      check_jacobians(SlidingULBeam2D(sec, grav, ms), m);
      check_jacobians(SlidingStretchedBeam2D(sec, grav, ms), m);
    }
    check_jacobians(SlidingLinearBeam2D(sec, grav), m);
    check_jacobians(SlidingLinearBeam2D(sec, grav, true), m);
  }
}

TEST_CASE("sliding UL element: V = 0 is the fixed-length beam (textbook matrices)", "[sliding]") {
  const double EA = 100.0, EI = 2.0, rhoA = 3.0, L = 1.3;
  const auto sec = section(100.0, 1.0, 0.02, 3.0);
  const auto m = motion(L, 0.0, 0.0, 2, 4);
  const double l = L / 4;
  const Mat6 Mt = textbook_mass(rhoA, l), Kt = textbook_stiffness(EA, EI, l);
  const SlidingULBeam2D ul(sec), ul_pw(sec, {0, 0}, MembraneStrain::Pointwise);
  const SlidingLinearBeam2D lin(sec);
  CHECK(max_abs(ul.mass_matrix(m) - Mt) <= 1e-14 * max_abs(Mt));
  CHECK(max_abs(ul.linear_stiffness(m) - Kt) <= 1e-13 * max_abs(Kt));
  CHECK(max_abs(ul_pw.linear_stiffness(m) - Kt) <= 1e-13 * max_abs(Kt));
  CHECK(max_abs(lin.mass_matrix(m) - Mt) <= 1e-14 * max_abs(Mt));
  CHECK(max_abs(lin.linear_stiffness(m) - Kt) <= 1e-13 * max_abs(Kt));
  // no sliding: no gyroscopic / convective matrices, no sliding forces; the linear element
  // is exactly M qdd + K q
  Vec6 q, qd, qdd, R;
  state(q, qd, qdd);
  Mat6 K, C, M;
  lin.evaluate(m, q, qd, qdd, true, R, &K, &C, &M);
  CHECK(C.isZero(0.0));
  CHECK((R - (Mt * qdd + Kt * q)).cwiseAbs().maxCoeff() <= 1e-13 * (Mt * qdd + Kt * q).cwiseAbs().maxCoeff());
  ul.evaluate(m, q, qd, qdd, true, R, &K, &C, &M);
  CHECK(C.isZero(0.0));
  CHECK(max_abs(M - Mt) <= 1e-14 * max_abs(Mt));
  // UL at small displacements -> linear
  Vec6 qs = 1e-7 * q, Rs;
  ul.evaluate(m, qs, qd, qdd, false, Rs, nullptr, nullptr, nullptr);
  CHECK((Rs - Kt * qs).cwiseAbs().maxCoeff() <= 1e-6 * (Kt * qs).cwiseAbs().maxCoeff());
}

TEST_CASE("sliding elements: exact sympy reference values", "[sliding]") {
  // Exact rationals printed by tools/derive/sliding_ul_elements.py at L = 6/5, V = 3/10,
  // dV/dt = -1/4, element 2 of 3, rhoA = 5/2, EA = 120, EI = 7/4, g = (-1/2, -9/10),
  // q = [1/50, -3/40, 1/8, -1/60, 1/20, -1/5], qd = [1/10, -1/5, 3/10, 1/20, 2/5, -1/2],
  // qdd = [-1/2, 1/3, 2, 1/4, -3/2, 1] (for the stretched element these are its own DOFs).
  const auto sec = section(120.0, 1.0, 7.0 / 480.0, 2.5);
  const Eigen::Vector2d grav(-0.5, -0.9);
  const auto m = motion(1.2, 0.3, -0.25, 2, 3);
  Vec6 q, qd, qdd;
  q << 1.0 / 50, -3.0 / 40, 1.0 / 8, -1.0 / 60, 1.0 / 20, -1.0 / 5;
  qd << 1.0 / 10, -1.0 / 5, 3.0 / 10, 1.0 / 20, 2.0 / 5, -1.0 / 2;
  qdd << -1.0 / 2, 1.0 / 3, 2.0, 1.0 / 4, -3.0 / 2, 1.0;
  auto check = [&](const auto& el, const Vec6& Rx, double T, double Pi, double G, double F) {
    Vec6 R;
    el.evaluate(m, q, qd, qdd, true, R, nullptr, nullptr, nullptr);
    for (int k = 0; k < 6; ++k) CHECK(R(k) == Approx(Rx(k)).epsilon(1e-12));
    CHECK(el.kinetic_energy(m, q, qd) == Approx(T).epsilon(1e-12));
    CHECK(el.strain_energy(m, q) == Approx(Pi).epsilon(1e-12));
    CHECK(el.gravity_energy(m, q) == Approx(G).epsilon(1e-12));
    CHECK(el.drive_force(m, q, qd, qdd) == Approx(F).epsilon(1e-12));
  };
  SECTION("variable-domain UL, pointwise membrane strain (as printed)") {
    Vec6 R;
    R << 2841673.0 / 138240, -565439081.0 / 12902400, -546031021.0 / 64512000, -2812441.0 / 138240,
        572979817.0 / 12902400, -3606849259.0 / 322560000;
    check(SlidingULBeam2D(sec, grav, MembraneStrain::Pointwise), R, 949033.0 / 9450000, 1160400839.0 / 307200000, 449.0 / 1500,
          -1122917147603.0 / 139345920000);
  }
  SECTION("variable-domain UL, averaged membrane strain") {
    Vec6 R;
    R << 2841673.0 / 138240, -14519509559.0 / 322560000, -13621390939.0 / 1612800000, -2812441.0 / 138240,
        14708027959.0 / 322560000, -18371388779.0 / 1612800000;
    check(SlidingULBeam2D(sec, grav), R, 949033.0 / 9450000, 2938003217.0 / 768000000, 449.0 / 1500,
          -5782327352923.0 / 696729600000);
  }
  SECTION("constant-domain stretched, averaged membrane strain") {
    Vec6 R;
    R << 13718519.0 / 691200, -6876900679.0 / 154828800, -9879333839.0 / 1393459200, -13572359.0 / 691200,
        6964318919.0 / 154828800, -1272704131.0 / 139345920;
    check(SlidingStretchedBeam2D(sec, grav), R, 24023831.0 / 241920000, 722806789.0 / 199065600, 1429.0 / 4800,
          -41082329641.0 / 4644864000);
  }
  SECTION("constant-domain stretched, pointwise membrane strain (as printed)") {
    Vec6 R;
    R << 13718519.0 / 691200, -3341501957.0 / 77414400, -4982515777.0 / 696729600, -13572359.0 / 691200,
        3385211077.0 / 77414400, -63358073.0 / 6967296;
    check(SlidingStretchedBeam2D(sec, grav, MembraneStrain::Pointwise), R, 24023831.0 / 241920000, 799946347.0 / 222953472, 1429.0 / 4800,
          -1436753289551.0 / 167215104000);
  }
  SECTION("linear") {
    Vec6 R;
    R << 1045.0 / 96, -22855283.0 / 504000, -38943827.0 / 5040000, -1319.0 / 120, 23149843.0 / 504000,
        -2677991.0 / 252000;
    check(SlidingLinearBeam2D(sec, grav), R, 2789579.0 / 33600000, 280193.0 / 76800, 597.0 / 2000,
          -360766009.0 / 48384000);
  }
}

TEST_CASE("sliding elements: energy identity d(T+Pi+G)/dt = qd.R + F V on a smooth trajectory", "[sliding]") {
  // Exact identity of an autonomous Lagrangian homogeneous of degree 2 in (qd, V)
  // (docs/derivations/sliding-ul.md); checked by 5-point central differences in time.
  const auto sec = section(100.0, 1.0, 0.02, 3.0);
  const Eigen::Vector2d grav(-1.5, -9.81);
  auto Lf = [](double t) { return 1.2 + 0.2 * std::sin(1.3 * t) + 0.1 * t; };
  auto Vf = [](double t) { return 0.26 * std::cos(1.3 * t) + 0.1; };
  auto dVf = [](double t) { return -0.338 * std::sin(1.3 * t); };
  auto qf = [](double t, int d) {  // q, qd, qdd (d = 0, 1, 2)
    Vec6 r;
    for (int k = 0; k < 6; ++k) {
      const double A = 0.02 * (k + 1) * (k % 2 ? -1 : 1), w = 0.7 + 0.45 * k, p = 0.3 * k;
      r(k) = d == 0 ? 0.01 * k + A * std::sin(w * t + p) : d == 1 ? A * w * std::cos(w * t + p) : -A * w * w * std::sin(w * t + p);
    }
    return r;
  };
  auto run = [&](const auto& el, int i) {
    auto mot = [&](double t) { return motion(Lf(t), Vf(t), dVf(t), i, 3); };
    auto E = [&](double t) {
      const auto m = mot(t);
      return el.kinetic_energy(m, qf(t, 0), qf(t, 1)) + el.strain_energy(m, qf(t, 0)) + el.gravity_energy(m, qf(t, 0));
    };
    for (double t : {0.3, 1.7}) {
      const double h = 1e-3;
      const double dE = (E(t - 2 * h) - 8 * E(t - h) + 8 * E(t + h) - E(t + 2 * h)) / (12 * h);
      const auto m = mot(t);
      Vec6 R;
      el.evaluate(m, qf(t, 0), qf(t, 1), qf(t, 2), true, R, nullptr, nullptr, nullptr);
      const double P = qf(t, 1).dot(R), FV = el.drive_force(m, qf(t, 0), qf(t, 1), qf(t, 2)) * m.V;
      // truncation h^4 E^(5)/30 ~ 1e-13, rounding eps |E| / h ~ 1e-12
      CHECK(std::abs(dE - (P + FV)) <= 1e-8 * (std::abs(P) + std::abs(FV)));
    }
  };
  for (int i : {1, 2, 3}) {
    for (auto ms : {MembraneStrain::Averaged, MembraneStrain::Pointwise}) {
      run(SlidingULBeam2D(sec, grav, ms), i);
      run(SlidingStretchedBeam2D(sec, grav, ms), i);
    }
    run(SlidingLinearBeam2D(sec, grav), i);
  }
}

TEST_CASE("sliding elements: stretched == variable-domain after the DOF map th^ = L th", "[sliding]") {
  // Same nodes, same interpolation: Lagrange's equations are covariant under q^ = T(L) q,
  // T = diag(1,1,L,1,1,L): R_ul = T R^(T q, T qd + T' q, T qdd + 2 T' qd + T'' q).
  const auto sec = section(100.0, 1.0, 0.02, 3.0);
  const Eigen::Vector2d grav(-1.5, -9.81);
  const auto ms = GENERATE(MembraneStrain::Averaged, MembraneStrain::Pointwise);
  const SlidingULBeam2D ul(sec, grav, ms);
  const SlidingStretchedBeam2D st(sec, grav, ms);
  const double L = 1.3, V = 0.4, dV = -0.7;
  Vec6 q, qd, qdd;
  state(q, qd, qdd);
  Vec6 d;
  d << 1, 1, L, 1, 1, L;
  Vec6 d1;
  d1 << 0, 0, V, 0, 0, V;
  Vec6 d2;
  d2 << 0, 0, dV, 0, 0, dV;
  const Mat6 T = d.asDiagonal(), T1 = d1.asDiagonal(), T2 = d2.asDiagonal();
  for (int i : {1, 2, 3}) {
    const auto m = motion(L, V, dV, i, 3);
    const Vec6 qh = T * q, qdh = T * qd + T1 * q, qddh = T * qdd + 2 * T1 * qd + T2 * q;
    Vec6 Ru, Rs;
    Mat6 Ku, Cu, Mu, Ks, Cs, Ms;
    ul.evaluate(m, q, qd, qdd, true, Ru, &Ku, &Cu, &Mu);
    st.evaluate(m, qh, qdh, qddh, true, Rs, &Ks, &Cs, &Ms);
    const double sc = Ru.cwiseAbs().maxCoeff();
    CHECK((Ru - T * Rs).cwiseAbs().maxCoeff() <= 1e-13 * sc);
    CHECK(max_abs(Mu - T * Ms * T) <= 1e-13 * max_abs(Mu));
    CHECK(max_abs(Cu - T * (Cs * T + 2 * Ms * T1)) <= 1e-13 * max_abs(Cu));
    CHECK(max_abs(Ku - T * (Ks * T + Cs * T1 + Ms * T2)) <= 1e-13 * max_abs(Ku));
    CHECK(ul.kinetic_energy(m, q, qd) == Approx(st.kinetic_energy(m, qh, qdh)).epsilon(1e-13));
    CHECK(ul.strain_energy(m, q) == Approx(st.strain_energy(m, qh)).epsilon(1e-13));
    CHECK(ul.gravity_energy(m, q) == Approx(st.gravity_energy(m, qh)).epsilon(1e-13));
    // the DOF map depends on L, so the drive forces differ by (dT/dL q).R^
    const double Fu = ul.drive_force(m, q, qd, qdd), Fs = st.drive_force(m, qh, qdh, qddh);
    CHECK(Fu == Approx(Fs + q(2) * Rs(2) + q(5) * Rs(5)).epsilon(1e-12));
  }
}

TEST_CASE("sliding linear element: Galerkin weak form of the linear sliding-beam equation", "[sliding]") {
  // Independent method: the assembled residual of n elements against a hand-written Galerkin
  // residual int N^T rhoA (D2u/Dt2 [+ (3.1.54) tension terms] - g2) + EI N'' u'' ds by
  // 5-point Gauss quadrature (exact: integrands of degree <= 6), with the material
  // acceleration D2u/Dt2 = u_tt + 2V u_ts + V_t u_s + V^2 u_ss computed along a particle
  // (d(xi)/dt = g). Rows of the nodes 1..n (the exit node's rows carry the boundary terms
  // of the integration by parts and the momentum flux at s = 0).
  const double E = 100.0, A = 1.0, I = 0.02, rho = 3.0, rhoA = rho * A, EI = E * I;
  const auto sec = section(E, A, I, rho);
  const double g1 = -1.5, g2 = -9.81;
  const int n = 3;
  const double L = 1.3, V = 0.4, dV = -0.7;
  const int nd = 3 * (n + 1);
  Eigen::VectorXd Q(nd), Qd(nd), Qdd(nd);
  for (int k = 0; k < nd; ++k) {
    Q(k) = (k % 3 == 0) ? 0.0 : 0.05 * std::sin(1.0 + k);
    Qd(k) = (k % 3 == 0) ? 0.0 : 0.3 * std::cos(2.0 + k);
    Qdd(k) = (k % 3 == 0) ? 0.0 : 1.1 * std::sin(3.0 * k);
  }
  for (bool tension : {false, true}) {
    const SlidingLinearBeam2D el(sec, Eigen::Vector2d(g1, g2), tension);
    Eigen::VectorXd Rel = Eigen::VectorXd::Zero(nd), Rg = Eigen::VectorXd::Zero(nd);
    for (int i = 1; i <= n; ++i) {
      const auto m = motion(L, V, dV, i, n);
      const Vec6 q = Q.segment<6>(3 * (i - 1)), qd = Qd.segment<6>(3 * (i - 1)), qdd = Qdd.segment<6>(3 * (i - 1));
      Vec6 R;
      el.evaluate(m, q, qd, qdd, true, R, nullptr, nullptr, nullptr);
      Rel.segment<6>(3 * (i - 1)) += R;
      Vec6 Rh = Vec6::Zero();
      const double lo = m.lo;
      for (int gp = 0; gp < 5; ++gp) {
        const double x = gx[gp], w = gw[gp] * lo;
        const HermiteLo N(x, lo);
        const double g = m.a + m.b * x, gdot = m.a_dot + m.b_dot * x + m.b * g;
        double u_s = 0, u_ss = 0, acc = 0;
        for (int j = 0; j < 6; ++j) {
          u_s += N.px[j] / lo * q(j);
          u_ss += N.pxx[j] / (lo * lo) * q(j);
          acc += N.p[j] * qdd(j) + 2 * (m.lo_dot * N.pl[j] + g * N.px[j]) * qd(j) +
                 (m.lo_ddot * N.pl[j] + 2 * m.lo_dot * g * N.plx[j] + g * g * N.pxx[j] + gdot * N.px[j]) * q(j);
        }
        double f = rhoA * (acc - g2);
        if (tension) {
          const double s = m.s_start + lo * x, c = dV - g1;  // (3.1.54) and the gravity terms of (3.1.55)
          f += rhoA * (c * (L - s) * u_ss - c * u_s);
        }
        for (int r = 0; r < 6; ++r) Rh(r) += w * (N.p[r] * f + EI * N.pxx[r] / (lo * lo) * u_ss);
      }
      Rg.segment<6>(3 * (i - 1)) += Rh;
    }
    for (int k = 3; k < nd; ++k) {
      if (k % 3 == 0) continue;  // axial placeholders
      CHECK(Rel(k) == Approx(Rg(k)).margin(1e-12 * Rg.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("sliding elements: bad section or gravity throws InputError", "[sliding]") {
  CHECK_THROWS_AS(SlidingULBeam2D(section(0.0, 1.0, 1.0, 1.0)), InputError);
  CHECK_THROWS_AS(SlidingStretchedBeam2D(section(1.0, 1.0, -1.0, 1.0)), InputError);
  CHECK_THROWS_AS(SlidingLinearBeam2D(section(1.0, 1.0, 1.0, 1.0), Eigen::Vector2d(NAN, 0.0)), InputError);
  CHECK(parse_membrane_strain("mesh.membrane_strain", "pointwise") == MembraneStrain::Pointwise);
  CHECK_THROWS_AS(parse_membrane_strain("mesh.membrane_strain", "reduced"), InputError);
}

namespace {

// Clamped cantilever of n sliding elements at V = 0 (a fixed-length beam), transverse dead
// tip load P; static Newton solve (static_preload_state: 10 load increments, full Newton).
// Returns the tip (u2, u1).
template <class E>
Eigen::Vector2d cantilever_tip(const E& el, double L, int n, double P) {
  SlidingBeamOptions o;
  o.elements = n;
  SlidingBeamSystem<E> sys(el, AxialMotion::constant(L), o);
  SlidingTipLoad load;
  load.f2 = P;
  const Eigen::VectorXd u = sys.full(static_preload_state(sys, 0.0, load, 10, NewtonSettings{}));
  return {u[sys.dofs().index(n, 1)], u[sys.dofs().index(n, 0)]};
}

}  // namespace

TEST_CASE("sliding UL element: averaged membrane strain is locking-free (cantilever, tip load)", "[sliding]") {
  // Cantilever L = 0.4255 m, E = 68.96 GPa, A = 4.3434e-5 m^2, I = 1.059e-11 m^4 (EA L^2/EI = 7e5).
  // References (independent): linear Euler-Bernoulli P L^3 / (3 EI) and the inextensible
  // elastica (tests/reference/elastica.hpp; k = P L^2 / EI = 1: v/L = 0.30172077, Mattiasson
  // 1981, tests/REFERENCES.md). Tolerances from the mesh-convergence study of
  // docs/derivations/sliding-ul.md (n = 4 ... 64): the discretization error of the averaged
  // element is < 5e-6 at n = 4, so what remains is the model error of the 4th-order strain
  // energy (3.1.64), obtained independently by a Ritz solution of its inextensible limit
  // int EI/2 w''^2 (1 + w'^2) ds - P w(L) (14 polynomial terms, converged to 1e-9):
  // v/L = 0.023489184 (k = 0.0705, elastica 0.023489172) and 0.305205083 (k = 1, elastica
  // 0.30172077, +1.155 %).
  const auto sec = section(68.96e9, 4.3434e-5, 1.059e-11, 2766.67);
  const double L = 0.4255, EI = sec.EI();
  const SlidingULBeam2D avg(sec, {0, 0}, MembraneStrain::Averaged), pw(sec, {0, 0}, MembraneStrain::Pointwise);
  const SlidingStretchedBeam2D st_avg(sec, {0, 0}, MembraneStrain::Averaged);
  CHECK(SlidingULBeam2D(sec).membrane_strain() == MembraneStrain::Averaged);  // the default
  SECTION("small load P = 0.2844 N (k = 0.0705, tip deflection 2.4 % of L)") {
    const double P = 0.2844, k = P * L * L / EI;
    const double v_lin = P * L * L * L / (3 * EI);
    const reference::ElasticaTip ref = reference::cantilever_dead_tip_load(0.0, k);
    const double v_ref = ref.y * L, u_ref = (ref.x - 1.0) * L;
    CHECK(v_ref == Approx(v_lin).epsilon(2e-3));  // geometric nonlinearity still < 0.2 %
    for (int n : {8, 16}) {
      const Eigen::Vector2d a = cantilever_tip(avg, L, n, P);
      CHECK(a[0] == Approx(v_ref).epsilon(2e-6));  // model error 5e-7
      // foreshortening: the model's -int u2'^2/2 ds vs the exact int (cos th - 1) ds, relative
      // difference ~ th^2 / 5 = 2.4e-4 (measured)
      CHECK(a[1] == Approx(u_ref).epsilon(5e-4));
      // the constant-domain element is the same discretization (th^ = L th)
      CHECK(cantilever_tip(st_avg, L, n, P)[0] == Approx(a[0]).epsilon(1e-9));
    }
    // the printed (pointwise) membrane strain locks: > 10 % too stiff at 8 elements
    const Eigen::Vector2d p8 = cantilever_tip(pw, L, 8, P);
    CHECK(p8[0] < 0.9 * v_ref);
  }
  SECTION("moderately large load k = P L^2 / EI = 1 (elastica v/L = 0.30172)") {
    const double P = EI / (L * L);
    const reference::ElasticaTip ref = reference::cantilever_dead_tip_load(0.0, 1.0);
    CHECK(ref.y == Approx(0.30172077).margin(5e-9));  // the reference solver vs Mattiasson's value
    const double v_ref = ref.y * L;
    for (int n : {8, 16}) {
      const double v = cantilever_tip(avg, L, n, P)[0];
      CHECK(v == Approx(0.305205083 * L).epsilon(1e-5));  // the model's own limit (Ritz); FE: +1.2e-6 (finite EA)
      CHECK(v == Approx(v_ref).epsilon(0.012));            // model error of (3.1.64): +1.155 %
    }
    CHECK(cantilever_tip(pw, L, 8, P)[0] < 0.9 * v_ref);
  }
}
