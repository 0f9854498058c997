// Newmark steps start with the Jacobian of the previous step's accepted state when the
// system's Jacobian depends on u alone (ResidualSystem::jacobian_depends_on_u_only): the
// histories must be bitwise those of re-forming it (the same matrix, the same
// factorization), with one Jacobian assembly fewer per step. Reference: the same system
// behind a wrapper that denies the property (an independent run of the unchanged path).
#include <catch2/catch.hpp>
#include <cmath>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/time_integration.hpp"

using namespace slidebeam;

namespace {

Model2D swinging_cantilever(BeamMassModel mass, double beta_damping) {
  BeamSection2D s;
  s.E = 1e4;
  s.A = 1.0;
  s.I = 1e-4;
  s.rho = 1.0;
  Model2D m;
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, 12, s, StrainMeasure::Engineering);
  m.clamp(ids.front());
  m.add_load(ids.back(), U2, 3.0, [](double t) { return t > 0.0 ? 1.0 : 0.0; });  // PL^2/EI = 3: large rotation
  m.set_mass_model(mass);
  if (beta_damping > 0.0) m.set_rayleigh_damping(0.0, beta_damping);
  return m;
}

// Counts the Jacobian evaluations and can hide the u-only property.
class Probe : public ResidualSystem {
 public:
  Probe(BeamSystem2D& s, bool deny) : s_(s), deny_(deny) {}
  int size() const override { return s_.size(); }
  bool symmetric() const override { return s_.symmetric(); }
  bool symmetric_dynamic() const override { return s_.symmetric_dynamic(); }
  Matrix make_jacobian() const override { return s_.make_jacobian(); }
  bool jacobian_depends_on_u_only() const override { return !deny_ && s_.jacobian_depends_on_u_only(); }
  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic, const JacobianCoefficients& c,
                Vector* R, Matrix* J) override {
    if (J) ++jacobians;
    s_.evaluate(t, u, v, a, dynamic, c, R, J);
  }
  void commit_state(double t, const Vector& u, const Vector& v, const Vector& a) override { s_.commit_state(t, u, v, a); }
  long jacobians = 0;

 private:
  BeamSystem2D& s_;
  bool deny_;
};

DynamicResult run(BeamMassModel mass, double beta, bool deny, int cutbacks, long& jacobians, double dt = 0.01,
                  int max_iterations = 30) {
  BeamSystem2D sys(swinging_cantilever(mass, beta));
  Probe probe(sys, deny);
  TimeIntegrationSettings s;
  s.dt = dt;
  s.t_end = 1.0;
  s.max_cutbacks = cutbacks;
  s.newton.max_iterations = max_iterations;
  s.store_states = true;
  TimeIntegrator ti(probe, s);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(probe.size());
  DynamicResult r = ti.run(zero, zero);
  jacobians = probe.jacobians;
  return r;
}

void require_bitwise_equal(const DynamicResult& a, const DynamicResult& b) {
  REQUIRE(a.completed);
  REQUIRE(b.completed);
  REQUIRE(a.states.size() == b.states.size());
  REQUIRE(a.total_iterations == b.total_iterations);
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    REQUIRE(a.states[i].t == b.states[i].t);
    REQUIRE((a.states[i].u.array() == b.states[i].u.array()).all());
    REQUIRE((a.states[i].v.array() == b.states[i].v.array()).all());
  }
}

}  // namespace

TEST_CASE("Newmark reuses the accepted state's Jacobian: bitwise the same history, one assembly fewer per step", "[integrator][newton]") {
  long reuse = 0, reform = 0;
  const DynamicResult a = run(BeamMassModel::Lumped, 0.0, false, 0, reuse);
  const DynamicResult b = run(BeamMassModel::Lumped, 0.0, true, 0, reform);
  require_bitwise_equal(a, b);
  // A step starts from the kept J when its h = t_{k+1} - t_k (the integrator's own
  // expression) equals the previous step's bit for bit (the coefficients of J follow h).
  long same_h = 0;
  for (std::size_t k = 1; k + 1 < a.states.size(); ++k)
    if (a.states[k + 1].t - a.states[k].t == a.states[k].t - a.states[k - 1].t) ++same_h;
  INFO("Jacobian assemblies: reused " << reuse << ", re-formed " << reform << ", steps " << a.steps << ", steps with the previous h "
                                      << same_h);
  CHECK(same_h > a.steps / 2);
  CHECK(reform - reuse == same_h);
  // The tip swings through a large rotation (the reuse is exercised off the linear regime).
  CHECK(std::abs(a.states.back().u[a.states.back().u.size() - 1]) > 0.3);
}

TEST_CASE("Jacobian reuse is off where J depends on more than u", "[integrator][newton]") {
  BeamSystem2D lumped(swinging_cantilever(BeamMassModel::Lumped, 0.0));
  CHECK(lumped.jacobian_depends_on_u_only());
  // Co-rotational and conventional masses: M(u) and gyroscopic C(u, v); stiffness damping:
  // beta K(u) v. The integrator then re-forms J every step (counted).
  for (const auto m : {BeamMassModel::Corotational, BeamMassModel::Conventional}) {
    BeamSystem2D s(swinging_cantilever(m, 0.0));
    CHECK_FALSE(s.jacobian_depends_on_u_only());
  }
  BeamSystem2D damped(swinging_cantilever(BeamMassModel::Lumped, 1e-3));
  CHECK_FALSE(damped.jacobian_depends_on_u_only());
  long n1 = 0, n2 = 0;
  const DynamicResult a = run(BeamMassModel::Corotational, 0.0, false, 0, n1);
  const DynamicResult b = run(BeamMassModel::Corotational, 0.0, true, 0, n2);
  require_bitwise_equal(a, b);
  CHECK(n1 == n2);
}

TEST_CASE("Jacobian reuse across step cutbacks: bitwise the same as re-forming", "[integrator][newton]") {
  // At most 5 Newton iterations per attempt make some steps of dt = 0.05 fail; the halved
  // sub-steps change h (no reuse then) and return to it.
  long r1 = 0, r2 = 0;
  const DynamicResult a = run(BeamMassModel::Lumped, 0.0, false, 8, r1, 0.05, 5);
  const DynamicResult b = run(BeamMassModel::Lumped, 0.0, true, 8, r2, 0.05, 5);
  require_bitwise_equal(a, b);
  INFO("steps " << a.steps << " for 20 nominal");
  CHECK(a.steps > 20);  // some steps were halved
  CHECK(r1 < r2);
}

TEST_CASE("Band assembly (Jacobian straight into the band LDL^T storage): bitwise the sparse path's history", "[integrator][band]") {
  // TimeIntegrationSettings::band_assembly on (default) against off, on the same system:
  // the same sums in the same order and the same factorization, so the same bits. Lumped
  // mass (the combined element kernel), lumped mass with beta damping (evaluate, then the
  // band scatter), point masses and springs (1- and 3-DOF elements), a run with cutbacks
  // (the band refilled after a failed step), and the co-rotational consistent mass, whose
  // unsymmetric Jacobian takes band LU: no band assembly there, the same history.
  for (int variant = 0; variant < 4; ++variant) {
    Model2D m = swinging_cantilever(variant == 3 ? BeamMassModel::Corotational : BeamMassModel::Lumped, variant == 1 ? 1e-3 : 0.0);
    m.add_point_mass(6, 0.3, 0.01);
    m.add_spring(4, U2, 50.0, 0.1);
    DynamicResult r[2];
    bool active[2];
    for (int band = 0; band < 2; ++band) {
      BeamSystem2D sys(m);
      TimeIntegrationSettings s;
      s.dt = variant == 2 ? 0.05 : 0.01;
      s.t_end = 0.5;
      s.max_cutbacks = 6;
      if (variant == 2) s.newton.max_iterations = 4;  // forces halvings of the large steps
      s.band_assembly = band == 1;
      TimeIntegrator ti(sys, s);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
      r[band] = ti.run(zero, zero);
      active[band] = ti.band_assembly_active();
    }
    INFO("variant " << variant);
    CHECK_FALSE(active[0]);
    CHECK(active[1] == (variant != 3));
    require_bitwise_equal(r[0], r[1]);
    if (variant == 2) CHECK(r[1].steps > 10);  // cutbacks happened (10 nominal steps)
  }
}
