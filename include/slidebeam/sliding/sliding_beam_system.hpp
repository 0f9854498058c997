#pragma once
// A sliding beam (dissertation chapters 5 and 6): a flexible beam deployed from, or
// retracted into, a rigid channel with a prescribed axial motion L(t), meshed on its free
// part with a fixed number n of variable-domain elements (section 5.1.1, (5.1.3)-(5.1.4)),
// as one system in the residual form shared by all integrators (docs/architecture.md "Systems").
//
//  * Frame and DOFs: fem/element_contract.hpp (channel frame, displacements of the
//    material at the mesh points s_k = k L(t)/n). Node 0 sits at the channel exit and is
//    clamped there (the beam inside the channel is rigid). Optionally the far end is held
//    by a second channel moving with the same motion: its transverse displacement and
//    rotation are zero, its axial sliding free (the clamped-clamped case of 4.2.3.2).
//  * Element kind E (a template parameter): co-rotational (section 5.2), updated
//    Lagrangian (5.1.1), stretched (5.1.2) or the linear inextensible element (6.1), all
//    with the interface of SlidingCorotationalBeam2D. The linear element's axial DOFs are
//    fixed (axially inextensible, (3.1.54)).
//  * Assembled equation ((5.2.42), (5.1.27)): R = sum_e R_e(q, qdot, qddot; motion)
//    + damping - tip loads = 0, with K, C, M assembled on one cached pattern.
//  * Damping: Rayleigh C_d = alpha M_0 + beta K_d of each element (undeformed mass at the
//    current element length; K_d the element's stiffness_damping_matrix: the linear local
//    stiffness on the co-rotated deformation rates (CC), the bending stiffness (UL,
//    stretched), the linear stiffness (linear)), with constant (alpha, beta) or the
//    Yuh & Young law (6.1.1): 2 zeta_i omega_i = k_i / (2 L^2), fitted to the first two
//    instantaneous cantilever frequencies omega_i = beta_i^2 sqrt(EI/rhoA) / L(t)^2.
//  * Energy bookkeeping: kinetic energy (free part + the rigid part in the channel,
//    1/2 rhoA (L_B - L) V^2), strain and gravity energy, and the drive force F that the
//    axial drive applies along J1 to keep L(t) prescribed (Lagrange's equation of the
//    prescribed coordinate L). Without damping and loads d(T + Pi + Vg)/dt = F V exactly.
//  * The discrete-step seam (fem/discrete_step.hpp) for integrator = "energy-conserving":
//    the element steps of elements/sliding_discrete_step2d.hpp in the extended coordinates
//    (q, L), damping at the mid-step state, tip loads averaged, the tip body's constant-mass
//    rows (D36); the L rows define the discrete drive force (docs/derivations/
//    energy-conserving.md sections 8-10; rho_inf < 1: (D32)-(D35)).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "slidebeam/elements/sliding_discrete_step2d.hpp"
#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/fem/dof_map.hpp"
#include "slidebeam/base/error.hpp"
#include "slidebeam/fem/load_history.hpp"
#include "slidebeam/fem/residual_system.hpp"
#include "slidebeam/fem/sparse_assembler.hpp"
#include "slidebeam/modal/beam_modes.hpp"
#include "slidebeam/modal/yuh_young.hpp"
#include "slidebeam/fem/axial_motion.hpp"
#include "slidebeam/fem/element_contract.hpp"
#include "slidebeam/fem/element_forces.hpp"
#include "slidebeam/fem/nodal_shape.hpp"

namespace slidebeam {

/// A load at the tip in the channel frame: force (f1 along J1, f2 across) and moment,
/// scaled by a load history.
struct SlidingTipLoad {
  double f1 = 0.0, f2 = 0.0, moment = 0.0;
  LoadHistory history{};
};

enum class SlidingDamping { None, Rayleigh, YuhYoung };

struct SlidingBeamOptions {
  int elements = 4;                 ///< n variable-domain elements on the free part
  double total_length = 0.0;        ///< L_B [m] (energy of the rigid part, bounds check); 0: max L over the run
  bool far_end_clamped = false;     ///< second channel at the far end (clamped-clamped)
  bool axially_rigid = false;       ///< fix the axial DOFs (the linear inextensible element)
  SlidingDamping damping = SlidingDamping::None;
  double alpha = 0.0, beta = 0.0;   ///< Rayleigh coefficients [1/s], [s]
  double yuh_young_k1 = kYuhYoungK1, yuh_young_k2 = kYuhYoungK2;  ///< (6.1.1) [m^2/s]
  double tip_mass = 0.0;            ///< rigid body at the free end (antenna, gripper) [kg]
  double tip_rotary_inertia = 0.0;  ///< its moment of inertia about the tip [kg m^2]
};

/// Per-step quantities written to the output (channel frame unless named otherwise).
struct SlidingOutputs {
  double L = 0.0, V = 0.0, dV = 0.0;
  double tip_u1 = 0.0, tip_u2 = 0.0, tip_theta = 0.0;
  double tip_deflection = 0.0;  ///< transverse deflection from the channel axis (mid-span if clamped-clamped)
  double kinetic = 0.0, strain = 0.0, gravity = 0.0;
  double drive_force = 0.0, drive_power = 0.0;
  double load_power = 0.0, damping_power = 0.0;
};

/// The (node, dof) pairs a sliding-beam mesh fixes: node 0 clamped at the exit, the axial
/// DOFs of an axially rigid beam, the far end's transverse DOFs when it is clamped in a
/// second channel.
inline std::vector<std::pair<int, int>> sliding_fixed_dofs(const SlidingBeamOptions& options) {
  const int n = options.elements;
  std::vector<std::pair<int, int>> fixed = {{0, 0}, {0, 1}, {0, 2}};
  if (options.axially_rigid)
    for (int k = 1; k <= n; ++k) fixed.emplace_back(k, 0);
  if (options.far_end_clamped) {
    fixed.emplace_back(n, 1);
    fixed.emplace_back(n, 2);
  }
  return fixed;
}

/// Free DOFs of the system these options build (3 per mesh point), without building it.
inline int sliding_free_dofs(const SlidingBeamOptions& options) {
  return 3 * (options.elements + 1) - static_cast<int>(sliding_fixed_dofs(options).size());
}

template <class E>
class SlidingBeamSystem : public ResidualSystem {
  static_assert(is_sliding_element_v<E>, "E breaks the sliding element contract (fem/element_contract.hpp, part 2)");

 public:
  static constexpr int kDofsPerNode = 3;
  using Vector = ResidualSystem::Vector;
  using Matrix = ResidualSystem::Matrix;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;

  SlidingBeamSystem(const E& element, AxialMotion motion, const SlidingBeamOptions& options,
                    std::vector<SlidingTipLoad> loads = {})
      : element_(element), motion_(std::move(motion)), opt_(options), loads_(std::move(loads)),
        dofs_(options.elements + 1, kDofsPerNode) {
    if (options.elements < 1 || options.elements > 100000)
      throw InputError("mesh.elements", "must be in 1..100000, got " + std::to_string(options.elements));
    require_non_negative("beam.total_length", options.total_length);
    require_non_negative("damping.alpha", options.alpha);
    require_non_negative("damping.beta", options.beta);
    require_non_negative("damping.k1", options.yuh_young_k1);
    require_non_negative("damping.k2", options.yuh_young_k2);
    require_non_negative("tip.mass", options.tip_mass);
    require_non_negative("tip.rotary_inertia", options.tip_rotary_inertia);
    if (options.far_end_clamped && (options.tip_mass > 0.0 || options.tip_rotary_inertia > 0.0))
      throw InputError("tip.mass", "a tip mass needs a free far end (sliding.far_end = \"free\"): the clamped far end is held by a channel");
    for (const auto& l : loads_) {
      require_finite("loads.f1", l.f1);
      require_finite("loads.f2", l.f2);
      require_finite("loads.moment", l.moment);
    }
    n_ = options.elements;
    dofs_.fix_all(sliding_fixed_dofs(options));
    if (dofs_.num_free() == 0) throw InputError("mesh.elements", "the model has no free degree of freedom");
    std::vector<std::vector<int>> eqs;
    for (int e = 1; e <= n_; ++e) {
      std::vector<int> q(6);
      for (int i = 0; i < 6; ++i) q[i] = dofs_.equation(global(e, i));
      eqs.push_back(q);
    }
    assembler_ = SparseAssembler(dofs_.num_free(), eqs);
    full_u_.setZero(dofs_.num_total());
    full_v_.setZero(dofs_.num_total());
    full_a_.setZero(dofs_.num_total());
    full_R_.setZero(dofs_.num_total());
    step_u0_.setZero(dofs_.num_total());
    step_v0_.setZero(dofs_.num_total());
    step_v1_.setZero(dofs_.num_total());
  }

  const E& element() const noexcept { return element_; }
  const AxialMotion& motion() const noexcept { return motion_; }
  const SlidingBeamOptions& options() const noexcept { return opt_; }
  const DofMap& dofs() const noexcept { return dofs_; }
  int elements() const noexcept { return n_; }
  /// L_B: the given total length, or the largest L(t) on [t0, t1] (checked with check_motion).
  double total_length() const noexcept { return LB_ > 0.0 ? LB_ : opt_.total_length; }

  /// Rejects a motion that leaves (L_min, L_B] on [t0, t1], naming the time; sets L_B when
  /// it was not given (the longest free length reached).
  void check_motion(double t0, double t1) {
    const double L0 = motion_.at(t0).L;
    require_positive("motion.L(t_start)", L0);
    const double Lmax = opt_.total_length > 0.0 ? opt_.total_length : 1e300;
    motion_.check_bounds(t0, t1, 1e-3 * L0, Lmax);
    if (opt_.total_length <= 0.0) {
      double m = 0.0;
      const int ns = 2000;
      for (int k = 0; k <= ns; ++k) m = std::max(m, motion_.at(t0 + (t1 - t0) * k / ns).L);
      LB_ = m;
    }
  }

  // --- ResidualSystem ---
  int size() const override { return dofs_.num_free(); }
  bool symmetric() const override { return true; }            // elastic + gravity Hessian
  bool symmetric_dynamic() const override { return false; }   // gyroscopic c2 - c2^T (5.2.37)
  Matrix make_jacobian() const override { return assembler_.make_matrix(); }

  void evaluate(double t, const Vector& u, const Vector& v, const Vector& a, bool dynamic,
                const JacobianCoefficients& c, Vector* R, Matrix* J) override {
    dofs_.scatter_free(u, full_u_);
    if (dynamic) {
      dofs_.scatter_free(v, full_v_);
      dofs_.scatter_free(a, full_a_);
    } else {
      full_v_.setZero();
      full_a_.setZero();
    }
    const AxialState st = motion_.at(t);
    check_state(st, t);
    double alpha = 0.0, beta = 0.0;
    if (dynamic) damping_coefficients(st, alpha, beta);
    if (R) full_R_.setZero();
    if (J) SparseAssembler::set_zero(*J);
    Vec6 q, qd, qdd, Re;
    Mat6 Ke, Ce, Me, Je;
    const bool needK = J && c.K != 0.0, needC = J && dynamic && c.C != 0.0, needM = J && dynamic && c.M != 0.0;
    for (int e = 1; e <= n_; ++e) {
      gather(e, full_u_, q);
      gather(e, full_v_, qd);
      gather(e, full_a_, qdd);
      const SlidingElementMotion m = SlidingElementMotion::at(st, e, n_);
      element_.evaluate(m, q, qd, qdd, dynamic, Re, needK ? &Ke : nullptr, needC ? &Ce : nullptr, needM ? &Me : nullptr);
      if (dynamic && (alpha > 0.0 || beta > 0.0)) {
        const Mat6 Cd = damping_matrix(m, q, alpha, beta);
        Re.noalias() += Cd * qd;
        // Its q-derivative is left out of K, as is that of the q-dependent B in Cd.
        if (beta > 0.0) add_damping_rate_offset(m, q, beta, Re);
        if (needC) Ce += Cd;
      }
      if (R)
        for (int i = 0; i < 6; ++i) full_R_[global(e, i)] += Re[i];
      if (J) {
        Je.setZero();
        if (needK) Je.noalias() += c.K * Ke;
        if (needC) Je.noalias() += c.C * Ce;
        if (needM) Je.noalias() += c.M * Me;
        assembler_.scatter(e - 1, Je, *J);
      }
    }
    if (has_tip_body()) add_tip_body(st, dynamic, c, R != nullptr, J);
    const Eigen::Vector3d P = (R || needK) ? tip_load(t) : Eigen::Vector3d::Zero();
    // The tip moment does the virtual work M d(theta), theta = E::rotation(dof3): its
    // generalized force is M dtheta/ddof3 (1 for CC; not 1 where dof3 is a slope).
    const Eigen::Vector2d dth = E::rotation_derivatives(SlidingElementMotion::at(st, n_, n_), full_u_[dofs_.index(n_, 2)]);
    if (needK && P[2] != 0.0 && dth[1] != 0.0) {
      const int eq = dofs_.equation(dofs_.index(n_, 2));
      if (eq >= 0) J->coeffRef(eq, eq) -= c.K * P[2] * dth[1];
    }
    if (R) {
      full_R_[dofs_.index(n_, 0)] -= P[0];
      full_R_[dofs_.index(n_, 1)] -= P[1];
      full_R_[dofs_.index(n_, 2)] -= P[2] * dth[0];
      R->resize(dofs_.num_free());
      for (int i = 0; i < dofs_.num_free(); ++i) (*R)[i] = full_R_[dofs_.global_of_equation(i)];
    }
  }

  /// Tip load vector (f1, f2, M) at time t.
  Eigen::Vector3d tip_load(double t) const {
    Eigen::Vector3d P = Eigen::Vector3d::Zero();
    for (const auto& l : loads_) P += l.history(t) * Eigen::Vector3d(l.f1, l.f2, l.moment);
    return P;
  }

  /// Rayleigh coefficients at this instant (constant or Yuh & Young (6.1.1)).
  void damping_coefficients(const AxialState& st, double& alpha, double& beta) const {
    alpha = beta = 0.0;
    if (opt_.damping == SlidingDamping::Rayleigh) {
      alpha = opt_.alpha;
      beta = opt_.beta;
    } else if (opt_.damping == SlidingDamping::YuhYoung) {
      // omega_i = beta_i^2 c / L^2, c = sqrt(EI / rhoA); 2 zeta_i omega_i = k_i / (2 L^2) = alpha + beta omega_i^2
      const auto& s = element_.section();
      const double cc = std::sqrt(s.EI() / (s.rho * s.A));
      const double L2 = st.L * st.L;
      const double w1 = beta1_ * beta1_ * cc / L2, w2 = beta2_ * beta2_ * cc / L2;
      const double r1 = yuh_young_rate(opt_.yuh_young_k1, st.L), r2 = yuh_young_rate(opt_.yuh_young_k2, st.L);
      beta = (r2 - r1) / (w2 * w2 - w1 * w1);
      alpha = r1 - beta * w1 * w1;
      if (alpha < 0.0) {  // keep the damping dissipative: fall back to stiffness-proportional
        alpha = 0.0;
        beta = r1 / (w1 * w1);
      }
    }
  }

  /// Outputs at a converged state (free-DOF vectors).
  SlidingOutputs outputs(double t, const Vector& u, const Vector& v, const Vector& a) {
    dofs_.scatter_free(u, full_u_);
    dofs_.scatter_free(v, full_v_);
    dofs_.scatter_free(a, full_a_);
    const AxialState st = motion_.at(t);
    SlidingOutputs o;
    o.L = st.L;
    o.V = st.V;
    o.dV = st.dV;
    o.tip_u1 = full_u_[dofs_.index(n_, 0)];
    o.tip_u2 = full_u_[dofs_.index(n_, 1)];
    o.tip_theta = E::rotation(SlidingElementMotion::at(st, n_, n_), full_u_[dofs_.index(n_, 2)]);
    if (opt_.far_end_clamped) {
      o.tip_deflection = (n_ % 2 == 0) ? full_u_[dofs_.index(n_ / 2, 1)]
                                       : 0.5 * (full_u_[dofs_.index(n_ / 2, 1)] + full_u_[dofs_.index(n_ / 2 + 1, 1)]);
    } else {
      o.tip_deflection = o.tip_u2;
    }
    const auto& s = element_.section();
    const double rhoA = s.rho * s.A;
    const double LB = std::max(total_length(), st.L);
    const Eigen::Vector2d g = element_.gravity();
    // Rigid part inside the channel: T = 1/2 rhoA (LB - L) V^2, potential rhoA g1 (LB - L)^2 / 2,
    // its Lagrange equation gives rhoA [(LB - L)(dV - g1) - V^2 / 2].
    o.kinetic = 0.5 * rhoA * (LB - st.L) * st.V * st.V;
    o.gravity = 0.5 * rhoA * g.x() * (LB - st.L) * (LB - st.L);
    o.drive_force = rhoA * ((LB - st.L) * (st.dV - g.x()) - 0.5 * st.V * st.V);
    double alpha = 0.0, beta = 0.0;
    damping_coefficients(st, alpha, beta);
    Vec6 q, qd, qdd;
    for (int e = 1; e <= n_; ++e) {
      gather(e, full_u_, q);
      gather(e, full_v_, qd);
      gather(e, full_a_, qdd);
      const SlidingElementMotion m = SlidingElementMotion::at(st, e, n_);
      if constexpr (detail::has_sliding_energies<E>::value) {
        const SlidingElementEnergies en = element_.energies(m, q, qd, qdd);  // one pass, closed forms
        o.kinetic += en.kinetic;
        o.strain += en.strain;
        o.gravity += en.gravity;
        o.drive_force += en.drive_force;
      } else {
        o.kinetic += element_.kinetic_energy(m, q, qd);
        o.strain += element_.strain_energy(m, q);
        o.gravity += element_.gravity_energy(m, q);
        o.drive_force += element_.drive_force(m, q, qd, qdd);
      }
      if (alpha > 0.0 || beta > 0.0) {
        Vec6 fd = damping_matrix(m, q, alpha, beta) * qd;
        if (beta > 0.0) add_damping_rate_offset(m, q, beta, fd);
        o.damping_power += qd.dot(fd);  // power of the damping force on the DOFs
      }
    }
    if (has_tip_body()) {
      // The tip body at x = (L + u1, u2) with velocity (V + u1', u2') and rotation theta(dof3).
      const double m = opt_.tip_mass, Jr = opt_.tip_rotary_inertia;
      const double v1 = full_v_[dofs_.index(n_, 0)], v2 = full_v_[dofs_.index(n_, 1)];
      const double a1 = full_a_[dofs_.index(n_, 0)];
      const double w = E::rotation_derivatives(SlidingElementMotion::at(st, n_, n_), full_u_[dofs_.index(n_, 2)])[0] *
                       full_v_[dofs_.index(n_, 2)];
      o.kinetic += 0.5 * m * ((st.V + v1) * (st.V + v1) + v2 * v2) + 0.5 * Jr * w * w;
      o.gravity -= m * (g.x() * (st.L + o.tip_u1) + g.y() * o.tip_u2);
      o.drive_force += m * (st.dV + a1 - g.x());  // d/dt dT/dV + dVg/dL
    }
    o.drive_power = o.drive_force * st.V;
    const Eigen::Vector3d P = tip_load(t);
    const Eigen::Vector2d dth = E::rotation_derivatives(SlidingElementMotion::at(st, n_, n_), full_u_[dofs_.index(n_, 2)]);
    o.load_power = P[0] * full_v_[dofs_.index(n_, 0)] + P[1] * full_v_[dofs_.index(n_, 1)] +
                   P[2] * dth[0] * full_v_[dofs_.index(n_, 2)];  // M dtheta/dt
    return o;
  }

  /// The force (f1 along J1, f2 across) and moment the channel exerts on the beam at the
  /// exit, at the state (t, u, v, a): the equations of the clamped exit DOFs, whose residual
  /// holds the elastic, inertia (with the momentum carried through the exit by the moving
  /// mesh), gravity and damping forces there. Reaction + loads + weight = the rate of
  /// momentum of the free part (tests/sliding/exit_reaction.test.cpp).
  Eigen::Vector3d exit_reaction(double t, const Vector& u, const Vector& v, const Vector& a) {
    Vector R;
    evaluate(t, u, v, a, true, JacobianCoefficients{}, &R, nullptr);
    // A slope DOF's generalized force is the moment times dtheta/ddof3 (1 at the exit, where it is 0).
    const double dth = E::rotation_derivatives(SlidingElementMotion::at(motion_.at(t), 1, n_), 0.0)[0];
    return {full_R_[dofs_.index(0, 0)], full_R_[dofs_.index(0, 1)], full_R_[dofs_.index(0, 2)] / dth};
  }

  // --- the discrete-step seam (fem/discrete_step.hpp): integrator = "energy-conserving" ---
  // Not virtual here: SlidingStepSystem (sliding/sliding_step_system.hpp) puts them on the
  // seam, so that only the programs that register that integrator compile the step kernel
  // (its nested-dual Jacobian costs minutes of compile time in every translation unit).
  int step_size() const { return size(); }
  Matrix make_step_jacobian() const { return assembler_.make_matrix(); }
  std::string discrete_step_unsupported() const {
    if constexpr (!detail::has_lagrangian_parts<E>::value)
      return "the sliding element has no templated Lagrangian (lagrangian_parts) to take discrete gradients of; use "
             "sliding.formulation = \"cc\"";
    // (D36) takes the tip rotation as the third DOF itself (theta' = dof3', a constant mass)
    const Eigen::Vector2d r = E::rotation_derivatives(SlidingElementMotion{}, 0.5);
    if (opt_.tip_rotary_inertia > 0.0 && (r[0] != 1.0 || r[1] != 0.0))
      return "a tip body's rotary inertia needs a rotation DOF (the element's third DOF is a slope); use \"generalized-alpha\"";
    return {};
  }
  void evaluate_step(const DiscreteStep& st, const Vector& u1, const JacobianCoefficients&, Vector* R, Matrix* J) {
    step_pass(st, u1, R, J, nullptr);
  }
  StepBalance step_balance(const DiscreteStep& st, const Vector& u1) {
    StepBalance b;
    step_pass(st, u1, nullptr, nullptr, &b);
    return b;
  }

  /// Full nodal displacement vector (channel frame) from the free vector.
  Eigen::VectorXd full(const Vector& u) const { return dofs_.expand(u); }

  /// The channel-frame shape at (t, u): node k is the material at the mesh point
  /// s_k = k L(t)/n, at x1 = s_k + u1, x2 = u2, its section rotated by theta from J1
  /// (E::rotation of the third DOF: a rotation or a slope). Fills time, u1, u2, theta,
  /// x1, x2; ChannelPlacement::place adds the global x, y (sliding/sliding_run.hpp).
  void nodal_shape(double t, const Vector& u, NodalShape2D& shape) {
    dofs_.scatter_free(u, full_u_);
    const AxialState st = motion_.at(t);
    shape.resize(n_ + 1, true);
    shape.time = t;
    for (int k = 0; k <= n_; ++k) {
      const double s = st.L * (static_cast<double>(k) / n_);  // exactly L at the tip (k = n)
      shape.u1[k] = full_u_[dofs_.index(k, 0)];
      shape.u2[k] = full_u_[dofs_.index(k, 1)];
      shape.theta[k] = E::rotation(SlidingElementMotion::at(st, std::max(k, 1), n_), full_u_[dofs_.index(k, 2)]);
      shape.x1[k] = s + shape.u1[k];
      shape.x2[k] = shape.u2[k];
    }
  }

  /// The section forces at both ends of every element at (t, u), in the element's
  /// co-rotated axes in the channel frame (e1 along the deformed chord between the mesh
  /// points; convention of fem/element_forces.hpp). Element k (0 at the exit, n - 1 at the
  /// tip) is the kernel's element k + 1. The end forces are the element's static residual
  /// (dynamic = false: its elastic force minus its own weight's generalized load), i.e. the
  /// forces its neighbours exert on it when it is in equilibrium with its weight; inertia,
  /// the convective (sliding) terms and damping are not in them. A slope DOF's generalized
  /// force is divided by dtheta/ddof3 at that node to give the moment (as exit_reaction), so
  /// element 0's end 1 is minus the static exit reaction in the element's axes.
  void element_forces(double t, const Vector& u, ElementForces2D& forces) {
    dofs_.scatter_free(u, full_u_);
    const AxialState st = motion_.at(t);
    forces.resize(n_);
    forces.time = t;
    const Vec6 zero = Vec6::Zero();
    Vec6 q, Re;
    for (int e = 1; e <= n_; ++e) {
      gather(e, full_u_, q);
      const SlidingElementMotion m = SlidingElementMotion::at(st, e, n_);
      element_.evaluate(m, q, zero, zero, false, Re, nullptr, nullptr, nullptr);
      const double dth1 = E::rotation_derivatives(m, q[2])[0], dth2 = E::rotation_derivatives(m, q[5])[0];
      const Eigen::Vector2d d(m.lo + q[3] - q[0], q[4] - q[1]);  // chord: mesh points s, s + lo displaced
      const double l = d.norm();
      forces.set(e - 1, end_sections_from_end_forces(Eigen::Vector3d(Re[0], Re[1], Re[2] / dth1),
                                                     Eigen::Vector3d(Re[3], Re[4], Re[5] / dth2), d.x() / l, d.y() / l));
    }
  }

 private:
  bool has_tip_body() const noexcept { return opt_.tip_mass > 0.0 || opt_.tip_rotary_inertia > 0.0; }
  /// The tip body's Lagrange equations on the tip DOFs: T = 1/2 m |(V + u1', u2')|^2 +
  /// 1/2 J theta'^2, potential -m g.(L + u1, u2) (channel frame, the tip material point
  /// does not flow: g = 0 there), so m (dV + u1'') - m g1, m u2'' - m g2 and, with
  /// theta = r(q3), J (r'^2 q3'' + r' r'' q3'^2) (r' = 1, r'' = 0 for the co-rotational
  /// rotation DOF; for a slope DOF the small q3-derivative of that term is left out of K).
  void add_tip_body(const AxialState& st, bool dynamic, const JacobianCoefficients& c, bool residual, Matrix* J) {
    const double m = opt_.tip_mass, Jr = opt_.tip_rotary_inertia;
    const Eigen::Vector2d g = element_.gravity();
    const int i1 = dofs_.index(n_, 0), i2 = dofs_.index(n_, 1), i3 = dofs_.index(n_, 2);
    const Eigen::Vector2d r = E::rotation_derivatives(SlidingElementMotion::at(st, n_, n_), full_u_[i3]);
    if (residual) {
      full_R_[i1] -= m * g.x();
      full_R_[i2] -= m * g.y();
      if (dynamic) {
        full_R_[i1] += m * (st.dV + full_a_[i1]);
        full_R_[i2] += m * full_a_[i2];
        full_R_[i3] += Jr * (r[0] * r[0] * full_a_[i3] + r[0] * r[1] * full_v_[i3] * full_v_[i3]);
      }
    }
    if (!J || !dynamic) return;
    const auto add = [&](int global_dof, double value) {
      const int eq = dofs_.equation(global_dof);
      if (eq >= 0 && value != 0.0) J->coeffRef(eq, eq) += value;
    };
    add(i1, c.M * m);
    add(i2, c.M * m);
    add(i3, c.M * Jr * r[0] * r[0] + c.C * 2.0 * Jr * r[0] * r[1] * full_v_[i3]);
  }
  /// One pass over the elements for the step residual (D29) and its exact Jacobian dR/du1
  /// (the damping matrix's q-dependence left out, as in evaluate, and that of K_d in the
  /// numerical dissipation (D34)), or for the audit (D30), (D35).
  void step_pass(const DiscreteStep& st, const Vector& u1, Vector* R, Matrix* J, StepBalance* audit) {
    if constexpr (!detail::has_lagrangian_parts<E>::value) {
      (void)st, (void)u1, (void)R, (void)J, (void)audit;
      throw std::logic_error("SlidingBeamSystem::evaluate_step: " + discrete_step_unsupported());
    } else {
      const double h = st.h, t0 = st.t0, t1 = st.t0 + h, xi = st.xi;
      dofs_.scatter_free(*st.u0, step_u0_);
      dofs_.scatter_free(u1, full_u_);
      dofs_.scatter_free(*st.v0, step_v0_);
      // (D1); prescribed DOFs stay 0
      if (xi == 0.0)
        step_v1_ = 2.0 * (full_u_ - step_u0_) / h - step_v0_;
      else
        step_v1_ = ((full_u_ - step_u0_) / h - (0.5 - xi) * step_v0_) / st.a();
      const AxialState A0 = motion_.at(t0), A1 = motion_.at(t1), Am = motion_.at(t0 + 0.5 * h);
      check_state(A0, t0);
      check_state(A1, t1);
      double alpha = 0.0, beta = 0.0;
      damping_coefficients(Am, alpha, beta);  // damping at the mid-step state: its work is >= 0 (D29)
      if (R) full_R_.setZero();
      if (J) SparseAssembler::set_zero(*J);
      SlidingStepElementInput in;
      in.L0 = A0.L;
      in.L1 = A1.L;
      in.V0 = A0.V;
      in.V1 = A1.V;
      in.h = h;
      in.dv_dq = xi == 0.0 ? 2.0 / h : 1.0 / (st.a() * h);
      in.xi = xi;
      in.audit = audit != nullptr;
      SlidingStepElementOutput out;
      double F_bar = 0.0, dpL = 0.0, W_damp = 0.0, W_num = 0.0, E0 = 0.0, E1 = 0.0;
      Vec6 Re;
      Mat6 Je;
      for (int e = 1; e <= n_; ++e) {
        gather(e, step_u0_, in.q0);
        gather(e, full_u_, in.q1);
        gather(e, step_v0_, in.v0);
        gather(e, step_v1_, in.v1);
        sliding_step_element(element_, SlidingElementMotion::at(A0, e, n_), in, out);
        Re = out.r.template head<6>();
        Je = out.J.template topRows<6>();
        if (alpha > 0.0 || beta > 0.0) {
          const SlidingElementMotion mm = SlidingElementMotion::at(Am, e, n_);
          const Vec6 qm = 0.5 * (in.q0 + in.q1), dq = in.q1 - in.q0;
          const Mat6 Cd = damping_matrix(mm, qm, alpha, beta);
          Vec6 fd = Cd * (dq / h);
          if (beta > 0.0) add_damping_rate_offset(mm, qm, beta, fd);
          Re += fd;
          Je += Cd / h;
          W_damp += dq.dot(fd);
        }
        if (xi > 0.0) {
          // (D34): the strain part of the numerical dissipation, xi K_d(q_m) dq with K_d the
          // element's PSD stiffness-damping matrix (B^T K_l B for CC), its q-dependence left out of J.
          const SlidingElementMotion mm = SlidingElementMotion::at(Am, e, n_);
          const Vec6 qm = 0.5 * (in.q0 + in.q1), dq = in.q1 - in.q0;
          const Mat6 Kd = element_.stiffness_damping_matrix(mm, qm);
          const Vec6 fn = xi * (Kd * dq);
          Re += fn;
          Je += xi * Kd;
          W_num += dq.dot(fn) + out.kinetic_dissipation;
        }
        F_bar += out.r[6];
        dpL += out.pL1 - out.pL0;
        E0 += out.T0 + out.Pi0 + out.Vg0;
        E1 += out.T1 + out.Pi1 + out.Vg1;
        if (R)
          for (int i = 0; i < 6; ++i) full_R_[global(e, i)] += Re[i];
        if (J) assembler_.scatter(e - 1, Je, *J);
      }
      const int tip[3] = {dofs_.index(n_, 0), dofs_.index(n_, 1), dofs_.index(n_, 2)};
      if (has_tip_body()) {
        // (D36): the tip body in the extended coordinates (u1, u2, theta; L) of the tip node,
        // T = 1/2 m |(V + u1', u2')|^2 + 1/2 J theta'^2 with a CONSTANT mass (no configuration
        // term) and Vg = -m g.(L + u1, u2), linear (its gradient is its discrete gradient):
        // rows (p1 - p0)/h + grad Vg, with the L row (the body's part of F_bar) equal to the u1 row.
        const double m = opt_.tip_mass, Jr = opt_.tip_rotary_inertia;
        const Eigen::Vector2d g = element_.gravity();
        const double w0 = A0.V + step_v0_[tip[0]], w1 = A1.V + step_v1_[tip[0]];  // the body's axial speed
        const double r1 = m * (w1 - w0) / h - m * g.x(), r2 = m * (step_v1_[tip[1]] - step_v0_[tip[1]]) / h - m * g.y();
        const double r3 = Jr * (step_v1_[tip[2]] - step_v0_[tip[2]]) / h;
        if (R) {
          full_R_[tip[0]] += r1;
          full_R_[tip[1]] += r2;
          full_R_[tip[2]] += r3;
        }
        if (J) {
          const double c = in.dv_dq / h;
          const double diag[3] = {m * c, m * c, Jr * c};
          for (int k = 0; k < 3; ++k) {
            const int eq = dofs_.equation(tip[k]);
            if (eq >= 0 && diag[k] != 0.0) J->coeffRef(eq, eq) += diag[k];
          }
        }
        F_bar += r1;
        dpL += m * (w1 - w0);
        auto body_energy = [&](const AxialState& a, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
          const double w = a.V + v[tip[0]];
          return 0.5 * m * (w * w + v[tip[1]] * v[tip[1]]) + 0.5 * Jr * v[tip[2]] * v[tip[2]] -
                 m * (g.x() * (a.L + u[tip[0]]) + g.y() * u[tip[1]]);
        };
        E0 += body_energy(A0, step_u0_, step_v0_);
        E1 += body_energy(A1, full_u_, step_v1_);
        if (xi > 0.0) {  // xi dzd^T M dzd of (D33) with the body's constant M
          const double d1 = w1 - w0, d2 = step_v1_[tip[1]] - step_v0_[tip[1]], d3 = step_v1_[tip[2]] - step_v0_[tip[2]];
          W_num += xi * (m * (d1 * d1 + d2 * d2) + Jr * d3 * d3);
        }
      }
      // Tip loads: the step average (the tip moment on the rotation DOF, dtheta/ddof3 = 1 for CC).
      const Eigen::Vector3d P = 0.5 * (tip_load(t0) + tip_load(t1));
      if (R) {
        for (int c = 0; c < 3; ++c) full_R_[tip[c]] -= P[c];
        R->resize(dofs_.num_free());
        for (int i = 0; i < dofs_.num_free(); ++i) (*R)[i] = full_R_[dofs_.global_of_equation(i)];
      }
      if (audit) {
        // The rigid part in the channel, exactly: its energy change is work of the drive.
        const auto& s = element_.section();
        const double rhoA = s.rho * s.A, g1 = element_.gravity().x();
        auto rigid = [&](const AxialState& a) {
          const double LB = std::max(total_length(), a.L);
          return 0.5 * rhoA * (LB - a.L) * a.V * a.V + 0.5 * rhoA * g1 * (LB - a.L) * (LB - a.L);
        };
        // delta_xi of (D33) (delta of (D28) for xi = 0)
        const double dL = A1.L - A0.L,
                     delta = xi == 0.0 ? dL - 0.5 * h * (A0.V + A1.V) : dL - h * ((0.5 - xi) * A0.V + (0.5 + xi) * A1.V);
        audit->E0 = E0 + rigid(A0);
        audit->E1 = E1 + rigid(A1);
        audit->drive_work = dL * F_bar - delta * dpL / h + rigid(A1) - rigid(A0);  // (D30), (D35)
        audit->damping_work = W_damp;
        audit->numerical_dissipation = W_num;
        double W = 0.0;
        for (int c = 0; c < 3; ++c)
          if (dofs_.equation(tip[c]) >= 0) W += P[c] * (full_u_[tip[c]] - step_u0_[tip[c]]);
        audit->load_work = W;
      }
    }
  }

  int global(int e, int i) const noexcept { return dofs_.index(e - 1 + i / 3, i % 3); }
  void gather(int e, const Eigen::VectorXd& full, Vec6& x) const {
    for (int i = 0; i < 6; ++i) x[i] = full[global(e, i)];
  }
  void add_damping_rate_offset(const SlidingElementMotion& m, const Vec6& q, double beta, Vec6& f) const {
    if constexpr (detail::has_rate_offset<E>::value) f.noalias() += beta * element_.stiffness_damping_rate_offset(m, q);
  }
  Mat6 damping_matrix(const SlidingElementMotion& m, const Vec6& q, double alpha, double beta) const {
    Mat6 Cd = Mat6::Zero();
    if (alpha > 0.0) Cd += alpha * element_.mass_matrix(m, Vec6(Vec6::Zero()));
    if (beta > 0.0) Cd += beta * element_.stiffness_damping_matrix(m, q);
    return Cd;
  }
  static void check_state(const AxialState& st, double t) {
    if (!(st.L > 0.0) || !std::isfinite(st.L) || !std::isfinite(st.V) || !std::isfinite(st.dV))
      throw AnalysisError("axial motion at t = " + detail::format_value(t) + " gives L = " + detail::format_value(st.L) +
                          ", V = " + detail::format_value(st.V) + ": outside the allowed range");
  }

  E element_;
  AxialMotion motion_;
  // cantilever eigenvalues of modes 1, 2 (the Rayleigh pair of Yuh & Young's law)
  double beta1_ = beam_eigenvalue(BeamSupport::Cantilever, 1), beta2_ = beam_eigenvalue(BeamSupport::Cantilever, 2);
  SlidingBeamOptions opt_;
  std::vector<SlidingTipLoad> loads_;
  DofMap dofs_;
  SparseAssembler assembler_;
  int n_ = 0;
  double LB_ = 0.0;
  Eigen::VectorXd full_u_, full_v_, full_a_, full_R_;
  Eigen::VectorXd step_u0_, step_v0_, step_v1_;  ///< scratch of the discrete step
};

}  // namespace slidebeam
