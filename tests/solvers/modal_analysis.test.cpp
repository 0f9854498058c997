// Eigenfrequencies and mode shapes (solvers/modal_analysis.hpp, issue #18). Independent
// references:
//  * Euler-Bernoulli cantilever and clamped-clamped beams: beta_i L roots of
//    cos(bL) cosh(bL) = -1 and = +1 (Blevins, "Formulas for natural frequency and mode
//    shape", 1979, table 8-1; the values are also those of modal/beam_modes.hpp),
//    omega_i = (beta_i L)^2 sqrt(EI / (rho A L^4)).
//  * Compressed columns: the Euler loads P_cr = pi^2 EI / (4 L^2) (cantilever) and
//    pi^2 EI / L^2 (pinned-pinned), and for the pinned-pinned column the exact
//    omega_1^2(P) = omega_1^2(0) (1 - P / P_cr) (Galef, J. Acoust. Soc. Am. 44 (1968) 643;
//    exact for simple supports); the FE buckling load from det K = 0 found by bisection on
//    the inertia of K alone (no mass involved).
// Tolerances: the consistent (co-rotational and conventional) masses converge as h^4 in
// omega (measured below: errors fall 15.7-16.0x per halving of h from 8 to 16 elements);
// each tolerance is about twice the error measured at the mesh used.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/solvers/modal_analysis.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

using namespace slidebeam;

namespace {

constexpr double kCantilever[] = {1.875104068711961, 4.694091132974175, 7.854757438237613};
constexpr double kClampedClamped[] = {4.730040744862704, 7.853204624095838};

// EI = 1, rho A = 1, L = 1 (omega_i = (beta_i L)^2); EA = 1e6 puts the first axial mode at
// omega = pi/2 * 1e3, far above the bending modes compared.
BeamSection2D unit_section() {
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = 1e6;
  s.rho = 1e-6;
  return s;
}

enum class Ends { Cantilever, ClampedClamped, PinnedPinned };

Model2D beam_model(int n, Ends ends, BeamMassModel mass = BeamMassModel::Corotational, double axial_load = 0.0) {
  Model2D m;
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, n, unit_section());
  if (ends == Ends::PinnedPinned) {
    m.fix(ids.front(), U1);
    m.fix(ids.front(), U2);
    m.fix(ids.back(), U2);
  } else {
    m.clamp(ids.front());
    if (ends == Ends::ClampedClamped) m.clamp(ids.back());
  }
  m.set_mass_model(mass, mass == BeamMassModel::Lumped);
  if (axial_load != 0.0) m.add_load(ids.back(), U1, -axial_load);  // compression
  return m;
}

ModalResult undeformed_modes(const Model2D& model, int count, ModalMethod method = ModalMethod::Automatic) {
  BeamSystem2D system(model);
  ModalSettings s;
  s.count = count;
  s.method = method;
  return modal_analysis(system, 0.0, Eigen::VectorXd::Zero(system.size()), s);
}

/// Relative errors of omega of the first bending modes against beta^2 (axial modes, far
/// above, are not among the lowest `count`).
std::vector<double> omega_errors(const ModalResult& r, const double* beta, int count) {
  std::vector<double> e;
  for (int i = 0; i < count; ++i) e.push_back(r.omega(i) / (beta[i] * beta[i]) - 1.0);
  return e;
}

/// Modes of a column statically loaded by the axial compression P (load factor 1).
ModalResult loaded_modes(int n, Ends ends, double P, int count = 2) {
  BeamSystem2D system(beam_model(n, ends, BeamMassModel::Corotational, P));
  StaticSettings st;
  st.increments = 1;
  const StaticResult res = solve_static(system, st, {}, [&](double l) { return std::abs(l) * P; });
  INFO(res.message);
  REQUIRE(res.completed);
  ModalSettings s;
  s.count = count;
  return modal_analysis(system, 1.0, res.steps.back().u, s);
}

/// The FE buckling load: the P at which the lowest eigenvalue of K (no mass) crosses zero,
/// by bisection on [lo, hi].
double fe_buckling_load(int n, Ends ends, double lo, double hi) {
  auto lowest_K_eigenvalue = [&](double P) {
    BeamSystem2D system(beam_model(n, ends, BeamMassModel::Corotational, P));
    StaticSettings st;
    st.increments = 1;
    const StaticResult res = solve_static(system, st, {}, [&](double l) { return std::abs(l) * P; });
    if (!res.completed) return 0.0;  // Newton met a singular K: P is the buckling load to round-off
    ResidualSystem::Matrix K, M;
    modal_matrices(system, 1.0, res.steps.back().u, K, M);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(K), Eigen::EigenvaluesOnly);
    return es.eigenvalues()[0];
  };
  for (int it = 0; it < 34; ++it) {  // to 6e-11 of the bracket: closer, K is too near singular for Newton
    const double mid = 0.5 * (lo + hi), l = lowest_K_eigenvalue(mid);
    if (l == 0.0) return mid;
    (l > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("modes: cantilever omega_i converge to beta_i^2 as h^4", "[modes]") {
  for (BeamMassModel mass : {BeamMassModel::Corotational, BeamMassModel::Conventional}) {
    const auto e8 = omega_errors(undeformed_modes(beam_model(8, Ends::Cantilever, mass), 3), kCantilever, 3);
    const auto e16 = omega_errors(undeformed_modes(beam_model(16, Ends::Cantilever, mass), 3), kCantilever, 3);
    // measured at 16 elements: 1.31e-7, 5.11e-6, 3.98e-5 (both consistent mass models)
    CHECK(std::abs(e16[0]) < 3e-7);
    CHECK(std::abs(e16[1]) < 1.1e-5);
    CHECK(std::abs(e16[2]) < 8e-5);
    for (int i = 0; i < 3; ++i) {
      CHECK(e16[i] > 0.0);  // consistent mass: Rayleigh-Ritz bounds from above
      const double ratio = e8[i] / e16[i];  // h^4: 16
      INFO("mode " << i + 1 << ": error ratio 8 -> 16 elements " << ratio);
      CHECK(ratio > 14.0);
      CHECK(ratio < 17.0);
    }
  }
}

TEST_CASE("modes: clamped-clamped omega_i match beta_i^2", "[modes]") {
  const ModalResult r = undeformed_modes(beam_model(16, Ends::ClampedClamped), 2);
  const auto e = omega_errors(r, kClampedClamped, 2);
  // measured at 16 elements: 5.30e-6 and 4.01e-5 (h^4)
  CHECK(std::abs(e[0]) < 1.1e-5);
  CHECK(std::abs(e[1]) < 8e-5);
  CHECK(e[0] > 0.0);
  // the first clamped-clamped mode is symmetric about mid-span: u2 at nodes 4 and 12 equal
  BeamSystem2D system(beam_model(16, Ends::ClampedClamped));
  const Eigen::VectorXd phi = system.expand(r.shapes.col(0));
  CHECK(phi[system.dofs().index(4, U2)] == Approx(phi[system.dofs().index(12, U2)]).epsilon(1e-8));
  Eigen::Index imax = 0;
  r.shapes.col(0).cwiseAbs().maxCoeff(&imax);
  CHECK(r.shapes(imax, 0) > 0.0);  // sign convention: the largest entry is positive
}

TEST_CASE("modes: shapes are mass-normalized and M-orthogonal", "[modes]") {
  BeamSystem2D system(beam_model(10, Ends::Cantilever));
  ModalSettings s;
  s.count = 4;
  const ModalResult r = modal_analysis(system, 0.0, Eigen::VectorXd::Zero(system.size()), s);
  ResidualSystem::Matrix K, M;
  modal_matrices(system, 0.0, Eigen::VectorXd::Zero(system.size()), K, M);
  const Eigen::MatrixXd G = r.shapes.transpose() * (M * r.shapes);
  CHECK((G - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff() < 1e-10);
  const Eigen::MatrixXd W = r.shapes.transpose() * (K * r.shapes);
  for (int i = 0; i < 4; ++i) CHECK(W(i, i) == Approx(r.omega2[i]).epsilon(1e-10));
  CHECK(r.method == "dense");
  CHECK(r.unstable_count() == 0);
}

#if SLIDEBEAM_HAVE_SPECTRA
TEST_CASE("modes: the sparse shift-invert path agrees with the dense one", "[modes]") {
  const Model2D model = beam_model(40, Ends::Cantilever);
  const ModalResult d = undeformed_modes(model, 5, ModalMethod::Dense);
  const ModalResult s = undeformed_modes(model, 5, ModalMethod::Sparse);
  REQUIRE(s.count() == 5);
  CHECK_THAT(s.method, Catch::Matchers::StartsWith("sparse"));
  for (int i = 0; i < 5; ++i) {
    // the dense solver's round-off, eps x the largest omega^2 (the axial modes, 2e10 here):
    // 4e-9 relative on omega_2^2 measured
    CHECK(s.omega2[i] == Approx(d.omega2[i]).epsilon(1e-7));
    CHECK((s.shapes.col(i) - d.shapes.col(i)).cwiseAbs().maxCoeff() < 1e-5 * d.shapes.col(i).cwiseAbs().maxCoeff());
  }
  // automatic above dense_limit; 200 elements: the h^4 error is 1e-11, the round-off of
  // shift-invert about 1e-9 (measured at 128 and 256 elements: <= 1e-8 on modes 1-3)
  BeamSystem2D big(beam_model(200, Ends::Cantilever));
  ModalSettings ms;
  ms.count = 3;
  ms.dense_limit = 100;
  const ModalResult b = modal_analysis(big, 0.0, Eigen::VectorXd::Zero(big.size()), ms);
  CHECK_THAT(b.method, Catch::Matchers::StartsWith("sparse"));
  for (double x : omega_errors(b, kCantilever, 3)) CHECK(std::abs(x) < 1e-7);
}
#else
TEST_CASE("modes: without Spectra the sparse method is refused and the dense one used", "[modes]") {
  CHECK_THROWS_AS(undeformed_modes(beam_model(8, Ends::Cantilever), 2, ModalMethod::Sparse), InputError);
  BeamSystem2D big(beam_model(100, Ends::Cantilever));  // 300 DOFs, above dense_limit
  ModalSettings ms;
  ms.count = 3;
  ms.dense_limit = 100;
  const ModalResult b = modal_analysis(big, 0.0, Eigen::VectorXd::Zero(big.size()), ms);
  CHECK(b.method == "dense");
  // the dense round-off, 1e-8 at 64 and 1.2e-7 at 128 elements (docs/modes.md), bounds these
  for (double x : omega_errors(b, kCantilever, 3)) CHECK(std::abs(x) < 3e-7);
}
#endif

TEST_CASE("modes: a compressed column's omega_1^2 falls to zero at the buckling load", "[modes]") {
  SECTION("cantilever column: P_cr = pi^2 EI / (4 L^2)") {
    const double euler = M_PI * M_PI / 4.0;
    const double Pfe = fe_buckling_load(16, Ends::Cantilever, 0.5 * euler, 1.5 * euler);
    // measured 2.6e-6 above: the axial strain P / EA = 2.5e-6 of this extensible column (the
    // cubic elements' h^4 error is 1e-8 at 16 elements)
    CHECK(Pfe == Approx(euler).epsilon(5e-6));
    const double w0 = loaded_modes(16, Ends::Cantilever, 0.0, 1).omega2[0];
    // omega_1^2 -> 0 linearly near P_cr: at 0.999 P_cr and 1.001 P_cr it has fallen below
    // 1 % and changed sign; beyond it is reported unstable, not dropped
    const ModalResult below = loaded_modes(16, Ends::Cantilever, 0.999 * Pfe);
    const ModalResult above = loaded_modes(16, Ends::Cantilever, 1.001 * Pfe);
    CHECK(below.omega2[0] > 0.0);
    CHECK(below.omega2[0] < 0.01 * w0);
    CHECK(above.omega2[0] < 0.0);
    CHECK(above.stability[0] == ModeStability::Unstable);
    CHECK(std::isnan(above.omega(0)));
    CHECK(above.growth_rate(0) == Approx(std::sqrt(-above.omega2[0])));
    CHECK(above.stability[1] == ModeStability::Stable);
    // the cantilever's relation is close to, not exactly, linear: at P = P_cr / 2 the ratio
    // is 0.5 within a few per cent (measured 0.51964 at 8, 16 and 32 elements)
    const double half = loaded_modes(16, Ends::Cantilever, 0.5 * Pfe, 1).omega2[0] / w0;
    CHECK(half == Approx(0.5).margin(0.03));
  }
  SECTION("pinned-pinned column: omega_1^2(P) = omega_1^2(0) (1 - P / P_cr) exactly") {
    const double euler = M_PI * M_PI;
    const double w0 = loaded_modes(16, Ends::PinnedPinned, 0.0, 1).omega2[0];
    CHECK(std::sqrt(w0) == Approx(euler).epsilon(2.5e-6));  // omega_1 = pi^2 sqrt(EI/rhoA)/L^2 (measured 1.03e-6)
    for (double f : {0.25, 0.5, 0.75, 0.95}) {
      const double ratio = loaded_modes(16, Ends::PinnedPinned, f * euler, 1).omega2[0] / w0;
      INFO("P / P_cr = " << f);
      // measured 4.8e-6 .. 1.2e-5 at 16 elements, 4.3e-6 .. 1.0e-5 at 32: not a mesh error
      // but the axial shortening P / EA (1e-5 at 0.95 P_cr) of this extensible column
      CHECK(ratio == Approx(1.0 - f).margin(2.5e-5));
    }
  }
}

TEST_CASE("modes: a massless free DOF is refused by name", "[modes]") {
  // a static model's beams (rho = 0) with a point mass at the tip: the inner nodes have no mass
  Model2D m;
  BeamSection2D sec = unit_section();
  sec.rho = 0.0;
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, 4, sec);
  m.clamp(ids.front());
  m.add_point_mass(ids.back(), 1.0);
  BeamSystem2D system(m);
  auto name = [&](int eq) {
    const int g = system.dofs().global_of_equation(eq);
    return "node " + std::to_string(g / 3) + " " + dof2d_name(g % 3);
  };
  try {
    modal_analysis(system, 0.0, Eigen::VectorXd::Zero(system.size()), ModalSettings{}, name);
    FAIL("no error");
  } catch (const AnalysisError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Matchers::Contains("10 free DOFs have no mass"));  // nodes 1-3 and the tip's rotation
    CHECK_THAT(msg, Catch::Matchers::Contains("node 1 u1"));
    CHECK_THAT(msg, Catch::Matchers::Contains("and 2 more"));
  }
  // mass and rotary inertia at every free node: the same beams now have modes
  m.add_point_mass(ids.back(), 0.0, 0.1);
  m.add_point_mass(1, 1.0, 0.1);
  m.add_point_mass(2, 1.0, 0.1);
  m.add_point_mass(3, 1.0, 0.1);
  BeamSystem2D lumped(m);
  const ModalResult r = modal_analysis(lumped, 0.0, Eigen::VectorXd::Zero(lumped.size()), ModalSettings{2});
  CHECK(r.count() == 2);
  CHECK_THROWS_AS(modal_analysis(system, 0.0, Eigen::VectorXd::Zero(system.size()), ModalSettings{0}), InputError);
}

TEST_CASE("modes: a sliding beam at a frozen length is a cantilever of that length", "[modes]") {
  // L = 0.5 m of the dissertation's beam (chapters 4-6): omega_i = beta_i^2 sqrt(EI/rhoA) / L^2
  BeamSection2D s;
  s.E = 68.96e9;
  s.I = 1.059e-11;
  s.A = 4.3434e-5;
  s.rho = 3144.3858;
  const double L = 0.5;
  SlidingBeamOptions opt;
  opt.elements = 16;
  SlidingBeamSystem<SlidingCorotationalBeam2D> system(SlidingCorotationalBeam2D(s), AxialMotion::quadratic(L, 0.0, 0.0), opt);
  ModalSettings ms;
  ms.count = 3;
  const ModalResult r = modal_analysis(system, 0.0, Eigen::VectorXd::Zero(system.size()), ms);
  const double c = std::sqrt(s.EI() / (s.rho * s.A)) / (L * L);
  // the same h^4 errors as the frame cantilever at 16 elements (1.3e-7, 5.1e-6, 4.0e-5)
  CHECK(r.omega(0) / (kCantilever[0] * kCantilever[0] * c) - 1.0 == Approx(0.0).margin(3e-7));
  CHECK(r.omega(1) / (kCantilever[1] * kCantilever[1] * c) - 1.0 == Approx(0.0).margin(1.1e-5));
  CHECK(r.omega(2) / (kCantilever[2] * kCantilever[2] * c) - 1.0 == Approx(0.0).margin(8e-5));
}

TEST_CASE("modes: a free-free beam has three neutral rigid-body modes, then beta L = 4.730", "[modes]") {
  // free-free bending roots equal the clamped-clamped ones (cos bL cosh bL = 1; Blevins table 8-1)
  Model2D m;
  m.add_straight_beam({0, 0}, {1, 0}, 16, unit_section());
  m.add_spring(0, U1, 0.0);  // a model needs a support; a spring of stiffness 0 holds nothing
  for (ModalMethod method : {ModalMethod::Dense, ModalMethod::Sparse}) {
#if !SLIDEBEAM_HAVE_SPECTRA
    if (method == ModalMethod::Sparse) continue;
#endif
    BeamSystem2D system(m);
    ModalSettings s;
    s.count = 5;
    s.method = method;
    const ModalResult r = modal_analysis(system, 0.0, Eigen::VectorXd::Zero(system.size()), s);
    INFO(r.method);
    for (int i = 0; i < 3; ++i) CHECK(r.stability[static_cast<std::size_t>(i)] == ModeStability::Neutral);
    CHECK(r.stability[3] == ModeStability::Stable);
    // 16 elements, dense and sparse alike: measured 5.24e-6 and 3.93e-5 (h^4, as clamped-clamped)
    CHECK(r.omega(3) / (kClampedClamped[0] * kClampedClamped[0]) - 1.0 == Approx(0.0).margin(1.1e-5));
    CHECK(r.omega(4) / (kClampedClamped[1] * kClampedClamped[1]) - 1.0 == Approx(0.0).margin(8e-5));
  }
}
