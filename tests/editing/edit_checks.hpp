// Bit-for-bit comparison of an edited path (and its frames) with a full build.
#pragma once

#include <cstring>

#include <doctest/doctest.h>

#include "fixtures/random.hpp"
#include "pathrail/path/baked_path.hpp"
#include "pathrail/rail/frames.hpp"

namespace editing {

inline bool same_bits(const glm::dvec3& a, const glm::dvec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Everything a sampler reads: segments, knots, distances, and locations at random distances.
inline void check_same_path(const pathrail::BakedPath& edited, const pathrail::BakedPath& full,
                            pathrail_fixtures::Random& rng) {
  using pathrail_fixtures::uniform;
  REQUIRE(edited.segment_count() == full.segment_count());
  for (std::size_t i = 0; i < full.segment_count(); ++i)
    for (int k = 0; k < 4; ++k) REQUIRE(same_bits(edited.segment(i).p[k], full.segment(i).p[k]));
  REQUIRE(edited.knots() == full.knots());
  REQUIRE(edited.cumulative_lengths() == full.cumulative_lengths());
  CHECK(same_bits(edited.length(), full.length()));
  CHECK(same_bits(edited.arc_length_table().max_speed_error(), full.arc_length_table().max_speed_error()));
  CHECK(edited.arc_length_table().subinterval_count() == full.arc_length_table().subinterval_count());
  CHECK(same_bits(edited.end_point(), full.end_point()));
  pathrail::DistanceCursor ca, cb;
  const double length = full.length();
  for (int k = 0; k < 48; ++k) {
    const double d = k < 24 ? uniform(rng, -0.1, 1.1) * length : length * k / 24.0 - length;
    const pathrail::SegmentLocation a = edited.locate_distance(d), b = full.locate_distance(d);
    REQUIRE(a.segment == b.segment);
    REQUIRE(same_bits(a.u, b.u));
    const pathrail::SegmentLocation sa = edited.locate_distance(d, &ca), sb = full.locate_distance(d, &cb);
    REQUIRE(sa.segment == b.segment);
    REQUIRE(same_bits(sa.u, b.u));
    REQUIRE(sb.segment == b.segment);
    const pathrail::SegmentLocation ea = edited.locate_distance_exact(d), eb = full.locate_distance_exact(d);
    REQUIRE(ea.segment == eb.segment);
    REQUIRE(same_bits(ea.u, eb.u));
  }
}

inline void check_same_frames(const pathrail::RotationMinimizingFrames& edited,
                              const pathrail::RotationMinimizingFrames& full, const pathrail::BakedPath& path,
                              pathrail_fixtures::Random& rng) {
  using pathrail_fixtures::uniform;
  REQUIRE(edited.has_frames() == full.has_frames());
  CHECK(edited.fits(path));
  CHECK(same_bits(edited.closing_twist(), full.closing_twist()));
  CHECK(edited.loop_mirrored() == full.loop_mirrored());
  CHECK(same_bits(edited.first_normal(), full.first_normal()));
  for (int k = 0; k < 32; ++k) {
    const double d = uniform(rng, 0.0, 1.0) * path.length();
    const pathrail::SegmentLocation at = k == 0 ? pathrail::SegmentLocation{} : path.locate_distance(d);
    const glm::dvec3 x = path.position(at), t = path.unit_tangent(at);
    bool ma = false, mb = false;
    const glm::dvec3 a = edited.normal_at(at, d, x, t, &ma), b = full.normal_at(at, d, x, t, &mb);
    REQUIRE(same_bits(a, b));
    REQUIRE(ma == mb);
  }
}

}  // namespace editing
