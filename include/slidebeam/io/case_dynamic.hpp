#pragma once
// Case-file pieces for dynamic analyses: load histories, the time integrator settings,
// mass model, damping, gravity, point masses, springs, trusses and initial conditions.
#include <string>
#include <vector>

#include "slidebeam/fem/load_history.hpp"
#include "slidebeam/frame/model.hpp"
#include "slidebeam/io/ida_backend.hpp"
#include "slidebeam/io/newton_keys.hpp"
#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/solvers/adaptive_time_integration.hpp"
#include "slidebeam/solvers/balance_check.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam::io {

struct PointMassCase { int node = 0; double mass = 0, rotary_inertia = 0; };
struct SpringCase { int node = 0, dof = 0; double stiffness = 0, damping = 0; };
struct TrussCase { int node1 = 0, node2 = 0; double E = 0, A = 0, rho = 0; bool lumped = false; };
struct InitialValue { int node = 0, dof = 0; double value = 0; };

struct DynamicCase {
  TimeIntegrationSettings settings;
  IdaCaseSettings ida;
  AdaptiveStepSettings adaptive;  ///< [analysis] adaptive, rtol, atol, dt_min, dt_max
  BalanceCheckSettings balance;  ///< [analysis] balance_check, balance_tolerance
  BeamMassModel mass_model = BeamMassModel::Corotational;
  bool rotary_inertia = false;
  double rayleigh_alpha = 0, rayleigh_beta = 0;
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();
  LoadHistory gravity_history{};
  std::vector<PointMassCase> point_masses;
  std::vector<SpringCase> springs;
  std::vector<TrussCase> trusses;
  std::vector<InitialValue> initial_displacement, initial_velocity;
};

/// Reads `history = "..."` and its parameters from a load or gravity table.
inline LoadHistory read_history(const TableReader& r, const std::string& default_kind) {
  std::vector<std::string> names;
  for (const auto& [n, k] : history_names()) names.push_back(n);
  const std::string kind = r.choice("history", names, default_kind);
  LoadHistory h;
  for (const auto& [n, k] : history_names())
    if (n == kind) h.kind = k;
  h.t1 = r.number("t1", 0.0);
  h.t2 = r.number("t2", 0.0);
  if (h.kind == HistoryKind::Table) {
    for (const char* key : {"times", "values"}) {
      const toml::node* n = r.node(key);
      const toml::array* a = n ? n->as_array() : nullptr;
      if (!a) throw InputError(r.field(key), "is required for history = \"table\" (an array of numbers)");
      for (const auto& e : *a) {
        auto v = e.value<double>();
        if (!v) throw InputError(r.field(key), "entries must be numbers");
        (std::string(key) == "times" ? h.times : h.values).push_back(*v);
      }
    }
  }
  h.validate(r.field("history"));
  return h;
}

/// The [analysis] time-integration keys. With `ida` given, integrator = "ida" and its keys
/// rtol, atol, max_order, max_steps are accepted (the Newmark/generalized-alpha keys are then ignored).
/// With `adaptive` given, adaptive = true|false (default false) and, with it, rtol, atol,
/// dt_min, dt_max (solvers/adaptive_time_integration.hpp; dt is then the initial step).
/// [analysis] balance_check = "stop" (default) | "warn" | "off", balance_tolerance (energy
/// created, fraction of the energy scale; default 0.05), reach_tolerance (sliding runs).
inline void read_balance_check(const TableReader& a, BalanceCheckSettings& b, bool reach) {
  const std::string action = a.choice("balance_check", {"stop", "warn", "off"}, std::string("stop"));
  b.action = action == "stop" ? BalanceAction::Stop : action == "warn" ? BalanceAction::Warn : BalanceAction::Off;
  b.energy_tolerance = a.number("balance_tolerance", b.energy_tolerance);
  require_positive(a.field("balance_tolerance"), b.energy_tolerance);
  if (reach) {
    b.reach_tolerance = a.number("reach_tolerance", b.reach_tolerance);
    require_positive(a.field("reach_tolerance"), b.reach_tolerance);
  }
}

inline void read_dynamic_analysis(const TableReader& a, TimeIntegrationSettings& s, IdaCaseSettings* ida = nullptr,
                                  AdaptiveStepSettings* adaptive = nullptr) {
  std::vector<std::string> schemes = {"newmark", "generalized-alpha", "energy-conserving"};
  if (ida) schemes.push_back("ida");
  const std::string integrator = a.choice("integrator", schemes, std::string("newmark"));
  s.scheme = integrator == "generalized-alpha"   ? TimeScheme::GeneralizedAlpha
             : integrator == "energy-conserving" ? TimeScheme::EnergyConserving
                                                 : TimeScheme::Newmark;
  if (ida) {
    ida->enabled = integrator == "ida";
    if (ida->enabled && !case_ida_available())
      throw InputError(a.field("integrator"), "'ida' (SUNDIALS IDA) was requested, but this build has no SUNDIALS IDA: install SUNDIALS >= 6 "
                                              "(Debian: libsundials-dev) and reconfigure (docs/ida.md), or use \"newmark\" or \"generalized-alpha\"");
  }
  const bool adapt = adaptive && a.boolean("adaptive", false);
  if (adaptive) {
    adaptive->enabled = adapt;
    if (adapt && ida && ida->enabled)
      throw InputError(a.field("adaptive"), "applies to integrator = \"newmark\" and \"generalized-alpha\" (\"ida\" chooses its steps itself)");
    if (adapt && s.scheme == TimeScheme::EnergyConserving)
      throw InputError(a.field("adaptive"), "is available for integrator = \"newmark\" and \"generalized-alpha\" only so far, not \"energy-conserving\"");
    for (const char* k : {"dt_min", "dt_max"})
      if (a.has(k) && !adapt) throw InputError(a.field(k), "applies to analysis.adaptive = true only");
    if (adapt) {
      adaptive->rtol = a.number("rtol", adaptive->rtol);
      adaptive->atol = a.number("atol", adaptive->atol);
      adaptive->dt_min = a.number("dt_min", 0.0);
      adaptive->dt_max = a.number("dt_max", 0.0);
      require_relative_tolerance(a.field("rtol"), adaptive->rtol);
      require_positive(a.field("atol"), adaptive->atol);
      for (const char* k : {"dt_min", "dt_max"})
        if (a.has(k)) require_positive(a.field(k), a.number(k));
    }
  }
  if (ida) {
    for (const char* k : {"rtol", "atol"})
      if (a.has(k) && !ida->enabled && !adapt)
        throw InputError(a.field(k), adaptive ? "applies to integrator = \"ida\" only (or with analysis.adaptive = true)"
                                              : "applies to integrator = \"ida\" only");
    for (const char* k : {"max_order", "max_steps"})
      if (a.has(k) && !ida->enabled) throw InputError(a.field(k), "applies to integrator = \"ida\" only");
    if (ida->enabled) {
      ida->rtol = a.number("rtol", ida->rtol);
      ida->atol = a.number("atol", ida->atol);
    }
    ida->max_order = a.integer("max_order", ida->max_order);
    ida->max_steps = a.integer("max_steps", static_cast<int>(ida->max_steps));
    if (ida->max_steps < 1) throw InputError(a.field("max_steps"), "must be >= 1, got " + std::to_string(ida->max_steps));
    require_relative_tolerance(a.field("rtol"), ida->rtol);
    require_positive(a.field("atol"), ida->atol);
    if (ida->max_order < 1 || ida->max_order > 5)
      throw InputError(a.field("max_order"), "must be in 1..5 (BDF order), got " + std::to_string(ida->max_order));
  }
  s.dt = a.number("dt");
  s.t_end = a.number("t_end");
  s.beta = a.number("beta", 0.25);
  s.gamma = a.number("gamma", 0.5);
  s.rho_inf = a.number("rho_inf", 1.0);
  s.newton.method = read_newton_method(a);
  s.newton.energy_tolerance = a.number("energy_tolerance", s.newton.energy_tolerance);
  s.newton.absolute_energy_tolerance = a.number("absolute_energy_tolerance", 0.0);
  s.newton.energy_residual = read_energy_residual(a);
  require_non_negative("analysis.absolute_energy_tolerance", s.newton.absolute_energy_tolerance);
  s.newton.residual_tolerance = a.number("residual_tolerance", s.newton.residual_tolerance);
  require_positive("analysis.energy_tolerance", s.newton.energy_tolerance);
  require_positive("analysis.residual_tolerance", s.newton.residual_tolerance);
  s.newton.max_iterations = a.integer("max_iterations", s.newton.method == NewtonMethod::Full ? 30 : 1000);
  if (s.newton.max_iterations < 1) throw InputError("analysis.max_iterations", "must be >= 1, got " + std::to_string(s.newton.max_iterations));
  s.max_cutbacks = a.integer("max_cutbacks", 4);
  validate(s);
  if (adapt) {
    AdaptiveStepSettings check = *adaptive;
    check.output_every = 1;  // [output] every is read later; dt_max only needs >= dt here
    if (check.dt_max == 0.0) check.dt_max = s.dt;
    resolve_adaptive(check, s);
  }
}

}  // namespace slidebeam::io
