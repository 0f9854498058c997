#pragma once
// Shared helpers of the slidebeam benchmarks: the benchmark cantilever, clocks, peak
// memory and JSON-line output. Benchmarks report; they never assert on time.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "machine_info.hpp"
#include "slidebeam/frame/beam_system.hpp"
#include "slidebeam/solvers/time_integration.hpp"

namespace slidebeam_bench {

using namespace slidebeam;

/// The benchmark problem (docs/performance.md): a cantilever of length L = 1 along x,
/// EI = 1, EA = 1e4 (slender: EA L^2/EI = 1e4), rho A = 1, clamped at x = 0, n equal
/// elements, a transverse tip load k = P L^2 / EI switched on just after t = 0
/// (scale(t) = 1 for t > 0, 0 at t = 0: the initial acceleration is zero, as in OpenSees).
struct CantileverSpec {
  int n = 100;
  double k = 3.0;
  BeamMassModel mass = BeamMassModel::Lumped;
  StrainMeasure measure = StrainMeasure::Engineering;  // CESM = OpenSees Corotational elasticBeamColumn
  double EA = 1e4;
};

inline Model2D make_cantilever(const CantileverSpec& c) {
  Model2D m;
  BeamSection2D s;
  s.E = 1.0;
  s.I = 1.0;
  s.A = c.EA;
  s.rho = 1.0 / c.EA;  // rho A = 1
  const auto ids = m.add_straight_beam({0, 0}, {1, 0}, c.n, s, c.measure);
  m.clamp(ids.front());
  m.add_load(ids.back(), U2, c.k, [](double t) { return t > 0.0 ? 1.0 : 0.0; });
  m.set_mass_model(c.mass);
  return m;
}

inline const char* mass_name(BeamMassModel m) {
  switch (m) {
    case BeamMassModel::Corotational: return "corotational";
    case BeamMassModel::Conventional: return "conventional";
    default: return "lumped";
  }
}
inline bool parse_mass(const std::string& s, BeamMassModel& m) {
  if (s == "lumped") m = BeamMassModel::Lumped;
  else if (s == "conventional") m = BeamMassModel::Conventional;
  else if (s == "corotational") m = BeamMassModel::Corotational;
  else return false;
  return true;
}

inline double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
/// Peak resident set size of this process so far, in MiB: VmHWM of /proc/self/status (the
/// peak of this program's own memory). ru_maxrss is the fallback only: Linux keeps in it the
/// peak of the process image before exec, so a benchmark launched from Python reported the
/// Python parent's 14.4 MiB as its floor (4.1 MiB from a shell).
inline double peak_rss_mib() {
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    double kib = -1.0;
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "VmHWM: %lf kB", &kib) == 1) break;
    std::fclose(f);
    if (kib >= 0.0) return kib / 1024.0;
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// Integer option `--name value` (or the default).
inline long arg_long(int argc, char** argv, const char* name, long def) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return std::atol(argv[i + 1]);
  return def;
}
inline double arg_double(int argc, char** argv, const char* name, double def) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return std::atof(argv[i + 1]);
  return def;
}
inline std::string arg_string(int argc, char** argv, const char* name, const std::string& def) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return argv[i + 1];
  return def;
}
inline std::vector<long> arg_list(int argc, char** argv, const char* name, std::vector<long> def) {
  const std::string s = arg_string(argc, argv, name, "");
  if (s.empty()) return def;
  std::vector<long> out;
  std::size_t p = 0;
  while (p < s.size()) {
    const std::size_t q = s.find(',', p);
    out.push_back(std::atol(s.substr(p, q == std::string::npos ? std::string::npos : q - p).c_str()));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  return out;
}

}  // namespace slidebeam_bench
