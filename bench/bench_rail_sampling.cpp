// Rail sampling: what a BakedRail / RailSet sample costs, against the reference kernel (a raw
// de Casteljau BakedPath::position at sequential parameters on the same path) in the same
// interleaved run:
//  1. every orientation mode and channel set on the 1,000-point walk (uniform Catmull-Rom), frames
//     in order with a cursor and at random times without one; the default sample (transform and
//     camera values) and with velocities; the float transform (transform_at_f);
//  2. batches: one rail at many times (sample_transforms, float), at many distances;
//  3. one frame of 10,000 rails, each on its own 100-knot path (cold caches: a 64 MiB sweep between
//     frames) or all on one shared path, float output through RailTransformsJob, on 1 and 2
//     threads (WorkerPool; wall time, with the CPU time of the whole process beside it).
//
// With no arguments it runs `--benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
// --benchmark_report_aggregates_only=true --benchmark_min_time=0.05`; any --benchmark_* flag given
// replaces its default. `--rails N` sets the many-rails count (default 10,000). After the Google
// Benchmark output it prints the tables of medians and ratios and the target verdicts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench_flags.hpp"
#include "fixtures/point_sets.hpp"
#include "fixtures/random.hpp"
#include "median_registry.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/rail/rail_jobs.hpp"

using namespace pathrail;
using namespace pathrail_bench;
using namespace pathrail_fixtures;

namespace {

constexpr std::size_t kSamples = 20000;  // per-call samples per iteration
constexpr double kFps = 60.0;
Medians g_medians;
std::size_t g_rail_count = 10000;

template <typename F>
void add(const std::string& name, double items, F fn) {
  g_medians.items[name] = items;
  benchmark::RegisterBenchmark(name.c_str(), [items, fn](benchmark::State& state) {
    for (auto _ : state) fn();
    state.SetItemsProcessed(static_cast<std::int64_t>(items) * static_cast<std::int64_t>(state.iterations()));
  });
}

// ---------------------------------------------------------------------------------------------
// 1. Per-call samples, every mode.

struct Mode {
  const char* name;
  const char* target;  // the per-call target, as a multiple of the raw position
  double limit;
};

// The modes and their targets (default sample, frames in order with a cursor).
const Mode kModes[] = {
    {"rmf", "<= 5x", 5.0},        {"tangent", "<= 5x", 5.0},      {"rmf-duration", "<= 5x", 5.0},
    {"rmf-distance-keys", "<= 5x", 5.0}, {"rmf-keys", "<= 8x", 8.0}, {"look-at", "<= 8x", 8.0},
    {"slerp", "<= 8x", 8.0},      {"squad", "<= 15x", 15.0},     {"look-at-rail", "<= 15x", 15.0},
};

// A rail of `mode` on `path` (of length L: keys are placed at fractions of it).
RawRail rail_of(const std::string& mode, const RawPath& path, double L) {
  RawRail r;
  r.name = mode;
  r.path = path.name;
  r.timing.mode = TimingMode::kSpeed;
  r.timing.speed = 10.0;
  r.orientation.mode = OrientationMode::kRmf;
  if (mode == "tangent") r.orientation.mode = OrientationMode::kTangent;
  if (mode == "rmf-duration") {
    r.timing.mode = TimingMode::kDuration;
    r.timing.duration = 400.0;
    parse_ease_name("ease-in-out", &r.timing.ease);
  }
  if (mode == "rmf-distance-keys") {
    r.timing.mode = TimingMode::kDistanceKeys;
    r.timing.distance_keys = {{0.0, 0.0}, {100.0, 0.25 * L}, {300.0, 0.6 * L}, {400.0, L}};
  }
  if (mode == "rmf-keys") {
    r.roll = {{0.0, 0.0}, {0.3 * L, 0.5}, {0.8 * L, -0.3}};
    r.scale = {{0.0, {1, 1, 1}}, {0.5 * L, {2, 1, 0.5}}};
    r.has_camera = true;
    r.camera.yfov_keys = {{0.0, 0.6}, {0.7 * L, 1.1}};
  }
  if (mode == "look-at" || mode == "look-at-rail") {
    r.orientation.mode = OrientationMode::kLookAt;
    r.orientation.has_target = mode == "look-at";
    r.orientation.target = {10.0, 50.0, -20.0};
    if (mode == "look-at-rail") r.orientation.target_rail = "subject";
  }
  if (mode == "slerp" || mode == "squad") {
    r.orientation.mode = OrientationMode::kKeys;
    SplitMix64 rng{kSeed + 5};
    for (std::size_t i = 0; i < path.points.size(); ++i)
      r.orientation.rotations.push_back(glm::normalize(
          glm::dquat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))));
    if (mode == "squad") r.orientation.interpolation = RotationInterpolation::kCubic;
  }
  return r;
}

struct ModeRails {
  RailSet set;  // rails()[m] is kModes[m]; the last rail is the look-at-rail's subject
};

const ModeRails& mode_rails() {
  static const ModeRails rails = [] {
    const Fixture& f = fixture("walk-uniform");
    std::vector<RawRail> raw;
    const double L = f.path.length();
    for (const Mode& m : kModes) raw.push_back(rail_of(m.name, f.raw, L));
    RawRail subject = rail_of("rmf", f.raw, L);
    subject.name = "subject";
    subject.timing.speed = 7.0;
    raw.push_back(subject);
    Result<RailSet> set = build_rail_set({f.raw}, raw);
    if (!set.ok()) {
      std::fprintf(stderr, "rail set: %s\n", set.status().to_string().c_str());
      std::exit(1);
    }
    return ModeRails{std::move(set).value()};
  }();
  return rails;
}

glm::dvec3 g_sink_v{0.0};
float g_sink_f = 0.0f;

void register_raw() {
  const BakedPath& path = fixture("walk-uniform").path;
  add("raw-position", kSamples, [&path] {
    const std::size_t n = path.segment_count();
    const double scale = static_cast<double>(n) / kSamples;
    glm::dvec3 sum(0.0);
    for (std::size_t k = 0; k < kSamples; ++k) {
      const double t = static_cast<double>(k) * scale;
      const std::size_t i = std::min(static_cast<std::size_t>(t), n - 1);
      sum += path.position({i, t - static_cast<double>(i)});
    }
    g_sink_v += sum;
  });
}

std::vector<double> random_times(double duration, std::uint64_t seed) {
  SplitMix64 rng{seed};
  std::vector<double> times(kSamples);
  for (double& t : times) t = rng.uniform(0.0, duration);
  return times;
}

void register_modes() {
  const RailSet& set = mode_rails().set;
  for (std::size_t m = 0; m < std::size(kModes); ++m) {
    const std::string name = kModes[m].name;
    const double T = set.rails()[m].duration();
    const double step = T / kSamples;
    add("seq/" + name, kSamples, [&set, m, step] {
      RailCursor cursor;
      glm::dvec3 sum(0.0);
      for (std::size_t k = 0; k < kSamples; ++k) sum += set.sample(m, static_cast<double>(k) * step, &cursor).transform.position;
      g_sink_v += sum;
    });
    add("seq-velocities/" + name, kSamples, [&set, m, step] {
      RailCursor cursor;
      glm::dvec3 sum(0.0);
      for (std::size_t k = 0; k < kSamples; ++k)
        sum += set.sample(m, static_cast<double>(k) * step, &cursor, SampleFields::kVelocities).angular_velocity;
      g_sink_v += sum;
    });
    auto times = std::make_shared<std::vector<double>>(random_times(T, kSeed + m));
    add("rand/" + name, kSamples, [&set, m, times] {
      glm::dvec3 sum(0.0);
      for (double t : *times) sum += set.sample(m, t).transform.position;
      g_sink_v += sum;
    });
    if (!set.rails()[m].looks_at_rail()) {
      add("seq-float/" + name, kSamples, [&set, m, step] {
        const BakedRail& rail = set.rails()[m];
        RailCursor cursor;
        float sum = 0.0f;
        for (std::size_t k = 0; k < kSamples; ++k)
          sum += rail.transform_at_f(static_cast<double>(k) * step, glm::dvec3(0.0), &cursor).rotation.w;
        g_sink_f += sum;
      });
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 2. One rail, many times or distances.

void register_batches() {
  const BakedRail& rail = mode_rails().set.rails()[0];
  auto times = std::make_shared<std::vector<double>>(kSamples);
  auto distances = std::make_shared<std::vector<double>>(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k) {
    (*times)[k] = rail.duration() * static_cast<double>(k) / kSamples;
    (*distances)[k] = rail.path().length() * static_cast<double>(k) / kSamples;
  }
  auto out = std::make_shared<std::vector<Transform>>(kSamples);
  auto out_f = std::make_shared<std::vector<TransformF>>(kSamples);
  add("batch-times/rmf", kSamples, [&rail, times, out] {
    RailCursor cursor;
    sample_transforms(rail, times->data(), kSamples, out->data(), &cursor);
    g_sink_v += (*out)[kSamples / 2].position;
  });
  add("batch-times-float/rmf", kSamples, [&rail, times, out_f] {
    RailCursor cursor;
    sample_transforms(rail, times->data(), kSamples, out_f->data(), glm::dvec3(0.0), &cursor);
    g_sink_f += (*out_f)[kSamples / 2].rotation.w;
  });
  add("batch-distances-float/rmf", kSamples, [&rail, distances, out_f] {
    RailCursor cursor;
    sample_transforms_at_distances(rail, distances->data(), kSamples, out_f->data(), glm::dvec3(0.0), &cursor);
    g_sink_f += (*out_f)[kSamples / 2].rotation.w;
  });
}

// ---------------------------------------------------------------------------------------------
// 3. Many rails, one frame.

RawPath walk_path(std::size_t index, std::size_t knots) {
  SplitMix64 rng{kSeed ^ (0x51D5ull * (index + 1))};
  RawPath raw;
  raw.name = "p" + std::to_string(index);
  raw.kind = PathKind::kCatmullRom;
  raw.alpha = 0.5;
  glm::dvec3 p(rng.uniform(-500, 500), rng.uniform(0, 50), rng.uniform(-500, 500));
  for (std::size_t k = 0; k < knots; ++k) {
    raw.points.push_back(p);
    p += glm::dvec3(rng.uniform(-10, 10), rng.uniform(-2, 2), rng.uniform(-10, 10));
  }
  return raw;
}

struct ManyRails {
  std::vector<BakedRail> rails;
  std::vector<const BakedRail*> pointers;
  std::vector<RailCursor> cursors;
  std::vector<TransformF> out;
  double duration = 0.0;  // the shortest rail's
};

// `distinct`: rail r on path r; otherwise every rail on path 0 (one bake, one frame table).
std::unique_ptr<ManyRails> make_many(std::size_t count, bool distinct) {
  auto many = std::make_unique<ManyRails>();
  many->rails.resize(count);
  std::vector<std::shared_ptr<const BakedPath>> paths(distinct ? count : 1);
  std::vector<std::shared_ptr<const RotationMinimizingFrames>> frames(paths.size());
  WorkerPool pool(2);
  pool.for_ranges(paths.size(), 16, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      Result<BakedPath> built = build_path(walk_path(i, 100));
      if (!built.ok()) std::abort();
      paths[i] = std::make_shared<const BakedPath>(std::move(built).value());
      frames[i] = make_frame_table(*paths[i]);
    }
  });
  many->duration = INFINITY;
  for (std::size_t r = 0; r < count; ++r) {
    const std::size_t i = distinct ? r : 0;
    RawRail raw;
    raw.name = "r" + std::to_string(r);
    raw.path = paths[i]->name();
    raw.timing.mode = TimingMode::kSpeed;
    raw.timing.speed = 5.0 + static_cast<double>(r % 7);
    raw.wrap = WrapMode::kLoop;
    raw.timing.start = -0.01 * static_cast<double>(r % 100);
    Result<BakedRail> rail = build_rail(raw, paths[i], frames[i]);
    if (!rail.ok()) std::abort();
    many->rails[r] = std::move(rail).value();
    many->duration = std::min(many->duration, many->rails[r].duration());
  }
  for (const BakedRail& rail : many->rails) many->pointers.push_back(&rail);
  many->cursors.resize(count);
  many->out.resize(count);
  return many;
}

std::vector<unsigned char> g_evict(64u << 20);

void evict_caches() {
  for (std::size_t k = 0; k < g_evict.size(); k += 64) g_evict[k] = static_cast<unsigned char>(g_evict[k] + 1);
  benchmark::ClobberMemory();
}

void register_many(const ManyRails& many, const std::string& label, bool cold) {
  for (unsigned threads : {1u, 2u}) {
    const std::string name = "frame/" + label + "/" + std::to_string(threads) + "-thread";
    g_medians.items[name] = static_cast<double>(many.rails.size());
    auto pool = std::make_shared<WorkerPool>(threads);
    benchmark::RegisterBenchmark(name.c_str(), [&many, pool, cold](benchmark::State& state) {
      ManyRails& m = const_cast<ManyRails&>(many);
      RailTransformsJob job;
      job.rails = m.pointers.data();
      job.count = m.rails.size();
      job.cursors = m.cursors.data();
      job.out_f = m.out.data();
      std::size_t frame = 0;
      for (auto _ : state) {
        if (cold) {
          state.PauseTiming();
          evict_caches();
          state.ResumeTiming();
        }
        job.time = static_cast<double>(frame++ % 600) / kFps;
        run_job(job, *pool, 256);
        benchmark::DoNotOptimize(m.out[m.out.size() / 2]);
      }
      state.SetItemsProcessed(static_cast<std::int64_t>(m.rails.size()) * static_cast<std::int64_t>(state.iterations()));
    })->UseRealTime()->MeasureProcessCPUTime();
  }
}

// ---------------------------------------------------------------------------------------------
// Tables and verdicts.

const char* verdict(bool met) { return met ? "met" : "missed"; }

void print_summary() {
  const double raw = g_medians.per_item("raw-position");
  std::printf("\n## Rail samples, ns per sample (median CPU time) and x raw position (%.2f ns)\n\n", raw);
  std::printf("| mode | seq (cursor) | x raw | target | verdict | random | random / seq (<= 2) | seq + velocities | x raw "
              "(<= 10 for rmf/tangent) | float transform | x raw |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Mode& m : kModes) {
    const std::string n = m.name;
    const double seq = g_medians.per_item("seq/" + n), rnd = g_medians.per_item("rand/" + n);
    const double vel = g_medians.per_item("seq-velocities/" + n), flt = g_medians.per_item("seq-float/" + n);
    std::printf("| %s | %.1f | %.1fx | %s | %s | %.1f | %.2f (%s) | %.1f | %.1fx | %.1f | %.1fx |\n", m.name, seq,
                seq / raw, m.target, verdict(seq / raw <= m.limit), rnd, rnd / seq, verdict(rnd / seq <= 2.0), vel,
                vel / raw, flt, flt / raw);
  }
  std::printf("\n## One rail, many times or distances (ns per sample)\n\n| batch | ns | x raw |\n|---|---|---|\n");
  for (const char* b : {"batch-times/rmf", "batch-times-float/rmf", "batch-distances-float/rmf"}) {
    const double v = g_medians.per_item(b);
    std::printf("| %s | %.1f | %.1fx |\n", b, v, v / raw);
  }
  std::printf("\n## One frame of %zu rails, float transforms (RailTransformsJob on a WorkerPool)\n\n", g_rail_count);
  std::printf("| paths | threads | wall ms per frame | CPU ms (process) | ns per rail (wall) | wall 1 thread / this |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const char* label : {"distinct-cold", "shared"}) {
    const std::string one = std::string("frame/") + label + "/1-thread";
    for (const char* threads : {"1-thread", "2-thread"}) {
      const std::string name = std::string("frame/") + label + "/" + threads;
      const double items = g_medians.items[name];
      const double wall = g_medians.per_item(name) * items * 1e-6, cpu = g_medians.cpu_per_item(name) * items * 1e-6;
      std::printf("| %s | %s | %.3f | %.3f | %.1f | %.2fx |\n", label, threads, wall, cpu, g_medians.per_item(name),
                  g_medians.per_item(one) / g_medians.per_item(name));
    }
  }
  const double cold1 = g_medians.per_item("frame/distinct-cold/1-thread") * g_medians.items["frame/distinct-cold/1-thread"] * 1e-6;
  const double cold2 = g_medians.per_item("frame/distinct-cold/2-thread") * g_medians.items["frame/distinct-cold/2-thread"] * 1e-6;
  std::printf("\nVerdicts: %zu distinct rails, one thread <= 1 ms: %.3f ms, %s; two threads >= 1.7x less wall: %.2fx, %s\n",
              g_rail_count, cold1, verdict(cold1 <= 1.0), cold1 / cold2, verdict(cold1 / cold2 >= 1.7));
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--rails") == 0 && i + 1 < argc) {
      g_rail_count = static_cast<std::size_t>(std::strtoull(argv[++i], nullptr, 10));
      continue;
    }
    args.push_back(argv[i]);
  }
  static char reps[] = "--benchmark_repetitions=5";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  static char min_time[] = "--benchmark_min_time=0.05";
  const int given = static_cast<int>(args.size());
  if (!has_flag(given, args.data(), "--benchmark_repetitions")) args.push_back(reps);
  if (!has_flag(given, args.data(), "--benchmark_enable_random_interleaving")) args.push_back(interleave);
  if (!has_flag(given, args.data(), "--benchmark_report_aggregates_only")) args.push_back(aggregates);
  if (!has_flag(given, args.data(), "--benchmark_min_time")) args.push_back(min_time);
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;

  register_raw();
  register_modes();
  register_batches();
  std::fprintf(stderr, "building %zu rails on distinct 100-knot paths and %zu on one ...\n", g_rail_count, g_rail_count);
  const std::unique_ptr<ManyRails> distinct = make_many(g_rail_count, true);
  const std::unique_ptr<ManyRails> shared = make_many(g_rail_count, false);
  register_many(*distinct, "distinct-cold", true);
  register_many(*shared, "shared", false);

  MedianReporter reporter(&g_medians);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  print_summary();
  std::printf("(sinks %g %g)\n", g_sink_v.x + g_sink_v.y + g_sink_v.z, static_cast<double>(g_sink_f));
  return 0;
}
