// Kernel tests of the co-rotational beam (section 2.1.2-2.1.3): the consistent tangent
// is the exact derivative of the internal force (checked with Eigen's forward-mode
// AutoDiffScalar, an independent differentiation of the same residual), rigid-body
// motions give no force, the force rotates with the state (objectivity), and the
// tangent is symmetric (conservative internal forces).
#include <catch2/catch.hpp>
#include <random>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include "slidebeam/elements/corotational_beam2d.hpp"

using namespace slidebeam;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using AD = Eigen::AutoDiffScalar<Vec6>;

namespace {

BeamSection2D section() {
  BeamSection2D s;
  s.E = 2.1e5;
  s.A = 3.0;
  s.I = 0.7;
  return s;
}

// Random state with large nodal rotations and rigid motion, small-to-moderate strain.
Vec6 random_state(std::mt19937& rng, const Eigen::Vector2d& x21) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double rigid = 6.0 * U(rng);  // up to ~2 turns of rigid rotation
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(rigid).toRotationMatrix();
  const Eigen::Vector2d t(3.0 * U(rng), 3.0 * U(rng));
  const Eigen::Vector2d d = R * (x21 * (1.0 + 0.05 * U(rng)));
  Vec6 q;
  q << t.x(), t.y(), rigid + 0.6 * U(rng), t.x() + d.x() - x21.x(), t.y() + d.y() - x21.y(), rigid + 0.6 * U(rng);
  return q;
}

Mat6 autodiff_tangent(const CorotationalBeam2D& el, const Vec6& q) {
  Eigen::Matrix<AD, 6, 1> qa;
  for (int i = 0; i < 6; ++i) qa[i] = AD(q[i], 6, i);
  Eigen::Matrix<AD, 6, 1> f;
  el.internal_force<AD>(qa, f, nullptr);
  Mat6 K;
  for (int i = 0; i < 6; ++i) K.row(i) = f[i].derivatives().transpose();
  return K;
}

}  // namespace

TEST_CASE("co-rotational beam: tangent is the exact derivative of the internal force", "[element][corotational]") {
  std::mt19937 rng(12345);
  const Eigen::Vector2d X1(0.3, -0.2), X2(1.9, 0.7);
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el(X1, X2, section(), measure);
    for (int trial = 0; trial < 200; ++trial) {
      const Vec6 q = random_state(rng, X2 - X1);
      Vec6 f;
      Mat6 K;
      el.internal_force<double>(q, f, &K);
      const Mat6 Kad = autodiff_tangent(el, q);
      // Both are exact; they differ only by round-off of the summation order.
      REQUIRE((K - Kad).norm() <= 1e-12 * Kad.norm());
    }
  }
}

TEST_CASE("co-rotational beam: internal force is the gradient of the strain energy", "[element][corotational]") {
  std::mt19937 rng(7);
  const Eigen::Vector2d X1(0, 0), X2(2.0, 0.5);
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el(X1, X2, section(), measure);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec6 q = random_state(rng, X2 - X1);
      Eigen::Matrix<AD, 6, 1> qa;
      for (int i = 0; i < 6; ++i) qa[i] = AD(q[i], 6, i);
      const AD U = el.strain_energy<AD>(qa);
      Vec6 f;
      el.internal_force<double>(q, f, nullptr);
      REQUIRE((f - U.derivatives()).norm() <= 1e-12 * (1.0 + f.norm()));
    }
  }
}

TEST_CASE("co-rotational beam: rigid-body motion gives no force, even after several turns", "[element][corotational]") {
  const Eigen::Vector2d X1(1.0, 2.0), X2(3.0, 2.5);
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el(X1, X2, section(), measure);
    for (double angle : {0.0, 0.5, 3.1, 3.2, -3.3, 6.283185307179586, 12.0, -20.0}) {
      const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
      const Eigen::Vector2d t(-4.0, 7.5);
      const Eigen::Vector2d u1 = R * X1 + t - X1, u2 = R * X2 + t - X2;
      Vec6 q;
      q << u1.x(), u1.y(), angle, u2.x(), u2.y(), angle;
      Vec6 f;
      el.internal_force<double>(q, f, nullptr);
      // Scale of a unit-strain force EA: the residual is round-off of the chord length.
      CHECK(f.norm() <= 1e-9 * section().EA());
      CHECK(el.strain_energy(q) <= 1e-18 * section().EA());
    }
  }
}

TEST_CASE("co-rotational beam: objectivity, the force rotates with the state", "[element][corotational]") {
  std::mt19937 rng(99);
  const Eigen::Vector2d X1(0.0, 0.0), X2(1.0, 0.2);
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el(X1, X2, section(), measure);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec6 q = random_state(rng, X2 - X1);
      Vec6 f;
      el.internal_force<double>(q, f, nullptr);
      const double angle = 2.0 * M_PI * (trial + 0.37) / 7.0;
      const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
      // Superpose the rigid rotation R about the origin on the deformed configuration.
      const Eigen::Vector2d x1 = X1 + q.segment<2>(0), x2 = X2 + q.segment<2>(3);
      const Eigen::Vector2d y1 = R * x1, y2 = R * x2;
      Vec6 qr;
      qr << y1 - X1, q[2] + angle, y2 - X2, q[5] + angle;
      Vec6 fr;
      el.internal_force<double>(qr, fr, nullptr);
      Vec6 f_rotated;
      f_rotated << R * f.segment<2>(0), f[2], R * f.segment<2>(3), f[5];
      REQUIRE((fr - f_rotated).norm() <= 1e-9 * (1.0 + f.norm()));
    }
  }
}

TEST_CASE("co-rotational beam: tangent is symmetric", "[element][corotational]") {
  std::mt19937 rng(3);
  const Eigen::Vector2d X1(0, 0), X2(0.0, 1.5);
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el(X1, X2, section(), measure);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec6 q = random_state(rng, X2 - X1);
      Vec6 f;
      Mat6 K;
      el.internal_force<double>(q, f, &K);
      REQUIRE((K - K.transpose()).norm() <= 1e-12 * K.norm());
    }
  }
}

TEST_CASE("co-rotational beam: reference tangent is the linear frame stiffness", "[element][corotational]") {
  // At q = 0 both strain measures reduce to the textbook Euler-Bernoulli frame element
  // (EA/L axial; 12EI/L^3, 6EI/L^2, 4EI/L, 2EI/L bending): an independent reference.
  const double L = 2.0;
  const BeamSection2D s = section();
  Mat6 Kref = Mat6::Zero();
  const double a = s.EA() / L, b = 12 * s.EI() / (L * L * L), c = 6 * s.EI() / (L * L), d = 4 * s.EI() / L,
               e = 2 * s.EI() / L;
  Kref << a, 0, 0, -a, 0, 0,  //
      0, b, c, 0, -b, c,      //
      0, c, d, 0, -c, e,      //
      -a, 0, 0, a, 0, 0,      //
      0, -b, -c, 0, b, -c,    //
      0, c, e, 0, -c, d;
  for (auto measure : {StrainMeasure::Engineering, StrainMeasure::GreenLagrange}) {
    const CorotationalBeam2D el({0, 0}, {L, 0}, s, measure);
    Vec6 f;
    Mat6 K;
    el.internal_force<double>(Vec6::Zero(), f, &K);
    CHECK(f.norm() == 0.0);
    CHECK((K - Kref).norm() <= 1e-13 * Kref.norm());
  }
}
