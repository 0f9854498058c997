#pragma once
// Case files (TOML): section, material, mesh, supports, loads, analysis settings and
// what to record. The same parsed case runs from the CLI and from Python. Every key is
// checked; see docs/case-files.md for the reference of keys, units and defaults.
#include <Eigen/Core>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "slidebeam/base/overloaded.hpp"
#include "slidebeam/frame/model.hpp"
#include "slidebeam/io/case3d.hpp"
#include "slidebeam/io/case_dynamic.hpp"
#include "slidebeam/io/node_ref.hpp"
#include "slidebeam/io/galerkin_case.hpp"
#include "slidebeam/io/sliding_case.hpp"
#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

namespace slidebeam::io {

struct SupportSpec {
  int node = 0;
  std::vector<int> dofs;
};

struct LoadSpec {
  int node = 0;
  double fx = 0.0, fy = 0.0, moment = 0.0;
  LoadHistory history{};  ///< dynamics: f(t) scaling the load (statics: the load factor)
};

/// Which model a case describes, chosen by a top-level table ([galerkin], [sliding],
/// [frame3d]; default: a planar frame mesh).
enum class CaseModel { Frame, Galerkin, Sliding, Frame3D };

/// A planar frame (the default model of a case file): mesh, section, supports, loads and
/// the analysis, static or dynamic.
struct FrameCase {
  BeamSection2D section;
  StrainMeasure formulation = StrainMeasure::GreenLagrange;
  BeamFormulation beam_formulation = BeamFormulation::Corotational;
  // Mesh: a straight beam (start, end, elements) or explicit nodes and elements.
  bool straight = true;
  Eigen::Vector2d start{0, 0}, end{1, 0};
  int elements = 0;
  std::vector<Eigen::Vector2d> nodes;
  std::vector<std::array<int, 2>> connectivity;
  std::vector<SupportSpec> supports;
  std::vector<LoadSpec> loads;
  StaticSettings analysis;
  bool dynamic = false;
  DynamicCase dyn;
  int record_every = 1;
  int tip_node = -1;               ///< node whose state is written as tip_*; default: last node
  std::vector<int> record_nodes;   ///< further nodes written as n<i>_u1, n<i>_u2, n<i>_theta
  bool reactions = false;          ///< [output] reactions: r<i>_f1, r<i>_f2, r<i>_moment of every supported node
  bool shape = false;              ///< [output] shape: every node's position, rotation and displacement per row (fem/nodal_shape.hpp)
  bool forces = false;             ///< [output] forces: every element's end section forces N, V, M per row (fem/element_forces.hpp)
  /// The supported nodes, ascending, once each (the nodes of the reaction columns).
  std::vector<int> supported_nodes() const {
    std::vector<int> n;
    for (const auto& s : supports) n.push_back(s.node);
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
  }

  int num_nodes() const { return straight ? elements + 1 : static_cast<int>(nodes.size()); }
};

/// A parsed, validated case: its title and one of the four models (the alternatives in
/// the order of CaseModel). Runners dispatch with one std::visit (io/case_runner.hpp).
struct CaseSpec {
  std::string title;
  std::string description;
  std::variant<FrameCase, GalerkinCase, SlidingCase, Frame3DCase> model;

  CaseModel kind() const noexcept { return static_cast<CaseModel>(model.index()); }
  FrameCase& frame() { return std::get<FrameCase>(model); }
  const FrameCase& frame() const { return std::get<FrameCase>(model); }
  GalerkinCase& galerkin() { return std::get<GalerkinCase>(model); }
  const GalerkinCase& galerkin() const { return std::get<GalerkinCase>(model); }
  SlidingCase& sliding() { return std::get<SlidingCase>(model); }
  const SlidingCase& sliding() const { return std::get<SlidingCase>(model); }
  Frame3DCase& frame3d() { return std::get<Frame3DCase>(model); }
  const Frame3DCase& frame3d() const { return std::get<Frame3DCase>(model); }
};

namespace detail {

/// A node reference: an index, or "start"/"end"/"tip" for a straight beam.
inline int node_ref(const TableReader& r, const std::string& key, const FrameCase& c) {
  const int count = c.num_nodes();
  return read_node_ref(r, key, NodeNaming{count, 0, count - 1, {}});
}

inline int dof_from_name(const std::string& field, const std::string& name) {
  if (name == "u1") return U1;
  if (name == "u2") return U2;
  if (name == "theta") return THETA;
  throw InputError(field, "unknown DOF '" + name + "'" + did_you_mean(name, {"u1", "u2", "theta"}) + "; use u1, u2, theta");
}

inline const toml::array* array_of_tables(const toml::table& root, const std::string& key) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) throw InputError(key, "must be an array of tables ([[" + key + "]])");
  return a;
}

}  // namespace detail

/// The TOML tree of a case file (syntax only). `source` names the file in errors.
inline toml::table parse_case_tree(const std::string& text, const std::string& source = "case") {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML syntax error at line " << e.source().begin.line << ", column " << e.source().begin.column << ": " << e.description();
    throw InputError(source, os.str());
  }
}

inline CaseSpec parse_case(const toml::table& root, const std::string& source);

/// Parses and validates a case from TOML text. `source` names the file in errors.
inline CaseSpec parse_case(const std::string& text, const std::string& source = "case") { return parse_case(parse_case_tree(text, source), source); }

/// Validates a case from its TOML tree (e.g. after io/case_overrides.hpp changed it).
inline CaseSpec parse_case(const toml::table& root, const std::string& source) {
  CaseSpec spec;
  auto titled = [&spec](auto&& model) {
    spec.title = model.title;
    spec.description = model.description;
    spec.model = std::move(model);
    return spec;
  };
  // Model routes: a top-level table names a model with its own keys (docs/galerkin.md).
  if (root.contains("galerkin")) return titled(parse_galerkin_case(root, source));
  if (root.contains("sliding")) return titled(parse_sliding_case(root));
  if (root.contains("frame3d")) return titled(parse_frame3d_case(root));
  for (const auto& kv : root) {  // a misspelt model table
    const std::string k(kv.first.str());
    const std::string dym = did_you_mean(k, {"galerkin", "sliding", "frame3d"});
    if (!dym.empty()) throw InputError(k, "unknown key" + dym);
  }
  for (const char* k : {"beam", "motion"})  // tables of a sliding-beam model without its model table
    if (root.contains(k))
      throw InputError(k, std::string("[") + k + "] belongs to a sliding-beam model: add a [galerkin] table (modal model, "
                                                 "docs/galerkin.md) or a [sliding] table (finite elements, docs/sliding-beams.md)");
  const TableReader top(root, "", {"title", "description", "material", "section", "mesh", "supports", "loads", "analysis", "output",
                                   "mass", "damping", "gravity", "point_masses", "springs", "trusses", "initial"});
  spec.title = top.string("title", std::string());
  spec.description = top.string("description", std::string());
  FrameCase& c = spec.model.emplace<FrameCase>();

  {
    const TableReader m(*top.subtable("material", true), "material", {"E", "rho", "name"});
    c.section.E = m.number("E");
    c.section.rho = m.number("rho", 0.0);
    const TableReader s(*top.subtable("section", true), "section", {"A", "I", "name"});
    c.section.A = s.number("A");
    c.section.I = s.number("I");
    require_positive("material.E", c.section.E);
    require_non_negative("material.rho", c.section.rho);
    require_positive("section.A", c.section.A);
    require_positive("section.I", c.section.I);
  }
  {
    const TableReader m(*top.subtable("mesh", true), "mesh", {"start", "end", "elements", "nodes", "connectivity", "formulation"});
    const std::string f = m.choice("formulation", {"cgsm", "cesm", "ul"}, std::string("cgsm"));
    c.formulation = f == "cesm" ? StrainMeasure::Engineering : StrainMeasure::GreenLagrange;
    c.beam_formulation = f == "ul" ? BeamFormulation::UpdatedLagrangian : BeamFormulation::Corotational;
    if (m.has("nodes")) {
      c.straight = false;
      if (m.has("start") || m.has("end") || m.has("elements"))
        throw InputError("mesh", "give either start/end/elements (a straight beam) or nodes/connectivity, not both");
      const toml::array* nodes = m.node("nodes")->as_array();
      if (!nodes || nodes->empty()) throw InputError("mesh.nodes", "must be a non-empty array of points [[x, y], ...]");
      for (std::size_t i = 0; i < nodes->size(); ++i) {
        const toml::array* p = nodes->get(i)->as_array();
        if (!p || p->size() != 2) throw InputError("mesh.nodes[" + std::to_string(i) + "]", "must be a point [x, y]");
        Eigen::Vector2d x;
        for (int k = 0; k < 2; ++k) {
          auto v = p->get(k)->value<double>();
          if (!v) throw InputError("mesh.nodes[" + std::to_string(i) + "]", "coordinates must be numbers");
          require_finite("mesh.nodes[" + std::to_string(i) + "]", *v);
          x[k] = *v;
        }
        c.nodes.push_back(x);
      }
      const toml::node* conn = m.node("connectivity");
      if (!conn || !conn->is_array()) throw InputError("mesh.connectivity", "is required with mesh.nodes (an array of [node1, node2])");
      const toml::array& ca = *conn->as_array();
      for (std::size_t i = 0; i < ca.size(); ++i) {
        const toml::array* e = ca.get(i)->as_array();
        const std::string fld = "mesh.connectivity[" + std::to_string(i) + "]";
        if (!e || e->size() != 2) throw InputError(fld, "must be a pair [node1, node2]");
        std::array<int, 2> ids{};
        for (int k = 0; k < 2; ++k) {
          auto v = e->get(k)->value_exact<int64_t>();
          if (!v) throw InputError(fld, "node indices must be integers");
          if (*v < 0 || *v >= static_cast<int64_t>(c.nodes.size()))
            throw InputError(fld, "node " + std::to_string(*v) + " does not exist (0.." + std::to_string(c.nodes.size() - 1) + ")");
          ids[k] = static_cast<int>(*v);
        }
        c.connectivity.push_back(ids);
      }
      if (c.connectivity.empty()) throw InputError("mesh.connectivity", "must list at least one element");
    } else {
      c.start = m.point2("start");
      c.end = m.point2("end");
      c.elements = m.integer("elements");
      if (c.elements < 1) throw InputError("mesh.elements", "must be >= 1, got " + std::to_string(c.elements));
      if (c.elements > kMaxFrameElements)
        throw InputError("mesh.elements", "must be <= " + std::to_string(kMaxFrameElements) + " (the frame limit), got " + std::to_string(c.elements));
      if ((c.end - c.start).norm() == 0.0) throw InputError("mesh.end", "must differ from mesh.start (beam length must be > 0)");
    }
  }
  if (const toml::array* sup = detail::array_of_tables(root, "supports")) {
    for (std::size_t i = 0; i < sup->size(); ++i) {
      const std::string path = "supports[" + std::to_string(i) + "]";
      const TableReader r(*sup->get(i)->as_table(), path, {"node", "fix"});
      SupportSpec s;
      s.node = detail::node_ref(r, "node", c);
      const toml::node* fix = r.node("fix");
      const toml::array* fa = fix ? fix->as_array() : nullptr;
      if (!fa || fa->empty()) throw InputError(r.field("fix"), "is required: a list of DOFs such as [\"u1\", \"u2\", \"theta\"]");
      for (const auto& d : *fa) {
        auto name = d.value_exact<std::string>();
        if (!name) throw InputError(r.field("fix"), "entries must be DOF names u1, u2, theta");
        s.dofs.push_back(detail::dof_from_name(r.field("fix"), *name));
      }
      c.supports.push_back(s);
    }
  }
  if (c.supports.empty()) throw InputError("supports", "at least one [[supports]] entry is required (otherwise the beam is free to move as a rigid body)");
  if (const toml::array* loads = detail::array_of_tables(root, "loads")) {
    for (std::size_t i = 0; i < loads->size(); ++i) {
      const std::string path = "loads[" + std::to_string(i) + "]";
      const TableReader r(*loads->get(i)->as_table(), path, {"node", "force", "moment", "history", "t1", "t2", "times", "values"});
      LoadSpec l;
      l.node = detail::node_ref(r, "node", c);
      if (r.has("force")) {
        const Eigen::Vector2d f = r.point2("force");
        l.fx = f.x();
        l.fy = f.y();
      }
      l.moment = r.number("moment", 0.0);
      require_finite(r.field("moment"), l.moment);
      if (!r.has("force") && !r.has("moment")) throw InputError(path, "a load needs force = [fx, fy] and/or moment = m");
      l.history = read_history(r, "constant");
      c.loads.push_back(l);
    }
  }
  {
    const toml::table* at = top.subtable("analysis", true);
    const std::string type = TableReader(*at, "analysis", {"type", "increments", "load_factor", "newton", "energy_tolerance",
                                                           "absolute_energy_tolerance", "residual_tolerance", "max_iterations",
                                                           "max_cutbacks", "energy_residual", "integrator", "dt", "t_end", "beta", "gamma", "rho_inf",
                                                           "rtol", "atol", "max_order", "max_steps", "balance_check", "balance_tolerance", "line_search",
                                                           "adaptive", "dt_min", "dt_max", "control", "arc_length", "branch_check"})
                                 .choice("type", {"static", "dynamic"}, std::string("static"));
    c.dynamic = type == "dynamic";
    if (c.dynamic) {
      const TableReader a(*at, "analysis", {"type", "integrator", "dt", "t_end", "beta", "gamma", "rho_inf", "newton", "energy_tolerance",
                                            "absolute_energy_tolerance", "residual_tolerance", "max_iterations", "max_cutbacks",
                                            "energy_residual", "rtol", "atol", "max_order", "max_steps", "balance_check", "balance_tolerance",
                                            "adaptive", "dt_min", "dt_max"});
      read_dynamic_analysis(a, c.dyn.settings, &c.dyn.ida, &c.dyn.adaptive);
      read_balance_check(a, c.dyn.balance, false);
    } else {
      const TableReader a(*at, "analysis", {"type", "increments", "load_factor", "newton", "energy_tolerance", "absolute_energy_tolerance",
                                            "residual_tolerance", "max_iterations", "max_cutbacks", "energy_residual", "line_search",
                                            "control", "arc_length", "max_steps", "branch_check"});
      c.analysis.increments = a.integer("increments", 10);
      c.analysis.control = a.choice("control", {"load", "arc-length"}, std::string("load")) == "arc-length" ? StaticControl::ArcLength
                                                                                                         : StaticControl::Load;
      c.analysis.arc_length = a.number("arc_length", 0.0);
      if (a.has("arc_length")) require_positive("analysis.arc_length", c.analysis.arc_length);
      c.analysis.max_steps = a.integer("max_steps", 0);
      if (a.has("max_steps") && c.analysis.max_steps < 1)
        throw InputError("analysis.max_steps", "must be >= 1, got " + std::to_string(c.analysis.max_steps));
      if (c.analysis.control != StaticControl::ArcLength)
        for (const char* k : {"arc_length", "max_steps"})
          if (a.has(k)) throw InputError(std::string("analysis.") + k, "only applies with analysis.control = \"arc-length\"");
      c.analysis.branch_check = a.boolean("branch_check", true);
      c.analysis.final_load_factor = a.number("load_factor", 1.0);
      c.analysis.newton.method = read_newton_method(a);
      c.analysis.newton.energy_tolerance = a.number("energy_tolerance", c.analysis.newton.energy_tolerance);
      c.analysis.newton.absolute_energy_tolerance = a.number("absolute_energy_tolerance", 0.0);
      c.analysis.newton.energy_residual = read_energy_residual(a);
      c.analysis.newton.line_search = read_line_search(a);
      require_non_negative("analysis.absolute_energy_tolerance", c.analysis.newton.absolute_energy_tolerance);
      c.analysis.newton.residual_tolerance = a.number("residual_tolerance", c.analysis.newton.residual_tolerance);
      const int default_iters = c.analysis.newton.method == NewtonMethod::Full ? 30 : 1000;
      c.analysis.newton.max_iterations = a.integer("max_iterations", default_iters);
      c.analysis.max_cutbacks = a.integer("max_cutbacks", StaticSettings{}.max_cutbacks);
      if (c.analysis.increments > kMaxIncrements)
        throw InputError("analysis.increments", "must be <= 1e8, got " + std::to_string(c.analysis.increments));
      validate(c.analysis);
    }
    if (!c.dynamic)
      for (const char* k : {"mass", "damping", "initial"})
        if (top.has(k)) throw InputError(k, std::string("[") + k + "] only applies to dynamic analyses (analysis.type = \"dynamic\")");
    if (const toml::table* mt = top.subtable("mass", false)) {
      const TableReader m(*mt, "mass", {"model", "rotary_inertia"});
      const std::string model = m.choice("model", {"corotational", "conventional", "lumped"}, std::string("corotational"));
      c.dyn.mass_model = model == "corotational" ? BeamMassModel::Corotational : model == "conventional" ? BeamMassModel::Conventional : BeamMassModel::Lumped;
      if (const toml::node* ri = mt->get("rotary_inertia")) {
        auto b = ri->value_exact<bool>();
        if (!b) throw InputError("mass.rotary_inertia", "must be true or false");
        c.dyn.rotary_inertia = *b;
      }
    }
    if (const toml::table* dt = top.subtable("damping", false)) {
      const TableReader d(*dt, "damping", {"alpha", "beta"});
      c.dyn.rayleigh_alpha = d.number("alpha", 0.0);
      c.dyn.rayleigh_beta = d.number("beta", 0.0);
      require_non_negative("damping.alpha", c.dyn.rayleigh_alpha);
      require_non_negative("damping.beta", c.dyn.rayleigh_beta);
    }
    // The planar UL beam has one inertia model and no Rayleigh damping (ul_beam2d.hpp):
    // refuse what it would silently ignore.
    if (c.beam_formulation == BeamFormulation::UpdatedLagrangian) {
      const char* ul = " is not available for the updated Lagrangian beam (mesh.formulation = \"ul\")";
      if (c.dyn.rayleigh_alpha > 0.0 || c.dyn.rayleigh_beta > 0.0)
        throw InputError(c.dyn.rayleigh_alpha > 0.0 ? "damping.alpha" : "damping.beta",
                         std::string("Rayleigh damping") + ul + "; use [[springs]] with damping on the DOFs");
      if (const toml::table* mt = top.subtable("mass", false)) {
        if (mt->contains("model") && c.dyn.mass_model != BeamMassModel::Conventional)
          throw InputError("mass.model", std::string("\"") + (c.dyn.mass_model == BeamMassModel::Lumped ? "lumped" : "corotational") +
                                             "\"" + ul + ": it has its consistent mass in the last configuration (\"conventional\")");
        if (c.dyn.rotary_inertia) throw InputError("mass.rotary_inertia", std::string("rotary inertia") + ul);
      }
    }
    if (const toml::table* gt = top.subtable("gravity", false)) {
      const TableReader g(*gt, "gravity", {"acceleration", "history", "t1", "t2", "times", "values"});
      c.dyn.gravity = g.point2("acceleration");
      c.dyn.gravity_history = read_history(g, "constant");
    }
    if (const toml::array* pm = detail::array_of_tables(root, "point_masses"))
      for (std::size_t i = 0; i < pm->size(); ++i) {
        const TableReader r(*pm->get(i)->as_table(), "point_masses[" + std::to_string(i) + "]", {"node", "mass", "rotary_inertia"});
        PointMassCase p;
        p.node = detail::node_ref(r, "node", c);
        p.mass = r.number("mass");
        p.rotary_inertia = r.number("rotary_inertia", 0.0);
        require_non_negative(r.field("mass"), p.mass);
        require_non_negative(r.field("rotary_inertia"), p.rotary_inertia);
        c.dyn.point_masses.push_back(p);
      }
    if (const toml::array* sp = detail::array_of_tables(root, "springs"))
      for (std::size_t i = 0; i < sp->size(); ++i) {
        const TableReader r(*sp->get(i)->as_table(), "springs[" + std::to_string(i) + "]", {"node", "dof", "stiffness", "damping"});
        SpringCase p;
        p.node = detail::node_ref(r, "node", c);
        p.dof = detail::dof_from_name(r.field("dof"), r.string("dof"));
        p.stiffness = r.number("stiffness", 0.0);
        p.damping = r.number("damping", 0.0);
        require_non_negative(r.field("stiffness"), p.stiffness);
        require_non_negative(r.field("damping"), p.damping);
        c.dyn.springs.push_back(p);
      }
    if (const toml::array* tr = detail::array_of_tables(root, "trusses"))
      for (std::size_t i = 0; i < tr->size(); ++i) {
        const TableReader r(*tr->get(i)->as_table(), "trusses[" + std::to_string(i) + "]", {"node1", "node2", "E", "A", "rho", "lumped_mass"});
        TrussCase t;
        t.node1 = detail::node_ref(r, "node1", c);
        t.node2 = detail::node_ref(r, "node2", c);
        t.E = r.number("E");
        t.A = r.number("A");
        t.rho = r.number("rho", 0.0);
        require_positive(r.field("E"), t.E);
        require_positive(r.field("A"), t.A);
        require_non_negative(r.field("rho"), t.rho);
        if (const toml::node* lm = r.node("lumped_mass")) {
          auto b = lm->value_exact<bool>();
          if (!b) throw InputError(r.field("lumped_mass"), "must be true or false");
          t.lumped = *b;
        }
        c.dyn.trusses.push_back(t);
      }
    if (const toml::table* it = top.subtable("initial", false)) {
      const TableReader ini(*it, "initial", {"displacement", "velocity"});
      for (const char* key : {"displacement", "velocity"}) {
        const toml::node* n = it->get(key);
        if (!n) continue;
        const toml::array* a = n->as_array();
        if (!a || !a->is_array_of_tables()) throw InputError(std::string("initial.") + key, std::string("must be an array of tables [[initial.") + key + "]]");
        for (std::size_t i = 0; i < a->size(); ++i) {
          const std::string path = std::string("initial.") + key + "[" + std::to_string(i) + "]";
          const TableReader r(*a->get(i)->as_table(), path, {"node", "u1", "u2", "theta"});
          const int node = detail::node_ref(r, "node", c);
          int d = 0;
          for (const char* dof : {"u1", "u2", "theta"}) {
            if (r.has(dof)) {
              const double v = r.number(dof);
              require_finite(r.field(dof), v);
              (std::string(key) == "velocity" ? c.dyn.initial_velocity : c.dyn.initial_displacement).push_back({node, d, v});
            }
            ++d;
          }
        }
      }
    }
  }
  c.tip_node = c.num_nodes() - 1;
  if (const toml::table* ot = top.subtable("output", false)) {
    const TableReader o(*ot, "output", {"tip_node", "nodes", "every", "reactions", "shape", "forces"});
    c.record_every = o.integer("every", 1);
    c.reactions = o.boolean("reactions", false);
    c.shape = o.boolean("shape", false);
    c.forces = o.boolean("forces", false);
    if (c.record_every < 1) throw InputError("output.every", "must be >= 1, got " + std::to_string(c.record_every));
    if (o.has("tip_node")) c.tip_node = detail::node_ref(o, "tip_node", c);
    if (const toml::node* n = o.node("nodes")) {
      const toml::array* a = n->as_array();
      if (!a) throw InputError("output.nodes", "must be an array of node indices");
      for (const auto& e : *a) {
        auto v = e.value_exact<int64_t>();
        if (!v || *v < 0 || *v >= c.num_nodes())
          throw InputError("output.nodes", "entries must be node indices 0.." + std::to_string(c.num_nodes() - 1));
        c.record_nodes.push_back(static_cast<int>(*v));
      }
    }
  }
  return spec;
}

inline std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("case", "'" + path + "' is a directory, not a case file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("case", "cannot open case file '" + path + "'" + (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

inline CaseSpec load_case_file(const std::string& path) { return parse_case(read_text_file(path), path); }

/// The model a frame case describes.
inline Model2D build_model(const FrameCase& c) {
  Model2D m;
  if (c.straight) {
    m.add_straight_beam(c.start, c.end, c.elements, c.section, c.formulation, c.beam_formulation);
  } else {
    for (const auto& x : c.nodes) m.add_node(x.x(), x.y());
    for (const auto& e : c.connectivity) m.add_beam(e[0], e[1], c.section, c.formulation, c.beam_formulation);
  }
  for (const auto& s : c.supports)
    for (int d : s.dofs) m.fix(s.node, d);
  for (const auto& l : c.loads) {
    const TimeFunction f = c.dynamic ? TimeFunction(l.history.function()) : TimeFunction();
    if (l.fx != 0.0) m.add_load(l.node, U1, l.fx, f);
    if (l.fy != 0.0) m.add_load(l.node, U2, l.fy, f);
    if (l.moment != 0.0) m.add_load(l.node, THETA, l.moment, f);
  }
  if (c.dynamic) {
    m.set_mass_model(c.dyn.mass_model, c.dyn.rotary_inertia);
    m.set_rayleigh_damping(c.dyn.rayleigh_alpha, c.dyn.rayleigh_beta);
    if (c.dyn.gravity.squaredNorm() > 0.0) m.set_gravity(c.dyn.gravity, c.dyn.gravity_history.function());
  } else if (c.dyn.gravity.squaredNorm() > 0.0) {
    m.set_gravity(c.dyn.gravity);  // statics: gravity scaled with the load factor
  }
  for (const auto& p : c.dyn.point_masses) m.add_point_mass(p.node, p.mass, p.rotary_inertia);
  for (const auto& s : c.dyn.springs) m.add_spring(s.node, s.dof, s.stiffness, s.damping);
  for (const auto& t : c.dyn.trusses) m.add_truss(t.node1, t.node2, t.E, t.A, t.rho, t.lumped);
  return m;
}

/// The planar model of a case (InputError for the other kinds of model).
inline Model2D build_model(const CaseSpec& c) {
  if (c.kind() == CaseModel::Frame3D) throw InputError("frame3d", "a [frame3d] case has a 3D model: use build_model3d(c.frame3d())");
  if (c.kind() != CaseModel::Frame)
    throw InputError(c.kind() == CaseModel::Galerkin ? "galerkin" : "sliding",
                     c.kind() == CaseModel::Galerkin ? "a Galerkin modal case has no finite-element model"
                                                     : "a finite-element sliding-beam case has no frame model");
  return build_model(c.frame());
}

}  // namespace slidebeam::io
