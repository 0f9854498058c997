// The energy-conserving step of sliding beams in its own translation unit of the module
// (sliding/sliding_step_system.hpp: its exact Jacobian takes minutes to compile).
#include "slidebeam/sliding/sliding_step_system.hpp"

void register_sliding_step() noexcept { slidebeam::register_sliding_energy_conserving(); }
