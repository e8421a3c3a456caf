// Instruction counts of the sample paths, for `valgrind --tool=callgrind --collect-atstart=no`.
// Built with -O3 -mavx2 -mfma against a copy of the runtime built the same way. Each kernel runs
// once untimed (warm-up: lazy binding, first-touch), then `runs` times between two
// CALLGRIND_TOGGLE_COLLECT markers, then CALLGRIND_DUMP_STATS_AT("<kernel>/<fixture> items=<n>"),
// where n is the samples (or built segments) of all runs together. bench_callgrind turns the dumps
// into instructions per item. Outside valgrind the markers do nothing and it just runs.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <string>
#include <vector>

#include "fixtures/point_sets.hpp"
#include "kernels.hpp"
#include "pathrail/path/batch_eval.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_builder.hpp"

using namespace pathrail;
using namespace pathrail_bench;
using namespace pathrail_fixtures;

namespace {

constexpr std::size_t kSamples = 100000;
constexpr std::size_t kExactSamples = 10000;
std::vector<glm::dvec3> g_ring(kRing);

template <typename F>
void measure(const std::string& name, std::size_t items_per_run, int runs, F&& kernel, bool warm_up = true) {
  if (warm_up) kernel();
  CALLGRIND_TOGGLE_COLLECT;
  for (int r = 0; r < runs; ++r) kernel();
  CALLGRIND_TOGGLE_COLLECT;
  const std::string label = name + " items=" + std::to_string(items_per_run * static_cast<std::size_t>(runs));
  CALLGRIND_DUMP_STATS_AT(label.c_str());
  std::printf("%s\n", label.c_str());
}

__attribute__((noinline)) void raw_seq(const BakedPath& path) {
  const std::size_t segments = path.segment_count();
  const double scale = static_cast<double>(segments) / static_cast<double>(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double t = static_cast<double>(k) * scale;
    const std::size_t i = std::min(static_cast<std::size_t>(t), segments - 1);
    g_ring[k & (kRing - 1)] = path.position({i, t - static_cast<double>(i)});
  }
}

__attribute__((noinline)) void raw_rand(const BakedPath& path, const std::vector<double>& params) {
  const std::size_t segments = path.segment_count();
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double t = params[k];
    const std::size_t i = std::min(static_cast<std::size_t>(t), segments - 1);
    g_ring[k & (kRing - 1)] = path.position({i, t - static_cast<double>(i)});
  }
}

__attribute__((noinline)) void uniform_seq(const BakedPath& path) {
  DistanceCursor cursor;
  const double step = path.length() / static_cast<double>(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k)
    g_ring[k & (kRing - 1)] = path.position(path.locate_distance(static_cast<double>(k) * step, &cursor));
}

// The batch form: positions at evenly spaced distances (BakedPath::positions_at_distances).
std::vector<glm::dvec3> g_batch(kSamples);
__attribute__((noinline)) void uniform_batch(const BakedPath& path) {
  path.positions_at_distances(0.0, path.length() / static_cast<double>(kSamples), kSamples, g_batch.data());
}

__attribute__((noinline)) void uniform_rand(const BakedPath& path, const std::vector<double>& distances) {
  for (std::size_t k = 0; k < kSamples; ++k) g_ring[k & (kRing - 1)] = path.position(path.locate_distance(distances[k]));
}

__attribute__((noinline)) void uniform_exact(const BakedPath& path) {
  const double step = path.length() / static_cast<double>(kExactSamples);
  for (std::size_t k = 0; k < kExactSamples; ++k)
    g_ring[k & (kRing - 1)] = path.position(path.locate_distance_exact(static_cast<double>(k) * step));
}

// A rail sample at frame times with a cursor, on a rail of `mode` with speed timing along the
// fixture's path: the default sample (transform and camera values), or with `fields`.
__attribute__((noinline)) void rail_seq(const BakedRail& rail, SampleFields fields = SampleFields::kTransform) {
  RailCursor cursor;
  const double step = rail.duration() / static_cast<double>(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k)
    g_ring[k & (kRing - 1)] = rail.sample(static_cast<double>(k) * step, &cursor, nullptr, fields).transform.position;
}

// The default sample at random times, without a cursor.
__attribute__((noinline)) void rail_rand(const BakedRail& rail, const std::vector<double>& times) {
  for (std::size_t k = 0; k < kSamples; ++k) g_ring[k & (kRing - 1)] = rail.sample(times[k]).transform.position;
}

// The float transform (transform_at_f) at frame times with a cursor.
std::vector<glm::vec3> g_ring_f(kRing);
__attribute__((noinline)) void rail_float_seq(const BakedRail& rail) {
  RailCursor cursor;
  const double step = rail.duration() / static_cast<double>(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k)
    g_ring_f[k & (kRing - 1)] = rail.transform_at_f(static_cast<double>(k) * step, glm::dvec3(0.0), &cursor).position;
}

BakedRail rail_on(const Fixture& f, OrientationMode mode) {
  RawRail raw;
  raw.name = "r";
  raw.path = f.raw.name;
  raw.timing.mode = TimingMode::kSpeed;
  raw.timing.speed = 10.0;
  raw.orientation.mode = mode;
  raw.orientation.has_target = mode == OrientationMode::kLookAt;
  Result<BakedRail> rail = build_rail(raw, f.raw);
  if (!rail.ok()) std::printf("rail build failed: %s\n", rail.status().to_string().c_str());
  return std::move(rail).value();
}

}  // namespace

int main() {
  // Raw kernels (float, -ffp-contract=fast object): per-call glm, per-call Horner, batch.
  {
    const Fixture& f = fixture("walk-uniform");
    std::vector<glm::vec3> ext;
    for (const glm::dvec3& p : extended_points(f.points)) ext.push_back(glm::vec3(p));
    const PowerBasisPath<float> power(f.path);
    std::vector<float> u(100);
    for (std::size_t j = 0; j < u.size(); ++j) u[j] = static_cast<float>(j) / 100.0f;
    std::vector<glm::vec3> ring(kRing);
    std::vector<float> soa(3 * kBatchSlots * kBatchSlotSize);
    const std::size_t n = f.path.segment_count() * u.size();
    measure("glm-float-fma/" + f.name, n, 1, [&] { contract_fast::glm_seq(ext.data(), f.path.segment_count(), n, ring.data()); });
    measure("horner-float-fma/" + f.name, n, 1, [&] { contract_fast::horner_seq(power, n, ring.data()); });
    measure("batch-soa-float-fma/" + f.name, n, 1,
            [&] { contract_fast::batch_soa(power, u.data(), u.size(), soa.data()); });
  }
  // Smooth rails and the stress set (cube-centripetal is left out to keep the run short).
  for (const char* name : {"walk-uniform", "walk-centripetal", "cube-uniform"}) {
    const Fixture& f = fixture(name);
    SplitMix64 rng{kSeed + 17};
    std::vector<double> distances, params;
    for (std::size_t k = 0; k < kSamples; ++k) {
      distances.push_back(rng.uniform(0.0, f.path.length()));
      params.push_back(rng.uniform(0.0, static_cast<double>(f.path.segment_count())));
    }
    const BakedPath& path = f.path;
    measure("raw-seq/" + f.name, kSamples, 1, [&] { raw_seq(path); });
    measure("raw-rand/" + f.name, kSamples, 1, [&] { raw_rand(path, params); });
    measure("uniform-seq/" + f.name, kSamples, 1, [&] { uniform_seq(path); });
    measure("uniform-rand/" + f.name, kSamples, 1, [&] { uniform_rand(path, distances); });
    measure("uniform-batch/" + f.name, kSamples, 1, [&] { uniform_batch(path); });
    measure("exact/" + f.name, kExactSamples, 1, [&] { uniform_exact(path); });
    const BakedRail rmf = rail_on(f, OrientationMode::kRmf), look_at = rail_on(f, OrientationMode::kLookAt);
    measure("rail-rmf-seq/" + f.name, kSamples, 1, [&] { rail_seq(rmf); });
    measure("rail-look-at-seq/" + f.name, kSamples, 1, [&] { rail_seq(look_at); });
    if (f.name == "walk-uniform") {
      const BakedRail tangent = rail_on(f, OrientationMode::kTangent);
      std::vector<double> times;
      for (double d : distances) times.push_back(d / 10.0);
      measure("rail-tangent-seq/" + f.name, kSamples, 1, [&] { rail_seq(tangent); });
      measure("rail-rmf-rand/" + f.name, kSamples, 1, [&] { rail_rand(rmf, times); });
      measure("rail-rmf-float-seq/" + f.name, kSamples, 1, [&] { rail_float_seq(rmf); });
      for (const auto& [mode, rail] : {std::pair<const char*, const BakedRail*>{"rmf", &rmf}, {"tangent", &tangent},
                                       {"look-at", &look_at}})
        measure(std::string("rail-") + mode + "-seq-velocities/" + f.name, kSamples, 1,
                [&, r = rail] { rail_seq(*r, SampleFields::kVelocities); });
    }
    // No warm-up: building the fixture already ran every instruction of the build once.
    measure(
        "build/" + f.name, path.segment_count(), 1,
        [&] {
          Result<BakedPath> built = build_path(f.raw);
          if (!built.ok()) std::printf("build failed\n");
        },
        false);
  }
  return 0;
}
