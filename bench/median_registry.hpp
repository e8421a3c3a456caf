// A small registry of Google Benchmark runs and the medians a reporter records: items per
// iteration per benchmark name, and the median (or single-run) time per iteration in ns, CPU time
// unless the benchmark is timed in real time (then real time, its CPU time recorded beside it).
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace pathrail_bench {

/// Nanoseconds per unit of a Google Benchmark time unit.
inline double time_unit_ns(benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond: return 1.0;
    case benchmark::kMicrosecond: return 1e3;
    case benchmark::kMillisecond: return 1e6;
    case benchmark::kSecond: return 1e9;
  }
  return 1.0;
}

struct Medians {
  std::map<std::string, double> items;  // name -> items per iteration
  std::map<std::string, double> time;   // name -> median ns per iteration
  std::map<std::string, double> cpu;    // name -> median CPU ns per iteration (real-time runs)

  /// Median ns per item, or NaN when the benchmark did not run (filtered out).
  double per_item(const std::string& name) const {
    const auto t = time.find(name);
    const auto n = items.find(name);
    if (t == time.end() || n == items.end()) return NAN;
    return t->second / n->second;
  }
  double cpu_per_item(const std::string& name) const {
    const auto t = cpu.find(name);
    const auto n = items.find(name);
    if (t == cpu.end() || n == items.end()) return NAN;
    return t->second / n->second;
  }
};

/// Records medians into a Medians (and single runs when there are no repetitions) while printing
/// the usual console output. Benchmark names may carry Google Benchmark's "/real_time" and
/// "/process_time" suffixes; they are dropped.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  explicit MedianReporter(Medians* out) : out_(out) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      std::string name = run.run_name.str();
      const bool real_time = name.find("/real_time") != std::string::npos;
      for (const std::string suffix : {"/real_time", "/process_time"}) {
        const std::size_t at = name.find(suffix);
        if (at != std::string::npos) name.erase(at, suffix.size());
      }
      const double scale = time_unit_ns(run.time_unit);
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration && singles_allowed(name);
      if (!median && !single) continue;
      if (median) medians_seen_[name] = true;
      out_->time[name] = (real_time ? run.GetAdjustedRealTime() : run.GetAdjustedCPUTime()) * scale;
      out_->cpu[name] = run.GetAdjustedCPUTime() * scale;
    }
    ConsoleReporter::ReportRuns(runs);
  }

 private:
  bool singles_allowed(const std::string& name) const { return medians_seen_.count(name) == 0; }
  Medians* out_;
  std::map<std::string, bool> medians_seen_;
};

}  // namespace pathrail_bench
