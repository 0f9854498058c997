#pragma once
// integrator = "energy-conserving" for sliding beams: SlidingBeamSystem's discrete step
// (docs/derivations/energy-conserving.md section 8) on the DiscreteStepSystem seam, and the
// run function run_sliding reaches through a registered slot (sliding/sliding_run.hpp), as
// IDA is reached (io/ida_backend.hpp). The step kernel's exact Jacobian by nested dual numbers
// takes minutes to compile; behind the slot only the program's main translation unit, which
// calls register_sliding_energy_conserving() once, compiles it, not every one that runs a case.
#include <Eigen/Core>
#include <functional>
#include <string>

#include "slidebeam/elements/sliding_corotational_beam2d.hpp"
#include "slidebeam/fem/discrete_step.hpp"
#include "slidebeam/sliding/sliding_beam_system.hpp"
#include "slidebeam/sliding/sliding_run.hpp"
#include "slidebeam/solvers/energy_conserving.hpp"

namespace slidebeam {

/// A sliding beam on the discrete-step seam (the system itself stays a ResidualSystem).
template <class E>
class SlidingStepSystem : public DiscreteStepSystem {
 public:
  explicit SlidingStepSystem(SlidingBeamSystem<E>& system) : sys_(system) {}
  int step_size() const override { return sys_.step_size(); }
  std::string discrete_step_unsupported() const override { return sys_.discrete_step_unsupported(); }
  Matrix make_step_jacobian() const override { return sys_.make_step_jacobian(); }
  void evaluate_step(const DiscreteStep& step, const Vector& u1, const JacobianCoefficients& c, Vector* R, Matrix* J) override {
    sys_.evaluate_step(step, u1, c, R, J);
  }
  StepBalance step_balance(const DiscreteStep& step, const Vector& u1) override { return sys_.step_balance(step, u1); }

 private:
  SlidingBeamSystem<E>& sys_;
};

/// The registered run: EnergyConservingIntegrator on the co-rotational sliding beam.
inline DynamicResult run_sliding_energy_conserving_cc(SlidingBeamSystem<SlidingCorotationalBeam2D>& sys, const EnergyConservingSettings& s,
                                                      const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                                      const std::function<void(const DynamicState&)>& observer,
                                                      const std::function<void(double, const StepBalance&)>& audit) {
  SlidingStepSystem<SlidingCorotationalBeam2D> step(sys);
  EnergyConservingIntegrator ec(step, s);
  return ec.run(u0, v0, observer, audit);
}

/// Makes integrator = "energy-conserving" available to this program's sliding runs.
inline void register_sliding_energy_conserving() noexcept { sliding_energy_conserving_slot() = &run_sliding_energy_conserving_cc; }

}  // namespace slidebeam
