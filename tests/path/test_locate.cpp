// Bounds: the global parameter and time at, before and after every knot; wrapping on closed paths.
#include <cmath>
#include <limits>

#include "path_helpers.hpp"

using namespace pathrail;

TEST_SUITE("BakedPathLocate") {
  TEST_CASE("integer parameter i is u = 0 of segment i, n is the last point exactly") {
    RawPath raw = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 0, 2}});
    const BakedPath path = bake(raw);
    for (std::size_t i = 0; i < 3; ++i) {
      const SegmentLocation at = path.locate_param((double)i);
      CHECK(at.segment == i);
      CHECK(at.u == 0.0);
      CHECK(path.position(at) == raw.points[i]);
    }
    const SegmentLocation end = path.locate_param(3.0);
    CHECK(end.segment == 2);
    CHECK(end.u == 1.0);
    CHECK(path.position(end) == raw.points[3]);
    CHECK(path.locate_param(std::nextafter(1.0, 0.0)).segment == 0);
    CHECK(path.locate_param(-5.0).u == 0.0);
    CHECK(path.locate_param(99.0).u == 1.0);
    CHECK(path.locate_param(std::numeric_limits<double>::quiet_NaN()).segment == 0);
    CHECK(path.locate_param(INFINITY).segment == 2);
    CHECK(path.locate_param(-INFINITY).segment == 0);
    CHECK(path.param_of(path.locate_param(1.75)) == 1.75);
  }

  TEST_CASE("closed paths wrap the parameter by floor-modulo") {
    const BakedPath path = bake(make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, true));
    REQUIRE(path.segment_count() == 3);
    CHECK(path.position(path.locate_param(3.0)) == glm::dvec3(0, 0, 0));
    CHECK_VEC3_NEAR(path.position(path.locate_param(-0.5)), path.position(path.locate_param(2.5)), 1e-15);
    CHECK_VEC3_NEAR(path.position(path.locate_param(7.25)), path.position(path.locate_param(1.25)), 1e-14);
    CHECK(path.locate_param(std::nextafter(3.0, 0.0)).segment == 2);
    CHECK(path.locate_param(INFINITY).segment == 0);
  }

  TEST_CASE("times map linearly to u in each segment, each knot time is its key exactly") {
    RawPath raw = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {1, 3, 0}});
    raw.times = {2.0, 3.0, 6.0};
    const BakedPath path = bake(raw);
    CHECK(path.start_time() == 2.0);
    CHECK(path.end_time() == 6.0);
    for (std::size_t i = 0; i < 3; ++i) CHECK(path.evaluate_time(raw.times[i]).position == raw.points[i]);
    CHECK_VEC3_NEAR(path.evaluate_time(4.5).position, glm::dvec3(1, 1.5, 0), 1e-15);
    CHECK_VEC3_NEAR(path.evaluate_time(4.5).d1, glm::dvec3(0, 1, 0), 1e-15);  // per second
    CHECK(path.evaluate_time(0.0).position == raw.points[0]);
    CHECK(path.evaluate_time(9.0).position == raw.points[2]);
    const SegmentLocation at = path.locate_time(4.5);
    CHECK(path.time_of(at) == 4.5);
    CHECK(at.segment == 1);
    CHECK(at.u == 0.5);
  }

  TEST_CASE("a closed timed path wraps time into first to last") {
    RawPath raw = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, true);
    raw.times = {1.0, 2.0, 3.0, 5.0};
    const BakedPath path = bake(raw);
    CHECK(path.evaluate_time(5.0).position == glm::dvec3(0, 0, 0));
    CHECK_VEC3_NEAR(path.evaluate_time(6.5).position, path.evaluate_time(2.5).position, 1e-15);
    CHECK_VEC3_NEAR(path.evaluate_time(0.0).position, path.evaluate_time(4.0).position, 1e-15);
  }
}
