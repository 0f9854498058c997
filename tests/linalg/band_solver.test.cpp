// The banded factorizations of LinearSolver (issue #8): BandLDLT (symmetric, no pivoting)
// and BandLU (partial pivoting within the band). Expected solutions come from an
// independent method: Eigen's dense partial-pivoting LU of the same matrix (and, for the
// symmetric case, Eigen's SimplicialLDLT through set_band(false)). Tolerances: the
// matrices are diagonally dominant or well conditioned (cond < 1e3 here), so both
// solutions agree to a few hundred ulps of the solution norm (1e-12 relative).
#include <catch2/catch.hpp>

#include <limits>
#include <random>
#include <string>
#include <vector>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/linalg/linear_solver.hpp"

namespace {
using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Random banded matrix with lower/upper bandwidths kl, ku; `holes` leaves entries out
/// of the band (inside the envelope: the band factorization must reset their fill).
SpMat random_band(int n, int kl, int ku, bool symmetric, bool holes, std::mt19937& rng, double diag) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i) {
      if (holes && i != j && std::abs(i - j) == 2) continue;
      if (symmetric && i < j) continue;
      const double v = i == j ? diag + U(rng) : U(rng);
      t.emplace_back(i, j, v);
      if (symmetric && i != j) t.emplace_back(j, i, v);
    }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

double rel_error_vs_dense(const SpMat& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::MatrixXd D(A);
  const Eigen::VectorXd ref = D.partialPivLu().solve(b);
  return (x - ref).norm() / ref.norm();
}
}  // namespace

TEST_CASE("band LDL^T: solutions agree with a dense LU, repeated factorizations with new values", "[core][band]") {
  std::mt19937 rng(7);
  for (int n : {1, 4, 50, 700}) {
    for (int b : {1, 2, 3, 5, 8}) {  // 2, 3, 5: compile-time kernels; 1, 8: the generic one
      for (bool holes : {false, true}) {
        slidebeam::LinearSolver s;
        for (int round = 0; round < 3; ++round) {  // new values on the same pattern
          const SpMat A = random_band(n, b, b, true, holes, rng, 2.0 * b + 2.0);
          const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
          REQUIRE(s.factorize(A));
          CHECK(std::string(s.method()) == "band-ldlt");
          Eigen::VectorXd x;
          s.solve(rhs, x);
          INFO("n " << n << " b " << b << " holes " << holes << " round " << round);
          CHECK(rel_error_vs_dense(A, rhs, x) < 1e-12);
        }
      }
    }
  }
}

TEST_CASE("band LU: partial pivoting, solutions agree with a dense LU", "[core][band]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n : {61, 200, 1500}) {  // above the dense limit (60) of the unsymmetric path
    for (auto klu : {std::pair<int, int>{5, 5}, {3, 1}, {1, 4}}) {
      slidebeam::LinearSolver s(slidebeam::LinearSolverKind::GeneralLU);
      for (int round = 0; round < 2; ++round) {
        // A = P B: B diagonally dominant with bandwidths (kl, ku), P swaps rows 2k and
        // 2k + 1. A's diagonal is B's small off-diagonal: pivoting is needed, and A is as
        // well conditioned as B. A's bandwidths are (kl + 1, ku + 1).
        std::vector<Eigen::Triplet<double>> t;
        for (int j = 0; j < n; ++j)
          for (int i = std::max(0, j - klu.second); i <= std::min(n - 1, j + klu.first); ++i) {
            const int pi = (i % 2 == 0) ? std::min(i + 1, n - 1) : i - 1;
            const int row = (n % 2 == 1 && i == n - 1) ? i : pi;
            t.emplace_back(row, j, i == j ? 2.0 * (klu.first + klu.second) + 2.0 + U(rng) : 0.5 * U(rng));
          }
        SpMat A(n, n);
        A.setFromTriplets(t.begin(), t.end());
        const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
        const double rcond = Eigen::MatrixXd(A).partialPivLu().rcond();
        REQUIRE(rcond > 1e-6);  // well conditioned: the 1e-10 below is round-off, not conditioning
        REQUIRE(s.factorize(A));
        CHECK(std::string(s.method()) == "band-lu");
        Eigen::VectorXd x;
        s.solve(rhs, x);
        INFO("n " << n << " kl " << klu.first << " ku " << klu.second << " rcond " << rcond);
        CHECK(rel_error_vs_dense(A, rhs, x) < 1e-10);
      }
    }
  }
}

TEST_CASE("band factorizations report singular matrices and recover afterwards", "[core][band]") {
  const int n = 100;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 2.0);
  for (int i = 0; i + 1 < n; ++i) {
    t.emplace_back(i, i + 1, -1.0);
    t.emplace_back(i + 1, i, -1.0);
  }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  SpMat S = A;  // A: 1D Dirichlet Laplacian; S: both ends free (Neumann), singular (constants)
  S.coeffRef(0, 0) = 1.0;
  S.coeffRef(n - 1, n - 1) = 1.0;
  for (auto kind : {slidebeam::LinearSolverKind::SymmetricLDLT, slidebeam::LinearSolverKind::GeneralLU}) {
    slidebeam::LinearSolver s(kind);
    CHECK_FALSE(s.factorize(S));
    S.coeffRef(0, 0) = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(s.factorize(S));  // NaN poisons the band; the next call must clear it
    S.coeffRef(0, 0) = 1.0;
    REQUIRE(s.factorize(A));      // same pattern, regular values
    const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(n);
    Eigen::VectorXd x;
    s.solve(rhs, x);
    // Exact solution of the Dirichlet Laplacian: x_i = (i + 1)(n - i) / 2.
    double err = 0.0;
    for (int i = 0; i < n; ++i) err = std::max(err, std::abs(x[i] - 0.5 * (i + 1) * (n - i)));
    CHECK(err < 1e-9);
  }
}

TEST_CASE("band LDL^T on the cantilever tangent: the same Newton states as the sparse LDL^T", "[core][band]") {
  // Independent method: Eigen's SimplicialLDLT (AMD order) through set_band(false).
  slidebeam::Model2D m;
  slidebeam::BeamSection2D sec;
  sec.E = 1.0;
  sec.I = 1.0;
  sec.A = 1e4;
  sec.rho = 1e-4;
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, 50, sec, slidebeam::StrainMeasure::Engineering);
  m.clamp(ids.front());
  m.set_mass_model(slidebeam::BeamMassModel::Lumped);
  slidebeam::BeamSystem2D sys(m);
  const int n = sys.size();
  Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(n, 0.0, 0.3), z = Eigen::VectorXd::Zero(n), R(n);
  auto J = sys.make_jacobian();
  sys.evaluate(0.0, u, z, z, true, slidebeam::JacobianCoefficients{1.0, 0.0, 1.6e5}, &R, &J);
  slidebeam::LinearSolver band, sparse;
  sparse.set_band(false);
  REQUIRE(band.factorize(J));
  REQUIRE(sparse.factorize(J));
  CHECK(std::string(band.method()) == "band-ldlt");
  CHECK(std::string(sparse.method()) == "sparse-ldlt");
  Eigen::VectorXd xb, xs;
  band.solve(R, xb);
  sparse.solve(R, xs);
  CHECK((xb - xs).norm() <= 1e-10 * xs.norm());
}

TEST_CASE("band LDL^T, twisted order (n >= 4b): both part lengths, fill reset, singular rows anywhere", "[core][band]") {
  // Around the size where the two-ended elimination starts (n = 4b) and with n - b odd and
  // even (the bottom part one row longer or not); holes test the reset of fill positions
  // outside the pattern between factorizations. Reference: a dense LU (as above).
  std::mt19937 rng(11);
  for (int b : {2, 3, 5}) {
    for (int n = 4 * b - 1; n <= 4 * b + 3; ++n)
      for (bool holes : {false, true}) {
        slidebeam::LinearSolver s;
        for (int round = 0; round < 3; ++round) {
          const SpMat A = random_band(n, b, b, true, holes, rng, 2.0 * b + 2.0);
          const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
          REQUIRE(s.factorize(A));
          Eigen::VectorXd x;
          s.solve(rhs, x);
          INFO("n " << n << " b " << b << " holes " << holes << " round " << round);
          CHECK(rel_error_vs_dense(A, rhs, x) < 1e-12);
        }
      }
    // A zero row and column make the matrix singular wherever they are: in the top part,
    // the bottom part or the middle block (n = 61: m = (61 - b)/2).
    const int n = 61, m = (n - b) / 2;
    for (int zero : {0, 7, m - 1, m, m + b - 1, m + b, n - 8, n - 1}) {
      SpMat A = random_band(n, b, b, true, false, rng, 2.0 * b + 2.0);
      for (int k = 0; k < A.outerSize(); ++k)
        for (SpMat::InnerIterator it(A, k); it; ++it)
          if (it.row() == zero || it.col() == zero) it.valueRef() = 0.0;
      slidebeam::LinearSolver s;
      INFO("b " << b << ", zero row " << zero);
      CHECK_FALSE(s.factorize(A));
      const SpMat R = random_band(n, b, b, true, false, rng, 2.0 * b + 2.0);  // and it recovers
      REQUIRE(s.factorize(R));
      const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
      Eigen::VectorXd x;
      s.solve(rhs, x);
      CHECK(rel_error_vs_dense(R, rhs, x) < 1e-12);
    }
  }
}

TEST_CASE("band LDL^T from values assembled into its storage, also after a failed factorization", "[core][band]") {
  // LinearSolver::band_ldlt_storage + set_band_storage_input: what TimeIntegrator uses with
  // ResidualSystem::evaluate_band. Values are written at the pattern positions only (as
  // the assembler does); a failed factorization leaves non-finite values in the band, which
  // the next one must reset outside the pattern. Reference: a dense LU of the same matrix.
  std::mt19937 rng(5);
  for (int n : {12, 61, 300}) {  // 12 < 4b: the one-ended kernel; 61, 300: the twisted one
    const int b = 5, w = b + 1;
    for (bool holes : {false, true}) {
      slidebeam::LinearSolver s;
      const SpMat P = random_band(n, b, b, true, holes, rng, 2.0 * b + 2.0);
      s.analyse_pattern(P);
      REQUIRE(s.band_ldlt_half_bandwidth() == b);
      s.set_band_storage_input(true);
      REQUIRE(s.band_storage_input());
      auto assemble = [&](const SpMat& A) {
        double* band = s.band_ldlt_storage();
        for (int c = 0; c < n; ++c)
          for (SpMat::InnerIterator it(A, c); it; ++it)
            if (it.row() >= c) band[c * w + (it.row() - c)] = it.value();
      };
      for (int round = 0; round < 4; ++round) {
        SpMat A = random_band(n, b, b, true, holes, rng, 2.0 * b + 2.0);
        if (round == 1) {  // a NaN near the end spreads into the padding: reported, and the next round recovers
          A.coeffRef(n - 1, n - 2) = A.coeffRef(n - 2, n - 1) = std::numeric_limits<double>::quiet_NaN();
          assemble(A);
          CHECK_FALSE(s.factorize(A));
          continue;
        }
        assemble(A);
        REQUIRE(s.factorize(A));  // A's pattern only; the values come from the storage
        REQUIRE(s.band_storage_input());  // (the pattern did not change)
        const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
        Eigen::VectorXd x;
        s.solve(rhs, x);
        INFO("n " << n << " holes " << holes << " round " << round);
        CHECK(rel_error_vs_dense(A, rhs, x) < 1e-12);
      }
    }
  }
  // Another path than band LDL^T: no storage, and storage input cannot be switched on.
  slidebeam::LinearSolver lu(slidebeam::LinearSolverKind::GeneralLU);
  lu.analyse_pattern(random_band(50, 2, 2, false, false, rng, 8.0));
  CHECK(lu.band_ldlt_half_bandwidth() == -1);
  CHECK(lu.band_ldlt_storage() == nullptr);
  lu.set_band_storage_input(true);
  CHECK_FALSE(lu.band_storage_input());
}
