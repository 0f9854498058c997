#pragma once
// Galerkin sliding-beam cases (chapter 4): a case file with a top-level [galerkin] table.
// Tables: [beam] E, I, rho, A, length; [motion] (io/motion_spec.hpp); [galerkin] support,
// modes, model, gravity, damping, zeta; [initial] q0/qdot0 or tip_deflection/shape;
// [analysis] t_start, t_end, solver, dt, rtol, atol, rho_inf, output_dt, min_length.
// Reference of keys, units and conventions: docs/galerkin.md.
// Output columns: t, L, tip_deflection, energy, q1..qN (the first three are those of the
// finite-element sliding beam; for clamped-clamped, tip_deflection is the mid-span value).
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "slidebeam/base/cancellation.hpp"
#include "slidebeam/io/motion_spec.hpp"
#include "slidebeam/io/result_table.hpp"
#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/modal/galerkin_run.hpp"
#include "slidebeam/modal/mode_integrals.hpp"

namespace slidebeam::io {

struct GalerkinCase {
  std::string title, description;
  BeamProperties beam;           ///< g: axial gravity (section 4.3)
  std::optional<double> length;  ///< total beam length: the free length may not exceed it
  MotionSpec motion;
  GalerkinOptions options;       ///< t_ref = analysis t_start
  GalerkinRunSettings run;
  double h_max = 0.0;            ///< rk45: largest step [s] (analysis.dt), 0: unlimited
  double min_length = 0.0;       ///< smallest admissible free length [m]
  // Initial state: modal (q0 nondimensional, qdot0 = dq/dt [1/s]) or a tip deflection.
  bool modal_initial = true;
  Eigen::VectorXd q0, qdot0;
  double tip_deflection = 0.0;     ///< [m] at S = 1 (cantilever) or S = 1/2 (clamped-clamped)
  std::string shape = "static";    ///< "static" (point-load deflection) or "mode1"
};

using GalerkinRunStatus = RunStatus;

namespace detail {

inline Eigen::VectorXd number_list(const TableReader& r, const std::string& key, int n) {
  const toml::node* node = r.node(key);
  const toml::array* a = node ? node->as_array() : nullptr;
  if (!a) throw InputError(r.field(key), "must be an array of " + std::to_string(n) + " numbers (one per mode)");
  if (static_cast<int>(a->size()) != n)
    throw InputError(r.field(key), "needs " + std::to_string(n) + " entries (galerkin.modes = " + std::to_string(n) + "), got " +
                                       std::to_string(a->size()));
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    const toml::node& e = *a->get(static_cast<std::size_t>(i));
    if (auto d = e.value_exact<double>()) v(i) = *d;
    else if (auto k = e.value_exact<int64_t>()) v(i) = static_cast<double>(*k);
    else throw InputError(r.field(key) + "[" + std::to_string(i) + "]", "must be a number, got " + TableReader::describe(e));
    require_finite(r.field(key) + "[" + std::to_string(i) + "]", v(i));
  }
  return v;
}

/// Static deflection shape under a point load at the output point, normalized to 1 there:
/// cantilever (3 S^2 - S^3)/2 (tip load), clamped-clamped 4 S^2 (3 - 4 S) for S <= 1/2
/// (central load, symmetric).
inline double static_shape(BeamSupport s, double S) {
  if (s == BeamSupport::Cantilever) return 0.5 * S * S * (3.0 - S);
  const double x = S <= 0.5 ? S : 1.0 - S;
  return 4.0 * x * x * (3.0 - 4.0 * x);
}

}  // namespace detail

/// Parses a Galerkin case from the TOML root (which has a [galerkin] table) and validates it,
/// including the motion over the analysis span.
inline GalerkinCase parse_galerkin_case(const toml::table& root, const std::string& source = "case") {
  (void)source;
  GalerkinCase c;
  const TableReader top(root, "", {"title", "description", "beam", "motion", "galerkin", "initial", "analysis"});
  c.title = top.string("title", std::string());
  c.description = top.string("description", std::string());
  {
    const TableReader b(*top.subtable("beam", true), "beam", {"E", "I", "rho", "A", "length"});
    c.beam.E = b.number("E");
    c.beam.I = b.number("I");
    c.beam.rho = b.number("rho");
    c.beam.A = b.number("A");
    require_positive("beam.E", c.beam.E);
    require_positive("beam.I", c.beam.I);
    require_positive("beam.rho", c.beam.rho);
    require_positive("beam.A", c.beam.A);
    if (b.has("length")) {
      c.length = b.number("length");
      require_positive("beam.length", *c.length);
    }
  }
  c.motion = parse_motion(*top.subtable("motion", true), "motion", MotionBeam{c.beam.E * c.beam.I, c.beam.rho * c.beam.A});
  {
    const TableReader g(*top.subtable("galerkin", true), "galerkin", {"support", "modes", "model", "gravity", "damping", "zeta"});
    c.options.support = g.choice("support", {"cantilever", "clamped-clamped"}, std::string("cantilever")) == "cantilever"
                            ? BeamSupport::Cantilever
                            : BeamSupport::ClampedClamped;
    c.options.modes = g.integer("modes", 4);
    if (c.options.modes < 1 || c.options.modes > 30)
      throw InputError("galerkin.modes", "must be in 1..30, got " + std::to_string(c.options.modes));
    c.options.model = g.choice("model", {"linear", "nonlinear"}, std::string("linear")) == "linear" ? GalerkinModel::Linear : GalerkinModel::Nonlinear;
    c.beam.g = g.number("gravity", 0.0);
    require_finite("galerkin.gravity", c.beam.g);
    const std::string d = g.choice("damping", {"none", "constant", "yuh-young"}, std::string("none"));
    c.options.damping.kind = d == "none" ? ModalDamping::Kind::None : d == "constant" ? ModalDamping::Kind::Constant : ModalDamping::Kind::YuhYoung;
    if (d == "constant") {
      const toml::node* z = g.node("zeta");
      const toml::array* za = z ? z->as_array() : nullptr;
      if (!za || za->empty()) throw InputError("galerkin.zeta", "is required with damping = \"constant\": a list of modal damping ratios (the last repeats)");
      if (static_cast<int>(za->size()) > c.options.modes)
        throw InputError("galerkin.zeta", "has " + std::to_string(za->size()) + " entries for " + std::to_string(c.options.modes) + " modes");
      for (std::size_t i = 0; i < za->size(); ++i) {
        const toml::node& e = *za->get(i);
        const std::string f = "galerkin.zeta[" + std::to_string(i) + "]";
        std::optional<double> v = e.value_exact<double>();
        if (!v) {
          if (auto k = e.value_exact<int64_t>()) v = static_cast<double>(*k);
          else throw InputError(f, "must be a number, got " + TableReader::describe(e));
        }
        require_non_negative(f, *v);
        c.options.damping.zeta.push_back(*v);
      }
    } else if (g.has("zeta")) {
      throw InputError("galerkin.zeta", "only applies with damping = \"constant\", got damping = \"" + d + "\"");
    }
  }
  {
    const TableReader a(*top.subtable("analysis", true), "analysis",
                        {"t_start", "t_end", "solver", "dt", "rtol", "atol", "rho_inf", "output_dt", "min_length"});
    auto& rs = c.run;
    rs.t_start = a.number("t_start", 0.0);
    rs.t_end = a.number("t_end");
    require_finite("analysis.t_start", rs.t_start);
    require_finite("analysis.t_end", rs.t_end);
    if (!(rs.t_end > rs.t_start))
      throw InputError("analysis.t_end", "must be greater than t_start = " + slidebeam::detail::format_value(rs.t_start) + ", got " +
                                             slidebeam::detail::format_value(rs.t_end));
    const std::string s = a.choice("solver", {"rk45", "newmark", "generalized-alpha"}, std::string("rk45"));
    rs.solver = s == "rk45" ? GalerkinSolver::RungeKutta : s == "newmark" ? GalerkinSolver::Newmark : GalerkinSolver::GeneralizedAlpha;
    rs.output_dt = a.number("output_dt", 0.0);
    require_non_negative("analysis.output_dt", rs.output_dt);
    if (rs.solver == GalerkinSolver::RungeKutta) {
      if (a.has("rho_inf")) throw InputError("analysis.rho_inf", "only applies to solver = \"generalized-alpha\"");
      rs.rtol = a.number("rtol", rs.rtol);
      rs.atol = a.number("atol", rs.atol);
      require_relative_tolerance("analysis.rtol", rs.rtol);
      require_positive("analysis.atol", rs.atol);
      c.h_max = a.number("dt", 0.0);
      require_non_negative("analysis.dt", c.h_max);
    } else {
      for (const char* k : {"rtol", "atol"})
        if (a.has(k)) throw InputError(a.field(k), "only applies to solver = \"rk45\" (the fixed-step solvers take dt)");
      if (rs.solver == GalerkinSolver::Newmark && a.has("rho_inf"))
        throw InputError("analysis.rho_inf", "only applies to solver = \"generalized-alpha\"");
      rs.dt = a.number("dt");
      require_positive("analysis.dt", rs.dt);
      if ((rs.t_end - rs.t_start) / rs.dt > 1e9) throw InputError("analysis.dt", "more than 1e9 steps to reach t_end: increase dt");
      rs.rho_inf = a.number("rho_inf", 1.0);
      if (!(rs.rho_inf >= 0.0 && rs.rho_inf <= 1.0))
        throw InputError("analysis.rho_inf", "must be in [0, 1], got " + slidebeam::detail::format_value(rs.rho_inf));
      if (rs.output_dt > 0.0) {
        const double k = rs.output_dt / rs.dt;
        if (k < 1.0 - 1e-9 || std::abs(k - std::round(k)) > 1e-6 * k)
          throw InputError("analysis.output_dt", "must be a whole multiple of dt = " + slidebeam::detail::format_value(rs.dt) + ", got " +
                                                     slidebeam::detail::format_value(rs.output_dt));
      }
    }
    c.options.t_ref = rs.t_start;  // L0 = L(t_start) is the length scale of (4.1.24)
    double L_start = 1.0;          // the parabolic law at t_start <= 0 is rejected by validate_motion below
    if (c.motion.motion.kind() != AxialMotion::Kind::Parabolic || rs.t_start > 0.0) {
      L_start = c.motion.motion.L(rs.t_start);
      if (!std::isfinite(L_start) || !(L_start > 0.0))
        throw InputError("motion", "the free length at t_start = " + slidebeam::detail::format_value(rs.t_start) + " s is L = " +
                                       slidebeam::detail::format_value(L_start) + " m; it must be > 0");
    }
    c.min_length = a.number("min_length", 1e-3 * L_start);
    require_positive("analysis.min_length", c.min_length);
    validate_motion(c.motion, rs.t_start, rs.t_end, c.min_length, c.length);
  }
  {
    const TableReader ini(*top.subtable("initial", true), "initial", {"q0", "qdot0", "tip_deflection", "shape"});
    const int n = c.options.modes;
    c.modal_initial = !ini.has("tip_deflection");
    if (c.modal_initial) {
      if (ini.has("shape")) throw InputError("initial.shape", "only applies with initial.tip_deflection");
      if (!ini.has("q0") && !ini.has("qdot0"))
        throw InputError("initial", "give q0 and/or qdot0 (modal), or tip_deflection: the model has no load, so a zero state stays zero");
      c.q0 = ini.has("q0") ? detail::number_list(ini, "q0", n) : Eigen::VectorXd::Zero(n);
      c.qdot0 = ini.has("qdot0") ? detail::number_list(ini, "qdot0", n) : Eigen::VectorXd::Zero(n);
    } else {
      if (ini.has("q0") || ini.has("qdot0"))
        throw InputError("initial.tip_deflection", "give either tip_deflection (the beam starts at rest in a deflected shape) or q0/qdot0, not both");
      c.tip_deflection = ini.number("tip_deflection");
      require_finite("initial.tip_deflection", c.tip_deflection);
      c.shape = ini.choice("shape", {"static", "mode1"}, std::string("static"));
    }
  }
  return c;
}

inline std::vector<std::string> galerkin_columns(const GalerkinCase& c) {
  std::vector<std::string> cols = {"t", "L", "tip_deflection", "energy"};
  for (int i = 1; i <= c.options.modes; ++i) cols.push_back("q" + std::to_string(i));
  return cols;
}

/// Modal initial state (q0, dq/dtau) of `c` for `beam`. A tip deflection d sets
/// eta(S) = (d / L0) f(S) with f the shape normalized to 1 at the output point, projected
/// on the orthonormal modes (q_i = int_0^1 eta phi_i dS) and rescaled so that the model's
/// own tip deflection L0 sum phi_i(1) q_i equals d exactly; dq/dtau = 0.
inline void galerkin_initial_state(const GalerkinCase& c, const GalerkinSlidingBeam& beam, Eigen::VectorXd& q0, Eigen::VectorXd& qd0) {
  const int n = c.options.modes;
  if (c.modal_initial) {
    q0 = c.q0;
    qd0 = c.qdot0 / beam.time_scale();  // dq/dtau = (dq/dt) / (dtau/dt)
    return;
  }
  const BeamSupport sup = c.options.support;
  const BeamModes modes(sup, n);
  const double S_out = sup == BeamSupport::Cantilever ? 1.0 : 0.5;
  q0 = Eigen::VectorXd::Zero(n);
  if (c.shape == "mode1") {
    q0(0) = 1.0;
  } else {
    Eigen::VectorXd x, w;
    gauss_legendre(12, x, w);
    const int panels = 32;  // even: the clamped-clamped shape's kink at S = 1/2 is a panel edge
    for (int p = 0; p < panels; ++p)
      for (Eigen::Index k = 0; k < x.size(); ++k) {
        const double S = (p + 0.5 * (x(k) + 1.0)) / panels, f = detail::static_shape(sup, S) * w(k) * 0.5 / panels;
        for (int i = 0; i < n; ++i) q0(i) += f * modes.value(i, 0, S);
      }
  }
  double at_out = 0.0;
  for (int i = 0; i < n; ++i) at_out += modes.value(i, 0, S_out) * q0(i);
  if (at_out == 0.0) throw InputError("initial.shape", "the shape has no deflection at the output point with these modes");
  q0 *= c.tip_deflection / (beam.L0() * at_out);
  qd0 = Eigen::VectorXd::Zero(n);
}

namespace detail {
struct GalerkinCancelled {};
}  // namespace detail

/// Runs a Galerkin case, handing every recorded row to `on_row` as it is computed (the
/// CLI writes it to the CSV at once). Ctrl-C (slidebeam::request_cancel) stops the run at
/// the next step or stage, keeping the rows written so far.
inline GalerkinRunStatus run_galerkin_case(const GalerkinCase& c, ResultTable& table,
                                           const std::function<void(const std::vector<std::string>&)>& on_header,
                                           const std::function<void(const std::vector<double>&)>& on_row) {
  table.columns = galerkin_columns(c);
  if (on_header) on_header(table.columns);
  GalerkinSlidingBeam beam(c.beam, c.motion.motion, c.options);
  Eigen::VectorXd q0, qd0;
  galerkin_initial_state(c, beam, q0, qd0);
  const int n = c.options.modes;
  const GalerkinRunSettings& rs = c.run;
  GalerkinRunStatus st;
  double t_last = rs.t_start;
  std::vector<double> row(4 + static_cast<std::size_t>(n));
  auto record = [&](double tau, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const double t = beam.time(tau);
    row[0] = t;
    row[1] = beam.motion().at(t).L;
    row[2] = beam.tip_deflection(q);
    row[3] = beam.energy(tau, q, qd);
    for (int i = 0; i < n; ++i) row[4 + i] = q(i);
    table.add(row);
    if (on_row) on_row(row);
    t_last = t;
  };
  auto interrupted = [&]() {
    std::ostringstream os;
    os.precision(10);
    os << "Galerkin run interrupted; results up to t = " << t_last << " s kept";
    st.interrupted = true;
    st.message = os.str();
    return st;
  };
  const double cs = beam.time_scale();  // dtau/dt (4.1.24)
  if (rs.solver == GalerkinSolver::RungeKutta) {
    RungeKuttaSettings s;
    s.t_start = cs * rs.t_start;
    s.t_end = cs * rs.t_end;
    s.output_dt = cs * rs.output_dt;
    s.rtol = rs.rtol;
    s.atol = rs.atol;
    s.h_max = cs * c.h_max;
    SecondOrderODE ode(beam);
    Eigen::VectorXd y(2 * n);
    y << q0, qd0;
    try {
      const auto rep = dormand_prince(
          [&](double t, const Eigen::VectorXd& yy, Eigen::VectorXd& dy) {
            if (cancel_requested()) throw detail::GalerkinCancelled{};  // the RK core does not poll; unwind from a stage
            ode(t, yy, dy);
          },
          y, s, [&](double tau, const Eigen::VectorXd& yy) { record(tau, yy.head(n), yy.tail(n)); });
      st.completed = rep.completed;
      st.message = rep.message;
      if (!rep.completed) {
        // The RK core reports tau (4.1.24): name the physical time of the last kept row too.
        std::ostringstream os;
        os.precision(10);
        os << "Galerkin run stopped; results up to t = " << t_last << " s kept (integrator, in the nondimensional time tau = " << cs
           << " t: " << rep.message << ")";
        st.message = os.str();
      }
    } catch (const detail::GalerkinCancelled&) {
      return interrupted();
    }
    return st;
  }
  TimeIntegrationSettings s;
  s.scheme = rs.solver == GalerkinSolver::Newmark ? TimeScheme::Newmark : TimeScheme::GeneralizedAlpha;
  s.rho_inf = rs.rho_inf;
  s.dt = cs * rs.dt;
  s.t_start = cs * rs.t_start;
  s.t_end = cs * rs.t_end;
  s.record_every = rs.output_dt > 0.0 ? std::max(1, static_cast<int>(std::lround(rs.output_dt / rs.dt))) : 1;
  s.store_states = false;
  s.newton.residual_tolerance = 1e-10;  // as run_galerkin (modal/galerkin_run.hpp)
  TimeIntegrator ti(beam, s);
  const auto res = ti.run(q0, qd0, [&](const DynamicState& d) { record(d.t, d.u, d.v); });
  st.completed = res.completed;
  st.interrupted = res.interrupted;
  if (!res.completed) {
    // The integrator ran in tau (4.1.24): report the physical time of the last kept row.
    std::ostringstream os;
    os.precision(10);
    os << "Galerkin run " << (res.interrupted ? "interrupted" : "stopped") << "; results up to t = " << t_last
       << " s kept (integrator, in the nondimensional time tau = " << cs << " t: " << res.message << ")";
    st.message = os.str();
  } else {
    st.message = res.message;
  }
  return st;
}

}  // namespace slidebeam::io
