// The native slidebeam CLI: all behaviour lives in cli.hpp (shared with Python).
#include "cli.hpp"

int main(int argc, char** argv) { return slidebeam::app::run_cli(argc, argv); }
