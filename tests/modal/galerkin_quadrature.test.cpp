// The quadrature form of the cubic Galerkin terms (modal/galerkin_quadrature.hpp) against the
// tensor form (modal/galerkin_sliding_beam.hpp, GalerkinCubicTerms::Tensor). The tensor form is
// an independent evaluation of the same integrals: 4-index tensors from composite Gauss
// quadrature (8N panels of 16 points) with the nested integrals by a spectral integration
// matrix, contracted with q, q', q''. The quadrature form evaluates the fields on 4N + 12
// Gauss points, the nested integrals node to node, P by parts, and the Euler-Lagrange terms by
// a separate chain rule (derived anew, not from the tensor code).
#include <catch2/catch.hpp>

#include <random>

#include "galerkin_fixture.hpp"
#include "slidebeam/modal/galerkin_run.hpp"

using namespace slidebeam;
using galerkin_test::section;

namespace galerkin_quadrature_test {

struct CubicParts {
  Eigen::VectorXd E;  // R(nonlinear) - R(linear): the cubic terms (1/l) E
  Eigen::MatrixXd M;  // their mass-matrix part (the Jacobian with cf = {0, 0, 1})
  double H4;          // energy(nonlinear) - energy(linear)
};

CubicParts cubic_parts(BeamSupport sup, int n, GalerkinCubicTerms form, int points, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                       const Eigen::VectorXd& a) {
  const AxialMotion motion = AxialMotion::quadratic(1.5, 0.3, 0.2);  // v and dv/dtau nonzero: every coefficient acts
  GalerkinOptions o;
  o.support = sup;
  o.modes = n;
  o.model = GalerkinModel::Nonlinear;
  o.cubic_terms = form;
  o.quadrature_points = points;
  GalerkinSlidingBeam nl(section(9.81), motion, o);
  o.model = GalerkinModel::Linear;
  GalerkinSlidingBeam lin(section(9.81), motion, o);
  const double tau = 3.0;
  Eigen::VectorXd Rn, Rl;
  auto Jn = nl.make_jacobian(), Jl = lin.make_jacobian();
  nl.evaluate(tau, q, u, a, true, {0.0, 0.0, 1.0}, &Rn, &Jn);
  lin.evaluate(tau, q, u, a, true, {0.0, 0.0, 1.0}, &Rl, &Jl);
  return {Rn - Rl, Eigen::MatrixXd(Jn) - Eigen::MatrixXd(Jl), nl.energy(tau, q, u) - lin.energy(tau, q, u)};
}

struct State {
  Eigen::VectorXd q, u, a;
};
State random_state(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {  // a few % slope, rates of the modes' own frequencies
    s.q(i) = 0.1 * U(gen) / (1 + i);
    s.u(i) = U(gen) * (1 + i);
    s.a(i) = 10.0 * U(gen) * (1 + i) * (1 + i);
  }
  return s;
}

double rel(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) { return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff(); }

}  // namespace galerkin_quadrature_test

using namespace galerkin_quadrature_test;

TEST_CASE("quadrature form of the cubic Galerkin terms equals the tensor form to round-off, N = 1..10", "[modal][galerkin][nonlinear]") {
  for (BeamSupport sup : {BeamSupport::Cantilever, BeamSupport::ClampedClamped})
    for (int n = 1; n <= 10; ++n) {
      const State s = random_state(n, 17u + static_cast<unsigned>(n));
      const CubicParts t = cubic_parts(sup, n, GalerkinCubicTerms::Tensor, 0, s.q, s.u, s.a);
      const CubicParts g = cubic_parts(sup, n, GalerkinCubicTerms::Quadrature, 0, s.q, s.u, s.a);
      INFO(to_string(sup) << ", N = " << n << ": |E| = " << t.E.cwiseAbs().maxCoeff());
      // measured <= 4e-15 (both forms sum O(Q N) terms of mixed sign): 1e-13 is ~50 ulps
      CHECK(rel(g.E, t.E) < 1e-13);
      CHECK(rel(g.M, t.M) < 1e-13);
      CHECK(std::abs(g.H4 - t.H4) < 1e-13 * std::abs(t.H4));
    }
}

TEST_CASE("quadrature form: 3N + 8 Gauss points are not enough, 4N + 8 reach round-off (the choice of Q)", "[modal][galerkin][nonlinear]") {
  // The integrands are products of four modes, highest frequency 4 beta_N ~ 4 pi (N - 1/2).
  for (int n : {4, 8, 12}) {
    const State s = random_state(n, 5u);
    const CubicParts t = cubic_parts(BeamSupport::Cantilever, n, GalerkinCubicTerms::Tensor, 0, s.q, s.u, s.a);
    const CubicParts coarse = cubic_parts(BeamSupport::Cantilever, n, GalerkinCubicTerms::Quadrature, 3 * n + 8, s.q, s.u, s.a);
    const CubicParts fine = cubic_parts(BeamSupport::Cantilever, n, GalerkinCubicTerms::Quadrature, 4 * n + 8, s.q, s.u, s.a);
    INFO("N = " << n << ": 3N+8 points " << rel(coarse.E, t.E) << ", 4N+8 points " << rel(fine.E, t.E));
    CHECK(rel(coarse.E, t.E) > 1e-12);  // measured 1.5e-10 ... 6e-9
    CHECK(rel(fine.E, t.E) < 1e-13);    // measured <= 3e-15
    CHECK(galerkin_quadrature_points(n) >= 4 * n + 8);
  }
}

TEST_CASE("quadrature form: a whole nonlinear run reproduces the tensor form's history", "[modal][galerkin][nonlinear]") {
  // Repositional extrusion of test case #6 (the strongest nonlinear inertia of the examples),
  // released from a 20 % mode-1 deflection, with Yuh & Young damping; tight RK tolerances so
  // that the two histories differ by the round-off of the right-hand sides, not by the
  // integrator's accept/reject decisions (at rtol 1e-8 they differ by ~1e-7).
  const int n = 5;
  ModalHistory h[2];
  for (int k = 0; k < 2; ++k) {
    GalerkinOptions o;
    o.modes = n;
    o.model = GalerkinModel::Nonlinear;
    o.damping.kind = ModalDamping::Kind::YuhYoung;
    o.cubic_terms = k == 0 ? GalerkinCubicTerms::Tensor : GalerkinCubicTerms::Quadrature;
    GalerkinSlidingBeam b(section(), AxialMotion::repositional(1.5, 0.7, 0.875), o);
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n), qd0 = q0;
    q0(0) = 0.2;
    GalerkinRunSettings rs;
    rs.t_end = 0.875;
    rs.output_dt = 0.875 / 100;
    rs.rtol = 1e-12;
    rs.atol = 1e-14;
    h[k] = run_galerkin(b, rs, q0, qd0);
    REQUIRE(h[k].completed);
  }
  REQUIRE(h[0].t.size() == h[1].t.size());
  double amp = 0.0, dtip = 0.0, dH = 0.0, H = 0.0;
  for (std::size_t i = 0; i < h[0].t.size(); ++i) {
    amp = std::max(amp, std::abs(h[0].tip_deflection[i]));
    dtip = std::max(dtip, std::abs(h[1].tip_deflection[i] - h[0].tip_deflection[i]));
    H = std::max(H, std::abs(h[0].energy[i]));
    dH = std::max(dH, std::abs(h[1].energy[i] - h[0].energy[i]));
  }
  INFO("max |tip| = " << amp << " m, max |d tip| = " << dtip << " m, max |dH| / max H = " << dH / H);
  CHECK(dtip < 1e-10 * amp);
  CHECK(dH < 1e-10 * H);
}
