// The fixed, seeded rail sets the determinism tests hash: one RailSet per path kind
// variant and closure, each with one rail per orientation mode, every channel in use (roll, scale,
// camera yfov keys by distance), and the frame times each rail is sampled at. Everything here is a
// pure function of the case index, so the golden hashes, the thread-count runs and the
// flush-to-zero runs all sample exactly the same inputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fixtures/hash.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "test_helpers.hpp"

namespace hardening {

/// A path kind variant of the golden table (catmull-rom has four: three alphas and with times).
struct KindCase {
  const char* name;
  pathrail::PathKind kind;
  double alpha;  // catmull-rom only
  bool timed;    // the path has `times`
};
extern const KindCase kKindCases[];
extern const std::size_t kKindCaseCount;

/// The rails hashed per set: one per orientation mode, then a profile and a follow timing (rail
/// names in the set, in this order).
extern const char* const kModeNames[];
constexpr std::size_t kModeCount = 8;

/// Frames sampled per rail.
constexpr std::size_t kFramesPerRail = 160;

/// One rail set of the table: case `kind_index` of kKindCases, open or closed. rails()[m] for
/// m < kModeCount is the rail of kModeNames[m]; the last rail is the look-at target ("subject").
struct GoldenSet {
  std::string label;  // e.g. "bezier closed"
  pathrail::RailSet set;
};
GoldenSet make_golden_set(std::size_t kind_index, bool closed);
/// Every set of the table, kind-major, open before closed.
std::vector<GoldenSet> make_all_golden_sets();

/// Frame k's time for rail `rail`: start + k / fps as sample_frames computes it, with start and
/// fps chosen so the frames run from before the motion to past two periods.
double frame_start(const pathrail::BakedRail& rail);
double frame_fps(const pathrail::BakedRail& rail);
inline double frame_time(const pathrail::BakedRail& rail, std::size_t k) {
  return frame_start(rail) + static_cast<double>(k) / frame_fps(rail);
}

/// FNV-1a 64 over raw bytes (every bit of every double; tests/fixtures).
using pathrail_fixtures::fnv1a;

/// The reference frames of rail `mode` of a set: set.sample(mode, frame_time(k), nullptr, SampleFields::kVelocities), no cursor.
std::vector<pathrail::RailSample> reference_frames(const pathrail::RailSet& set, std::size_t mode);
std::uint64_t hash_frames(const std::vector<pathrail::RailSample>& frames);

/// True on the platform the golden hashes were made on: x86-64 Linux, glibc's libm, SSE2 math.
constexpr bool golden_platform() {
#if defined(__x86_64__) && defined(__linux__) && defined(__GLIBC__) && defined(__SSE2_MATH__)
  return true;
#else
  return false;
#endif
}

}  // namespace hardening
