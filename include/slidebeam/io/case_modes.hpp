#pragma once
// Eigenfrequencies and mode shapes of a case (issue #18; `slidebeam modes`, slidebeam.modes):
//  * a static [frame] case: about its final converged equilibrium (the case's own load
//    steps), so K carries the geometric stiffness of the loads (a compressed column's
//    omega_1 falls to zero at its buckling load); `unloaded`: about the undeformed state;
//  * a dynamic [frame] case: about its initial state (initial.displacement at t_start);
//  * a [sliding] case: the beam frozen at the free length L(t) of the case's motion
//    (t = t_start unless given), V = dV/dt = 0, about the straight undeformed state;
//    `loaded`: about its static equilibrium there under gravity and the [initial] tip
//    preload (sliding/preload.hpp; the [[loads]] histories are not included).
// The mass is the case's (material.rho, mass.model, point masses); a static frame case has
// the default co-rotational consistent mass and needs material.rho > 0 (--set material.rho=...).
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/elements/sliding_linear_beam2d.hpp"
#include "slidebeam/elements/sliding_stretched_beam2d.hpp"
#include "slidebeam/elements/sliding_ul_beam2d.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/io/case_file.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/io/csv_writer.hpp"
#include "slidebeam/sliding/preload.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/solvers/modal_analysis.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

namespace slidebeam::io {

struct ModesOptions {
  ModalSettings modal{};
  std::optional<double> time;  ///< sliding: the instant whose L(t) is frozen (default analysis.t_start)
  bool unloaded = false;       ///< static frame: about the undeformed state instead of the loaded one
  /// sliding: about the static equilibrium at the frozen length under gravity and the
  /// [initial] tip preload (tip_load, or the load of tip_deflection) instead of the straight beam
  bool loaded = false;
};

/// The modes of a case with its nodes: shapes[i] is nodes x 3 (u1, u2, theta; prescribed
/// DOFs 0), mass-normalized (phi^T M phi = 1 over the free DOFs).
struct CaseModes {
  ModalResult modes;
  std::string state;                    ///< about which state, in words
  std::string model;                    ///< "frame" or "sliding"
  Eigen::MatrixXd nodes;                ///< reference coordinates, nodes x 2 (sliding: channel frame)
  Eigen::MatrixXd displacement;         ///< the state's nodal displacements, nodes x 3
  std::vector<Eigen::MatrixXd> shapes;  ///< per mode, nodes x 3
  int free_dofs = 0;
};

inline const std::vector<std::string>& mode_shape_dofs() {
  static const std::vector<std::string> names = {"u1", "u2", "theta"};
  return names;
}

namespace detail {

inline Eigen::MatrixXd nodal(const Eigen::VectorXd& full, int nodes) {
  Eigen::MatrixXd out(nodes, 3);
  for (int n = 0; n < nodes; ++n)
    for (int d = 0; d < 3; ++d) out(n, d) = full[3 * n + d];
  return out;
}

template <class System>
EquationNamer equation_namer(const System& system) {
  return [&system](int eq) {
    const int g = system.dofs().global_of_equation(eq);
    return "node " + std::to_string(g / 3) + " " + dof2d_name(g % 3);
  };
}

/// The solver's singular-mass refusal as bad input naming the case field that gives mass.
template <class F>
ModalResult with_mass_hint(F&& solve, const std::string& field, double rho) {
  try {
    return solve();
  } catch (const MassMatrixError& e) {
    throw InputError(field, std::string(e.what()) + (rho == 0.0 ? " (" + field + " is 0 in this case)" : std::string()));
  }
}

template <class System, class Expand>
void fill_shapes(CaseModes& out, const System& system, Expand&& expand, int nodes) {
  out.free_dofs = system.size();
  for (int i = 0; i < out.modes.count(); ++i) out.shapes.push_back(nodal(expand(out.modes.shapes.col(i)), nodes));
}

inline CaseModes frame_modes(const FrameCase& c, const ModesOptions& o) {
  CaseModes out;
  out.model = "frame";
  BeamSystem2D system(build_model(c));
  const int nn = system.model().num_nodes();
  double t = 0.0;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(system.size());
  if (c.dynamic) {
    if (o.unloaded) throw InputError("modes.unloaded", "applies to static cases (a dynamic case's modes are about its initial state)");
    u = initial_vector(system, c.dyn.initial_displacement, "displacement");
    t = c.dyn.settings.t_start;
    out.state = "the initial state (t = " + slidebeam::detail::format_value(t) + " s)";
  } else if (o.unloaded || (c.loads.empty() && c.dyn.gravity.squaredNorm() == 0.0)) {
    out.state = "the undeformed state";
  } else {
    double load_norm = 0.0;
    for (const auto& l : c.loads) load_norm += l.fx * l.fx + l.fy * l.fy + l.moment * l.moment;
    load_norm = std::sqrt(load_norm);
    StaticSettings s = c.analysis;
    s.store_states = false;
    StaticStep last;
    const StaticResult res = solve_static(system, s, [&](const StaticStep& st) { last = st; }, [&](double l) { return std::abs(l) * load_norm; });
    if (!res.completed) throw AnalysisError("modes: the static analysis did not reach its load factor: " + res.message);
    u = last.u;
    t = last.load_factor;
    out.state = "the static equilibrium at load factor " + slidebeam::detail::format_value(t) + " (" + std::to_string(c.analysis.increments) +
                " increments)";
  }
  out.modes = with_mass_hint([&] { return modal_analysis(system, t, u, o.modal, equation_namer(system)); }, "material.rho", c.section.rho);
  out.nodes.resize(nn, 2);
  for (int n = 0; n < nn; ++n) out.nodes.row(n) = system.model().nodes()[n].transpose();
  out.displacement = nodal(system.expand(u), nn);
  fill_shapes(out, system, [&](const Eigen::VectorXd& x) { return system.expand(x); }, nn);
  return out;
}

template <class E>
CaseModes sliding_modes_with(const SlidingCase& c, const E& element, const ModesOptions& o) {
  CaseModes out;
  out.model = "sliding";
  const double t = o.time ? *o.time : c.run.time.t_start;
  require_finite("modes.time", t);
  const double L = c.motion.motion.at(t).L;
  if (!(L > 0.0) || !std::isfinite(L))
    throw InputError("modes.time", "the motion gives L = " + slidebeam::detail::format_value(L) + " at t = " + slidebeam::detail::format_value(t) +
                                       ": the free length must be > 0");
  // frozen: L fixed, V = dV/dt = 0 (the instantaneous structure, no transport terms)
  const AxialMotion frozen = AxialMotion::quadratic(L, 0.0, 0.0);
  SlidingBeamSystem<E> system(element, frozen, c.options, {});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(system.size());
  std::string about = "undeformed";
  if (o.loaded) {
    const bool gravity = c.gravity.squaredNorm() > 0.0;
    if (!gravity && !c.run.initial.static_preload)
      throw InputError("modes.loaded", "this [sliding] case has no sustained load to deflect the beam: no gravity (sliding.gravity) and no "
                                       "[initial] tip_load or tip_deflection");
    SlidingTipLoad load = c.run.initial.static_preload ? c.run.initial.preload : SlidingTipLoad{};
    const int increments = c.run.initial.preload_increments;
    if (c.initial_tip_deflection) {
      const std::function<SlidingBeamSystem<E>()> make = [&] { return SlidingBeamSystem<E>(element, frozen, c.options, {}); };
      load.f2 = find_tip_preload<E>(make, 0.0, *c.initial_tip_deflection, increments, c.run.time.newton).f2;
    }
    u = static_preload_state(system, 0.0, load, increments, c.run.time.newton);
    std::ostringstream os;
    os.precision(10);
    os << "in static equilibrium under";
    if (gravity) os << " gravity (" << c.gravity.x() << ", " << c.gravity.y() << ") m/s^2 along the channel axes" << (c.run.initial.static_preload ? " and" : "");
    if (c.run.initial.static_preload) os << " the tip preload (" << load.f1 << " N, " << load.f2 << " N, " << load.moment << " N m)";
    about = os.str();
  }
  out.state = "the sliding beam frozen at L = " + slidebeam::detail::format_value(L) + " m (t = " + slidebeam::detail::format_value(t) +
              " s; V = 0), " + about;
  out.modes = with_mass_hint([&] { return modal_analysis(system, 0.0, u, o.modal, equation_namer(system)); }, "beam.rho", c.section.rho);
  const int nn = system.elements() + 1;
  out.nodes = Eigen::MatrixXd::Zero(nn, 2);
  for (int k = 0; k < nn; ++k) out.nodes(k, 0) = L * k / system.elements();
  out.displacement = nodal(system.full(u), nn);
  fill_shapes(out, system, [&](const Eigen::VectorXd& x) { return system.full(x); }, nn);
  return out;
}

}  // namespace detail

/// The lowest modes of a parsed case (see the header comment for the state of each kind).
inline CaseModes case_modes(const CaseSpec& c, const ModesOptions& o = {}) {
  validate(o.modal);
  switch (c.kind()) {
    case CaseModel::Frame:
      if (o.time) throw InputError("modes.time", "applies to [sliding] cases (the instant whose free length is frozen)");
      if (o.loaded)
        throw InputError("modes.loaded", "applies to [sliding] cases: a static frame case's modes are about its loaded equilibrium "
                                         "already (modes.unloaded for the undeformed state), a dynamic one's about its initial state");
      return detail::frame_modes(c.frame(), o);
    case CaseModel::Sliding: {
      if (o.unloaded) throw InputError("modes.unloaded", "applies to static frame cases (a sliding beam's modes are about its undeformed state)");
      const SlidingCase& s = c.sliding();
      switch (s.formulation) {
        case SlidingFormulation::Corotational:
          return detail::sliding_modes_with(s, SlidingCorotationalBeam2D(s.section, s.measure, s.gravity), o);
        case SlidingFormulation::UpdatedLagrangian:
          return detail::sliding_modes_with(s, SlidingULBeam2D(s.section, s.gravity, s.membrane), o);
        case SlidingFormulation::Stretched:
          return detail::sliding_modes_with(s, SlidingStretchedBeam2D(s.section, s.gravity, s.membrane), o);
        case SlidingFormulation::Linear:
          return detail::sliding_modes_with(s, SlidingLinearBeam2D(s.section, s.gravity, true), o);
      }
      break;
    }
    case CaseModel::Galerkin:
      throw InputError("modes", "a [galerkin] case is modal already (its modes are the beam's, modal/beam_modes.hpp); use a [sliding] or frame case");
    case CaseModel::Frame3D:
      throw InputError("modes", "[frame3d] cases are not supported yet (planar frames and sliding beams are)");
  }
  throw InputError("modes", "unknown kind of case");
}

/// Column names of the mode-shape CSV: one row per mode and node.
inline std::vector<std::string> mode_shape_columns() {
  return {"mode", "omega2", "omega", "frequency", "node", "x", "y", "u1", "u2", "theta"};
}

/// Writes the shapes as a long table (mode, omega^2 [rad^2/s^2], omega [rad/s], f [Hz], node,
/// reference x, y, and the mass-normalized u1, u2, theta). OutputError when it cannot.
inline void write_mode_shapes(const std::string& path, const CaseModes& m) {
  CsvWriter csv(path);
  csv.header(mode_shape_columns());
  for (int i = 0; i < m.modes.count(); ++i)
    for (int n = 0; n < m.nodes.rows(); ++n)
      csv.row({static_cast<double>(i + 1), m.modes.omega2[i], m.modes.omega(i), m.modes.frequency(i), static_cast<double>(n), m.nodes(n, 0),
               m.nodes(n, 1), m.shapes[i](n, 0), m.shapes[i](n, 1), m.shapes[i](n, 2)});
  csv.close();
}

}  // namespace slidebeam::io
