#pragma once
// A sliding run that starts in a mode shape of the beam frozen at its initial length
// ([initial] mode, amplitude), so that an FE run can start where a Galerkin run (chapter 4:
// q_i(0) = amplitude in mode i) or a peer's run starts. The shape is the Euler-Bernoulli
// eigenfunction of the bare beam (modal/beam_modes.hpp: cantilever, or clamped-clamped with
// far_end = "clamped"), scaled so that its largest deflection is `amplitude` (the tip's for
// a cantilever); the nodal rotations follow its slope, and the axial DOFs take the
// second-order shortening u1(s) = -1/2 int_0^s w'^2 ds of an inextensible beam, so that a
// large amplitude does not start with a spurious membrane strain of order (w/L)^2.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "slidebeam/base/error.hpp"
#include "slidebeam/modal/beam_modes.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"

namespace slidebeam {

/// Free-DOF state of `sys` at t0 in mode `mode` (1-based) with largest deflection `amplitude` [m].
template <class E>
Eigen::VectorXd mode_shape_state(const SlidingBeamSystem<E>& sys, double t0, int mode, double amplitude) {
  const int n = sys.elements();
  if (mode < 1 || mode > n)
    throw InputError("initial.mode", "must be in 1.." + std::to_string(n) + " (a mesh of " + std::to_string(n) +
                                         " elements resolves that many modes at best), got " + std::to_string(mode));
  const BeamSupport support = sys.options().far_end_clamped ? BeamSupport::ClampedClamped : BeamSupport::Cantilever;
  const BeamModes modes(support, mode);
  const int i = mode - 1;
  const AxialState st = sys.motion().at(t0);
  const double L = st.L;
  // The largest |phi| (at S = 1 for a cantilever; sampled finely for clamped-clamped).
  double peak = modes.value(i, 0, 1.0);
  if (support == BeamSupport::ClampedClamped) {
    peak = 0.0;
    for (int k = 0; k <= 4000; ++k) {
      const double v = modes.value(i, 0, k / 4000.0);
      if (std::abs(v) > std::abs(peak)) peak = v;
    }
  }
  const double scale = amplitude / peak;
  const auto& d = sys.dofs();
  Eigen::VectorXd full = Eigen::VectorXd::Zero(d.num_total());
  // -1/2 int w'^2 ds by Simpson's rule on 64 panels per element.
  double shortening = 0.0;
  const int panels = 64;
  for (int k = 1; k <= n; ++k) {
    const double Sa = (k - 1.0) / n, h = 1.0 / (n * panels);
    for (int p = 0; p < panels; ++p) {
      const double s0 = Sa + p * h;
      const auto w2 = [&](double S) {
        const double slope = scale * modes.value(i, 1, S) / L;
        return slope * slope;
      };
      shortening += L * h / 6.0 * (w2(s0) + 4.0 * w2(s0 + 0.5 * h) + w2(s0 + h));
    }
    const double S = static_cast<double>(k) / n;
    const double slope = scale * modes.value(i, 1, S) / L;
    full[d.index(k, 0)] = -0.5 * shortening;
    full[d.index(k, 1)] = scale * modes.value(i, 0, S);
    // The third DOF from the section rotation atan(w'): the rotation itself (co-rotational)
    // or the slope DOF whose rotation it is (E::rotation), by Newton.
    const SlidingElementMotion m = SlidingElementMotion::at(st, n, n);
    const double theta = std::atan(slope);
    double x = theta;
    for (int it = 0; it < 20; ++it) {
      const double r = E::rotation(m, x) - theta, dr = E::rotation_derivatives(m, x)[0];
      if (!(dr != 0.0)) break;
      x -= r / dr;
      if (std::abs(r) <= 1e-15 * (1.0 + std::abs(theta))) break;
    }
    full[d.index(k, 2)] = x;
  }
  Eigen::VectorXd u(sys.size());
  for (int eq = 0; eq < sys.size(); ++eq) u[eq] = full[d.global_of_equation(eq)];
  return u;
}

}  // namespace slidebeam
