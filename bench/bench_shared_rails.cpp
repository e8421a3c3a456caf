// Many rails on one path: what building them costs against one path bake, the bytes each rail adds
// on a shared path, and reading a file of 65,536 rails on one 2,000-point path and sampling one.
//
// Memory is counted by this program's own operator new (bytes live, from malloc_usable_size), so
// "bytes per rail" is what a rail adds on the heap plus sizeof(BakedRail), the path and its frame
// table being counted once, apart. The whole-process figure (peak resident set) is getrusage's.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_flags.hpp"
#include "live_bytes.hpp"
#include "fixtures/random.hpp"
#include "pathrail/json.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_builder.hpp"

namespace {

using namespace pathrail;

constexpr int kPathPoints = 2000;
constexpr int kFileRails = 65536;

// A camera-rail-like random walk of kPathPoints points (steps of 0.5 to 2 along x, wandering in y
// and z), centripetal Catmull-Rom.
RawPath walk_path() {
  pathrail_fixtures::SplitMix64 rng{0x9E3779B97F4A7C15ull};
  RawPath raw;
  raw.name = "track";
  raw.kind = PathKind::kCatmullRom;
  raw.alpha = 0.5;
  glm::dvec3 p(0.0);
  for (int i = 0; i < kPathPoints; ++i) {
    p += glm::dvec3(rng.uniform(0.5, 2.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    raw.points.push_back(p);
  }
  return raw;
}

// Rail i: speed timing, looping; orientation rmf, tangent, look-at a point or keys-free rmf with
// another up, in turn; every fifth rail with two roll keys (its own keys).
RawRail rail_number(int i) {
  RawRail rail;
  rail.name = "r" + std::to_string(i);
  rail.path = "track";
  rail.timing.mode = TimingMode::kSpeed;
  rail.timing.speed = 1.0 + i % 7;
  rail.wrap = WrapMode::kLoop;
  switch (i % 4) {
    case 0: rail.orientation.mode = OrientationMode::kRmf; break;
    case 1: rail.orientation.mode = OrientationMode::kTangent; break;
    case 2:
      rail.orientation.mode = OrientationMode::kLookAt;
      rail.orientation.has_target = true;
      rail.orientation.target = {0.0, 0.0, 0.0};
      break;
    case 3:
      rail.orientation.mode = OrientationMode::kRmf;
      rail.orientation.up = {0.0, 0.0, 1.0};
      break;
  }
  if (i % 5 == 0) rail.roll = {{0.0, 0.0}, {100.0, 0.2}};
  return rail;
}

const RawPath& the_path() {
  static const RawPath raw = walk_path();
  return raw;
}

std::vector<RawRail> rails_on_path(int count) {
  std::vector<RawRail> rails;
  rails.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) rails.push_back(rail_number(i));
  return rails;
}

// Baseline: one bake of the path.
void BM_bake_path(benchmark::State& state) {
  for (auto _ : state) {
    Result<BakedPath> path = build_path(the_path());
    benchmark::DoNotOptimize(path);
  }
}
BENCHMARK(BM_bake_path)->Unit(benchmark::kMillisecond);

// k rails on the path, built as a set: one path bake, one frame table, k small rails.
void BM_build_rails_shared(benchmark::State& state) {
  const std::vector<RawRail> rails = rails_on_path(static_cast<int>(state.range(0)));
  const std::vector<RawPath> paths{the_path()};
  for (auto _ : state) {
    Result<RailSet> set = build_rail_set(paths, rails);
    if (!set.ok()) state.SkipWithError(set.status().to_string().c_str());
    benchmark::DoNotOptimize(set);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_build_rails_shared)->Arg(1)->Arg(64)->Arg(4096)->Unit(benchmark::kMillisecond);

// The same k rails each built with its own path (build_rail from the raw path): k bakes.
void BM_build_rails_each_own_path(benchmark::State& state) {
  const std::vector<RawRail> rails = rails_on_path(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const RawRail& raw : rails) {
      Result<BakedRail> rail = build_rail(raw, the_path());
      benchmark::DoNotOptimize(rail);
    }
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_build_rails_each_own_path)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

// Bytes one rail adds on a shared path, by kind: 4,096 rails of one kind built as a set, less the
// path and its frame table (a set of one such rail).
double bytes_per_rail(const std::vector<RawPath>& paths, RawRail (*make)(int)) {
  constexpr int kCount = 4096;
  std::vector<RawRail> one{make(0)}, many;
  for (int i = 0; i < kCount; ++i) many.push_back(make(i));
  const long long before_one = pathrail_bench::live_bytes();
  Result<RailSet> base = build_rail_set(paths, one);
  const long long shared = pathrail_bench::live_bytes() - before_one;
  const long long before = pathrail_bench::live_bytes();
  Result<RailSet> set = build_rail_set(paths, many);
  const long long total = pathrail_bench::live_bytes() - before;
  if (!base.ok() || !set.ok()) return -1.0;
  return static_cast<double>(total - shared) / (kCount - 1);
}

// Rail 4i + kind of the file, without its roll keys.
RawRail rail_of_kind(int i, int kind) {
  RawRail rail = rail_number(4 * i + kind);
  rail.roll.clear();
  return rail;
}
RawRail plain_rmf(int i) { return rail_of_kind(i, 0); }  // rmf, default up, no keys
RawRail tangent(int i) { return rail_of_kind(i, 1); }
RawRail look_at(int i) { return rail_of_kind(i, 2); }
RawRail rmf_turned(int i) { return rail_of_kind(i, 3); }  // rmf, up +Z: a seed angle
RawRail rmf_with_roll(int i) {
  RawRail rail = plain_rmf(i);
  rail.roll = {{0.0, 0.0}, {100.0, 0.2}};
  return rail;
}

// Bytes: the path and its frame table once, then what each further rail adds, by kind and for the
// mix of the 65,536-rail file.
void print_bytes_per_rail() {
  const std::vector<RawPath> paths{the_path()};
  const std::vector<RawRail> one = rails_on_path(4);  // the four orientation kinds: path + table
  const long long before_one = pathrail_bench::live_bytes();
  Result<RailSet> base = build_rail_set(paths, one);
  const long long shared_bytes = pathrail_bench::live_bytes() - before_one;
  const std::vector<RawRail> many = rails_on_path(kFileRails);
  const long long before = pathrail_bench::live_bytes();
  Result<RailSet> set = build_rail_set(paths, many);
  const long long total = pathrail_bench::live_bytes() - before;
  if (!base.ok() || !set.ok()) {
    std::printf("bytes per rail: the build failed\n");
    return;
  }
  const std::size_t segments = set->paths()[0]->segment_count();
  const std::size_t frame_bytes = set->rails()[0].frames().table()->memory_bytes();
  std::printf("\n%d rails on one %zu-segment path: path + frame table %lld B once (frame table %zu B); "
              "sizeof(BakedRail) %zu B\n",
              kFileRails, segments, shared_bytes, frame_bytes, sizeof(BakedRail));
  std::printf("bytes per rail (sizeof + heap, names of up to 15 characters):\n");
  std::printf("  rmf, default up, speed timing, no keys   %6.0f\n", bytes_per_rail(paths, plain_rmf));
  std::printf("  rmf, another up (its seed angle)         %6.0f\n", bytes_per_rail(paths, rmf_turned));
  std::printf("  tangent (its up)                         %6.0f\n", bytes_per_rail(paths, tangent));
  std::printf("  look-at a point                          %6.0f\n", bytes_per_rail(paths, look_at));
  std::printf("  rmf with two roll keys                   %6.0f\n", bytes_per_rail(paths, rmf_with_roll));
  std::printf("  the file's mix (the four above in turn, roll keys on every fifth) %6.0f\n",
              static_cast<double>(total - shared_bytes) / (kFileRails - 4));
}

// The whole job of `pathrail sample FILE --rail NAME`: read a file of 65,536 rails on one path
// (no path is baked while reading), build the one rail (one path bake, one frame table), sample it.
std::string g_file;

void BM_read_file_sample_one_rail(benchmark::State& state) {
  for (auto _ : state) {
    Result<RailFile> file = read_rail_file(g_file);
    if (!file.ok()) {
      state.SkipWithError(file.status().to_string().c_str());
      break;
    }
    Result<RailSet> set = build_rail_set(file->paths, file->rails, std::vector<std::size_t>{40000});
    if (!set.ok()) {
      state.SkipWithError(set.status().to_string().c_str());
      break;
    }
    for (int f = 0; f < 600; ++f) benchmark::DoNotOptimize(set->sample(0, f / 60.0));
  }
}
BENCHMARK(BM_read_file_sample_one_rail)->Unit(benchmark::kMillisecond)->Iterations(3);

bool write_big_file(const std::string& name) {
  RailFile file;
  file.paths.push_back(the_path());
  file.rails = rails_on_path(kFileRails);
  Result<std::string> text = write_rail_json(file);
  if (!text.ok()) return false;
  return write_file_atomic(name, text.value()).ok();
}

}  // namespace

int main(int argc, char** argv) {
  using pathrail_bench::has_flag;
  // --write-file PATH: only write the 65,536-rail file (for timing `pathrail sample` as a process).
  if (argc == 3 && std::strcmp(argv[1], "--write-file") == 0) return write_big_file(argv[2]) ? 0 : 1;
  std::vector<char*> args(argv, argv + argc);
  static char reps[] = "--benchmark_repetitions=5";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  if (!has_flag(argc, argv, "--benchmark_repetitions")) args.push_back(reps);
  if (!has_flag(argc, argv, "--benchmark_report_aggregates_only")) args.push_back(aggregates);
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;

  const char* dir = std::getenv("TMPDIR");
  g_file = std::string(dir ? dir : "/tmp") + "/pathrail_bench_65536_rails.json";
  if (!write_big_file(g_file)) {
    std::fprintf(stderr, "cannot write %s\n", g_file.c_str());
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::remove(g_file.c_str());
  print_bytes_per_rail();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak resident set of this program: %.0f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  return 0;
}
