find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB_RECURSE SLIDEBEAM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
add_executable(slidebeam_tests main.cpp ${SLIDEBEAM_TEST_SOURCES})

# Test files that include the same heavy headers share a translation unit: a file that
# includes io/ pays ~35 s of front end and ~50 s of the case runner's code at -O3 however
# small it is, so 20 such files cost 2300 CPU-s of a CI run (docs/performance.md, "Build
# time"). Files are grouped by the layer they reach (io, sliding, frame) in groups of at
# most SLIDEBEAM_TEST_GROUP_SIZE; new files join by what they include. Set
# -DSLIDEBEAM_TEST_GROUP_SIZE=1 for one TU per file (faster rebuilds while editing one test).
set(SLIDEBEAM_TEST_GROUP_SIZE 5 CACHE STRING "test files per translation unit (1: no grouping)")
if(SLIDEBEAM_TEST_GROUP_SIZE GREATER 1)
  set(_groups_io "")
  set(_groups_sliding "")
  set(_groups_frame "")
  foreach(_src IN LISTS SLIDEBEAM_TEST_SOURCES)
    file(STRINGS ${_src} _includes REGEX "^#include \"slidebeam/")
    if(_src MATCHES "no_allocation")
      # replaces the global allocation functions: its own TU
      set_source_files_properties(${_src} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    elseif(_includes MATCHES "slidebeam/io/")
      list(APPEND _groups_io ${_src})
    elseif(_includes MATCHES "slidebeam/(sliding|modal)/")
      list(APPEND _groups_sliding ${_src})
    elseif(_includes MATCHES "slidebeam/(frame|solvers)/")
      list(APPEND _groups_frame ${_src})
    endif()
  endforeach()
  foreach(_layer io sliding frame)
    list(LENGTH _groups_${_layer} _count)
    math(EXPR _ngroups "(${_count} + ${SLIDEBEAM_TEST_GROUP_SIZE} - 1) / ${SLIDEBEAM_TEST_GROUP_SIZE}")
    set(_k 0)
    foreach(_src IN LISTS _groups_${_layer})
      # round robin, so that the slowest files (alphabetically neighbours) spread out
      math(EXPR _group "${_k} % ${_ngroups}")
      set_source_files_properties(${_src} PROPERTIES UNITY_GROUP ${_layer}${_group})
      math(EXPR _k "${_k} + 1")
    endforeach()
  endforeach()
  set_target_properties(slidebeam_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endif()
target_link_libraries(slidebeam_tests PRIVATE slidebeam::slidebeam)
if(TARGET slidebeam_io)
  target_link_libraries(slidebeam_tests PRIVATE slidebeam::io)
endif()
if(TARGET slidebeam_ida)
  target_link_libraries(slidebeam_tests PRIVATE slidebeam::ida)
  target_compile_definitions(slidebeam_tests PRIVATE SLIDEBEAM_HAVE_IDA=1)
endif()
target_include_directories(slidebeam_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(slidebeam_tests PRIVATE SLIDEBEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(slidebeam_tests PRIVATE -Wall -Wextra ${SLIDEBEAM_SANITIZER_FLAGS})
target_link_options(slidebeam_tests PRIVATE ${SLIDEBEAM_SANITIZER_FLAGS})
catch_discover_tests(slidebeam_tests)

# The installed package works for a downstream project (find_package(slidebeam CONFIG)).
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)

# CLI behaviour: exit codes and outputs of the front end users run.
if(TARGET slidebeam_cli_exe)
  add_test(NAME cli_examples_list COMMAND slidebeam_cli_exe examples)
  set_tests_properties(cli_examples_list PROPERTIES PASS_REGULAR_EXPRESSION "end-moment.*\n.*post-buckling.*\n.*tip-load")
  add_test(NAME cli_run_end_moment COMMAND slidebeam_cli_exe run --example end-moment -o ${CMAKE_CURRENT_BINARY_DIR}/cli-end-moment.csv)
  set_tests_properties(cli_run_end_moment PROPERTIES PASS_REGULAR_EXPRESSION "21 states written")
  add_test(NAME cli_unknown_example COMMAND slidebeam_cli_exe run --example end-momnet)
  set_tests_properties(cli_unknown_example PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_bad_case COMMAND slidebeam_cli_exe validate ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/negative_E.toml)
  set_tests_properties(cli_bad_case PROPERTIES WILL_FAIL TRUE)
  # Galerkin route ([galerkin] case files, docs/galerkin.md)
  add_test(NAME cli_run_galerkin COMMAND slidebeam_cli_exe run --example galerkin-reverse-spaghetti -o ${CMAKE_CURRENT_BINARY_DIR}/cli-galerkin.csv)
  set_tests_properties(cli_run_galerkin PROPERTIES PASS_REGULAR_EXPRESSION "2001 states written")
  add_test(NAME cli_validate_galerkin COMMAND slidebeam_cli_exe validate ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/galerkin_clamped_newmark.toml)
  set_tests_properties(cli_validate_galerkin PROPERTIES PASS_REGULAR_EXPRESSION "ok \\(Galerkin modal model, 3 modes, motion repositional\\)")
  add_test(NAME cli_galerkin_bad_motion COMMAND slidebeam_cli_exe validate ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/galerkin_retracts_to_zero.toml)
  set_tests_properties(cli_galerkin_bad_motion PROPERTIES WILL_FAIL TRUE)
  # Finite-element sliding beams ([sliding] case files, docs/sliding-beams.md): the README's main job
  add_test(NAME cli_run_reverse_spaghetti COMMAND slidebeam_cli_exe run --example reverse-spaghetti -o ${CMAKE_CURRENT_BINARY_DIR}/cli-reverse-spaghetti.csv)
  set_tests_properties(cli_run_reverse_spaghetti PROPERTIES PASS_REGULAR_EXPRESSION "tip deflection: initial 0.01 m.*1001 states written")
  add_test(NAME cli_validate_sliding COMMAND slidebeam_cli_exe validate ${CMAKE_SOURCE_DIR}/examples/spaghetti.toml)
  set_tests_properties(cli_validate_sliding PROPERTIES PASS_REGULAR_EXPRESSION "ok \\(sliding beam, formulation ul, 4 elements, 12 free DOFs, motion quadratic\\)")
  add_test(NAME cli_sliding_bad_motion COMMAND slidebeam_cli_exe validate ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/sliding_retracts_to_zero.toml)
  set_tests_properties(cli_sliding_bad_motion PROPERTIES WILL_FAIL TRUE)
  # Modes (docs/modes.md): omega_1 = 1.875104^2 sqrt(EI / (rho A L^4)) = 52.4971 rad/s of the
  # column's cantilever unloaded; beyond its Euler load (431.8 N) the first mode is unstable;
  # a static example without density names the massless DOFs and the field (exit 2)
  add_test(NAME cli_modes_cantilever COMMAND slidebeam_cli_exe modes ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/column_modes.toml --unloaded -k 2
           -o ${CMAKE_CURRENT_BINARY_DIR}/cli-modes.csv)
  set_tests_properties(cli_modes_cantilever PROPERTIES PASS_REGULAR_EXPRESSION "\n +1 +52\\.497[0-9]* +8\\.355[0-9]* .*2 mode shapes written")
  add_test(NAME cli_modes_buckled COMMAND slidebeam_cli_exe modes ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/column_modes.toml -k 2
           --set loads.0.force=[-500.0,0.0])
  set_tests_properties(cli_modes_buckled PROPERTIES PASS_REGULAR_EXPRESSION "1 +unstable: omega\\^2 = -[0-9.]+ rad\\^2/s\\^2.*the state is unstable")
  add_test(NAME cli_modes_massless COMMAND slidebeam_cli_exe modes --example tip-load)
  set_tests_properties(cli_modes_massless PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_modes_massless_message COMMAND slidebeam_cli_exe modes --example tip-load)
  set_tests_properties(cli_modes_massless_message PROPERTIES PASS_REGULAR_EXPRESSION "material\\.rho: modes: the mass matrix is singular: 48 free DOFs have no mass \\(node 1 u1")
endif()

# --set overrides (io/case_overrides.hpp), --progress and integrator = "ida" from the CLI
if(TARGET slidebeam_cli_exe)
  # 0.5 s at dt = 1e-3 with output.every = 10: the initial state and 50 rows
  add_test(NAME cli_set_t_end COMMAND slidebeam_cli_exe run --example reverse-spaghetti --set analysis.t_end=0.5
                                      -o ${CMAKE_CURRENT_BINARY_DIR}/cli-set-t-end.csv)
  set_tests_properties(cli_set_t_end PROPERTIES PASS_REGULAR_EXPRESSION "final [-0-9.e]+ m at t = 0.5 s.*51 states written")
  add_test(NAME cli_set_repeated COMMAND slidebeam_cli_exe run --example reverse-spaghetti --set analysis.t_end=0.5 --set output.every=1
                                         --set sliding.elements=4 -o ${CMAKE_CURRENT_BINARY_DIR}/cli-set-repeated.csv)
  set_tests_properties(cli_set_repeated PROPERTIES PASS_REGULAR_EXPRESSION "501 states written")
  add_test(NAME cli_set_bad_path COMMAND slidebeam_cli_exe run --example reverse-spaghetti --set analysis.dt.x=1)
  set_tests_properties(cli_set_bad_path PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_set_unknown_key COMMAND slidebeam_cli_exe validate ${CMAKE_SOURCE_DIR}/examples/spaghetti.toml --set sliding.elemnts=16)
  set_tests_properties(cli_set_unknown_key PROPERTIES PASS_REGULAR_EXPRESSION "sliding.elemnts: unknown key.*from --set sliding.elemnts=16")
  add_test(NAME cli_set_validate COMMAND slidebeam_cli_exe validate ${CMAKE_SOURCE_DIR}/examples/spaghetti.toml --set sliding.elements=16)
  set_tests_properties(cli_set_validate PROPERTIES PASS_REGULAR_EXPRESSION "ok \\(sliding beam, formulation ul, 16 elements")
  add_test(NAME cli_progress COMMAND slidebeam_cli_exe run --example reverse-spaghetti --set analysis.t_end=0.2 --progress
                                     -o ${CMAKE_CURRENT_BINARY_DIR}/cli-progress.csv)
  set_tests_properties(cli_progress PROPERTIES PASS_REGULAR_EXPRESSION "t = 0 / 0.2 s \\(0%\\)  step 0/200")
  if(TARGET slidebeam_ida)
    # 1 s at output interval 0.01 s: 101 rows on the output grid
    add_test(NAME cli_run_ida COMMAND slidebeam_cli_exe run --example bathe-pendulum --set analysis.t_end=1 --set analysis.integrator=ida
                                      --set analysis.rtol=1e-8 -o ${CMAKE_CURRENT_BINARY_DIR}/cli-ida.csv)
    set_tests_properties(cli_run_ida PROPERTIES PASS_REGULAR_EXPRESSION "101 states written")
  else()
    add_test(NAME cli_ida_unavailable COMMAND slidebeam_cli_exe validate ${CMAKE_SOURCE_DIR}/examples/bathe-pendulum.toml
                                              --set analysis.integrator=ida)
    set_tests_properties(cli_ida_unavailable PROPERTIES PASS_REGULAR_EXPRESSION "analysis.integrator: .*this build has no SUNDIALS IDA")
  endif()
endif()

# The README's C++ block, compiled and run as written (docs that run).
file(READ ${PROJECT_SOURCE_DIR}/README.md _readme)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
if(_readme MATCHES "```cpp\n([^`]*)```")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_snippet.cpp "${CMAKE_MATCH_1}")
  add_executable(readme_cpp_snippet ${CMAKE_CURRENT_BINARY_DIR}/readme_snippet.cpp)
  target_link_libraries(readme_cpp_snippet PRIVATE slidebeam::slidebeam)
  add_test(NAME readme_cpp_snippet COMMAND readme_cpp_snippet)
  # exact: the tip back at the root, rotated by 2 pi (32 CGSM elements: within 5e-5 L)
  set_tests_properties(readme_cpp_snippet PROPERTIES PASS_REGULAR_EXPRESSION "tip at \\(-?0\\.0000, -?0\\.0000\\), rotation 6\\.2832 rad")
else()
  message(FATAL_ERROR "README.md has no ```cpp block for the readme_cpp_snippet test")
endif()

# Structure (docs/architecture.md): every include points down the layers; the generated
# kernels are exactly what tools/derive writes (sympy pinned in setup.sh).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layers_include_graph COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_layers.py)
add_test(NAME layers_checker_self_test COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test)
add_test(NAME derive_corotational_inertia_check
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/derive/corotational_inertia.py --check)
add_test(NAME derive_sliding_ul_elements_check
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/derive/sliding_ul_elements.py --check)
set_tests_properties(derive_corotational_inertia_check derive_sliding_ul_elements_check PROPERTIES TIMEOUT 2400 LABELS derive)
add_test(NAME architecture_equation_index COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/equation_index.py --check)

# Balances (docs/integrators.md): a run that creates energy stops with the time named, the
# rows so far kept; the energy-conserving integrator from the command line.
if(TARGET slidebeam_cli_exe)
  add_test(NAME cli_balance_check_stops COMMAND slidebeam_cli_exe run ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/large_amplitude_reverse_spaghetti.toml
                                                --set analysis.t_end=1 -o ${CMAKE_CURRENT_BINARY_DIR}/cli-balance.csv)
  set_tests_properties(cli_balance_check_stops PROPERTIES PASS_REGULAR_EXPRESSION "energy balance violated at t = 0\\.4[0-9]* s: E - E0 - W = ")
  add_test(NAME cli_balance_check_warns COMMAND slidebeam_cli_exe run ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/large_amplitude_reverse_spaghetti.toml
                                                --set analysis.t_end=0.5 --set analysis.balance_check=warn -o ${CMAKE_CURRENT_BINARY_DIR}/cli-balance-warn.csv)
  set_tests_properties(cli_balance_check_warns PROPERTIES PASS_REGULAR_EXPRESSION "warning: energy balance violated at t = 0\\.4")
  add_test(NAME cli_energy_conserving COMMAND slidebeam_cli_exe run --example truss-2dof --set analysis.integrator=energy-conserving
                                             -o ${CMAKE_CURRENT_BINARY_DIR}/cli-energy-conserving.csv)
  set_tests_properties(cli_energy_conserving PROPERTIES PASS_REGULAR_EXPRESSION "states written")
  add_test(NAME cli_energy_conserving_sliding_refused COMMAND slidebeam_cli_exe validate ${CMAKE_SOURCE_DIR}/examples/reverse-spaghetti.toml
                                                             --set analysis.integrator=energy-conserving --set sliding.formulation=ul)
  set_tests_properties(cli_energy_conserving_sliding_refused PROPERTIES PASS_REGULAR_EXPRESSION "sliding.formulation: integrator = \"energy-conserving\" needs the consistent co-rotational element")
  add_test(NAME cli_energy_conserving_sliding COMMAND slidebeam_cli_exe run ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/large_amplitude_reverse_spaghetti.toml
                                                     --set analysis.integrator=energy-conserving --set analysis.t_end=0.2 --set sliding.elements=8
                                                     -o ${CMAKE_CURRENT_BINARY_DIR}/cli-energy-conserving-sliding.csv)
  set_tests_properties(cli_energy_conserving_sliding PROPERTIES PASS_REGULAR_EXPRESSION "states written")
  # rho_inf < 1 (derivation section 9) with a tip body (section 10): the run completes with its
  # balance check on and its audit note accounts for the numerical dissipation
  add_test(NAME cli_energy_decaying_sliding_tip_body COMMAND slidebeam_cli_exe run ${CMAKE_CURRENT_SOURCE_DIR}/io/cases/large_amplitude_reverse_spaghetti.toml
                                                          --set analysis.integrator=energy-conserving --set analysis.rho_inf=0.9 --set analysis.t_end=0.2
                                                          --set sliding.elements=8 --set tip.mass=0.01 --set tip.rotary_inertia=1e-6
                                                          -o ${CMAKE_CURRENT_BINARY_DIR}/cli-energy-decaying-sliding.csv)
  set_tests_properties(cli_energy_decaying_sliding_tip_body PROPERTIES PASS_REGULAR_EXPRESSION "W includes the numerical dissipation -[0-9]")
endif()

# Statics at scale (issue #22 item 11, docs/reliability.md "Static Newton on fine meshes"):
# the 16 000-element tip-load cantilever with the example's 10 increments converges (a
# failed increment is retried with the energy line search before it is cut back); the tip is the extensible elastica's, u/L = -0.55498589,
# v/L = 0.81067562 (shooting with scipy, EA = 1e7 lb: the axial strain P sin(theta)/EA).
if(TARGET slidebeam_cli_exe)
  add_test(NAME cli_tip_load_16000_elements COMMAND slidebeam_cli_exe run --example tip-load --set mesh.elements=16000
                                                 -o ${CMAKE_CURRENT_BINARY_DIR}/cli-tip-load-16000.csv)
  set_tests_properties(cli_tip_load_16000_elements PROPERTIES PASS_REGULAR_EXPRESSION
                       "\n +1 +-55\\.4985[89] +81\\.0675[67] +1\\.43030[0-9]* +[0-9]+\n[0-9]+ states written")
endif()
