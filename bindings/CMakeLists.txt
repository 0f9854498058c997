find_package(Python 3.8 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
# No link-time optimization: the hot loops live inside one translation unit each, and the
# LTO link of the module was the longest serial step of a build (docs/performance.md,
# "Build time"). Defined here, pybind11_add_module leaves it off.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_core MODULE module.cpp modal_bindings.cpp galerkin_bindings.cpp sliding_step.cpp)
target_link_libraries(_core PRIVATE slidebeam_cli)
install(TARGETS _core LIBRARY DESTINATION slidebeam)
