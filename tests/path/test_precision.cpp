// Precision far from the origin: translating a path by 1e4 or 1e7 units moves every sample by that
// offset, within a bound proportional to the coordinates' magnitude (the README states it).
#include <cmath>

#include "path_helpers.hpp"
#include "random_paths.hpp"

using namespace pathrail;

TEST_SUITE("Precision") {
  TEST_CASE("samples of a translated path are the translated samples, at 1e4 and 1e7 units") {
    pathrail_test::Random rng(4242);
    for (double offset : {1e4, 1e7}) {
      double worst = 0.0;
      for (PathKind kind : {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBSpline, PathKind::kBezier}) {
        for (int trial = 0; trial < pathrail_test::property_count(10); ++trial) {
          RawPath raw = pathrail_test::random_raw_path(rng, kind, 4, 12);
          const BakedPath near_origin = bake(raw);
          const glm::dvec3 shift(offset, -offset, 0.5 * offset);
          for (auto& p : raw.points) p += shift;
          const BakedPath far = bake(raw);
          for (std::size_t i = 0; i < far.segment_count(); ++i)
            for (int k = 0; k <= 8; ++k) {
              const SegmentLocation at{i, k / 8.0};
              worst = std::fmax(worst, pathrail_test::max_abs_diff(far.position(at) - shift, near_origin.position(at)));
            }
        }
      }
      MESSAGE("offset ", offset, ": worst position difference ", worst);
      CHECK(worst <= 1e-15 * offset * 64);  // a few dozen ulps of the coordinates
    }
  }
}
