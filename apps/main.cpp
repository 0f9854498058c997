// The native slidebeam CLI: all behaviour lives in cli.hpp (shared with Python).
#include "cli.hpp"
#if defined(SLIDEBEAM_HAVE_IDA)  // set by the CMake target slidebeam::ida
#include "slidebeam/io/case_ida.hpp"
#endif

int main(int argc, char** argv) {
#if defined(SLIDEBEAM_HAVE_IDA)
  slidebeam::io::register_ida_backend();
#endif
  return slidebeam::app::run_cli(argc, argv);
}
