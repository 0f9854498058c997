// Kernel tests of the 3D updated Lagrangian beam (ul_beam3d.hpp): tangent = finite-difference
// derivative of the residual on large-rotation states (with and without the second-order
// rotation terms), forces exact under a rigid rotation of the increment, the
// small-displacement limit = the textbook 12 x 12 stiffness, rigid translation, objectivity
// under an arbitrary rotation of the whole history, the planar restriction = the planar UL
// element, and the rotation update (Rodrigues).
#include <catch2/catch.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "slidebeam/elements/ul_beam2d.hpp"
#include "slidebeam/elements/ul_beam3d.hpp"

using namespace slidebeam;
namespace {
using V12 = Eigen::Matrix<double, 12, 1>;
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

TEST_CASE("UL3D: tangent is the derivative of the residual on large-rotation states", "[ul][ul3d]") {
  // Random histories with increment rotations up to 0.5 rad (three committed, the fourth
  // evaluated). Central differences with step h = 1e-6: truncation h^2 |d3f/dq3| / 6 ~ 1e-12
  // |K| and round-off eps |f| / h ~ 1e-10 |K| (|f| ~ |K| |q|, |q| ~ 1), so the FD matrix is
  // good to ~1e-10 relative (measured 1e-10 .. 5e-10); bound 1e-7. (A missing term of the
  // rotation part's tangent is an O(1) relative error.)
  for (bool second : {true, false})
    for (int seed : {3, 4, 5}) {
      std::srand(static_cast<unsigned>(seed));
      UpdatedLagrangianBeam3D e({0.1, 0.2, 0.3}, {1.1, 0.7, 0.1}, sec3(), {0.2, 1, 0.3}, second);
      V12 q = V12::Zero();
      for (int k = 0; k < 3; ++k) {
        q += 0.5 * V12::Random();
        e.commit(q);
      }
      q += 0.5 * V12::Random();
      ElementInput<double, 12> in;
      in.u = q;
      ElementOutput<double, 12> out;
      e.evaluate(in, out);
      Eigen::Matrix<double, 12, 12> Kfd;
      const double h = 1e-6;
      for (int j = 0; j < 12; ++j) {
        V12 fp, fm;
        V12 qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        e.internal_force<double>(qp, fp, nullptr);
        e.internal_force<double>(qm, fm, nullptr);
        Kfd.col(j) = (fp - fm) / (2 * h);
      }
      INFO("second-order rotation terms " << second << ", seed " << seed);
      CHECK((out.K - Kfd).norm() <= 1e-7 * Kfd.norm());
      CHECK((out.K - out.K.transpose()).norm() <= 1e-12 * Kfd.norm());
    }
}

TEST_CASE("UL3D: a rigid rotation of the increment turns the forces exactly", "[ul][ul3d]") {
  // The increment's rigid rotation is removed before the Hermite field sees it
  // (incremental_corotation3d.hpp). Before, a stress-free element of length l rotated
  // rigidly by psi gave an end shear 2 EI psi^3 / l^2 (measured: 8.8 lb at l = 1.23 in,
  // psi = 0.02, EI = 8.3e5; docs/updated-lagrangian.md, "Mesh refinement").
  const Eigen::Vector3d X1(0.1, 0.2, 0.3), X2(1.1, 0.7, 0.1);
  UpdatedLagrangianBeam3D e(X1, X2, sec3(), {0.2, 1, 0.3});
  auto rigid = [&](const V12& q0, const Eigen::Vector3d& w) {
    const Eigen::Matrix3d R = rotation_from_vector(w);
    V12 q = q0;
    const Eigen::Vector3d x1 = X1 + q0.segment<3>(0), x2 = X2 + q0.segment<3>(6);
    q.segment<3>(0) = R * x1 - X1;  // rotation about the origin
    q.segment<3>(6) = R * x2 - X2;
    q.segment<3>(3) += w;
    q.segment<3>(9) += w;
    return q;
  };
  const Eigen::Vector3d w(0.4, -0.7, 0.5);  // 0.95 rad
  V12 f;
  e.internal_force<double>(rigid(V12::Zero(), w), f, nullptr);
  CHECK(f.norm() <= 1e-12 * sec3().E);
  // A stressed element: the committed forces turn with the rotation.
  std::srand(11);
  V12 q = 0.05 * V12::Random();
  e.commit(q);
  V12 f0, fr;
  e.internal_force<double>(q, f0, nullptr);
  e.internal_force<double>(rigid(q, w), fr, nullptr);
  // The forces turn with Q = exp([w]x). The nodal moments are conjugate to the additive
  // rotation vector of the increment, whose variation is the spatial spin J_l(w)^-1 d(spin)
  // (left Jacobian of the exponential map): the spatial moments are J_l(w)^-T times them.
  const double th = w.norm();
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  const Eigen::Matrix3d Jl = Eigen::Matrix3d::Identity() + (1 - std::cos(th)) / (th * th) * W + (th - std::sin(th)) / (th * th * th) * W * W;
  V12 spatial = fr;
  spatial.segment<3>(3) = Jl.transpose().inverse() * fr.segment<3>(3);
  spatial.segment<3>(9) = Jl.transpose().inverse() * fr.segment<3>(9);
  CHECK((spatial - rotate_dofs(rotation_from_vector(w), f0)).norm() <= 1e-12 * f0.norm());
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
  CHECK(f.norm() <= 1e-13 * sec3().E * sec3().A);  // the chord length of the increment to an ulp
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

TEST_CASE("UL3D: planar motion stays planar and differs from the planar UL element at second order", "[ul][ul3d][ul2d]") {
  // Same kinematics restricted to the x-y plane (w = theta = 0, U3 = 0), planar shear modulus
  // G J/(Iy + Iz), 3D second-order rotation terms off. The 3D element removes the
  // increment's rigid rotation before the Hermite field sees it (incremental_corotation3d.hpp);
  // the planar element does not, so the two share the linear part and differ at second order
  // in the increment: the 3D transverse end forces are the moment-balanced (M1 + M2)/l, not
  // the Hermite shear, which differ by the work of the prestress on the chord rotation.
  // Measured (4 increments committed, the 5th evaluated): force difference / force 7.8e-4
  // at increments of 1e-3, 7.8e-5 at 1e-4 (0.78 x the increment); bound 1.5 x. The
  // out-of-plane components stay zero to round-off.
  const BeamSection3D s = sec3();
  BeamSection2D s2;
  s2.E = s.E;
  s2.A = s.A;
  s2.I = s.Iz;
  auto lift = [](const Eigen::Matrix<double, 6, 1>& p) {
    V12 q = V12::Zero();
    for (int n = 0; n < 2; ++n) {
      q[6 * n] = p[3 * n];
      q[6 * n + 1] = p[3 * n + 1];
      q[6 * n + 5] = p[3 * n + 2];
    }
    return q;
  };
  double previous = 0.0;
  for (double amp : {1e-3, 1e-4}) {
    UpdatedLagrangianBeam3D e3({0.2, 0.1, 0}, {1.3, 0.6, 0}, s, {0, 1, 0}, false);  // local y in the plane
    UpdatedLagrangianBeam2D e2({0.2, 0.1}, {1.3, 0.6}, s2, s.G * s.J / (s.Iy + s.Iz));
    std::srand(9);
    Eigen::Matrix<double, 6, 1> q2 = Eigen::Matrix<double, 6, 1>::Zero();
    for (int k = 0; k < 4; ++k) {
      q2 += amp * Eigen::Matrix<double, 6, 1>::Random();
      e2.commit(q2);
      e3.commit(lift(q2));
    }
    q2 += amp * Eigen::Matrix<double, 6, 1>::Random();
    Eigen::Matrix<double, 6, 1> f2;
    V12 f3;
    e2.internal_force<double>(q2, f2, nullptr);
    e3.internal_force<double>(lift(q2), f3, nullptr);
    const double rel = (lift(f2) - f3).norm() / f2.norm();
    WARN("planar UL vs 3D UL in the plane, increments " << amp << ": relative force difference " << rel);
    for (int i : {2, 3, 4, 8, 9, 10}) CHECK(std::abs(f3[i]) <= 1e-14 * f2.norm());
    CHECK(rel <= 1.5 * amp);
    if (previous > 0.0) CHECK(rel <= 0.15 * previous);  // 1/10 of the increment: 1/10 of the relative difference
    previous = rel;
  }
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
