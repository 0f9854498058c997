#pragma once
// DOF map: node-major global indices, supports, and the equation numbering that
// eliminates prescribed DOFs (docs/architecture.md: "prescribed DOFs are eliminated through the
// DOF map, not by big numbers").
#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "slidebeam/base/error.hpp"

namespace slidebeam {

class DofMap {
 public:
  DofMap() = default;
  DofMap(int num_nodes, int dofs_per_node) : num_nodes_(num_nodes), dofs_per_node_(dofs_per_node) {
    if (num_nodes < 1) throw InputError("nodes", "a model needs at least one node, got " + std::to_string(num_nodes));
    fixed_.assign(static_cast<std::size_t>(num_nodes) * dofs_per_node, false);
    renumber();
  }

  int num_nodes() const noexcept { return num_nodes_; }
  int dofs_per_node() const noexcept { return dofs_per_node_; }
  int num_total() const noexcept { return num_nodes_ * dofs_per_node_; }
  int num_free() const noexcept { return num_free_; }

  /// Global (full-vector) index of a node's local DOF.
  int index(int node, int dof) const noexcept { return node * dofs_per_node_ + dof; }

  void fix(int node, int dof) {
    check(node, dof);
    fixed_[index(node, dof)] = true;
    renumber();
  }
  /// Fixes several (node, dof) pairs with one renumbering (fix() renumbers every time).
  void fix_all(const std::vector<std::pair<int, int>>& node_dofs) {
    for (const auto& nd : node_dofs) {
      check(nd.first, nd.second);
      fixed_[index(nd.first, nd.second)] = true;
    }
    renumber();
  }
  bool is_fixed(int global_index) const { return fixed_[global_index]; }

  /// Equation number of a global DOF, or -1 when it is prescribed.
  int equation(int global_index) const noexcept { return equation_[global_index]; }
  /// Global index of equation `eq`.
  int global_of_equation(int eq) const noexcept { return free_[eq]; }
  const std::vector<int>& free_dofs() const noexcept { return free_; }

  /// Writes a free-DOF vector into the free entries of a full-length vector (prescribed
  /// entries untouched). No allocation.
  void scatter_free(const Eigen::VectorXd& free, Eigen::VectorXd& full) const {
    for (const Run& r : runs_) std::copy_n(free.data() + r.eq, r.len, full.data() + r.global);
  }
  /// The inverse: out[eq] = full[global(eq)] - minus[global(eq)] (the free part of a
  /// difference of two full-length vectors, e.g. internal minus external forces).
  void gather_free_difference(const Eigen::VectorXd& full, const Eigen::VectorXd& minus, Eigen::VectorXd& out) const {
    for (const Run& r : runs_)
      for (int k = 0; k < r.len; ++k) out[r.eq + k] = full[r.global + k] - minus[r.global + k];
  }
  /// Full-length vector (prescribed DOFs zero) from a free-DOF vector.
  Eigen::VectorXd expand(const Eigen::VectorXd& free) const {
    Eigen::VectorXd full = Eigen::VectorXd::Zero(num_total());
    scatter_free(free, full);
    return full;
  }

 private:
  void check(int node, int dof) const {
    if (node < 0 || node >= num_nodes_)
      throw InputError("node", "node " + std::to_string(node) + " does not exist (model has nodes 0.." +
                                   std::to_string(num_nodes_ - 1) + ")");
    if (dof < 0 || dof >= dofs_per_node_)
      throw InputError("dof", "DOF " + std::to_string(dof) + " does not exist (0.." +
                                  std::to_string(dofs_per_node_ - 1) + ")");
  }
  void renumber() {
    equation_.assign(fixed_.size(), -1);
    free_.clear();
    for (std::size_t i = 0; i < fixed_.size(); ++i)
      if (!fixed_[i]) {
        equation_[i] = static_cast<int>(free_.size());
        free_.push_back(static_cast<int>(i));
      }
    num_free_ = static_cast<int>(free_.size());
    // Runs of consecutive free DOFs (a cantilever: one run after the clamped node), so that
    // the copies between free and full vectors are block moves, not one index per entry.
    runs_.clear();
    for (int eq = 0; eq < num_free_; ++eq) {
      if (!runs_.empty() && runs_.back().global + runs_.back().len == free_[eq]) {
        ++runs_.back().len;
        continue;
      }
      runs_.push_back({eq, free_[eq], 1});
    }
  }
  struct Run {
    int eq, global, len;  ///< equations eq .. eq + len - 1 are DOFs global .. global + len - 1
  };
  std::vector<Run> runs_;

  int num_nodes_ = 0;
  int dofs_per_node_ = 0;
  int num_free_ = 0;
  std::vector<bool> fixed_;
  std::vector<int> equation_;
  std::vector<int> free_;
};

}  // namespace slidebeam
