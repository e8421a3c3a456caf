// Seeded random paths for property tests, of every kind, valid by construction.
#pragma once

#include "pathrail/path/raw_path.hpp"
#include "test_helpers.hpp"

namespace pathrail_test {

/// A point with each coordinate uniform in [-extent, extent).
glm::dvec3 random_point(Random& rng, double extent);

/// A valid random path of `kind` with between min_keys and max_keys keys (segments, for bezier),
/// randomly open or closed (1 in 4), with or without times (1 in 2; never for bspline), random
/// alpha/tension/ends for catmull-rom and a random tangent form for hermite.
pathrail::RawPath random_raw_path(Random& rng, pathrail::PathKind kind, int min_keys, int max_keys);

}  // namespace pathrail_test
