#pragma once
// The [motion] table of a case file: a prescribed axial motion L(t) (fem/axial_motion.hpp)
// by name and parameters, shared by every sliding-beam model (Galerkin modal, finite element).
//   kind = "quadratic"    L0, V0 = 0, A0 = 0           (4.1.32)/(6.1.2)
//          "repositional" L0, c0, t0                   (4.1.33)/(6.1.3)
//          "perturbed"    L0, eps, omega_hat | omega_hat_over_omega1, V0 = 0,  (4.1.34)/(6.1.4)
//                         omega = "fixed" (default) | "instantaneous"
//          "parabolic"    alpha                        (6.1.5), singular at t = 0
//          "periodic"     L0, a, omega | omega_ratio   (6.5.1)
//          "constant"     L0                           (V = 0)
//          "point-to-point" L0, L1, duration, t0 = 0   L0 -> L1 along the septic smooth step, bounded jerk
//          "table"        times, lengths (arrays)     the not-a-knot cubic spline through the points
// omega_ratio is the abscissa of section 6.5, sqrt(omega / (2 omega1_bar)), and
// omega_hat_over_omega1 the factor of "omega_hat = 11 omega_1" (4.1.4.3); both refer to the
// first cantilever frequency at L0, omega1 = beta1^2 sqrt(EI / (rho A L0^4)) (4.1.31), so
// they need the beam's EI and rho A. omega = "instantaneous" (perturbed law only, with
// omega_hat_over_omega1 = k) reads the text's "omega_hat = 11 omega_1, omega_1 the
// instantaneous fundamental natural frequency" (4.1.4.3, 4.2.3.1, 6.1.3): omega_hat(t) =
// k omega_1(L0 + V0 t), its phase integrated (AxialMotion::perturbed_instantaneous); "fixed"
// keeps omega_hat = k omega_1(L0) for all t.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/base/error.hpp"
#include "slidebeam/io/toml_reader.hpp"
#include "slidebeam/modal/beam_modes.hpp"
#include "slidebeam/fem/axial_motion.hpp"

namespace slidebeam::io {

/// Bending stiffness and mass per length, for the motion parameters given relative to omega1.
struct MotionBeam {
  double EI = 0.0;    ///< [N m^2]
  double rhoA = 0.0;  ///< [kg/m]
};

/// First natural frequency of a clamped-free beam of length L: beta1^2 sqrt(EI/(rho A L^4)) [rad/s].
inline double first_cantilever_frequency(double L, const MotionBeam& b) {
  const double beta1 = beam_eigenvalue(BeamSupport::Cantilever, 1);  // root of (4.1.31)
  return beta1 * beta1 * std::sqrt(b.EI / b.rhoA) / (L * L);
}

struct MotionSpec {
  std::string kind = "constant";
  AxialMotion motion = AxialMotion::constant(1.0);
};

namespace detail {

struct MotionKind {
  const char* name;
  std::vector<std::string> keys;  ///< allowed keys besides "kind"
};

inline const std::vector<MotionKind>& motion_kinds() {
  static const std::vector<MotionKind> kinds = {
      {"quadratic", {"L0", "V0", "A0"}},
      {"repositional", {"L0", "c0", "t0"}},
      {"perturbed", {"L0", "eps", "omega_hat", "omega_hat_over_omega1", "V0", "omega"}},
      {"parabolic", {"alpha"}},
      {"periodic", {"L0", "a", "omega", "omega_ratio"}},
      {"constant", {"L0"}},
      {"point-to-point", {"L0", "L1", "duration", "t0"}},
      {"table", {"times", "lengths"}},
  };
  return kinds;
}

/// Exactly one of two alternative keys (e.g. omega / omega_ratio).
inline const char* one_of(const TableReader& r, const char* a, const char* b) {
  if (r.has(a) == r.has(b))
    throw InputError(r.field(a), std::string(r.has(a) ? "give either " : "is required: give ") + a + " or " + b + (r.has(a) ? ", not both" : ""));
  return r.has(a) ? a : b;
}

inline const MotionBeam& need_beam(const TableReader& r, const char* key, const std::optional<MotionBeam>& beam) {
  if (!beam || !(beam->EI > 0.0) || !(beam->rhoA > 0.0))
    throw InputError(r.field(key), "is relative to the first cantilever frequency at L0 and needs the beam's EI and rho A, which this model does not give");
  return *beam;
}

}  // namespace detail

/// Parses the table `t` (dotted path `path` in errors). `beam` is needed only by
/// omega_ratio and omega_hat_over_omega1.
inline MotionSpec parse_motion(const toml::table& t, const std::string& path = "motion",
                               const std::optional<MotionBeam>& beam = std::nullopt) {
  const auto& kinds = detail::motion_kinds();
  std::vector<std::string> names, every_key;
  for (const auto& k : kinds) {
    names.emplace_back(k.name);
    for (const auto& key : k.keys)
      if (std::find(every_key.begin(), every_key.end(), key) == every_key.end()) every_key.push_back(key);
  }
  const std::string kfield = path + ".kind";
  const toml::node* kn = t.get("kind");
  if (!kn) {
    for (const auto& [key, node] : t) {  // a misspelt kind: name it rather than report kind missing
      (void)node;
      const std::string k(key.str());
      const std::string dym = did_you_mean(k, {"kind"});
      if (!dym.empty() && std::find(every_key.begin(), every_key.end(), k) == every_key.end())
        throw InputError(path + "." + k, "unknown key" + dym + "; kind is required: one of " + join(names));
    }
    throw InputError(kfield, "is required: one of " + join(names));
  }
  const auto ks = kn->value_exact<std::string>();
  if (!ks) throw InputError(kfield, "must be a string, got " + TableReader::describe(*kn));
  std::string kind;
  for (char ch : *ks) kind += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const detail::MotionKind* mk = nullptr;
  for (const auto& k : kinds)
    if (kind == k.name) mk = &k;
  if (!mk) throw InputError(kfield, "'" + *ks + "' is not allowed" + did_you_mean(kind, names) + "; choose one of " + join(names));
  std::vector<std::string> allowed = {"kind"};
  allowed.insert(allowed.end(), mk->keys.begin(), mk->keys.end());
  // A parameter of another law gets a precise message rather than "unknown key".
  for (const auto& [key, node] : t) {
    (void)node;
    const std::string k(key.str());
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end() &&
        std::find(every_key.begin(), every_key.end(), k) != every_key.end())
      throw InputError(path + "." + k, "does not apply to kind = \"" + kind + "\"; allowed here: " + join(allowed));
  }
  const TableReader r(t, path, allowed);
  auto positive = [&](const char* key) {
    const double v = r.number(key);
    require_positive(r.field(key), v);
    return v;
  };
  auto finite = [&](const char* key, double fallback) {
    const double v = r.number(key, fallback);
    require_finite(r.field(key), v);
    return v;
  };
  auto non_negative = [&](const char* key) {
    const double v = r.number(key);
    require_non_negative(r.field(key), v);
    return v;
  };
  MotionSpec m;
  m.kind = kind;
  if (kind == "quadratic") {
    const double L0 = positive("L0");
    m.motion = AxialMotion::quadratic(L0, finite("V0", 0.0), finite("A0", 0.0));
  } else if (kind == "repositional") {
    const double L0 = positive("L0");
    const double c0 = r.number("c0");
    require_finite(r.field("c0"), c0);
    m.motion = AxialMotion::repositional(L0, c0, positive("t0"));
  } else if (kind == "perturbed") {
    const double L0 = positive("L0");
    const double eps = r.number("eps");
    require_finite(r.field("eps"), eps);
    // omega (a string here; the periodic law's omega is a number): how omega_hat follows L
    if (r.has("omega") && !t.get("omega")->is_string())
      throw InputError(r.field("omega"), "for kind = \"perturbed\" is \"fixed\" or \"instantaneous\" (how omega_hat follows the "
                                         "length; its value is omega_hat or omega_hat_over_omega1), got " +
                                             TableReader::describe(*t.get("omega")));
    const std::string mode = r.choice("omega", {"fixed", "instantaneous"}, std::string("fixed"));
    const char* wk = detail::one_of(r, "omega_hat", "omega_hat_over_omega1");
    double w = non_negative(wk);
    const double V0 = finite("V0", 0.0);
    if (mode == "instantaneous") {
      if (std::string(wk) != "omega_hat_over_omega1")
        throw InputError(r.field("omega_hat"), "omega = \"instantaneous\" makes omega_hat = k omega_1(L0 + V0 t): give the factor k "
                                               "as omega_hat_over_omega1, not a fixed omega_hat");
      // omega_1(L) = beta_1^2 sqrt(EI / rho A) / L^2 (4.1.31): omega_hat = K / Lbar^2 with K = k omega_1(L0) L0^2
      const double K = w * first_cantilever_frequency(L0, detail::need_beam(r, wk, beam)) * L0 * L0;
      m.motion = AxialMotion::perturbed_instantaneous(L0, eps, K, V0);
    } else {
      if (std::string(wk) == "omega_hat_over_omega1") w *= first_cantilever_frequency(L0, detail::need_beam(r, wk, beam));
      m.motion = AxialMotion::perturbed(L0, eps, w, V0);
    }
  } else if (kind == "parabolic") {
    m.motion = AxialMotion::parabolic(positive("alpha"));
  } else if (kind == "periodic") {
    const double L0 = positive("L0");
    const double a = r.number("a");
    if (!std::isfinite(a) || !(std::abs(a) < 1.0))
      throw InputError(r.field("a"), "must satisfy |a| < 1 (L = L0 (1 - a cos omega t) would reach zero), got " + slidebeam::detail::format_value(a));
    const char* wk = detail::one_of(r, "omega", "omega_ratio");
    double w = non_negative(wk);
    // omega_ratio = sqrt(omega / (2 omega1_bar)) (section 6.5)  =>  omega = 2 omega1_bar ratio^2
    if (std::string(wk) == "omega_ratio") w = 2.0 * first_cantilever_frequency(L0, detail::need_beam(r, wk, beam)) * w * w;
    m.motion = AxialMotion::periodic(L0, a, w);
  } else if (kind == "point-to-point") {
    const double L0 = positive("L0");
    m.motion = AxialMotion::point_to_point(L0, positive("L1"), positive("duration"), finite("t0", 0.0));
  } else if (kind == "table") {
    std::vector<double> columns[2];
    const char* keys[2] = {"times", "lengths"};
    for (int c = 0; c < 2; ++c) {
      const toml::node* n = r.node(keys[c]);
      const toml::array* a = n ? n->as_array() : nullptr;
      if (!a) throw InputError(r.field(keys[c]), "is required for kind = \"table\" (an array of numbers)");
      for (std::size_t i = 0; i < a->size(); ++i) {
        const auto v = a->get(i)->value<double>();
        if (!v) throw InputError(r.field(keys[c]) + "[" + std::to_string(i) + "]", "must be a number, got " + TableReader::describe(*a->get(i)));
        columns[c].push_back(*v);
      }
    }
    for (std::size_t i = 0; i < columns[1].size(); ++i)
      if (!(columns[1][i] > 0.0))
        throw InputError(r.field("lengths") + "[" + std::to_string(i) + "]", "must be > 0 (a free length), got " +
                                                                          slidebeam::detail::format_value(columns[1][i]));
    try {
      m.motion = AxialMotion::table(std::move(columns[0]), std::move(columns[1]));
    } catch (const InputError& e) {  // the spline's own message, under the case's field
      std::string msg = e.what();
      const std::string prefix = e.field() + ": ";
      if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
      throw InputError(r.field("times"), msg);
    }
  } else {  // constant
    m.motion = AxialMotion::constant(positive("L0"));
  }
  return m;
}

/// Checks that the free length stays in [L_min, L_max] over [t_start, t_end] (L_max: the
/// beam's total length, if it has one). The error names the first time of violation; the
/// parabolic law (6.1.5) additionally needs t_start > 0 (its velocity is infinite at t = 0).
inline void validate_motion(const MotionSpec& m, double t_start, double t_end, double L_min,
                            std::optional<double> L_max = std::nullopt, const std::string& path = "motion") {
  require_finite("analysis.t_start", t_start);
  require_finite("analysis.t_end", t_end);
  if (!(t_end > t_start))
    throw InputError("analysis.t_end", "must be greater than t_start = " + slidebeam::detail::format_value(t_start) + ", got " +
                                           slidebeam::detail::format_value(t_end));
  require_positive(path + ".L_min", L_min);
  if (L_max && !(*L_max > L_min))
    throw InputError(path + ".L_max", "the beam's total length must exceed the minimum free length " + slidebeam::detail::format_value(L_min) +
                                          ", got " + slidebeam::detail::format_value(*L_max));
  if (m.motion.kind() == AxialMotion::Kind::Parabolic && !(t_start > 0.0))
    throw InputError("analysis.t_start", "must be > 0 for kind = \"parabolic\": L = alpha sqrt(t) (6.1.5) has an infinite velocity at t = 0 "
                                         "(start at some t_start > 0, where L = alpha sqrt(t_start)), got " + slidebeam::detail::format_value(t_start));
  if (const auto [first, last] = m.motion.table_span(); t_start < first || t_end > last)
    throw InputError(path + ".times", "must cover the analysis span [" + slidebeam::detail::format_value(t_start) + ", " +
                                          slidebeam::detail::format_value(t_end) + "] s (a table is not extrapolated), the table runs from " +
                                          slidebeam::detail::format_value(first) + " to " + slidebeam::detail::format_value(last) + " s");
  try {
    m.motion.check_bounds(t_start, t_end, L_min, L_max ? *L_max : std::numeric_limits<double>::infinity());
  } catch (const InputError& e) {
    std::string msg = e.what();
    const std::string prefix = e.field() + ": ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    throw InputError(path, msg);
  }
}

}  // namespace slidebeam::io
