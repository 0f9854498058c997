#pragma once
// A Google Benchmark reporter that prints one JSON object per line on stdout (the format
// every slidebeam benchmark uses), and the main() of the Google Benchmark executables.
// Repetitions: pass --benchmark_repetitions=5; the median, mean, stddev and cv aggregates
// come out as lines with "aggregate" set.
#include <benchmark/benchmark.h>

#include "machine_info.hpp"

#include <cstdio>
#include <string>

namespace slidebeam_bench {

class JsonLinesReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context& ctx) override {
    std::printf("{\"context\":true,\"cpu\":\"%s\",\"num_cpus\":%d,\"mhz_per_cpu\":%.0f,\"cpu_scaling_enabled\":%s}\n",
                json_escaped(cpu_model()).c_str(), ctx.cpu_info.num_cpus, ctx.cpu_info.cycles_per_second / 1e6,
                ctx.cpu_info.scaling == benchmark::CPUInfo::ENABLED ? "true" : "false");
    return true;
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) {
        std::printf("{\"name\":\"%s\",\"error\":\"%s\"}\n", r.benchmark_name().c_str(), r.error_message.c_str());
        continue;
      }
      const bool agg = r.run_type == Run::RT_Aggregate;
      std::printf("{\"name\":\"%s\",\"aggregate\":\"%s\",\"repetition\":%lld,\"iterations\":%lld,\"real_time\":%.6g,"
                  "\"cpu_time\":%.6g,\"time_unit\":\"%s\"",
                  r.benchmark_name().c_str(), agg ? r.aggregate_name.c_str() : "", static_cast<long long>(r.repetition_index),
                  static_cast<long long>(r.iterations), r.GetAdjustedRealTime(), r.GetAdjustedCPUTime(),
                  benchmark::GetTimeUnitString(r.time_unit));
      for (const auto& c : r.counters) std::printf(",\"%s\":%.6g", c.first.c_str(), double(c.second));
      std::printf("}\n");
    }
    std::fflush(stdout);
  }
};

}  // namespace slidebeam_bench

#define SLIDEBEAM_BENCHMARK_MAIN()                               \
  int main(int argc, char** argv) {                              \
    benchmark::Initialize(&argc, argv);                          \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1; \
    slidebeam_bench::JsonLinesReporter reporter;                 \
    benchmark::RunSpecifiedBenchmarks(&reporter);                \
    benchmark::Shutdown();                                       \
    return 0;                                                    \
  }
