find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB_RECURSE SLIDEBEAM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
add_executable(slidebeam_tests main.cpp ${SLIDEBEAM_TEST_SOURCES})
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
endif()
