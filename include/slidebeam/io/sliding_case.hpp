#pragma once
// The [sliding] case: a finite-element sliding beam (chapters 5 and 6) from a case file.
//
//   title = "..."
//   [beam]     E, A, I, rho (SI), total_length = L_B (optional: the longest free length of the run)
//   [channel]  exit = [x, y] (default [0, 0]), angle = degrees of J1 from the global x axis (default 0)
//   [motion]   kind = ... (io/motion_spec.hpp)
//   [sliding]  formulation = "cc" | "ul" | "stretched" | "linear"   (5.2, 5.1.1, 5.1.2, 6.1)
//              elements = n (default 8), strain = "cgsm" | "cesm" (cc only), far_end = "free" | "clamped",
//              membrane = "averaged" | "pointwise" (ul, stretched: docs/derivations/sliding-ul.md),
//              gravity = [gx, gy] in global axes [m/s^2] ("down" is down whatever the channel
//              angle), or gravity_channel = [g1, g2] along J1, J2 (default none)
//   [damping]  kind = "none" | "rayleigh" (alpha, beta) | "yuh-young" (k1 = 0.4874, k2 = 3.124) (6.1.1)
//   [tip]      mass [kg], rotary_inertia [kg m^2]: a rigid body at the free end (default none)
//   [[loads]]  f1, f2, moment (channel frame, at the tip) and history = ... (as dynamic cases)
//   [initial]  tip_load = [f1, f2, moment] or tip_deflection = d (transverse, solved for f2):
//              static deflection released at t_start (section 6.3); or mode = k, amplitude = a
//              (sliding/mode_shape_start.hpp); velocity = "mesh" | "material"
//   [analysis] t_end, dt, t_start, integrator = "newmark" | "generalized-alpha" | "ida" | "energy-conserving" (cc), beta, gamma,
//              rho_inf, newton, tolerances, max_cutbacks (as dynamic cases); ida: rtol, atol, max_order
//   [output]   every = k (write every k-th step), reactions = true (the exit_* columns),
//              shape = true (every node at each written row: channel frame and global, fem/nodal_shape.hpp),
//              forces = true (every element's end section forces N, V, M at each written row, fem/element_forces.hpp)
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/elements/sliding_linear_beam2d.hpp"
#include "slidebeam/elements/sliding_stretched_beam2d.hpp"
#include "slidebeam/elements/sliding_ul_beam2d.hpp"
#include "slidebeam/io/case_dynamic.hpp"
#include "slidebeam/io/motion_spec.hpp"
#include "slidebeam/io/result_table.hpp"
#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/sliding/energy_balance.hpp"
#include "slidebeam/sliding/mode_shape_start.hpp"
#include "slidebeam/sliding/sliding_run.hpp"
#include "slidebeam/solvers/balance_check.hpp"
#include "slidebeam/io/ida_backend.hpp"

namespace slidebeam::io {

enum class SlidingFormulation { Corotational, UpdatedLagrangian, Stretched, Linear };

struct SlidingCase {
  std::string title, description;
  BeamSection2D section;
  StrainMeasure measure = StrainMeasure::GreenLagrange;
  MembraneStrain membrane = MembraneStrain::Averaged;  ///< ul / stretched membrane strain
  SlidingFormulation formulation = SlidingFormulation::Corotational;
  MotionSpec motion;
  SlidingBeamOptions options;
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();  ///< along the channel axes J1, J2 (from sliding.gravity or gravity_channel)
  ChannelPlacement channel;
  std::vector<SlidingTipLoad> loads;
  SlidingRunSettings run;
  IdaCaseSettings ida;                           ///< integrator = "ida" (run.time.dt: the output interval)
  BalanceCheckSettings balance;                  ///< [analysis] balance_check, balance_tolerance, reach_tolerance
  std::optional<double> initial_tip_deflection;  ///< solve the preload f2 for this deflection
  int initial_mode = 0;            ///< [initial] mode: start in that mode shape (sliding/mode_shape_start.hpp); 0: none
  double initial_amplitude = 0.0;  ///< its largest deflection [m]
  bool reactions = false;          ///< [output] reactions: exit_f1, exit_f2, exit_moment columns
  bool shape = false;              ///< [output] shape: every node's shape per row, channel frame and global (fem/nodal_shape.hpp)
  bool forces = false;             ///< [output] forces: every element's end section forces per row (fem/element_forces.hpp)
};

struct SlidingRunStatus : RunStatus {
  long steps = 0;
  long total_iterations = 0;
  double preload = 0.0;  ///< the tip load of the initial static deflection [N]
};

inline SlidingCase parse_sliding_case(const toml::table& root) {
  SlidingCase c;
  const TableReader top(root, "", {"title", "description", "beam", "channel", "motion", "sliding", "damping", "tip", "loads", "initial",
                                   "analysis", "output"});
  c.title = top.string("title", std::string());
  c.description = top.string("description", std::string());
  {
    const TableReader b(*top.subtable("beam", true), "beam", {"E", "A", "I", "rho", "total_length"});
    c.section.E = b.number("E");
    c.section.A = b.number("A");
    c.section.I = b.number("I");
    c.section.rho = b.number("rho");
    require_positive("beam.rho", c.section.rho);  // before validate(), which allows rho = 0 (statics)
    c.section.validate("beam");
    c.options.total_length = b.number("total_length", 0.0);
    require_non_negative("beam.total_length", c.options.total_length);
  }
  if (const toml::table* ch = top.subtable("channel", false)) {
    const TableReader r(*ch, "channel", {"exit", "angle"});
    if (r.has("exit")) c.channel.exit = r.point2("exit");
    const double deg = r.number("angle", 0.0);
    require_finite("channel.angle", deg);
    c.channel.angle = deg * 3.14159265358979323846 / 180.0;
  }
  c.motion = parse_motion(*top.subtable("motion", true), "motion", MotionBeam{c.section.EI(), c.section.rho * c.section.A});
  {
    const toml::table* st = top.subtable("sliding", true);
    const TableReader s(*st, "sliding", {"formulation", "elements", "strain", "membrane", "far_end", "gravity", "gravity_channel"});
    const std::string f = s.choice("formulation", {"cc", "ul", "stretched", "linear"}, std::string("cc"));
    c.formulation = f == "cc"          ? SlidingFormulation::Corotational
                    : f == "ul"        ? SlidingFormulation::UpdatedLagrangian
                    : f == "stretched" ? SlidingFormulation::Stretched
                                       : SlidingFormulation::Linear;
    c.options.elements = s.integer("elements", 8);
    if (c.options.elements < 1 || c.options.elements > kMaxSlidingElements)
      throw InputError("sliding.elements",
                       "must be in 1.." + std::to_string(kMaxSlidingElements) + " (the sliding-beam limit), got " + std::to_string(c.options.elements));
    const std::string sm = s.choice("strain", {"cgsm", "cesm"}, std::string("cgsm"));
    if (s.has("strain") && c.formulation != SlidingFormulation::Corotational)
      throw InputError("sliding.strain", "applies to formulation = \"cc\" only");
    c.measure = sm == "cgsm" ? StrainMeasure::GreenLagrange : StrainMeasure::Engineering;
    if (s.has("membrane") && c.formulation != SlidingFormulation::UpdatedLagrangian && c.formulation != SlidingFormulation::Stretched)
      throw InputError("sliding.membrane", "applies to formulation = \"ul\" or \"stretched\" only");
    c.membrane = parse_membrane_strain("sliding.membrane", s.choice("membrane", {"averaged", "pointwise"}, std::string("averaged")));
    c.options.far_end_clamped = s.choice("far_end", {"free", "clamped"}, std::string("free")) == "clamped";
    // The elements take gravity along the channel axes J1 = (cos a, sin a), J2 = (-sin a, cos a).
    if (s.has("gravity") && s.has("gravity_channel"))
      throw InputError(s.field("gravity_channel"), "give either sliding.gravity (global axes) or sliding.gravity_channel "
                                                   "(channel axes J1, J2), not both");
    if (s.has("gravity")) {
      const Eigen::Vector2d g = s.point2("gravity");
      const double ca = std::cos(c.channel.angle), sa = std::sin(c.channel.angle);
      c.gravity = Eigen::Vector2d(ca * g.x() + sa * g.y(), -sa * g.x() + ca * g.y());
    }
    if (s.has("gravity_channel")) c.gravity = s.point2("gravity_channel");
    c.options.axially_rigid = c.formulation == SlidingFormulation::Linear;
  }
  if (const toml::table* dt = top.subtable("damping", false)) {
    const TableReader d(*dt, "damping", {"kind", "alpha", "beta", "k1", "k2"});
    const std::string k = d.choice("kind", {"none", "rayleigh", "yuh-young"}, std::string("rayleigh"));
    c.options.damping = k == "none" ? SlidingDamping::None : k == "rayleigh" ? SlidingDamping::Rayleigh : SlidingDamping::YuhYoung;
    c.options.alpha = d.number("alpha", 0.0);
    c.options.beta = d.number("beta", 0.0);
    c.options.yuh_young_k1 = d.number("k1", c.options.yuh_young_k1);
    c.options.yuh_young_k2 = d.number("k2", c.options.yuh_young_k2);
    require_non_negative("damping.alpha", c.options.alpha);
    require_non_negative("damping.beta", c.options.beta);
    require_non_negative("damping.k1", c.options.yuh_young_k1);
    require_non_negative("damping.k2", c.options.yuh_young_k2);
  }
  if (const toml::node* ln = root.get("loads")) {
    const toml::array* arr = ln->as_array();
    if (!arr) throw InputError("loads", "must be an array of tables [[loads]]");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::table* lt = arr->get(i)->as_table();
      const std::string path = "loads[" + std::to_string(i) + "]";
      if (!lt) throw InputError(path, "must be a table");
      const TableReader r(*lt, path, {"f1", "f2", "moment", "history", "t1", "t2", "times", "values"});
      SlidingTipLoad l;
      l.f1 = r.number("f1", 0.0);
      l.f2 = r.number("f2", 0.0);
      l.moment = r.number("moment", 0.0);
      require_finite(path + ".f1", l.f1);
      require_finite(path + ".f2", l.f2);
      require_finite(path + ".moment", l.moment);
      l.history = read_history(r, "constant");
      c.loads.push_back(l);
    }
  }
  if (const toml::table* tt = top.subtable("tip", false)) {
    const TableReader r(*tt, "tip", {"mass", "rotary_inertia"});
    c.options.tip_mass = r.number("mass", 0.0);
    c.options.tip_rotary_inertia = r.number("rotary_inertia", 0.0);
    require_non_negative(r.field("mass"), c.options.tip_mass);
    require_non_negative(r.field("rotary_inertia"), c.options.tip_rotary_inertia);
    if (c.options.far_end_clamped && (c.options.tip_mass > 0.0 || c.options.tip_rotary_inertia > 0.0))
      throw InputError(r.field("mass"), "a tip body needs a free far end (sliding.far_end = \"free\"): the clamped far end is held by a channel");
  }
  if (const toml::table* it = top.subtable("initial", false)) {
    const TableReader r(*it, "initial", {"tip_load", "tip_deflection", "mode", "amplitude", "velocity", "increments"});
    if (r.has("tip_load") + r.has("tip_deflection") + r.has("mode") > 1)
      throw InputError("initial", "give one of tip_load, tip_deflection or mode (with amplitude), not several");
    if (r.has("amplitude") && !r.has("mode")) throw InputError(r.field("amplitude"), "applies to initial.mode only");
    if (r.has("mode")) {
      c.initial_mode = r.integer("mode");
      if (c.initial_mode < 1 || c.initial_mode > kMaxSlidingElements)
        throw InputError(r.field("mode"), "must be a mode number >= 1, got " + std::to_string(c.initial_mode));
      if (c.initial_mode > c.options.elements)
        throw InputError(r.field("mode"), "mode " + std::to_string(c.initial_mode) + " needs at least as many elements (sliding.elements = " +
                                              std::to_string(c.options.elements) + ")");
      c.initial_amplitude = r.number("amplitude");
      require_finite(r.field("amplitude"), c.initial_amplitude);
      if (c.initial_amplitude == 0.0) throw InputError(r.field("amplitude"), "must be nonzero (omit [initial] to start straight)");
    }
    if (r.has("tip_load")) {
      const toml::array* a = r.node("tip_load")->as_array();
      if (!a || a->size() != 3) throw InputError("initial.tip_load", "must be [f1, f2, moment]");
      double v[3];
      for (int k = 0; k < 3; ++k) {
        auto x = a->get(k)->value<double>();
        if (!x) throw InputError("initial.tip_load", "entries must be numbers");
        v[k] = *x;
        require_finite("initial.tip_load", v[k]);
      }
      c.run.initial.static_preload = true;
      c.run.initial.preload.f1 = v[0];
      c.run.initial.preload.f2 = v[1];
      c.run.initial.preload.moment = v[2];
    }
    if (r.has("tip_deflection")) {
      const double d = r.number("tip_deflection");
      require_finite("initial.tip_deflection", d);
      if (d == 0.0) throw InputError("initial.tip_deflection", "must be nonzero (omit [initial] to start straight)");
      c.initial_tip_deflection = d;
      c.run.initial.static_preload = true;
    }
    c.run.initial.velocity = r.choice("velocity", {"mesh", "material"}, std::string("mesh")) == "mesh" ? InitialVelocity::Mesh
                                                                                                     : InitialVelocity::Material;
    c.run.initial.preload_increments = r.integer("increments", 10);
    // Upper bound: each increment is a Newton solve, and the secant search for a target
    // tip_deflection repeats the preload, so 10^9 would run for hours before the first step.
    if (c.run.initial.preload_increments < 1 || c.run.initial.preload_increments > 100000)
      throw InputError("initial.increments",
                       "must be in 1..100000, got " + std::to_string(c.run.initial.preload_increments));
  }
  {
    const TableReader a(*top.subtable("analysis", true), "analysis",
                        {"t_start", "t_end", "dt", "integrator", "beta", "gamma", "rho_inf", "newton", "energy_tolerance",
                         "absolute_energy_tolerance", "residual_tolerance", "max_iterations", "max_cutbacks", "energy_residual", "rtol",
                         "atol", "max_order", "max_steps", "balance_check", "balance_tolerance", "reach_tolerance", "adaptive"});
    if (a.boolean("adaptive", false))
      throw InputError(a.field("adaptive"), "adaptive time steps are available for planar frames only so far (the sliding runner keeps "
                                            "the fixed step); remove analysis.adaptive or set it to false");
    c.run.time.t_start = a.number("t_start", 0.0);
    read_dynamic_analysis(a, c.run.time, &c.ida);
    read_balance_check(a, c.balance, true);
    if (c.run.time.scheme == TimeScheme::EnergyConserving) {
      // The discrete-gradient step needs the element Lagrangian as a templated function of
      // (q, qd, L, V) (docs/derivations/energy-conserving.md sections 8 and 11).
      if (c.formulation != SlidingFormulation::Corotational)
        throw InputError("sliding.formulation", "integrator = \"energy-conserving\" needs the consistent co-rotational element "
                                                "(formulation = \"cc\"): the \"ul\", \"stretched\" and \"linear\" sliding elements "
                                                "have no Lagrangian to take discrete gradients of (their generated energies take "
                                                "L and V as fixed numbers, so the step cannot differentiate them in L)");
    }
    for (const char* k : {"beta", "gamma", "rho_inf"})  // checked there only for the scheme that uses them
      if (a.has(k)) require_finite(a.field(k), a.number(k));
  }
  if (const toml::table* ot = top.subtable("output", false)) {
    const TableReader o(*ot, "output", {"every", "reactions", "shape", "forces"});
    c.run.time.record_every = o.integer("every", 1);
    c.reactions = o.boolean("reactions", false);
    c.shape = o.boolean("shape", false);
    c.forces = o.boolean("forces", false);
    if (c.run.time.record_every < 1)
      throw InputError("output.every", "must be >= 1, got " + std::to_string(c.run.time.record_every));
  }
  // The parabolic law cannot be evaluated at t_start <= 0: validate_motion names analysis.t_start.
  const bool singular_start = c.motion.motion.kind() == AxialMotion::Kind::Parabolic && !(c.run.time.t_start > 0.0);
  const double L0 = singular_start ? 1.0 : c.motion.motion.at(c.run.time.t_start).L;
  std::optional<double> LB;
  if (c.options.total_length > 0.0) LB = c.options.total_length;
  validate_motion(c.motion, c.run.time.t_start, c.run.time.t_end, 1e-3 * std::max(L0, 1e-300), LB);
  if (c.initial_mode > 0 && !(std::abs(c.initial_amplitude) < L0))
    throw InputError("initial.amplitude", "must be smaller than the initial free length " + slidebeam::detail::format_value(L0) +
                                              " m, got " + slidebeam::detail::format_value(c.initial_amplitude));
  if (c.options.far_end_clamped) {
    // The clamped far end fixes the tip's u2 and theta: a transverse tip force or moment
    // would silently vanish, and there is no tip deflection to prescribe.
    if (c.run.initial.static_preload)
      throw InputError(c.initial_tip_deflection ? "initial.tip_deflection" : "initial.tip_load",
                       "a static tip preload needs sliding.far_end = \"free\" (the clamped far end has no free transverse tip DOF)");
    for (std::size_t i = 0; i < c.loads.size(); ++i)
      if (c.loads[i].f2 != 0.0 || c.loads[i].moment != 0.0)
        throw InputError("loads[" + std::to_string(i) + "]" + (c.loads[i].f2 != 0.0 ? ".f2" : ".moment"),
                         "acts on a DOF that sliding.far_end = \"clamped\" fixes (only f1 acts there), got " +
                             slidebeam::detail::format_value(c.loads[i].f2 != 0.0 ? c.loads[i].f2 : c.loads[i].moment));
  }
  if (c.initial_tip_deflection && !(std::abs(*c.initial_tip_deflection) < L0))
    // A cantilever's tip under a transverse tip load stays within |d| < L (the elastica
    // tends to d = L as P -> infinity); beyond that only a stretched or looped mesh "reaches" d.
    throw InputError("initial.tip_deflection", "must be smaller in magnitude than the free length L(t_start) = " +
                                                   slidebeam::detail::format_value(L0) + " m, got " +
                                                   slidebeam::detail::format_value(*c.initial_tip_deflection));
  return c;
}

/// Column names of a sliding run's rows, in order (the row is made in run_sliding_with).
inline std::vector<std::string> sliding_columns() {
  return {"t",           "L",           "V",         "tip_u1",          "tip_u2",      "tip_theta",   "tip_deflection",
          "tip_x",       "tip_y",       "kinetic_energy", "strain_energy", "gravity_energy", "drive_force", "drive_power",
          "load_power",  "damping_power", "iterations"};
}
/// The columns of a case: with [output] reactions = true also exit_f1, exit_f2, exit_moment.
inline std::vector<std::string> sliding_columns(const SlidingCase& c) {
  std::vector<std::string> cols = sliding_columns();
  if (c.reactions)
    for (const char* n : {"exit_f1", "exit_f2", "exit_moment"}) cols.push_back(n);
  return cols;
}

namespace detail {

template <class E>
SlidingRunStatus run_sliding_with(const SlidingCase& c, const E& element, ResultTable& table,
                                  const std::function<void(const std::vector<double>&)>& on_row, const ShapeObserver& on_shape,
                                  const ForcesObserver& on_forces) {
  SlidingRunStatus st;
  SlidingRunSettings rs = c.run;
  try {
    if (c.initial_tip_deflection) {
      const std::function<SlidingBeamSystem<E>()> make = [&] { return SlidingBeamSystem<E>(element, c.motion.motion, c.options, {}); };
      const TipPreload p = find_tip_preload<E>(make, rs.time.t_start, *c.initial_tip_deflection, rs.initial.preload_increments, rs.time.newton);
      rs.initial.preload.f2 = p.f2;
      // The same static problem as the run's when no other load acts: solved once.
      if (c.loads.empty() && rs.initial.preload.f1 == 0.0 && rs.initial.preload.moment == 0.0) rs.initial.preload_state = p.state;
    }
    SlidingBeamSystem<E> sys(element, c.motion.motion, c.options, c.loads);
    if (c.initial_mode > 0) rs.initial.displacement = mode_shape_state(sys, rs.time.t_start, c.initial_mode, c.initial_amplitude);
    st.preload = rs.initial.preload.f2;
    SlidingIntegrate integrate;  // empty: Newmark / generalized-alpha
    IdaCaseSettings ida = c.ida;  // IDA stops and restarts where a tip-load history jumps or kinks
    for (const auto& l : c.loads) ida.add_breakpoints(l.history);
    if (c.ida.enabled)
      integrate = [&](const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const std::function<void(const DynamicState&)>& obs) {
        return run_ida_backend(sys, ida, rs.time, rs.time.record_every, u0, v0, obs);
      };
    SlidingEnergyBalance balance;
    BalanceMonitor monitor(c.balance);
    const bool check_energy = c.balance.action != BalanceAction::Off && !c.ida.enabled;
    const bool linear = c.formulation == SlidingFormulation::Linear;
    const bool ec = rs.time.scheme == TimeScheme::EnergyConserving;
    double E_start = 0.0;
    bool first_row = true;
    // A floor for the energy scale of a run that starts from rest under gravity: the weight's
    // potential over the whole beam (otherwise round-off-sized startup errors of nJ would count).
    double LB = sys.total_length();
    for (int k = 0; k <= 64; ++k)
      LB = std::max(LB, c.motion.motion.at(rs.time.t_start + (rs.time.t_end - rs.time.t_start) * k / 64.0).L);
    const double gravity_scale = 0.5 * c.section.rho * c.section.A * c.gravity.norm() * LB * LB;
    NodalShape2D shape;  // [output] shape: filled at the written rows only (its vectors keep their size)
    ElementForces2D forces;  // [output] forces: likewise
    auto out = run_sliding(
        sys, rs,
        [&](const DynamicState& s, const SlidingOutputs& o) {
          const Eigen::Vector2d tip = c.channel.tip_position(o);
          std::vector<double> row = {s.t,        o.L,         o.V,           o.tip_u1,      o.tip_u2,       o.tip_theta,
                                     o.tip_deflection, tip.x(), tip.y(),     o.kinetic,     o.strain,       o.gravity,
                                     o.drive_force, o.drive_power, o.load_power, o.damping_power, static_cast<double>(s.iterations)};
          if (c.reactions) {
            const Eigen::Vector3d r = sys.exit_reaction(s.t, s.u, s.v, s.a);
            row.insert(row.end(), {r[0], r[1], r[2]});
          }
          table.add(row);
          if (on_row) on_row(row);
          if (c.shape && on_shape) {
            sys.nodal_shape(s.t, s.u, shape);
            c.channel.place(shape);
            on_shape(shape);
          }
          if (c.forces && on_forces) {
            sys.element_forces(s.t, s.u, forces);
            on_forces(forces);
          }
          if (first_row) E_start = o.kinetic + o.strain + o.gravity;
          first_row = false;
          // checked after the row is kept: a violation stops with the offending state written;
          // IDA reports its output times only, too coarse a quadrature for the energy test
          if (check_energy) monitor.energy(s.t, balance.energy(), balance.work(), balance.absolute_work() + gravity_scale);
          // The linear element (6.1) has no foreshortening: its tip moves across, not on an
          // arc, so only its axial reach is a geometric position to check.
          monitor.reach(s.t, linear ? std::abs(o.L + o.tip_u1) : std::hypot(o.L + o.tip_u1, o.tip_u2), o.L);
        },
        integrate, (check_energy || ec) ? &balance : nullptr);
    st.status() = out.result.status();
    st.warnings = monitor.warnings();
    if (ec) {  // the scheme's own account: per-step defect (D30) and E - E0 - W from the step audits
      std::ostringstream os;
      os.precision(3);
      os << "energy-conserving step audit: largest per-step defect |E1 - E0 - W_step| / E = " << balance.max_step_defect()
         << "; at the end E - E0 - W = " << balance.energy() - E_start - balance.work() << " J (E0 = " << E_start << " J";
      if (balance.numerical_dissipation() != 0.0)  // rho_inf < 1: W is net of it
        os << "; W includes the numerical dissipation -" << balance.numerical_dissipation() << " J";
      os << "); with W by the step-midpoint rule (the account of the other schemes) " << balance.energy() - E_start - balance.midpoint_work()
         << " J, by the trapezoid of the states " << balance.energy() - E_start - balance.trapezoid_work() << " J";
      st.notes.push_back(os.str());
    }
    st.steps = out.result.steps;
    st.total_iterations = out.result.total_iterations;
  } catch (const AnalysisError& e) {
    // A failed static preload (or a solver error) ends the run like a failed step: a
    // message and the rows streamed so far (CLI exit 3, Python AnalysisError), or an
    // interruption when Ctrl-C stopped the preload.
    st.completed = false;
    st.interrupted = cancel_requested();
    st.message = st.interrupted ? std::string("sliding run interrupted before the first step: ") + e.what() : e.what();
    if (!st.interrupted && !table.empty())  // a balance check stopped the run: say what was kept
      st.message += "; results up to t = " + slidebeam::detail::format_value(table.last_row[0]) + " s kept";
  }
  return st;
}

}  // namespace detail

/// Runs a sliding case, streaming rows to `on_row` as they are computed and, with
/// [output] shape = true, each row's nodal shape to `on_shape` right after it (and with
/// [output] forces = true its element forces to `on_forces`).
inline SlidingRunStatus run_sliding_case(const SlidingCase& c, ResultTable& table,
                                         const std::function<void(const std::vector<std::string>&)>& on_header,
                                         const std::function<void(const std::vector<double>&)>& on_row,
                                         const ShapeObserver& on_shape = {}, const ForcesObserver& on_forces = {}) {
  table.columns = sliding_columns(c);
  if (on_header) on_header(table.columns);
  switch (c.formulation) {
    case SlidingFormulation::Corotational:
      return detail::run_sliding_with(c, SlidingCorotationalBeam2D(c.section, c.measure, c.gravity), table, on_row, on_shape, on_forces);
    case SlidingFormulation::UpdatedLagrangian:
      return detail::run_sliding_with(c, SlidingULBeam2D(c.section, c.gravity, c.membrane), table, on_row, on_shape, on_forces);
    case SlidingFormulation::Stretched:
      return detail::run_sliding_with(c, SlidingStretchedBeam2D(c.section, c.gravity, c.membrane), table, on_row, on_shape, on_forces);
    case SlidingFormulation::Linear:
      // with the axial force of the inextensible beam: Tabarrok's (3.1.54)
      return detail::run_sliding_with(c, SlidingLinearBeam2D(c.section, c.gravity, true), table, on_row, on_shape, on_forces);
  }
  return {};
}

}  // namespace slidebeam::io
