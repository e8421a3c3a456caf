// Arc length: closed-form lengths, exact ends and knots, wrapping, cursors, degenerate paths.
#include <cmath>
#include <limits>

#include "path_helpers.hpp"

using namespace pathrail;

namespace {
RawPath bezier(std::initializer_list<glm::dvec3> points, bool closed = false) {
  RawPath raw;
  raw.name = "b";
  raw.kind = PathKind::kBezier;
  raw.points = points;
  raw.closed = closed;
  return raw;
}

// A helix of radius r and rise c per radian, as a Hermite path with exact positions and per-second
// tangents at n keys per turn, over `turns` turns (time = angle).
RawPath helix(double r, double c, int keys_per_turn, int turns) {
  RawPath raw;
  raw.name = "helix";
  raw.kind = PathKind::kHermite;
  for (int k = 0; k <= keys_per_turn * turns; ++k) {
    const double a = 2.0 * M_PI * k / keys_per_turn;
    raw.points.push_back({r * std::cos(a), c * a, r * std::sin(a)});
    raw.tangents.push_back({-r * std::sin(a), c, r * std::cos(a)});
    raw.times.push_back(a);
  }
  return raw;
}
}  // namespace

TEST_SUITE("ArcLength") {
  TEST_CASE("a straight line: length, uniform distance and exact ends") {
    const BakedPath path = bake(bezier({{0, 0, 0}, {0.5, 0, 0}, {3, 0, 0}, {4, 0, 0}}));  // uneven speed
    CHECK(path.length() == doctest::Approx(4.0).epsilon(1e-14));
    for (double d = 0.0; d <= 4.0; d += 0.125) {
      const glm::dvec3 p = path.position(path.locate_distance(d));
      CHECK(p.x == doctest::Approx(d).epsilon(1e-6));
      CHECK(std::fabs(p.x - d) <= 1e-6 * 4.0);
    }
    const SegmentLocation start = path.locate_distance(0.0);
    CHECK(start.segment == 0);
    CHECK(start.u == 0.0);
    const SegmentLocation end = path.locate_distance(4.0);
    CHECK(end.u == 1.0);
    CHECK(path.position(end) == glm::dvec3(4, 0, 0));
  }

  TEST_CASE("the Bezier quarter circle has its mpmath length") {
    // mpmath.quad at 30 digits: 1.57101669807385565130640175442.
    const double k = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0;
    const BakedPath path = bake(bezier({{1, 0, 0}, {1, k, 0}, {k, 1, 0}, {0, 1, 0}}));
    CHECK(std::fabs(path.length() - 1.57101669807385565) <= 1e-14);
  }

  TEST_CASE("a helix: length 2 pi turns sqrt(r^2 + c^2) up to the Hermite approximation") {
    const double r = 3.0, c = 0.5;
    const BakedPath path = bake(helix(r, c, 32, 3));
    const double exact = 2.0 * M_PI * 3 * std::sqrt(r * r + c * c);
    CHECK(path.length() == doctest::Approx(exact).epsilon(1e-5));
    // Uniform distance gives uniform angle: the point at distance d has angle d / sqrt(r^2 + c^2).
    for (double d = 0.0; d < path.length(); d += path.length() / 97.0) {
      const glm::dvec3 p = path.position(path.locate_distance(d));
      CHECK(p.y / c == doctest::Approx(d / std::sqrt(r * r + c * c)).epsilon(1e-4));
    }
  }

  TEST_CASE("knot distances map to u = 0 of their segment, and back") {
    RawPath raw;
    raw.kind = PathKind::kCatmullRom;
    raw.points = {{0, 0, 0}, {3, 1, 0}, {4, 4, 1}, {1, 6, 2}, {-2, 5, 0}};
    const BakedPath path = bake(raw);
    for (std::size_t i = 0; i < path.segment_count(); ++i) {
      const SegmentLocation at = path.locate_distance(path.cumulative_lengths()[i]);
      CHECK(at.segment == i);
      CHECK(at.u == 0.0);
      CHECK(path.position(at) == raw.points[i]);
      CHECK(path.distance_of({i, 0.0}) == path.cumulative_lengths()[i]);
    }
    CHECK(path.position(path.locate_distance(path.length())) == raw.points.back());
    CHECK(path.position(path.locate_distance(-1.0)) == raw.points.front());
    CHECK(path.position(path.locate_distance(1e300)) == raw.points.back());
    CHECK(path.position(path.locate_distance(std::numeric_limits<double>::quiet_NaN())) == raw.points.front());
    CHECK(path.locate_ratio(1.0).u == 1.0);
  }

  TEST_CASE("closed paths wrap distance modulo the length") {
    RawPath raw;
    raw.kind = PathKind::kCatmullRom;
    raw.closed = true;
    raw.points = {{0, 0, 0}, {3, 1, 0}, {4, 4, 1}, {1, 6, 2}};
    const BakedPath path = bake(raw);
    const double L = path.length();
    for (double d = 0.0; d < L; d += L / 13.0)
      for (int lap : {-2, 1, 5}) CHECK_VEC3_NEAR(path.position(path.locate_distance(d + lap * L)), path.position(path.locate_distance(d)), 1e-9 * L);
    CHECK(path.position(path.locate_distance(L)) == raw.points.front());
  }

  TEST_CASE("a cursor gives bit-identical answers to random access, forwards, backwards and jumping") {
    RawPath raw;
    raw.kind = PathKind::kCatmullRom;
    raw.alpha = 0.0;
    raw.points = {{0, 0, 0}, {3, 1, 0}, {3.1, 1.1, 0}, {4, 4, 1}, {1, 6, 2}, {9, 1, 1}};
    const BakedPath path = bake(raw);
    DistanceCursor cursor;
    pathrail_test::Random rng(5);
    const double L = path.length();
    for (int k = 0; k < 2000; ++k) {
      const double d = k < 1000 ? L * k / 999.0 : (k < 1500 ? L * (1999 - k) / 499.0 : pathrail_test::uniform(rng, -1.0, L + 1.0));
      const SegmentLocation a = path.locate_distance(d, &cursor);
      const SegmentLocation b = path.locate_distance(d);
      CHECK(a.segment == b.segment);
      CHECK(a.u == b.u);
    }
  }

  TEST_CASE("zero-length paths give a constant position, never NaN") {
    RawPath raw;
    raw.kind = PathKind::kLinear;
    raw.points = {{2, 2, 2}, {2, 2, 2}, {2, 2, 2}};
    for (bool closed : {false, true}) {
      raw.closed = closed;
      const BakedPath path = bake(raw);
      CHECK(path.length() == 0.0);
      for (double d : {-1.0, 0.0, 0.5, 1e9}) {
        const PathPoint p = path.evaluate_distance(d);
        CHECK(p.position == glm::dvec3(2, 2, 2));
        CHECK(std::isfinite(p.d1.x + p.d1.y + p.d1.z + p.d2.x));
      }
    }
  }

  TEST_CASE("repeated points inside a path: zero-length segments are skipped, tangents borrowed") {
    RawPath raw;
    raw.kind = PathKind::kLinear;
    raw.points = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 2, 0}};
    const BakedPath path = bake(raw);
    CHECK(path.length() == doctest::Approx(3.0));
    CHECK_VEC3_NEAR(path.position(path.locate_distance(1.5)), glm::dvec3(1, 0.5, 0), 1e-9);
    CHECK_VEC3_NEAR(path.unit_tangent({1, 0.5}), glm::dvec3(0, 1, 0), 1e-15);
    CHECK_VEC3_NEAR(path.evaluate_distance(0.5).d1, glm::dvec3(1, 0, 0), 1e-15);
  }

  TEST_CASE("evaluate_distance gives the unit tangent and the curvature vector") {
    // A circle of radius 2 approximated by 8 Hermite segments: curvature close to 1/2, pointing in.
    RawPath raw;
    raw.kind = PathKind::kHermite;
    raw.closed = true;
    for (int k = 0; k < 8; ++k) {
      const double a = 2.0 * M_PI * k / 8;
      raw.points.push_back({2 * std::cos(a), 2 * std::sin(a), 0});
      raw.tangents.push_back(glm::dvec3(-std::sin(a), std::cos(a), 0) * (2.0 * 2.0 * M_PI / 8));
    }
    const BakedPath path = bake(raw);
    for (double d = 0.0; d < path.length(); d += 0.37) {
      const PathPoint p = path.evaluate_distance(d);
      CHECK(glm::length(p.d1) == doctest::Approx(1.0).epsilon(1e-12));
      // |p' x p''| / |p'|^3 at the same point: the curve's own curvature (within 6% of 1/2).
      const SegmentDerivatives der = path.derivatives(path.locate_distance(d));
      const double kappa = glm::length(glm::cross(der.d1, der.d2)) / std::pow(glm::length(der.d1), 3.0);
      CHECK(glm::length(p.d2) == doctest::Approx(kappa).epsilon(1e-10));
      CHECK(kappa == doctest::Approx(0.5).epsilon(0.06));
      CHECK(glm::dot(p.d2, p.position) < 0.0);
      CHECK(std::fabs(glm::dot(p.d2, p.d1)) <= 1e-12);
    }
  }

  TEST_CASE("the exact mode reaches about 1e-9 of the true distance") {
    RawPath raw;
    raw.kind = PathKind::kCatmullRom;
    raw.points = {{0, 0, 0}, {3, 1, 0}, {4, 4, 1}, {1, 6, 2}, {-2, 5, 0}};
    const BakedPath path = bake(raw);
    double worst_table = 0.0, worst_exact = 0.0;
    for (int k = 1; k < 400; ++k) {
      const double d = path.length() * k / 400.0;
      worst_table = std::fmax(worst_table, std::fabs(reference_distance(path, path.locate_distance(d)) - d));
      worst_exact = std::fmax(worst_exact, std::fabs(reference_distance(path, path.locate_distance_exact(d)) - d));
    }
    MESSAGE("max distance error: table ", worst_table, ", exact ", worst_exact, " (length ", path.length(), ")");
    CHECK(worst_table <= 1e-6 * path.length());
    CHECK(worst_exact <= 1e-9 * path.length());
    CHECK(worst_exact < worst_table);
  }

  TEST_CASE("a tighter tolerance gives more sub-intervals and a smaller error") {
    RawPath raw;
    raw.kind = PathKind::kCatmullRom;
    raw.points = {{0, 0, 0}, {3, 1, 0}, {4, 4, 1}, {1, 6, 2}, {-2, 5, 0}};
    BuildOptions loose, tight;
    loose.arc_length.tolerance = 1e-4;
    tight.arc_length.tolerance = 1e-9;
    const BakedPath a = bake(raw, loose), b = bake(raw, tight);
    CHECK(a.arc_length_table().subinterval_count() < b.arc_length_table().subinterval_count());
    CHECK(a.arc_length_table().max_speed_error() <= 0.5e-4);
    CHECK(b.arc_length_table().max_speed_error() <= 0.5e-9);
    CHECK(a.length() == b.length());
  }

  TEST_CASE("a straight segment measures exactly its chord, so a knot at its end is reached exactly") {
    // Quadrature alone came an ulp short (a 4-unit segment measured 3.9999999999999996), so a
    // marker at the end knot sat an ulp before the distance a rail arrives at.
    pathrail_test::Random rng(4);
    for (int trial = 0; trial < 200; ++trial) {
      RawPath raw;
      raw.kind = PathKind::kLinear;
      const glm::dvec3 a(pathrail_test::uniform(rng, -50, 50), pathrail_test::uniform(rng, -50, 50), 0.0);
      const glm::dvec3 b = trial == 0 ? glm::dvec3(4, 0, 0) : a + glm::dvec3(pathrail_test::uniform(rng, -9, 9),
                                                                              pathrail_test::uniform(rng, -9, 9),
                                                                              pathrail_test::uniform(rng, -9, 9));
      raw.points = {trial == 0 ? glm::dvec3(0.0) : a, b};
      const BakedPath path = bake(raw);
      const glm::dvec3 d = raw.points[1] - raw.points[0];
      CHECK(path.length() == std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
      const SegmentLocation end = path.locate_distance(path.cumulative_lengths()[1]);
      CHECK(end.u == 1.0);
    }
    RawPath four;
    four.kind = PathKind::kLinear;
    four.points = {{0, 0, 0}, {4, 0, 0}};
    CHECK(bake(four).length() == 4.0);
  }
}
