// Precision far from the origin, measured: random paths of every curve kind translated by
// (o, -o, o/2) and sampled (1) in double through BakedPath::position, o = 1e5, 1e7, 1e9, and (2) in
// float through the batch evaluator (PowerBasisPath<float>), o = 1e3, 1e5, 1e7, against the same
// path evaluated in double. The README "Precision" table prints these numbers (MESSAGE lines).
//
// Bounds that follow from the arithmetic:
//  - double: translating rounds every input coordinate to within ulp(M) / 2 (M the largest
//    coordinate); the Bézier conversion combines the points with bounded weights and de Casteljau
//    takes convex combinations, so the sample moves by a few ulp(M): asserted <= 16 ulp(M).
//  - float: rounding c0 to float costs ulp_f(M) / 2, rounding the other coefficients and Horner's
//    three levels each eps_f S (S = |c1| + |c2| + |c3| of the worst coordinate), and the final
//    addition ulp_f(M) / 2: asserted <= ulp_f(M) + 8 eps_f S.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "degenerate_helpers.hpp"
#include "pathrail/path/batch_eval.hpp"
#include "random_paths.hpp"

using namespace pathrail;
using namespace hardening;

namespace {

const PathKind kCurveKinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                                PathKind::kLinear};

double ulp_double(double x) { return std::nextafter(std::fabs(x), HUGE_VAL) - std::fabs(x); }
double ulp_float(double x) {
  const float f = static_cast<float>(std::fabs(x));
  return static_cast<double>(std::nextafter(f, HUGE_VALF) - f);
}

double max_coordinate(const BakedPath& path) {
  double m = 0.0;
  for (const BezierSegment& s : path.segments())
    for (const glm::dvec3& p : s.p) m = std::max({m, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return m;
}

// S of the float bound: the largest over segments and coordinates of |c1| + |c2| + |c3|.
double coefficient_size(const PowerBasisPath<double>& pd) {
  double s = 0.0;
  for (const PowerSegment<double>& seg : pd.segments())
    for (int axis = 0; axis < 3; ++axis)
      s = std::max(s, std::fabs(seg.c[1][axis]) + std::fabs(seg.c[2][axis]) + std::fabs(seg.c[3][axis]));
  return s;
}

}  // namespace

TEST_SUITE("Precision") {
  TEST_CASE("double sampling error of paths translated by 1e5, 1e7, 1e9, 1e12 and 9.9e14 is a few ulps of the offset") {
    pathrail_test::Random rng(2718);
    for (double offset : {1e5, 1e7, 1e9, 1e12, 9.9e14}) {  // coordinates are bounded by 1e15 (raw_path.hpp)
      double worst = 0.0, worst_ulps = 0.0;
      for (PathKind kind : kCurveKinds) {
        for (int trial = 0; trial < pathrail_test::property_count(5); ++trial) {
          RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 8);
          const BakedPath near_origin = bake_ok(raw);
          const glm::dvec3 shift(offset, -offset, 0.5 * offset);
          for (glm::dvec3& p : raw.points) p += shift;
          const BakedPath far = bake_ok(raw);
          const double bound_ulp = ulp_double(max_coordinate(far));
          for (std::size_t i = 0; i < far.segment_count(); ++i)
            for (int k = 0; k <= 16; ++k) {
              const SegmentLocation at{i, k / 16.0};
              // far - shift is exact (Sterbenz: the two are within a factor 2 of each other).
              const double e = pathrail_test::max_abs_diff(far.position(at) - shift, near_origin.position(at));
              worst = std::max(worst, e);
              worst_ulps = std::max(worst_ulps, e / bound_ulp);
            }
        }
      }
      MESSAGE("double, offset ", offset, ": worst error ", worst, " = ", worst_ulps, " ulp(M); ulp(offset) = ", ulp_double(offset));
      CHECK(worst_ulps <= 16.0);
      CHECK(worst > 0.0);  // the offset does cost something (else the measurement measured nothing)
    }
  }

  TEST_CASE("float batch evaluator error at offsets 1e3, 1e5 and 1e7 is about one float ulp of the offset") {
    pathrail_test::Random rng(3141);
    const double eps_f = 0x1p-24;
    std::vector<float> u(33);
    for (std::size_t k = 0; k < u.size(); ++k) u[k] = static_cast<float>(k) / 32.0f;
    for (double offset : {1e3, 1e5, 1e7}) {
      double worst = 0.0, worst_ratio = 0.0, worst_ulps = 0.0;
      for (PathKind kind : kCurveKinds) {
        for (int trial = 0; trial < pathrail_test::property_count(5); ++trial) {
          RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 8);
          const glm::dvec3 shift(offset, -offset, 0.5 * offset);
          for (glm::dvec3& p : raw.points) p += shift;
          const BakedPath far = bake_ok(raw);
          const PowerBasisPath<float> pf(far);
          const PowerBasisPath<double> pd(far);
          const double M = max_coordinate(far);
          const double bound = ulp_float(M) + 8.0 * eps_f * coefficient_size(pd);
          std::vector<float> x(u.size()), y(u.size()), z(u.size());
          for (std::size_t i = 0; i < far.segment_count(); ++i) {
            pf.evaluate(i, u.data(), u.size(), x.data(), y.data(), z.data());
            for (std::size_t k = 0; k < u.size(); ++k) {
              const glm::dvec3 exact = far.position({i, static_cast<double>(u[k])});
              const double e = pathrail_test::max_abs_diff(glm::dvec3(x[k], y[k], z[k]), exact);
              worst = std::max(worst, e);
              worst_ratio = std::max(worst_ratio, e / bound);
              worst_ulps = std::max(worst_ulps, e / ulp_float(offset));
            }
          }
        }
      }
      MESSAGE("float batch, offset ", offset, ": worst error ", worst, " = ", worst_ulps, " float ulp(offset) = ",
              ulp_float(offset), "; ", worst_ratio, " of the bound");
      CHECK(worst_ratio <= 1.0);
      CHECK(worst > 0.0);
    }
  }
}
