// Mode integrals of the Galerkin models (modal/mode_integrals.hpp).
// References: exact identities from integration by parts with the modes' boundary
// conditions, and nested integrals computed independently with mpmath's adaptive
// quadrature of the textbook mode formula at 25 digits (tools/derive/galerkin_reference_values.py).
#include <catch2/catch.hpp>

#include <cmath>

#include "slidebeam/modal/mode_integrals.hpp"

using namespace slidebeam;

TEST_CASE("mode integrals obey the integration-by-parts identities", "[modal][integrals]") {
  for (auto sup : {BeamSupport::Cantilever, BeamSupport::ClampedClamped}) {
    const int N = 10;
    const ModeIntegrals I(sup, N, false);
    const Eigen::MatrixXd Id = Eigen::MatrixXd::Identity(N, N);
    Eigen::MatrixXd B4diag = Eigen::MatrixXd::Zero(N, N);
    for (int i = 0; i < N; ++i) B4diag(i, i) = std::pow(I.beta(i), 4);
    const double scale = std::pow(I.beta(N - 1), 4);
    // G + G^T = I: int (1-S)(phi_i phi_j)' = [(1-S) phi_i phi_j]_0^1 + delta_ij; so the gyroscopic
    // part of a_ij (4.1.28) is skew: a = (v/l) I + (v/l)(G - G^T).
    CHECK((I.G + I.G.transpose() - Id).cwiseAbs().maxCoeff() <= 1e-12);
    CHECK((I.B5 - B4diag).cwiseAbs().maxCoeff() <= 1e-12 * scale);  // int phi_i phi_j'''' = beta^4 delta
    CHECK((I.K - B4diag).cwiseAbs().maxCoeff() <= 1e-12 * scale);   // int phi_i'' phi_j''
    CHECK((I.BG - I.D2).cwiseAbs().maxCoeff() <= 1e-11 * I.D2.norm());  // (4.3.6) = int (1-S) phi_i' phi_j'
    CHECK((I.B1 + I.H - 2.0 * I.G).cwiseAbs().maxCoeff() <= 1e-11 * I.H.norm());
    CHECK((I.B2 - I.B3 - I.G + I.D2).cwiseAbs().maxCoeff() <= 1e-11 * I.D2.norm());
  }
}

TEST_CASE("nested tensors agree with independent mpmath quadrature", "[modal][integrals]") {
  const int N = 3;
  const ModeIntegrals I(BeamSupport::Cantilever, N, true);
  auto at = [&](const Eigen::VectorXd& T, int i, int j, int k, int l) { return T(i + N * (j + N * (k + N * l))); };
  CHECK(at(I.AA, 0, 1, 2, 1) == Approx(12.49005616313086622).epsilon(1e-12));
  CHECK(at(I.ppA, 0, 2, 1, 1) == Approx(168.94293066443584586).epsilon(1e-12));
  CHECK(at(I.PA, 1, 2, 0, 1) == Approx(136.62020158588322152).epsilon(1e-12));
  CHECK(at(I.PP, 2, 0, 1, 1) == Approx(-13.543189868857645162).epsilon(1e-12));
  CHECK(at(I.wsd, 0, 1, 2, 2) == Approx(-230.02999585032114815).epsilon(1e-12));
  const ModeIntegrals I8(BeamSupport::ClampedClamped, 8, true);
  const int n = 8;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // pair swap of AA, PP and the full symmetry of pppp hold to rounding
      CHECK(I8.AA(i + n * (j + n * (3 + n * 5))) == Approx(I8.AA(3 + n * (5 + n * (i + n * j)))).margin(1e-10 * I8.AA.cwiseAbs().maxCoeff()));
      CHECK(I8.pppp(i + n * (j + n * (3 + n * 5))) == Approx(I8.pppp(j + n * (5 + n * (i + n * 3)))).margin(1e-10 * I8.pppp.cwiseAbs().maxCoeff()));
    }
}

TEST_CASE("cumulative quadrature is exact for smooth integrands", "[modal][integrals]") {
  const CompositeQuadrature q(8, 16);
  Eigen::MatrixXd f(q.size(), 1);
  for (int k = 0; k < q.size(); ++k) f(k, 0) = std::cos(30.0 * q.nodes()(k));
  const Eigen::MatrixXd F = q.cumulative(f);
  double err = 0.0;
  for (int k = 0; k < q.size(); ++k) err = std::max(err, std::abs(F(k, 0) - std::sin(30.0 * q.nodes()(k)) / 30.0));
  CHECK(err <= 1e-15);
}
