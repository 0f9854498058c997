// Kernel tests of the 3D updated Lagrangian beam (ul_beam3d.hpp): tangent = AutoDiff
// derivative of the residual (with and without the second-order rotation terms), the
// small-displacement limit = the textbook 12 x 12 stiffness, rigid translation, objectivity
// under an arbitrary rotation of the whole history, the planar restriction = the planar UL
// element, and the rotation update (Rodrigues).
#include <catch2/catch.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>

#include "slidebeam/elements/ul_beam2d.hpp"
#include "slidebeam/elements/ul_beam3d.hpp"

using namespace slidebeam;
namespace {
using V12 = Eigen::Matrix<double, 12, 1>;
using AD = Eigen::AutoDiffScalar<V12>;
BeamSection3D sec3() {
  BeamSection3D s;
  s.E = 1e3;
  s.G = 400;
  s.A = 1.0;
  s.Iy = 0.1;
  s.Iz = 0.07;
  s.J = 0.12;
  s.rho = 2.0;
  return s;
}
V12 rotate_dofs(const Eigen::Matrix3d& Q, const V12& q) {
  V12 r;
  for (int b = 0; b < 4; ++b) r.segment<3>(3 * b) = Q * q.segment<3>(3 * b);
  return r;
}
}  // namespace

TEST_CASE("UL3D: tangent is the derivative of the residual", "[ul][ul3d]") {
  for (bool second : {true, false}) {
    std::srand(3);
    UpdatedLagrangianBeam3D e({0.1, 0.2, 0.3}, {1.1, 0.7, 0.1}, sec3(), {0.2, 1, 0.3}, second);
    V12 q = 0.05 * V12::Random();
    e.commit(q);
    q += 0.05 * V12::Random();
    e.commit(q);
    q += 0.05 * V12::Random();
    ElementInput<double, 12> in;
    in.u = q;
    ElementOutput<double, 12> out;
    e.evaluate(in, out);
    Eigen::Matrix<AD, 12, 1> qa;
    for (int i = 0; i < 12; ++i) qa[i] = AD(q[i], 12, i);
    Eigen::Matrix<AD, 12, 1> fa;
    e.internal_force<AD>(qa, fa, nullptr);
    Eigen::Matrix<double, 12, 12> Kad;
    for (int i = 0; i < 12; ++i) Kad.row(i) = fa[i].derivatives().transpose();
    INFO("second-order rotation terms " << second);
    CHECK((out.K - Kad).norm() <= 1e-12 * Kad.norm());
    CHECK((out.K - out.K.transpose()).norm() <= 1e-12 * Kad.norm());
  }
}

TEST_CASE("UL3D: small-displacement tangent is the textbook 3D beam stiffness", "[ul][ul3d]") {
  const BeamSection3D s = sec3();
  const double l = 2.0;
  UpdatedLagrangianBeam3D e({0, 0, 0}, {l, 0, 0}, s, {0, 1, 0});
  V12 f;
  Eigen::Matrix<double, 12, 12> K;
  e.internal_force<double>(V12::Zero(), f, &K);
  const double EA = s.E * s.A / l, GJ = s.G * s.J / l;
  CHECK(K(0, 0) == Approx(EA).epsilon(1e-13));
  CHECK(K(3, 3) == Approx(GJ).epsilon(1e-13));   // St Venant G J via G J/(Iy + Iz)
  CHECK(K(1, 1) == Approx(12 * s.E * s.Iz / (l * l * l)).epsilon(1e-13));
  CHECK(K(1, 5) == Approx(6 * s.E * s.Iz / (l * l)).epsilon(1e-13));
  CHECK(K(5, 11) == Approx(2 * s.E * s.Iz / l).epsilon(1e-13));
  CHECK(K(2, 2) == Approx(12 * s.E * s.Iy / (l * l * l)).epsilon(1e-13));
  CHECK(K(2, 4) == Approx(-6 * s.E * s.Iy / (l * l)).epsilon(1e-13));
  CHECK(K(4, 4) == Approx(4 * s.E * s.Iy / l).epsilon(1e-13));
  CHECK(std::abs(K(1, 2)) + std::abs(K(0, 1)) + std::abs(K(3, 5)) < 1e-12);
}

TEST_CASE("UL3D: translation gives no force; objectivity under a rotation of the history", "[ul][ul3d]") {
  const Eigen::Vector3d X1(0.1, 0.2, 0.3), X2(1.1, 0.7, 0.1), o(0.2, 1, 0.3);
  UpdatedLagrangianBeam3D a(X1, X2, sec3(), o);
  V12 t = V12::Zero();
  t << 0.3, -0.2, 0.5, 0, 0, 0, 0.3, -0.2, 0.5, 0, 0, 0;
  V12 f;
  a.internal_force<double>(t, f, nullptr);
  CHECK(f.norm() == 0.0);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  UpdatedLagrangianBeam3D b(Q * X1, Q * X2, sec3(), Q * o);
  std::srand(5);
  V12 q = V12::Zero();
  for (int k = 0; k < 3; ++k) {
    q += 0.04 * V12::Random();
    a.commit(q);
    b.commit(rotate_dofs(Q, q));  // u' = Q u, rotation vectors w' = Q w
  }
  q += 0.05 * V12::Random();
  V12 fa, fb;
  a.internal_force<double>(q, fa, nullptr);
  b.internal_force<double>(rotate_dofs(Q, q), fb, nullptr);
  CHECK((fb - rotate_dofs(Q, fa)).norm() <= 1e-11 * fa.norm());
  // A translation of a stressed element changes nothing.
  V12 f1, f2;
  a.internal_force<double>(q + t, f2, nullptr);
  a.internal_force<double>(q, f1, nullptr);
  CHECK((f2 - f1).norm() <= 1e-12 * f1.norm());
}

TEST_CASE("UL3D: planar motion reproduces the planar UL element", "[ul][ul3d][ul2d]") {
  // Same kinematics restricted to the x-y plane: w = theta = 0, so U3 = 0. Exact match when
  // the planar shear modulus is G J/(Iy + Iz) and the 3D second-order rotation terms are off
  // (the planar element follows (2.1.2) literally).
  const BeamSection3D s = sec3();
  BeamSection2D s2;
  s2.E = s.E;
  s2.A = s.A;
  s2.I = s.Iz;
  UpdatedLagrangianBeam3D e3({0.2, 0.1, 0}, {1.3, 0.6, 0}, s, {0, 1, 0}, false);  // local y in the plane
  UpdatedLagrangianBeam2D e2({0.2, 0.1}, {1.3, 0.6}, s2, s.G * s.J / (s.Iy + s.Iz));
  std::srand(9);
  Eigen::Matrix<double, 6, 1> q2 = Eigen::Matrix<double, 6, 1>::Zero();
  auto lift = [](const Eigen::Matrix<double, 6, 1>& p) {
    V12 q = V12::Zero();
    for (int n = 0; n < 2; ++n) {
      q[6 * n] = p[3 * n];
      q[6 * n + 1] = p[3 * n + 1];
      q[6 * n + 5] = p[3 * n + 2];
    }
    return q;
  };
  for (int k = 0; k < 4; ++k) {
    q2 += 0.05 * Eigen::Matrix<double, 6, 1>::Random();
    e2.commit(q2);
    e3.commit(lift(q2));
  }
  q2 += 0.05 * Eigen::Matrix<double, 6, 1>::Random();
  Eigen::Matrix<double, 6, 1> f2;
  V12 f3;
  e2.internal_force<double>(q2, f2, nullptr);
  e3.internal_force<double>(lift(q2), f3, nullptr);
  CHECK((lift(f2) - f3).norm() <= 1e-11 * f2.norm());
}

TEST_CASE("UL3D: Rodrigues rotation update", "[ul][ul3d]") {
  const Eigen::Vector3d w(0.3, -1.2, 0.7);
  const Eigen::Matrix3d R = rotation_from_vector(w);
  CHECK((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK((R * w - w).norm() < 1e-15);
  CHECK((R - Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()).norm() < 1e-15);
  CHECK((rotation_from_vector(1e-6 * w) - Eigen::AngleAxisd(1e-6 * w.norm(), w.normalized()).toRotationMatrix()).norm() < 1e-15);
}

TEST_CASE("UL3D: consistent mass conserves rho A l0; bad input names the field", "[ul][ul3d][input]") {
  UpdatedLagrangianBeam3D e({0, 0, 0}, {0, 0, 2}, sec3(), {1, 0, 0});
  ElementInput<double, 12> in;
  in.request.inertia = true;
  in.request.M = true;
  for (int n = 0; n < 2; ++n) in.a[6 * n + 1] = 1.0;
  ElementOutput<double, 12> out;
  e.evaluate(in, out);
  CHECK(out.residual[1] + out.residual[7] == Approx(2.0 * 1.0 * 2.0).epsilon(1e-14));
  BeamSection3D s = sec3();
  s.J = 0;
  CHECK_THROWS_WITH(UpdatedLagrangianBeam3D({0, 0, 0}, {1, 0, 0}, s, {0, 1, 0}), Catch::Contains("section.J"));
  CHECK_THROWS_WITH(UpdatedLagrangianBeam3D({0, 0, 0}, {1, 0, 0}, sec3(), {2, 0, 0}), Catch::Contains("beam.orientation"));
}
