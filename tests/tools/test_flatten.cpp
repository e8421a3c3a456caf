// Adaptive flattening: the polyline is within the tolerance of the curve both ways (measured by
// dense sampling on seeded random curves), it needs fewer vertices than uniform sampling where
// the curve has straight parts, and degenerate input never hangs or makes NaN.
#include <cmath>
#include <vector>

#include "drawing_helpers.hpp"
#include "pathrail/tools/flatten.hpp"
#include "pathrail/path/path_builder.hpp"

using namespace pathrail;
using pathrail_test::Random;
using drawing_test::distance_to_segment;

namespace {
// The true two-way deviation between one segment and a polyline that approximates it, piece by
// piece: each polyline edge [a, b] covers the curve for u in [ua, ub]. Dense samples of the curve
// piece are measured against the edge, and samples of the edge against a dense sampling of the
// curve piece (whose own chord error is below `dense_error`).
struct Deviation {
  double curve_to_line = 0.0;
  double line_to_curve = 0.0;
};

Deviation deviation(const BezierSegment& s, const std::vector<glm::dvec3>& pts, const std::vector<double>& us) {
  Deviation d;
  glm::dvec3 a = s.p[0];
  double ua = 0.0;
  for (std::size_t e = 0; e < pts.size(); ++e) {
    const glm::dvec3 b = pts[e];
    const double ub = us[e];
    // 128 chords per piece: their own sagitta is below 1e-4 of the piece's deviation.
    const int samples = 128;
    std::vector<glm::dvec3> curve(samples + 1);
    for (int k = 0; k <= samples; ++k) {
      curve[k] = evaluate(s, ua + (ub - ua) * k / samples);
      d.curve_to_line = std::fmax(d.curve_to_line, distance_to_segment(curve[k], a, b));
    }
    for (int k = 0; k <= 16; ++k) {
      const glm::dvec3 q = glm::mix(a, b, k / 16.0);
      double best = INFINITY;
      for (int j = 0; j < samples; ++j) best = std::fmin(best, distance_to_segment(q, curve[j], curve[j + 1]));
      d.line_to_curve = std::fmax(d.line_to_curve, best);
    }
    a = b;
    ua = ub;
  }
  return d;
}

// Smallest uniform step count whose polyline is within tol of the segment (measured): the fairest
// uniform baseline.
std::size_t minimal_uniform_steps(const BezierSegment& s, double tol) {
  for (std::size_t n = 1;; ++n) {
    std::vector<glm::dvec3> pts;
    std::vector<double> us;
    for (std::size_t k = 1; k <= n; ++k) {
      us.push_back(static_cast<double>(k) / static_cast<double>(n));
      pts.push_back(evaluate(s, us.back()));
    }
    const Deviation d = deviation(s, pts, us);
    if (std::fmax(d.curve_to_line, d.line_to_curve) <= tol || n > 4096) return n;
  }
}

BakedPath bake(const RawPath& raw) {
  Result<BakedPath> built = build_path(raw);
  REQUIRE(built.ok());
  return std::move(built).value();
}
}  // namespace

TEST_SUITE("Flatten") {
  TEST_CASE("the adaptive polyline is within the tolerance of the curve both ways on seeded random curves") {
    Random rng(6002);
    const int count = pathrail_test::property_count(300);
    std::size_t adaptive_total = 0, bound_total = 0;
    for (int trial = 0; trial < count; ++trial) {
      const double extent = std::pow(10.0, pathrail_test::uniform(rng, -1.0, 2.0));
      const BezierSegment s = drawing_test::random_segment(rng, extent);
      FlattenOptions o;
      o.tolerance = extent * std::pow(10.0, pathrail_test::uniform(rng, -4.0, -1.0));
      if (trial % 5 == 0) o.max_segment_length = extent * pathrail_test::uniform(rng, 0.05, 1.0);
      std::vector<glm::dvec3> pts;
      std::vector<double> us;
      REQUIRE(flatten_segment(s, o, &pts, &us));
      REQUIRE(pts.size() == us.size());
      REQUIRE(!pts.empty());
      CHECK(pts.back() == s.p[3]);
      CHECK(us.back() == 1.0);
      const Deviation d = deviation(s, pts, us);
      INFO("trial ", trial, " tolerance ", o.tolerance, " pieces ", pts.size());
      CHECK(d.curve_to_line <= o.tolerance * (1.0 + 1e-9));
      CHECK(d.line_to_curve <= o.tolerance * (1.0 + 1e-4) + 1e-12 * extent);
      if (o.max_segment_length > 0.0) {
        glm::dvec3 a = s.p[0];
        for (const glm::dvec3& b : pts) {
          CHECK(glm::length(b - a) <= o.max_segment_length * (1.0 + 1e-12));
          a = b;
        }
      } else {
        adaptive_total += pts.size();
        bound_total += uniform_steps_for_tolerance(s, o.tolerance);
      }
    }
    MESSAGE("random curves: adaptive ", adaptive_total, " pieces, uniform (a-priori bound) ", bound_total);
    CHECK(adaptive_total < bound_total);
  }

  TEST_CASE("flatten_path honors the tolerance on random paths of every kind and closes closed paths") {
    Random rng(6003);
    const int count = pathrail_test::property_count(20);
    for (PathKind kind : {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline, PathKind::kLinear}) {
      for (int trial = 0; trial < count; ++trial) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 8);
        const BakedPath path = bake(raw);
        FlattenOptions o;
        o.tolerance = 0.01;
        Result<Polyline> line = flatten_path(path, o);
        REQUIRE(line.ok());
        const Polyline& poly = line.value();
        REQUIRE(poly.points.size() == poly.params.size());
        CHECK(poly.rules_met);
        CHECK(poly.points.front() == path.start_point());
        CHECK(poly.points.back() == path.segments().back().p[3]);
        // Split the polyline back per segment and measure.
        std::size_t v = 1;
        for (std::size_t i = 0; i < path.segment_count(); ++i) {
          std::vector<glm::dvec3> pts;
          std::vector<double> us;
          while (v < poly.points.size() && poly.params[v] <= static_cast<double>(i + 1)) {
            pts.push_back(poly.points[v]);
            us.push_back(poly.params[v] - static_cast<double>(i));
            ++v;
          }
          REQUIRE(!pts.empty());
          const Deviation d = deviation(path.segments()[i], pts, us);
          INFO("kind ", path_kind_name(kind), " trial ", trial, " segment ", i);
          CHECK(d.curve_to_line <= o.tolerance * (1.0 + 1e-9));
          CHECK(d.line_to_curve <= o.tolerance * (1.0 + 1e-4));
        }
        CHECK(v == poly.points.size());
      }
    }
  }

  TEST_CASE("adaptive flattening needs fewer vertices than uniform sampling on a curve with straight parts") {
    // A long straight run, then a tight hairpin, then straight again.
    RawPath raw;
    raw.name = "hairpin";
    raw.kind = PathKind::kBezier;
    raw.points = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}, {34, 0, 0}, {34, 3, 0}, {30, 3, 0},
                  {20, 3, 0}, {10, 3, 0}, {0, 3, 0}};
    const BakedPath path = bake(raw);
    const double tol = 0.001;
    FlattenOptions o;
    o.tolerance = tol;
    const std::size_t adaptive = flatten_path(path, o).value().points.size() - 1;
    std::size_t minimal = 0, bound = 0;
    for (const BezierSegment& s : path.segments()) {
      minimal += minimal_uniform_steps(s, tol);
      bound += uniform_steps_for_tolerance(s, tol);
    }
    // Uniform sampling with one step count for the whole path (the usual way to draw it).
    std::size_t per_segment = 0;
    for (const BezierSegment& s : path.segments()) per_segment = std::max(per_segment, minimal_uniform_steps(s, tol));
    MESSAGE("hairpin at tolerance ", tol, ": adaptive ", adaptive, " edges; uniform per segment, measured minimum ", minimal,
            ", a-priori bound ", bound, "; one step count for all segments ", per_segment * path.segment_count());

    CHECK(adaptive < bound);
    CHECK(adaptive * 2 < per_segment * path.segment_count());
  }

  TEST_CASE("adaptive beats even the best uniform count per segment where segments are straight in part") {
    // A centripetal Catmull-Rom street corner: long, nearly straight runs ending in tight bends.
    RawPath raw;
    raw.name = "corner";
    raw.kind = PathKind::kCatmullRom;
    raw.points = {{0, 0, 0}, {20, 0, 0}, {21, 1, 0}, {21, 21, 0}, {22, 22, 0}, {42, 22, 0}};
    const BakedPath path = bake(raw);
    const double tol = 0.001;
    FlattenOptions o;
    o.tolerance = tol;
    const std::size_t adaptive = flatten_path(path, o).value().points.size() - 1;
    std::size_t minimal = 0, bound = 0;
    for (const BezierSegment& s : path.segments()) {
      minimal += minimal_uniform_steps(s, tol);
      bound += uniform_steps_for_tolerance(s, tol);
    }
    MESSAGE("street corner at tolerance ", tol, ": adaptive ", adaptive, " edges; uniform per segment, measured minimum ",
            minimal, ", a-priori bound ", bound);
    CHECK(adaptive < minimal);
    CHECK(adaptive < bound);
  }

  TEST_CASE("degenerate segments stop at once and never make NaN, huge ones end at the depth cap") {
    FlattenOptions o;
    o.tolerance = 1e-6;
    const glm::dvec3 p(1, 2, 3);
    std::vector<glm::dvec3> pts;
    CHECK(flatten_segment(BezierSegment{{p, p, p, p}}, o, &pts));
    REQUIRE(pts.size() == 1);
    CHECK(pts[0] == p);
    CHECK(flatness(BezierSegment{{p, p, p, p}}) == 0.0);
    // A loop back onto its start (zero-length chord).
    pts.clear();
    CHECK(flatten_segment(BezierSegment{{p, p + glm::dvec3(1, 0, 0), p + glm::dvec3(1, 1, 0), p}}, o, &pts));
    for (const glm::dvec3& q : pts) CHECK(std::isfinite(q.x + q.y + q.z));
    // Overflowing coordinates: flatness is infinite, so the depth cap ends it.
    pts.clear();
    o.max_depth = 6;
    const BezierSegment huge = {{glm::dvec3(-1e308), glm::dvec3(1e308, -1e308, 0), glm::dvec3(-1e308, 1e308, 0), glm::dvec3(1e308)}};
    CHECK_FALSE(flatten_segment(huge, o, &pts));
    CHECK(pts.size() <= 64);
    CHECK(pts.back() == huge.p[3]);
  }

  TEST_CASE("invalid options and step paths are rejected with a clear status") {
    const BakedPath line = bake([] {
      RawPath r;
      r.name = "l";
      r.kind = PathKind::kLinear;
      r.points = {{0, 0, 0}, {1, 0, 0}};
      return r;
    }());
    FlattenOptions o;
    o.tolerance = 0.0;
    CHECK(flatten_path(line, o).status().code() == ErrorCode::kOutOfRange);
    o.tolerance = NAN;
    CHECK(flatten_path(line, o).status().location() == "tolerance");
    o.tolerance = 0.1;
    o.max_depth = 41;
    CHECK(flatten_path(line, o).status().location() == "max_depth");
    o.max_depth = 20;
    o.max_segment_length = -1.0;
    CHECK(flatten_path(line, o).status().location() == "max_segment_length");
    RawPath step;
    step.name = "s";
    step.kind = PathKind::kStep;
    step.points = {{0, 0, 0}, {1, 0, 0}};
    const BakedPath stepped = bake(step);
    const Status st = flatten_path(stepped, FlattenOptions{}).status();
    CHECK(st.code() == ErrorCode::kUnsupported);
    CHECK(st.message().find("step path") != std::string::npos);
    CHECK(flatten_path_uniform(stepped, 0.1).status().code() == ErrorCode::kUnsupported);
    CHECK(flatten_path_uniform(line, 0.0).status().code() == ErrorCode::kOutOfRange);
    // A straight line is one edge.
    CHECK(flatten_path(line, FlattenOptions{}).value().points.size() == 2);
  }
}
