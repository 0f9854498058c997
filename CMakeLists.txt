cmake_minimum_required(VERSION 3.20)
project(slidebeam VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Geometrically nonlinear and sliding beams: header-only FE engine")

if(NOT DEFINED PROJECT_IS_TOP_LEVEL)
  string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PROJECT_IS_TOP_LEVEL)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SLIDEBEAM_BUILD_TESTS "Build the C++ tests" ${PROJECT_IS_TOP_LEVEL})
option(SLIDEBEAM_BUILD_APPS "Build the slidebeam CLI" ${PROJECT_IS_TOP_LEVEL})
option(SLIDEBEAM_BUILD_BENCHMARKS "Build the benchmark executables" ${PROJECT_IS_TOP_LEVEL})
option(SLIDEBEAM_BUILD_PYTHON "Build the pybind11 module" OFF)
option(SLIDEBEAM_INSTALL_HEADERS "Install headers and the CMake package" ON)
option(SLIDEBEAM_SANITIZE "Build tests with AddressSanitizer and UBSan" OFF)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The library: header-only, one INTERFACE target.
add_library(slidebeam INTERFACE)
add_library(slidebeam::slidebeam ALIAS slidebeam)
target_include_directories(slidebeam INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(slidebeam INTERFACE cxx_std_17)
target_link_libraries(slidebeam INTERFACE Eigen3::Eigen)

# Case files and the CLI front end (io/, app/ headers) need toml++ and CLI11.
find_package(tomlplusplus QUIET)
find_package(CLI11 QUIET)
if(tomlplusplus_FOUND)
  add_library(slidebeam_io INTERFACE)
  add_library(slidebeam::io ALIAS slidebeam_io)
  set_target_properties(slidebeam_io PROPERTIES EXPORT_NAME io)
  target_link_libraries(slidebeam_io INTERFACE slidebeam tomlplusplus::tomlplusplus)
endif()

# Optional SUNDIALS IDA integrator: target slidebeam::ida when SUNDIALS is found.
include(cmake/ida.cmake OPTIONAL)

if(SLIDEBEAM_SANITIZE)
  set(SLIDEBEAM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
endif()

if(SLIDEBEAM_BUILD_APPS OR SLIDEBEAM_BUILD_PYTHON)
  if(NOT tomlplusplus_FOUND OR NOT CLI11_FOUND)
    message(FATAL_ERROR "The CLI and the Python module need toml++ and CLI11 (Debian: libtomlplusplus-dev libcli11-dev)")
  endif()
endif()

if(SLIDEBEAM_BUILD_APPS OR SLIDEBEAM_BUILD_PYTHON)
  add_subdirectory(apps)
endif()
if(SLIDEBEAM_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
if(SLIDEBEAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SLIDEBEAM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Installation: headers + package config (find_package(slidebeam CONFIG)).
if(NOT SLIDEBEAM_INSTALL_HEADERS)
  return()
endif()
include(CMakePackageConfigHelpers)
set(SLIDEBEAM_CMAKE_DIR ${CMAKE_INSTALL_DATAROOTDIR}/cmake/slidebeam)
install(DIRECTORY include/slidebeam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_export_targets slidebeam)
if(TARGET slidebeam_io)
  list(APPEND _export_targets slidebeam_io)
endif()
install(TARGETS ${_export_targets} EXPORT slidebeamTargets)
install(EXPORT slidebeamTargets NAMESPACE slidebeam:: DESTINATION ${SLIDEBEAM_CMAKE_DIR})
# IDA in its own export set, so the main targets never refer to SUNDIALS:: targets.
if(TARGET slidebeam_ida)
  install(TARGETS slidebeam_ida EXPORT slidebeamIdaTargets)
  install(EXPORT slidebeamIdaTargets NAMESPACE slidebeam:: DESTINATION ${SLIDEBEAM_CMAKE_DIR})
endif()
configure_package_config_file(cmake/slidebeamConfig.cmake.in
  ${PROJECT_BINARY_DIR}/slidebeamConfig.cmake INSTALL_DESTINATION ${SLIDEBEAM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/slidebeamConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/slidebeamConfig.cmake ${PROJECT_BINARY_DIR}/slidebeamConfigVersion.cmake
  DESTINATION ${SLIDEBEAM_CMAKE_DIR})
