// Cubic and degree-n Bézier evaluation, derivatives, de Casteljau split, degree elevation.
#include "pathrail/path/bezier.hpp"

#include <cmath>

#include "pathrail/tools/basis.hpp"
#include "random_paths.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::random_point;
using pathrail_test::uniform;

namespace {
BezierSegment random_segment(Random& rng) {
  BezierSegment s;
  for (auto& p : s.p) p = random_point(rng, 10.0);
  return s;
}
}  // namespace

TEST_SUITE("Bezier") {
  TEST_CASE("evaluation is exact at both ends and matches the Bernstein form") {
    Random rng(21);
    for (int trial = 0; trial < 100; ++trial) {
      const BezierSegment s = random_segment(rng);
      CHECK(evaluate(s, 0.0) == s.p[0]);
      CHECK(evaluate(s, 1.0) == s.p[3]);
      for (double u = 0.0; u <= 1.0; u += 0.1) {
        const double v = 1 - u;
        const glm::dvec3 bernstein = v * v * v * s.p[0] + 3 * v * v * u * s.p[1] + 3 * v * u * u * s.p[2] + u * u * u * s.p[3];
        CHECK_VEC3_NEAR(evaluate(s, u), bernstein, 1e-12 * 10);
      }
    }
  }

  TEST_CASE("derivatives match the power basis and finite differences") {
    Random rng(22);
    for (int trial = 0; trial < 100; ++trial) {
      const BezierSegment s = random_segment(rng);
      const auto c = to_power_basis(s);
      for (double u = 0.0; u <= 1.0; u += 0.125) {
        const SegmentDerivatives d = evaluate_derivatives(s, u);
        CHECK_VEC3_NEAR(d.position, c[0] + u * (c[1] + u * (c[2] + u * c[3])), 1e-11);
        CHECK_VEC3_NEAR(d.d1, c[1] + u * (2.0 * c[2] + 3.0 * u * c[3]), 1e-11);
        CHECK_VEC3_NEAR(d.d2, 2.0 * c[2] + 6.0 * u * c[3], 1e-11);
        CHECK_VEC3_NEAR(d.d3, 6.0 * c[3], 1e-11);
        const double h = 1e-5;
        const glm::dvec3 fd = (evaluate(s, u + h) - evaluate(s, u - h)) / (2 * h);
        CHECK_VEC3_NEAR(d.d1, fd, 1e-6);
      }
    }
  }

  TEST_CASE("end tangents are 3 (p1 - p0) and 3 (p3 - p2)") {
    Random rng(23);
    const BezierSegment s = random_segment(rng);
    CHECK_VEC3_NEAR(evaluate_derivatives(s, 0.0).d1, 3.0 * (s.p[1] - s.p[0]), 1e-13);
    CHECK_VEC3_NEAR(evaluate_derivatives(s, 1.0).d1, 3.0 * (s.p[3] - s.p[2]), 1e-13);
  }

  TEST_CASE("de Casteljau split: both halves reproduce the original") {
    Random rng(24);
    for (int trial = 0; trial < 100; ++trial) {
      const BezierSegment s = random_segment(rng);
      const double at = uniform(rng, 0.05, 0.95);
      BezierSegment left, right;
      split(s, at, &left, &right);
      CHECK(left.p[3] == right.p[0]);
      CHECK(left.p[0] == s.p[0]);
      CHECK(right.p[3] == s.p[3]);
      for (double u = 0.0; u <= 1.0; u += 0.1) {
        CHECK_VEC3_NEAR(evaluate(left, u), evaluate(s, at * u), 1e-12 * 20);
        CHECK_VEC3_NEAR(evaluate(right, u), evaluate(s, at + (1 - at) * u), 1e-12 * 20);
      }
    }
  }

  TEST_CASE("split may write over its input") {
    Random rng(25);
    BezierSegment s = random_segment(rng);
    const BezierSegment original = s;
    BezierSegment right;
    split(s, 0.5, &s, &right);
    CHECK_VEC3_NEAR(evaluate(s, 1.0), evaluate(original, 0.5), 1e-13);
  }

  TEST_CASE("conversion to the power basis agrees with M_bezier") {
    Random rng(26);
    const BezierSegment s = random_segment(rng);
    const Geometry4 g = {s.p[0], s.p[1], s.p[2], s.p[3]};
    const Geometry4 power = apply(bezier_basis(), g);
    const auto c = to_power_basis(s);
    for (int k = 0; k < 4; ++k) CHECK_VEC3_NEAR(c[k], power[k], 1e-12);
  }

  TEST_CASE("degree-n evaluation, end tangents n (p1 - p0), and degree elevation") {
    Random rng(27);
    for (int n = 0; n <= 7; ++n) {
      std::vector<glm::dvec3> control;
      for (int i = 0; i <= n; ++i) control.push_back(random_point(rng, 10.0));
      CHECK_VEC3_NEAR(evaluate_bezier(control, 0.0), control.front(), 0.0);
      CHECK_VEC3_NEAR(evaluate_bezier(control, 1.0), control.back(), 1e-12);
      const double h = 1e-6;
      if (n >= 1) {
        CHECK_VEC3_NEAR(bezier_start_tangent(control), (double)n * (control[1] - control[0]), 0.0);
        const glm::dvec3 fd0 = (evaluate_bezier(control, h) - evaluate_bezier(control, 0.0)) / h;
        CHECK_VEC3_NEAR(bezier_start_tangent(control), fd0, 1e-3);
        const glm::dvec3 fd1 = (evaluate_bezier(control, 1.0) - evaluate_bezier(control, 1.0 - h)) / h;
        CHECK_VEC3_NEAR(bezier_end_tangent(control), fd1, 1e-3);
      }
      const std::vector<glm::dvec3> elevated = elevate_degree(control);
      REQUIRE(elevated.size() == control.size() + 1);
      for (double u = 0.0; u <= 1.0; u += 0.125)
        CHECK_VEC3_NEAR(evaluate_bezier(elevated, u), evaluate_bezier(control, u), 1e-12 * 10);
    }
    // A cubic through the general routine equals the cubic evaluator.
    const BezierSegment s = random_segment(rng);
    const std::vector<glm::dvec3> c(s.p.begin(), s.p.end());
    for (double u = 0.0; u <= 1.0; u += 0.25) CHECK_VEC3_NEAR(evaluate_bezier(c, u), evaluate(s, u), 1e-12);
  }
}
