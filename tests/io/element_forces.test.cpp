// The section forces at both element ends ([output] forces = true; fem/element_forces.hpp:
// N, V, M in the co-rotated axes, the part beyond the section acting on the part before).
// Expected values, none from this code's own output:
//  * a cantilever under a dead transverse tip load P: the free part beyond any section is
//    in equilibrium, so at every element end the force is (0, P) in global axes and the
//    moment P (x_tip - x) about the section point, x taken from the deformed nodes (exact
//    statics, to the Newton tolerance); the root moment P x_tip against the elastica's
//    x_tip/L = 0.44500440225 at k = 10 (tests/REFERENCES.md, shooting at 30 digits);
//  * the balance of neighbouring elements at a free unloaded node (Newton's third law: the
//    node's equilibrium equation, again to the Newton tolerance);
//  * a straight column and a truss bar under an axial end load: N = the load;
//  * a sliding beam: element 0's root forces are minus the exit reaction columns
//    (SlidingBeamSystem::exit_reaction, from the assembled exit equations), and the free
//    part's statics gives the root moment P (L + tip_u1).
// Tolerances: Newton's energy test leaves residual forces of ~1e-10 of the load here
// (measured below, see each check), so 1e-8 relative. Everything is in the namespace
// element_forces_test (the io tests share unity translation units).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/io/case_overrides.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/io/forces_csv.hpp"
#include "slidebeam/solvers/static_analysis.hpp"
#include "support/example_files.hpp"

using namespace slidebeam;
using namespace slidebeam::io;

namespace element_forces_test {

struct Recorded {
  RunOutcome out;
  std::vector<NodalShape2D> shapes;
  std::vector<ElementForces2D> forces;
};

Recorded run(const CaseSpec& c) {
  Recorded r;
  r.out = run_case(
      c, {}, {}, true, [&](const NodalShape2D& s) { r.shapes.push_back(s); }, [&](const ElementForces2D& f) { r.forces.push_back(f); });
  return r;
}

CaseSpec example_with(const char* name, const std::vector<std::string>& sets) {
  std::vector<CaseOverride> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  return parse_case_with_overrides(slidebeam::test::example_text(name), name, ov);
}

double column(const RunOutcome& o, std::size_t row, const std::string& name) {
  const int j = o.table.column(name);
  REQUIRE(j >= 0);
  return o.table.rows[row][static_cast<std::size_t>(j)];
}

/// Global force (x, y) of a section from its local (N, V) and the element chord from a to b.
Eigen::Vector2d global_force(double N, double V, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e1 = (b - a).normalized(), e2(-e1.y(), e1.x());
  return N * e1 + V * e2;
}

Eigen::Vector2d node(const NodalShape2D& s, int k) { return {s.x[k], s.y[k]}; }

/// The updated Lagrangian beam takes the k = 10 load in 60 increments (examples/ul-tip-load.toml).
std::string increments(const std::string& formulation) { return formulation == "ul" ? "analysis.increments=60" : "analysis.increments=10"; }


TEST_CASE("element forces: the tip-loaded elastica's free part is in equilibrium at every element end", "[io][forces]") {
  // tip-load example: L = 100 in, P = 833.33 lb = 10 EI/L^2 upward at the tip (k = 10). The
  // part beyond a section at x carries the tip load: on the part before it, the force
  // (0, P) and the moment P (x_tip - x). Measured largest errors of the co-rotational
  // beams (CGSM, CESM at 16 and 64 elements): moment <= 2e-13 P L, force <= 1e-10 P
  // (Newton's energy test, and the round-off of the axial strain, (EA/lo) eps_machine L =
  // 1.4e-7 lb at 64 elements), so 1e-8 is a safe margin that still fails on any missing or
  // mis-signed term. The updated Lagrangian beam's forces meet the same 1e-8 (6e-12, 6e-11
  // measured), its moments do not: its end moments balance its end forces in the deformed
  // configuration only to the accuracy of its moderate-rotation kinematics (the strains of
  // (2.1.7)-(2.1.14) are not invariant under a finite rotation within the increment), a
  // discretisation error measured as 5.2e-4 P L at 16 and 1.6e-4 P L at 64 elements; it is
  // checked to 1e-3 P L and to shrink with the mesh.
  const double P = 833.33333333333333, L = 100.0;
  double ul_moment_error[2] = {0.0, 0.0};
  for (const char* f : {"cgsm", "cesm", "ul"}) {
    for (const char* n : {"16", "64"}) {
      CAPTURE(f, n);
      const Recorded r = run(example_with("tip-load", {"output.shape=true", "output.forces=true", "output.reactions=true",
                                                       std::string("mesh.elements=") + n, std::string("mesh.formulation=") + f,
                                                       increments(f)}));
      INFO(r.out.message);
      REQUIRE(r.out.completed);
      REQUIRE(r.forces.size() == r.out.table.rows.size());
      const NodalShape2D& s = r.shapes.back();
      const ElementForces2D& F = r.forces.back();
      CHECK(F.time == column(r.out, r.out.table.rows.size() - 1, "load_factor"));
      const int ne = F.elements();
      REQUIRE(ne == std::stoi(n));
      const double x_tip = s.x[ne];
      double moment_error = 0.0, force_error = 0.0;  // largest over the element ends
      for (int e = 0; e < ne; ++e) {
        const Eigen::Vector2d a = node(s, e), b = node(s, e + 1);
        moment_error = std::max({moment_error, std::abs(F.M1[e] - P * (x_tip - a.x())), std::abs(F.M2[e] - P * (x_tip - b.x()))});
        for (const Eigen::Vector2d& fe : {global_force(F.N1[e], F.V1[e], a, b), global_force(F.N2[e], F.V2[e], a, b)})
          force_error = std::max(force_error, (fe - Eigen::Vector2d(0.0, P)).norm());
      }
      CHECK(force_error < 1e-8 * P);
      CHECK(std::abs(F.M2[ne - 1]) < 1e-8 * P * L);  // the tip section carries no moment
      if (std::string(f) == "ul") {
        CHECK(moment_error < 1e-3 * P * L);
        ul_moment_error[std::string(n) == "64"] = moment_error;
        continue;
      }
      CHECK(moment_error < 1e-8 * P * L);
      // The clamp's reaction moment (an independent column: the assembled clamp equations)
      // is minus the root section's. (Not for UL: its reactions are evaluated after the
      // commit, with the stresses re-read in the new reference; the sections use the
      // converged increment's force, UpdatedLagrangianBeam2D::end_sections.)
      CHECK(F.M1[0] == Approx(-column(r.out, r.out.table.rows.size() - 1, "r0_moment")).epsilon(1e-10));
    }
  }
  CHECK(ul_moment_error[1] < 0.5 * ul_moment_error[0]);  // a discretisation error: it converges
}

TEST_CASE("element forces: the elastica's root moment", "[io][forces]") {
  // Against the inextensible elastica: M(0) = P x_tip, x_tip/L = 0.44500440225 at k = 10
  // (tests/REFERENCES.md, shooting at 30 digits). A = 1e4 in^2 makes the axial strain 8e-9;
  // 64 CGSM elements are within 4.5e-9 of it (the discretisation error the reactions test
  // measured for the same quantity), so 2e-8 relative.
  const double P = 833.33333333333333, L = 100.0;
  const Recorded r = run(example_with("tip-load", {"output.forces=true", "section.A=1e4", "mesh.elements=64"}));
  INFO(r.out.message);
  REQUIRE(r.out.completed);
  REQUIRE_FALSE(r.forces.empty());
  CHECK(r.forces.back().M1[0] / (P * L) == Approx(0.44500440225).epsilon(2e-8));
}

TEST_CASE("element forces: neighbouring elements balance at every free unloaded node, at every load step", "[io][forces]") {
  // Node k (0 < k < n) joins element k-1 (its end 2) and element k (its end 1); with no load
  // there, the node's equilibrium equation is f(k-1 end 2) = f(k end 1) in global axes and
  // M2(k-1) = M1(k). Checked on every load step of the k = 10 elastica (steps far from the
  // final shape) for the co-rotational and updated Lagrangian beams.
  const double P = 833.33333333333333, L = 100.0;
  for (const char* f : {"cgsm", "ul"}) {
    CAPTURE(f);
    const Recorded r = run(example_with("tip-load", {"output.shape=true", "output.forces=true", std::string("mesh.formulation=") + f, increments(f)}));
    REQUIRE(r.out.completed);
    REQUIRE(r.forces.size() == r.shapes.size());
    for (std::size_t i = 0; i < r.forces.size(); ++i) {
      const NodalShape2D& s = r.shapes[i];
      const ElementForces2D& F = r.forces[i];
      for (int k = 1; k < F.elements(); ++k) {
        CAPTURE(i, k);
        const Eigen::Vector2d left = global_force(F.N2[k - 1], F.V2[k - 1], node(s, k - 1), node(s, k));
        const Eigen::Vector2d right = global_force(F.N1[k], F.V1[k], node(s, k), node(s, k + 1));
        CHECK(left.x() == Approx(right.x()).margin(1e-8 * P));
        CHECK(left.y() == Approx(right.y()).margin(1e-8 * P));
        CHECK(F.M2[k - 1] == Approx(F.M1[k]).margin(1e-8 * P * L));
      }
    }
  }
}

TEST_CASE("element forces: an axially loaded column and truss bar carry N = the load, no shear or moment", "[frame][forces]") {
  // Four co-rotational elements along x, clamped at x = 0, pushed by P = 0.1 of the Euler
  // load at x = 1 (no transverse load: the column stays straight, V = M = 0 exactly); a
  // truss bar from (3, 0) to (4, 0), pinned at (3, 0), rolling at (4, 0), pulled by Q. The
  // forces file numbers the model's beams first (0..3), then its trusses (4).
  BeamSection2D sec;
  sec.E = 1.0;
  sec.I = 1.0;
  sec.A = 100.0;
  const double Pcr = 0.25 * 9.8696044010893586, P = 0.1 * Pcr, Q = 3.0;
  for (StrainMeasure m : {StrainMeasure::GreenLagrange, StrainMeasure::Engineering}) {
    Model2D model;
    const auto ids = model.add_straight_beam({0, 0}, {1, 0}, 4, sec, m);
    model.clamp(ids.front());
    model.add_load(ids.back(), U1, -P);
    const int a = model.add_node(3, 0), b = model.add_node(4, 0);
    model.add_truss(a, b, 10.0, 0.5);
    model.fix(a, U1);
    model.fix(a, U2);
    model.fix(b, U2);
    model.add_load(b, U1, Q);
    BeamSystem2D system(model);
    StaticSettings settings;
    settings.increments = 2;
    const StaticResult res = solve_static(system, settings);
    REQUIRE(res.completed);
    ElementForces2D F;
    system.element_forces(1.0, system.expand(res.steps.back().u), F);
    REQUIRE(F.elements() == 5);
    for (int e = 0; e < 4; ++e) {
      CAPTURE(e);
      CHECK(F.N1[e] == Approx(-P).epsilon(1e-10));
      CHECK(F.N2[e] == Approx(-P).epsilon(1e-10));
      CHECK(F.V1[e] == 0.0);
      CHECK(F.V2[e] == 0.0);
      CHECK(F.M1[e] == 0.0);
      CHECK(F.M2[e] == 0.0);
    }
    CHECK(F.N1[4] == Approx(Q).epsilon(1e-10));
    CHECK(F.N2[4] == Approx(Q).epsilon(1e-10));
    CHECK(F.V1[4] == 0.0);
    CHECK(F.M2[4] == 0.0);
  }
}

// The dissertation's aluminium strip (section 6.3), held at constant length, under a tip
// force P across the channel applied at t = 0, with mass-proportional damping alpha = 90/s
// (critical for the first mode, omega_1 = 45 rad/s; its amplitude decays as exp(-alpha t/2))
// and generalized-alpha with rho_inf = 0, which removes the axial modes (omega dt ~ 35) that
// the damping cannot reach at this step: by t = 0.6 s the motion has decayed to exp(-27) of
// the initial swing and the state is the static deflection under P.
std::string sliding_settled(const std::string& formulation, double P) {
  return "[beam]\nE = 68.96e9\nA = 4.3434e-5\nI = 1.059e-11\nrho = 3144.3858\n"
         "[channel]\nexit = [0.1, -0.2]\nangle = 30.0\n"
         "[motion]\nkind = \"constant\"\nL0 = 0.4255\n"
         "[sliding]\nformulation = \"" + formulation + "\"\nelements = 8\n"
         "[damping]\nkind = \"rayleigh\"\nalpha = 90.0\nbeta = 0.0\n"
         "[[loads]]\nf2 = " + slidebeam::detail::format_value(P) + "\n"
         "[analysis]\nt_end = 0.6\ndt = 2.0e-3\nintegrator = \"generalized-alpha\"\nrho_inf = 0.0\n[output]\nevery = 100\nreactions = true\nforces = true\nshape = true\n";
}

TEST_CASE("element forces of a sliding beam: the root section is the exit reaction, the root moment the free part's statics", "[io][forces][sliding]") {
  // P = 2 EI/L^2 (a large deflection). The exit reaction columns come from the assembled
  // exit equations with inertia and damping; once the motion has settled they equal minus
  // element 0's end-1 section turned into the channel axes. The free part beyond the exit:
  // force (0, P) and moment P x1_tip (channel frame) on the part before it. Measured: exit
  // agreement 6e-14 P, force statics 2e-11 P, the co-rotational element's moment 2e-13 P L.
  // The slope-DOF kernels (ul, stretched) are not checked against the moment statics: their
  // moderate-rotation kinematics leave the discrete model's own exit moment (the exit_moment
  // column) 4.8 % from P x1_tip at this deflection (tip rotation 0.6 rad).
  const double EI = 68.96e9 * 1.059e-11, L = 0.4255, P = 2.0 * EI / (L * L);
  for (const std::string f : {"cc", "ul", "stretched"}) {
    CAPTURE(f);
    const Recorded r = run(parse_case(sliding_settled(f, P), "settled.toml"));
    INFO(r.out.message);
    REQUIRE(r.out.completed);
    REQUIRE(r.forces.size() == r.out.table.rows.size());
    for (std::size_t i = 0; i < r.forces.size(); ++i) {
      REQUIRE(r.forces[i].elements() == 8);
      CHECK(r.forces[i].time == column(r.out, i, "t"));
    }
    const std::size_t i = r.forces.size() - 1;
    const ElementForces2D& F = r.forces[i];
    const NodalShape2D& s = r.shapes[i];
    const Eigen::Vector2d a(s.x1[0], s.x2[0]), b(s.x1[1], s.x2[1]);
    const Eigen::Vector2d root = global_force(F.N1[0], F.V1[0], a, b);  // channel axes
    CHECK(-root.x() == Approx(column(r.out, i, "exit_f1")).margin(1e-8 * P));
    CHECK(-root.y() == Approx(column(r.out, i, "exit_f2")).margin(1e-8 * P));
    CHECK(-F.M1[0] == Approx(column(r.out, i, "exit_moment")).margin(1e-8 * P * L));
    CHECK(root.x() == Approx(0.0).margin(1e-8 * P));
    CHECK(root.y() == Approx(P).margin(1e-8 * P));
    if (f == "cc") CHECK(F.M1[0] == Approx(P * (L + column(r.out, i, "tip_u1"))).margin(1e-8 * P * L));
    CHECK(F.M2[7] == Approx(0.0).margin(1e-8 * P * L));
  }
}

TEST_CASE("output.forces: a boolean, refused by name; 3D frames refuse it; off by default; the file's path and columns", "[io][forces]") {
  CHECK_THROWS_WITH(example_with("tip-load", {"output.forces=1"}), Catch::Contains("output.forces"));
  const Recorded off = run(example_with("tip-load", {"analysis.increments=1"}));
  CHECK(off.out.completed);
  CHECK(off.forces.empty());
  CHECK_FALSE(case_wants_forces(example_with("tip-load", {})));
  CHECK(case_wants_forces(example_with("tip-load", {"output.forces=true"})));
  CHECK(case_wants_forces(parse_case(sliding_settled("cc", 1.0), "settled.toml")));
  const std::string frame3d =
      "[frame3d]\nformulation = \"ul\"\n[material]\nE = 1.0e7\nG = 5.0e6\n[section]\nA = 1.0\nIy = 0.08\nIz = 0.08\nJ = 0.14\n"
      "[mesh]\nstart = [0.0, 0.0, 0.0]\nend = [10.0, 0.0, 0.0]\nelements = 2\norientation = [0.0, 0.0, 1.0]\n"
      "[[supports]]\nnode = \"start\"\nfix = \"clamp\"\n[[loads]]\nnode = \"tip\"\nforce = [0.0, 0.0, 1.0]\n"
      "[analysis]\ntype = \"static\"\n[output]\nforces = true\n";
  CHECK_THROWS_WITH(parse_case(frame3d, "3d.toml"), Catch::Contains("output.forces: is not available for 3D frames yet"));
  CHECK(forces_csv_path("out.csv") == "out-forces.csv");
  CHECK(forces_csv_path("dir.v2/run") == "dir.v2/run-forces.csv");
  CHECK(forces_columns("t") == std::vector<std::string>{"t", "element", "N1", "V1", "M1", "N2", "V2", "M2"});
}

}  // namespace element_forces_test
