// Subdivision curves: the B-spline scheme converges to the runtime's uniform cubic B-spline of the
// original points (limit positions exact, distance shrinking ~4x per level), open and closed, 2D
// and 3D; Chaikin converges to the quadratic B-spline (evaluated independently here); weights
// that do not sum to one are rejected.
#include <cmath>
#include <vector>

#include "drawing_helpers.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/tools/subdivision_curve.hpp"

using namespace pathrail;
using pathrail_test::Random;
using drawing_test::distance_to_segment;

namespace {
std::vector<glm::dvec3> random_polygon(Random& rng, int n, bool planar) {
  std::vector<glm::dvec3> v;
  for (int i = 0; i < n; ++i) {
    glm::dvec3 p = pathrail_test::random_point(rng, 10.0);
    if (planar) p.z = 0.0;
    v.push_back(p);
  }
  return v;
}

BakedPath bspline(const std::vector<glm::dvec3>& points, bool closed) {
  RawPath raw;
  raw.name = "b";
  raw.kind = PathKind::kBSpline;
  raw.closed = closed;
  raw.points = points;
  Result<BakedPath> built = build_path(raw);
  REQUIRE(built.ok());
  return std::move(built).value();
}

std::vector<glm::dvec3> refine(const std::vector<glm::dvec3>& v, bool closed, SubdivisionScheme scheme, int levels) {
  SubdivisionOptions o;
  o.scheme = scheme;
  o.levels = levels;
  Result<std::vector<glm::dvec3>> r = subdivide(v, closed, o);
  REQUIRE(r.ok());
  return r.value();
}

// Uniform quadratic B-spline, evaluated from its definition (independent of the subdivision code):
// segment i of control points c[i], c[i+1], c[i+2] at u.
glm::dvec3 quadratic_bspline(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double u) {
  return 0.5 * (1 - u) * (1 - u) * a + (0.5 + u - u * u) * b + 0.5 * u * u * c;
}

// Dense samples of the quadratic B-spline of a polygon (closed, or open with doubled end points).
std::vector<glm::dvec3> quadratic_curve(std::vector<glm::dvec3> c, bool closed, int per_segment) {
  if (closed) {
    c.push_back(c[0]);
    c.push_back(c[1]);
  } else {
    c.insert(c.begin(), c.front());
    c.push_back(c.back());
  }
  std::vector<glm::dvec3> out;
  for (std::size_t i = 0; i + 2 < c.size(); ++i)
    for (int k = 0; k < per_segment; ++k) out.push_back(quadratic_bspline(c[i], c[i + 1], c[i + 2], double(k) / per_segment));
  out.push_back(quadratic_bspline(c[c.size() - 3], c[c.size() - 2], c[c.size() - 1], 1.0));
  return out;
}

double distance_to_polyline(const glm::dvec3& q, const std::vector<glm::dvec3>& line, bool closed) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) best = std::fmin(best, distance_to_segment(q, line[i], line[i + 1]));
  if (closed) best = std::fmin(best, distance_to_segment(q, line.back(), line.front()));
  return best;
}
}  // namespace

TEST_SUITE("SubdivisionCurves") {
  TEST_CASE("bspline subdivision converges to the runtime bspline: exact limit positions, 4x per level") {
    Random rng(6004);
    const int count = pathrail_test::property_count(20);
    for (int trial = 0; trial < count; ++trial) {
      for (bool closed : {true, false}) {
        const bool planar = trial % 2 == 0;
        const std::vector<glm::dvec3> control = random_polygon(rng, pathrail_test::uniform_int(rng, closed ? 3 : 2, 9), planar);
        const BakedPath curve = bspline(control, closed);
        double previous = 0.0;
        for (int level = 0; level <= 7; ++level) {
          const std::vector<glm::dvec3> v = refine(control, closed, SubdivisionScheme::kBSpline, level);
          const double scale = std::ldexp(1.0, -level);  // vertex j sits at global parameter j / 2^level
          const std::size_t n_seg = curve.segment_count();
          REQUIRE(v.size() == (closed ? n_seg << level : (n_seg << level) + 1));
          const std::vector<glm::dvec3> limit = limit_positions(v, closed, SubdivisionScheme::kBSpline);
          double worst_limit = 0.0, distance = 0.0;
          for (std::size_t j = 0; j < v.size(); ++j) {
            const glm::dvec3 on_curve = curve.evaluate_param(static_cast<double>(j) * scale).position;
            worst_limit = std::fmax(worst_limit, pathrail_test::max_abs_diff(limit[j], on_curve));
            distance = std::fmax(distance, glm::length(v[j] - on_curve));
            if (planar) CHECK(v[j].z == 0.0);
          }
          INFO("trial ", trial, " closed ", closed, " level ", level);
          CHECK(worst_limit <= 1e-12 * 10.0 * 8.0);
          if (!closed) {
            CHECK(v.front() == control.front());  // reflected phantoms keep the ends
            CHECK(v.back() == control.back());
          }
          if (level >= 2 && previous > 1e-9) {
            const double ratio = previous / distance;
            CHECK(ratio > 3.5);
            CHECK(ratio < 4.6);
          }
          previous = distance;
        }
      }
    }
  }

  TEST_CASE("a subdivided polygon is the same cubic B-spline: building it as bspline gives the original curve") {
    Random rng(6005);
    for (bool closed : {true, false}) {
      const std::vector<glm::dvec3> control = random_polygon(rng, 6, false);
      const BakedPath original = bspline(control, closed);
      const std::vector<glm::dvec3> v = refine(control, closed, SubdivisionScheme::kBSpline, 3);
      const BakedPath refined = bspline(v, closed);
      REQUIRE(refined.segment_count() == original.segment_count() * 8);
      for (double p = 0.0; p <= static_cast<double>(original.segment_count()); p += 0.03125)
        CHECK_VEC3_NEAR(refined.evaluate_param(p * 8.0).position, original.evaluate_param(p).position, 1e-11);
    }
  }

  TEST_CASE("custom weights: the symmetric family at alpha 1/2 is the bspline scheme, and linear subdivision alone") {
    Random rng(6006);
    const std::vector<glm::dvec3> control = random_polygon(rng, 5, false);
    SubdivisionOptions o;
    o.scheme = SubdivisionScheme::kCustom;
    o.weights = symmetric_weights(0.5);
    o.levels = 3;
    const std::vector<glm::dvec3> a = subdivide(control, true, o).value();
    const std::vector<glm::dvec3> b = refine(control, true, SubdivisionScheme::kBSpline, 3);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK_VEC3_NEAR(a[i], b[i], 0.0);
    // Weights (0, 1, 0) are linear subdivision only: the polygon's shape does not change.
    o.weights = {0.0, 1.0, 0.0};
    o.levels = 1;
    const std::vector<glm::dvec3> mid = subdivide(control, false, o).value();
    REQUIRE(mid.size() == 2 * control.size() - 1);
    for (std::size_t i = 0; i + 1 < control.size(); ++i) {
      CHECK(mid[2 * i] == control[i]);
      CHECK_VEC3_NEAR(mid[2 * i + 1], 0.5 * (control[i] + control[i + 1]), 0.0);
    }
    // Asymmetric open weights use the reflected phantom: v0' = (2a + b) v0 + (c - a) v1.
    o.weights = {0.2, 0.5, 0.3};
    const std::vector<glm::dvec3> asym = smooth(control, false, o.weights);
    CHECK_VEC3_NEAR(asym[0], 0.9 * control[0] + 0.1 * control[1], 1e-12);
  }

  TEST_CASE("chaikin converges to the quadratic B-spline, open (ends kept) and closed") {
    Random rng(6007);
    for (bool closed : {true, false}) {
      const std::vector<glm::dvec3> control = random_polygon(rng, 7, closed);
      const std::vector<glm::dvec3> dense = quadratic_curve(control, closed, 400);
      double previous = 0.0;
      for (int level = 1; level <= 6; ++level) {
        const std::vector<glm::dvec3> v = refine(control, closed, SubdivisionScheme::kChaikin, level);
        REQUIRE(v.size() == subdivided_point_count(control.size(), closed, SubdivisionScheme::kChaikin, level));
        // Limit positions are on the independently evaluated curve; the polygon approaches it.
        const std::vector<glm::dvec3> limit = limit_positions(v, closed, SubdivisionScheme::kChaikin);
        double worst_limit = 0.0, distance = 0.0;
        for (std::size_t j = 0; j < v.size(); ++j) {
          worst_limit = std::fmax(worst_limit, distance_to_polyline(limit[j], dense, closed));
          distance = std::fmax(distance, distance_to_polyline(v[j], dense, closed));
        }
        INFO("closed ", closed, " level ", level);
        CHECK(worst_limit <= 1e-4);  // the dense sampling's own chord error
        if (!closed) {
          CHECK(v.front() == control.front());
          CHECK(v.back() == control.back());
        }
        if (level >= 2 && previous > 1e-3) CHECK(previous / distance > 3.0);
        previous = distance;
      }
    }
  }

  TEST_CASE("weights that do not sum to one are rejected with a clear error") {
    SubdivisionOptions o;
    o.scheme = SubdivisionScheme::kCustom;
    o.weights = {0.3, 0.3, 0.3};
    const std::vector<glm::dvec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const Status st = subdivide(tri, true, o).status();
    CHECK(st.code() == ErrorCode::kOutOfRange);
    CHECK(st.location() == "weights");
    CHECK(st.message().find("sum to 1 within 1e-12") != std::string::npos);
    CHECK(st.message().find("0.89999999999999991") != std::string::npos);
    CHECK(validate_weights({0.25, 0.5, 0.25 + 5e-13}).ok());
    CHECK_FALSE(validate_weights({0.25, 0.5, 0.25 + 1e-11}).ok());
    CHECK(validate_weights({NAN, 0.5, 0.5}).code() == ErrorCode::kNotFinite);
    CHECK(validate_weights({-0.125, 1.25, -0.125}).ok());  // negative weights are allowed (affine)
    // Named schemes ignore the custom weights.
    o.scheme = SubdivisionScheme::kBSpline;
    CHECK(subdivide(tri, true, o).ok());
  }

  TEST_CASE("too few points, negative levels and oversized results are errors, not crashes") {
    SubdivisionOptions o;
    CHECK(subdivide({{0, 0, 0}, {1, 0, 0}}, true, o).status().code() == ErrorCode::kTooFewPoints);
    CHECK(subdivide({{0, 0, 0}}, false, o).status().code() == ErrorCode::kTooFewPoints);
    o.levels = -1;
    CHECK(subdivide({{0, 0, 0}, {1, 0, 0}}, false, o).status().location() == "levels");
    o.levels = 40;
    CHECK(subdivide({{0, 0, 0}, {1, 0, 0}}, false, o).status().code() == ErrorCode::kLimitExceeded);
    o.levels = 0;
    CHECK(subdivide({{0, 0, 0}, {1, 0, 0}}, false, o).value().size() == 2);
    CHECK(subdivide({{0, 0, 0}, {NAN, 0, 0}}, false, o).status().location() == "points/1");
    SubdivisionScheme s = SubdivisionScheme::kBSpline;
    CHECK(parse_subdivision_scheme("chaikin", &s));
    CHECK(s == SubdivisionScheme::kChaikin);
    CHECK_FALSE(parse_subdivision_scheme("loop", &s));
  }
}
