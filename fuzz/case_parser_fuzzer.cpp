// libFuzzer target for case files: arbitrary bytes go through io::parse_case (TOML syntax,
// every key, type and range check, the motion over the span), then, for a case that
// parses, the model build and one residual + Jacobian evaluation at the initial state:
//   frame     io::build_model -> BeamSystem2D (supports, connectivity, DOF numbering, sparse
//             pattern), the [initial] vectors (io::initial_vector), R and J at u = 0;
//   frame3d   io::build_model3d -> BeamSystem3D, R and J at u = 0;
//   sliding   the element of sliding.formulation -> SlidingBeamSystem (check_motion as
//             run_sliding does), R and J at t_start, u = v = a = 0, static and dynamic;
//   galerkin  GalerkinSlidingBeam (mode integrals, nonlinear tensors), the modal initial
//             state (io::galerkin_initial_state), R and J at tau(t_start), and one
//             right-hand side of the first-order form rk45 integrates (SecondOrderODE).
// No time step, static solve or preload iteration runs (each input stays fast).
// The only acceptable failures are slidebeam::InputError (bad input) and
// slidebeam::AnalysisError (a model that cannot be evaluated, e.g. an axial motion
// outside its range); any other exception escapes and aborts, and that, a crash, a
// sanitizer report, a hang or excessive memory is a finding.
//
// Build and run: fuzz/build.sh, then fuzz/run.sh [seconds] (see the comments there).
#include <cstddef>
#include <cstdint>
#include <string>

#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/frame/beam_system3d.hpp"
#include "slidebeam/io/case_file.hpp"
#include "slidebeam/io/case_runner.hpp"
#include "slidebeam/solvers/runge_kutta.hpp"

namespace {
namespace sb = slidebeam;
namespace io = slidebeam::io;

// The validators accept meshes of up to 10^5 (sliding) .. 10^7 (frame) elements; building
// one costs seconds and gigabytes, which is by design and not what this target looks for.
// Larger cases are parsed and validated but not built.
constexpr int kMaxNodes = 2001;
constexpr int kMaxModes = 30;  // the Galerkin validator's own limit
// The nonlinear Galerkin tensors cost ~N^5 to build: 8 modes take 1.3 s in this
// instrumented build, 12 modes 7.7 s, 30 modes minutes (release: 8 s, by design).
constexpr int kMaxNonlinearModes = 8;

// Dynamic Jacobian coefficients of a Newmark step (beta = 1/4, gamma = 1/2, dt = 1e-3).
const sb::JacobianCoefficients kDynamic{1.0, 2.0e3, 4.0e6};

void evaluate_at_zero(sb::ResidualSystem& sys, double t, bool dynamic) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(sys.size());
  Eigen::VectorXd R;
  sb::ResidualSystem::Matrix J = sys.make_jacobian();
  sys.evaluate(t, z, z, z, false, sb::JacobianCoefficients{}, &R, &J);
  if (R.size() != sys.size()) __builtin_trap();
  if (dynamic) sys.evaluate(t, z, z, z, true, kDynamic, &R, &J);
}

void check_frame(const io::FrameCase& c) {
  if (c.num_nodes() > kMaxNodes) return;
  (void)io::result_columns(c);
  sb::BeamSystem2D system(io::build_model(c));
  if (system.size() <= 0) __builtin_trap();  // the constructor promises at least one free DOF
  if (c.dynamic) {  // run_dynamic_case's checks of the initial conditions
    (void)io::initial_vector(system, c.dyn.initial_displacement, "displacement");
    (void)io::initial_vector(system, c.dyn.initial_velocity, "velocity");
  }
  evaluate_at_zero(system, c.dynamic ? c.dyn.settings.t_start : 0.0, c.dynamic);
}

void check_frame3d(const io::Frame3DCase& c) {
  if (static_cast<int>(c.nodes.size()) > kMaxNodes) return;
  (void)io::frame3d_columns(c);
  sb::BeamSystem3D system(io::build_model3d(c));
  if (system.size() <= 0) __builtin_trap();
  evaluate_at_zero(system, 0.0, false);
}

template <class E>
void check_sliding_with(const io::SlidingCase& c, const E& element) {
  sb::SlidingBeamSystem<E> sys(element, c.motion.motion, c.options, c.loads);
  sys.check_motion(c.run.time.t_start, c.run.time.t_end);  // as run_sliding before the first step
  if (sys.size() != sb::sliding_free_dofs(c.options)) __builtin_trap();
  evaluate_at_zero(sys, c.run.time.t_start, true);
}

void check_sliding(const io::SlidingCase& c) {
  if (c.options.elements + 1 > kMaxNodes) return;
  switch (c.formulation) {
    case io::SlidingFormulation::Corotational:
      return check_sliding_with(c, sb::SlidingCorotationalBeam2D(c.section, c.measure, c.gravity));
    case io::SlidingFormulation::UpdatedLagrangian:
      return check_sliding_with(c, sb::SlidingULBeam2D(c.section, c.gravity, c.membrane));
    case io::SlidingFormulation::Stretched:
      return check_sliding_with(c, sb::SlidingStretchedBeam2D(c.section, c.gravity, c.membrane));
    case io::SlidingFormulation::Linear:
      return check_sliding_with(c, sb::SlidingLinearBeam2D(c.section, c.gravity, true));
  }
}

void check_galerkin(const io::GalerkinCase& c) {
  if (c.options.modes > kMaxModes) return;
  if (c.options.model == sb::GalerkinModel::Nonlinear && c.options.modes > kMaxNonlinearModes) return;
  (void)io::galerkin_columns(c);
  sb::GalerkinSlidingBeam beam(c.beam, c.motion.motion, c.options);
  Eigen::VectorXd q0, qd0;
  io::galerkin_initial_state(c, beam, q0, qd0);
  const int n = c.options.modes;
  if (beam.size() != n || q0.size() != n || qd0.size() != n) __builtin_trap();
  const double tau0 = beam.tau(c.run.t_start);
  Eigen::VectorXd R;
  sb::ResidualSystem::Matrix J = beam.make_jacobian();
  beam.evaluate(tau0, q0, qd0, Eigen::VectorXd::Zero(n), true, kDynamic, &R, &J);
  sb::SecondOrderODE ode(beam);  // rk45's right-hand side y' = [v; -M^-1 r]
  Eigen::VectorXd y(2 * n), dy(2 * n);
  y << q0, qd0;
  ode(tau0, y, dy);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const io::CaseSpec c = io::parse_case(text, "fuzz.toml");
    switch (c.kind()) {
      case io::CaseModel::Frame: check_frame(c.frame()); break;
      case io::CaseModel::Frame3D: check_frame3d(c.frame3d()); break;
      case io::CaseModel::Sliding: check_sliding(c.sliding()); break;
      case io::CaseModel::Galerkin: check_galerkin(c.galerkin()); break;
    }
  } catch (const sb::InputError&) {
    // rejected input: the expected outcome for almost every mutation
  } catch (const sb::AnalysisError&) {
    // a parsed model that cannot be evaluated (reported as exit 3 by the CLI)
  }
  return 0;
}
