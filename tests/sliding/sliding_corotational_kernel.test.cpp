// Internal consistency of the co-rotational sliding element (the lead's kernel checks; the
// independent sympy derivation is compared in tests/elements/sliding_corotational_beam2d.test.cpp):
//  * K, C, M equal central finite differences of the residual (independent numerical method);
//  * V = 0, constant L: the element equals the fixed-length co-rotational beam of section 2.2.2
//    (corotational_beam2d_inertia, Corotational mass model, no rotary inertia) exactly;
//  * the residual equals Lagrange's equations of the element Lagrangian evaluated by a different
//    path (hyper-dual differentiation of lagrangian_parts, Gauss quadrature of |Dr/Dt|^2);
//  * energy identity of a two-element chain: d/dt(T + Pi) = F V + (rigid part) for any smooth
//    trajectory (time derivative by 4th-order central differences);
//  * the fused closed-form outputs energies() equal the hyper-dual Lagrangian path over random states.
#include <catch2/catch.hpp>
#include <cstdlib>

#include "slidebeam/elements/sliding_corotational_beam2d.hpp"

using namespace slidebeam;
using Vec6 = SlidingCorotationalBeam2D::Vec6;
using Mat6 = SlidingCorotationalBeam2D::Mat6;

namespace {

BeamSection2D test_section() {
  BeamSection2D s;
  s.E = 7.0e10;
  s.A = 4.0e-5;
  s.I = 1.0e-11;
  s.rho = 3000.0;
  return s;
}

Vec6 state_q() {
  Vec6 q;
  // element 2 of 4, L = 0.6: lo = 0.15, chord rotated by ~40 degrees, local rotations ~0.1
  q << -0.02, 0.10, 0.65, -0.07, 0.19, 0.85;
  return q;
}

}  // namespace

TEST_CASE("sliding CC element: Jacobians are the derivatives of the residual", "[sliding][corotational]") {
  const SlidingCorotationalBeam2D e(test_section(), StrainMeasure::GreenLagrange, Eigen::Vector2d(-3.0, -9.0));
  const SlidingElementMotion m = SlidingElementMotion::at(AxialState{0.6, -0.3, 0.8, 0.0}, 2, 4);
  const Vec6 q = state_q();
  Vec6 qd, qdd;
  qd << 0.3, -0.5, 2.0, 0.1, 0.4, -1.5;
  qdd << -2.0, 3.0, 10.0, 1.0, -4.0, 7.0;
  Vec6 R;
  Mat6 K, C, M;
  e.evaluate(m, q, qd, qdd, true, R, &K, &C, &M);
  auto res = [&](const Vec6& a, const Vec6& b, const Vec6& c) {
    Vec6 r;
    e.evaluate(m, a, b, c, true, r, nullptr, nullptr, nullptr);
    return r;
  };
  Mat6 Kfd, Cfd, Mfd;
  for (int j = 0; j < 6; ++j) {
    const double h = 1e-6;
    Vec6 dq = Vec6::Zero();
    dq[j] = h;
    Kfd.col(j) = (res(q + dq, qd, qdd) - res(q - dq, qd, qdd)) / (2 * h);
    // R is quadratic in qdot and linear in qddot, so a central difference with a large step
    // is exact up to round-off (a small step would drown in the elastic forces' round-off).
    Vec6 dv = Vec6::Zero();
    dv[j] = 0.5;
    Cfd.col(j) = (res(q, qd + dv, qdd) - res(q, qd - dv, qdd)) / (2 * 0.5);
    Mfd.col(j) = (res(q, qd, qdd + dv) - res(q, qd, qdd - dv)) / (2 * 0.5);
  }
  // central differences with h = 1e-6: truncation ~h^2 |R'''| and round-off ~1e-16 |R|/h
  CHECK((K - Kfd).norm() <= 1e-6 * K.norm());
  CHECK((C - Cfd).norm() <= 1e-8 * C.norm());
  CHECK((M - Mfd).norm() <= 1e-8 * M.norm());
}

TEST_CASE("sliding CC element: V = 0 is the fixed-length co-rotational beam", "[sliding][corotational]") {
  const BeamSection2D sec = test_section();
  const SlidingCorotationalBeam2D e(sec, StrainMeasure::GreenLagrange);
  const SlidingElementMotion m = SlidingElementMotion::at(AxialState{0.6, 0.0, 0.0, 0.0}, 2, 4);
  const CorotationalBeam2D fixed(Eigen::Vector2d(0.15, 0.0), Eigen::Vector2d(0.30, 0.0), sec, StrainMeasure::GreenLagrange,
                                 BeamMassModel::Corotational, false);
  const Vec6 q = state_q();
  Vec6 qd, qdd;
  qd << 0.3, -0.5, 2.0, 0.1, 0.4, -1.5;
  qdd << -2.0, 3.0, 10.0, 1.0, -4.0, 7.0;
  Vec6 R;
  Mat6 K, C, M;
  e.evaluate(m, q, qd, qdd, true, R, &K, &C, &M);
  ElementInput<double, 6> in;
  in.u = q;
  in.v = qd;
  in.a = qdd;
  in.request.inertia = in.request.K = in.request.C = in.request.M = true;
  ElementOutput<double, 6> out;
  fixed.evaluate(in, out);
  CHECK((R - out.residual).norm() <= 1e-12 * out.residual.norm());
  CHECK((K - out.K).norm() <= 1e-11 * out.K.norm());
  CHECK((C - out.C).norm() <= 1e-12 * out.C.norm());
  CHECK((M - out.M).norm() <= 1e-13 * out.M.norm());
  CHECK(e.kinetic_energy(m, q, qd) == Approx(fixed.kinetic_energy(q, qd)).epsilon(1e-13));
  CHECK(e.strain_energy(m, q) == Approx(fixed.strain_energy<double>(q)).epsilon(1e-13));
}

TEST_CASE("sliding CC element: residual equals Lagrange's equations of its Lagrangian", "[sliding][corotational]") {
  // Independent path: the residual R_j = d/dt(dT/dqdot_j) - dT/dq_j + dPi/dq_j + dVg/dq_j with
  // T, Pi, Vg from lagrangian_parts (Gauss quadrature of |Dr/Dt|^2 in physical form) and the
  // derivatives by hyper-dual numbers; d/dt along (qdot, qddot, V, dV).
  const SlidingCorotationalBeam2D e(test_section(), StrainMeasure::Engineering, Eigen::Vector2d(2.0, -9.0));
  const AxialState st{0.6, 0.45, -1.3, 0.0};
  for (int i = 1; i <= 3; ++i) {
    const SlidingElementMotion m = SlidingElementMotion::at(st, i, 3);
    const Vec6 q = state_q();
    Vec6 qd, qdd;
    qd << 0.3, -0.5, 2.0, 0.1, 0.4, -1.5;
    qdd << -2.0, 3.0, 10.0, 1.0, -4.0, 7.0;
    Vec6 R;
    e.evaluate(m, q, qd, qdd, true, R, nullptr, nullptr, nullptr);
    Vec6 Rl;
    for (int j = 0; j < 6; ++j) {
      // d/dt (dLag/dqdot_j): e1 = time, e2 = qdot_j
      Eigen::Matrix<HyperDual, 6, 1> qh, qdh;
      for (int k = 0; k < 6; ++k) {
        qh[k] = HyperDual(q[k], qd[k], 0.0);
        qdh[k] = HyperDual(qd[k], qdd[k], k == j ? 1.0 : 0.0);
      }
      const auto a = e.lagrangian_parts<HyperDual>(m, qh, qdh, HyperDual(st.L, st.V, 0.0), HyperDual(st.V, st.dV, 0.0));
      Eigen::Matrix<HyperDual, 6, 1> q1, qd1;
      for (int k = 0; k < 6; ++k) {
        q1[k] = HyperDual(q[k], k == j ? 1.0 : 0.0, 0.0);
        qd1[k] = HyperDual(qd[k]);
      }
      const auto b = e.lagrangian_parts<HyperDual>(m, q1, qd1, HyperDual(st.L), HyperDual(st.V));
      Rl[j] = a[0].d12 - (b[0].d1 - b[1].d1 - b[2].d1);
    }
    INFO("element " << i << "\nR  = " << R.transpose() << "\nRl = " << Rl.transpose());
    CHECK((R - Rl).norm() <= 1e-10 * R.norm());
  }
}

TEST_CASE("sliding CC element: energy identity with the drive force", "[sliding][corotational]") {
  // Two elements, node 0 clamped at the exit, smooth synthetic trajectory of node 1, 2 DOFs and L(t).
  // With no loads: d/dt(T + Pi + Vg + T_rigid) = (F_elements + F_rigid) V, T_rigid = rhoA (LB - L) V^2 / 2,
  // F_rigid = d/dt(rhoA (LB - L) V) + rhoA V^2 / 2 (Lagrange's equation of the rigid part).
  const BeamSection2D sec = test_section();
  const SlidingCorotationalBeam2D e(sec, StrainMeasure::GreenLagrange, Eigen::Vector2d(1.0, -9.81));
  const double rhoA = sec.rho * sec.A, LB = 2.0;
  auto Lf = [](double t) { return 0.5 + 0.2 * t + 0.3 * t * t; };
  auto Vf = [](double t) { return 0.2 + 0.6 * t; };
  auto Af = [](double) { return 0.6; };
  // node DOFs: node 1 = (1,2,3), node 2 = (4,5,6); q(t) = c0 + c1 t + c2 t^2 + c3 sin(t)
  auto dofs = [](double t, int d) {
    Eigen::Matrix<double, 6, 1> u;
    const double s = std::sin(3 * t), c = std::cos(3 * t);
    u << 0.01 * t, 0.05 * s, 0.3 * s + 0.1 * t, -0.02 * t * t, 0.2 * s + 0.05 * t, 0.6 * s;
    Eigen::Matrix<double, 6, 1> v;
    v << 0.01, 0.15 * c, 0.9 * c + 0.1, -0.04 * t, 0.6 * c + 0.05, 1.8 * c;
    Eigen::Matrix<double, 6, 1> a;
    a << 0.0, -0.45 * s, -2.7 * s, -0.04, -1.8 * s, -5.4 * s;
    return d == 0 ? u : (d == 1 ? v : a);
  };
  auto elem_state = [&](double t, int el, int d) {
    Vec6 x = Vec6::Zero();
    const auto u = dofs(t, d);
    if (el == 1) x.tail<3>() = u.head<3>();
    else {
      x.head<3>() = u.head<3>();
      x.tail<3>() = u.tail<3>();
    }
    return x;
  };
  auto energy = [&](double t) {
    const AxialState st{Lf(t), Vf(t), Af(t), 0.0};
    double E = 0.5 * rhoA * (LB - st.L) * st.V * st.V;
    for (int el = 1; el <= 2; ++el) {
      const auto m = SlidingElementMotion::at(st, el, 2);
      E += e.kinetic_energy(m, elem_state(t, el, 0), elem_state(t, el, 1)) + e.strain_energy(m, elem_state(t, el, 0)) +
           e.gravity_energy(m, elem_state(t, el, 0));
    }
    return E;
  };
  for (double t : {0.1, 0.4, 0.7}) {
    const double h = 1e-3;
    const double dEdt = (-energy(t + 2 * h) + 8 * energy(t + h) - 8 * energy(t - h) + energy(t - 2 * h)) / (12 * h);
    const AxialState st{Lf(t), Vf(t), Af(t), 0.0};
    // generalized forces on the free DOFs do work too: sum over DOFs of R_j qdot_j (R = Lagrange operator)
    double power_q = 0.0, F = rhoA * ((LB - st.L) * st.dV - st.V * st.V) + 0.5 * rhoA * st.V * st.V;
    Eigen::Matrix<double, 6, 1> Rg = Eigen::Matrix<double, 6, 1>::Zero();
    for (int el = 1; el <= 2; ++el) {
      const auto m = SlidingElementMotion::at(st, el, 2);
      Vec6 R;
      e.evaluate(m, elem_state(t, el, 0), elem_state(t, el, 1), elem_state(t, el, 2), true, R, nullptr, nullptr, nullptr);
      if (el == 1) Rg.head<3>() += R.tail<3>();
      else {
        Rg.head<3>() += R.head<3>();
        Rg.tail<3>() += R.tail<3>();
      }
      F += e.drive_force(m, elem_state(t, el, 0), elem_state(t, el, 1), elem_state(t, el, 2));
    }
    power_q = Rg.dot(dofs(t, 1));
    INFO("t = " << t << " dE/dt = " << dEdt << " F V = " << F * st.V << " R.qdot = " << power_q);
    // d(T+Pi)/dt = Q.qdot + F V where Q = R are the generalized forces needed on the DOFs
    CHECK(dEdt == Approx(power_q + F * st.V).epsilon(1e-8).margin(1e-12));
  }
}

TEST_CASE("sliding CC element: a turned chord carried through a moving mesh is not damped as stretching", "[sliding][corotational][damping]") {
  // Exact kinematics: the material line r(s) = s (cos psi, sin psi) (straight, turned by psi,
  // at rest in shape) seen at the mesh points s_k(t) = k L(t)/n has u(s_k) = s_k (cos psi - 1,
  // sin psi), theta = psi, so qdot = ds_k/dt (cos psi - 1, sin psi, 0): nonzero while the
  // chord does not stretch. The damping's stretching rate must vanish; with B1 qdot alone it
  // is (1 - cos psi) lo_dot, damped with beta EA/lo. The axial part of the damping force
  // (along the chord) then vanishes too; the rotation part keeps B qdot (see the kernel).
  const SlidingCorotationalBeam2D el(test_section());
  for (double psi : {0.3, 1.2, -2.5}) {
    const AxialState st{0.6, 0.8, 0.0, 0.0};  // extruding at 0.8 m/s
    const SlidingElementMotion m = SlidingElementMotion::at(st, 2, 4);
    const double sa = m.s_start, sb = m.s_start + m.lo, sa_dot = m.s_start_dot, sb_dot = m.s_start_dot + m.lo_dot;
    const double c = std::cos(psi), s = std::sin(psi);
    Vec6 q, qd;
    q << sa * (c - 1.0), sa * s, psi, sb * (c - 1.0), sb * s, psi;
    qd << sa_dot * (c - 1.0), sa_dot * s, 0.0, sb_dot * (c - 1.0), sb_dot * s, 0.0;
    const double rate = el.stiffness_damping_stretch_rate(m, q, qd);
    const double B1qd = c * (qd[3] - qd[0]) + s * (qd[4] - qd[1]);
    INFO("psi " << psi << " stretch rate " << rate << " B1 qdot alone " << B1qd);
    CHECK(std::abs(B1qd - (1.0 - c) * m.lo_dot) <= 1e-14);  // the defect this term removes
    CHECK(std::abs(rate) <= 1e-15 * m.lo_dot + 1e-16);
    // Force: the chord component of Cd qdot + offset equals that of the bending part alone.
    const Vec6 total = el.stiffness_damping_matrix(m, q) * qd + el.stiffness_damping_rate_offset(m, q);
    const double axial = c * (total[3] - total[0]) + s * (total[4] - total[1]);  // e1 . (f_b - f_a)
    Mat6 Kbend = el.stiffness_damping_matrix(m, q);
    // B1^T (EA/lo) B1 is the axial part of Cd: remove it to get the bending-only force
    Vec6 B1;
    B1 << -c, -s, 0.0, c, s, 0.0;
    Kbend -= test_section().E * test_section().A / m.lo * B1 * B1.transpose();
    const Vec6 bend = Kbend * qd;
    const double axial_bend = c * (bend[3] - bend[0]) + s * (bend[4] - bend[1]);
    CHECK(std::abs(axial - axial_bend) <= 1e-9 * test_section().E * test_section().A / m.lo * m.lo_dot);
  }
}

TEST_CASE("sliding CC element: fused energies() equal the hyper-dual Lagrangian outputs", "[sliding][corotational]") {
  // Independent path: kinetic_energy / strain_energy / gravity_energy are the Gauss quadrature
  // of |Dr/Dt|^2 and energy_of in lagrangian_parts, drive_force its hyper-dual derivatives
  // d/dt(dLag/dV) - dLag/dL; energies() uses the primitive-space closed forms (its comment).
  // Random states: chords turned up to ~60 degrees (one backwards, dx < 0), local rotations
  // up to ~0.6, extruding and retracting, both strain measures, with gravity.
  const BeamSection2D sec = test_section();
  const SlidingCorotationalBeam2D gl(sec, StrainMeasure::GreenLagrange, Eigen::Vector2d(-2.0, -9.81));
  const SlidingCorotationalBeam2D eng(sec, StrainMeasure::Engineering, Eigen::Vector2d(3.0, 1.0));
  std::srand(11);
  auto U = [] { return 2.0 * std::rand() / double(RAND_MAX) - 1.0; };
  const double rhoA = sec.rho * sec.A;
  for (int t = 0; t < 200; ++t) {
    const int n = 1 + t % 5, i = 1 + (t / 5) % n;
    const AxialState st{0.3 + 0.5 * (U() + 1.0), 0.8 * U(), 2.0 * U(), 0.0};
    const SlidingElementMotion m = SlidingElementMotion::at(st, i, n);
    Vec6 q, qd, qdd;
    for (int k = 0; k < 6; ++k) {
      q[k] = 0.3 * m.lo * U();
      qd[k] = 0.5 * U();
      qdd[k] = 5.0 * U();
    }
    q[2] = q[5] = 0.0;
    q[2] += 0.6 * U();
    q[5] += 0.6 * U();
    if (t == 7) q[3] = -1.5 * m.lo;  // chord pointing backwards: dx < 0
    const SlidingCorotationalBeam2D& e = (t % 2) ? eng : gl;
    const SlidingElementEnergies en = e.energies(m, q, qd, qdd);
    const double T = e.kinetic_energy(m, q, qd), Pi = e.strain_energy(m, q), Vg = e.gravity_energy(m, q);
    const double F = e.drive_force(m, q, qd, qdd);
    // Scales: energies relative to themselves; the force against the size of its terms
    // (kinetic / length, elastic force EA strain ~ Pi / lo, gravity weight, inertia mu |qdd|).
    const double Fscale = std::abs(T) / m.lo + std::abs(Pi) / m.lo + rhoA * m.lo * (11.0 + qdd.norm()) + std::abs(F);
    INFO("t = " << t << " T " << T << " / " << en.kinetic << ", Pi " << Pi << " / " << en.strain << ", Vg " << Vg << " / "
                << en.gravity << ", F " << F << " / " << en.drive_force);
    CHECK(std::abs(en.kinetic - T) <= 1e-13 * std::abs(T) + 1e-300);
    CHECK(std::abs(en.strain - Pi) <= 1e-12 * std::abs(Pi) + 1e-300);
    // (measured over 2000 such states: T 2e-15, Pi 0, Vg 6e-14 (a sum of signed terms), F 1.3e-14 of Fscale)
    CHECK(std::abs(en.gravity - Vg) <= 1e-12 * std::abs(Vg) + 1e-300);
    CHECK(std::abs(en.drive_force - F) <= 1e-12 * Fscale);
  }
}
