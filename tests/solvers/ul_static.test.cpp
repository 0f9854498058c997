// Static verification of the updated Lagrangian (UL) beams (dissertation section 2.1.1.7):
// cantilever under an end moment and under a tip load against the exact elastica
// (tests/REFERENCES.md; tests/reference/elastica.hpp) and the co-rotational element (CGSM), with
// the UL accuracy limit ML/(2 pi EI) >= 0.5 shown; the 45-degree bend (tests/REFERENCES.md,
// Bathe & Bolourchi 1979) with the 3D UL system against the published tip displacement and
// a peer code (OpenSeesPy 3.7.1.2, 3D corotational elasticBeamColumn,
// benchmarks/compare_opensees_3d.py), and at 32 and 64 elements against the mesh limit; a 3D
// straight cantilever loaded in two planes
// against the planar UL element in each plane.
//
// The planar UL kernel is not yet wired into BeamSystem2D (another engineer does that), so
// the planar runs use the small test-only system below (same DofMap/ElementGroup/assembler
// machinery, commit_state calls each element's commit).
// Tolerances: the measured values (printed with -s) plus a margin of ~30 % of the UL error;
// the UL error is dominated by the load-increment size (it is first order in the increment:
// halving the increments roughly halves to quarters it), see docs/updated-lagrangian.md.
#include <catch2/catch.hpp>
#include <Eigen/Core>
#include <cmath>

#include "reference/elastica.hpp"
#include "slidebeam/frame/beam_system3d.hpp"
#include "slidebeam/fem/dof_map.hpp"
#include "slidebeam/fem/element_group.hpp"
#include "slidebeam/fem/sparse_assembler.hpp"
#include "slidebeam/elements/ul_beam2d.hpp"
#include "slidebeam/solvers/static_analysis.hpp"
#include "solvers/cantilever_fixture.hpp"

using namespace slidebeam;

namespace {
class PlanarULCantilever : public ResidualSystem {
 public:
  // Straight cantilever from (0,0) to (L,0), n elements, clamped at node 0, tip loads (fx, fy, m) x t.
  PlanarULCantilever(int n, double L, const BeamSection2D& sec, double G, Eigen::Vector3d tip)
      : dofs_(n + 1, 3), tip_(tip), n_(n) {
    for (int d = 0; d < 3; ++d) dofs_.fix(0, d);
    for (int e = 0; e < n; ++e) {
      std::array<int, 6> g{};
      for (int d = 0; d < 3; ++d) { g[d] = dofs_.index(e, d); g[3 + d] = dofs_.index(e + 1, d); }
      group_.add(UpdatedLagrangianBeam2D(Eigen::Vector2d(L * e / n, 0), Eigen::Vector2d(L * (e + 1) / n, 0), sec, G), g);
    }
    std::vector<std::vector<int>> eqs;
    group_.append_equations(eqs, [&](int g) { return dofs_.equation(g); });
    asm_ = SparseAssembler(dofs_.num_free(), eqs);
    full_ = Vector::Zero(dofs_.num_total());
  }
  int size() const override { return dofs_.num_free(); }
  bool symmetric() const override { return true; }
  Matrix make_jacobian() const override { return asm_.make_matrix(); }
  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic,
                const JacobianCoefficients& c, Vector* R, Matrix* J) override {
    Vector fu = expand(u), fv = expand(v), fa = expand(a);
    if (J) SparseAssembler::set_zero(*J);
    Vector fr = Vector::Zero(dofs_.num_total());
    group_.assemble(t, fu, fv, fa, dynamic, c, R ? &fr : nullptr, J, asm_);
    if (R) {
      for (int d = 0; d < 3; ++d) fr[dofs_.index(n_, d)] -= t * tip_[d];
      R->resize(size());
      for (int eq = 0; eq < size(); ++eq) (*R)[eq] = fr[dofs_.global_of_equation(eq)];
    }
  }
  void commit_state(double, const Vector& u, const Vector&, const Vector&) override {
    const Vector fu = expand(u);
    for (std::size_t e = 0; e < group_.size(); ++e) {
      Eigen::Matrix<double, 6, 1> ue;
      for (int i = 0; i < 6; ++i) ue[i] = fu[group_.dofs()[e][i]];
      group_.elements()[e].commit(ue);
    }
  }
  Vector expand(const Vector& free) const {
    Vector full = Vector::Zero(dofs_.num_total());
    const auto& f = dofs_.free_dofs();
    for (std::size_t i = 0; i < f.size(); ++i) full[f[i]] = free[static_cast<Eigen::Index>(i)];
    return full;
  }
  Eigen::Vector3d tip(const Vector& u) const { Vector f = expand(u); return f.segment<3>(dofs_.index(n_, 0)); }
  DofMap dofs_;
  Eigen::Vector3d tip_;
  int n_;
  ElementGroup<UpdatedLagrangianBeam2D> group_;
  SparseAssembler asm_;
  Vector full_;
};

BeamSection2D unit2d() {
  BeamSection2D s;
  s.E = 1;
  s.I = 1;
  s.A = 1e4;  // slenderness L/r = 100; axial strain <= 1e-4 EI/L^2 per unit load
  return s;
}

/// Planar UL cantilever (L = 1, EI = 1), tip loads (fx, fy, m); returns (x, y, theta) of the tip.
Eigen::Vector3d ul_cantilever(int n, int inc, Eigen::Vector3d load, NewtonMethod method = NewtonMethod::Full,
                              bool* ok = nullptr) {
  PlanarULCantilever sys(n, 1.0, unit2d(), 0.5, load);
  StaticSettings st;
  st.increments = inc;
  st.newton.method = method;
  st.newton.max_iterations = 100;
  const double scale = load.norm();
  const StaticResult r = solve_static(sys, st, {}, [&](double l) { return std::abs(l) * scale; });
  if (ok) *ok = r.completed;
  Eigen::Vector3d t = sys.tip(r.steps.back().u);
  t[0] += 1.0;
  return t;
}

/// The 45-degree bend (tests/REFERENCES.md): arc of radius 100 in in the x-y plane from the
/// clamp at the origin (tangent +x, centre (0, 100, 0)), 1 x 1 in square, E = 1e7 psi,
/// G = 5e6 psi, J = 0.140577 in^4 (St Venant constant of a square, 0.1406 a^4), tip load
/// 600 lb along +z. Returns the tip displacement (ux, uy, uz).
Eigen::Vector3d bend45(int n, int inc, bool* ok, int max_iterations = 30, int* steps = nullptr) {
  BeamSection3D s;
  s.E = 1e7;
  s.G = 5e6;
  s.A = 1;
  s.Iy = s.Iz = 1.0 / 12;
  s.J = 0.140577;
  Model3D m;
  std::vector<int> ids;
  for (int i = 0; i <= n; ++i) {
    const double ph = M_PI / 4 * i / n;
    ids.push_back(m.add_node(100 * std::sin(ph), 100 * (1 - std::cos(ph)), 0));
  }
  for (int i = 0; i < n; ++i) m.add_beam(ids[i], ids[i + 1], s, Eigen::Vector3d(0, 0, 1));
  m.clamp(ids[0]);
  m.add_load(ids.back(), UZ, 600.0);
  BeamSystem3D sys(m);
  StaticSettings st;
  st.increments = inc;
  // As in examples/bend45.toml: 30 iterations, a slow increment halved (none is since the
  // rigid rotation of the increment is removed from the local DOFs).
  st.newton.max_iterations = max_iterations;
  st.max_cutbacks = 8;
  const StaticResult r = solve_static(sys, st, {}, [&](double l) { return std::abs(l) * 600; });
  *ok = r.completed;
  if (steps) *steps = r.converged_states;
  if (!r.completed) WARN("bend45 " << n << "/" << inc << ": " << r.message);
  return sys.displacement(ids.back(), r.steps.back().u);
}
}  // namespace

TEST_CASE("UL end moment: accurate for small a, fails for ML/(2 pi EI) >= 0.5 (CC does not)", "[ul][static][end-moment]") {
  // Exact arc: x = sin(a)/a, y = (1 - cos a)/a (tests/REFERENCES.md). 8 elements, 60 increments
  // (the dissertation's mesh). Measured UL tip errors (|dx|, L = 1): 3.70e-4, 4.40e-3,
  // 2.93e-2, 1.15e-1 for a/2pi = 0.1, 0.25, 0.5, 1.0; CGSM co-rotational <= 2.2e-5.
  const double fr[4] = {0.1, 0.25, 0.5, 1.0}, bound[4] = {5e-4, 6e-3, 4e-2, 0.15};
  double err[4];
  for (int i = 0; i < 4; ++i) {
    const double a = 2 * M_PI * fr[i];
    const auto ex = reference::cantilever_end_moment(a);
    bool ok = false;
    const Eigen::Vector3d t = ul_cantilever(8, 60, {0, 0, a}, NewtonMethod::Full, &ok);
    REQUIRE(ok);
    err[i] = std::hypot(t[0] - ex.x, t[1] - ex.y);
    const auto cc = testing::solve_cantilever(8, StrainMeasure::GreenLagrange, 0, 0, a, 60, NewtonMethod::Full, 30, 1e4);
    const double ecc = std::hypot(cc.x - ex.x, cc.y - ex.y);
    WARN("a/2pi=" << fr[i] << " UL tip error " << err[i] << " (rotation " << t[2] << " vs " << a << "), CC error " << ecc);
    CHECK(err[i] < bound[i]);
    CHECK(ecc < 3e-5);
  }
  // The failure is shown, not hidden: at a = 2 pi the UL tip is 0.11 L from the root
  // (exact 0) and its rotation 5.64 rad instead of 6.28.
  CHECK(err[3] > 0.08);
  CHECK(err[2] > 50 * 3e-5);  // at a = pi the UL error is > 50x the CC error
}

TEST_CASE("UL end moment: convergence with elements and increments (4 vs 8, 30 vs 60)", "[ul][static][end-moment]") {
  // a = pi/2 (a/2pi = 0.25). Measured errors: 4/30 5.15e-2, 4/60 1.68e-2, 8/30 1.68e-2,
  // 8/60 4.40e-3: doubling increments or elements each reduces the error by 3-4x.
  const double a = M_PI / 2;
  const auto ex = reference::cantilever_end_moment(a);
  auto e = [&](int n, int inc) {
    const Eigen::Vector3d t = ul_cantilever(n, inc, {0, 0, a});
    return std::hypot(t[0] - ex.x, t[1] - ex.y);
  };
  const double e430 = e(4, 30), e460 = e(4, 60), e830 = e(8, 30), e860 = e(8, 60);
  WARN("end moment a=pi/2 errors 4/30 " << e430 << " 4/60 " << e460 << " 8/30 " << e830 << " 8/60 " << e860);
  CHECK(e460 < e430 / 2.5);
  CHECK(e830 < e430 / 2.5);
  CHECK(e860 < e460 / 2.5);
  CHECK(e860 < e830 / 2.5);
}

TEST_CASE("UL tip load: vs the elastica table and the co-rotational element", "[ul][static][tip-load]") {
  // tests/REFERENCES.md (Mattiasson 1981), k = PL^2/EI. 8 elements, 60 increments. Measured UL
  // relative errors of v: 2.0e-4, 7.5e-4, 2.0e-3, 3.1e-3 (k = 1, 2, 5, 10); of theta <= 1.4e-3;
  // CC (same EA = 1e4, whose extension P/EA is in both) 1e-4 .. 9.4e-4.
  struct Row { double k, v, u, theta, bound; };
  const Row table[] = {{1, 0.30172077, 0.05643324, 0.46135195, 3e-4},
                       {2, 0.49345748, 0.16064172, 0.78174983, 1e-3},
                       {5, 0.71379152, 0.38762836, 1.21536811, 2.7e-3},
                       {10, 0.81060902, 0.55499559, 1.43028553, 4e-3}};
  for (const Row& r : table) {
    bool ok = false;
    const Eigen::Vector3d t = ul_cantilever(8, 60, {0, r.k, 0}, NewtonMethod::Full, &ok);
    REQUIRE(ok);
    const auto cc = testing::solve_cantilever(8, StrainMeasure::GreenLagrange, 0, r.k, 0, 60, NewtonMethod::Full, 30, 1e4);
    const double ev = std::abs(t[1] - r.v) / r.v, eth = std::abs(t[2] - r.theta) / r.theta;
    const double evcc = std::abs(cc.y - r.v) / r.v;
    WARN("k=" << r.k << " UL v " << t[1] << " (rel err " << ev << "), u " << 1 - t[0] << ", theta " << t[2] << " (rel err "
              << eth << "); CC v rel err " << evcc);
    CHECK(ev < r.bound);
    CHECK(eth < 2e-3);
    CHECK(std::abs((1 - t[0]) - r.u) / r.u < 5e-3);
    CHECK(evcc < 1.2e-3);  // EA = 1e4: extensibility P/EA <= 1e-3, shared by both elements
  }
  // Increments and elements: k = 10, measured v errors 4/30 9.3e-3, 8/30 2.9e-3, 8/60 3.1e-3,
  // 4/60 1.05e-2: here the element count dominates (4 -> 8 elements: 3x better).
  const double v4 = ul_cantilever(4, 60, {0, 10, 0})[1], v8 = ul_cantilever(8, 60, {0, 10, 0})[1];
  CHECK(std::abs(v8 - 0.81060902) < std::abs(v4 - 0.81060902) / 2.5);
}

TEST_CASE("UL modified Newton (tangent of the last equilibrium state) reaches the full-Newton answer", "[ul][static]") {
  // The dissertation's procedure: same equilibrium equations, so the same converged states
  // (to the Newton tolerance), more iterations. Measured limitation: with the slender
  // section of the other tests (EA = 1e4 EI/L^2) modified Newton does not converge in the
  // first of 60 increments (the stress-free tangent lacks the axial-bending coupling; 240
  // increments do converge, 3844 iterations); with EA = 100 EI/L^2 it converges at 60.
  auto run = [](NewtonMethod m, int* its) {
    BeamSection2D s = unit2d();
    s.A = 100;
    PlanarULCantilever sys(8, 1.0, s, 0.5, {0, 0, M_PI / 2});
    StaticSettings st;
    st.increments = 60;
    st.newton.method = m;
    st.newton.max_iterations = 100;
    const StaticResult r = solve_static(sys, st, {}, [](double l) { return std::abs(l) * M_PI / 2; });
    REQUIRE(r.completed);
    *its = r.total_iterations();
    return sys.tip(r.steps.back().u);
  };
  int i1 = 0, i2 = 0;
  const Eigen::Vector3d a = run(NewtonMethod::Full, &i1), b = run(NewtonMethod::Modified, &i2);
  WARN("full Newton " << i1 << " iterations, modified " << i2);
  CHECK((a - b).norm() < 1e-7);
  CHECK(i2 > i1);
}

TEST_CASE("UL 45-degree bend: 8 elements at the peer, within 2 % of the published tip", "[ul][static][bend45]") {
  // Axes: bend in the x-y plane, load +z. Published (Bathe & Bolourchi 1979, tests/REFERENCES.md)
  // in these axes: (-23.5, -13.4, 53.4) in. Peer (OpenSeesPy 3.7.1.2 corotational, 8 el.,
  // 60 inc., benchmarks/compare_opensees_3d.py): (-23.8198, -13.7172, 53.6779).
  // Measured UL 8 el./60 inc.: (-23.802, -13.654, 53.642), 60 load steps, no cutback: 1.1e-3
  // of the peer (relative distance), and 1.3 %, 1.9 %, 0.45 % from the published components
  // (which the mesh-converged solution, below, is 1.4 %, 2.5 %, 0.38 % from).
  bool ok = false;
  int steps = 0;
  const Eigen::Vector3d d = bend45(8, 60, &ok, 30, &steps);
  REQUIRE(ok);
  WARN("45-degree bend UL 8/60 tip displacement " << d.transpose());
  CHECK(steps == 61);  // the unloaded state and 60 increments: no cutback
  const Eigen::Vector3d peer(-23.8198, -13.7172, 53.6779);
  CHECK((d - peer).norm() / peer.norm() < 2e-3);
  CHECK(std::abs(d.x() + 23.5) / 23.5 < 0.015);
  CHECK(std::abs(d.y() + 13.4) / 13.4 < 0.025);
  CHECK(std::abs(d.z() - 53.4) / 53.4 < 0.006);
  // Increment size: 30 increments give the 60-increment tip to 3e-5 relative (measured
  // (-23.801, -13.652, 53.638)); 4 elements converge too (measured (-23.76, -13.42, 53.77);
  // the peer's 4-element tip has uz 53.91: both meshes approach from above in z).
  bool ok4 = false, ok30 = false;
  const Eigen::Vector3d d4 = bend45(4, 60, &ok4), d30 = bend45(8, 30, &ok30);
  REQUIRE(ok4);
  REQUIRE(ok30);
  WARN("4/60 " << d4.transpose() << "   8/30 " << d30.transpose());
  CHECK((d30 - d).norm() / d.norm() < 2e-4);
  CHECK(d4.z() > d.z());
}

TEST_CASE("UL 45-degree bend: 32 and 64 elements converge in 60 increments to the mesh limit", "[ul][static][bend45]") {
  // Before the increment's rigid rotation was removed from the local DOFs
  // (incremental_corotation3d.hpp), 32 elements stopped at load factor 0.38 and 64 at 0.23
  // (docs/updated-lagrangian.md, "Mesh refinement"). Mesh limit: the peer's 128-element tip
  // (OpenSeesPy 3.7.1.2 corotational, 60 inc., benchmarks/compare_opensees_3d.py)
  // (-23.8171, -13.7309, 53.6046), given to 5e-5 (1e-6 relative); our 256-element tip
  // (-23.8171, -13.7310, 53.6043) agrees to 6e-6. Measured relative distances from it:
  // 32 el. 8.6e-5, 64 el. 1.8e-5 (ratio 4.6: about second order in the element length);
  // the peer's own 32 and 64-element tips are 7.5e-5 and 1.9e-5 from ours.
  const Eigen::Vector3d limit(-23.8171, -13.7309, 53.6046);
  double err[2];
  int k = 0;
  for (int n : {32, 64}) {
    bool ok = false;
    int steps = 0;
    const Eigen::Vector3d d = bend45(n, 60, &ok, 30, &steps);
    REQUIRE(ok);
    CHECK(steps == 61);
    err[k++] = (d - limit).norm() / limit.norm();
    WARN("45-degree bend UL " << n << "/60 tip " << d.transpose() << ", relative distance to the mesh limit " << err[k - 1]);
  }
  CHECK(err[0] < 2e-4);
  CHECK(err[1] < 5e-5);
  CHECK(err[0] / err[1] > 3.0);
  CHECK(err[0] / err[1] < 6.0);
}

TEST_CASE("UL 3D straight cantilever loaded in two planes = planar UL in each plane", "[ul][static][ul3d]") {
  // EIz = 1 (x-y plane), EIy = 2 (x-z plane), tip loads Fy = k, Fz = 2k: both planes
  // deflect k/3 (linear). Small rotations (k = 0.01, tip rotation 0.005): the planes are
  // coupled only at second order in the rotations; measured differences 1.2e-5, 6.6e-6.
  const double k = 0.01;
  BeamSection3D s3;
  s3.E = 1;
  s3.G = 0.5;
  s3.A = 1e4;
  s3.Iz = 1;
  s3.Iy = 2;
  s3.J = 1.5;
  Model3D m;
  const auto ids = m.add_straight_beam({0, 0, 0}, {1, 0, 0}, 8, s3, {0, 1, 0});
  m.clamp(ids[0]);
  m.add_load(ids.back(), UY, k);
  m.add_load(ids.back(), UZ, 2 * k);
  BeamSystem3D sys(m);
  StaticSettings st;
  st.increments = 10;
  const StaticResult r = solve_static(sys, st, {}, [&](double l) { return l * k; });
  REQUIRE(r.completed);
  const Eigen::Vector3d d = sys.displacement(ids.back(), r.steps.back().u);
  BeamSection2D sz = unit2d();
  sz.I = 2;
  PlanarULCantilever py(8, 1.0, unit2d(), 0.5, {0, k, 0}), pz(8, 1.0, sz, 0.5, {0, 2 * k, 0});
  const StaticResult ry = solve_static(py, st), rz = solve_static(pz, st);
  const double vy = py.tip(ry.steps.back().u)[1], vz = pz.tip(rz.steps.back().u)[1];
  CHECK(std::abs(d.y() / vy - 1) < 3e-5);
  CHECK(std::abs(d.z() / vz - 1) < 3e-5);
  CHECK(vy == Approx(k / 3).epsilon(3e-4));  // linear theory P L^3 / 3 EI, geometric softening ~ k^2
  // The nodal orientation after the proper rotation update: the tip triad turned about
  // (0, -2, 1)/sqrt(5)-ish by ~ theta = P L^2 / 2 EI in each plane.
  const Eigen::AngleAxisd aa(sys.orientation(ids.back()));
  CHECK(aa.angle() == Approx(std::hypot(k / 2, 2 * k / 4)).epsilon(2e-3));
}
