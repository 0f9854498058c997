#pragma once
// The built-in example case files as tests read them, and the text edit the parser tests
// use to derive a bad case from a good one.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

namespace slidebeam::test {

inline std::string example_path(const std::string& name) { return std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/" + name + ".toml"; }

inline std::string example_text(const std::string& name) {
  std::ifstream in(example_path(name));
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `s` with the first occurrence of `from` replaced by `to`; fails the test if there is
/// none (so a test whose base text drifted cannot pass by testing the unedited case).
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  REQUIRE(pos != std::string::npos);
  return s.replace(pos, from.size(), to);
}

}  // namespace slidebeam::test
