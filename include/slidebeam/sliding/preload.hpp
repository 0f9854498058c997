#pragma once
// The static start of a sliding run (section 6.3: "the static deflection released at
// t = 0"): equilibrium at t0 with the motion frozen under a tip load, and the secant search
// for the transverse tip load that gives a requested tip deflection.
#include <Eigen/Core>
#include <cmath>
#include <functional>

#include "slidebeam/base/error.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/solvers/static_analysis.hpp"

namespace slidebeam {

namespace detail {

/// The sliding system frozen at t0 with a load factor on an extra tip load (statics).
template <class E>
class SlidingPreload : public ResidualSystem {
 public:
  SlidingPreload(SlidingBeamSystem<E>& s, double t0, const SlidingTipLoad& load) : s_(s), t0_(t0), load_(load) {
    const auto& d = s.dofs();
    for (int k = 0; k < 3; ++k) eq_[k] = d.equation(d.index(s.elements(), k));
  }
  int size() const override { return s_.size(); }
  bool symmetric() const override { return true; }
  Matrix make_jacobian() const override { return s_.make_jacobian(); }
  void evaluate(double lambda, const Vector& u, const Vector& v, const Vector& a, bool, const JacobianCoefficients& c,
                Vector* R, Matrix* J) override {
    s_.evaluate(t0_, u, v, a, false, c, R, J);
    // The moment's generalized force M dtheta/ddof3 (sliding_beam_system.hpp), with its tangent.
    Eigen::Vector2d dth(1.0, 0.0);
    if (eq_[2] >= 0 && load_.moment != 0.0)
      dth = E::rotation_derivatives(SlidingElementMotion::at(s_.motion().at(t0_), s_.elements(), s_.elements()), u[eq_[2]]);
    if (J && c.K != 0.0 && eq_[2] >= 0 && dth[1] != 0.0) J->coeffRef(eq_[2], eq_[2]) -= c.K * lambda * load_.moment * dth[1];
    if (R) {
      const double P[3] = {load_.f1, load_.f2, load_.moment * dth[0]};
      for (int k = 0; k < 3; ++k)
        if (eq_[k] >= 0) (*R)[eq_[k]] -= lambda * P[k];
    }
  }
  double scale() const { return std::sqrt(load_.f1 * load_.f1 + load_.f2 * load_.f2 + load_.moment * load_.moment); }

 private:
  SlidingBeamSystem<E>& s_;
  double t0_;
  SlidingTipLoad load_;
  int eq_[3] = {-1, -1, -1};
};

}  // namespace detail

/// Static equilibrium at t0 (the motion frozen, no inertia) under the tip load `load`
/// applied in `increments` equal steps: the "static deflection released at t = 0" of 6.3.
template <class E>
Eigen::VectorXd static_preload_state(SlidingBeamSystem<E>& sys, double t0, const SlidingTipLoad& load, int increments,
                                     const NewtonSettings& newton) {
  detail::SlidingPreload<E> pre(sys, t0, load);
  StaticSettings ss;
  ss.increments = increments;
  ss.newton = newton;
  ss.max_cutbacks = 8;
  const double scale = pre.scale();
  const StaticResult sr = solve_static(pre, ss, {}, [&](double l) { return std::abs(l) * scale; });
  if (!sr.completed) throw AnalysisError("initial static deflection under the tip preload did not converge: " + sr.message);
  return sr.steps.back().u;
}

/// The transverse tip load f2 whose static deflection at t0 is `target`, and that state.
struct TipPreload {
  double f2 = 0.0;
  Eigen::VectorXd state;   ///< free-DOF static state under f2 (what static_preload_state gives)
  double tip_theta = 0.0;  ///< its tip rotation [rad]
};

/// Secant iteration on f2, from the linear cantilever's P L^3 / (3 EI), until the tip
/// deflection is within rel_tol |target|. `make_system` builds a fresh system for each
/// trial (the static solve commits states into it). Throws AnalysisError naming
/// `field` when no load is found, or when the solution loops (tip rotation past pi: on
/// the physical branch a transverse tip load turns the tip by less than pi/2; a looped
/// mesh was seen for d > ~0.9 L with 8 elements).
template <class E>
TipPreload find_tip_preload(const std::function<SlidingBeamSystem<E>()>& make_system, double t0, double target, int increments,
                            const NewtonSettings& newton, double rel_tol = 1e-10, const std::string& field = "initial.tip_deflection") {
  TipPreload best;
  const double L0 = make_system().motion().at(t0).L;
  auto deflection = [&](double f2) {
    if (!std::isfinite(f2))
      throw AnalysisError(field + ": the secant iteration for the tip preload broke down (load " + detail::format_value(f2) +
                          " N) for a deflection of " + detail::format_value(target) + " m");
    SlidingBeamSystem<E> s = make_system();
    SlidingTipLoad load;
    load.f2 = f2;
    best.state = static_preload_state(s, t0, load, increments, newton);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(best.state.size());
    best.tip_theta = s.outputs(t0, best.state, z, z).tip_theta;
    best.f2 = f2;
    return s.full(best.state)[s.dofs().index(s.elements(), 1)];
  };
  const double EI = make_system().element().section().EI();
  double f_a = 3.0 * EI * target / (L0 * L0 * L0);  // linear cantilever P L^3 / (3 EI)
  double d_a = deflection(f_a);
  double f_b = f_a * target / d_a, d_b = deflection(f_b);
  for (int it = 0; it < 30 && std::abs(d_b - target) > rel_tol * std::abs(target) && d_b != d_a; ++it) {
    const double f_c = f_b + (target - d_b) * (f_b - f_a) / (d_b - d_a);
    f_a = f_b;
    d_a = d_b;
    f_b = f_c;
    d_b = deflection(f_b);
  }
  if (std::abs(d_b - target) > std::max(1e-8, rel_tol) * std::abs(target))
    throw AnalysisError(field + ": no static tip load found that gives a deflection of " + detail::format_value(target) + " m (reached " +
                        detail::format_value(d_b) + ")");
  if (!(std::abs(best.tip_theta) < 3.14159265358979323846))
    throw AnalysisError(field + ": the static solution for a deflection of " + detail::format_value(target) + " m has a tip rotation of " +
                        detail::format_value(best.tip_theta) + " rad (the beam loops): no physical tip-load deflection; use a smaller tip_deflection");
  return best;
}

}  // namespace slidebeam
