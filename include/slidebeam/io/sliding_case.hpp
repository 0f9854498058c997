#pragma once
// The [sliding] case: a finite-element sliding beam (chapters 5 and 6) from a case file.
//
//   title = "..."
//   [beam]     E, A, I, rho (SI), total_length = L_B (optional: the longest free length of the run)
//   [channel]  exit = [x, y] (default [0, 0]), angle = degrees of J1 from the global x axis (default 0)
//   [motion]   kind = ... (io/motion_spec.hpp)
//   [sliding]  formulation = "cc" | "ul" | "stretched" | "linear"   (5.2, 5.1.1, 5.1.2, 6.1)
//              elements = n (default 8), strain = "cgsm" | "cesm" (cc only), far_end = "free" | "clamped",
//              gravity = [g1, g2] in the channel frame [m/s^2] (default none)
//   [damping]  kind = "none" | "rayleigh" (alpha, beta) | "yuh-young" (k1 = 0.4874, k2 = 3.124) (6.1.1)
//   [[loads]]  f1, f2, moment (channel frame, at the tip) and history = ... (as dynamic cases)
//   [initial]  tip_load = [f1, f2, moment] or tip_deflection = d (transverse, solved for f2):
//              static deflection released at t_start (section 6.3); velocity = "mesh" | "material"
//   [analysis] t_end, dt, t_start, integrator = "newmark" | "generalized-alpha", beta, gamma,
//              rho_inf, newton, tolerances, max_cutbacks (as dynamic cases)
//   [output]   every = k (write every k-th step)
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/core/cancellation.hpp"
#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/elements/sliding_linear_beam2d.hpp"
#include "slidebeam/elements/sliding_stretched_beam2d.hpp"
#include "slidebeam/elements/sliding_ul_beam2d.hpp"
#include "slidebeam/io/case_dynamic.hpp"
#include "slidebeam/io/motion_spec.hpp"
#include "slidebeam/io/result_table.hpp"
#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/sliding/sliding_run.hpp"

namespace slidebeam::io {

enum class SlidingFormulation { Corotational, UpdatedLagrangian, Stretched, Linear };

struct SlidingCase {
  std::string title, description;
  BeamSection2D section;
  StrainMeasure measure = StrainMeasure::GreenLagrange;
  SlidingFormulation formulation = SlidingFormulation::Corotational;
  MotionSpec motion;
  SlidingBeamOptions options;
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();  ///< channel frame
  ChannelPlacement channel;
  std::vector<SlidingTipLoad> loads;
  SlidingRunSettings run;
  std::optional<double> initial_tip_deflection;  ///< solve the preload f2 for this deflection
};

struct SlidingRunStatus {
  bool completed = false;
  bool interrupted = false;
  std::string message;
  long steps = 0;
  long total_iterations = 0;
  double preload = 0.0;  ///< the tip load of the initial static deflection [N]
};

inline SlidingCase parse_sliding_case(const toml::table& root) {
  SlidingCase c;
  const TableReader top(root, "", {"title", "description", "beam", "channel", "motion", "sliding", "damping", "loads", "initial",
                                   "analysis", "output"});
  c.title = top.string("title", std::string());
  c.description = top.string("description", std::string());
  {
    const TableReader b(*top.subtable("beam", true), "beam", {"E", "A", "I", "rho", "total_length"});
    c.section.E = b.number("E");
    c.section.A = b.number("A");
    c.section.I = b.number("I");
    c.section.rho = b.number("rho");
    c.section.validate("beam");
    require_positive("beam.rho", c.section.rho);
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
    const TableReader s(*st, "sliding", {"formulation", "elements", "strain", "far_end", "gravity"});
    const std::string f = s.choice("formulation", {"cc", "ul", "stretched", "linear"}, std::string("cc"));
    c.formulation = f == "cc"          ? SlidingFormulation::Corotational
                    : f == "ul"        ? SlidingFormulation::UpdatedLagrangian
                    : f == "stretched" ? SlidingFormulation::Stretched
                                       : SlidingFormulation::Linear;
    c.options.elements = s.integer("elements", 8);
    if (c.options.elements < 1 || c.options.elements > 100000)
      throw InputError("sliding.elements", "must be in 1..100000, got " + std::to_string(c.options.elements));
    const std::string sm = s.choice("strain", {"cgsm", "cesm"}, std::string("cgsm"));
    if (s.has("strain") && c.formulation != SlidingFormulation::Corotational)
      throw InputError("sliding.strain", "applies to formulation = \"cc\" only");
    c.measure = sm == "cgsm" ? StrainMeasure::GreenLagrange : StrainMeasure::Engineering;
    c.options.far_end_clamped = s.choice("far_end", {"free", "clamped"}, std::string("free")) == "clamped";
    if (s.has("gravity")) c.gravity = s.point2("gravity");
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
  if (const toml::table* it = top.subtable("initial", false)) {
    const TableReader r(*it, "initial", {"tip_load", "tip_deflection", "velocity", "increments"});
    if (r.has("tip_load") && r.has("tip_deflection"))
      throw InputError("initial", "give either tip_load or tip_deflection, not both");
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
    if (c.run.initial.preload_increments < 1)
      throw InputError("initial.increments", "must be >= 1, got " + std::to_string(c.run.initial.preload_increments));
  }
  {
    const TableReader a(*top.subtable("analysis", true), "analysis",
                        {"t_start", "t_end", "dt", "integrator", "beta", "gamma", "rho_inf", "newton", "energy_tolerance",
                         "absolute_energy_tolerance", "residual_tolerance", "max_iterations", "max_cutbacks"});
    c.run.time.t_start = a.number("t_start", 0.0);
    read_dynamic_analysis(a, c.run.time);
  }
  if (const toml::table* ot = top.subtable("output", false)) {
    const TableReader o(*ot, "output", {"every"});
    c.run.time.record_every = o.integer("every", 1);
    if (c.run.time.record_every < 1)
      throw InputError("output.every", "must be >= 1, got " + std::to_string(c.run.time.record_every));
  }
  const double L0 = c.motion.motion.at(c.run.time.t_start).L;
  std::optional<double> LB;
  if (c.options.total_length > 0.0) LB = c.options.total_length;
  validate_motion(c.motion, c.run.time.t_start, c.run.time.t_end, 1e-3 * std::max(L0, 1e-300), LB);
  return c;
}

namespace detail {

template <class E>
SlidingRunStatus run_sliding_with(const SlidingCase& c, const E& element, ResultTable& table,
                                  const std::function<void(const std::vector<double>&)>& on_row) {
  SlidingRunStatus st;
  SlidingRunSettings rs = c.run;
  if (c.initial_tip_deflection) {
    // Secant iteration on the transverse preload f2 for the requested static tip deflection.
    const double target = *c.initial_tip_deflection;
    const double L0 = c.motion.motion.at(rs.time.t_start).L;
    auto deflection = [&](double f2) {
      SlidingBeamSystem<E> s(element, c.motion.motion, c.options, {});
      SlidingTipLoad load;
      load.f2 = f2;
      const Eigen::VectorXd u = static_preload_state(s, rs.time.t_start, load, rs.initial.preload_increments, rs.time.newton);
      return s.full(u)[s.dofs().index(s.elements(), 1)];
    };
    double f_a = 3.0 * c.section.EI() * target / (L0 * L0 * L0);  // linear cantilever PL^3/(3EI)
    double d_a = deflection(f_a);
    double f_b = f_a * target / d_a, d_b = deflection(f_b);
    for (int it = 0; it < 30 && std::abs(d_b - target) > 1e-10 * std::abs(target); ++it) {
      const double f_c = f_b + (target - d_b) * (f_b - f_a) / (d_b - d_a);
      f_a = f_b;
      d_a = d_b;
      f_b = f_c;
      d_b = deflection(f_b);
    }
    if (std::abs(d_b - target) > 1e-8 * std::abs(target))
      throw AnalysisError("initial.tip_deflection: no static tip load found that gives a deflection of " +
                          slidebeam::detail::format_value(target) + " m (reached " + slidebeam::detail::format_value(d_b) + ")");
    rs.initial.preload.f2 = f_b;
  }
  SlidingBeamSystem<E> sys(element, c.motion.motion, c.options, c.loads);
  st.preload = rs.initial.preload.f2;
  auto out = run_sliding(sys, rs, c.channel, [&](const std::vector<double>& row) {
    table.rows.push_back(row);
    if (on_row) on_row(row);
  });
  st.completed = out.result.completed;
  st.interrupted = out.result.interrupted;
  st.message = out.result.message;
  st.steps = out.result.steps;
  st.total_iterations = out.result.total_iterations;
  return st;
}

}  // namespace detail

/// Runs a sliding case, streaming rows to `on_row` as they are computed.
inline SlidingRunStatus run_sliding_case(const SlidingCase& c, ResultTable& table,
                                         const std::function<void(const std::vector<std::string>&)>& on_header,
                                         const std::function<void(const std::vector<double>&)>& on_row) {
  table.columns = sliding_columns();
  if (on_header) on_header(table.columns);
  switch (c.formulation) {
    case SlidingFormulation::Corotational:
      return detail::run_sliding_with(c, SlidingCorotationalBeam2D(c.section, c.measure, c.gravity), table, on_row);
    case SlidingFormulation::UpdatedLagrangian:
      return detail::run_sliding_with(c, SlidingULBeam2D(c.section, c.gravity), table, on_row);
    case SlidingFormulation::Stretched:
      return detail::run_sliding_with(c, SlidingStretchedBeam2D(c.section, c.gravity), table, on_row);
    case SlidingFormulation::Linear:
      // with the axial force of the inextensible beam: Tabarrok's (3.1.54)
      return detail::run_sliding_with(c, SlidingLinearBeam2D(c.section, c.gravity, true), table, on_row);
  }
  return {};
}

}  // namespace slidebeam::io
