#pragma once
// A planar beam model as the user describes it: nodes, elements, supports and nodal
// loads. It holds data only; `BeamSystem` turns it into the residual-form system.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/elements/beam_section.hpp"
#include "slidebeam/elements/corotational_beam2d.hpp"

namespace slidebeam {

/// Local DOF names of a planar node.
enum Dof2D : int { U1 = 0, U2 = 1, THETA = 2 };

inline const char* dof2d_name(int d) {
  static const char* names[] = {"u1", "u2", "theta"};
  return (d >= 0 && d < 3) ? names[d] : "?";
}

/// Scale of a load as a function of time (or, in statics, of the load factor).
/// An empty function means "proportional": scale(t) = t.
using TimeFunction = std::function<double(double)>;

/// Beam formulations of the dissertation: consistent co-rotational (sections 2.1.2-2.1.3,
/// 2.2.2) or updated Lagrangian (sections 2.1.1, 2.2.1; Bathe & Bolourchi 1979).
enum class BeamFormulation { Corotational, UpdatedLagrangian };

struct BeamElementSpec {
  int node1 = 0, node2 = 0;
  BeamSection2D section{};
  StrainMeasure measure = StrainMeasure::GreenLagrange;
  BeamFormulation formulation = BeamFormulation::Corotational;
};

struct PointMassSpec {
  int node = 0;
  double mass = 0.0, rotary_inertia = 0.0;
};

struct TrussSpec {
  int node1 = 0, node2 = 0;
  double E = 0.0, A = 0.0, rho = 0.0;
  bool lumped_mass = false;
};

struct SpringSpec {
  int node = 0, dof = 0;
  double stiffness = 0.0, damping = 0.0;
};

struct NodalLoad {
  int node = 0;
  int dof = 0;          ///< U1, U2 (force) or THETA (moment)
  double value = 0.0;   ///< reference value, multiplied by scale(t)
  TimeFunction scale;   ///< empty: proportional to t (the load factor in statics)
};

class Model2D {
 public:
  int add_node(double x, double y) {
    require_finite("node.x", x);
    require_finite("node.y", y);
    nodes_.emplace_back(x, y);
    return static_cast<int>(nodes_.size()) - 1;
  }

  int add_beam(int node1, int node2, const BeamSection2D& section,
               StrainMeasure measure = StrainMeasure::GreenLagrange,
               BeamFormulation formulation = BeamFormulation::Corotational) {
    check_node("beam.node1", node1);
    check_node("beam.node2", node2);
    if (node1 == node2) throw InputError("beam", "an element needs two distinct nodes, got " + std::to_string(node1) + " twice");
    section.validate("section");
    if ((nodes_[node2] - nodes_[node1]).norm() == 0.0)
      throw InputError("beam", "nodes " + std::to_string(node1) + " and " + std::to_string(node2) +
                                   " coincide: element length must be > 0");
    beams_.push_back({node1, node2, section, measure, formulation});
    return static_cast<int>(beams_.size()) - 1;
  }

  /// A straight beam from A to B meshed with n equal elements; returns its node ids.
  std::vector<int> add_straight_beam(const Eigen::Vector2d& A, const Eigen::Vector2d& B, int elements,
                                     const BeamSection2D& section,
                                     StrainMeasure measure = StrainMeasure::GreenLagrange,
                                     BeamFormulation formulation = BeamFormulation::Corotational) {
    if (elements < 1) throw InputError("mesh.elements", "must be >= 1, got " + std::to_string(elements));
    if ((B - A).norm() == 0.0 || !(B - A).allFinite())
      throw InputError("mesh", "start and end must be distinct finite points (beam length must be > 0)");
    section.validate("section");
    std::vector<int> ids;
    ids.reserve(elements + 1);
    for (int i = 0; i <= elements; ++i) {
      const Eigen::Vector2d p = A + (B - A) * (static_cast<double>(i) / elements);
      ids.push_back(add_node(p.x(), p.y()));
    }
    for (int i = 0; i < elements; ++i) add_beam(ids[i], ids[i + 1], section, measure, formulation);
    return ids;
  }

  void fix(int node, int dof) {
    check_node("support.node", node);
    if (dof < 0 || dof > 2) throw InputError("support.dof", "must be u1, u2 or theta (0..2), got " + std::to_string(dof));
    supports_.push_back({node, dof});
  }
  void clamp(int node) {
    for (int d = 0; d < 3; ++d) fix(node, d);
  }

  void add_load(int node, int dof, double value, TimeFunction scale = {}) {
    check_node("load.node", node);
    if (dof < 0 || dof > 2) throw InputError("load.dof", "must be u1, u2 or theta (0..2), got " + std::to_string(dof));
    require_finite("load.value", value);
    loads_.push_back({node, dof, value, std::move(scale)});
  }

  /// A large-displacement truss bar between two nodes (translations only).
  int add_truss(int node1, int node2, double E, double A, double rho = 0.0, bool lumped_mass = false) {
    check_node("truss.node1", node1);
    check_node("truss.node2", node2);
    if (node1 == node2) throw InputError("truss", "a truss needs two distinct nodes, got " + std::to_string(node1) + " twice");
    require_positive("truss.E", E);
    require_positive("truss.A", A);
    require_non_negative("truss.rho", rho);
    if ((nodes_[node2] - nodes_[node1]).norm() == 0.0) throw InputError("truss", "the two nodes coincide: length must be > 0");
    trusses_.push_back({node1, node2, E, A, rho, lumped_mass});
    return static_cast<int>(trusses_.size()) - 1;
  }
  /// Rayleigh damping of the beams: C = alpha M + beta K (stiffness part on the local
  /// deformation rates, so rigid-body motion is undamped).
  void set_rayleigh_damping(double alpha, double beta) {
    require_non_negative("damping.alpha", alpha);
    require_non_negative("damping.beta", beta);
    rayleigh_alpha_ = alpha;
    rayleigh_beta_ = beta;
  }
  double rayleigh_alpha() const noexcept { return rayleigh_alpha_; }
  double rayleigh_beta() const noexcept { return rayleigh_beta_; }

  /// A point mass (and rotary inertia) at a node.
  void add_point_mass(int node, double mass, double rotary_inertia = 0.0) {
    check_node("point_mass.node", node);
    require_non_negative("point_mass.mass", mass);
    require_non_negative("point_mass.rotary_inertia", rotary_inertia);
    masses_.push_back({node, mass, rotary_inertia});
  }
  /// A linear spring (stiffness) and viscous damper (damping) from a DOF to ground.
  void add_spring(int node, int dof, double stiffness, double damping = 0.0) {
    check_node("spring.node", node);
    if (dof < 0 || dof > 2) throw InputError("spring.dof", "must be u1, u2 or theta (0..2), got " + std::to_string(dof));
    require_non_negative("spring.stiffness", stiffness);
    require_non_negative("spring.damping", damping);
    springs_.push_back({node, dof, stiffness, damping});
  }
  /// Beam inertia model (section 2.2.2): the exact co-rotational inertia with all dQ/dt
  /// terms (default), the conventional transformed consistent mass, or a lumped mass.
  void set_mass_model(BeamMassModel m, bool rotary_inertia = false) {
    mass_model_ = m;
    rotary_inertia_ = rotary_inertia;
  }
  BeamMassModel mass_model() const noexcept { return mass_model_; }
  bool rotary_inertia() const noexcept { return rotary_inertia_; }
  /// Uniform gravity (acceleration vector) acting on beam and point masses, applied as
  /// lumped nodal dead loads (rho A g l / 2 per element end), scaled like any load by
  /// `scale` (empty: constant 1).
  void set_gravity(const Eigen::Vector2d& g, TimeFunction scale = {}) {
    require_finite("gravity.x", g.x());
    require_finite("gravity.y", g.y());
    gravity_ = g;
    gravity_scale_ = std::move(scale);
  }
  const Eigen::Vector2d& gravity() const noexcept { return gravity_; }
  const TimeFunction& gravity_scale() const noexcept { return gravity_scale_; }

  int num_nodes() const noexcept { return static_cast<int>(nodes_.size()); }
  const std::vector<Eigen::Vector2d>& nodes() const noexcept { return nodes_; }
  const std::vector<BeamElementSpec>& beams() const noexcept { return beams_; }
  const std::vector<std::array<int, 2>>& supports() const noexcept { return supports_; }
  const std::vector<NodalLoad>& loads() const noexcept { return loads_; }
  const std::vector<PointMassSpec>& point_masses() const noexcept { return masses_; }
  const std::vector<SpringSpec>& springs() const noexcept { return springs_; }
  const std::vector<TrussSpec>& trusses() const noexcept { return trusses_; }

  /// Checks that the model can be analysed (elements exist, no free rigid-body mode left
  /// unsupported is the user's responsibility: a singular tangent is reported at run time).
  void validate() const {
    if (nodes_.empty()) throw InputError("nodes", "the model has no nodes");
    if (beams_.empty() && trusses_.empty() && masses_.empty() && springs_.empty())
      throw InputError("elements", "the model has no elements");
    if (supports_.empty() && springs_.empty())
      throw InputError("supports", "the model has no supports (rigid-body motion is free)");
  }

 private:
  void check_node(const char* field, int node) const {
    if (node < 0 || node >= num_nodes())
      throw InputError(field, "node " + std::to_string(node) + " does not exist (model has " +
                                  std::to_string(num_nodes()) + " nodes, 0.." + std::to_string(num_nodes() - 1) + ")");
  }

  std::vector<Eigen::Vector2d> nodes_;
  std::vector<BeamElementSpec> beams_;
  std::vector<std::array<int, 2>> supports_;
  std::vector<NodalLoad> loads_;
  std::vector<PointMassSpec> masses_;
  std::vector<SpringSpec> springs_;
  std::vector<TrussSpec> trusses_;
  double rayleigh_alpha_ = 0.0, rayleigh_beta_ = 0.0;
  BeamMassModel mass_model_ = BeamMassModel::Corotational;
  bool rotary_inertia_ = false;
  Eigen::Vector2d gravity_ = Eigen::Vector2d::Zero();
  TimeFunction gravity_scale_;
};

}  // namespace slidebeam
