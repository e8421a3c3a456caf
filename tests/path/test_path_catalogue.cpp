// The C++ API rows of docs/bad-input.md that test_validate.cpp does not already cover: the
// dimensions rule, a closed centripetal path returning to its first point, coordinates so large
// that lengths overflow, and the arc-length table's size limit (ArcLengthOptions::max_table_entries)
// at its value and one over. PATHRAIL_PRINT_ERRORS=1 prints every error seen
// ("code | location | message"), which is where the catalogue's messages come from.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "path_helpers.hpp"
#include "pathrail/path/arc_length.hpp"
#include "random_paths.hpp"

using namespace pathrail;

namespace {

void print_error(const Status& s) {
  if (std::getenv("PATHRAIL_PRINT_ERRORS"))
    std::fprintf(stderr, "%s | %s | %s\n", error_code_name(s.code()), s.location().c_str(), s.message().c_str());
}

Status expect_build_error(const RawPath& raw, ErrorCode code, const std::string& location, const BuildOptions& options = {}) {
  const Result<BakedPath> built = build_path(raw, options);
  INFO(built.status().to_string());
  REQUIRE_FALSE(built.ok());
  print_error(built.status());
  CHECK(error_code_name(built.status().code()) == std::string(error_code_name(code)));
  CHECK(built.status().location() == location);
  return built.status();
}

// A path whose table needs many sub-intervals: uniform Catmull-Rom through scattered points has
// near-cusps, where the speed varies fast.
RawPath scattered(std::size_t points, std::uint64_t seed) {
  pathrail_test::Random rng(seed);
  RawPath raw;
  raw.name = "scattered";
  raw.kind = PathKind::kCatmullRom;
  raw.alpha = 0.0;
  for (std::size_t i = 0; i < points; ++i) raw.points.push_back(pathrail_test::random_point(rng, 10.0));
  return raw;
}

}  // namespace

TEST_SUITE("PathCatalogue") {
  TEST_CASE("dimensions other than 2 or 3 are kOutOfRange at points") {
    for (int dimensions : {0, 1, 4, -3}) {
      RawPath raw = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}});
      raw.dimensions = dimensions;
      CHECK(raw.validate().code() == ErrorCode::kOutOfRange);
      (void)expect_build_error(raw, ErrorCode::kOutOfRange, "points");
    }
  }

  TEST_CASE("a closed centripetal path whose last point is its first is kRepeatedPoint at the last index") {
    RawPath raw = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}}, true);
    const Status s = expect_build_error(raw, ErrorCode::kRepeatedPoint, "points/3");
    CHECK(s.message().find("repeats point 0") != std::string::npos);
    raw.alpha = 0.0;  // uniform knots take it
    CHECK(build_path(raw).ok());
  }

  TEST_CASE("coordinates so large that the length overflows are kOutOfRange at the segment, never a NaN") {
    // 1e200 apart: control points finite, speeds (sums of squares) infinite.
    for (PathKind kind : {PathKind::kCatmullRom, PathKind::kLinear, PathKind::kBSpline, PathKind::kHermite}) {
      INFO(path_kind_name(kind));
      const RawPath raw = make_path(kind, {{0, 0, 0}, {1e200, 0, 0}, {1e200, 1e200, 0}});
      const Status s = expect_build_error(raw, ErrorCode::kOutOfRange, "points/0");
      CHECK(s.message().find("overflows a double") != std::string::npos);
    }
    // Near DBL_MAX the control points themselves overflow: (b - a) / 3 with b - a infinite.
    const double max = std::numeric_limits<double>::max();
    const Status s = expect_build_error(make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {-max, 0, 0}, {max, 0, 0}}),
                                        ErrorCode::kOutOfRange, "points/2");
    CHECK(s.message().find("the length of segment 2") == 0);  // its control points are finite, its speed is not
    const Status inf = expect_build_error(make_path(PathKind::kLinear, {{-max, 0, 0}, {max, 0, 0}}), ErrorCode::kOutOfRange,
                                          "points/0");
    CHECK(inf.message().find("segment 0 overflows a double while baking") == 0);
    // Huge tension scales the tangents out of range too.
    RawPath tense = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1e10, 0, 0}, {2e10, 1e10, 0}});
    tense.tension = 1e300;
    (void)expect_build_error(tense, ErrorCode::kOutOfRange, "points/0");
    // Large but representable paths still build, with a finite length equal to the closed form.
    const BakedPath big = bake(make_path(PathKind::kLinear, {{-1e150, 0, 0}, {1e150, 0, 0}}));
    CHECK(big.length() == doctest::Approx(2e150).epsilon(1e-12));
  }

  TEST_CASE("tangents per second over a denormal time step overflow: kOutOfRange at the segment, no NaN") {
    RawPath raw = make_path(PathKind::kCatmullRom, {{0, 0, 0}, {1e15, 0, 0}, {1e15, 1e15, 0}});
    raw.alpha_given = false;
    raw.times = {0.0, 5e-324, 1e-323};
    const Status s = expect_build_error(raw, ErrorCode::kOutOfRange, "points/0");
    CHECK(s.message().find("overflows") != std::string::npos);
  }

  TEST_CASE("a time step too small for the points is kOutOfRange at its end key, a step path's is fine") {
    // Found by fuzz_builder_numerics: d3 * k^3 with k = 1 / dt overflows (or 0 * inf = NaN).
    RawPath line = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}});
    line.times = {0.0, 1e-200, 1.0};
    const Status s = expect_build_error(line, ErrorCode::kOutOfRange, "times/1");
    CHECK(s.message().find("derivatives per second overflow") != std::string::npos);
    line.times = {0.0, 1e-90, 1.0};  // small but every derivative stays finite
    const BakedPath ok = bake(line);
    const PathPoint p = ok.evaluate_time(0.5e-90);
    CHECK(p.d1.x == doctest::Approx(1e90).epsilon(1e-9));
    CHECK(std::isfinite(p.d2.x + p.d2.y + p.d3.x + p.d3.y));
    // A step path's derivatives are zero, whatever the time step: 0, not 0 * inf = NaN.
    RawPath step = make_path(PathKind::kStep, {{-3, 1e300, -1e300}, {-1e300, -1e300, -1e300}, {1, 1, 1}});
    step.times = {0.0, 7.9e-323, 0.0625};
    const BakedPath held = bake(step);
    for (double t : {0.0, 4e-323, 0.01, -1.0}) {
      const PathPoint q = held.evaluate_time(t);
      CHECK(q.d1 == glm::dvec3(0.0));
      CHECK(q.d2 == glm::dvec3(0.0));
      CHECK(q.d3 == glm::dvec3(0.0));
    }
  }

  TEST_CASE("tiny coordinates still give unit tangents (found by fuzz_builder_numerics)") {
    // Squares of 1e-162 underflow; the norm is then taken of the scaled vector.
    for (double scale : {1e-150, 1e-162, 1e-200, 1e-300}) {
      CAPTURE(scale);
      const BakedPath path = bake(make_path(PathKind::kBSpline, {{0, 0, 0}, {scale, 0, 0}, {2 * scale, scale, 0}}));
      for (double f : {0.0, 0.3, 0.7, 1.0}) {
        const PathPoint p = path.evaluate_distance(f * path.length());
        const double length = glm::length(p.d1 / std::fmax(std::fabs(p.d1.x), std::fabs(p.d1.y)));
        CHECK(std::fabs(p.d1.x * p.d1.x + p.d1.y * p.d1.y + p.d1.z * p.d1.z - 1.0) < 1e-12);
        CHECK(std::isfinite(length));
      }
    }
  }

  TEST_CASE("arc-length table size: at max_table_entries it is built unchanged, one over is kLimitExceeded") {
    const int n = pathrail_test::property_count(40);
    pathrail_test::Random rng(8128);
    for (int trial = 0; trial < n; ++trial) {
      const RawPath raw = scattered(3 + static_cast<std::size_t>(rng() % 30), 1000 + static_cast<std::uint64_t>(trial));
      const BakedPath reference = bake(raw);
      const ArcLengthTable& table = reference.arc_length_table();
      const std::size_t entries = table.subinterval_count();
      REQUIRE(entries >= reference.segment_count());
      CHECK_FALSE(table.limit_exceeded());

      BuildOptions at_limit;
      at_limit.arc_length.max_table_entries = entries;
      const Result<BakedPath> same = build_path(raw, at_limit);
      REQUIRE(same.ok());
      CHECK(same->arc_length_table().subinterval_count() == entries);
      CHECK(same->length() == reference.length());
      CHECK(same->arc_length_table().knot_distances() == table.knot_distances());
      for (int k = 0; k <= 16; ++k) {
        const double d = reference.length() * k / 16.0;
        std::size_t sa = 0, sb = 0;
        double ua = 0, ub = 0;
        table.locate(d, &sa, &ua);
        same->arc_length_table().locate(d, &sb, &ub);
        CHECK(sa == sb);
        CHECK(ua == ub);
      }

      BuildOptions over;
      over.arc_length.max_table_entries = entries - 1;
      const Status s = expect_build_error(raw, ErrorCode::kLimitExceeded, "", over);
      CHECK(s.message().find("path \"scattered\"") == 0);
      CHECK(s.message().find("more than " + std::to_string(entries - 1)) != std::string::npos);

      const Result<ArcLengthTable> direct = ArcLengthTable::build(reference.segments().to_vector(), over.arc_length);
      CHECK(direct.status().code() == ErrorCode::kLimitExceeded);
      const ArcLengthTable refused(reference.segments().to_vector(), over.arc_length);  // the constructor: empty, flagged
      CHECK(refused.limit_exceeded());
      CHECK(refused.length() == 0.0);
      std::size_t segment = 7;
      double u = 7.0;
      refused.locate(1.0, &segment, &u);
      CHECK(segment == 0);
      CHECK(u == 0.0);
    }
  }

  TEST_CASE("arc-length table size: more segments than entries is refused before building") {
    RawPath raw = make_path(PathKind::kLinear, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    BuildOptions options;
    options.arc_length.max_table_entries = 3;  // a straight segment takes one entry
    CHECK(bake(raw).arc_length_table().subinterval_count() == 3);
    CHECK(build_path(raw, options).ok());
    options.arc_length.max_table_entries = 2;
    const Status s = expect_build_error(raw, ErrorCode::kLimitExceeded, "", options);
    CHECK(s.message().find("at least 3, one per segment") != std::string::npos);
    options.arc_length.max_table_entries = 0;
    (void)expect_build_error(raw, ErrorCode::kLimitExceeded, "", options);
  }

  TEST_CASE("the default table limit leaves every random path of the property suite alone") {
    const int n = pathrail_test::property_count(200);
    pathrail_test::Random rng(31337);
    CHECK(ArcLengthOptions{}.max_table_entries == std::size_t{1} << 22);
    for (int i = 0; i < n; ++i) {
      const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier,
                                PathKind::kBSpline, PathKind::kLinear, PathKind::kStep};
      const RawPath raw = pathrail_test::random_raw_path(rng, kinds[i % 6], 3, 12);
      const Result<BakedPath> built = build_path(raw);
      INFO(built.status().to_string());
      REQUIRE(built.ok());
      CHECK_FALSE(built->arc_length_table().limit_exceeded());
    }
  }
}
