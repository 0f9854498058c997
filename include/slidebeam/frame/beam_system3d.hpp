#pragma once
// BeamSystem3D: a Model3D compiled into the residual form (docs/architecture.md "Systems"), 6 DOFs per node
// [ux, uy, uz, rx, ry, rz], with updated Lagrangian 3D beams (ul_beam3d.hpp).
//
// State: u holds total displacements and, for rotations, the SUM of the converged
// increments' rotation vectors (global axes). Within an increment the rotational entries
// enter the elements only as r - r_t, the increment's rotation vector. The nodal
// orientations are tracked separately by the proper rotation update at every commit,
//   R_node <- exp([r - r_t]x) R_node   (Rodrigues),
// and are available from orientation(node). Nodal moments are dead moments about fixed
// global axes, conjugate to the increment's additive rotation vectors (the spatial spin at
// the start of each increment; docs/updated-lagrangian.md).
//
// The system is path dependent (it holds the committed UL reference configuration and
// stresses): use one system per analysis, or call reset() before re-running from u = 0.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "slidebeam/fem/dof_map.hpp"
#include "slidebeam/fem/element_group.hpp"
#include "slidebeam/frame/model3d.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/fem/sparse_assembler.hpp"
#include "slidebeam/elements/ul_beam3d.hpp"

namespace slidebeam {

class BeamSystem3D : public ResidualSystem {
 public:
  explicit BeamSystem3D(const Model3D& model) : model_(model) {
    model_.validate();
    dofs_ = DofMap(model_.num_nodes(), 6);
    for (const auto& s : model_.supports()) dofs_.fix(s[0], s[1]);
    if (dofs_.num_free() == 0) throw InputError("supports", "every DOF is fixed: nothing to solve");
    const auto& X = model_.nodes();
    for (const auto& b : model_.beams()) {
      std::array<int, 12> g{};
      for (int d = 0; d < 6; ++d) {
        g[d] = dofs_.index(b.node1, d);
        g[6 + d] = dofs_.index(b.node2, d);
      }
      beams_.add(UpdatedLagrangianBeam3D(X[b.node1], X[b.node2], b.section, b.orientation), g);
    }
    std::vector<std::vector<int>> eqs;
    beams_.set_first_index(0);
    beams_.append_equations(eqs, [&](int g) { return dofs_.equation(g); });
    assembler_ = SparseAssembler(dofs_.num_free(), eqs);
    const int nt = dofs_.num_total();
    full_u_ = Vector::Zero(nt);
    full_v_ = Vector::Zero(nt);
    full_a_ = Vector::Zero(nt);
    full_R_ = Vector::Zero(nt);
    full_F_ = Vector::Zero(nt);
    reset();
  }

  int size() const override { return dofs_.num_free(); }
  /// The UL tangent K_e + K_g is the exact (symmetric) derivative of the internal force;
  /// dead loads; the consistent mass is symmetric.
  bool symmetric() const override { return true; }
  Matrix make_jacobian() const override { return assembler_.make_matrix(); }

  const DofMap& dofs() const noexcept { return dofs_; }
  const Model3D& model() const noexcept { return model_; }
  const std::vector<UpdatedLagrangianBeam3D>& beams() const noexcept { return beams_.elements(); }

  /// Back to the initial configuration (stress free, identity orientations).
  void reset() {
    for (auto& e : beams_.elements()) e.reset();
    orientation_.assign(model_.num_nodes(), Eigen::Quaterniond::Identity());
    committed_u_ = Vector::Zero(dofs_.num_total());
  }

  Vector expand(const Vector& free) const { return dofs_.expand(free); }
  /// Current position of a node for the free-DOF state u.
  Eigen::Vector3d position(int node, const Vector& u) const {
    const Vector f = expand(u);
    return model_.nodes()[node] + f.segment<3>(dofs_.index(node, 0));
  }
  /// Displacement of a node for the free-DOF state u.
  Eigen::Vector3d displacement(int node, const Vector& u) const { return expand(u).segment<3>(dofs_.index(node, 0)); }
  /// Orientation of a node's triad (rotation from the initial configuration) at the last
  /// committed state.
  const Eigen::Quaterniond& orientation(int node) const { return orientation_.at(static_cast<std::size_t>(node)); }

  void external_load(double t, Vector& F) const {
    full_F_.setZero();
    add_external(t, full_F_);
    F.resize(size());
    for (int eq = 0; eq < size(); ++eq) F[eq] = full_F_[dofs_.global_of_equation(eq)];
  }

  /// Stress-based elastic energy of all elements at the free-DOF state u.
  double strain_energy(const Vector& u) {
    scatter_free(u, full_u_);
    double U = 0.0;
    for (std::size_t e = 0; e < beams_.size(); ++e) U += beams_.elements()[e].strain_energy(gather(e, full_u_));
    return U;
  }
  double kinetic_energy(const Vector& u, const Vector& v) {
    scatter_free(u, full_u_);
    scatter_free(v, full_v_);
    double T = 0.0;
    for (std::size_t e = 0; e < beams_.size(); ++e)
      T += beams_.elements()[e].kinetic_energy(gather(e, full_u_), gather(e, full_v_));
    return T;
  }

  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic, const JacobianCoefficients& coeffs,
                Vector* R, Matrix* J) override {
    scatter_free(u, full_u_);
    if (dynamic) {
      scatter_free(v, full_v_);
      scatter_free(a, full_a_);
    }
    if (J) SparseAssembler::set_zero(*J);
    Vector* fullR = nullptr;
    if (R) {
      full_R_.setZero();
      fullR = &full_R_;
    }
    beams_.assemble(t, full_u_, full_v_, full_a_, dynamic, coeffs, fullR, J, assembler_);
    if (R) {
      full_F_.setZero();
      add_external(t, full_F_);
      R->resize(size());
      for (int eq = 0; eq < size(); ++eq) {
        const int g = dofs_.global_of_equation(eq);
        (*R)[eq] = full_R_[g] - full_F_[g];
      }
    }
  }

  /// Converged state: every element takes it as its new reference (stresses, chord,
  /// section vectors) and the nodal orientations get the proper rotation update.
  void commit_state(double t, const Vector& u, const Vector& v, const Vector& a) override {
    (void)t;
    (void)v;
    (void)a;
    scatter_free(u, full_u_);
    for (std::size_t e = 0; e < beams_.size(); ++e) beams_.elements()[e].commit(gather(e, full_u_));
    for (int n = 0; n < model_.num_nodes(); ++n) {
      const int i = dofs_.index(n, 3);
      const Eigen::Vector3d w = full_u_.segment<3>(i) - committed_u_.segment<3>(i);
      orientation_[n] = (Eigen::Quaterniond(rotation_from_vector(w)) * orientation_[n]).normalized();
    }
    committed_u_ = full_u_;
  }

 private:
  void add_external(double t, Vector& full) const {
    for (const auto& l : model_.loads()) full[dofs_.index(l.node, l.dof)] += l.value * (l.scale ? l.scale(t) : t);
  }
  Eigen::Matrix<double, 12, 1> gather(std::size_t e, const Vector& full) const {
    Eigen::Matrix<double, 12, 1> x;
    const auto& g = beams_.dofs()[e];
    for (int i = 0; i < 12; ++i) x[i] = full[g[i]];
    return x;
  }
  void scatter_free(const Vector& free, Vector& full) const { dofs_.scatter_free(free, full); }

  Model3D model_;
  DofMap dofs_;
  ElementGroup<UpdatedLagrangianBeam3D> beams_;
  SparseAssembler assembler_;
  std::vector<Eigen::Quaterniond> orientation_;
  Vector committed_u_;
  Vector full_u_, full_v_, full_a_, full_R_;
  mutable Vector full_F_;
};

}  // namespace slidebeam
