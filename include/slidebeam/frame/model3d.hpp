#pragma once
// A 3D beam model as the user describes it: nodes, updated Lagrangian beams (section E, G,
// A, Iy, Iz, J, rho and an orientation vector for the local y axis), supports and nodal
// loads/moments (global axes). Data only; BeamSystem3D compiles it into the residual form.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/frame/model.hpp"  // TimeFunction
#include "slidebeam/elements/ul_beam3d.hpp"

namespace slidebeam {

/// Local DOF names of a 3D node: displacements and (incremental-rotation) moments about
/// the global axes.
enum Dof3D : int { UX = 0, UY = 1, UZ = 2, RX = 3, RY = 4, RZ = 5 };

struct Beam3DSpec {
  int node1 = 0, node2 = 0;
  BeamSection3D section{};
  Eigen::Vector3d orientation = Eigen::Vector3d::UnitZ();  ///< its part normal to the axis is local y
};

class Model3D {
 public:
  int add_node(double x, double y, double z) {
    require_finite("node.x", x);
    require_finite("node.y", y);
    require_finite("node.z", z);
    nodes_.emplace_back(x, y, z);
    return static_cast<int>(nodes_.size()) - 1;
  }
  int add_node(const Eigen::Vector3d& p) { return add_node(p.x(), p.y(), p.z()); }

  int add_beam(int node1, int node2, const BeamSection3D& section, const Eigen::Vector3d& orientation) {
    check_node("beam.node1", node1);
    check_node("beam.node2", node2);
    if (node1 == node2) throw InputError("beam", "an element needs two distinct nodes, got " + std::to_string(node1) + " twice");
    section.validate("section");
    const Eigen::Vector3d d = nodes_[node2] - nodes_[node1];
    if (d.norm() == 0.0)
      throw InputError("beam", "nodes " + std::to_string(node1) + " and " + std::to_string(node2) +
                                   " coincide: element length must be > 0");
    if (!orientation.allFinite() || orientation.norm() == 0.0 || orientation.cross(d).norm() <= 1e-8 * orientation.norm() * d.norm())
      throw InputError("beam.orientation", "must be a finite vector not parallel to the element axis (element " +
                                               std::to_string(beams_.size()) + ")");
    beams_.push_back({node1, node2, section, orientation});
    return static_cast<int>(beams_.size()) - 1;
  }

  /// A straight beam A -> B meshed with n equal elements; returns its node ids.
  std::vector<int> add_straight_beam(const Eigen::Vector3d& A, const Eigen::Vector3d& B, int elements,
                                     const BeamSection3D& section, const Eigen::Vector3d& orientation) {
    if (elements < 1) throw InputError("mesh.elements", "must be >= 1, got " + std::to_string(elements));
    if (!(B - A).allFinite() || (B - A).norm() == 0.0)
      throw InputError("mesh", "start and end must be distinct finite points (beam length must be > 0)");
    std::vector<int> ids;
    for (int i = 0; i <= elements; ++i) ids.push_back(add_node(A + (B - A) * (static_cast<double>(i) / elements)));
    for (int i = 0; i < elements; ++i) add_beam(ids[i], ids[i + 1], section, orientation);
    return ids;
  }

  void fix(int node, int dof) {
    check_node("support.node", node);
    check_dof("support.dof", dof);
    supports_.push_back({node, dof});
  }
  void clamp(int node) {
    for (int d = 0; d < 6; ++d) fix(node, d);
  }
  void pin(int node) {
    for (int d = 0; d < 3; ++d) fix(node, d);
  }

  /// Dead nodal force (UX..UZ) or moment (RX..RZ) in global axes, value x scale(t).
  void add_load(int node, int dof, double value, TimeFunction scale = {}) {
    check_node("load.node", node);
    check_dof("load.dof", dof);
    require_finite("load.value", value);
    loads_.push_back({node, dof, value, std::move(scale)});
  }

  int num_nodes() const noexcept { return static_cast<int>(nodes_.size()); }
  const std::vector<Eigen::Vector3d>& nodes() const noexcept { return nodes_; }
  const std::vector<Beam3DSpec>& beams() const noexcept { return beams_; }
  const std::vector<std::array<int, 2>>& supports() const noexcept { return supports_; }
  const std::vector<NodalLoad>& loads() const noexcept { return loads_; }

  void validate() const {
    if (nodes_.empty()) throw InputError("nodes", "the model has no nodes");
    if (beams_.empty()) throw InputError("beams", "the model has no elements");
    if (supports_.empty()) throw InputError("supports", "the model has no supports (rigid-body motion is free)");
  }

 private:
  void check_node(const char* field, int node) const {
    if (node < 0 || node >= num_nodes())
      throw InputError(field, "node " + std::to_string(node) + " does not exist (model has " + std::to_string(num_nodes()) +
                                  " nodes)");
  }
  static void check_dof(const char* field, int dof) {
    if (dof < 0 || dof > 5)
      throw InputError(field, "must be ux, uy, uz, rx, ry or rz (0..5), got " + std::to_string(dof));
  }

  std::vector<Eigen::Vector3d> nodes_;
  std::vector<Beam3DSpec> beams_;
  std::vector<std::array<int, 2>> supports_;
  std::vector<NodalLoad> loads_;
};

}  // namespace slidebeam
