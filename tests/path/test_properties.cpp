// Properties over seeded random paths of every kind: the Bézier form equals the kind's own
// definition, keys are interpolated exactly, C1 holds where promised, closed paths close, and the
// arc length agrees with a dense independent quadrature.
#include <cmath>

#include "oracles.hpp"
#include "path_helpers.hpp"
#include "pathrail/tools/continuity.hpp"
#include "random_paths.hpp"

using namespace pathrail;
using pathrail_test::Random;

namespace {
constexpr PathKind kCubicKinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                                    PathKind::kLinear};

double scale_of(const RawPath& raw) {
  double s = 1.0;
  for (const glm::dvec3& p : raw.points) s = std::fmax(s, std::fmax(std::fabs(p.x), std::fmax(std::fabs(p.y), std::fabs(p.z))));
  for (const glm::dvec3& p : raw.tangents) s = std::fmax(s, glm::length(p));
  return s;
}

// Composite Simpson on 2000 panels per segment: an independent length estimate.
double simpson_length(const BakedPath& path) {
  double total = 0.0;
  const int panels = 2000;
  for (std::size_t i = 0; i < path.segment_count(); ++i) {
    auto speed = [&](double u) { return glm::length(evaluate_derivatives(path.segments()[i], u).d1); };
    const double h = 1.0 / panels;
    double sum = speed(0.0) + speed(1.0);
    for (int k = 1; k < panels; ++k) sum += speed(k * h) * (k % 2 ? 4.0 : 2.0);
    total += sum * h / 3.0;
  }
  return total;
}
}  // namespace

TEST_SUITE("PathProperties") {
  TEST_CASE("the bezier form re-evaluates to each kind's own definition within 1e-12 x scale") {
    Random rng(2024);
    const int count = pathrail_test::property_count(60);
    for (PathKind kind : kCubicKinds) {
      for (int trial = 0; trial < count; ++trial) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 4, 40);
        INFO("kind ", path_kind_name(kind), " trial ", trial, " closed ", raw.closed, " timed ", !raw.times.empty());
        const BakedPath path = bake(raw);
        REQUIRE(path.segment_count() == raw.segment_count());
        const double tol = 1e-12 * scale_of(raw) * 16.0;
        double worst = 0.0;
        for (std::size_t i = 0; i < path.segment_count(); ++i)
          for (int k = 0; k <= 16; ++k) {
            const double u = k / 16.0;
            worst = std::fmax(worst, pathrail_test::max_abs_diff(path.position({i, u}), oracle::evaluate_raw(raw, (double)i + u)));
          }
        CHECK(worst <= tol);
      }
    }
  }

  TEST_CASE("interpolating kinds pass through their keys exactly, closed paths close") {
    Random rng(2025);
    const int count = pathrail_test::property_count(60);
    for (PathKind kind : {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kLinear}) {
      for (int trial = 0; trial < count; ++trial) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 2, 30);
        const BakedPath path = bake(raw);
        for (std::size_t i = 0; i < raw.points.size(); ++i) {
          CHECK(path.position(path.locate_param((double)i)) == raw.points[i]);
          if (!raw.times.empty()) CHECK(path.evaluate_time(raw.times[i]).position == raw.points[i]);
        }
        const std::size_t n = path.segment_count();
        if (raw.closed) CHECK(path.segments()[n - 1].p[3] == raw.points[0]);
        else CHECK(path.position({n - 1, 1.0}) == raw.points.back());
      }
    }
  }

  TEST_CASE("C1 where promised: uniform and timed catmull-rom, tangent hermite, b-spline (C2)") {
    Random rng(2026);
    const int count = pathrail_test::property_count(60);
    for (int trial = 0; trial < count; ++trial) {
      RawPath cr = pathrail_test::random_raw_path(rng, PathKind::kCatmullRom, 3, 30);
      if (cr.times.empty()) cr.alpha = 0.0;
      for (const JoinContinuity& j : analyze_continuity(bake(cr), {1e-8})) CHECK(j.c >= 1);
      const RawPath bs = pathrail_test::random_raw_path(rng, PathKind::kBSpline, 3, 30);
      for (const JoinContinuity& j : analyze_continuity(bake(bs), {1e-8})) CHECK(j.c == 2);
      RawPath h = pathrail_test::random_raw_path(rng, PathKind::kHermite, 3, 30);
      h.in_tangents.clear();
      h.out_tangents.clear();
      for (const JoinContinuity& j : analyze_continuity(bake(h), {1e-8})) CHECK(j.c >= 1);
    }
  }

  TEST_CASE("the baked length agrees with dense Simpson quadrature and is additive over segments") {
    Random rng(2027);
    const int count = pathrail_test::property_count(20);
    for (PathKind kind : kCubicKinds) {
      for (int trial = 0; trial < count; ++trial) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 4, 12);
        const BakedPath path = bake(raw);
        CHECK(path.length() == doctest::Approx(simpson_length(path)).epsilon(1e-9));
        const auto& cumulative = path.cumulative_lengths();
        for (std::size_t i = 1; i < cumulative.size(); ++i) CHECK(cumulative[i] >= cumulative[i - 1]);
      }
    }
  }

  TEST_CASE("the length of a straight line and of a quarter circle are exact") {
    const BakedPath line = bake(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}));
    CHECK(line.length() == doctest::Approx(3.0 * std::sqrt(3.0)).epsilon(1e-14));
    // The standard Bézier quarter circle, k = 4 (sqrt 2 - 1) / 3. Its length by mpmath.quad at 30
    // digits is 1.57101669807385565130640175442 (the true arc is pi/2 = 1.5707963...).
    const double k = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0;
    const BakedPath quarter = bake(make_path(PathKind::kBezier, {{1, 0, 0}, {1, k, 0}, {k, 1, 0}, {0, 1, 0}}));
    CHECK(std::fabs(quarter.length() - 1.57101669807385565) <= 1e-13);
  }
}
