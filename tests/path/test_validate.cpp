// RawPath::validate: every rule, each with the location it must name.
#include <cmath>
#include <limits>

#include "path_helpers.hpp"

using namespace pathrail;

namespace {
void check_error(const RawPath& raw, ErrorCode code, const std::string& location) {
  const Status s = raw.validate();
  INFO(s.to_string());
  REQUIRE_FALSE(s.ok());
  CHECK(s.code() == code);
  CHECK(s.location() == location);
  CHECK_FALSE(s.message().empty());
  // The builder refuses it with the same status.
  const Result<BakedPath> built = build_path(raw);
  CHECK_FALSE(built.ok());
  CHECK(built.status().to_string() == s.to_string());
}
}  // namespace

TEST_SUITE("RawPathValidate") {
  TEST_CASE("non-finite coordinates, tangents and times name their index") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    RawPath raw = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    raw.points[2].y = nan;
    check_error(raw, ErrorCode::kNotFinite, "points/2");
    raw.points[2].y = INFINITY;
    check_error(raw, ErrorCode::kNotFinite, "points/2");
    raw = make_path(PathKind::kHermite, {{0, 0, 0}, {1, 0, 0}});
    raw.tangents = {{0, 0, 0}, {0, -INFINITY, 0}};
    check_error(raw, ErrorCode::kNotFinite, "tangents/1");
    raw = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}});
    raw.times = {0.0, nan};
    check_error(raw, ErrorCode::kNotFinite, "times/1");
    raw.times.clear();
    raw.tension = nan;
    check_error(raw, ErrorCode::kNotFinite, "tension");
  }

  TEST_CASE("too few points for each kind") {
    check_error(make_path(PathKind::kCatmullRom, {{0, 0, 0}}), ErrorCode::kTooFewPoints, "points");
    check_error(make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}}, true), ErrorCode::kTooFewPoints, "points");
    check_error(make_path(PathKind::kLinear, {{0, 0, 0}}), ErrorCode::kTooFewPoints, "points");
    check_error(make_path(PathKind::kBSpline, {{0, 0, 0}}), ErrorCode::kTooFewPoints, "points");
    check_error(make_path(PathKind::kHermite, {}), ErrorCode::kTooFewPoints, "points");
    check_error(make_path(PathKind::kBSpline, {{0, 0, 0}, {1, 0, 0}}, true), ErrorCode::kTooFewPoints, "points");
    CHECK(make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}}, true).validate().ok());
    check_error(make_path(PathKind::kStep, {}), ErrorCode::kTooFewPoints, "points");
    check_error(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), ErrorCode::kTooFewPoints, "points");
    CHECK(make_path(PathKind::kStep, {{0, 0, 0}}).validate().ok());
    CHECK(make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}}).validate().ok());
  }

  TEST_CASE("bezier needs 3n+1 points open and 3n closed") {
    check_error(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}), ErrorCode::kBadCount, "points");
    CHECK(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, true).validate().ok());
    check_error(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, true), ErrorCode::kBadCount, "points");
  }

  TEST_CASE("tangent counts and forms") {
    RawPath raw = make_path(PathKind::kHermite, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    raw.tangents = {{1, 0, 0}, {1, 0, 0}};
    check_error(raw, ErrorCode::kBadCount, "tangents");
    raw.tangents.push_back({1, 0, 0});
    raw.in_tangents = raw.tangents;
    raw.out_tangents = raw.tangents;
    check_error(raw, ErrorCode::kUnsupported, "tangents");
    raw.tangents.clear();
    raw.out_tangents.pop_back();
    check_error(raw, ErrorCode::kBadCount, "out_tangents");
    raw.out_tangents.clear();
    check_error(raw, ErrorCode::kMissingField, "out_tangents");
    RawPath linear = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}});
    linear.tangents = {{1, 0, 0}, {1, 0, 0}};
    check_error(linear, ErrorCode::kUnsupported, "tangents");
  }

  TEST_CASE("times: one per knot, strictly increasing, none for bspline, no alpha with catmull-rom") {
    RawPath raw = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    raw.times = {0.0, 1.0};
    check_error(raw, ErrorCode::kBadCount, "times");
    raw.times = {0.0, 1.0, 1.0};
    check_error(raw, ErrorCode::kNotIncreasing, "times/2");
    raw.times = {0.0, 2.0, 1.0};
    check_error(raw, ErrorCode::kNotIncreasing, "times/2");
    raw.closed = true;
    raw.times = {0.0, 1.0, 2.0};
    check_error(raw, ErrorCode::kBadCount, "times");  // closed: one more than points
    raw.times = {0.0, 1.0, 2.0, 3.0};
    CHECK(raw.validate().ok());
    RawPath bezier = make_path(PathKind::kBezier, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    bezier.times = {0.0, 1.0};
    CHECK(bezier.validate().ok());
    bezier.times = {0.0, 1.0, 2.0, 3.0};
    check_error(bezier, ErrorCode::kBadCount, "times");
    RawPath bspline = make_path(PathKind::kBSpline, {{0, 0, 0}, {1, 0, 0}});
    bspline.times = {0.0, 1.0};
    check_error(bspline, ErrorCode::kUnsupported, "times");
    RawPath cr = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}});
    cr.times = {0.0, 1.0};
    cr.alpha_given = true;
    check_error(cr, ErrorCode::kUnsupported, "alpha");
  }

  TEST_CASE("catmull-rom: alpha range, and repeated points are an error only when alpha > 0") {
    RawPath raw = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    check_error(raw, ErrorCode::kRepeatedPoint, "points/2");
    raw.alpha = 1.0;
    check_error(raw, ErrorCode::kRepeatedPoint, "points/2");
    raw.alpha = 0.0;
    CHECK(raw.validate().ok());
    raw.alpha = 1.5;
    check_error(raw, ErrorCode::kOutOfRange, "alpha");
    raw.alpha = -0.1;
    check_error(raw, ErrorCode::kOutOfRange, "alpha");
    RawPath loop = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}}, true);
    check_error(loop, ErrorCode::kRepeatedPoint, "points/3");
    // With times the knots come from them, so repeated points are fine.
    RawPath timed = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    timed.times = {0, 1, 2, 3};
    CHECK(timed.validate().ok());
  }

  TEST_CASE("segment and knot counts per kind") {
    CHECK(make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}).segment_count() == 2);
    CHECK(make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, true).segment_count() == 3);
    CHECK(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}).knot_count() == 2);
    CHECK(make_path(PathKind::kStep, {{0, 0, 0}}).knot_count() == 1);
  }
}
