// Deterministic benchmark fixtures: the `walk` (camera-rail-like random walk) and `cube` (i.i.d.
// points in [0, 100]^3, near-cusps for uniform Catmull-Rom) point sets, 1,000 points each from a
// fixed splitmix64 seed, built as uniform (alpha 0) and centripetal (alpha 0.5) Catmull-Rom paths.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/raw_path.hpp"

namespace pathrail_bench {

inline constexpr std::uint64_t kSeed = 0x9E3779B97F4A7C15ull;
inline constexpr int kPointCount = 1000;

/// splitmix64 (Steele, Lea, Flood 2014): same numbers everywhere.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double unit() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * unit(); }
};

std::vector<glm::dvec3> walk_points();
std::vector<glm::dvec3> cube_points();

struct Fixture {
  std::string name;                 // "walk-uniform", "cube-centripetal", ...
  bool smooth = false;              // walk: the "smooth rail" the targets speak of
  std::vector<glm::dvec3> points;   // the 1,000 authored points
  pathrail::RawPath raw;            // catmull-rom, tension 0.5, reflected ends
  pathrail::BakedPath path;         // built with default options (tolerance 1e-6)
};

/// The four fixtures: walk-uniform, walk-centripetal, cube-uniform, cube-centripetal (each built on
/// first use).
const std::vector<std::reference_wrapper<const Fixture>>& fixtures();
const Fixture& fixture(const std::string& name);

/// The points with the phantom ends Catmull-Rom uses (2 p0 - p1 and 2 pn - pn-1), so segment i is
/// glm::catmullRom(e[i], e[i + 1], e[i + 2], e[i + 3], u).
std::vector<glm::dvec3> extended_points(const std::vector<glm::dvec3>& points);

}  // namespace pathrail_bench
