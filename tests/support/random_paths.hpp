// The seeded random paths of tests/fixtures (pathrail_fixtures, shared with the benchmarks) under
// the names the test suites use, pathrail_test::random_point and pathrail_test::random_raw_path.
#pragma once

#include "fixtures/random_paths.hpp"
#include "test_helpers.hpp"

namespace pathrail_test {

using pathrail_fixtures::random_point;
using pathrail_fixtures::random_raw_path;

}  // namespace pathrail_test
