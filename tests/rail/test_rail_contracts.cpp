// Sampling contracts: no heap allocation while sampling, const sampling from 8 threads
// bit-identical to one thread, golden hashes per orientation mode (same output on every run), and
// NaN / infinite times handled as documented with no NaN in the output.
//
// This file replaces the global operator new and delete of the test_rail executable with counting
// versions (every other test in it is unaffected: they only count).
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <thread>

#include "pathrail/rail/rail_batch.hpp"
#include "pathrail/rail/rail_jobs.hpp"
#include "rail_helpers.hpp"

namespace {
std::atomic<long long> g_allocations{0};

void* counted_alloc(std::size_t size, std::size_t alignment = 0) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* p = nullptr;
  if (alignment > alignof(std::max_align_t)) {
    const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
    p = std::aligned_alloc(alignment, rounded);
  } else {
    p = std::malloc(size);
  }
  if (!p) std::abort();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return counted_alloc(size); }
void* operator new[](std::size_t size) { return counted_alloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_alloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_alloc(size); }
void* operator new(std::size_t size, std::align_val_t a) { return counted_alloc(size, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted_alloc(size, static_cast<std::size_t>(a)); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_alloc(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_alloc(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace pathrail;
using namespace rails_test;

namespace {

// The rail set every contract test samples: one rail per orientation mode on a helix (with roll,
// scale and camera keys), plus the subject a look-at target rail follows. Names say the mode.
struct Fixture {
  RailSet set;
  std::vector<std::size_t> rails;  // indices of the rails under test (all but the subject)
};

Fixture make_fixture() {
  std::vector<RawPath> paths = {helix_path(), vertical_loop_path(), linear_path({{-5, 2, 0}, {5, 2, -10}})};
  paths[0].name = "helix";
  paths[1].name = "loop";
  paths[2].name = "line";
  auto rail = [](const char* name, const char* path, OrientationMode mode) {
    RawRail r = speed_rail(mode);
    r.name = name;
    r.path = path;
    r.timing.speed = 1.3;
    r.wrap = WrapMode::kLoop;
    r.roll = {{0.0, 0.0}, {5.0, 0.4}, {20.0, -0.2}};
    r.scale = {{0.0, {1, 1, 1}}, {10.0, {2, 0.5, 1}}};
    r.has_camera = true;
    r.camera.yfov_keys = {{0.0, 0.6}, {15.0, 1.0}};
    return r;
  };
  std::vector<RawRail> rails;
  rails.push_back(rail("rmf", "helix", OrientationMode::kRmf));
  rails.push_back(rail("rmf-loop", "loop", OrientationMode::kRmf));
  rails.back().wrap = WrapMode::kPingPong;
  rails.push_back(rail("tangent", "helix", OrientationMode::kTangent));
  rails.push_back(rail("look-at", "helix", OrientationMode::kLookAt));
  rails.back().orientation.has_target = true;
  rails.back().orientation.target = {1, 8, 2};
  rails.push_back(rail("look-at-rail", "helix", OrientationMode::kLookAt));
  rails.back().orientation.target_rail = "subject";
  RawRail keys = rail("keys", "helix", OrientationMode::kKeys);
  keys.timing = RailTiming{};  // keys timing: the path's own clock
  for (std::size_t i = 0; i < paths[0].points.size(); ++i)
    keys.orientation.rotations.push_back(glm::angleAxis(0.4 * static_cast<double>(i), unit3({1, 2, 0.5 * static_cast<double>(i)})));
  rails.push_back(keys);
  keys.name = "keys-cubic";
  keys.orientation.interpolation = RotationInterpolation::kCubic;
  keys.wrap = WrapMode::kClamp;
  rails.push_back(keys);
  RawRail subject = rail("subject", "line", OrientationMode::kRmf);
  subject.roll.clear();
  subject.scale.clear();
  subject.camera.yfov_keys.clear();
  subject.timing.mode = TimingMode::kDuration;
  subject.timing.duration = 9.0;
  REQUIRE(parse_ease_name("ease-in-out", &subject.timing.ease));
  rails.push_back(subject);
  Result<RailSet> built = build_rail_set(paths, rails);
  INFO(built.status().to_string());
  REQUIRE(built.ok());
  Fixture f{std::move(built).value(), {}};
  for (std::size_t i = 0; i + 1 < rails.size(); ++i) f.rails.push_back(i);
  return f;
}

// Sample times for rail i: 1000 frames from before the start to past two periods.
double frame_time(const BakedRail& rail, int k) { return -1.0 + (2.0 * rail.duration() + 2.0) * k / 1000.0; }

std::uint64_t golden_hash(const RailSet& set, std::size_t index) {
  std::vector<RailSample> samples(1000);
  for (int k = 0; k < 1000; ++k) samples[k] = set.sample(index, frame_time(set.rails()[index], k), nullptr, SampleFields::kVelocities);
  return fnv1a(samples.data(), samples.size() * sizeof(RailSample));
}

}  // namespace

static_assert(sizeof(RailSample) == 21 * sizeof(double), "RailSample is all doubles, no padding (memcmp/hash rely on it)");

TEST_SUITE("RailContracts") {
  TEST_CASE("no heap allocation while sampling, in every orientation mode") {
    const Fixture f = make_fixture();
    const RailSet& set = f.set;
    std::vector<RailCursor> cursors(set.rails().size());
    std::vector<RailSample> all(set.rails().size());
    std::vector<TransformF> frame(set.rails().size());
    WorkerPool pool(2);  // its threads start here, before counting
    RailTransformsJob job;
    job.set = &set;
    job.count = set.rails().size();
    job.out_f = frame.data();
    double sink = 0.0;
    auto run = [&](int count) {
      for (int k = 0; k < count; ++k) {
        for (std::size_t i : f.rails) {
          const BakedRail& rail = set.rails()[i];
          const double t = -2.0 + (2.5 * rail.duration() + 4.0) * k / count;
          sink += set.sample(i, t, &cursors[i], SampleFields::kVelocities).transform.rotation.w;
          sink += set.sample(i, t, nullptr, SampleFields::kVelocities).transform.position.x;
          sink += rail.sample(t, SampleFields::kVelocities).velocity.x + rail.wrap_time(t) + rail.position_at(t).y;
          sink += set.sample(i, t, &cursors[i]).distance + set.transform_at(i, t).position.z;
          sink += rail.transform_at_f(t, glm::dvec3(1, 2, 3), &cursors[i]).rotation.w;
          sink += rail.sample_at_distance(t, &cursors[i]).transform.position.y;
        }
        set.sample_all(0.01 * k, all.data(), all.size(), SampleFields::kVelocities);
        sink += all[0].yfov;
        job.time = 0.01 * k;
        CHECK(run_job(job, pool, 2));
        sink += frame[1].position.x;
      }
    };
    run(100);  // warm up
    // Each round samples every rail six ways (set with and without cursor and velocities, the rail
    // itself, transform_at, transform_at_f, sample_at_distance) plus sample_all and a job run on a
    // pool: about 10^5 samples in all.
    const int per_round = static_cast<int>(f.rails.size() * 6 + all.size() * 2);
    const int count = pathrail_test::property_count(100000) / per_round;
    const long long before = g_allocations.load();
    run(count);
    const long long after = g_allocations.load();
    CHECK(std::isfinite(sink));
    MESSAGE("sampled ", count * per_round, " times: ", after - before, " allocations");
    CHECK(after - before == 0);
    // The counter does count (so the zero above means something).
    const long long probe = g_allocations.load();
    std::vector<int>* v = new std::vector<int>(100);
    delete v;
    CHECK(g_allocations.load() >= probe + 2);
  }

  TEST_CASE("const sampling from 8 threads is bit-identical to one thread") {
    const Fixture f = make_fixture();
    const RailSet& set = f.set;
    const int frames = 400;
    auto sample_everything = [&](std::vector<RailSample>* out) {
      out->resize(f.rails.size() * frames);
      RailCursor cursor;
      for (std::size_t r = 0; r < f.rails.size(); ++r) {
        const std::size_t i = f.rails[r];
        for (int k = 0; k < frames; ++k) {
          const double t = frame_time(set.rails()[i], k * 1000 / frames);
          // Alternate the cursor and the rail's own sampler (look-at-rail needs the set).
          (*out)[r * frames + k] = (k % 2) ? set.sample(i, t, &cursor, SampleFields::kVelocities) : set.sample(i, t, nullptr, SampleFields::kVelocities);
        }
      }
    };
    std::vector<RailSample> single;
    sample_everything(&single);
    std::vector<std::vector<RailSample>> results(8);
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t) threads.emplace_back([&, t] { sample_everything(&results[t]); });
    for (std::thread& t : threads) t.join();
    for (int t = 0; t < 8; ++t) {
      REQUIRE(results[t].size() == single.size());
      CHECK(std::memcmp(results[t].data(), single.data(), single.size() * sizeof(RailSample)) == 0);
    }
  }

  TEST_CASE("golden hash per orientation mode: the same output on every run") {
    // FNV-1a 64 of the raw bytes of 1000 RailSamples per rail (make_fixture, frame_time). A change
    // in any sampled bit changes them. To regenerate after an intended change, run
    //   PATHRAIL_PRINT_GOLDEN=1 ./tests/rail/test_rail -tc="golden hash*"
    // and paste the printed values here (x86-64 Linux, g++, -ffp-contract=off).
    struct Golden {
      const char* rail;
      std::uint64_t hash;
    };
    const Golden golden[] = {
        {"rmf", 0xed2b561a15096104ull},
        {"rmf-loop", 0x5505309578ebbde0ull},
        {"tangent", 0x8e9f5aaac2ea50faull},
        {"look-at", 0x6c3ef191f2bfa8ecull},
        {"look-at-rail", 0x0e18c889e617855full},
        {"keys", 0x9b8900b967032b96ull},
        {"keys-cubic", 0xc3b0a21c7a567e8dull},
    };
    const Fixture f = make_fixture();
    const Fixture g = make_fixture();  // built again: baking is deterministic too
    const bool print = std::getenv("PATHRAIL_PRINT_GOLDEN") != nullptr;
    for (const Golden& e : golden) {
      INFO("rail ", std::string(e.rail));
      const int i = f.set.find(e.rail);
      REQUIRE(i >= 0);
      const std::uint64_t h = golden_hash(f.set, static_cast<std::size_t>(i));
      CHECK(h == golden_hash(g.set, static_cast<std::size_t>(i)));
      if (print) std::printf("        {\"%s\", 0x%016llxull},\n", e.rail, static_cast<unsigned long long>(h));
      else CHECK(h == e.hash);
    }
  }

  TEST_CASE("NaN and infinite times are handled as documented, never NaN in the output") {
    const Fixture f = make_fixture();
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < f.set.rails().size(); ++i) {
      const BakedRail& rail = f.set.rails()[i];
      CAPTURE(rail.name());
      // wrap_time: NaN gives 0; infinite times clamp (clamp) or give 0 (loop, ping-pong).
      CHECK(rail.wrap_time(nan) == 0.0);
      if (rail.wrap() == WrapMode::kClamp) {
        CHECK(rail.wrap_time(inf) == rail.duration());
        CHECK(rail.wrap_time(-inf) == 0.0);
      } else {
        CHECK(rail.wrap_time(inf) == 0.0);
        CHECK(rail.wrap_time(-inf) == 0.0);
      }
      for (double t : {nan, inf, -inf, 1e300, -1e300, std::numeric_limits<double>::denorm_min()}) {
        CAPTURE(t);
        const RailSample s = f.set.sample(i, t, nullptr, SampleFields::kVelocities);
        CHECK(sample_finite(s));
        CHECK(orthonormality_error(s.transform.rotation) <= 1e-12);
        RailCursor cursor;
        CHECK(sample_finite(f.set.sample(i, t, &cursor, SampleFields::kVelocities)));
        CHECK(finite3(rail.position_at(t)));
      }
      // NaN samples the start (README).
      const RailSample at_nan = f.set.sample(i, nan, nullptr, SampleFields::kVelocities), at_start = f.set.sample(i, rail.start_time(), nullptr, SampleFields::kVelocities);
      CHECK_VEC3_NEAR(at_nan.transform.position, at_start.transform.position, 0.0);
      CHECK(quat_distance(at_nan.transform.rotation, at_start.transform.rotation) == 0.0);
    }
  }
}

TEST_SUITE("RailBatch") {
  TEST_CASE("sample_frames fills a span bit-identical to sampling each frame time") {
    const Fixture f = make_fixture();
    for (std::size_t i : f.rails) {
      CAPTURE(i);
      std::vector<RailSample> batch(240), single(240);
      sample_frames(f.set, i, -0.5, 60.0, batch.data(), batch.size(), nullptr, SampleFields::kVelocities);
      for (std::size_t k = 0; k < single.size(); ++k) single[k] = f.set.sample(i, -0.5 + static_cast<double>(k) / 60.0, nullptr, SampleFields::kVelocities);
      CHECK(std::memcmp(batch.data(), single.data(), single.size() * sizeof(RailSample)) == 0);
      if (f.set.rails()[i].target_rail_index() < 0) {
        std::vector<RailSample> own(240);
        RailCursor cursor;
        sample_frames(f.set.rails()[i], -0.5, 60.0, own.data(), own.size(), &cursor, SampleFields::kVelocities);
        CHECK(std::memcmp(own.data(), single.data(), single.size() * sizeof(RailSample)) == 0);
      }
    }
  }
}
