#pragma once
// A homogeneous group of elements of one kernel type E (E::num_dofs DOFs each) with
// their global DOF indices: gathers the element slices of t, u, v, a, calls the templated
// kernel with fixed-size types, and scatters the residual and the combined Jacobian
// cK K + cC C + cM M through the cached assembler positions (sparse, or the band storage
// of the band LDL^T). One group per element type keeps the hot loop free of virtual calls
// and allocation.
#include <Eigen/Core>
#include <array>
#include <type_traits>
#include <utility>
#include <vector>

#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/fem/sparse_assembler.hpp"
#include "slidebeam/fem/element_contract.hpp"

namespace slidebeam {

namespace detail {
/// Elements may offer `bool evaluate_combined(in, cK, cC, cM, R, Je*)`: the residual and
/// cK K + cC C + cM M in one call (returns false when it cannot: then evaluate is used).
template <class E, class = void>
struct has_evaluate_combined : std::false_type {};
template <class E>
struct has_evaluate_combined<
    E, std::void_t<decltype(std::declval<const E&>().evaluate_combined(
           std::declval<const ElementInput<double, E::num_dofs>&>(), 0.0, 0.0, 0.0,
           std::declval<Eigen::Matrix<double, E::num_dofs, 1>&>(),
           static_cast<Eigen::Matrix<double, E::num_dofs, E::num_dofs>*>(nullptr)))>> : std::true_type {};

/// Elements may split evaluate_combined in two: `LocalState local_state(q)` and
/// `evaluate_combined(in, state, cK, cC, cM, R, Je*)` when `combined_applies(in)`. The group
/// then computes every element's local state in a first pass (independent iterations the
/// processor overlaps: the co-rotational chord length and angle are a long chain of sqrt,
/// divisions and atan2 that one element at a time leaves waiting) and the rest in a second.
template <class E, class = void>
struct has_local_state_pass : std::false_type {};
template <class E>
struct has_local_state_pass<
    E, std::void_t<typename E::LocalState,
                   decltype(std::declval<const E&>().combined_applies(std::declval<const ElementInput<double, E::num_dofs>&>())),
                   decltype(std::declval<const E&>().evaluate_combined(
                       std::declval<const ElementInput<double, E::num_dofs>&>(), std::declval<const typename E::LocalState&>(),
                       0.0, 0.0, 0.0, std::declval<Eigen::Matrix<double, E::num_dofs, 1>&>(),
                       static_cast<Eigen::Matrix<double, E::num_dofs, E::num_dofs>*>(nullptr)))>> : std::true_type {};
template <class E, bool has_pass>
struct local_state_of {
  struct type {};
};
template <class E>
struct local_state_of<E, true> {
  using type = typename E::LocalState;
};
}  // namespace detail

template <class E>
class ElementGroup {
 public:
  static constexpr int N = E::num_dofs;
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
