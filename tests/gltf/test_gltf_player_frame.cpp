// GltfAnimationPlayer per frame, in an executable of its own (it replaces the global operator new
// to count allocations):
//  - sample() allocates nothing, on every sample file and hand-made file;
//  - its cost per frame does not depend on how many nodes the document has besides the animated
//    ones (3 animated nodes among 50 and among 50,000);
//  - it against the implementation before the player (legacy_sample.hpp), in this binary, on a
//    file where every node is animated (5,000 nodes; 50,000 with PATHRAIL_GLTF_PLAYER_FULL=1).
// The timings are printed (doctest MESSAGE); the bound asserted on them is loose (shared machines).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "legacy_sample.hpp"
#include "pathrail/gltf.hpp"
#include "player_files.hpp"
#include "test_helpers.hpp"

namespace {
std::atomic<long long> g_allocations{0};

void* counted_alloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace pathrail;
using namespace gltf_player_test;

namespace {

GltfDocument load_text(const std::string& text) {
  Result<GltfDocument> doc = read_gltf_memory(text, "");
  INFO(doc.status().to_string());
  REQUIRE(doc.ok());
  return std::move(doc).value();
}

// Allocations made by `f`.
template <class F>
long long allocations_of(F&& f) {
  const long long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

// Seconds per call of `f`: the best of `rounds` rounds of `calls` calls (the least disturbed one).
template <class F>
double seconds_per_call(F&& f, int calls, int rounds = 5) {
  double best = 1e300;
  for (int r = 0; r < rounds; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f(i);
    const std::chrono::duration<double> d = std::chrono::steady_clock::now() - start;
    best = std::min(best, d.count() / calls);
  }
  return best;
}

// Every animation of `doc`, sampled at its probe times: allocations inside sample() only.
void check_no_allocation(const GltfDocument& doc) {
  for (std::size_t a = 0; a < doc.animations.size(); ++a) {
    Result<GltfAnimationPlayer> p = GltfAnimationPlayer::create(doc, a);
    REQUIRE(p.ok());
    GltfPlayerFrame frame = p->make_frame();
    std::vector<Transform> transforms(p->node_count());
    std::vector<double> weights(p->weight_total());
    std::vector<GltfCamera> cameras(p->camera_count());
    const std::vector<double> times = probe_times(doc.animations[a]);
    const long long n = allocations_of([&] {
      for (int repeat = 0; repeat < 20; ++repeat)
        for (double t : times) {
          p->sample(t, frame);
          p->sample(t, transforms.data(), weights.data(), cameras.data());
        }
    });
    CHECK(n == 0);
  }
}

}  // namespace

TEST_SUITE("gltf player frame") {
  TEST_CASE("gltf player frame: the counter counts (make_frame and sample_gltf_animation allocate)") {
    const GltfDocument doc = load_text(mixed_doc().dump());
    Result<GltfAnimationPlayer> p = GltfAnimationPlayer::create(doc, 0);
    REQUIRE(p.ok());
    CHECK(allocations_of([&] { (void)p->make_frame(); }) > 0);
    CHECK(allocations_of([&] { (void)sample_gltf_animation(doc, 0, 0.5); }) > 0);
  }

  TEST_CASE("gltf player frame: sample() allocates nothing, on every sample file and hand-made file") {
    for (const std::string& rel : sample_files()) {
      CAPTURE(rel);
      Result<GltfDocument> doc = read_gltf_file(data_dir() + rel);
      REQUIRE(doc.ok());
      check_no_allocation(*doc);
    }
    check_no_allocation(load_text(mixed_doc().dump()));
    check_no_allocation(load_text(gltf_sparse::sparse_doc().dump()));
    check_no_allocation(load_text(synthetic_gltf(2000, 40, 24)));
  }

  TEST_CASE("gltf player frame: the cost of a frame does not depend on the nodes that are not animated") {
    // The same 3 animated nodes (same samplers, 64 keys) among 50 and among 50,000 nodes.
    const GltfDocument small = load_text(synthetic_gltf(50, 3, 64));
    const GltfDocument large = load_text(synthetic_gltf(50000, 3, 64));
    Result<GltfAnimationPlayer> ps = GltfAnimationPlayer::create(small, 0), pl = GltfAnimationPlayer::create(large, 0);
    REQUIRE(ps.ok());
    REQUIRE(pl.ok());
    GltfPlayerFrame fs = ps->make_frame(), fl = pl->make_frame();
    // Many short interleaved rounds (about a millisecond each, the same times for all), the best of
    // each: on a busy machine a long round is always preempted, a short one often is not.
    const int calls = 2000;
    const auto time_of = [](int i) { return 0.0049 * i; };
    double player_small = 1e300, player_large = 1e300, legacy_large = 1e300, now_large = 1e300;
    for (int round = 0; round < 41; ++round) {
      player_small = std::min(player_small, seconds_per_call([&](int i) { ps->sample(time_of(i), fs); }, calls, 1));
      player_large = std::min(player_large, seconds_per_call([&](int i) { pl->sample(time_of(i), fl); }, calls, 1));
      legacy_large = std::min(
          legacy_large, seconds_per_call([&](int i) { (void)legacy::sample_gltf_animation(large, 0, time_of(i)); }, calls, 1));
      now_large = std::min(now_large, seconds_per_call([&](int i) { (void)sample_gltf_animation(large, 0, time_of(i)); }, calls, 1));
    }
    MESSAGE("3 animated nodes, per frame: player ", player_small * 1e9, " ns among 50 nodes, ", player_large * 1e9,
            " ns among 50,000 (ratio ", player_large / player_small, "); among 50,000: before the player ", legacy_large * 1e9,
            " ns, sample_gltf_animation now ", now_large * 1e9, " ns (before / player ", legacy_large / player_large, ")");
    // The same work: a loose bound for shared machines. (With 3 animated nodes the implementation
    // before the player was not slow, about 1.5x the player: too close to assert on a timing.)
    CHECK(player_large < 3.0 * player_small);
  }

  TEST_CASE("gltf player frame: every node animated: the player against the implementation before it") {
    const bool full = std::getenv("PATHRAIL_GLTF_PLAYER_FULL") != nullptr;
    const std::size_t n = full ? 50000 : 5000;
    const GltfDocument doc = load_text(synthetic_gltf(n, n, 32, true));
    REQUIRE(doc.animations[0].channels.size() == 3 * n);
    Result<GltfAnimationPlayer> p = GltfAnimationPlayer::create(doc, 0);
    REQUIRE(p.ok());
    GltfPlayerFrame frame = p->make_frame();
    const int player_calls = full ? 20 : 100;
    double player = 1e300, now = 1e300, before = 1e300;
    for (int round = 0; round < (full ? 2 : 3); ++round) {  // interleaved, the best of each
      player = std::min(player, seconds_per_call([&](int i) { p->sample(0.013 * i, frame); }, player_calls, 1));
      now = std::min(now, seconds_per_call([&](int i) { (void)sample_gltf_animation(doc, 0, 0.013 * i); }, full ? 5 : 20, 1));
      before = std::min(before, seconds_per_call([&](int i) { (void)legacy::sample_gltf_animation(doc, 0, 0.013 * i); },
                                                 full ? 1 : 3, 1));
    }
    MESSAGE(n, " nodes, all animated (", 3 * n, " channels), per frame: before the player ", before * 1e3, " ms, player ",
            player * 1e3, " ms (ratio ", before / player, "), sample_gltf_animation now ", now * 1e3, " ms");
    check_frame_is_pose(*p, frame, legacy::sample_gltf_animation(doc, 0, 0.013 * (player_calls - 1)));
    CHECK(player * 10.0 < before);  // 40x to 900x measured: a wide margin
  }
}
