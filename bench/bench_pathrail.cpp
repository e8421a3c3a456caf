// pathrail benchmark suite: one binary, every variant interleaved.
//
//  1. raw evaluation on walk-uniform: per-call glm::catmullRom vs per-call power-basis Horner vs the
//     segment-major batch (PowerBasisPath::evaluate), float and double, each compiled with
//     -ffp-contract=fast and with -ffp-contract=off (kernels.cpp, two objects), plus the library's
//     BakedPath::position;
//  2. uniform-speed samples (ArcLengthTable through BakedPath, with a cursor, random access and the
//     exact mode) vs a raw BakedPath::position, on all four fixtures (tests/fixtures/point_sets.cpp);
//  3. the three.js (200 chords) and Unreal (10 steps per segment) tables on the same curves, with the
//     spacing error of every method measured against adaptive Gauss-Kronrod
//     (tests/fixtures/quadrature_oracle.cpp, shared with the tests);
//  4. build time per segment and bytes per segment.
//
// With no arguments it runs `--benchmark_repetitions=9 --benchmark_enable_random_interleaving=true
// --benchmark_report_aggregates_only=true --benchmark_min_time=0.05`; any --benchmark_* flag given
// replaces its default. After the Google Benchmark output it prints the accuracy table, a summary of
// medians (CPU time per item, which a loaded shared machine distorts less than wall time) and ratios
// of medians, and the target verdicts. `--no-accuracy` skips the accuracy pass.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>

#include "bench_flags.hpp"
#include "fixtures/point_sets.hpp"
#include "fixtures/quadrature_oracle.hpp"
#include "kernels.hpp"
#include "median_registry.hpp"
#include "peers.hpp"
#include "pathrail/path/batch_eval.hpp"
#include "pathrail/path/path_builder.hpp"

using namespace pathrail;
using namespace pathrail_bench;
using namespace pathrail_fixtures;

namespace {

constexpr std::size_t kPerSegment = 100;         // raw evaluation: samples per segment (99,900 in all)
constexpr std::size_t kUniformSamples = 100000;  // M: uniform-speed samples per pass

// ---------------------------------------------------------------------------------------------
// Registry: items per iteration of every benchmark, and the medians the reporter sees.

std::map<std::string, double> g_items;    // name -> items per iteration
std::map<std::string, double> g_medians;  // name -> median ns per iteration
std::map<std::string, double> g_singles;  // name -> ns per iteration when run without repetitions

template <typename F>
void add(const std::string& name, double items, F&& fn) {
  g_items[name] = items;
  benchmark::RegisterBenchmark(name.c_str(), [items, fn](benchmark::State& state) {
    for (auto _ : state) fn();
    state.SetItemsProcessed(static_cast<std::int64_t>(items) * static_cast<std::int64_t>(state.iterations()));
  });
}

class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  using ConsoleReporter::ConsoleReporter;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const double ns = run.GetAdjustedCPUTime() * time_unit_ns(run.time_unit);
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") g_medians[run.run_name.str()] = ns;
      if (run.run_type == Run::RT_Iteration) g_singles[run.run_name.str()] = ns;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

// Median ns per item, or NaN when the benchmark did not run (filtered out).
double per_item(const std::string& name) {
  auto it = g_medians.find(name);
  if (it == g_medians.end()) it = g_singles.find(name);
  if (it == g_singles.end() || g_items.count(name) == 0) return NAN;
  return it->second / g_items[name];
}

// ---------------------------------------------------------------------------------------------
// 1. Raw evaluation.

struct RawData {
  std::vector<glm::vec3> ext_f;
  std::vector<glm::dvec3> ext_d;
  PowerBasisPath<float> power_f;
  PowerBasisPath<double> power_d;
  std::vector<float> u_f;
  std::vector<double> u_d;
  std::size_t segments = 0;
};

const RawData& raw_data() {
  static const RawData data = [] {
    const Fixture& f = fixture("walk-uniform");
    RawData d;
    d.ext_d = extended_points(f.points);
    for (const glm::dvec3& p : d.ext_d) d.ext_f.push_back(glm::vec3(p));
    d.power_f = PowerBasisPath<float>(f.path);
    d.power_d = PowerBasisPath<double>(f.path);
    for (std::size_t j = 0; j < kPerSegment; ++j) {
      d.u_d.push_back(static_cast<double>(j) / kPerSegment);
      d.u_f.push_back(static_cast<float>(j) / kPerSegment);
    }
    d.segments = f.path.segment_count();
    return d;
  }();
  return data;
}

// glm::catmullRom and our curve must be the same curve for the comparison to mean anything.
double glm_vs_ours() {
  const RawData& d = raw_data();
  const BakedPath& path = fixture("walk-uniform").path;
  double worst = 0.0;
  for (std::size_t s = 0; s < d.segments; ++s)
    for (double u : {0.0, 0.25, 0.5, 0.75}) {
      const glm::dvec3 a = glm::catmullRom(d.ext_d[s], d.ext_d[s + 1], d.ext_d[s + 2], d.ext_d[s + 3], u);
      const glm::dvec3 b = path.position({s, u});
      worst = std::max({worst, std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
    }
  return worst;
}

void register_raw() {
  const double count = static_cast<double>(raw_data().segments * kPerSegment);
  const std::size_t n = static_cast<std::size_t>(count);
#define PATHRAIL_RAW(NS, CF)                                                                                     \
  add("raw/glm/float/" CF, count, [n] {                                                                          \
    static std::vector<glm::vec3> ring(kRing);                                                                   \
    NS::glm_seq(raw_data().ext_f.data(), raw_data().segments, n, ring.data());                                   \
    benchmark::ClobberMemory();                                                                                  \
  });                                                                                                            \
  add("raw/glm/double/" CF, count, [n] {                                                                         \
    static std::vector<glm::dvec3> ring(kRing);                                                                  \
    NS::glm_seq(raw_data().ext_d.data(), raw_data().segments, n, ring.data());                                   \
    benchmark::ClobberMemory();                                                                                  \
  });                                                                                                            \
  add("raw/horner/float/" CF, count, [n] {                                                                       \
    static std::vector<glm::vec3> ring(kRing);                                                                   \
    NS::horner_seq(raw_data().power_f, n, ring.data());                                                          \
    benchmark::ClobberMemory();                                                                                  \
  });                                                                                                            \
  add("raw/horner/double/" CF, count, [n] {                                                                      \
    static std::vector<glm::dvec3> ring(kRing);                                                                  \
    NS::horner_seq(raw_data().power_d, n, ring.data());                                                          \
    benchmark::ClobberMemory();                                                                                  \
  });                                                                                                            \
  add("raw/batch-soa/float/" CF, count, [] {                                                                     \
    static std::vector<float> ring(3 * kBatchSlots * kBatchSlotSize);                                            \
    NS::batch_soa(raw_data().power_f, raw_data().u_f.data(), kPerSegment, ring.data());                          \
    benchmark::ClobberMemory();                                                                                  \
  });                                                                                                            \
  add("raw/batch-soa/double/" CF, count, [] {                                                                    \
    static std::vector<double> ring(3 * kBatchSlots * kBatchSlotSize);                                           \
    NS::batch_soa(raw_data().power_d, raw_data().u_d.data(), kPerSegment, ring.data());                          \
    benchmark::ClobberMemory();                                                                                  \
  });                                                                                                            \
  add("raw/batch-aos/float/" CF, count, [] {                                                                     \
    static std::vector<glm::vec3> ring(kBatchSlots * kBatchSlotSize);                                            \
    NS::batch_aos(raw_data().power_f, raw_data().u_f.data(), kPerSegment, ring.data());                          \
    benchmark::ClobberMemory();                                                                                  \
  });                                                                                                            \
  add("raw/batch-aos/double/" CF, count, [] {                                                                    \
    static std::vector<glm::dvec3> ring(kBatchSlots * kBatchSlotSize);                                           \
    NS::batch_aos(raw_data().power_d, raw_data().u_d.data(), kPerSegment, ring.data());                          \
    benchmark::ClobberMemory();                                                                                  \
  });
  PATHRAIL_RAW(contract_fast, "contract-fast")
  PATHRAIL_RAW(contract_off, "contract-off")
#undef PATHRAIL_RAW
  // The library's own scalar path: BakedPath::position (de Casteljau in double), built with the
  // library's flags (-O3, -ffp-contract=off, baseline x86-64).
  add("raw/baked-position/double/library", count, [n] {
    static std::vector<glm::dvec3> ring(kRing);
    const BakedPath& path = fixture("walk-uniform").path;
    const std::size_t segments = path.segment_count();
    const double scale = static_cast<double>(segments) / static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * scale;
      std::size_t i = std::min(static_cast<std::size_t>(t), segments - 1);
      ring[k & (kRing - 1)] = path.position({i, t - static_cast<double>(i)});
    }
    benchmark::ClobberMemory();
  });
}

// ---------------------------------------------------------------------------------------------
// 2-4. Uniform speed, peers, build.

struct UniformData {
  const Fixture* fixture = nullptr;
  ThreeJsTable three;
  UnrealTable unreal;
  std::vector<double> random_distances;  // M uniform in [0, length)
  std::vector<double> random_params;     // M uniform in [0, n)
};

std::vector<UniformData>& uniform_data() {
  static std::vector<UniformData> all = [] {
    std::vector<UniformData> v;
    for (const Fixture& f : fixtures()) {
      UniformData d{&f, ThreeJsTable(f.path), UnrealTable(f.path), {}, {}};
      SplitMix64 rng{kSeed + 17};
      for (std::size_t k = 0; k < kUniformSamples; ++k) {
        d.random_distances.push_back(rng.uniform(0.0, f.path.length()));
        d.random_params.push_back(rng.uniform(0.0, static_cast<double>(f.path.segment_count())));
      }
      v.push_back(std::move(d));
    }
    return v;
  }();
  return all;
}

void register_uniform() {
  const double m = static_cast<double>(kUniformSamples);
  for (std::size_t index = 0; index < uniform_data().size(); ++index) {
    const UniformData* d = &uniform_data()[index];
    const std::string prefix = "uniform/" + d->fixture->name + "/";
    const BakedPath* path = &d->fixture->path;
    add(prefix + "raw-seq", m, [path] {
      static std::vector<glm::dvec3> ring(kRing);
      const std::size_t segments = path->segment_count();
      const double scale = static_cast<double>(segments) / static_cast<double>(kUniformSamples);
      for (std::size_t k = 0; k < kUniformSamples; ++k) {
        const double t = static_cast<double>(k) * scale;
        const std::size_t i = std::min(static_cast<std::size_t>(t), segments - 1);
        ring[k & (kRing - 1)] = path->position({i, t - static_cast<double>(i)});
      }
      benchmark::ClobberMemory();
    });
    add(prefix + "raw-rand", m, [path, d] {
      static std::vector<glm::dvec3> ring(kRing);
      const std::size_t segments = path->segment_count();
      for (std::size_t k = 0; k < kUniformSamples; ++k) {
        const double t = d->random_params[k];
        const std::size_t i = std::min(static_cast<std::size_t>(t), segments - 1);
        ring[k & (kRing - 1)] = path->position({i, t - static_cast<double>(i)});
      }
      benchmark::ClobberMemory();
    });
    add(prefix + "ours-seq", m, [path] {
      static std::vector<glm::dvec3> ring(kRing);
      DistanceCursor cursor;
      const double step = path->length() / static_cast<double>(kUniformSamples);
      for (std::size_t k = 0; k < kUniformSamples; ++k)
        ring[k & (kRing - 1)] = path->position(path->locate_distance(static_cast<double>(k) * step, &cursor));
      benchmark::ClobberMemory();
    });
    add(prefix + "ours-rand", m, [path, d] {
      static std::vector<glm::dvec3> ring(kRing);
      for (std::size_t k = 0; k < kUniformSamples; ++k)
        ring[k & (kRing - 1)] = path->position(path->locate_distance(d->random_distances[k]));
      benchmark::ClobberMemory();
    });
    add(prefix + "ours-exact", m, [path] {
      static std::vector<glm::dvec3> ring(kRing);
      const double step = path->length() / static_cast<double>(kUniformSamples);
      for (std::size_t k = 0; k < kUniformSamples; ++k)
        ring[k & (kRing - 1)] = path->position(path->locate_distance_exact(static_cast<double>(k) * step));
      benchmark::ClobberMemory();
    });
    add(prefix + "threejs-seq", m, [path, d] {
      static std::vector<glm::dvec3> ring(kRing);
      const double step = 1.0 / static_cast<double>(kUniformSamples);
      for (std::size_t k = 0; k < kUniformSamples; ++k)
        ring[k & (kRing - 1)] = path->position(d->three.locate_ratio(static_cast<double>(k) * step));
      benchmark::ClobberMemory();
    });
    add(prefix + "unreal-seq", m, [path, d] {
      static std::vector<glm::dvec3> ring(kRing);
      const double step = d->unreal.length() / static_cast<double>(kUniformSamples);
      for (std::size_t k = 0; k < kUniformSamples; ++k)
        ring[k & (kRing - 1)] = path->position(d->unreal.locate_distance(static_cast<double>(k) * step));
      benchmark::ClobberMemory();
    });
    add(prefix + "unreal-rand", m, [path, d] {
      static std::vector<glm::dvec3> ring(kRing);
      const double scale = d->unreal.length() / path->length();
      for (std::size_t k = 0; k < kUniformSamples; ++k)
        ring[k & (kRing - 1)] = path->position(d->unreal.locate_distance(d->random_distances[k] * scale));
      benchmark::ClobberMemory();
    });
  }
}

void register_build() {
  for (const Fixture& f : fixtures()) {
    const Fixture* fp = &f;
    const double segments = static_cast<double>(f.path.segment_count());
    add("build/" + f.name + "/ours", segments, [fp] {
      Result<BakedPath> built = build_path(fp->raw);
      benchmark::DoNotOptimize(built);
    });
    add("build/" + f.name + "/unreal", segments, [fp] {
      UnrealTable table(fp->path);
      benchmark::DoNotOptimize(table);
    });
    add("build/" + f.name + "/threejs", segments, [fp] {
      ThreeJsTable table(fp->path);
      benchmark::DoNotOptimize(table);
    });
  }
}

// ---------------------------------------------------------------------------------------------
// Accuracy (not timed).

struct Accuracy {
  SpacingError ours, exact, three, unreal;
  double length_error_ours = 0.0, length_error_three = 0.0, length_error_unreal = 0.0;
  std::size_t cursor_mismatches = 0;
};
std::map<std::string, Accuracy> g_accuracy;

void measure_accuracy() {
  const std::size_t m = kUniformSamples;
  for (const UniformData& d : uniform_data()) {
    const BakedPath& path = d.fixture->path;
    const std::vector<pathrail::BezierSegment> segments = path.segments().to_vector();
    const ReferenceLengths ref = reference_lengths(segments);
    std::vector<SegmentLocation> ours(m + 1), exact(m + 1), three(m + 1), unreal(m + 1);
    DistanceCursor cursor;
    Accuracy a;
    for (std::size_t k = 0; k <= m; ++k) {
      const double ratio = static_cast<double>(k) / static_cast<double>(m);
      ours[k] = path.locate_distance(ratio * path.length());
      const SegmentLocation c = path.locate_distance(ratio * path.length(), &cursor);
      if (c.segment != ours[k].segment || c.u != ours[k].u) ++a.cursor_mismatches;
      exact[k] = path.locate_distance_exact(ratio * path.length());
      three[k] = d.three.locate_ratio(ratio);
      unreal[k] = d.unreal.locate_distance(ratio * d.unreal.length());
    }
    a.ours = spacing_error(segments, ref, ours);
    a.exact = spacing_error(segments, ref, exact);
    a.three = spacing_error(segments, ref, three);
    a.unreal = spacing_error(segments, ref, unreal);
    a.length_error_ours = path.length() / ref.total - 1.0;
    a.length_error_three = d.three.length() / ref.total - 1.0;
    a.length_error_unreal = d.unreal.length() / ref.total - 1.0;
    g_accuracy[d.fixture->name] = a;
  }
}

void print_accuracy() {
  std::printf("\n## Accuracy (M = %zu samples, reference: adaptive Gauss-Kronrod 7/15 to 1e-13)\n\n", kUniformSamples);
  std::printf("| fixture | method | max spacing err | p99.9 | rms | backwards gaps | length err |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const UniformData& d : uniform_data()) {
    const Accuracy& a = g_accuracy[d.fixture->name];
    auto row = [&](const char* method, const SpacingError& e, double length_error) {
      std::printf("| %s | %s | %.2e | %.2e | %.2e | %zu | %+.1e |\n", d.fixture->name.c_str(), method, e.max, e.p999,
                  e.rms, e.backwards, length_error);
    };
    row("ours (table, 1e-6)", a.ours, a.length_error_ours);
    row("ours exact mode", a.exact, a.length_error_ours);
    row("three.js 200 chords", a.three, a.length_error_three);
    row("Unreal 10 steps/seg", a.unreal, a.length_error_unreal);
    if (a.cursor_mismatches != 0)
      std::printf("| %s | cursor differs from locate_distance at %zu samples | | | | | |\n", d.fixture->name.c_str(),
                  a.cursor_mismatches);
  }
}

// ---------------------------------------------------------------------------------------------
// Summary and verdicts.

void print_memory() {
  std::printf("\n## Table size and build\n\n");
  std::printf("| fixture | sub-intervals/seg | table B/seg | + curve B/seg | total B/seg | table's own max err | "
              "build ns/seg | Unreal build ns/seg | three.js build ns/seg |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Fixture& f : fixtures()) {
    const double n = static_cast<double>(f.path.segment_count());
    const ArcLengthTable& t = f.path.arc_length_table();
    // The table holds the curves (the Bézier control points, 96 B per segment) and the knot
    // distances; the path adds one knot per segment.
    const double curve = sizeof(BezierSegment) + sizeof(double);
    const double table = static_cast<double>(t.memory_bytes()) / n - sizeof(BezierSegment);
    std::printf("| %s | %.2f | %.0f | %.0f | %.0f | %.1e | %.0f | %.0f | %.1f |\n", f.name.c_str(),
                static_cast<double>(t.subinterval_count()) / n, table, curve, table + curve, t.max_speed_error(),
                per_item("build/" + f.name + "/ours"), per_item("build/" + f.name + "/unreal"),
                per_item("build/" + f.name + "/threejs"));
  }
}

void print_summary() {
  std::printf("\n## Raw evaluation, walk-uniform, ns/sample (median) and speed-up over glm::catmullRom\n\n");
  std::printf("| precision | contraction | glm per call | Horner per call | batch SoA | batch AoS | Horner/glm | "
              "glm/batch SoA | glm/batch AoS |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const char* precision : {"float", "double"})
    for (const char* cf : {"contract-fast", "contract-off"}) {
      const std::string tail = std::string(precision) + "/" + cf;
      const double glm_ns = per_item("raw/glm/" + tail), horner = per_item("raw/horner/" + tail);
      const double soa = per_item("raw/batch-soa/" + tail), aos = per_item("raw/batch-aos/" + tail);
      std::printf("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.2fx | %.1fx | %.1fx |\n", precision, cf, glm_ns, horner,
                  soa, aos, horner / glm_ns, glm_ns / soa, glm_ns / aos);
    }
  std::printf("\nBakedPath::position (library, de Casteljau, double): %.3f ns/sample\n",
              per_item("raw/baked-position/double/library"));

  std::printf("\n## Uniform speed, ns/sample (median), ratio to a raw BakedPath::position of the same access pattern\n\n");
  std::printf("| fixture | raw seq | ours seq (cursor) | x raw | raw rand | ours rand | x raw rand | exact | x raw | "
              "three.js seq | x raw | Unreal seq | x raw | Unreal rand | Unreal/ours seq |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Fixture& f : fixtures()) {
    const std::string p = "uniform/" + f.name + "/";
    const double raw = per_item(p + "raw-seq"), rraw = per_item(p + "raw-rand"), seq = per_item(p + "ours-seq");
    const double rnd = per_item(p + "ours-rand"), ex = per_item(p + "ours-exact"), th = per_item(p + "threejs-seq");
    const double ue = per_item(p + "unreal-seq"), uer = per_item(p + "unreal-rand");
    std::printf("| %s | %.2f | %.2f | %.2fx | %.2f | %.2f | %.2fx | %.2f | %.2fx | %.2f | %.2fx | %.2f | %.2fx | %.2f | "
                "%.2fx |\n",
                f.name.c_str(), raw, seq, seq / raw, rraw, rnd, rnd / rraw, ex, ex / raw, th, th / raw, ue, ue / raw, uer,
                ue / seq);
  }

  // Verdicts.
  std::printf("\n## Targets\n\n");
  auto verdict = [](bool ok) { return ok ? "MET" : "MISSED"; };
  for (const Fixture& f : fixtures()) {
    if (!f.smooth) continue;
    const std::string p = "uniform/" + f.name + "/";
    const double ratio = per_item(p + "ours-seq") / per_item(p + "raw-seq");
    const double error = g_accuracy.count(f.name) ? g_accuracy[f.name].ours.max : NAN;
    std::printf("- uniform sample <= 3x raw at max speed error <= 1e-6 (%s): %.2fx, error %.2e -> %s\n", f.name.c_str(),
                ratio, error, verdict(ratio <= 3.0 && error <= 1e-6));
  }
  for (const Fixture& f : fixtures()) {
    const std::string p = "uniform/" + f.name + "/";
    const double speedup = per_item(p + "unreal-seq") / per_item(p + "ours-seq");
    const double gain =
        g_accuracy.count(f.name) ? g_accuracy[f.name].unreal.max / g_accuracy[f.name].ours.max : NAN;
    std::printf("- >= 2x faster than the 10-step table at >= 1,000x lower error (%s): %.2fx faster, %.0fx lower -> %s\n",
                f.name.c_str(), speedup, gain, verdict(speedup >= 2.0 && gain >= 1000.0));
  }
  for (const char* precision : {"float", "double"})
    for (const char* cf : {"contract-fast", "contract-off"}) {
      const std::string tail = std::string(precision) + "/" + cf;
      const double speedup = per_item("raw/glm/" + tail) / per_item("raw/batch-soa/" + tail);
      std::printf("- batch >= 10x faster than per-call glm::catmullRom (%s, %s): %.1fx -> %s\n", precision, cf, speedup,
                  verdict(speedup >= 10.0));
    }
  for (const Fixture& f : fixtures()) {
    if (!f.smooth) continue;
    const double n = static_cast<double>(f.path.segment_count());
    const double ns = per_item("build/" + f.name + "/ours");
    const double bytes = static_cast<double>(f.path.arc_length_table().memory_bytes()) / n + sizeof(double);
    std::printf("- build <= 1 us/segment (%s): %.0f ns -> %s\n", f.name.c_str(), ns, verdict(ns <= 1000.0));
    std::printf("- <= 384 B/segment (%s): %.0f B -> %s\n", f.name.c_str(), bytes, verdict(bytes <= 384.0));
  }
}

}  // namespace

int main(int argc, char** argv) {
  using pathrail_bench::has_flag;
  std::vector<char*> args(argv, argv + argc);
  static char reps[] = "--benchmark_repetitions=9";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  static char min_time[] = "--benchmark_min_time=0.05";
  if (!has_flag(argc, argv, "--benchmark_repetitions")) args.push_back(reps);
  if (!has_flag(argc, argv, "--benchmark_enable_random_interleaving")) args.push_back(interleave);
  if (!has_flag(argc, argv, "--benchmark_report_aggregates_only")) args.push_back(aggregates);
  if (!has_flag(argc, argv, "--benchmark_min_time")) args.push_back(min_time);
  bool accuracy = true;
  args.erase(std::remove_if(args.begin() + 1, args.end(),
                            [&](char* a) {
                              if (std::strcmp(a, "--no-accuracy") != 0) return false;
                              accuracy = false;
                              return true;
                            }),
             args.end());
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;

  std::printf("glm::catmullRom vs pathrail uniform Catmull-Rom on walk: max |difference| %.2e\n", glm_vs_ours());
  register_raw();
  register_uniform();
  register_build();
  if (accuracy) measure_accuracy();

  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  if (accuracy) print_accuracy();
  print_memory();
  print_summary();
  return 0;
}
