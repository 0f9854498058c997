// The closed-form derivatives of the 3D UL beam's deformational increment
// (incremental_corotation3d_derivatives.hpp) against an independent method: nested dual
// numbers through the generic deformation_from_chord (incremental_corotation3d.hpp), which
// differentiate the same function operation by operation; the element force and tangent
// built from either; the tangent against central differences of the force where the dual
// reference loses digits (small increment rotations); the SO(3) Jacobian coefficients
// against 40-digit values.
#include <catch2/catch.hpp>
#include <Eigen/Core>
#include <cmath>
#include <cstdlib>

#include "slidebeam/base/nested_dual.hpp"
#include "slidebeam/elements/incremental_corotation3d_derivatives.hpp"
#include "slidebeam/elements/ul_beam3d.hpp"

using namespace slidebeam;

namespace ul3d_derivatives_test {
using V9 = Eigen::Matrix<double, 9, 1>;
using V12 = Eigen::Matrix<double, 12, 1>;
using M9 = Eigen::Matrix<double, 9, 9>;
using M12 = Eigen::Matrix<double, 12, 12>;

BeamSection3D section() {
  BeamSection3D s;
  s.E = 1e3;
  s.G = 400;
  s.A = 1.0;
  s.Iy = 0.1;
  s.Iz = 0.07;
  s.J = 0.12;
  return s;
}

/// u_bar, B and H(f) = sum_i f_i d^2 u_bar_i / dz^2 by NestedDual<Dual<9>, 9>.
struct DualReference {
  V12 ub;
  Eigen::Matrix<double, 12, 9> B;
  M9 H;
};
DualReference dual_reference(const V9& z, const CorotationReference& ref, const V12& f) {
  using Inner = Dual<9>;
  using Nested = NestedDual<Inner, 9>;
  Eigen::Matrix<Nested, 9, 1> zn;
  for (int j = 0; j < 9; ++j) {
    zn[j] = Nested(Inner::variable(z[j], j));
    zn[j].d[j] = Inner(1.0);
  }
  const Eigen::Matrix<Nested, 12, 1> un = deformation_from_chord<Nested>(zn, ref);
  DualReference r;
  r.H.setZero();
  for (int i = 0; i < 12; ++i) {
    r.ub[i] = un[i].v.v;
    r.B.row(i) = un[i].v.d.transpose();
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 9; ++k) r.H(j, k) += f[i] * un[i].d[j].d[k];
  }
  return r;
}

/// An element with three committed random increments (rotations up to `rotation` rad per
/// component), as in ul_beam3d.test.cpp.
UpdatedLagrangianBeam3D committed_element(unsigned seed, double rotation, V12& q) {
  std::srand(seed);
  UpdatedLagrangianBeam3D e({0.1, 0.2, 0.3}, {1.1, 0.7, 0.1}, section(), {0.2, 1, 0.3});
  q.setZero();
  for (int k = 0; k < 3; ++k) {
    q += rotation * V12::Random();
    e.commit(q);
  }
  return e;
}

/// The element's force and tangent with the nested-dual derivatives (the kernel before the
/// closed forms): f = Z^T B^T f_bar, K = Z^T (B^T K_bar B + H(f_bar)) Z.
void dual_element_force(const UpdatedLagrangianBeam3D& e, const V12& q, V12& f, M12& K) {
  const CorotationReference& ref = e.corotation_reference();
  const V9 z = increment_chord_and_rotations(q, ref);
  V12 fb;
  M12 Kb;
  e.local_force<double>(dual_reference(z, ref, V12::Zero()).ub, fb, &Kb);
  const DualReference r = dual_reference(z, ref, fb);
  const Eigen::Matrix<double, 9, 12> Z = chord_jacobian();
  f = Z.transpose() * (r.B.transpose() * fb);
  K = Z.transpose() * (r.B.transpose() * Kb * r.B + r.H) * Z;
}
}  // namespace ul3d_derivatives_test

using namespace ul3d_derivatives_test;

TEST_CASE("UL3D derivatives: closed-form B and H equal the nested-dual derivatives", "[ul][ul3d]") {
  // Random committed histories and increments with rotations up to 0.8 rad per component
  // (up to ~1.4 rad), deformational rotations up to ~1 rad. Both sides differentiate the
  // same function exactly; they differ by round-off only: measured <= 1.4e-15 relative
  // (deformational rotations 0.6 .. 2.2 rad).
  // Bound 1e-13 (a wrong term is an O(1) relative error).
  for (unsigned seed : {21u, 22u, 23u, 24u, 25u, 26u}) {
    V12 q;
    const UpdatedLagrangianBeam3D e = committed_element(seed, 0.4, q);
    q += 0.8 * V12::Random();
    const CorotationReference& ref = e.corotation_reference();
    const V9 z = increment_chord_and_rotations(q, ref);
    const V12 f = V12::Random();
    const DualReference r = dual_reference(z, ref, f);
    DeformationalIncrementDerivatives d;
    deformational_increment_derivatives(z, ref, d);
    const M9 H = deformational_increment_hessian(d, f);
    INFO("seed " << seed << ", |theta1| " << d.theta[0].norm() << ", |w1| " << d.w[0].norm());
    CHECK((d.ub - r.ub).norm() <= 1e-14 * r.ub.norm());
    CHECK((d.B - r.B).norm() <= 1e-13 * r.B.norm());
    CHECK((H - r.H).norm() <= 1e-13 * r.H.norm());
  }
}

TEST_CASE("UL3D derivatives: at the start of an increment (w = 0) too", "[ul][ul3d]") {
  // Every Newton iteration's first state: w = 0 (both sides take their series), the chord
  // and the committed frame arbitrary; u_bar = 0 exactly there. Measured <= 3.3e-16 relative;
  // bound 1e-13.
  V12 q;
  const UpdatedLagrangianBeam3D e = committed_element(31u, 0.3, q);
  const CorotationReference& ref = e.corotation_reference();
  V9 z = increment_chord_and_rotations(q, ref);
  const V12 f = V12::Random();
  const DualReference r = dual_reference(z, ref, f);
  DeformationalIncrementDerivatives d;
  deformational_increment_derivatives(z, ref, d);
  CHECK(d.ub.norm() <= 1e-15);
  CHECK((d.B - r.B).norm() <= 1e-13 * r.B.norm());
  CHECK((deformational_increment_hessian(d, f) - r.H).norm() <= 1e-13 * r.H.norm());
}

TEST_CASE("UL3D derivatives: element force and tangent equal the nested-dual element's", "[ul][ul3d]") {
  // The element (closed forms) against the same element with the nested-dual derivatives,
  // on large-rotation states. Measured <= 5.7e-16 relative; bound 1e-13. R alone is the same
  // arithmetic as R with K (bitwise equal).
  for (unsigned seed : {41u, 42u, 43u, 44u}) {
    V12 q;
    const UpdatedLagrangianBeam3D e = committed_element(seed, 0.5, q);
    q += 0.5 * V12::Random();
    V12 f, fr;
    M12 K, Kr;
    e.internal_force<double>(q, f, &K);
    dual_element_force(e, q, fr, Kr);
    INFO("seed " << seed);
    CHECK((f - fr).norm() <= 1e-13 * fr.norm());
    CHECK((K - Kr).norm() <= 1e-13 * Kr.norm());
    V12 f_only;
    e.internal_force<double>(q, f_only, nullptr);
    CHECK((f_only - f).norm() <= 1e-15 * f.norm());
  }
}

TEST_CASE("UL3D derivatives: tangent = central differences of the force at small increments", "[ul][ul3d]") {
  // Increment rotations 1e-4 .. 1e-2 rad, where the nested duals' closed-form Rodrigues
  // coefficients cancel (their b = (1 - cos t)/t^2 loses ~eps/t^2) and central differences
  // are the reference: step h = 1e-6 gives truncation h^2 |f'''| / 6 ~ 1e-12 |K| and round-off
  // eps |f| / h ~ 1e-10 |K| (measured 6e-11 .. 9e-11); bound 1e-9.
  for (double scale : {1e-4, 1e-3, 1e-2}) {
    V12 q;
    const UpdatedLagrangianBeam3D e = committed_element(51u, 0.3, q);
    q += scale * V12::Random();
    V12 f;
    M12 K, Kfd;
    e.internal_force<double>(q, f, &K);
    const double h = 1e-6;
    for (int j = 0; j < 12; ++j) {
      V12 qp = q, qm = q, fp, fm;
      qp[j] += h;
      qm[j] -= h;
      e.internal_force<double>(qp, fp, nullptr);
      e.internal_force<double>(qm, fm, nullptr);
      Kfd.col(j) = (fp - fm) / (2 * h);
    }
    INFO("increment scale " << scale);
    CHECK((K - Kfd).norm() <= 1e-9 * Kfd.norm());
  }
}

TEST_CASE("UL3D derivatives: Jacobian coefficients equal 40-digit values", "[ul][ul3d]") {
  // b = (1 - cos t)/t^2, c = (t - sin t)/t^3, beta = 1/t^2 - (1 + cos t)/(2 t sin t) and their
  // derivatives in s = t^2, evaluated by mpmath at 40 digits (mp.diff of the closed forms at
  // the double nearest s), on both sides of the series' switch at s = 1. The series (s < 1)
  // are good to a few eps: bound 1e-15 relative. Above, the closed forms cancel: b', c'
  // lose ~30 eps (bound 1e-14), d beta / ds ~ 600 eps at s = 1 (bound 1e-12; it enters the
  // tangent times |theta|^3 next to O(1) terms).
  struct Row {
    double s, v[6];  // b, c, b', c', beta, beta'
  };
  const Row rows[] = {
      {1e-3, {0.49995833472219742091, 0.16665833353174327604, -0.041663888963292548511, -0.0083329365162036034961, 0.083334722255291832031, 0.0013889550289352686949}},
      {0.1, {0.49584719744817137434, 0.16583531470708914357, -0.041389631835258317472, -0.0082937333654802814204, 0.083472553738865460086, 0.0013955275308619898806}},
      {0.5, {0.47951080584873969749, 0.16254926026886312443, -0.040296241831910957202, -0.0081369749578496758017, 0.084036149635014253708, 0.00142258831769649202}},
      {0.999, {0.45973665764972877531, 0.1585369600581225964, -0.038964834032793805984, -0.0079450563186381450877, 0.084754681586607200901, 0.0014575214889763382547}},
      {1.0, {0.4596976941318602826, 0.15852901519210349335, -0.038962201727912029273, -0.0079446757222250987217, 0.084756139143774040366, 0.0014575928456183325112}},
      {4.0, {0.35403670913678559675, 0.13633782164678978808, -0.031678088107591293225, -0.0068720944754479709346, 0.089476846016417324248, 0.0016992357303663318005}},
      {9.0, {0.22111027740004949525, 0.10588444414593084363, -0.02195447511741536573, -0.0053635030576523908681, 0.099291970394002369646, 0.002269674848916882159}},
  };
  for (const Row& r : rows) {
    const corotation_detail::LeftJacobianCoefficients k = corotation_detail::left_jacobian_coefficients(r.s);
    double beta, dbeta;
    corotation_detail::inverse_jacobian_coefficients(r.s, beta, dbeta);
    const double got[6] = {k.b, k.c, k.db, k.dc, beta, dbeta};
    const bool series = r.s < 1.0;
    const double bound[6] = {1e-15, 1e-15, series ? 1e-15 : 1e-14, series ? 1e-15 : 1e-14, 1e-15, series ? 1e-15 : 1e-12};
    for (int i = 0; i < 6; ++i) {
      INFO("s = " << r.s << ", coefficient " << i);
      CHECK(std::abs(got[i] - r.v[i]) <= bound[i] * std::abs(r.v[i]));
    }
  }
}
