// Each path kind against an independent oracle: GLM for uniform Catmull-Rom and Hermite, the
// Barry-Goldman pyramid for centripetal and chordal, the notes' matrices for the rest.
#include <cmath>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>

#include "oracles.hpp"
#include "path_helpers.hpp"
#include "pathrail/tools/basis.hpp"
#include "random_paths.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::random_point;

namespace {
const std::initializer_list<glm::dvec3> kZigzag = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 0, 2}, {7, 1, 0}, {8, 4, -1}};
}

TEST_SUITE("PathKinds") {
  TEST_CASE("uniform catmull-rom (alpha 0, s = 1/2) matches glm::catmullRom on interior segments") {
    RawPath raw = make_path(PathKind::kCatmullRom, kZigzag);
    raw.alpha = 0.0;
    const BakedPath path = bake(raw);
    REQUIRE(path.segment_count() == 5);
    for (std::size_t i = 1; i + 2 < raw.points.size(); ++i)
      for (double u = 0.0; u <= 1.0; u += 0.125) {
        const glm::dvec3 oracle = glm::catmullRom(raw.points[i - 1], raw.points[i], raw.points[i + 1], raw.points[i + 2], u);
        CHECK_VEC3_NEAR(path.position({i, u}), oracle, 1e-12);
      }
  }

  TEST_CASE("uniform catmull-rom end segments use reflected phantom points (three.js) or clamped ones") {
    RawPath raw = make_path(PathKind::kCatmullRom, kZigzag);
    raw.alpha = 0.0;
    const glm::dvec3 p0 = raw.points[0], p1 = raw.points[1], p2 = raw.points[2];
    const BakedPath reflected = bake(raw);
    for (double u = 0.0; u <= 1.0; u += 0.125)
      CHECK_VEC3_NEAR(reflected.position({0, u}), glm::catmullRom(2.0 * p0 - p1, p0, p1, p2, u), 1e-12);
    raw.ends = EndMode::kClamp;
    const BakedPath clamped = bake(raw);
    for (double u = 0.0; u <= 1.0; u += 0.125)
      CHECK_VEC3_NEAR(clamped.position({0, u}), glm::catmullRom(p0, p0, p1, p2, u), 1e-12);
  }

  TEST_CASE("catmull-rom with tension s and alpha 0 reproduces the notes' tension matrix") {
    for (double s : {0.0, 0.25, 0.5, 0.9}) {
      RawPath raw = make_path(PathKind::kCatmullRom, kZigzag);
      raw.alpha = 0.0;
      raw.tension = s;
      const BakedPath path = bake(raw);
      for (std::size_t i = 1; i + 2 < raw.points.size(); ++i) {
        const Geometry4 g = {raw.points[i - 1], raw.points[i], raw.points[i + 1], raw.points[i + 2]};
        for (double u = 0.0; u <= 1.0; u += 0.125)
          CHECK_VEC3_NEAR(path.position({i, u}), evaluate_basis(catmull_rom_basis(s), g, u), 1e-12);
      }
    }
  }

  TEST_CASE("centripetal and chordal catmull-rom match the Barry-Goldman pyramid") {
    for (double alpha : {0.5, 1.0}) {
      RawPath raw = make_path(PathKind::kCatmullRom, kZigzag);
      raw.alpha = alpha;
      const BakedPath path = bake(raw);
      std::vector<double> t = {0.0};
      for (std::size_t i = 1; i < raw.points.size(); ++i)
        t.push_back(t.back() + std::pow(glm::length(raw.points[i] - raw.points[i - 1]), alpha));
      for (std::size_t i = 1; i + 2 < raw.points.size(); ++i)
        for (double u = 0.0; u <= 1.0; u += 0.0625) {
          const double time = t[i] + u * (t[i + 1] - t[i]);
          const glm::dvec3 oracle = oracle::barry_goldman(raw.points[i - 1], raw.points[i], raw.points[i + 1],
                                                          raw.points[i + 2], t[i - 1], t[i], t[i + 1], t[i + 2], time);
          CHECK_VEC3_NEAR(path.position({i, u}), oracle, 1e-12);
        }
    }
  }

  TEST_CASE("catmull-rom with times uses them as knots: Barry-Goldman in time, C1 in time") {
    RawPath raw = make_path(PathKind::kCatmullRom, kZigzag);
    raw.times = {0.0, 0.5, 2.0, 2.2, 4.0, 5.0};
    const BakedPath path = bake(raw);
    const auto& t = raw.times;
    for (std::size_t i = 1; i + 2 < raw.points.size(); ++i)
      for (double u = 0.0; u <= 1.0; u += 0.125) {
        const double time = t[i] + u * (t[i + 1] - t[i]);
        const glm::dvec3 oracle = oracle::barry_goldman(raw.points[i - 1], raw.points[i], raw.points[i + 1],
                                                        raw.points[i + 2], t[i - 1], t[i], t[i + 1], t[i + 2], time);
        CHECK_VEC3_NEAR(path.evaluate_time(time).position, oracle, 1e-12);
      }
    // Velocity per second is continuous across each knot.
    for (std::size_t i = 1; i + 1 < t.size(); ++i) {
      const glm::dvec3 before = path.derivatives({i - 1, 1.0}).d1 / (t[i] - t[i - 1]);
      const glm::dvec3 after = path.derivatives({i, 0.0}).d1 / (t[i + 1] - t[i]);
      CHECK_VEC3_NEAR(before, after, 1e-12);
    }
  }

  TEST_CASE("hermite with tangents matches glm::hermite, in/out tangents break at the knot") {
    RawPath raw = make_path(PathKind::kHermite, {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}});
    raw.tangents = {{1, 1, 0}, {1, -1, 0}, {0, 1, 1}};
    const BakedPath path = bake(raw);
    for (std::size_t i = 0; i < 2; ++i)
      for (double u = 0.0; u <= 1.0; u += 0.125)
        CHECK_VEC3_NEAR(path.position({i, u}),
                        glm::hermite(raw.points[i], raw.tangents[i], raw.points[i + 1], raw.tangents[i + 1], u), 1e-13);
    raw.tangents.clear();
    raw.in_tangents = {{9, 9, 9}, {1, 0, 0}, {0, 1, 0}};
    raw.out_tangents = {{1, 1, 0}, {0, 0, 2}, {9, 9, 9}};
    const BakedPath broken = bake(raw);
    CHECK_VEC3_NEAR(broken.derivatives({0, 0.0}).d1, glm::dvec3(1, 1, 0), 1e-14);
    CHECK_VEC3_NEAR(broken.derivatives({0, 1.0}).d1, glm::dvec3(1, 0, 0), 1e-14);
    CHECK_VEC3_NEAR(broken.derivatives({1, 0.0}).d1, glm::dvec3(0, 0, 2), 1e-14);
    CHECK_VEC3_NEAR(broken.derivatives({1, 1.0}).d1, glm::dvec3(0, 1, 0), 1e-14);
  }

  TEST_CASE("hermite tangents are per second when the path has times") {
    RawPath raw = make_path(PathKind::kHermite, {{0, 0, 0}, {4, 0, 0}});
    raw.tangents = {{2, 0, 0}, {2, 0, 0}};
    raw.times = {1.0, 3.0};
    const BakedPath path = bake(raw);
    // Uniform motion at 2 units/s: a straight line at constant speed.
    for (double t = 1.0; t <= 3.0; t += 0.25) {
      const PathPoint p = path.evaluate_time(t);
      CHECK_VEC3_NEAR(p.position, glm::dvec3(2.0 * (t - 1.0), 0, 0), 1e-13);
      CHECK_VEC3_NEAR(p.d1, glm::dvec3(2, 0, 0), 1e-13);
    }
  }

  TEST_CASE("hermite without tangents follows the catmull-rom rule with its tension") {
    RawPath hermite = make_path(PathKind::kHermite, kZigzag);
    hermite.tension = 0.3;
    RawPath cr = make_path(PathKind::kCatmullRom, kZigzag);
    cr.alpha = 0.0;
    cr.tension = 0.3;
    const BakedPath a = bake(hermite), b = bake(cr);
    for (std::size_t i = 0; i < a.segment_count(); ++i)
      for (int k = 0; k < 4; ++k) CHECK(a.segments()[i].p[k] == b.segments()[i].p[k]);
  }

  TEST_CASE("bezier control points are kept as they are, closed ones return to point 0") {
    const BakedPath open = bake(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}, {4, -1, 0}, {5, -1, 0}, {6, 0, 0}}));
    REQUIRE(open.segment_count() == 2);
    CHECK(open.segments()[1].p[0] == glm::dvec3(3, 0, 0));
    CHECK(open.segments()[1].p[3] == glm::dvec3(6, 0, 0));
    const BakedPath closed = bake(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}, {2, -1, 0}, {1, -1, 0}}, true));
    REQUIRE(closed.segment_count() == 2);
    CHECK(closed.segments()[1].p[3] == glm::dvec3(0, 0, 0));
  }

  TEST_CASE("b-spline: the notes' basis with reflected phantoms, starts and ends on its points, C2") {
    RawPath raw = make_path(PathKind::kBSpline, kZigzag);
    const BakedPath path = bake(raw);
    REQUIRE(path.segment_count() == 5);
    CHECK(path.start_point() == raw.points.front());
    CHECK(path.end_point() == raw.points.back());
    for (std::size_t i = 0; i < 5; ++i)
      for (double u = 0.0; u <= 1.0; u += 0.125)
        CHECK_VEC3_NEAR(path.position({i, u}), oracle::evaluate_raw(raw, (double)i + u), 1e-12);
    for (std::size_t i = 1; i < 5; ++i) {
      CHECK_VEC3_NEAR(path.derivatives({i - 1, 1.0}).d1, path.derivatives({i, 0.0}).d1, 1e-12);
      CHECK_VEC3_NEAR(path.derivatives({i - 1, 1.0}).d2, path.derivatives({i, 0.0}).d2, 1e-12);
    }
  }

  TEST_CASE("linear paths are polylines and step paths hold each key") {
    const BakedPath line = bake(make_path(PathKind::kLinear, {{0, 0, 0}, {2, 0, 0}, {2, 4, 0}}));
    CHECK_VEC3_NEAR(line.position({0, 0.25}), glm::dvec3(0.5, 0, 0), 1e-15);
    CHECK_VEC3_NEAR(line.position({1, 0.5}), glm::dvec3(2, 2, 0), 1e-15);
    CHECK(line.length() == doctest::Approx(6.0).epsilon(1e-14));
    RawPath step_raw = make_path(PathKind::kStep, {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    step_raw.times = {0.0, 1.0, 5.0};
    const BakedPath step = bake(step_raw);
    CHECK(step.evaluate_time(-1.0).position == glm::dvec3(1, 0, 0));
    CHECK(step.evaluate_time(0.999).position == glm::dvec3(1, 0, 0));
    CHECK(step.evaluate_time(1.0).position == glm::dvec3(2, 0, 0));
    CHECK(step.evaluate_time(4.99).position == glm::dvec3(2, 0, 0));
    CHECK(step.evaluate_time(5.0).position == glm::dvec3(3, 0, 0));
    CHECK(step.evaluate_time(50.0).position == glm::dvec3(3, 0, 0));
    CHECK(step.length() == 0.0);
    const BakedPath single = bake(make_path(PathKind::kStep, {{7, 8, 9}}));
    CHECK(single.segment_count() == 0);
    CHECK(single.evaluate_param(3.0).position == glm::dvec3(7, 8, 9));
    CHECK(single.evaluate_time(-3.0).position == glm::dvec3(7, 8, 9));
  }

  TEST_CASE("degenerate but legal geometry samples without NaN") {
    RawPath same = make_path(PathKind::kCatmullRom, {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}});
    same.alpha = 0.0;
    for (PathKind kind : {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBSpline, PathKind::kLinear}) {
      same.kind = kind;
      for (bool closed : {false, true}) {
        same.closed = closed;
        const BakedPath path = bake(same);
        CHECK(path.length() == 0.0);
        for (double p = -1.0; p <= 4.0; p += 0.25) {
          const PathPoint pt = path.evaluate_param(p);
          CHECK(pt.position == glm::dvec3(1, 1, 1));
          CHECK(std::isfinite(pt.d1.x + pt.d2.y + pt.d3.z));
        }
      }
    }
  }
}
