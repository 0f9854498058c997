#pragma once
// BeamSystem2D: a planar model compiled into the residual form. Owns the DOF map, the
// element kernels, the cached-pattern assembler and the reference load vector.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "slidebeam/core/dof_map.hpp"
#include "slidebeam/core/model.hpp"
#include "slidebeam/core/residual_system.hpp"
#include "slidebeam/core/sparse_assembler.hpp"
#include "slidebeam/elements/corotational_beam2d.hpp"

namespace slidebeam {

class BeamSystem2D : public ResidualSystem {
 public:
  explicit BeamSystem2D(const Model2D& model) : model_(model) {
    model_.validate();
    dofs_ = DofMap(model_.num_nodes(), 3);
    for (const auto& s : model_.supports()) dofs_.fix(s[0], s[1]);
    if (dofs_.num_free() == 0) throw InputError("supports", "every DOF is fixed: nothing to solve");

    std::vector<std::vector<int>> element_equations;
    const auto& X = model_.nodes();
    for (const auto& b : model_.beams()) {
      beams_.emplace_back(X[b.node1], X[b.node2], b.section, b.measure);
      std::array<int, 6> g{};
      for (int d = 0; d < 3; ++d) {
        g[d] = dofs_.index(b.node1, d);
        g[3 + d] = dofs_.index(b.node2, d);
      }
      beam_dofs_.push_back(g);
      std::vector<int> eq(6);
      for (int i = 0; i < 6; ++i) eq[i] = dofs_.equation(g[i]);
      element_equations.push_back(eq);
    }
    assembler_ = SparseAssembler(dofs_.num_free(), element_equations);
    full_u_ = Vector::Zero(dofs_.num_total());
    full_v_ = Vector::Zero(dofs_.num_total());
    full_a_ = Vector::Zero(dofs_.num_total());
    full_R_ = Vector::Zero(dofs_.num_total());
  }

  int size() const override { return dofs_.num_free(); }
  bool symmetric() const override { return true; }  // conservative statics: dead loads
  Matrix make_jacobian() const override { return assembler_.make_matrix(); }

  const DofMap& dofs() const noexcept { return dofs_; }
  const Model2D& model() const noexcept { return model_; }
  const std::vector<CorotationalBeam2D>& beams() const noexcept { return beams_; }

  /// Full-length vector (all nodes x 3) from a free-DOF vector; prescribed DOFs are zero.
  Vector expand(const Vector& free) const {
    Vector full = Vector::Zero(dofs_.num_total());
    scatter_free(free, full);
    return full;
  }

  /// External load vector on the free equations at time / load factor t.
  void external_load(double t, Vector& F) const {
    F.setZero(size());
    for (const auto& l : model_.loads()) {
      const int eq = dofs_.equation(dofs_.index(l.node, l.dof));
      if (eq < 0) continue;  // a load on a support is taken by the reaction
      F[eq] += l.value * (l.scale ? l.scale(t) : t);
    }
  }

  /// Total strain energy at the free-DOF state u.
  double strain_energy(const Vector& u) {
    scatter_free(u, full_u_);
    double U = 0.0;
    for (std::size_t e = 0; e < beams_.size(); ++e) U += beams_[e].strain_energy(gather(beam_dofs_[e], full_u_));
    return U;
  }

  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic,
                const JacobianCoefficients& coeffs, Vector* R, Matrix* J) override {
    (void)v;
    (void)a;
    (void)dynamic;
    scatter_free(u, full_u_);
    if (J) SparseAssembler::set_zero(*J);
    if (R) full_R_.setZero();
    ElementInput<double, 6> in;
    in.t = t;
    in.request.K = J != nullptr;
    ElementOutput<double, 6> out;
    for (std::size_t e = 0; e < beams_.size(); ++e) {
      const auto& g = beam_dofs_[e];
      in.u = gather(g, full_u_);
      beams_[e].evaluate(in, out);
      if (R)
        for (int i = 0; i < 6; ++i) full_R_[g[i]] += out.residual[i];
      if (J) {
        out.K *= coeffs.K;
        assembler_.scatter(static_cast<int>(e), out.K, *J);
      }
    }
    if (R) {
      R->resize(size());
      for (int eq = 0; eq < size(); ++eq) (*R)[eq] = full_R_[dofs_.global_of_equation(eq)];
      for (const auto& l : model_.loads()) {
        const int eq = dofs_.equation(dofs_.index(l.node, l.dof));
        if (eq >= 0) (*R)[eq] -= l.value * (l.scale ? l.scale(t) : t);
      }
    }
  }

 private:
  static Eigen::Matrix<double, 6, 1> gather(const std::array<int, 6>& g, const Vector& full) {
    Eigen::Matrix<double, 6, 1> x;
    for (int i = 0; i < 6; ++i) x[i] = full[g[i]];
    return x;
  }
  void scatter_free(const Vector& free, Vector& full) const {
    const auto& f = dofs_.free_dofs();
    for (std::size_t eq = 0; eq < f.size(); ++eq) full[f[eq]] = free[static_cast<Eigen::Index>(eq)];
  }

  Model2D model_;
  DofMap dofs_;
  std::vector<CorotationalBeam2D> beams_;
  std::vector<std::array<int, 6>> beam_dofs_;
  SparseAssembler assembler_;
  Vector full_u_, full_v_, full_a_, full_R_;
};

}  // namespace slidebeam
