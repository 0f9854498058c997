# Generates a header with every examples/*.toml as a raw string: the built-in examples
# of the CLI and the Python module come from these files and nowhere else.
file(GLOB example_files "${EXAMPLES_DIR}/*.toml")
list(SORT example_files)
set(body "")
foreach(f ${example_files})
  get_filename_component(name "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND body "    {\"${name}\", R\"sbex(${text})sbex\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from examples/*.toml by cmake/embed_examples.cmake. Do not edit.\n#pragma once\n#include <utility>\n#include <vector>\nnamespace slidebeam::app {\ninline const std::vector<std::pair<const char*, const char*>>& builtin_examples() {\n  static const std::vector<std::pair<const char*, const char*>> examples = {\n${body}  };\n  return examples;\n}\n}  // namespace slidebeam::app\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
