// One Catch2 executable for every *.test.cpp (tests/ mirrors include/slidebeam/).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "slidebeam/sliding/sliding_step_system.hpp"
#if defined(SLIDEBEAM_HAVE_IDA)  // set by the CMake target slidebeam::ida
#include "slidebeam/io/case_ida.hpp"
#endif

int main(int argc, char** argv) {
  slidebeam::register_sliding_energy_conserving();
#if defined(SLIDEBEAM_HAVE_IDA)
  slidebeam::io::register_ida_backend();
#endif
  return Catch::Session().run(argc, argv);
}
