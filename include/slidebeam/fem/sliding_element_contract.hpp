#pragma once
// What a variable-domain sliding-beam element needs to know about the prescribed axial
// motion (dissertation section 5.1.1, (5.1.1)-(5.1.4); Appendix G).
//
// Frame and DOFs (shared by every sliding element kind):
//  * The channel frame: origin at the channel exit, axis 1 along the channel axis J1
//    (pointing out of the channel), axis 2 = J1 rotated by +90 degrees.
//  * The free part of the beam, 0 <= s <= L(t) in reference arc length from the exit, is
//    meshed with n equal elements; node k sits at the mesh point s_k(t) = k L(t)/n, so the
//    element length lo(t) = L(t)/n is time dependent (the "variable domain").
//  * Nodal DOFs are displacements in the channel frame of the material point currently at
//    the mesh point, relative to its undeformed position s_k(t) J1 (the intermediate
//    configuration of (5.2.43)): [u1, u2, theta] per node; theta is the section rotation
//    from J1 (co-rotational element) or the slope du2/ds (updated Lagrangian element, the
//    cubic Hermite DOF of (5.1.10)). Element DOFs q = [u1_a, u2_a, th_a, u1_b, u2_b, th_b].
//  * The beam material moves out of the channel with V = dL/dt. Relative to element i
//    (1-based from the exit) it flows through the element with the local rate
//      d(xi)/dt = g(xi, t) = a + b xi,  a = v_i / lo = V (n - i + 1)/L,  b = -V / L,
//    xi = (s - s_{i-1}) / lo in [0, 1]: the v_i of (5.1.3)-(5.1.4) divided by lo, plus the
//    time-dependent shape-function term of Appendix G (89)-(91) (-lo_dot xi / lo).
//    At the tip (i = n, xi = 1) g = 0: the tip material stays at the tip.
#include <cmath>

#include "slidebeam/fem/axial_motion.hpp"

namespace slidebeam {

/// An element's per-step outputs in one pass: kinetic co-energy T (5.2.46), strain energy,
/// gravity potential and its share of the drive force along J1 (sliding_beam_system.hpp).
struct SlidingElementEnergies {
  double kinetic = 0.0, strain = 0.0, gravity = 0.0, drive_force = 0.0;
};

/// The prescribed motion as seen by one variable-domain element.
struct SlidingElementMotion {
  int index = 1;          ///< element number i, 1 = at the exit, n = at the tip
  int count = 1;          ///< number of elements n on the free part
  double lo = 0.0;        ///< element length L/n [m]
  double lo_dot = 0.0;    ///< d(lo)/dt = V/n [m/s]
  double lo_ddot = 0.0;   ///< d2(lo)/dt2 = dV/dt / n [m/s^2]
  double a = 0.0;         ///< g = a + b xi: material flow rate through the element [1/s]
  double b = 0.0;
  double a_dot = 0.0;     ///< time derivatives of a and b [1/s^2]
  double b_dot = 0.0;
  double s_start = 0.0;   ///< mesh coordinate of the element's first node, (i-1) lo [m]
  double s_start_dot = 0.0, s_start_ddot = 0.0;  ///< its first two time derivatives
  double V = 0.0;         ///< axial velocity of the material dL/dt [m/s]
  double dV = 0.0;        ///< axial acceleration [m/s^2]

  /// Element i of n at the axial state `st` (L, V, dV of the prescribed motion).
  static SlidingElementMotion at(const AxialState& st, int i, int n) {
    SlidingElementMotion m;
    m.index = i;
    m.count = n;
    const double dn = static_cast<double>(n);
    m.lo = st.L / dn;
    m.lo_dot = st.V / dn;
    m.lo_ddot = st.dV / dn;
    const double k = static_cast<double>(n - i + 1);
    const double w = st.V / st.L;                               // V / L
    const double w_dot = st.dV / st.L - (st.V / st.L) * (st.V / st.L);  // d(V/L)/dt
    m.a = k * w;
    m.b = -w;
    m.a_dot = k * w_dot;
    m.b_dot = -w_dot;
    const double j = static_cast<double>(i - 1);
    m.s_start = j * m.lo;
    m.s_start_dot = j * m.lo_dot;
    m.s_start_ddot = j * m.lo_ddot;
    m.V = st.V;
    m.dV = st.dV;
    return m;
  }
};

}  // namespace slidebeam
