// The native slidebeam CLI: all behaviour lives in cli.hpp (shared with Python).
#include "cli.hpp"
#if defined(SLIDEBEAM_HAVE_IDA)  // set by the CMake target slidebeam::ida
#include "slidebeam/io/case_ida.hpp"
#endif

namespace slidebeam::app {
void register_sliding_step() noexcept;  // sliding_step.cpp
}

int main(int argc, char** argv) {
  slidebeam::app::register_sliding_step();
#if defined(SLIDEBEAM_HAVE_IDA)
  slidebeam::io::register_ida_backend();
#endif
  return slidebeam::app::run_cli(argc, argv);
}
