#pragma once
// Running a sliding beam in time: initial conditions (at rest, or the static deflection
// under a tip load released at t_start, section 6.3), time integration with any of the
// residual-form integrators, and one output row per recorded step.
//
// Initial velocity conventions (the nodes of the variable-domain mesh are not material
// points, so "at rest" needs saying):
//  * Mesh: the nodal DOF rates are zero: the displacements at the moving mesh points s_k(t)
//    stay put, i.e. the deflected shape is held at fixed S = s/L and stretches with the mesh
//    while the material streams along it with V (what a fixed-number-of-elements code gets
//    from zero initial rates, and the Galerkin model's dq/dt = 0; the default).
//  * Material: the material does not deform at t_start: du/dt|_s = -V du/ds, every material
//    point moves with V J1 (the shape is carried along J1). The nodal DOF u_k = u(s_k(t), t)
//    then has du_k/dt = -(V - ds_k/dt) du/ds = -V (1 - k/n) du/ds; du/ds at the nodes by
//    central differences on the mesh (one-sided at the tip, where the rate is zero anyway).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/solvers/static_analysis.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam {

enum class InitialVelocity { Mesh, Material };

struct SlidingInitialCondition {
  bool static_preload = false;   ///< start from the static deflection under `preload`, released at t_start
  SlidingTipLoad preload{};      ///< f1, f2, moment (its history is ignored)
  int preload_increments = 10;
  InitialVelocity velocity = InitialVelocity::Mesh;
};

struct SlidingRunSettings {
  TimeIntegrationSettings time{};
  SlidingInitialCondition initial{};
};

/// Column names of the output rows, in order.
inline std::vector<std::string> sliding_columns() {
  return {"t",           "L",           "V",         "tip_u1",          "tip_u2",      "tip_theta",   "tip_deflection",
          "tip_x",       "tip_y",       "kinetic_energy", "strain_energy", "gravity_energy", "drive_force", "drive_power",
          "load_power",  "damping_power", "iterations"};
}

struct SlidingRunOutcome {
  DynamicResult result;           ///< states are not stored (rows are streamed)
  std::vector<double> last_row;
  double preload_tip_deflection = 0.0;
};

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

/// Channel geometry for global output: exit point and the angle of J1 from the global x axis.
struct ChannelPlacement {
  Eigen::Vector2d exit = Eigen::Vector2d::Zero();
  double angle = 0.0;  ///< [rad]
};

/// Another integrator for run_sliding: (u0, v0, observer) -> result, e.g. SUNDIALS IDA
/// (io/case_ida.hpp); empty: TimeIntegrator with rs.time.
using SlidingIntegrate = std::function<DynamicResult(const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                     const std::function<void(const DynamicState&)>&)>;

template <class E>
SlidingRunOutcome run_sliding(SlidingBeamSystem<E>& sys, const SlidingRunSettings& rs, const ChannelPlacement& place,
                              const std::function<void(const std::vector<double>&)>& on_row = {},
                              const SlidingIntegrate& integrate = {}) {
  validate(rs.time);
  sys.check_motion(rs.time.t_start, rs.time.t_end);
  const int n = sys.size();
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n), v0 = Eigen::VectorXd::Zero(n);
  SlidingRunOutcome out;
  if (rs.initial.static_preload) {
    u0 = static_preload_state(sys, rs.time.t_start, rs.initial.preload, rs.initial.preload_increments, rs.time.newton);
    out.preload_tip_deflection = sys.full(u0)[sys.dofs().index(sys.elements(), 1)];
  }
  if (rs.initial.velocity == InitialVelocity::Material) {
    const AxialState st = sys.motion().at(rs.time.t_start);
    const Eigen::VectorXd full = sys.full(u0);
    const auto& d = sys.dofs();
    const int ne = sys.elements();
    const double lo = st.L / ne;
    for (int k = 1; k <= ne; ++k)
      for (int c = 0; c < 3; ++c) {
        const int eq = d.equation(d.index(k, c));
        if (eq < 0) continue;
        const double slope = (k < ne) ? (full[d.index(k + 1, c)] - full[d.index(k - 1, c)]) / (2.0 * lo)
                                      : (full[d.index(k, c)] - full[d.index(k - 1, c)]) / lo;
        v0[eq] = -st.V * (1.0 - static_cast<double>(k) / ne) * slope;  // relative to the moving mesh point
      }
  }
  TimeIntegrationSettings ts = rs.time;
  ts.store_states = false;
  const double ca = std::cos(place.angle), sa = std::sin(place.angle);
  auto observer = [&](const DynamicState& s) {
    const SlidingOutputs o = sys.outputs(s.t, s.u, s.v, s.a);
    const double x = o.L + o.tip_u1, y = o.tip_u2;
    std::vector<double> row = {s.t,
                               o.L,
                               o.V,
                               o.tip_u1,
                               o.tip_u2,
                               o.tip_theta,
                               o.tip_deflection,
                               place.exit.x() + ca * x - sa * y,
                               place.exit.y() + sa * x + ca * y,
                               o.kinetic,
                               o.strain,
                               o.gravity,
                               o.drive_force,
                               o.drive_power,
                               o.load_power,
                               o.damping_power,
                               static_cast<double>(s.iterations)};
    out.last_row = row;
    if (on_row) on_row(row);
  };
  out.result = integrate ? integrate(u0, v0, observer) : TimeIntegrator(sys, ts).run(u0, v0, observer);
  return out;
}

}  // namespace slidebeam
