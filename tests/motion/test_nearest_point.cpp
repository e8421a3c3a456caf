// project() and project_ray() against brute-force dense search on seeded random paths of every
// kind (3D, and flattened to 2D where they self-intersect), plus degenerate paths (repeated points,
// zero-length segments, single-key step paths) that must never give NaN.
#include <algorithm>
#include <cmath>

#include "pathrail/motion/nearest_point.hpp"
#include "random_paths.hpp"
#include "motion_helpers.hpp"

using namespace pathrail;
using namespace motion_test;
using pathrail_test::Random;
using pathrail_test::uniform;
using pathrail_test::uniform_int;

namespace {

const PathKind kKinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                           PathKind::kLinear};

// Query points for a path: random in its box, near the path, and near its closest approach to
// itself (a self-intersection when flattened to 2D).
std::vector<glm::dvec3> query_points(const BakedPath& path, Random& rng) {
  std::vector<glm::dvec3> out;
  for (int k = 0; k < 2; ++k) out.push_back(pathrail_test::random_point(rng, 14.0));
  const double L = path.length();
  for (int k = 0; k < 2; ++k) {
    const glm::dvec3 p = path.position(path.locate_distance(uniform(rng, 0.0, L)));
    out.push_back(p + pathrail_test::random_point(rng, 0.05));
  }
  // Closest pair of samples at least L/10 apart along the path.
  const int m = 120;
  double best = INFINITY;
  glm::dvec3 mid(0.0);
  for (int i = 0; i < m; ++i) {
    const glm::dvec3 a = path.position(path.locate_distance(L * i / m));
    for (int j = i + 12; j < m; ++j) {
      if (path.closed() && m - (j - i) < 12) continue;
      const glm::dvec3 b = path.position(path.locate_distance(L * j / m));
      const double d = glm::dot(a - b, a - b);
      if (d < best) {
        best = d;
        mid = 0.5 * (a + b);
      }
    }
  }
  if (std::isfinite(best)) out.push_back(mid + pathrail_test::random_point(rng, 1e-3));
  return out;
}

}  // namespace

TEST_CASE("project matches brute-force dense search on random paths") {
  Random rng(0x70726f6a);
  const int count = pathrail_test::property_count(240);
  double worst = 0.0;       // max |sqrt(project) - sqrt(brute)| / path scale
  double worst_below = 0.0;  // max amount brute force beat project (must be ~0)
  int max_newton = 0;
  long total_newton = 0, queries = 0, examined = 0, segments = 0;
  for (int c = 0; c < count; ++c) {
    RawPath raw = pathrail_test::random_raw_path(rng, kKinds[c % 5], 2, 7);
    if (c % 2 == 1) {  // flatten: planar paths cross themselves
      for (auto& p : raw.points) p.z = 0.0;
      for (auto& t : raw.tangents) t.z = 0.0;
      for (auto& t : raw.in_tangents) t.z = 0.0;
      for (auto& t : raw.out_tangents) t.z = 0.0;
    }
    if (!raw.validate().ok()) continue;
    const BakedPath path = build(raw);
    if (!(path.length() > 0.0)) continue;
    const double scale = std::fmax(path.length(), 1.0);
    for (const glm::dvec3& x : query_points(path, rng)) {
      const Projection pr = project(path, x);
      INFO("case ", c, " kind ", path_kind_name(raw.kind), " closed ", raw.closed);
      REQUIRE(finite3(pr.point));
      REQUIRE(std::isfinite(pr.distance));
      CHECK(pr.distance >= 0.0);
      CHECK(pr.distance <= path.length());
      if (path.closed()) CHECK(pr.distance < path.length());
      CHECK_VEC3_NEAR(pr.point, path.position(pr.location), 1e-12 * scale);
      CHECK(std::fabs(pr.squared_distance - glm::dot(pr.point - x, pr.point - x)) <= 1e-12 * scale * scale);
      // The distance along the path leads back to the same point.
      CHECK_VEC3_NEAR(path.position(path.locate_distance_exact(pr.distance)), pr.point, 1e-6 * scale);
      const double brute = brute_force_distance2(path, x, 64);
      const double e = (std::sqrt(pr.squared_distance) - std::sqrt(brute)) / scale;
      worst = std::fmax(worst, std::fabs(e));
      worst_below = std::fmax(worst_below, e);
      CHECK(e <= 1e-10);
      max_newton = std::max(max_newton, pr.newton_iterations);
      total_newton += pr.newton_iterations;
      examined += pr.segments_examined;
      segments += static_cast<long>(path.segment_count());
      ++queries;
    }
  }
  MESSAGE("queries ", queries, ": max |error| / scale ", worst, ", project worse than brute by at most ", worst_below,
          ", Newton steps per query mean ", static_cast<double>(total_newton) / static_cast<double>(queries), " max ",
          max_newton, ", segments examined ", examined, " of ", segments);
  CHECK(worst <= 1e-9);
}

TEST_CASE("project is exact at a figure-eight crossing and on a straight line") {
  // Lemniscate of Gerono, closed, crossing itself at the origin.
  std::vector<glm::dvec3> pts;
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * kPi * i / 16;
    pts.push_back({std::sin(a), std::sin(a) * std::cos(a), 0.0});
  }
  const BakedPath eight = build(make_path(PathKind::kCatmullRom, pts, true));
  for (const glm::dvec3& x : {glm::dvec3(0.0), glm::dvec3(1e-7, 0.0, 0.0), glm::dvec3(0.0, 1e-6, 1e-3)}) {
    const Projection pr = project(eight, x);
    const double brute = brute_force_distance2(eight, x, 256);
    CHECK(std::sqrt(pr.squared_distance) <= std::sqrt(brute) + 1e-12);
    CHECK(std::sqrt(pr.squared_distance) >= std::sqrt(brute) - 1e-9);
  }
  const BakedPath line = build(make_path(PathKind::kLinear, {{0, 0, 0}, {10, 0, 0}}, false));
  const Projection mid = project(line, {3.25, 2.0, -1.0});
  CHECK(mid.distance == doctest::Approx(3.25).epsilon(1e-12));
  CHECK(mid.squared_distance == doctest::Approx(5.0).epsilon(1e-12));
  const Projection before = project(line, {-3.0, 1.0, 0.0});  // endpoints are candidates
  CHECK(before.distance == 0.0);
  const Projection after = project(line, {13.0, 1.0, 0.0});
  CHECK(after.distance == doctest::Approx(10.0).epsilon(1e-14));
}

TEST_CASE("project on repeated points and zero-length segments gives no NaN") {
  const std::vector<glm::dvec3> pts = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 0, 0}};
  RawPath lin = make_path(PathKind::kLinear, pts, false);
  RawPath cr = make_path(PathKind::kCatmullRom, pts, false);
  cr.alpha = 0.0;
  cr.alpha_given = true;
  RawPath bz = make_path(PathKind::kBezier, {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {4, 1, 1}},
                         false);
  Random rng(7);
  for (const RawPath* raw : {&lin, &cr, &bz}) {
    const BakedPath path = build(*raw);
    for (int k = 0; k < 50; ++k) {
      const glm::dvec3 x = pathrail_test::random_point(rng, 3.0);
      const Projection pr = project(path, x);
      REQUIRE(finite3(pr.point));
      REQUIRE(std::isfinite(pr.distance));
      const double brute = brute_force_distance2(path, x, 64);
      CHECK(std::sqrt(pr.squared_distance) <= std::sqrt(brute) + 1e-12);
      CHECK(std::sqrt(pr.squared_distance) >= std::sqrt(brute) - 1e-9);
      const Projection r = project_ray(path, x, {0.3, -1.0, 0.2});
      REQUIRE(finite3(r.point));
      REQUIRE(std::isfinite(r.squared_distance));
    }
    // A point exactly on a repeated key.
    const Projection on = project(path, raw->points[1]);
    CHECK(on.squared_distance <= 1e-24);
  }
  // A whole path that never moves, and a single-key step path.
  const BakedPath still = build(make_path(PathKind::kLinear, {{2, 2, 2}, {2, 2, 2}}, false));
  const Projection s = project(still, {0, 0, 0});
  CHECK(s.distance == 0.0);
  CHECK(s.squared_distance == doctest::Approx(12.0));
  const BakedPath step = build(make_path(PathKind::kStep, {{5, 0, 0}}, false));
  CHECK(project(step, {0, 0, 0}).squared_distance == doctest::Approx(25.0));
  const BakedPath steps = build(make_path(PathKind::kStep, {{5, 0, 0}, {1, 0, 0}, {9, 0, 0}}, false));
  CHECK(project(steps, {0, 0, 0}).point.x == 1.0);
  CHECK(project(steps, {8, 0, 0}).point.x == 9.0);
}

TEST_CASE("project_ray matches brute-force picking") {
  Random rng(0x726179);
  const int count = pathrail_test::property_count(60);
  double worst = 0.0;
  for (int c = 0; c < count; ++c) {
    RawPath raw = pathrail_test::random_raw_path(rng, kKinds[c % 5], 2, 5);
    if (!raw.validate().ok()) continue;
    const BakedPath path = build(raw);
    const glm::dvec3 o = pathrail_test::random_point(rng, 20.0);
    const glm::dvec3 target = pathrail_test::random_point(rng, 8.0);
    const glm::dvec3 d = (target - o) * uniform(rng, 0.5, 2.0);
    const Projection pr = project_ray(path, o, d);
    REQUIRE(finite3(pr.point));
    CHECK(pr.ray_t >= 0.0);
    // The reported ray point really is at that squared distance.
    const glm::dvec3 on_ray = o + pr.ray_t * d;
    CHECK(std::fabs(glm::dot(on_ray - pr.point, on_ray - pr.point) - pr.squared_distance) <= 1e-8 * (1.0 + pr.squared_distance));
    double brute = INFINITY;
    const double dl = glm::length(d);
    for (const BezierSegment& s : path.segments()) {
      for (int k = 0; k <= 4000; ++k) {
        const glm::dvec3 q = evaluate(s, k / 4000.0) - o;
        const double t = std::fmax(0.0, glm::dot(q, d) / (dl * dl));
        const glm::dvec3 r = q - t * d;
        brute = std::fmin(brute, glm::dot(r, r));
      }
    }
    const double e = std::sqrt(pr.squared_distance) - std::sqrt(brute);
    CHECK(e <= 1e-10);
    worst = std::fmax(worst, -e);
  }
  MESSAGE("ray picking: brute force (4000 samples per segment) above project by at most ", worst);
}

TEST_CASE("project keeps its precision far from the origin") {
  Random rng(0x666172);
  double worst[2] = {0.0, 0.0};
  const double offsets[2] = {1e4, 1e7};
  for (int c = 0; c < 40; ++c) {
    RawPath raw = pathrail_test::random_raw_path(rng, kKinds[c % 5], 2, 5);
    if (!raw.validate().ok()) continue;
    const BakedPath path = build(raw);
    const glm::dvec3 x = pathrail_test::random_point(rng, 12.0);
    const Projection near = project(path, x);
    for (int o = 0; o < 2; ++o) {
      const glm::dvec3 shift(offsets[o], -offsets[o], 0.5 * offsets[o]);
      RawPath moved = raw;
      for (auto& p : moved.points) p += shift;
      const BakedPath far_path = build(moved);
      const Projection far = project(far_path, x + shift);
      // Compare the distance to the path (the distance along it may legitimately differ where two
      // parts of the path are equally close).
      const double e = std::fabs(std::sqrt(far.squared_distance) - std::sqrt(near.squared_distance));
      worst[o] = std::fmax(worst[o], e);
      CHECK(e <= 1e-14 * offsets[o] * 64.0);
    }
  }
  MESSAGE("distance-to-path error, world units: at 1e4 ", worst[0], ", at 1e7 ", worst[1]);
}
