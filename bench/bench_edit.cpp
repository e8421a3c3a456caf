// Live edits: what one PathEditor edit costs (the new baked path and frame table ready, i.e. the
// editor call returning) against the full rebuild an edit needed before, on a random-walk
// centripetal Catmull-Rom path of 1,000 and 10,000 points, at the path's start, middle and end.
//
//   move/N/pos           one point moved (alternating between two positions, so the path does not
//                        drift); CPU time per edit.
//   move_rail/N/pos      the same plus build_rail of one default rmf rail on the new path and
//                        frames (no re-bake): "new path, frames and an rmf rail ready".
//   insert/N/pos         a point inserted at the index; each iteration then removes it again,
//                        untimed: manual timing with the thread's CPU clock around the insert only.
//   remove/N/pos         the same pair, the remove timed (the insert untimed).
//   insert_remove/N/pos  the pair, both timed (CPU time per iteration = two edits; a check on the
//                        two manual timings).
//   full_rebake/N        build_path(raw) + make_frame_table(path): what an edit cost before.
//   build_path/N         build_path(raw) alone.
//
// pos is start (index 2), middle (N/2) or end (N - 3). After the run: medians per edit, the full
// rebake beside them and its ratio to the edit, then bytes per segment of the table (curves
// included) and of the frame table, and what one edit allocates while the old path is still held
// (counted by this program's operator new: malloc_usable_size of each live block).
//
// With no arguments it runs --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; a
// --benchmark_* flag given replaces its default.
//
// glibc's malloc is set (mallopt) to keep its heap top and to map no block on its own: an edit
// allocates and frees 0.1-0.7 MB, and with the defaults, depending on where the blocks fall, every
// edit can trim the heap top that the next one grows again, or map and unmap a block, faulting in
// fresh pages each time (with 64-segment chunks that made some 1,000-point edits 2-7x slower, at
// positions that changed from run to run). `--default-malloc` leaves glibc's defaults.
#include <malloc.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_flags.hpp"
#include "live_bytes.hpp"
#include "fixtures/point_sets.hpp"
#include "fixtures/random.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/frames.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/tools/path_editor.hpp"

namespace {

using namespace pathrail;

constexpr int kSizes[] = {1000, 10000};
const char* const kPositions[] = {"start", "middle", "end"};

// The point index an edit at `pos` touches on an n-point path.
std::size_t edit_index(int n, int pos) {
  switch (pos) {
    case 0: return 2;
    case 1: return static_cast<std::size_t>(n / 2);
    default: return static_cast<std::size_t>(n - 3);
  }
}

// A camera-rail-like random walk of n points (steps of 0.5 to 2 along x, ±1 in y and z; splitmix64,
// the same seed and steps as bench_shared_rails' 2,000-point path), centripetal Catmull-Rom.
RawPath walk_path(int n) {
  pathrail_fixtures::SplitMix64 rng{0x9E3779B97F4A7C15ull};
  RawPath raw;
  raw.name = "track";
  raw.kind = PathKind::kCatmullRom;
  raw.alpha = 0.5;
  glm::dvec3 p(0.0);
  for (int i = 0; i < n; ++i) {
    p += glm::dvec3(rng.uniform(0.5, 2.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    raw.points.push_back(p);
  }
  return raw;
}

// One editor per size, shared by the benchmarks: each benchmark leaves the path as it found it.
struct EditFixture {
  RawPath raw;
  std::optional<PathEditor> editor;
  RawRail rail;  // a default rail (rmf, the path's own time) named "cam" on the path
};

EditFixture& fixture(int n) {
  static std::map<int, std::unique_ptr<EditFixture>> cache;
  std::unique_ptr<EditFixture>& slot = cache[n];
  if (!slot) {
    slot = std::make_unique<EditFixture>();
    slot->raw = walk_path(n);
    Result<PathEditor> editor = PathEditor::create(slot->raw);
    if (!editor.ok()) {
      std::fprintf(stderr, "walk %d: %s\n", n, editor.status().to_string().c_str());
      std::abort();
    }
    slot->editor.emplace(std::move(editor).value());
    slot->rail.name = "cam";
    slot->rail.path = slot->raw.name;
  }
  return *slot;
}

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The other position a moved point alternates with.
glm::dvec3 moved(const glm::dvec3& p) { return p + glm::dvec3(0.3, 0.4, -0.3); }
// The point inserted at index i: between points i - 1 and i, lifted a little.
glm::dvec3 inserted(const RawPath& raw, std::size_t i) {
  return 0.5 * (raw.points[i - 1] + raw.points[i]) + glm::dvec3(0.0, 0.25, 0.0);
}

void report_edit(benchmark::State& state, const PathEditor& editor, int n) {
  state.counters["rebaked"] = static_cast<double>(editor.last_rebaked_segments());
  state.counters["segments"] = static_cast<double>(n - 1);
}

void move_bench(benchmark::State& state, int n, int pos, bool with_rail) {
  EditFixture& f = fixture(n);
  PathEditor& editor = *f.editor;
  const std::size_t i = edit_index(n, pos);
  const glm::dvec3 a = f.raw.points[i], b = moved(a);
  bool at_b = false;
  for (auto _ : state) {
    at_b = !at_b;
    Status s = editor.move_point(i, at_b ? b : a);
    if (!s) {
      state.SkipWithError(s.to_string().c_str());
      break;
    }
    benchmark::DoNotOptimize(editor.path().get());
    benchmark::DoNotOptimize(editor.frames().get());
    if (with_rail) {
      Result<BakedRail> rail = build_rail(f.rail, editor.path(), editor.frames());
      if (!rail.ok()) {
        state.SkipWithError(rail.status().to_string().c_str());
        break;
      }
      benchmark::DoNotOptimize(rail);
    }
    benchmark::ClobberMemory();
  }
  report_edit(state, editor, n);
  if (at_b && !editor.move_point(i, a)) state.SkipWithError("could not move the point back");
}

// mode 0: the insert timed, 1: the remove timed (manual time, thread CPU clock); 2: both (CPU time).
void insert_remove_bench(benchmark::State& state, int n, int pos, int mode) {
  EditFixture& f = fixture(n);
  PathEditor& editor = *f.editor;
  const std::size_t i = edit_index(n, pos);
  const glm::dvec3 p = inserted(f.raw, i);
  std::size_t rebaked_insert = 0, rebaked_remove = 0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    Status s = editor.insert_point(i, p);
    const double t1 = thread_seconds();
    if (!s) {
      state.SkipWithError(s.to_string().c_str());
      break;
    }
    benchmark::DoNotOptimize(editor.path().get());
    benchmark::DoNotOptimize(editor.frames().get());
    rebaked_insert = editor.last_rebaked_segments();
    const double t2 = thread_seconds();
    Status r = editor.remove_point(i);
    const double t3 = thread_seconds();
    if (!r) {
      state.SkipWithError(r.to_string().c_str());
      break;
    }
    benchmark::DoNotOptimize(editor.path().get());
    benchmark::DoNotOptimize(editor.frames().get());
    benchmark::ClobberMemory();
    rebaked_remove = editor.last_rebaked_segments();
    if (mode == 0) state.SetIterationTime(t1 - t0);
    if (mode == 1) state.SetIterationTime(t3 - t2);
  }
  state.counters["rebaked"] = static_cast<double>(mode == 1 ? rebaked_remove : rebaked_insert);
  state.counters["segments"] = static_cast<double>(n - 1);
  if (mode == 2) state.counters["edits"] = 2.0;
}

void full_rebake_bench(benchmark::State& state, int n, bool frames) {
  const RawPath& raw = fixture(n).raw;
  for (auto _ : state) {
    Result<BakedPath> path = build_path(raw);
    if (!path.ok()) {
      state.SkipWithError(path.status().to_string().c_str());
      break;
    }
    benchmark::DoNotOptimize(path);
    if (frames) {
      std::shared_ptr<const RotationMinimizingFrames> table = make_frame_table(*path);
      benchmark::DoNotOptimize(table);
    }
    benchmark::ClobberMemory();
  }
  state.counters["segments"] = static_cast<double>(n - 1);
}

void register_all() {
  for (int n : kSizes) {
    const std::string N = std::to_string(n);
    for (int pos = 0; pos < 3; ++pos) {
      const std::string at = N + "/" + kPositions[pos];
      benchmark::RegisterBenchmark(("move/" + at).c_str(), move_bench, n, pos, false)
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("move_rail/" + at).c_str(), move_bench, n, pos, true)
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("insert/" + at).c_str(), insert_remove_bench, n, pos, 0)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("remove/" + at).c_str(), insert_remove_bench, n, pos, 1)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("insert_remove/" + at).c_str(), insert_remove_bench, n, pos, 2)
          ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RegisterBenchmark(("full_rebake/" + N).c_str(), full_rebake_bench, n, true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("build_path/" + N).c_str(), full_rebake_bench, n, false)
        ->Unit(benchmark::kMillisecond);
  }
}

// Medians the reporter sees: µs per iteration, CPU time (manual time for the manual-timed runs);
// single runs when run without repetitions.
std::map<std::string, double> g_medians;
std::map<std::string, double> g_singles;

class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      std::string name = run.run_name.str();
      const std::string manual = "/manual_time";
      const bool is_manual =
          name.size() > manual.size() && name.compare(name.size() - manual.size(), manual.size(), manual) == 0;
      if (is_manual) name.resize(name.size() - manual.size());
      const double t = (is_manual ? run.GetAdjustedRealTime() : run.GetAdjustedCPUTime()) * unit_to_us(run.time_unit);
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") g_medians[name] = t;
      if (run.run_type == Run::RT_Iteration && g_medians.count(name) == 0) g_singles[name] = t;
    }
    ConsoleReporter::ReportRuns(runs);
  }

 private:
  static double unit_to_us(benchmark::TimeUnit unit) {
    switch (unit) {
      case benchmark::kNanosecond: return 1e-3;
      case benchmark::kMicrosecond: return 1.0;
      case benchmark::kMillisecond: return 1e3;
      case benchmark::kSecond: return 1e6;
    }
    return 1.0;
  }
};

double us(const std::string& name) {
  auto it = g_medians.find(name);
  if (it != g_medians.end()) return it->second;
  auto single = g_singles.find(name);
  return single != g_singles.end() ? single->second : NAN;
}

void print_summary() {
  std::printf("\n## Live edits, µs per edit (median, CPU time), and the full rebake it replaces\n\n");
  std::printf("| path | position | move | move + rmf rail | insert | remove | (insert + remove) / 2 | "
              "full rebake (path + frames) | build_path alone | full rebake / move | full rebake / insert |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : kSizes) {
    const std::string N = std::to_string(n);
    const double full = us("full_rebake/" + N), bake = us("build_path/" + N);
    for (int pos = 0; pos < 3; ++pos) {
      const std::string at = N + "/" + kPositions[pos];
      const double mv = us("move/" + at), ins = us("insert/" + at);
      std::printf("| %d points | %s (index %zu) | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f | %.0f | %.0fx | %.0fx |\n",
                  n, kPositions[pos], edit_index(n, pos), mv, us("move_rail/" + at), ins, us("remove/" + at),
                  us("insert_remove/" + at) / 2.0, full, bake, full / mv, full / ins);
    }
  }
}

// Bytes per segment of a baked path's table (curves included) and of its frame table.
void print_bytes(const char* what, const BakedPath& path, const RotationMinimizingFrames& frames) {
  const double segments = static_cast<double>(path.segment_count());
  const ArcLengthTable& table = path.arc_length_table();
  std::printf("  %-34s %5.0f segments  %5.2f sub-intervals/seg  table+curve %4.0f B/seg  frames %4.0f B/seg  "
              "(chunks: table %zu, frames %zu)\n",
              what, segments, static_cast<double>(table.subinterval_count()) / segments,
              static_cast<double>(table.memory_bytes()) / segments,
              static_cast<double>(frames.memory_bytes()) / segments,
              table.chunk_count(), frames.chunk_count());
}

// What one edit allocates while the previous path and frames are still held (a sampling thread
// keeping them), and how many of the previous chunks the new path and frames share.
void print_edit_sharing(int n, int pos) {
  EditFixture& f = fixture(n);
  PathEditor& editor = *f.editor;
  const std::size_t i = edit_index(n, pos);
  const std::shared_ptr<const BakedPath> old_path = editor.path();
  const std::shared_ptr<const RotationMinimizingFrames> old_frames = editor.frames();
  const glm::dvec3 a = f.raw.points[i];
  const long long before = pathrail_bench::live_bytes();
  if (!editor.move_point(i, moved(a))) {
    std::printf("  the move failed\n");
    return;
  }
  const long long added = pathrail_bench::live_bytes() - before;
  const ArcLengthTable& t_new = editor.path()->arc_length_table();
  const ArcLengthTable& t_old = old_path->arc_length_table();
  std::size_t shared_table = 0, shared_frames = 0;
  for (std::size_t c = 0; c < t_new.chunk_count(); ++c)
    for (std::size_t d = 0; d < t_old.chunk_count(); ++d)
      if (t_new.shares_chunk(c, t_old, d)) {
        ++shared_table;
        break;
      }
  const RotationMinimizingFrames& fr_new = *editor.frames();
  for (std::size_t c = 0; c < fr_new.chunk_count(); ++c)
    for (std::size_t d = 0; d < old_frames->chunk_count(); ++d)
      if (fr_new.shares_chunk(c, *old_frames, d)) {
        ++shared_frames;
        break;
      }
  std::printf("  move at %-6s of %5d points: %7lld B more live, table chunks shared "
              "%zu/%zu, frame chunks shared %zu/%zu, %zu segments re-baked\n",
              kPositions[pos], n, added, shared_table, t_new.chunk_count(), shared_frames, fr_new.chunk_count(),
              editor.last_rebaked_segments());
  if (!editor.move_point(i, a)) std::printf("  could not move the point back\n");
}

void print_memory() {
  std::printf("\n## Bytes per segment (tolerance 1e-6; ArcLengthTable::memory_bytes includes the curves)\n\n");
  for (int n : kSizes) {  // a fresh full build (an edited path's chunks may be grouped otherwise)
    Result<BakedPath> path = build_path(fixture(n).raw);
    if (!path.ok()) continue;
    const std::string what = "edit walk, " + std::to_string(n) + " points";
    print_bytes(what.c_str(), *path, *make_frame_table(*path));
  }
  const pathrail_fixtures::Fixture& fx = pathrail_fixtures::fixture("walk-centripetal");
  const std::shared_ptr<const RotationMinimizingFrames> fx_frames = make_frame_table(fx.path);
  print_bytes("fixtures walk-centripetal", fx.path, *fx_frames);
  std::printf("\n## One edit's new memory while the old path and frames are held\n\n");
  for (int n : kSizes)
    for (int pos = 0; pos < 3; ++pos) print_edit_sharing(n, pos);
}

}  // namespace

int main(int argc, char** argv) {
  using pathrail_bench::has_flag;
  std::vector<char*> args;
  bool default_malloc = false;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strcmp(argv[i], "--default-malloc") == 0) {
      default_malloc = true;
      continue;
    }
    args.push_back(argv[i]);
  }
  if (!default_malloc) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // glibc's largest: no block of an edit is mapped apart
    mallopt(M_TRIM_THRESHOLD, 256 << 20);  // the heap top is kept between edits
  }
  std::printf("malloc: %s\n", default_malloc ? "glibc defaults" : "mmap threshold 32 MiB, trim threshold 256 MiB");
  static char reps[] = "--benchmark_repetitions=5";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  if (!has_flag(argc, argv, "--benchmark_repetitions")) args.push_back(reps);
  if (!has_flag(argc, argv, "--benchmark_report_aggregates_only")) args.push_back(aggregates);
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;

  register_all();
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  print_summary();
  print_memory();
  return 0;
}
