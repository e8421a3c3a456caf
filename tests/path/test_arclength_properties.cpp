// Properties of the distance map over seeded random paths of every kind, including scattered
// points where uniform Catmull-Rom has near-cusps: accuracy against an independent quadrature,
// spacing of constant-speed frames, monotonicity, round trips.
#include <cmath>

#include "path_helpers.hpp"
#include "random_paths.hpp"

using namespace pathrail;
using pathrail_test::Random;

namespace {

struct Stats {
  double position_error = 0.0;  // max |true distance - requested|, relative to the length
  double spacing_error = 0.0;   // max |true step / requested step - 1|
  double round_trip = 0.0;      // max |distance_of(locate(d)) - d|, relative to the length
  bool monotone = true;
};

bool before(SegmentLocation a, SegmentLocation b) { return a.segment < b.segment || (a.segment == b.segment && a.u <= b.u); }

// True arc length from a to b (a before b), by the test's Gauss-Kronrod oracle.
double true_step(const BakedPath& path, SegmentLocation a, SegmentLocation b, double tol) {
  const auto& s = path.segments();
  if (a.segment == b.segment) return pathrail_fixtures::gk_length(s[a.segment], a.u, b.u, tol);
  double d = pathrail_fixtures::gk_length(s[a.segment], a.u, 1.0, tol);
  for (std::size_t i = a.segment + 1; i < b.segment; ++i) d += pathrail_fixtures::gk_length(s[i], 0.0, 1.0, tol);
  return d + pathrail_fixtures::gk_length(s[b.segment], 0.0, b.u, tol);
}

Stats measure(const BakedPath& path, int samples) {
  Stats st;
  const double L = path.length();
  const double tol = 1e-14 * std::fmax(L, 1e-300);
  SegmentLocation previous = path.locate_distance(0.0);
  double travelled = 0.0;
  const double step = L / samples;
  const int last = path.closed() ? samples - 1 : samples;  // on a closed path L wraps to 0
  for (int k = 1; k <= last; ++k) {
    const double d = k == samples ? L : step * k;
    const SegmentLocation at = path.locate_distance(d);
    if (!before(previous, at)) {
      st.monotone = false;
      previous = at;
      continue;
    }
    const double ds = true_step(path, previous, at, tol);
    travelled += ds;
    st.position_error = std::fmax(st.position_error, std::fabs(travelled - d) / L);
    st.spacing_error = std::fmax(st.spacing_error, std::fabs(ds / (d - step * (k - 1)) - 1.0));
    st.round_trip = std::fmax(st.round_trip, std::fabs(path.distance_of(at) - d) / L);
    previous = at;
  }
  return st;
}

void check_path(const RawPath& raw, double tolerance, int samples, double* worst_spacing) {
  BuildOptions options;
  options.arc_length.tolerance = tolerance;
  const BakedPath path = bake(raw, options);
  if (!(path.length() > 0.0)) return;
  const Stats st = measure(path, samples);
  const double achieved = path.arc_length_table().max_speed_error();
  // Where the depth cap bound (near a cusp), the achieved error is reported instead of the tolerance.
  const double bound = achieved <= 0.5 * tolerance ? tolerance : 2.0 * achieved;
  INFO("kind ", std::string(path_kind_name(raw.kind)), " alpha ", raw.alpha, " closed ", raw.closed, " segments ",
       path.segment_count(), " achieved ", achieved);
  CHECK(st.monotone);
  CHECK(st.spacing_error <= bound);
  CHECK(st.position_error <= bound);
  CHECK(st.round_trip <= bound);
  *worst_spacing = std::fmax(*worst_spacing, st.spacing_error);
}

}  // namespace

TEST_SUITE("ArcLengthProperties") {
  TEST_CASE("random paths of every kind: true distance, frame spacing, monotone inverse, round trip") {
    Random rng(3001);
    const int count = pathrail_test::property_count(40);
    for (PathKind kind : {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline, PathKind::kLinear}) {
      double worst = 0.0;
      for (int trial = 0; trial < count; ++trial) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 4, 30);
        check_path(raw, 1e-6, 300, &worst);
      }
      MESSAGE(std::string(path_kind_name(kind)), ": worst spacing error ", worst, " at tolerance 1e-6");
    }
  }

  TEST_CASE("scattered points with uniform catmull-rom (near-cusps) stay within the reported error") {
    Random rng(3002);
    const int count = pathrail_test::property_count(20);
    double worst = 0.0;
    for (int trial = 0; trial < count; ++trial) {
      RawPath raw;
      raw.kind = PathKind::kCatmullRom;
      raw.alpha = 0.0;
      for (int i = 0; i < 40; ++i) raw.points.push_back(pathrail_test::random_point(rng, 50.0));
      check_path(raw, 1e-6, 2000, &worst);
    }
    MESSAGE("scattered uniform catmull-rom: worst spacing error ", worst);
  }

  TEST_CASE("tolerance 1e-9 is met on smooth rails") {
    Random rng(3003);
    const int count = pathrail_test::property_count(10);
    double worst = 0.0;
    for (int trial = 0; trial < count; ++trial) {
      RawPath raw;
      raw.kind = PathKind::kCatmullRom;
      glm::dvec3 p(0.0), heading(1, 0, 0);
      for (int i = 0; i < 20; ++i) {
        raw.points.push_back(p);
        const double turn = pathrail_test::uniform(rng, -0.6, 0.6);
        heading = glm::dvec3(std::cos(turn) * heading.x - std::sin(turn) * heading.z, pathrail_test::uniform(rng, -0.2, 0.2),
                             std::sin(turn) * heading.x + std::cos(turn) * heading.z);
        heading = glm::normalize(heading);
        p += heading * pathrail_test::uniform(rng, 5.0, 15.0);
      }
      check_path(raw, 1e-9, 1000, &worst);
    }
    MESSAGE("smooth walk rails at tolerance 1e-9: worst spacing error ", worst);
    CHECK(worst <= 1e-9);
  }
}
