set(SLIDEBEAM_EXAMPLES_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/slidebeam_builtin_examples.hpp)
file(GLOB _example_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.toml)
add_custom_command(OUTPUT ${SLIDEBEAM_EXAMPLES_HEADER}
  COMMAND ${CMAKE_COMMAND} -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples -DOUTPUT=${SLIDEBEAM_EXAMPLES_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  DEPENDS ${_example_files} ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  COMMENT "Embedding built-in examples")
add_custom_target(slidebeam_examples_header DEPENDS ${SLIDEBEAM_EXAMPLES_HEADER})

# The CLI front end as an INTERFACE target so the executable and the Python module share it.
add_library(slidebeam_cli INTERFACE)
add_dependencies(slidebeam_cli slidebeam_examples_header)
target_include_directories(slidebeam_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
find_package(Threads REQUIRED)  # the CSV writer's flusher (io/csv_writer.hpp)
target_link_libraries(slidebeam_cli INTERFACE slidebeam::io CLI11::CLI11 Threads::Threads)
target_compile_definitions(slidebeam_cli INTERFACE SLIDEBEAM_VERSION="${PROJECT_VERSION}")
if(TARGET slidebeam_ida)  # integrator = "ida" in case files (SLIDEBEAM_HAVE_IDA)
  target_link_libraries(slidebeam_cli INTERFACE slidebeam::ida)
endif()

if(SLIDEBEAM_BUILD_APPS)
  add_executable(slidebeam_cli_exe main.cpp sliding_step.cpp)
  set_target_properties(slidebeam_cli_exe PROPERTIES OUTPUT_NAME slidebeam)
  target_link_libraries(slidebeam_cli_exe PRIVATE slidebeam_cli)
  target_compile_options(slidebeam_cli_exe PRIVATE -Wall -Wextra ${SLIDEBEAM_SANITIZER_FLAGS})
  target_link_options(slidebeam_cli_exe PRIVATE ${SLIDEBEAM_SANITIZER_FLAGS})
  install(TARGETS slidebeam_cli_exe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
