// RailFrames: one rail's rotation-minimizing frames read from a frame table shared by its path.
// Oracle: the rail's own table (RotationMinimizingFrames seeded by the rail's up), on random paths
// of several kinds, open and closed, with reversals (a polyline going back along a line, where the
// transport is a mirror and the turn about the tangent changes sense).
#include <cmath>
#include <memory>

#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/frames.hpp"
#include "fixtures/random.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_fixtures::Random;
using pathrail_fixtures::uniform;

namespace {

RawPath random_frames_path(Random& rng, int index) {
  RawPath raw;
  raw.name = "p";
  const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kLinear, PathKind::kBSpline};
  raw.kind = kinds[index % 3];
  raw.closed = (index / 3) % 2 == 1;
  const int n = 3 + index % 7;
  for (int i = 0; i < n; ++i) raw.points.push_back({uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10)});
  if (index % 5 == 0) {
    // Out to a point and straight back: the path reverses there.
    const glm::dvec3 a = raw.points[1];
    raw.points.insert(raw.points.begin() + 2, a + (a - raw.points[0]));
    raw.points.insert(raw.points.begin() + 3, a);
    raw.kind = PathKind::kLinear;
  }
  return raw;
}

}  // namespace

TEST_CASE("rail frames on a shared table equal the rail's own frames within 1e-12 (reversals and loops too)") {
  Random rng(20261218);
  long mirrored_queries = 0, mirrored_loops = 0, compared = 0;
  for (int index = 0; index < 300; ++index) {
    Result<BakedPath> built = build_path(random_frames_path(rng, index));
    REQUIRE(built.ok());
    const auto path = std::make_shared<const BakedPath>(std::move(built).value());
    const auto table = std::make_shared<const RotationMinimizingFrames>(*path, kFrameTableUp);
    mirrored_loops += table->loop_mirrored();
    for (int r = 0; r < 3; ++r) {
      const glm::dvec3 up(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
      const RotationMinimizingFrames own(*path, up);
      const RailFrames shared(table, *path, up);
      for (int q = 0; q <= 100; ++q) {
        const double d = path->length() * q / 100.0;
        const SegmentLocation at = path->locate_distance(d);
        const glm::dvec3 position = path->position(at), tangent = path->unit_tangent(at);
        bool mirrored = false;
        table->normal_at(at, d, position, tangent, &mirrored);
        mirrored_queries += mirrored;
        const glm::dvec3 a = own.normal_at(at, d, position, tangent);
        const glm::dvec3 b = shared.normal_at(at, d, position, tangent);
        CHECK(glm::length(a - b) <= 1e-12);
        ++compared;
      }
    }
  }
  CHECK(compared == 300 * 3 * 101);
  CHECK(mirrored_queries > 1000);  // the reversal cases are exercised
  CHECK(mirrored_loops > 10);
}

TEST_CASE("rail frames with the table's own up read the table bit for bit") {
  RawPath raw;
  raw.name = "p";
  raw.kind = PathKind::kCatmullRom;
  raw.points = {{0, 0, 0}, {4, 1, 0}, {8, 0, 3}, {12, 2, 1}};
  Result<BakedPath> built = build_path(raw);
  REQUIRE(built.ok());
  const auto path = std::make_shared<const BakedPath>(std::move(built).value());
  const auto table = std::make_shared<const RotationMinimizingFrames>(*path, kFrameTableUp);
  const RailFrames shared(table, *path, kFrameTableUp);
  CHECK(shared.seed_angle() == 0.0);
  for (int q = 0; q <= 50; ++q) {
    const double d = path->length() * q / 50.0;
    const SegmentLocation at = path->locate_distance(d);
    const glm::dvec3 p = path->position(at), t = path->unit_tangent(at);
    CHECK(shared.normal_at(at, d, p, t) == table->normal_at(at, d, p, t));
  }
}
