// SparseAssembler::scatter_ordered (a complete assembly in element order without zeroing)
// against the reference it replaces: zero the values, then add every element matrix
// (scatter). Independent of the element kernels: random element matrices on a mesh with
// shared, prescribed (-1) and repeated-element DOFs; the stale values are NaN, so any entry
// the ordered pass fails to assign shows.
#include <catch2/catch.hpp>
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>

#include "slidebeam/fem/sparse_assembler.hpp"

using slidebeam::SparseAssembler;

namespace {
constexpr int kNodes = 7;
/// Equation of a DOF of the test chain: node 0 clamped.
int chain_equation(int node, int dof) { return node == 0 ? -1 : 3 * (node - 1) + dof; }
/// A chain of 3-DOF nodes with a clamped first node, 2-DOF trusses across two nodes, and
/// 1- and 3-DOF elements on single nodes (ground springs, point masses).
std::vector<std::vector<int>> mixed_chain_elements() {
  auto eq = chain_equation;
  std::vector<std::vector<int>> elements;
  for (int k = 0; k + 1 < kNodes; ++k)
    elements.push_back({eq(k, 0), eq(k, 1), eq(k, 2), eq(k + 1, 0), eq(k + 1, 1), eq(k + 1, 2)});
  elements.push_back({eq(1, 0), eq(1, 1), eq(4, 0), eq(4, 1)});
  elements.push_back({eq(0, 0), eq(0, 1), eq(6, 0), eq(6, 1)});
  elements.push_back({eq(3, 2)});
  elements.push_back({eq(3, 2)});  // two springs on one DOF
  elements.push_back({eq(5, 0), eq(5, 1), eq(5, 2)});
  return elements;
}
}  // namespace

TEST_CASE("Ordered scatter (first contribution assigns) equals zeroing and adding", "[assembler]") {
  // mixed_chain_elements: beams, trusses, springs and point masses on a clamped chain.
  const std::vector<std::vector<int>> elements = mixed_chain_elements();
  const SparseAssembler as(3 * (kNodes - 1), elements);

  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<Eigen::MatrixXd> Ke;
  for (const auto& e : elements) Ke.push_back(Eigen::MatrixXd::NullaryExpr(e.size(), e.size(), [&]() { return U(gen); }));

  SparseAssembler::Matrix ref = as.make_matrix(), ordered = as.make_matrix();
  SparseAssembler::set_zero(ref);
  for (std::size_t e = 0; e < elements.size(); ++e) as.scatter(static_cast<int>(e), Ke[e], ref);
  for (int pass = 0; pass < 2; ++pass) {  // twice: the second pass starts from the first's values
    if (pass == 0) std::fill(ordered.valuePtr(), ordered.valuePtr() + ordered.nonZeros(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t e = 0; e < elements.size(); ++e) as.scatter_ordered(static_cast<int>(e), Ke[e], ordered);
    REQUIRE(ordered.nonZeros() == ref.nonZeros());
    for (Eigen::Index k = 0; k < ref.nonZeros(); ++k) CHECK(ordered.valuePtr()[k] == ref.valuePtr()[k]);  // bitwise: 0 + x = x
  }
}

TEST_CASE("Band scatter (straight into the band LDL^T storage) equals the lower triangle of the sparse one", "[assembler][band]") {
  // The same mesh as above: beams on consecutive equations (the bit-mask path), the clamped
  // beam and the trusses on scattered ones (the index-list path), 1- and 3-DOF elements.
  // Reference: the sparse scatter (zero, then add), entry by entry; positions outside the
  // pattern start NaN and must stay untouched (the factorization resets them itself).
  const int nodes = kNodes;
  auto eq = chain_equation;
  const std::vector<std::vector<int>> elements = mixed_chain_elements();
  const int n = 3 * (nodes - 1);
  SparseAssembler as(n, elements);
  const int b = eq(4, 1) - eq(1, 0);  // the widest coupling: the truss from node 1 to node 4
  CHECK_FALSE(as.build_band(b - 1));  // too narrow: refused
  CHECK(as.band_width() == -1);
  REQUIRE(as.build_band(b));
  CHECK(as.band_width() == b);

  std::mt19937 gen(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  SparseAssembler::Matrix ref = as.make_matrix();
  const int w = b + 1;
  std::vector<double> band(static_cast<std::size_t>(n + b + 1) * w, std::numeric_limits<double>::quiet_NaN());
  for (int pass = 0; pass < 2; ++pass) {  // the second pass starts from the first's values
    std::vector<Eigen::MatrixXd> Ke;
    for (const auto& e : elements) Ke.push_back(Eigen::MatrixXd::NullaryExpr(e.size(), e.size(), [&]() { return U(gen); }));
    SparseAssembler::set_zero(ref);
    for (std::size_t e = 0; e < elements.size(); ++e) {
      as.scatter(static_cast<int>(e), Ke[e], ref);
      // Fixed-size copies for the beams: the compile-time (bit-mask) path is taken for them.
      if (Ke[e].rows() == 6)
        as.scatter_band_ordered(static_cast<int>(e), Eigen::Matrix<double, 6, 6>(Ke[e]), band.data());
      else if (Ke[e].rows() == 3)
        as.scatter_band_ordered(static_cast<int>(e), Eigen::Matrix<double, 3, 3>(Ke[e]), band.data());
      else
        as.scatter_band_ordered(static_cast<int>(e), Ke[e], band.data());
    }
    std::vector<char> in_pattern(band.size(), 0);
    for (int c = 0; c < n; ++c)
      for (SparseAssembler::Matrix::InnerIterator it(ref, c); it; ++it)
        if (it.row() >= c) {
          const std::size_t p = static_cast<std::size_t>(c * w + (it.row() - c));
          in_pattern[p] = 1;
          INFO("pass " << pass << " entry (" << it.row() << ", " << c << ")");
          CHECK(band[p] == it.value());  // bitwise: the same sums in the same order
        }
    for (std::size_t p = 0; p < band.size(); ++p)
      if (!in_pattern[p]) CHECK(std::isnan(band[p]));
  }
}
