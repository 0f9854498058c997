// libFuzzer target for the case-file parser and validator: arbitrary bytes go through
// io::parse_case (TOML syntax + every key, type and range check), io::build_model and the
// BeamSystem2D constructor (supports, connectivity, DOF numbering, sparse pattern).
// The only acceptable failure is slidebeam::InputError; any other exception (it escapes
// and aborts), crash, sanitizer report, hang or excessive memory is a finding.
//
// Build and run: fuzz/build.sh, then fuzz/run.sh [seconds] (see the comments there).
#include <cstddef>
#include <cstdint>
#include <string>

#include "slidebeam/core/beam_system.hpp"
#include "slidebeam/io/case_file.hpp"
#include "slidebeam/io/case_runner.hpp"

namespace {
// The validator accepts meshes of up to 10^7 elements; building one costs seconds and
// gigabytes, which is by design and not what this target looks for. Larger cases are
// parsed and validated but not assembled.
constexpr int kMaxAssembledNodes = 20000;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const slidebeam::io::CaseSpec c = slidebeam::io::parse_case(text, "fuzz.toml");
    (void)slidebeam::io::result_columns(c);
    if (c.num_nodes() > kMaxAssembledNodes) return 0;
    const slidebeam::Model2D model = slidebeam::io::build_model(c);
    slidebeam::BeamSystem2D system(model);
    if (system.size() <= 0) __builtin_trap();  // the constructor promises at least one free DOF
  } catch (const slidebeam::InputError&) {
    // rejected input: the expected outcome for almost every mutation
  }
  return 0;
}
