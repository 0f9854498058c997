#pragma once
// A homogeneous group of elements of one kernel type E (E::num_dofs DOFs each) with
// their global DOF indices: gathers the element slices of t, u, v, a, calls the templated
// kernel with fixed-size types, and scatters the residual and the combined Jacobian
// cK K + cC C + cM M through the cached assembler positions (sparse, or the band storage
// of the band LDL^T). One group per element type keeps the hot loop free of virtual calls
// and allocation.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/fem/element_contract.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/fem/sparse_assembler.hpp"

namespace slidebeam {

template <class E>
class ElementGroup {
  static_assert(is_fixed_length_element_v<E>,
                "E breaks the fixed-length element contract (fem/element_contract.hpp): num_dofs and evaluate(ElementInput, ElementOutput)");

 public:
  static constexpr int N = E::num_dofs;
  using element_type = E;
  using Dofs = std::array<int, N>;

  void add(const E& element, const Dofs& dofs) {
    elements_.push_back(element);
    dofs_.push_back(dofs);
  }
  std::size_t size() const noexcept { return elements_.size(); }
  const std::vector<E>& elements() const noexcept { return elements_; }
  std::vector<E>& elements() noexcept { return elements_; }
  const std::vector<Dofs>& dofs() const noexcept { return dofs_; }

  /// Equation numbers of each element (for the assembler), via `equation(global)`.
  template <class EquationOf>
  void append_equations(std::vector<std::vector<int>>& out, EquationOf&& equation) const {
    for (const auto& g : dofs_) {
      std::vector<int> eq(N);
      for (int i = 0; i < N; ++i) eq[i] = equation(g[i]);
      out.push_back(eq);
    }
  }
  void set_first_index(int first) noexcept { first_ = first; }

  /// Add the optional energy hooks of every element to the running sums (nothing where the
  /// kernel has none), from full-length state vectors.
  void add_strain_energy(const Eigen::VectorXd& full_u, double& U) const {
    if constexpr (detail::has_strain_energy<E>::value)
      for (std::size_t e = 0; e < elements_.size(); ++e) U += elements_[e].strain_energy(gather(e, full_u));
  }
  void add_kinetic_energy(const Eigen::VectorXd& full_u, const Eigen::VectorXd& full_v, double& T) const {
    if constexpr (detail::has_kinetic_energy<E>::value)
      for (std::size_t e = 0; e < elements_.size(); ++e) T += elements_[e].kinetic_energy(gather(e, full_u), gather(e, full_v));
  }
  void add_damping_power(const Eigen::VectorXd& full_u, const Eigen::VectorXd& full_v, double& P) const {
    if constexpr (detail::has_damping_power<E>::value)
      for (std::size_t e = 0; e < elements_.size(); ++e) P += elements_[e].damping_power(gather(e, full_u), gather(e, full_v));
  }
  /// Adds the group's part of a discrete step (fem/discrete_step.hpp) t0 -> t0 + h from the
  /// full-length end states: residual into full_R, dR/du1 into J (added: J zeroed by the
  /// caller), the energy audit into `audit`. The element hook `evaluate_step(element, in,
  /// out)` is found by argument-dependent lookup (elements/discrete_gradient2d.hpp).
  void assemble_step(const Eigen::VectorXd& fu0, const Eigen::VectorXd& fu1, const Eigen::VectorXd& fv0, const Eigen::VectorXd& fv1,
                     double h, double xi, const JacobianCoefficients& c, Eigen::VectorXd* full_R, ResidualSystem::Matrix* J,
                     const SparseAssembler& assembler, StepBalance* audit) const {
    ElementStepInput<N> in;
    in.h = h;
    in.xi = xi;
    in.c = c;
    in.jacobian = J != nullptr;
    in.balance = audit != nullptr;
    ElementStepOutput<N> out;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      in.q0 = gather(e, fu0);
      in.q1 = gather(e, fu1);
      in.v0 = gather(e, fv0);
      in.v1 = gather(e, fv1);
      out.reset();
      evaluate_step(elements_[e], in, out);
      if (full_R)
        for (int i = 0; i < N; ++i) (*full_R)[dofs_[e][i]] += out.residual[i];
      if (J) assembler.scatter(first_ + static_cast<int>(e), out.J, *J);
      if (audit) {
        audit->E0 += out.T0 + out.U0;
        audit->E1 += out.T1 + out.U1;
        audit->damping_work += out.damping_work;
        audit->numerical_dissipation += out.numerical_dissipation;
      }
    }
  }

  /// The element's slice of a full-length vector.
  Eigen::Matrix<double, N, 1> gather(std::size_t e, const Eigen::VectorXd& full) const {
    Eigen::Matrix<double, N, 1> x;
    for (int i = 0; i < N; ++i) x[i] = full[dofs_[e][i]];
    return x;
  }

  /// Adds the group's residual into `full_R` (full-length) and its Jacobian into `J`.
  /// `ordered`: J was not zeroed and every group of the assembler is assembled, in element
  /// index order (SparseAssembler::scatter_ordered: first contributions assign).
  /// `band` (with `ordered`, J non-null but left untouched): the Jacobian goes into this
  /// lower band storage instead (SparseAssembler::scatter_band_ordered).
  void assemble(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v, const Eigen::VectorXd& a, bool dynamic,
                const JacobianCoefficients& c, Eigen::VectorXd* full_R, ResidualSystem::Matrix* J,
                const SparseAssembler& assembler, bool ordered = false, double* band = nullptr) const {
    auto scatter = [&](int e, const Eigen::Matrix<double, N, N>& Ke) {
      if (band)
        assembler.scatter_band_ordered(e, Ke, band);
      else if (ordered)
        assembler.scatter_ordered(e, Ke, *J);
      else
        assembler.scatter(e, Ke, *J);
    };
    ElementInput<double, N> in;
    in.t = t;
    in.request.K = J && c.K != 0.0;
    in.request.C = J && dynamic && c.C != 0.0;
    in.request.M = J && dynamic && c.M != 0.0;
    in.request.inertia = dynamic;
    ElementOutput<double, N> out;
    out.set_zero();  // once per call: elements fill only what is requested (silences -Wmaybe-uninitialized)
    Eigen::Matrix<double, N, N> Je;
    if constexpr (detail::has_local_state_pass<E>::value) {
      states_.resize(elements_.size());  // allocates on the first call only
      Eigen::Matrix<double, N, 1> q;
      for (std::size_t e = 0; e < elements_.size(); ++e) {
        const Dofs& g = dofs_[e];
        for (int i = 0; i < N; ++i) q[i] = u[g[i]];
        states_[e] = elements_[e].local_state(q);
      }
    }
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const Dofs& g = dofs_[e];
      if constexpr (detail::has_local_state_pass<E>::value) {
        if (elements_[e].combined_applies(in)) {
          for (int i = 0; i < N; ++i) {
            in.v[i] = v[g[i]];
            in.a[i] = a[g[i]];
          }
          elements_[e].evaluate_combined(in, states_[e], c.K, c.C, c.M, out.residual, J ? &Je : nullptr);
          if (full_R)
            for (int i = 0; i < N; ++i) (*full_R)[g[i]] += out.residual[i];
          if (J) scatter(first_ + static_cast<int>(e), Je);
          continue;
        }
      }
      for (int i = 0; i < N; ++i) {
        in.u[i] = u[g[i]];
        in.v[i] = v[g[i]];
        in.a[i] = a[g[i]];
      }
      if constexpr (detail::has_evaluate_combined<E>::value) {
        if (elements_[e].evaluate_combined(in, c.K, c.C, c.M, out.residual, J ? &Je : nullptr)) {
          if (full_R)
            for (int i = 0; i < N; ++i) (*full_R)[g[i]] += out.residual[i];
          if (J) scatter(first_ + static_cast<int>(e), Je);
          continue;
        }
      }
      elements_[e].evaluate(in, out);
      if (full_R)
        for (int i = 0; i < N; ++i) (*full_R)[g[i]] += out.residual[i];
      if (J) {
        if (in.request.K)
          Je.noalias() = c.K * out.K;
        else
          Je.setZero();
        if (in.request.C) Je.noalias() += c.C * out.C;
        if (in.request.M) Je.noalias() += c.M * out.M;
        scatter(first_ + static_cast<int>(e), Je);
      }
    }
  }

 private:
  std::vector<E> elements_;
  std::vector<Dofs> dofs_;
  int first_ = 0;
  /// Scratch of the local-state pass (sized on the first assembly, reused after).
  mutable std::vector<typename detail::local_state_of<E, detail::has_local_state_pass<E>::value>::type> states_;

};

}  // namespace slidebeam
