#pragma once
// Floquet (monodromy) analysis of the linear Galerkin sliding-beam model (4.1.25)-(4.1.29)
// under the periodic axial motion L(t) = L0 (1 - a cos omega t) (6.5.1), section 6.5.
//
// In the nondimensional time tau of (4.1.24) the linear model is
//   q'' + (A(tau) + C_d(tau)) q' + B(tau) q = 0,
// i.e. y = [q; q'], y' = S(tau) y with S = [[0, I], [-B, -(A + C_d)]], S periodic with
// T_tau = 2 pi / (omega / c), c = sqrt(EI/(rho A)) / L0^2. The fundamental matrix Y(tau),
// Y' = S Y, Y(0) = I, is integrated over one period by the adaptive Dormand-Prince 5(4)
// (solvers/runge_kutta.hpp); the monodromy matrix Y(T)'s eigenvalues are the Floquet
// multipliers mu. The zero solution is stable iff max |mu| <= 1 + tol.
//
// Liouville/Abel: det Y(tau) = exp(int_0^tau tr S). Since A + A^T = (2 v/l) I
// (G + G^T = int (1-S) (phi_i phi_j)' = delta_ij, integrating by parts with phi(0) = 0),
//   tr S = -N v/l - sum_i c_i,   v/l = (dl/dtau)/l,
// so det Y(tau) = (l(0)/l(tau))^N exp(-sum_i int c_i). Over a full period the first factor
// is 1; constant-zeta and Yuh-Young damping are both c_i = c_i(l = 1) / l^2 and
// int_0^T dtau / (1 - a cos(2 pi tau/T))^2 = T / (1 - a^2)^(3/2), hence
//   det(monodromy) = exp(-T (1 - a^2)^(-3/2) sum_i c_i(l = 1)).
// (The physical mass l(tau) of the undivided equations varies: that is the -N v/l.)
//
// Chart parameter (section 6.5, Zajaczkowski & Lipinski 1979):
//   omega_ratio = sqrt(omega / (2 omega1_bar)),  omega1_bar = beta_1^2 sqrt(EI/(rho A)) / L0^2,
// so omega = 2 omega1_bar omega_ratio^2 and omega_ratio = 1 is the principal parametric
// resonance omega = 2 omega1_bar of mode 1.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/modal/galerkin_sliding_beam.hpp"
#include "slidebeam/solvers/run_status.hpp"
#include "slidebeam/solvers/runge_kutta.hpp"

namespace slidebeam {

struct FloquetSettings {
  BeamSupport support = BeamSupport::Cantilever;
  int modes = 4;               ///< Galerkin modes N (state size 2N)
  ModalDamping damping{};      ///< none by default (Zajaczkowski & Lipinski had none)
  double rtol = 1e-10;         ///< Dormand-Prince tolerances on the fundamental matrix entries
  double atol = 1e-12;
  double tolerance = 1e-6;     ///< stable iff spectral radius <= 1 + tolerance
  bool convergence_check = false;  ///< repeat with rtol, atol x 100 and report the change
};

struct FloquetResult {
  Eigen::MatrixXd monodromy;        ///< Y(T), 2N x 2N, state [q; dq/dtau]
  Eigen::VectorXcd multipliers;     ///< eigenvalues of the monodromy matrix, sorted by |mu| descending
  double spectral_radius = 0.0;     ///< max |mu|
  bool stable = false;              ///< spectral_radius <= 1 + tolerance
  double determinant = 0.0;         ///< det Y(T) computed
  double liouville_determinant = 0.0;  ///< exp(int_0^T tr S) in closed form (header comment)
  double period = 0.0;              ///< T = 2 pi / omega [s]
  double period_tau = 0.0;          ///< T in tau
  double convergence_change = 0.0;  ///< |rho(tol) - rho(100 tol)| when convergence_check, else 0
  long steps = 0;                   ///< accepted Runge-Kutta steps
};

/// First cantilever (or clamped-clamped) natural frequency at length L0 [rad/s]:
/// beta_1^2 sqrt(EI/(rho A)) / L0^2.
inline double first_natural_frequency(const BeamProperties& p, double L0, BeamSupport support = BeamSupport::Cantilever) {
  require_positive("beam.E", p.E);
  require_positive("beam.I", p.I);
  require_positive("beam.rho", p.rho);
  require_positive("beam.A", p.A);
  require_positive("L0", L0);
  const double b = beam_eigenvalue(support, 1);
  return b * b * std::sqrt(p.E * p.I / (p.rho * p.A)) / (L0 * L0);
}

/// omega [rad/s] of (6.5.1) for a chart abscissa omega_ratio = sqrt(omega / (2 omega1_bar)).
inline double omega_from_ratio(const BeamProperties& p, double L0, double omega_ratio, BeamSupport support = BeamSupport::Cantilever) {
  require_positive("omega_ratio", omega_ratio);
  return 2.0 * first_natural_frequency(p, L0, support) * omega_ratio * omega_ratio;
}

/// Fundamental matrix Y(tau1) of the linear model of `beam` (its own motion, damping and
/// modes; the nonlinear terms vanish at q = 0) with Y(tau0) = I. Returns the RK report.
inline RungeKuttaReport fundamental_matrix(GalerkinSlidingBeam& beam, double tau0, double tau1, double rtol, double atol,
                                           Eigen::MatrixXd& Y) {
  const int n = beam.size(), m = 2 * n;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m) * m);
  for (int i = 0; i < m; ++i) y(i + static_cast<Eigen::Index>(m) * i) = 1.0;
  Eigen::MatrixXd AC(n, n);
  auto f = [&](double tau, const Eigen::VectorXd& yy, Eigen::VectorXd& dy) {
    const Eigen::Map<const Eigen::MatrixXd> Yc(yy.data(), m, m);
    Eigen::Map<Eigen::MatrixXd> dY(dy.data(), m, m);
    AC = beam.a_matrix(tau);  // assembles A, B, C_d at tau
    AC.diagonal() += beam.damping(tau);
    const Eigen::MatrixXd& B = beam.b_matrix(tau);
    dY.topRows(n) = Yc.bottomRows(n);
    dY.bottomRows(n).noalias() = -B * Yc.topRows(n);
    dY.bottomRows(n).noalias() -= AC * Yc.bottomRows(n);
  };
  RungeKuttaSettings s;
  s.t_start = tau0;
  s.t_end = tau1;
  s.rtol = rtol;
  s.atol = atol;
  const RungeKuttaReport rep = dormand_prince(f, y, s, [](double, const Eigen::VectorXd&) {});
  if (!rep.completed) throw AnalysisError("Floquet analysis: " + rep.message);
  Y = Eigen::Map<const Eigen::MatrixXd>(y.data(), m, m);
  return rep;
}

namespace floquet_detail {
inline void validate(const FloquetSettings& s) {
  if (s.modes < 1 || s.modes > 30) throw InputError("modes", "must be in 1..30, got " + std::to_string(s.modes));
  require_positive("rtol", s.rtol);
  require_positive("atol", s.atol);
  require_non_negative("tolerance", s.tolerance);
}
inline double spectral_radius(const Eigen::MatrixXd& M, Eigen::VectorXcd* mu) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  if (es.info() != Eigen::Success) throw AnalysisError("Floquet analysis: the eigenvalue solver did not converge");
  Eigen::VectorXcd ev = es.eigenvalues();
  std::vector<std::complex<double>> v(ev.data(), ev.data() + ev.size());
  std::sort(v.begin(), v.end(), [](auto x, auto y) { return std::abs(x) > std::abs(y); });
  if (mu) *mu = Eigen::Map<Eigen::VectorXcd>(v.data(), static_cast<Eigen::Index>(v.size()));
  return std::abs(v.front());
}
}  // namespace floquet_detail

/// Floquet analysis of the linear sliding cantilever (or clamped beam) of section `p` under
/// L(t) = L0 (1 - a cos omega t) (6.5.1) over one period T = 2 pi / omega, omega > 0 [rad/s].
inline FloquetResult floquet_periodic(const BeamProperties& p, double L0, double a, double omega, const FloquetSettings& s = {}) {
  floquet_detail::validate(s);
  require_positive("omega", omega);
  BeamProperties pp = p;
  pp.g = 0.0;  // gravity changes the equilibrium, not part of (6.5.1)'s stability problem
  GalerkinOptions o;
  o.support = s.support;
  o.modes = s.modes;
  o.model = GalerkinModel::Linear;
  o.damping = s.damping;
  // L(0) = L0 (1 - a), but the model's length scale (4.1.24) must be the chart's L0:
  // L(t_ref) = L0 at cos(omega t_ref) = 0, t_ref = pi / (2 omega).
  constexpr double pi = 3.14159265358979323846264338327950288;
  o.t_ref = pi / (2.0 * omega);
  GalerkinSlidingBeam beam(pp, AxialMotion::periodic(L0, a, omega), o);
  FloquetResult r;
  r.period = 2.0 * pi / omega;
  r.period_tau = beam.tau(r.period);
  const auto rep = fundamental_matrix(beam, 0.0, r.period_tau, s.rtol, s.atol, r.monodromy);
  r.steps = rep.accepted;
  r.spectral_radius = floquet_detail::spectral_radius(r.monodromy, &r.multipliers);
  r.stable = r.spectral_radius <= 1.0 + s.tolerance;
  r.determinant = r.monodromy.determinant();
  // Liouville (header comment): sum of the damping coefficients at l = 1.
  const double csum = beam.damping(beam.tau(o.t_ref)).sum();
  r.liouville_determinant = std::exp(-r.period_tau * csum / std::pow(1.0 - a * a, 1.5));
  if (s.convergence_check) {
    Eigen::MatrixXd Y2;
    fundamental_matrix(beam, 0.0, r.period_tau, 100.0 * s.rtol, 100.0 * s.atol, Y2);
    r.convergence_change = std::abs(floquet_detail::spectral_radius(Y2, nullptr) - r.spectral_radius);
  }
  return r;
}

/// A stability chart that may have stopped early: `spectral_radius` is NaN at the points
/// not computed (those from the failing one on, in row-major order); `message` names the
/// failing point and how many were computed.
struct StabilityChartResult : RunStatus {
  Eigen::MatrixXd spectral_radius;
  std::size_t computed = 0;
};

/// Stability chart: spectral radius at every (omega_ratio[i], a[j]) (rows: ratios,
/// columns: amplitudes), omega = 2 omega1_bar omega_ratio^2. Bad input throws InputError
/// before any point is computed; a Floquet analysis that fails (AnalysisError) stops the
/// chart with the points so far.
inline StabilityChartResult run_stability_chart(const BeamProperties& p, double L0, const std::vector<double>& omega_ratios,
                                                const std::vector<double>& amplitudes, const FloquetSettings& s = {}) {
  if (omega_ratios.empty()) throw InputError("omega_ratio", "needs at least one value");
  if (amplitudes.empty()) throw InputError("a", "needs at least one value");
  floquet_detail::validate(s);
  std::vector<double> omegas;
  for (double r : omega_ratios) omegas.push_back(omega_from_ratio(p, L0, r, s.support));
  StabilityChartResult out;
  out.spectral_radius = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(omega_ratios.size()),
                                                  static_cast<Eigen::Index>(amplitudes.size()), std::nan(""));
  for (std::size_t i = 0; i < omega_ratios.size(); ++i) {
    for (std::size_t j = 0; j < amplitudes.size(); ++j) {
      try {
        out.spectral_radius(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            floquet_periodic(p, L0, amplitudes[j], omegas[i], s).spectral_radius;
      } catch (const AnalysisError& e) {
        std::ostringstream os;
        os.precision(10);
        os << "stability chart stopped at omega_ratio = " << omega_ratios[i] << ", a = " << amplitudes[j] << ": " << e.what() << "; "
           << out.computed << " of " << omega_ratios.size() * amplitudes.size() << " points computed";
        out.message = os.str();
        return out;
      }
      ++out.computed;
    }
  }
  out.completed = true;
  return out;
}

/// The chart as a matrix; a failing point throws AnalysisError (run_stability_chart keeps
/// the points computed before it).
inline Eigen::MatrixXd stability_chart(const BeamProperties& p, double L0, const std::vector<double>& omega_ratios,
                                       const std::vector<double>& amplitudes, const FloquetSettings& s = {}) {
  StabilityChartResult r = run_stability_chart(p, L0, omega_ratios, amplitudes, s);
  if (!r.completed) throw AnalysisError(r.message);
  return std::move(r.spectral_radius);
}

}  // namespace slidebeam
