// The energy-conserving step of sliding beams, compiled in its own translation unit
// (sliding/sliding_step_system.hpp: its exact Jacobian takes minutes to compile), so that it
// builds beside main.cpp instead of after it.
#include "slidebeam/sliding/sliding_step_system.hpp"

namespace slidebeam::app {
void register_sliding_step() noexcept { register_sliding_energy_conserving(); }
}  // namespace slidebeam::app
