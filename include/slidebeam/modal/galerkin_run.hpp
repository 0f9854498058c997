#pragma once
// Running a Galerkin sliding-beam model in physical time and writing its history.
// Solvers: Newmark / generalized-alpha (TimeIntegrator over the residual form) or the
// adaptive Dormand-Prince 5(4) (runge_kutta.hpp). Times and steps are in seconds here;
// the model itself runs in tau = sqrt(EI/(rho A)) t / L0^2 (4.1.24).
// CSV columns: t, L, tip_deflection, q1..qN, energy.
#include <Eigen/Core>
#include <fstream>
#include <string>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/modal/galerkin_sliding_beam.hpp"
#include "slidebeam/solvers/runge_kutta.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam {

enum class GalerkinSolver { Newmark, GeneralizedAlpha, RungeKutta };

struct GalerkinRunSettings {
  GalerkinSolver solver = GalerkinSolver::RungeKutta;
  double t_start = 0.0, t_end = 0.0;  ///< [s]
  double dt = 0.0;                    ///< Newmark / generalized-alpha step [s]
  double output_dt = 0.0;             ///< record interval [s] (0: every step)
  double rtol = 1e-8, atol = 1e-10;   ///< Runge-Kutta tolerances (on q, dq/dtau)
  double rho_inf = 1.0;               ///< generalized-alpha
};

struct ModalHistory {
  std::vector<double> t, L, tip_deflection, energy;
  std::vector<Eigen::VectorXd> q, qdot;  ///< modal coordinates and dq/dtau
  bool completed = false;
  std::string message;
};

/// Runs `beam` from q(t_start) = q0, dq/dtau = qd0 (nondimensional, see (4.1.26)).
inline ModalHistory run_galerkin(GalerkinSlidingBeam& beam, const GalerkinRunSettings& rs, const Eigen::VectorXd& q0,
                                 const Eigen::VectorXd& qd0) {
  const int n = beam.size();
  if (q0.size() != n || qd0.size() != n)
    throw InputError("initial_conditions", "q0 and qdot0 need " + std::to_string(n) + " entries (one per mode)");
  require_finite("analysis.t_start", rs.t_start);
  if (!(rs.t_end > rs.t_start)) throw InputError("analysis.t_end", "must be greater than t_start, got " + detail::format_value(rs.t_end));
  beam.motion().check_bounds(rs.t_start, rs.t_end, 1e-9 * beam.L0(), 1e300);
  ModalHistory h;
  auto record = [&](double tau, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const double t = beam.time(tau);
    h.t.push_back(t);
    h.L.push_back(beam.motion().at(t).L);
    h.tip_deflection.push_back(beam.tip_deflection(q));
    h.energy.push_back(beam.energy(tau, q, qd));
    h.q.push_back(q);
    h.qdot.push_back(qd);
  };
  const double c = beam.time_scale();
  if (rs.solver == GalerkinSolver::RungeKutta) {
    RungeKuttaSettings s;
    s.t_start = c * rs.t_start;
    s.t_end = c * rs.t_end;
    s.output_dt = c * rs.output_dt;
    s.rtol = rs.rtol;
    s.atol = rs.atol;
    SecondOrderODE ode(beam);
    Eigen::VectorXd y(2 * n);
    y << q0, qd0;
    const auto rep = dormand_prince([&](double t, const Eigen::VectorXd& yy, Eigen::VectorXd& dy) { ode(t, yy, dy); }, y, s,
                                    [&](double tau, const Eigen::VectorXd& yy) { record(tau, yy.head(n), yy.tail(n)); });
    h.completed = rep.completed;
    h.message = rep.message;
    return h;
  }
  TimeIntegrationSettings s;
  s.scheme = rs.solver == GalerkinSolver::Newmark ? TimeScheme::Newmark : TimeScheme::GeneralizedAlpha;
  s.rho_inf = rs.rho_inf;
  require_positive("analysis.dt", rs.dt);
  s.dt = c * rs.dt;
  s.t_start = c * rs.t_start;
  s.t_end = c * rs.t_end;
  s.record_every = rs.output_dt > 0.0 ? std::max(1, static_cast<int>(std::lround(rs.output_dt / rs.dt))) : 1;
  s.newton.residual_tolerance = 1e-10;
  TimeIntegrator ti(beam, s);
  const auto res = ti.run(q0, qd0, [&](const DynamicState& st) { record(st.t, st.u, st.v); });
  h.completed = res.completed;
  h.message = res.message;
  return h;
}

/// Writes t, L, tip_deflection, q1..qN, energy (SI units; q nondimensional).
inline void write_csv(const ModalHistory& h, const std::string& path) {
  std::ofstream os(path);
  if (!os) throw InputError("output.path", "cannot open '" + path + "' for writing");
  os.precision(12);
  const std::size_t n = h.q.empty() ? 0 : static_cast<std::size_t>(h.q.front().size());
  os << "t,L,tip_deflection";
  for (std::size_t i = 1; i <= n; ++i) os << ",q" << i;
  os << ",energy\n";
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    os << h.t[k] << ',' << h.L[k] << ',' << h.tip_deflection[k];
    for (std::size_t i = 0; i < n; ++i) os << ',' << h.q[k](static_cast<Eigen::Index>(i));
    os << ',' << h.energy[k] << '\n';
  }
}

}  // namespace slidebeam
