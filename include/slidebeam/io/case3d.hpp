#pragma once
// The [frame3d] case: a 3D frame of updated Lagrangian beams (dissertation section 2.1.1,
// Bathe & Bolourchi 1979; frame/model3d.hpp, frame/beam_system3d.hpp) from a case file,
// static load control. Keys (docs/case-files.md, "[frame3d]"):
//
//   [frame3d]   formulation = "ul" (the only 3D beam so far; the table selects this model)
//   [material]  E, G or nu (G = E / (2 (1 + nu))), rho (default 0)
//   [section]   A, Iy, Iz, J (principal axes: local y = the orientation vector's part normal to the axis)
//   [mesh] or [[mesh]]  kind = "straight" (start, end) | "arc" (start, center, axis, angle in degrees),
//               elements, orientation = [x, y, z] (default [0, 0, 1]); a mesh whose first or last
//               point coincides with an existing node shares that node
//   [[supports]] node, fix = "clamp" | "pin" | ["u1", "u2", "u3", "r1", "r2", "r3"]
//   [[loads]]   node, force = [fx, fy, fz], moment = [mx, my, mz] (dead, global axes), x the load factor
//   [analysis]  type = "static", increments, load_factor, newton = "full" | "modified", tolerances,
//               max_iterations, max_cutbacks (as frame cases)
//   [output]    tip_node, nodes = [i, ...]
// A node is an index, "start" (first node of the first mesh), "end"/"tip" (last node of
// the last mesh) or a point [x, y, z] (the node there).
// Columns: load_factor, tip_u1..u3 (displacement), tip_r1..r3 (the rotation vector, angle x
// axis, of the tip triad from the proper rotation update), iterations; n<i>_u1..r3 per
// [output] node.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/frame/beam_system3d.hpp"
#include "slidebeam/frame/model3d.hpp"
#include "slidebeam/io/result_table.hpp"
#include "slidebeam/io/newton_keys.hpp"
#include "slidebeam/io/node_ref.hpp"
#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

namespace slidebeam::io {

struct Frame3DSupport {
  int node = 0;
  std::vector<int> dofs;
};

struct Frame3DLoad {
  int node = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
};

struct Frame3DCase {
  std::string title, description;
  BeamSection3D section;
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 2>> elements;
  std::vector<Eigen::Vector3d> orientation;  ///< per element
  int start_node = 0, end_node = 0;          ///< "start", "end"/"tip"
  std::vector<Frame3DSupport> supports;
  std::vector<Frame3DLoad> loads;
  StaticSettings analysis;
  int tip_node = -1;
  std::vector<int> record_nodes;
};

using Frame3DRunStatus = RunStatus;

namespace detail3d {

inline Eigen::Vector3d point3(const TableReader& r, const std::string& key) {
  const toml::node* n = r.node(key);
  if (!n) throw InputError(r.field(key), "is required (a vector [x, y, z])");
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) throw InputError(r.field(key), "must be a vector [x, y, z], got " + TableReader::describe(*n));
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(static_cast<std::size_t>(i));
    if (auto v = e.value_exact<double>()) p[i] = *v;
    else if (auto iv = e.value_exact<int64_t>()) p[i] = static_cast<double>(*iv);
    else throw InputError(r.field(key), "components must be numbers, got " + TableReader::describe(e));
    require_finite(r.field(key), p[i]);
  }
  return p;
}

/// The node at point p (within tol), or -1.
inline int node_at(const std::vector<Eigen::Vector3d>& nodes, const Eigen::Vector3d& p, double tol) {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if ((nodes[i] - p).norm() <= tol) return static_cast<int>(i);
  return -1;
}

inline double model_size(const Frame3DCase& c) {
  double s = 0.0;
  for (const auto& x : c.nodes) s = std::max(s, x.cwiseAbs().maxCoeff());
  return std::max(s, 1e-300);
}

inline int node_ref(const TableReader& r, const std::string& key, const Frame3DCase& c) {
  const auto at_point = [&c](const TableReader& rr, const std::string& k) {
    const Eigen::Vector3d p = point3(rr, k);
    const int id = node_at(c.nodes, p, 1e-9 * model_size(c));
    if (id < 0)
      throw InputError(rr.field(k), "no node at [" + slidebeam::detail::format_value(p.x()) + ", " + slidebeam::detail::format_value(p.y()) +
                                        ", " + slidebeam::detail::format_value(p.z()) + "]");
    return id;
  };
  return read_node_ref(r, key, NodeNaming{static_cast<int>(c.nodes.size()), c.start_node, c.end_node, at_point});
}

inline int dof_from_name(const std::string& field, const std::string& name) {
  static const std::vector<std::string> names = {"u1", "u2", "u3", "r1", "r2", "r3"};
  for (int d = 0; d < 6; ++d)
    if (name == names[static_cast<std::size_t>(d)]) return d;
  throw InputError(field, "unknown DOF '" + name + "'" + did_you_mean(name, names) + "; use u1, u2, u3, r1, r2, r3 (or fix = \"clamp\" / \"pin\")");
}

inline const toml::array* array_of_tables(const toml::table& root, const std::string& key) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) throw InputError(key, "must be an array of tables ([[" + key + "]])");
  return a;
}

/// One [mesh] table: appends its nodes (sharing coincident end nodes) and elements.
inline void read_mesh(const toml::table& t, const std::string& path, Frame3DCase& c, bool first) {
  std::string kind = "straight";
  if (const toml::node* k = t.get("kind")) {
    auto s = k->value_exact<std::string>();
    if (!s) throw InputError(path + ".kind", "must be \"straight\" or \"arc\", got " + TableReader::describe(*k));
    kind = *s;
  }
  if (kind != "straight" && kind != "arc")
    throw InputError(path + ".kind", "'" + kind + "' is not allowed" + did_you_mean(kind, {"straight", "arc"}) + "; choose one of straight, arc");
  const bool arc = kind == "arc";
  const TableReader m(t, path, arc ? std::vector<std::string>{"kind", "start", "center", "axis", "angle", "elements", "orientation"}
                                   : std::vector<std::string>{"kind", "start", "end", "elements", "orientation"});
  const int n = m.integer("elements");
  if (n < 1 || n > kMaxFrameElements)
    throw InputError(m.field("elements"), "must be in 1.." + std::to_string(kMaxFrameElements) + " (the frame limit), got " + std::to_string(n));
  const Eigen::Vector3d A = point3(m, "start");
  std::vector<Eigen::Vector3d> pts;
  if (arc) {
    // Nodes on the circle: start turned about `axis` through `center` by i/n of `angle`.
    const Eigen::Vector3d C = point3(m, "center"), ax = point3(m, "axis");
    const double deg = m.number("angle");
    require_finite(m.field("angle"), deg);
    if (!(ax.norm() > 0.0)) throw InputError(m.field("axis"), "must be a non-zero vector");
    const Eigen::Vector3d r = A - C, e = ax.normalized();
    if (!(r.norm() > 0.0)) throw InputError(m.field("center"), "must differ from start (the radius must be > 0)");
    if (std::abs(r.dot(e)) > 1e-9 * r.norm()) throw InputError(m.field("axis"), "must be normal to start - center (the arc's plane)");
    if (deg == 0.0 || std::abs(deg) > 360.0) throw InputError(m.field("angle"), "must be non-zero and within [-360, 360] degrees, got " + slidebeam::detail::format_value(deg));
    for (int i = 0; i <= n; ++i) pts.push_back(C + Eigen::AngleAxisd(deg * M_PI / 180.0 * i / n, e) * r);
  } else {
    const Eigen::Vector3d B = point3(m, "end");
    if (!((B - A).norm() > 0.0)) throw InputError(m.field("end"), "must differ from start (beam length must be > 0)");
    for (int i = 0; i <= n; ++i) pts.push_back(A + (B - A) * (static_cast<double>(i) / n));
  }
  const Eigen::Vector3d o = m.has("orientation") ? point3(m, "orientation") : Eigen::Vector3d(0, 0, 1);
  double len = 0.0;
  for (int i = 0; i < n; ++i) len += (pts[i + 1] - pts[i]).norm();
  std::vector<int> ids;
  for (int i = 0; i <= n; ++i) {
    int id = -1;
    if (i == 0 || i == n) id = node_at(c.nodes, pts[i], 1e-9 * len);  // joints share nodes
    if (id < 0) {
      c.nodes.push_back(pts[i]);
      id = static_cast<int>(c.nodes.size()) - 1;
    }
    ids.push_back(id);
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = pts[i + 1] - pts[i];
    if (d.norm() <= 1e-12 * len) throw InputError(m.field("elements"), "too many elements: an element has zero length");
    if (!(o.norm() > 0.0) || o.cross(d).norm() <= 1e-8 * o.norm() * d.norm())
      throw InputError(m.field("orientation"), "must be a non-zero vector not parallel to any element (element " + std::to_string(i) +
                                                   " of this mesh is along it); it sets the local y axis");
    c.elements.push_back({ids[i], ids[i + 1]});
    c.orientation.push_back(o);
  }
  if (first) c.start_node = ids.front();
  c.end_node = ids.back();
}

}  // namespace detail3d

/// Parses and validates a [frame3d] case (`root` holds the whole file).
inline Frame3DCase parse_frame3d_case(const toml::table& root) {
  Frame3DCase c;
  const TableReader top(root, "", {"title", "description", "frame3d", "material", "section", "mesh", "supports", "loads", "analysis", "output"});
  c.title = top.string("title", std::string());
  c.description = top.string("description", std::string());
  {
    const TableReader f(*top.subtable("frame3d", true), "frame3d", {"formulation"});
    f.choice("formulation", {"ul"}, std::string("ul"));
  }
  {
    const TableReader m(*top.subtable("material", true), "material", {"E", "G", "nu", "rho", "name"});
    c.section.E = m.number("E");
    require_positive("material.E", c.section.E);
    if (m.has("G") == m.has("nu")) throw InputError("material", "give exactly one of G (shear modulus) and nu (Poisson's ratio)");
    if (m.has("G")) {
      c.section.G = m.number("G");
    } else {
      const double nu = m.number("nu");
      if (!(nu > -1.0 && nu < 0.5)) throw InputError("material.nu", "must be in (-1, 0.5), got " + slidebeam::detail::format_value(nu));
      c.section.G = c.section.E / (2.0 * (1.0 + nu));
    }
    require_positive("material.G", c.section.G);
    c.section.rho = m.number("rho", 0.0);
    require_non_negative("material.rho", c.section.rho);
    const TableReader s(*top.subtable("section", true), "section", {"A", "Iy", "Iz", "J", "name"});
    c.section.A = s.number("A");
    c.section.Iy = s.number("Iy");
    c.section.Iz = s.number("Iz");
    c.section.J = s.number("J");
    for (const char* k : {"A", "Iy", "Iz", "J"}) require_positive(std::string("section.") + k, s.number(k));
  }
  {
    const toml::node* mn = root.get("mesh");
    if (!mn) throw InputError("mesh", "a [mesh] table (or [[mesh]] tables) is required");
    if (const toml::table* t = mn->as_table()) {
      detail3d::read_mesh(*t, "mesh", c, true);
    } else if (const toml::array* a = mn->as_array(); a && a->is_array_of_tables() && !a->empty()) {
      for (std::size_t i = 0; i < a->size(); ++i) detail3d::read_mesh(*a->get(i)->as_table(), "mesh[" + std::to_string(i) + "]", c, i == 0);
    } else {
      throw InputError("mesh", "must be a table [mesh] or tables [[mesh]], got " + TableReader::describe(*mn));
    }
  }
  if (const toml::array* sup = detail3d::array_of_tables(root, "supports")) {
    for (std::size_t i = 0; i < sup->size(); ++i) {
      const TableReader r(*sup->get(i)->as_table(), "supports[" + std::to_string(i) + "]", {"node", "fix"});
      Frame3DSupport s;
      s.node = detail3d::node_ref(r, "node", c);
      const toml::node* fix = r.node("fix");
      if (!fix) throw InputError(r.field("fix"), "is required: \"clamp\", \"pin\" or a list such as [\"u1\", \"u2\", \"u3\"]");
      if (auto name = fix->value_exact<std::string>()) {
        if (*name == "clamp") s.dofs = {0, 1, 2, 3, 4, 5};
        else if (*name == "pin") s.dofs = {0, 1, 2};
        else throw InputError(r.field("fix"), "unknown support '" + *name + "'" + did_you_mean(*name, {"clamp", "pin"}) + "; use \"clamp\", \"pin\" or a list of DOFs");
      } else if (const toml::array* fa = fix->as_array(); fa && !fa->empty()) {
        for (const auto& d : *fa) {
          auto dof = d.value_exact<std::string>();
          if (!dof) throw InputError(r.field("fix"), "entries must be DOF names u1, u2, u3, r1, r2, r3");
          s.dofs.push_back(detail3d::dof_from_name(r.field("fix"), *dof));
        }
      } else {
        throw InputError(r.field("fix"), "must be \"clamp\", \"pin\" or a non-empty list of DOF names, got " + TableReader::describe(*fix));
      }
      c.supports.push_back(s);
    }
  }
  if (c.supports.empty()) throw InputError("supports", "at least one [[supports]] entry is required (otherwise the frame is free to move as a rigid body)");
  if (const toml::array* loads = detail3d::array_of_tables(root, "loads")) {
    for (std::size_t i = 0; i < loads->size(); ++i) {
      const std::string path = "loads[" + std::to_string(i) + "]";
      const TableReader r(*loads->get(i)->as_table(), path, {"node", "force", "moment"});
      Frame3DLoad l;
      l.node = detail3d::node_ref(r, "node", c);
      if (!r.has("force") && !r.has("moment")) throw InputError(path, "a load needs force = [fx, fy, fz] and/or moment = [mx, my, mz]");
      if (r.has("force")) l.force = detail3d::point3(r, "force");
      if (r.has("moment")) l.moment = detail3d::point3(r, "moment");
      c.loads.push_back(l);
    }
  }
  {
    const TableReader a(*top.subtable("analysis", true), "analysis",
                        {"type", "increments", "load_factor", "newton", "energy_tolerance", "absolute_energy_tolerance",
                         "residual_tolerance", "max_iterations", "max_cutbacks", "energy_residual", "line_search"});
    a.choice("type", {"static"}, std::string("static"));  // dynamics of [frame3d] cases: not yet
    StaticSettings& s = c.analysis;
    s.increments = a.integer("increments", 10);
    if (s.increments > kMaxIncrements) throw InputError("analysis.increments", "must be <= 1e8, got " + std::to_string(s.increments));
    s.final_load_factor = a.number("load_factor", 1.0);
    s.newton.method = read_newton_method(a);
    s.newton.energy_tolerance = a.number("energy_tolerance", s.newton.energy_tolerance);
    s.newton.absolute_energy_tolerance = a.number("absolute_energy_tolerance", 0.0);
    s.newton.energy_residual = read_energy_residual(a);
    s.newton.line_search = read_line_search(a);
    require_non_negative("analysis.absolute_energy_tolerance", s.newton.absolute_energy_tolerance);
    s.newton.residual_tolerance = a.number("residual_tolerance", s.newton.residual_tolerance);
    s.newton.max_iterations = a.integer("max_iterations", s.newton.method == NewtonMethod::Full ? 30 : 1000);
    s.max_cutbacks = a.integer("max_cutbacks", StaticSettings{}.max_cutbacks);
    validate(s);
  }
  c.tip_node = c.end_node;
  if (const toml::table* ot = top.subtable("output", false)) {
    const TableReader o(*ot, "output", {"tip_node", "nodes", "shape", "forces"});
    if (o.has("shape") && o.boolean("shape", false))
      throw InputError(o.field("shape"), "is not available for 3D frames yet (planar frames and sliding beams only); list the nodes "
                                         "to record in output.nodes (columns n<i>_u1 .. n<i>_r3)");
    if (o.has("forces") && o.boolean("forces", false))
      throw InputError(o.field("forces"), "is not available for 3D frames yet (planar frames and sliding beams only)");
    if (o.has("tip_node")) c.tip_node = detail3d::node_ref(o, "tip_node", c);
    if (const toml::node* n = o.node("nodes")) {
      const toml::array* arr = n->as_array();
      if (!arr) throw InputError("output.nodes", "must be an array of node indices");
      for (const auto& e : *arr) {
        auto v = e.value_exact<int64_t>();
        if (!v || *v < 0 || *v >= static_cast<int64_t>(c.nodes.size()))
          throw InputError("output.nodes", "entries must be node indices 0.." + std::to_string(c.nodes.size() - 1));
        c.record_nodes.push_back(static_cast<int>(*v));
      }
    }
  }
  return c;
}

/// The 3D model a case describes.
inline Model3D build_model3d(const Frame3DCase& c) {
  Model3D m;
  for (const auto& x : c.nodes) m.add_node(x);
  for (std::size_t e = 0; e < c.elements.size(); ++e) m.add_beam(c.elements[e][0], c.elements[e][1], c.section, c.orientation[e]);
  for (const auto& s : c.supports)
    for (int d : s.dofs) m.fix(s.node, d);
  for (const auto& l : c.loads)
    for (int d = 0; d < 3; ++d) {
      if (l.force[d] != 0.0) m.add_load(l.node, d, l.force[d]);
      if (l.moment[d] != 0.0) m.add_load(l.node, 3 + d, l.moment[d]);
    }
  return m;
}

inline std::vector<std::string> frame3d_columns(const Frame3DCase& c) {
  static const char* dofs[] = {"u1", "u2", "u3", "r1", "r2", "r3"};
  std::vector<std::string> cols = {"load_factor"};
  for (const char* d : dofs) cols.push_back(std::string("tip_") + d);
  cols.push_back("iterations");
  for (int n : c.record_nodes)
    for (const char* d : dofs) cols.push_back("n" + std::to_string(n) + "_" + d);
  return cols;
}

/// Free DOFs of the case's model (also checks supports and connectivity).
inline int frame3d_free_dofs(const Frame3DCase& c) { return BeamSystem3D(build_model3d(c)).size(); }

/// Static load-control run; a row per converged state, handed to `on_row` at once.
inline Frame3DRunStatus run_frame3d_case(const Frame3DCase& c, ResultTable& table,
                                         const std::function<void(const std::vector<std::string>&)>& on_header,
                                         const std::function<void(const std::vector<double>&)>& on_row) {
  table.columns = frame3d_columns(c);
  if (on_header) on_header(table.columns);
  BeamSystem3D system(build_model3d(c));
  double load_norm = 0.0;  // scale of the residual guard (as frame cases: forces and moments together)
  for (const auto& l : c.loads) load_norm += l.force.squaredNorm() + l.moment.squaredNorm();
  load_norm = std::sqrt(load_norm);
  Eigen::VectorXd full;
  auto append_node = [&](std::vector<double>& row, int node) {
    for (int d = 0; d < 3; ++d) row.push_back(full[system.dofs().index(node, d)]);
    // Total rotation of the node's triad (on_step runs after commit_state, so it is current).
    const Eigen::AngleAxisd aa(system.orientation(node));
    const Eigen::Vector3d rv = aa.angle() * aa.axis();
    for (int d = 0; d < 3; ++d) row.push_back(rv[d]);
  };
  auto record = [&](const StaticStep& s) {
    full = system.expand(s.u);
    std::vector<double> row = {s.load_factor};
    append_node(row, c.tip_node);
    row.push_back(static_cast<double>(s.iterations));
    for (int n : c.record_nodes) append_node(row, n);
    table.add(row);
    if (on_row) on_row(row);
  };
  StaticSettings settings = c.analysis;
  settings.store_states = false;  // the rows are the record
  // The updated Lagrangian 3D beam is path-dependent (its rotation updates do not commute):
  // a line-search retry changes the sub-step path and the answer (bend45: 1e-3), so the
  // sub-steps stay those of plain Newton and cutbacks, unless line_search is asked for.
  settings.line_search_retry = false;
  const StaticResult r = solve_static(system, settings, record, [&](double l) { return std::abs(l) * load_norm; });
  return r.status();
}

}  // namespace slidebeam::io
