// Continuity classification: the notes' worked examples and the promises of each kind.
#include <cmath>

#include "path_builders.hpp"
#include "pathrail/tools/continuity.hpp"

using namespace pathrail;
using pathrail_test::bake;
using pathrail_test::make_path;

namespace {
BezierSegment segment(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d) {
  BezierSegment s;
  s.p = {a, b, c, d};
  return s;
}
const std::initializer_list<glm::dvec3> kScattered = {{0, 0, 0}, {1, 3, 0}, {1.2, 3.1, 0}, {5, 0, 1}, {9, 2, 0}, {9.5, 6, 2}};
}  // namespace

TEST_SUITE("Continuity") {
  TEST_CASE("two bezier segments are C1 when q0 = p3 and q1 - q0 = p3 - p2 (the notes' exercise)") {
    const glm::dvec3 p0(0, 0, 0), p1(1, 2, 0), p2(3, 2, 0), p3(4, 0, 0);
    const glm::dvec3 q1 = p3 + (p3 - p2);
    const JoinContinuity c1 = join_continuity(segment(p0, p1, p2, p3), segment(p3, q1, {6, -1, 0}, {7, 0, 0}), 7.0);
    CHECK(c1.c >= 1);
    CHECK(c1.g >= 1);
    CHECK(c1.tangent_ratio == doctest::Approx(1.0));
    // Same direction, twice the length: G1 but not C1.
    const glm::dvec3 q1_long = p3 + 2.0 * (p3 - p2);
    const JoinContinuity g1 = join_continuity(segment(p0, p1, p2, p3), segment(p3, q1_long, {6, -1, 0}, {7, 0, 0}), 7.0);
    CHECK(g1.c == 0);
    CHECK(g1.g >= 1);
    CHECK(g1.tangent_ratio == doctest::Approx(2.0));
    CHECK(g1.tangent_angle == doctest::Approx(0.0).epsilon(1e-12));
    // A corner: C0 and G0 only, with the angle reported.
    const JoinContinuity corner = join_continuity(segment(p0, p1, p2, p3), segment(p3, {4, 1, 0}, {5, 1, 0}, {6, 0, 0}), 7.0);
    CHECK(corner.c == 0);
    CHECK(corner.g == 0);
    CHECK(corner.tangent_angle > 0.1);
    // Apart: neither.
    const JoinContinuity gap = join_continuity(segment(p0, p1, p2, p3), segment({5, 0, 0}, {6, 0, 0}, {7, 0, 0}, {8, 0, 0}), 8.0);
    CHECK(gap.c == -1);
    CHECK(gap.position_gap == doctest::Approx(1.0));
  }

  TEST_CASE("uniform catmull-rom is C1 in the global parameter at every join") {
    RawPath raw = make_path(PathKind::kCatmullRom, kScattered);
    raw.alpha = 0.0;
    for (const JoinContinuity& j : analyze_continuity(bake(raw))) {
      CHECK(j.c >= 1);
      CHECK(j.g >= 1);
      CHECK(j.parameter == ContinuityParameter::kGlobal);
    }
  }

  TEST_CASE("centripetal and chordal are G1 but not C1 in the global parameter, C1 in their knots") {
    for (double alpha : {0.5, 1.0}) {
      RawPath raw = make_path(PathKind::kCatmullRom, kScattered);
      raw.alpha = alpha;
      const BakedPath path = bake(raw);
      const auto joins = analyze_continuity(path);
      REQUIRE(joins.size() == 4);
      for (const JoinContinuity& j : joins) {
        CHECK(j.c == 0);
        CHECK(j.g >= 1);
      }
      // Measured in the knot parameter (the same knots given as times), they are C1.
      RawPath timed = raw;
      timed.alpha_given = false;
      timed.times = {0.0};
      for (std::size_t i = 1; i < raw.points.size(); ++i)
        timed.times.push_back(timed.times.back() + std::pow(glm::length(raw.points[i] - raw.points[i - 1]), alpha));
      for (const JoinContinuity& j : analyze_continuity(bake(timed))) {
        CHECK(j.c >= 1);
        CHECK(j.parameter == ContinuityParameter::kTime);
      }
    }
  }

  TEST_CASE("b-splines are C2 everywhere, closed ones at the seam too") {
    RawPath raw = make_path(PathKind::kBSpline, kScattered, true);
    const auto joins = analyze_continuity(bake(raw));
    REQUIRE(joins.size() == 6);
    CHECK(joins.back().knot == 0);
    for (const JoinContinuity& j : joins) {
      CHECK(j.c == 2);
      CHECK(j.g == 2);
    }
  }

  TEST_CASE("closed catmull-rom is C1 at its seam, linear paths have corners, step paths jump") {
    RawPath raw = make_path(PathKind::kCatmullRom, kScattered, true);
    raw.alpha = 0.0;
    const auto joins = analyze_continuity(bake(raw));
    REQUIRE(joins.size() == 6);
    CHECK(joins.back().knot == 0);
    CHECK(joins.back().c >= 1);
    const auto linear = analyze_continuity(bake(make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}})));
    REQUIRE(linear.size() == 1);
    CHECK(linear[0].c == 0);
    CHECK(linear[0].g == 0);
    CHECK(linear[0].tangent_angle == doctest::Approx(M_PI / 2));
    const auto step = analyze_continuity(bake(make_path(PathKind::kStep, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}})));
    REQUIRE(step.size() == 2);
    CHECK(step[0].c == -1);
    CHECK(step[1].c == 2);
  }

  TEST_CASE("a straight line through collinear bezier points is G2 (zero curvature on both sides)") {
    const auto joins = analyze_continuity(bake(make_path(PathKind::kBezier,
        {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {5, 0, 0}, {7, 0, 0}, {9, 0, 0}})));
    REQUIRE(joins.size() == 1);
    CHECK(joins[0].c == 0);
    CHECK(joins[0].g == 2);
  }
}
