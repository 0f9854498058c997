# slidebeam benchmarks (issue #8). Every executable prints JSON lines on stdout; see
# benchmarks/README.md and docs/performance.md. Benchmarks report ratios measured in one
# run; nothing here asserts on time.
#
#   bench_end_to_end  Newmark + Newton cantilever (plain C++, no dependency)
#   bench_sliding     sliding-beam kernel and reverse-spaghetti run (plain C++)
#   bench_ul3d        3D updated Lagrangian kernel and the 45-degree bend, n = 8 ... (plain C++)
#   bench_galerkin    Galerkin modal model of the reverse spaghetti, N = 4 ... 16 (case layer, toml++)
#   bench_kernels     element kernels (Google Benchmark)
#   bench_assembly    assembly of K, C, M and R, n = 10 ... 1e5 (Google Benchmark)
#
# Google Benchmark is optional: when it is missing its targets are skipped with a message
# and the build goes on.

add_executable(bench_end_to_end bench_end_to_end.cpp)
target_link_libraries(bench_end_to_end PRIVATE slidebeam::slidebeam)
target_compile_options(bench_end_to_end PRIVATE -Wall -Wextra)

add_executable(bench_ul3d bench_ul3d.cpp)
target_link_libraries(bench_ul3d PRIVATE slidebeam::slidebeam)
target_compile_options(bench_ul3d PRIVATE -Wall -Wextra)

add_executable(bench_sliding bench_sliding.cpp)
target_link_libraries(bench_sliding PRIVATE slidebeam::slidebeam)
target_compile_options(bench_sliding PRIVATE -Wall -Wextra)

if(TARGET slidebeam::io)  # needs toml++ (the case layer)
  add_executable(bench_galerkin bench_galerkin.cpp)
  target_link_libraries(bench_galerkin PRIVATE slidebeam::io)
  target_compile_definitions(bench_galerkin PRIVATE SLIDEBEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(bench_galerkin PRIVATE -Wall -Wextra)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  foreach(_b bench_kernels bench_assembly)
    add_executable(${_b} ${_b}.cpp)
    target_link_libraries(${_b} PRIVATE slidebeam::slidebeam benchmark::benchmark)
    target_compile_options(${_b} PRIVATE -Wall -Wextra)
  endforeach()
else()
  message(STATUS "slidebeam: Google Benchmark not found (Debian: libbenchmark-dev): "
                 "skipping bench_kernels and bench_assembly; bench_end_to_end is still built")
endif()

# Smoke runs (ctest -L benchmark): each executable runs a tiny case to completion and prints
# its JSON summary, so a benchmark that stops building or running shows in the test suite.
# Times are not looked at.
if(SLIDEBEAM_BUILD_TESTS)
  add_test(NAME bench_end_to_end_smoke COMMAND bench_end_to_end --n 10 --steps 20 --reps 1)
  set_tests_properties(bench_end_to_end_smoke PROPERTIES LABELS benchmark
                       PASS_REGULAR_EXPRESSION "\"benchmark\":\"end_to_end_summary\".*\"completed\":true")
  add_test(NAME bench_ul3d_smoke COMMAND bench_ul3d --n 4 --kernel-seconds 0.01)
  set_tests_properties(bench_ul3d_smoke PROPERTIES LABELS benchmark PASS_REGULAR_EXPRESSION "\"benchmark\":\"ul3d_bend45\".*\"completed\":true")
  add_test(NAME bench_sliding_smoke COMMAND bench_sliding --mode run --n 4 --t-end 0.05 --reps 1)
  set_tests_properties(bench_sliding_smoke PROPERTIES LABELS benchmark PASS_REGULAR_EXPRESSION "\"benchmark\":\"sliding_run_summary\".*\"completed\":true")
  if(TARGET bench_galerkin)
    add_test(NAME bench_galerkin_smoke COMMAND bench_galerkin --modes 2,3 --reps 1)
    set_tests_properties(bench_galerkin_smoke PROPERTIES LABELS benchmark
                         PASS_REGULAR_EXPRESSION "\"benchmark\":\"galerkin_summary\".*\"completed\":true")
  endif()
endif()
