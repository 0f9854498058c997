#pragma once
// The two element contracts, every optional hook and its default, in one place (as
// Chrono's fea/ChElementBase.h does for its elements); docs/architecture.md "Element
// contracts". A kernel is a small struct with its data and fixed-size Eigen types, no
// heap allocation. The traits below are what the groups and systems test with `if
// constexpr`; `static_assert(is_fixed_length_element_v<E>)` and
// `static_assert(is_sliding_element_v<E>)` in ElementGroup and SlidingBeamSystem turn a
// kernel that breaks its contract into one readable compile error.
//
// 1. Fixed-length elements (frame/: BeamSystem2D, BeamSystem3D through ElementGroup<E>)
//    required:
//      static constexpr int num_dofs;                      N element DOFs
//      void evaluate(const ElementInput<double, N>& in, ElementOutput<double, N>& out) const;
//        out.residual = inertia + internal + damping - element loads of in.(t, u, v, a) and
//        whichever of out.K = dR/du, out.C = dR/dv, out.M = dR/da in.request asks for
//        (inertia and damping terms only when in.request.inertia). Templated on the scalar
//        where a test differentiates it with Eigen::AutoDiffScalar.
//    optional (default: not used):
//      bool evaluate_combined(in, cK, cC, cM, R, Je*) const;
//        R and Je = cK K + cC C + cM M in one call; false when it cannot (evaluate is used).
//      using LocalState; LocalState local_state(q) const; bool combined_applies(in) const;
//      void evaluate_combined(in, state, cK, cC, cM, R, Je*) const;
//        the same split in two passes over all elements (the local states first).
//      S strain_energy(const Vec<N>& u) const;   double kinetic_energy(u, v) const;
//      double damping_power(u, v) const;
//        energies and dissipated power for the run's energy columns (default: none).
//
// 2. Variable-domain sliding elements (sliding/: SlidingBeamSystem<E>, one kernel for
//    every element of the free part, DOFs of the channel frame below)
//    required:
//      static constexpr int num_dofs = 6;
//      void evaluate(const SlidingElementMotion& m, q, qd, qdd, bool dynamic, Vec6& R,
//                    Mat6* K, Mat6* C, Mat6* M) const;
//        R = inertia (when dynamic) + dPi/dq - gravity force; K, C, M = dR/d(q, qd, qdd)
//        where the pointer is not null.
//      Mat6 mass_matrix(m, q) const;  Mat6 stiffness_damping_matrix(m, q) const;
//        the Rayleigh damping matrix alpha M + beta K_d.
//      double kinetic_energy(m, q, qd), strain_energy(m, q), gravity_energy(m, q),
//             drive_force(m, q, qd, qdd) const;   the energy balance of (5.2.46).
//      static double rotation(m, dof3); static Vector2d rotation_derivatives(m, dof3);
//        the section rotation from the third nodal DOF (a rotation or a slope).
//      const BeamSection2D& section() const; const Vector2d& gravity() const;
//    optional:
//      SlidingElementEnergies energies(m, q, qd, qdd) const;
//        the four energy outputs in one pass (default: the four functions above).
//      Vec6 stiffness_damping_rate_offset(m, q) const;
//        the lo_dot part of the deformation rates in the stiffness damping (default: none).
//
// Frame and DOFs of the sliding elements:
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
/// An element's per-step outputs in one pass: kinetic co-energy T (5.2.46), strain energy,
/// gravity potential and its share of the drive force along J1 (sliding_beam_system.hpp).
/// The prescribed motion as seen by one variable-domain element.
#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <utility>

#include "slidebeam/fem/axial_motion.hpp"

namespace slidebeam {

// ---- 1. fixed-length elements -------------------------------------------------------------
/// Which Jacobians an evaluation must fill.
struct EvalRequest {
  bool K = true;
  bool C = false;
  bool M = false;
  bool inertia = false;  ///< include inertia (and damping) terms in the residual
};

template <class Scalar, int N>
struct ElementInput {
  double t = 0.0;
  Eigen::Matrix<Scalar, N, 1> u = Eigen::Matrix<Scalar, N, 1>::Zero();
  Eigen::Matrix<Scalar, N, 1> v = Eigen::Matrix<Scalar, N, 1>::Zero();
  Eigen::Matrix<Scalar, N, 1> a = Eigen::Matrix<Scalar, N, 1>::Zero();
  EvalRequest request{};
};

template <class Scalar, int N>
struct ElementOutput {
  Eigen::Matrix<Scalar, N, 1> residual;
  Eigen::Matrix<Scalar, N, N> K, C, M;
  void set_zero() {
    residual.setZero();
    K.setZero();
    C.setZero();
    M.setZero();
  }
};

namespace detail {
template <class E, class = void>
struct has_num_dofs : std::false_type {};
template <class E>
struct has_num_dofs<E, std::void_t<decltype(E::num_dofs)>> : std::true_type {};

template <class E, class = void>
struct has_fixed_length_evaluate : std::false_type {};
template <class E>
struct has_fixed_length_evaluate<
    E, std::void_t<decltype(std::declval<const E&>().evaluate(std::declval<const ElementInput<double, E::num_dofs>&>(),
                                                              std::declval<ElementOutput<double, E::num_dofs>&>()))>>
    : std::true_type {};

template <class E, bool = has_num_dofs<E>::value>
struct is_fixed_length_element : std::false_type {};
template <class E>
struct is_fixed_length_element<E, true> : has_fixed_length_evaluate<E> {};

/// Optional: `bool evaluate_combined(in, cK, cC, cM, R, Je*)`.
template <class E, class = void>
struct has_evaluate_combined : std::false_type {};
template <class E>
struct has_evaluate_combined<
    E, std::void_t<decltype(std::declval<const E&>().evaluate_combined(
           std::declval<const ElementInput<double, E::num_dofs>&>(), 0.0, 0.0, 0.0,
           std::declval<Eigen::Matrix<double, E::num_dofs, 1>&>(),
           static_cast<Eigen::Matrix<double, E::num_dofs, E::num_dofs>*>(nullptr)))>> : std::true_type {};

/// Optional: `LocalState local_state(q)` and `evaluate_combined(in, state, cK, cC, cM, R, Je*)`
/// when `combined_applies(in)`. The group then computes every element's local state in a
/// first pass (independent iterations the processor overlaps: the co-rotational chord
/// length and angle are a long chain of sqrt, divisions and atan2 that one element at a
/// time leaves waiting) and the rest in a second.
template <class E, class = void>
struct has_local_state_pass : std::false_type {};
template <class E>
struct has_local_state_pass<
    E, std::void_t<typename E::LocalState,
                   decltype(std::declval<const E&>().combined_applies(std::declval<const ElementInput<double, E::num_dofs>&>())),
                   decltype(std::declval<const E&>().evaluate_combined(
                       std::declval<const ElementInput<double, E::num_dofs>&>(), std::declval<const typename E::LocalState&>(),
                       0.0, 0.0, 0.0, std::declval<Eigen::Matrix<double, E::num_dofs, 1>&>(),
                       static_cast<Eigen::Matrix<double, E::num_dofs, E::num_dofs>*>(nullptr)))>> : std::true_type {};
template <class E, bool has_pass>
struct local_state_of {
  struct type {};
};
template <class E>
struct local_state_of<E, true> {
  using type = typename E::LocalState;
};

/// Optional: `strain_energy(u)`, `kinetic_energy(u, v)` and `damping_power(u, v)` on the element's DOF vectors.
template <class E, class = void>
struct has_strain_energy : std::false_type {};
template <class E>
struct has_strain_energy<E, std::void_t<decltype(std::declval<const E&>().strain_energy(
                                std::declval<const Eigen::Matrix<double, E::num_dofs, 1>&>()))>> : std::true_type {};
template <class E, class = void>
struct has_kinetic_energy : std::false_type {};
template <class E>
struct has_kinetic_energy<E, std::void_t<decltype(std::declval<const E&>().kinetic_energy(
                                 std::declval<const Eigen::Matrix<double, E::num_dofs, 1>&>(),
                                 std::declval<const Eigen::Matrix<double, E::num_dofs, 1>&>()))>> : std::true_type {};
template <class E, class = void>
struct has_damping_power : std::false_type {};
template <class E>
struct has_damping_power<E, std::void_t<decltype(std::declval<const E&>().damping_power(
                                std::declval<const Eigen::Matrix<double, E::num_dofs, 1>&>(),
                                std::declval<const Eigen::Matrix<double, E::num_dofs, 1>&>()))>> : std::true_type {};
}  // namespace detail

template <class E>
inline constexpr bool is_fixed_length_element_v = detail::is_fixed_length_element<E>::value;

// ---- 2. variable-domain sliding elements --------------------------------------------------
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

namespace detail {
using SlidingVec6 = Eigen::Matrix<double, 6, 1>;
using SlidingMat6 = Eigen::Matrix<double, 6, 6>;

template <class E, class = void>
struct is_sliding_element : std::false_type {};
template <class E>
struct is_sliding_element<
    E, std::void_t<
           std::enable_if_t<E::num_dofs == 6>,
           decltype(std::declval<const E&>().evaluate(std::declval<const SlidingElementMotion&>(), std::declval<const SlidingVec6&>(),
                                                      std::declval<const SlidingVec6&>(), std::declval<const SlidingVec6&>(), true,
                                                      std::declval<SlidingVec6&>(), static_cast<SlidingMat6*>(nullptr),
                                                      static_cast<SlidingMat6*>(nullptr), static_cast<SlidingMat6*>(nullptr))),
           decltype(SlidingMat6(std::declval<const E&>().mass_matrix(std::declval<const SlidingElementMotion&>(),
                                                                      std::declval<const SlidingVec6&>()))),
           decltype(SlidingMat6(std::declval<const E&>().stiffness_damping_matrix(std::declval<const SlidingElementMotion&>(),
                                                                                   std::declval<const SlidingVec6&>()))),
           decltype(double(std::declval<const E&>().kinetic_energy(std::declval<const SlidingElementMotion&>(),
                                                                   std::declval<const SlidingVec6&>(), std::declval<const SlidingVec6&>()))),
           decltype(double(std::declval<const E&>().strain_energy(std::declval<const SlidingElementMotion&>(),
                                                                  std::declval<const SlidingVec6&>()))),
           decltype(double(std::declval<const E&>().gravity_energy(std::declval<const SlidingElementMotion&>(),
                                                                   std::declval<const SlidingVec6&>()))),
           decltype(double(std::declval<const E&>().drive_force(std::declval<const SlidingElementMotion&>(),
                                                                std::declval<const SlidingVec6&>(), std::declval<const SlidingVec6&>(),
                                                                std::declval<const SlidingVec6&>()))),
           decltype(double(E::rotation(std::declval<const SlidingElementMotion&>(), 0.0))),
           decltype(Eigen::Vector2d(E::rotation_derivatives(std::declval<const SlidingElementMotion&>(), 0.0))),
           decltype(std::declval<const E&>().section()), decltype(Eigen::Vector2d(std::declval<const E&>().gravity()))>>
    : std::true_type {};

/// Optional: `SlidingElementEnergies energies(m, q, qd, qdd)` (one pass for the outputs).
template <class E, class = void>
struct has_sliding_energies : std::false_type {};
template <class E>
struct has_sliding_energies<E, std::void_t<decltype(std::declval<const E&>().energies(
                                   std::declval<const SlidingElementMotion&>(), std::declval<const SlidingVec6&>(),
                                   std::declval<const SlidingVec6&>(), std::declval<const SlidingVec6&>()))>> : std::true_type {};

/// Optional: `Vec6 stiffness_damping_rate_offset(m, q)`: elements whose deformations depend
/// on lo explicitly (co-rotational) supply the lo_dot part of their deformation rates.
template <class E, class = void>
struct has_rate_offset : std::false_type {};
template <class E>
struct has_rate_offset<E, std::void_t<decltype(std::declval<const E&>().stiffness_damping_rate_offset(
                              std::declval<const SlidingElementMotion&>(), std::declval<const SlidingVec6&>()))>>
    : std::true_type {};
}  // namespace detail

template <class E>
inline constexpr bool is_sliding_element_v = detail::is_sliding_element<E>::value;

}  // namespace slidebeam
