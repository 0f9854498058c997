// Kernel tests of the planar updated Lagrangian beam (ul_beam2d.hpp): tangent = derivative
// of the residual (AutoDiffScalar, independent differentiation), the small-displacement
// limit = the textbook Euler-Bernoulli stiffness (exact closed form), rigid translation gives
// no force, objectivity (a rotated copy of a loading history gives rotated forces), the
// consistent mass, and input errors.
#include <catch2/catch.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>

#include "slidebeam/elements/ul_beam2d.hpp"

using namespace slidebeam;
namespace {
using V6 = Eigen::Matrix<double, 6, 1>;
using AD = Eigen::AutoDiffScalar<V6>;
BeamSection2D sec() {
  BeamSection2D s;
  s.E = 1e3;
  s.A = 2.0;
  s.I = 0.07;
  s.rho = 3.0;
  return s;
}
V6 rotated(const V6& q, double b) {
  V6 r;
  const double c = std::cos(b), s = std::sin(b);
  for (int n = 0; n < 2; ++n) {
    r[3 * n] = c * q[3 * n] - s * q[3 * n + 1];
    r[3 * n + 1] = s * q[3 * n] + c * q[3 * n + 1];
    r[3 * n + 2] = q[3 * n + 2];
  }
  return r;
}
}  // namespace

TEST_CASE("UL2D: tangent K_e + K_g is the derivative of the residual", "[ul][ul2d]") {
  std::srand(7);
  UpdatedLagrangianBeam2D e({0.1, 0.2}, {1.1, 0.7}, sec(), 400.0);
  V6 q = 0.05 * V6::Random();
  e.commit(q);  // a stressed reference configuration (tau != 0, shear Q/A != 0)
  q += 0.05 * V6::Random();
  e.commit(q);
  q += 0.08 * V6::Random();
  ElementInput<double, 6> in;
  in.u = q;
  ElementOutput<double, 6> out;
  e.evaluate(in, out);
  Eigen::Matrix<AD, 6, 1> qa;
  for (int i = 0; i < 6; ++i) qa[i] = AD(q[i], 6, i);
  Eigen::Matrix<AD, 6, 1> fa;
  e.internal_force<AD>(qa, fa, nullptr);
  Eigen::Matrix<double, 6, 6> Kad;
  for (int i = 0; i < 6; ++i) Kad.row(i) = fa[i].derivatives().transpose();
  CHECK((out.K - Kad).norm() <= 1e-12 * Kad.norm());
  CHECK((out.K - out.K.transpose()).norm() <= 1e-12 * Kad.norm());
}

TEST_CASE("UL2D: small-displacement tangent is the Euler-Bernoulli stiffness", "[ul][ul2d]") {
  // Exact closed form (e.g. Przemieniecki): EA/l, 12EI/l^3, 6EI/l^2, 4EI/l, 2EI/l. The
  // 5 x 3 Gauss rule integrates the polynomial integrands exactly.
  const double l = 2.0, E = 1e3, A = 2.0, I = 0.07;
  UpdatedLagrangianBeam2D e({0, 0}, {l, 0}, sec(), 400.0);
  V6 f;
  Eigen::Matrix<double, 6, 6> K;
  e.internal_force<double>(V6::Zero(), f, &K);
  const double a = E * A / l, b = 12 * E * I / (l * l * l), c = 6 * E * I / (l * l), d = 4 * E * I / l, g = 2 * E * I / l;
  Eigen::Matrix<double, 6, 6> Kx;
  Kx << a, 0, 0, -a, 0, 0, 0, b, c, 0, -b, c, 0, c, d, 0, -c, g, -a, 0, 0, a, 0, 0, 0, -b, -c, 0, b, -c, 0, c, g, 0, -c, d;
  CHECK((K - Kx).norm() <= 1e-13 * Kx.norm());
  CHECK(f.norm() == 0.0);
}

TEST_CASE("UL2D: axial prestress gives the consistent geometric stiffness", "[ul][ul2d]") {
  // Stretch by eps0 and commit: tau11 = E eps (eps = eps0 + eps0^2/2, Green-Lagrange). The
  // geometric part of the tangent is then N [int N_u'^T N_u' + int N_v'^T N_v' + (I/A) int
  // N_v''^T N_v''] dx with N = E A eps; its transverse block N/(30 l) [36 3l -36 3l; 3l 4l^2
  // -3l -l^2; ...] is the textbook consistent geometric stiffness.
  const double l = 2.0, E = 1e3, A = 2.0, I = 0.07, eps0 = 1e-3;
  UpdatedLagrangianBeam2D e({0, 0}, {l, 0}, sec(), 400.0), e0({0, 0}, {l * (1 + eps0), 0}, sec(), 400.0);
  V6 q = V6::Zero();
  q[3] = l * eps0;
  e.commit(q);
  V6 f, f0;
  Eigen::Matrix<double, 6, 6> K, K0;
  e.internal_force<double>(q, f, &K);
  e0.internal_force<double>(V6::Zero(), f0, &K0);  // same (stretched) geometry, no stress
  const double N = E * A * (eps0 + 0.5 * eps0 * eps0);
  CHECK(f[3] == Approx(N).epsilon(1e-12));
  CHECK(f[0] == Approx(-N).epsilon(1e-12));
  const double L = l * (1 + eps0);
  Eigen::Matrix4d Gv;
  Gv << 36, 3 * L, -36, 3 * L, 3 * L, 4 * L * L, -3 * L, -L * L, -36, -3 * L, 36, -3 * L, 3 * L, -L * L, -3 * L, 4 * L * L;
  Gv *= N / (30 * L);
  Eigen::Matrix4d Bv;  // (I/A) N int N_v''^T N_v'' = (I/A) N / (E I) x (bending stiffness)
  const double b = 12 / (L * L * L), c = 6 / (L * L), d = 4 / L, g = 2 / L;
  Bv << b, c, -b, c, c, d, -c, g, -b, -c, b, -c, c, g, -c, d;
  Bv *= N * I / A;
  const int iv[4] = {1, 2, 4, 5};
  Eigen::Matrix4d Kg;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Kg(i, j) = K(iv[i], iv[j]) - K0(iv[i], iv[j]);
  CHECK((Kg - Gv - Bv).norm() <= 1e-9 * Gv.norm());
  CHECK(K(0, 0) - K0(0, 0) == Approx(N / L).epsilon(1e-10));  // axial part N int N_u'^2
}

TEST_CASE("UL2D: rigid translation gives no force; rigid rotation only O(phi^3) within an increment", "[ul][ul2d]") {
  UpdatedLagrangianBeam2D e({0.3, -0.2}, {1.5, 0.4}, sec(), 400.0);
  V6 t;
  t << 0.7, -1.3, 0, 0.7, -1.3, 0;
  V6 f;
  e.internal_force<double>(t, f, nullptr);
  CHECK(f.norm() == 0.0);
  // Linear rotation field (2.1.2): a rigid rotation phi strains the element by O(phi^3)
  // (bending) and O(phi^4) (axial), so the force ratio for phi and phi/2 tends to 8.
  auto rigid = [&](double phi) {
    UpdatedLagrangianBeam2D r({0, 0}, {1, 0}, sec(), 400.0);
    V6 q;
    q << 0, 0, phi, std::cos(phi) - 1, std::sin(phi), phi;
    V6 fr;
    r.internal_force<double>(q, fr, nullptr);
    return fr.norm();
  };
  const double r1 = rigid(0.02) / rigid(0.01);
  CHECK(r1 == Approx(8.0).epsilon(0.02));
  // With a stressed reference: a translation leaves the force unchanged.
  V6 q = 0.05 * V6::Random();
  e.commit(q);
  V6 f1, f2;
  e.internal_force<double>(q, f1, nullptr);
  e.internal_force<double>(q + t, f2, nullptr);
  CHECK((f2 - f1).norm() <= 1e-12 * f1.norm());
}

TEST_CASE("UL2D: objectivity, a rotated history gives rotated forces", "[ul][ul2d]") {
  const double beta = 0.83;
  const Eigen::Vector2d X1(0.2, 0.1), X2(1.4, 0.9);
  const Eigen::Rotation2Dd Rb(beta);
  UpdatedLagrangianBeam2D a(X1, X2, sec(), 400.0), b(Rb * X1, Rb * X2, sec(), 400.0);
  // Displacements of the rotated problem: x' = R x  =>  u' = R X + R u - R X = R u.
  std::srand(11);
  V6 q = V6::Zero();
  for (int k = 0; k < 3; ++k) {
    q += 0.04 * V6::Random();
    a.commit(q);
    b.commit(rotated(q, beta));
  }
  q += 0.05 * V6::Random();
  V6 fa, fb;
  Eigen::Matrix<double, 6, 6> Ka, Kb;
  a.internal_force<double>(q, fa, &Ka);
  b.internal_force<double>(rotated(q, beta), fb, &Kb);
  CHECK((fb - rotated(fa, beta)).norm() <= 1e-11 * fa.norm());
}

TEST_CASE("UL2D: consistent mass conserves rho A l0 and is the rotated textbook matrix", "[ul][ul2d][dynamics]") {
  UpdatedLagrangianBeam2D e({0, 0}, {2.0, 0}, sec(), 400.0);
  ElementInput<double, 6> in;
  in.request.inertia = true;
  in.request.M = true;
  in.a << 1, 0, 0, 1, 0, 0;
  ElementOutput<double, 6> out;
  e.evaluate(in, out);
  const double m = 3.0 * 2.0 * 2.0;  // rho A l0
  CHECK(out.residual[0] + out.residual[3] == Approx(m).epsilon(1e-14));
  CHECK(out.M(1, 1) == Approx(156.0 * m / 420.0).epsilon(1e-14));
  // After a rigid quarter turn the frame turns, the mass stays rho A l0 along the new axis.
  V6 q;
  q << 0, 0, M_PI / 2, -2.0, 2.0, M_PI / 2;
  e.commit(q);
  in.u = q;
  e.evaluate(in, out);
  CHECK(out.M(1, 1) == Approx(140.0 * m / 420.0).epsilon(1e-12));  // global y is now axial
  CHECK(out.residual[0] + out.residual[3] == Approx(m).epsilon(1e-12));
}

TEST_CASE("UL2D: bad input names the field", "[ul][ul2d][input]") {
  BeamSection2D s = sec();
  s.E = -1;
  CHECK_THROWS_WITH(UpdatedLagrangianBeam2D({0, 0}, {1, 0}, s), Catch::Contains("section.E"));
  CHECK_THROWS_WITH(UpdatedLagrangianBeam2D({0, 0}, {1, 0}, sec(), -2.0), Catch::Contains("section.G"));
  CHECK_THROWS_WITH(UpdatedLagrangianBeam2D({0, 0}, {0, 0}, sec()), Catch::Contains("element length"));
  CHECK_THROWS_AS(UpdatedLagrangianBeam2D({0, 0}, {1, 0}, sec(), std::nan("")), InputError);
}
