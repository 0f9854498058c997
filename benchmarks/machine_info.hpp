#pragma once
// The machine a benchmark ran on, for the first JSON line of its output: results measured on
// different processors (AVX-512 against AVX2) are then never quoted side by side unnamed.
#include <cstdio>
#include <string>

namespace slidebeam_bench {

/// The processor's model name (/proc/cpuinfo), so that a result names the machine it was
/// measured on; "" where it is not available.
inline std::string cpu_model() {
  std::string model;
  if (std::FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f)) {
      const std::string l(line);
      if (l.rfind("model name", 0) == 0) {
        const auto colon = l.find(':');
        if (colon != std::string::npos) model = l.substr(l.find_first_not_of(' ', colon + 1));
        while (!model.empty() && (model.back() == '\n' || model.back() == ' ')) model.pop_back();
        break;
      }
    }
    std::fclose(f);
  }
  return model;
}

/// `s` as a JSON string literal's contents.
inline std::string json_escaped(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) >= 0x20) out += ch;
  }
  return out;
}

/// The first JSON line of every benchmark: the machine it ran on.
inline void print_machine_context(const char* benchmark) {
  std::printf("{\"benchmark\":\"%s\",\"context\":true,\"cpu\":\"%s\",\"compiler\":\"%s\"}\n", benchmark,
              json_escaped(cpu_model()).c_str(), json_escaped(__VERSION__).c_str());
}

}  // namespace slidebeam_bench
