#pragma once
// BeamSystem2D: a planar model compiled into the residual form (docs/architecture.md "Systems"). Owns the DOF
// map, one element group per kernel type (co-rotational beams, point masses, springs),
// the cached-pattern assembler shared by all groups, and the load vectors.
#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/fem/dof_map.hpp"
#include "slidebeam/fem/element_forces.hpp"
#include "slidebeam/fem/element_group.hpp"
#include "slidebeam/fem/nodal_shape.hpp"
#include "slidebeam/frame/model.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/fem/sparse_assembler.hpp"
#include "slidebeam/elements/corotational_beam2d.hpp"
#include "slidebeam/elements/discrete_gradient2d.hpp"
#include "slidebeam/elements/point_mass.hpp"
#include "slidebeam/elements/truss2d.hpp"
#include "slidebeam/elements/ul_beam2d.hpp"

namespace slidebeam {

class BeamSystem2D : public ResidualSystem, public DiscreteStepSystem {
 public:
  using Vector = ResidualSystem::Vector;
  using Matrix = ResidualSystem::Matrix;

  explicit BeamSystem2D(const Model2D& model) : model_(model) {
    model_.validate();
    dofs_ = DofMap(model_.num_nodes(), 3);
    for (const auto& s : model_.supports()) dofs_.fix(s[0], s[1]);
    // A node that no beam, rotary inertia or rotational spring touches has no rotational
    // stiffness or mass (truss joints, bare point masses): its rotation is eliminated.
    std::vector<bool> has_rotation(model_.num_nodes(), false);
    for (const auto& b : model_.beams()) has_rotation[b.node1] = has_rotation[b.node2] = true;
    for (const auto& m : model_.point_masses())
      if (m.rotary_inertia > 0.0) has_rotation[m.node] = true;
    for (const auto& s : model_.springs())
      if (s.dof == THETA) has_rotation[s.node] = true;
    for (int n = 0; n < model_.num_nodes(); ++n)
      if (!has_rotation[n] && !dofs_.is_fixed(dofs_.index(n, THETA))) dofs_.fix(n, THETA);
    if (dofs_.num_free() == 0) throw InputError("supports", "every DOF is fixed: nothing to solve");

    const auto& X = model_.nodes();
    std::size_t built = 0;
    for (const auto& b : model_.beams()) {
      if ((++built & 0xFFFF) == 0) throw_if_cancel_requested();  // a million beams take about a second
      std::array<int, 6> g{};
      for (int d = 0; d < 3; ++d) {
        g[d] = dofs_.index(b.node1, d);
        g[3 + d] = dofs_.index(b.node2, d);
      }
      if (b.formulation == BeamFormulation::UpdatedLagrangian) {
        // The UL beam has neither Rayleigh damping nor another mass model: refuse, not ignore.
        if (model_.rayleigh_alpha() > 0.0 || model_.rayleigh_beta() > 0.0)
          throw InputError("damping", "Rayleigh damping is not available for updated Lagrangian beams; use springs with damping");
        if (model_.rotary_inertia())
          throw InputError("mass.rotary_inertia", "rotary inertia is not available for updated Lagrangian beams");
        beam_slot_.push_back({true, group<UpdatedLagrangianBeam2D>().size()});
        group<UpdatedLagrangianBeam2D>().add(UpdatedLagrangianBeam2D(X[b.node1], X[b.node2], b.section), g);
        continue;
      }
      CorotationalBeam2D beam(X[b.node1], X[b.node2], b.section, b.measure, model_.mass_model(), model_.rotary_inertia());
      beam.set_rayleigh(model_.rayleigh_alpha(), model_.rayleigh_beta());
      beam_slot_.push_back({false, group<CorotationalBeam2D>().size()});
      group<CorotationalBeam2D>().add(beam, g);
    }
    for (const auto& t : model_.trusses())
      group<Truss2D>().add(Truss2D(X[t.node1], X[t.node2], t.E, t.A, t.rho, t.lumped_mass),
                   {dofs_.index(t.node1, 0), dofs_.index(t.node1, 1), dofs_.index(t.node2, 0), dofs_.index(t.node2, 1)});
    for (const auto& m : model_.point_masses())
      group<PointMass2D>().add(PointMass2D(m.mass, m.rotary_inertia), {dofs_.index(m.node, 0), dofs_.index(m.node, 1), dofs_.index(m.node, 2)});
    for (const auto& s : model_.springs()) group<GroundSpring>().add(GroundSpring(s.stiffness, s.damping), {dofs_.index(s.node, s.dof)});

    std::vector<std::vector<int>> eqs;
    auto eq = [&](int g) { return dofs_.equation(g); };
    for_each_group([&](auto& group) {
      group.set_first_index(static_cast<int>(eqs.size()));
      group.append_equations(eqs, eq);
    });
    assembler_ = SparseAssembler(dofs_.num_free(), eqs);

    // Gravity as lumped nodal dead loads: half of each element's weight at each end.
    gravity_nodal_ = Eigen::VectorXd::Zero(dofs_.num_total());
    const Eigen::Vector2d g = model_.gravity();
    for (const auto& b : model_.beams()) {
      const double w = 0.5 * b.section.rho * b.section.A * (X[b.node2] - X[b.node1]).norm();
      for (int n : {b.node1, b.node2})
        for (int d = 0; d < 2; ++d) gravity_nodal_[dofs_.index(n, d)] += w * g[d];
    }
    for (const auto& t : model_.trusses()) {
      const double w = 0.5 * t.rho * t.A * (X[t.node2] - X[t.node1]).norm();
      for (int n : {t.node1, t.node2})
        for (int d = 0; d < 2; ++d) gravity_nodal_[dofs_.index(n, d)] += w * g[d];
    }
    for (const auto& m : model_.point_masses())
      for (int d = 0; d < 2; ++d) gravity_nodal_[dofs_.index(m.node, d)] += m.mass * g[d];

    const int nt = dofs_.num_total();
    full_u_ = Vector::Zero(nt);
    full_v_ = Vector::Zero(nt);
    full_a_ = Vector::Zero(nt);
    full_R_ = Vector::Zero(nt);
    step_u0_ = Vector::Zero(nt);
    step_v0_ = Vector::Zero(nt);
  }

  int size() const override { return dofs_.num_free(); }
  bool symmetric() const override { return true; }  // conservative: dead loads, hyperelastic beams
  bool symmetric_dynamic() const override { return model_.mass_model() == BeamMassModel::Lumped || group<CorotationalBeam2D>().size() == 0; }
  Matrix make_jacobian() const override { return assembler_.make_matrix(); }

  const DofMap& dofs() const noexcept { return dofs_; }
  const Model2D& model() const noexcept { return model_; }
  const std::vector<CorotationalBeam2D>& beams() const noexcept { return group<CorotationalBeam2D>().elements(); }

  /// Full-length vector (all nodes x 3) from a free-DOF vector; prescribed DOFs are zero.
  Vector expand(const Vector& free) const { return dofs_.expand(free); }

  /// The shape at a state from its full-length displacement vector (expand): node k at
  /// X_k + (u1, u2) in global axes, rotated by theta (0 where the rotation is eliminated).
  void nodal_shape(double time, const Vector& full_u, NodalShape2D& shape) const {
    const auto& X = model_.nodes();
    shape.resize(model_.num_nodes(), false);
    shape.time = time;
    for (int k = 0; k < model_.num_nodes(); ++k) {
      shape.u1[k] = full_u[dofs_.index(k, 0)];
      shape.u2[k] = full_u[dofs_.index(k, 1)];
      shape.theta[k] = full_u[dofs_.index(k, 2)];
      shape.x[k] = X[k].x() + shape.u1[k];
      shape.y[k] = X[k].y() + shape.u2[k];
    }
  }

  /// The section forces at both ends of every element at a state from its full-length
  /// displacement vector (expand), in the convention of fem/element_forces.hpp. Elements are
  /// numbered as the model lists them: its beams, then its trusses. Each kernel's elastic
  /// internal force only (end_sections): inertia, damping and gravity (applied at the nodes)
  /// are not in them, so in dynamics they are the stiffness part of the section force.
  void element_forces(double time, const Vector& full_u, ElementForces2D& forces) const {
    const int nb = static_cast<int>(beam_slot_.size());
    forces.resize(nb + static_cast<int>(group<Truss2D>().size()));
    forces.time = time;
    for (int e = 0; e < nb; ++e) {
      const BeamSlot& b = beam_slot_[e];
      if (b.updated_lagrangian) {
        const auto& g = group<UpdatedLagrangianBeam2D>();
        forces.set(e, g.elements()[b.index].end_sections(g.gather(b.index, full_u)));
      } else {
        const auto& g = group<CorotationalBeam2D>();
        forces.set(e, g.elements()[b.index].end_sections(g.gather(b.index, full_u)));
      }
    }
    const auto& trusses = group<Truss2D>();
    for (std::size_t k = 0; k < trusses.size(); ++k)
      forces.set(nb + static_cast<int>(k), trusses.elements()[k].end_sections(trusses.gather(k, full_u)));
  }

  /// External load vector on the free equations at time / load factor t.
  void external_load(double t, Vector& F) const {
    full_F_.setZero(dofs_.num_total());
    add_external(t, full_F_);
    F.resize(size());
    for (int eq = 0; eq < size(); ++eq) F[eq] = full_F_[dofs_.global_of_equation(eq)];
  }

  /// The force each support exerts on the structure at the state (t, u, v, a), full length
  /// (node * 3 + dof; the moment in the third entry): at a prescribed DOF the equation the
  /// support closes, internal + inertia + damping forces minus the applied loads and gravity;
  /// zero at free DOFs. Reactions + loads + gravity = internal + inertia + damping, summed
  /// over the structure, is global equilibrium (tests/frame/support_reactions.test.cpp).
  Vector support_reactions(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic) {
    Vector R;
    evaluate_into(t, u, v, a, dynamic, JacobianCoefficients{}, &R, nullptr, nullptr);
    Vector reactions = full_R_ - full_F_;
    for (int eq = 0; eq < size(); ++eq) reactions[dofs_.global_of_equation(eq)] = 0.0;
    return reactions;
  }

  /// Total strain energy at the free-DOF state u (updated Lagrangian beams: the energy
  /// stored in the current stresses, path dependent).
  double strain_energy(const Vector& u) {
    scatter_free(u, full_u_);
    double U = 0.0;
    for_each_group([&](const auto& group) { group.add_strain_energy(full_u_, U); });
    return U;
  }

  /// Total kinetic energy at the free-DOF state (u, v).
  double kinetic_energy(const Vector& u, const Vector& v) {
    scatter_free(u, full_u_);
    scatter_free(v, full_v_);
    double T = 0.0;
    for_each_group([&](const auto& group) { group.add_kinetic_energy(full_u_, full_v_, T); });
    return T;
  }

  /// Power dissipated by the viscous dampers and Rayleigh damping at (u, v).
  double damping_power(const Vector& u, const Vector& v) {
    scatter_free(u, full_u_);
    scatter_free(v, full_v_);
    double P = 0.0;
    for_each_group([&](const auto& group) { group.add_damping_power(full_u_, full_v_, P); });
    return P;
  }

  // ---- the discrete-step seam (fem/discrete_step.hpp): the energy-conserving integrator ----
  int step_size() const override { return size(); }
  Matrix make_step_jacobian() const override { return assembler_.make_matrix(); }
  std::string discrete_step_unsupported() const override {
    if (group<UpdatedLagrangianBeam2D>().size() > 0)
      return "updated Lagrangian beams are path dependent and store no energy function; use the co-rotational formulation";
    for (const auto& b : group<CorotationalBeam2D>().elements())
      if (b.section().rho > 0.0 && b.mass_model() != BeamMassModel::Lumped)
        return "it needs mass.model = \"lumped\" for beams (the configuration-dependent co-rotational and conventional masses are "
               "not yet integrated; docs/derivations/energy-conserving.md section 3)";
    return {};
  }
  void evaluate_step(const DiscreteStep& st, const Vector& u1, const JacobianCoefficients& c, Vector* R, Matrix* J) override {
    step_pass(st, u1, c, R, J, nullptr);
  }
  StepBalance step_balance(const DiscreteStep& st, const Vector& u1) override {
    StepBalance b;
    step_pass(st, u1, st.coefficients(), nullptr, nullptr, &b);
    return b;
  }

  /// Updated Lagrangian elements take the converged state as their new reference
  /// configuration (with its stresses), section 2.1.1; co-rotational elements keep none.
  void commit_state(double, const Vector& u, const Vector&, const Vector&) override {
    if (group<UpdatedLagrangianBeam2D>().size() == 0) return;
    scatter_free(u, full_u_);
    auto& ul = group<UpdatedLagrangianBeam2D>();
    for (std::size_t e = 0; e < ul.size(); ++e) ul.elements()[e].commit(ul.gather(e, full_u_));
  }
  /// The Jacobian is a function of u alone unless an element has a state-dependent mass
  /// (co-rotational conventional/consistent masses: M(u) and gyroscopic C(u, v)), stiffness
  /// damping (beta K(u) v) or a committed reference (updated Lagrangian); trusses, lumped
  /// masses, point masses and springs have constant M and C.
  bool jacobian_depends_on_u_only() const override {
    if (group<UpdatedLagrangianBeam2D>().size() > 0) return false;
    for (const auto& b : group<CorotationalBeam2D>().elements())
      if (b.rayleigh_beta() > 0.0 || (b.section().rho > 0.0 && b.mass_model() != BeamMassModel::Lumped)) return false;
    return true;
  }
  /// True when the system carries path state (updated Lagrangian elements): use a new
  /// system (or reset()) for a new analysis.
  bool path_dependent() const noexcept { return group<UpdatedLagrangianBeam2D>().size() > 0; }
  void reset() {
    for (auto& e : group<UpdatedLagrangianBeam2D>().elements()) e.reset();
  }

  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic, const JacobianCoefficients& coeffs,
                Vector* R, Matrix* J) override {
    evaluate_into(t, u, v, a, dynamic, coeffs, R, J, nullptr);
  }
  bool prepare_band_assembly(int half_bandwidth) override { return assembler_.build_band(half_bandwidth); }
  void evaluate_band(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic,
                     const JacobianCoefficients& coeffs, Vector* R, double* band) override {
    if (assembler_.band_width() < 0) throw std::logic_error("evaluate_band before prepare_band_assembly");
    evaluate_into(t, u, v, a, dynamic, coeffs, R, nullptr, band);
  }

 private:
  /// evaluate with the Jacobian into J or (band != nullptr) into a lower band storage.
  void evaluate_into(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic,
                     const JacobianCoefficients& coeffs, Vector* R, Matrix* J, double* band) {
    scatter_free(u, full_u_);
    if (dynamic) {
      scatter_free(v, full_v_);
      scatter_free(a, full_a_);
    }
    // J is not zeroed: all groups are assembled below in the assembler's element order
    // (first indices 0, then increasing), so the first contribution to each entry assigns.
    // The groups take J non-null as "form the Jacobian"; with band they write only there.
    Matrix* Jp = band ? &band_dummy_ : J;
    Vector* fullR = nullptr;
    if (R) {
      full_R_.setZero();
      fullR = &full_R_;
    }
    for_each_group([&](const auto& group) { group.assemble(t, full_u_, full_v_, full_a_, dynamic, coeffs, fullR, Jp, assembler_, true, band); });
    if (R) {
      full_F_.setZero(dofs_.num_total());
      add_external(t, full_F_);
      R->resize(size());
      dofs_.gather_free_difference(full_R_, full_F_, *R);
    }
  }

 private:
  /// One pass over every group for the step residual and Jacobian (R, J) or the audit (D2), (D3).
  void step_pass(const DiscreteStep& st, const Vector& u1, const JacobianCoefficients& c, Vector* R, Matrix* J, StepBalance* audit) {
    const double h = st.h;
    scatter_free(*st.u0, step_u0_);
    scatter_free(u1, full_u_);
    scatter_free(*st.v0, step_v0_);
    step_v1_ = ((full_u_ - step_u0_) / h - (0.5 - st.xi) * step_v0_) / st.a();  // (D1); prescribed DOFs stay 0
    if (R) full_R_.setZero();
    if (J) SparseAssembler::set_zero(*J);
    for_each_group([&](const auto& group) {
      using E = typename std::decay_t<decltype(group)>::element_type;
      if constexpr (has_discrete_step<E>::value)
        group.assemble_step(step_u0_, full_u_, step_v0_, step_v1_, h, st.xi, c, R ? &full_R_ : nullptr, J, assembler_, audit);
      else if (group.size() > 0)
        throw std::logic_error("BeamSystem2D::evaluate_step: an element kind without a discrete step (see discrete_step_unsupported)");
    });
    if (R || audit) {
      external_load(st.t0, F0_);  // dead loads: the step average (D2)
      external_load(st.t0 + h, F1_);
      if (R) {
        R->resize(size());
        for (int eq = 0; eq < size(); ++eq) (*R)[eq] = full_R_[dofs_.global_of_equation(eq)] - 0.5 * (F0_[eq] + F1_[eq]);
      }
      if (audit) audit->load_work = 0.5 * (F0_ + F1_).dot(u1 - *st.u0);
    }
  }

  void add_external(double t, Vector& full) const {
    for (const auto& l : model_.loads()) full[dofs_.index(l.node, l.dof)] += l.value * (l.scale ? l.scale(t) : t);
    if (model_.gravity().squaredNorm() > 0.0) {
      const double s = model_.gravity_scale() ? model_.gravity_scale()(t) : 1.0;
      full.noalias() += s * gravity_nodal_;
    }
  }
  void scatter_free(const Vector& free, Vector& full) const { dofs_.scatter_free(free, full); }

  /// Every group, in assembly order (the element numbering of the assembler).
  template <class F>
  void for_each_group(F&& f) {
    std::apply([&](auto&... group) { (f(group), ...); }, groups_);
  }
  template <class E>
  ElementGroup<E>& group() noexcept {
    return std::get<ElementGroup<E>>(groups_);
  }
  template <class E>
  const ElementGroup<E>& group() const noexcept {
    return std::get<ElementGroup<E>>(groups_);
  }

  Model2D model_;
  DofMap dofs_;
  /// Where the model's beam k lives: its group (UL or co-rotational) and index there.
  struct BeamSlot {
    bool updated_lagrangian = false;
    std::size_t index = 0;
  };
  std::vector<BeamSlot> beam_slot_;
  // The registration point of the planar element kinds: one group per kernel type
  // (docs/architecture.md "Adding an element kind").
  std::tuple<ElementGroup<CorotationalBeam2D>, ElementGroup<UpdatedLagrangianBeam2D>, ElementGroup<Truss2D>, ElementGroup<PointMass2D>,
             ElementGroup<GroundSpring>>
      groups_;

  SparseAssembler assembler_;
  Vector gravity_nodal_;
  Vector full_u_, full_v_, full_a_, full_R_;
  Vector step_u0_, step_v0_, step_v1_, F0_, F1_;  ///< scratch of the discrete step
  mutable Vector full_F_;
  Matrix band_dummy_;  ///< stands for "Jacobian requested" in band assembly (never written)
};

}  // namespace slidebeam
