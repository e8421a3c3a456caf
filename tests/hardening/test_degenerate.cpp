// Degenerate geometry : all points equal (open, and a zero-length closed loop), repeated
// neighbours, collinear points with `up` along the line, queries at denormals, -0.0, the ends'
// neighbours and huge values, for every kind where the input is legal: path queries, rails in every
// orientation mode, project(), markers, flatten and subdivision never give NaN or hang, and stay
// inside bounds that follow from the input (the control points' box, [0, L], unit quaternions).
#include <algorithm>
#include <limits>

#include "degenerate_helpers.hpp"
#include "hardening_fixture.hpp"
#include "pathrail/path/batch_eval.hpp"
#include "pathrail/tools/flatten.hpp"
#include "pathrail/rail/markers.hpp"
#include "pathrail/motion/nearest_point.hpp"
#include "pathrail/tools/subdivision_curve.hpp"
#include "random_paths.hpp"

using namespace pathrail;
using namespace hardening;

namespace {

// A path of `kind` through `points` as given (bezier: the points are the control points).
RawPath path_of(PathKind kind, std::vector<glm::dvec3> points, bool closed) {
  RawPath raw;
  raw.name = "path";
  raw.kind = kind;
  raw.closed = closed;
  raw.points = std::move(points);
  if (kind == PathKind::kCatmullRom) {
    raw.alpha = 0.0;  // repeated points are legal only for uniform catmull-rom
    raw.alpha_given = true;
  }
  return raw;
}

// Point counts that are legal for a kind: bezier needs 3n+1 (3n closed).
std::size_t legal_count(PathKind kind, bool closed, std::size_t wanted) {
  if (kind != PathKind::kBezier) return wanted;
  const std::size_t n = std::max<std::size_t>(1, wanted / 3);
  return closed ? 3 * n : 3 * n + 1;
}

const PathKind kAllKinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier,
                              PathKind::kBSpline,    PathKind::kLinear,  PathKind::kStep};

// Every rail mode on the path, sampled at the special times around its motion and at 50 times
// across two periods; returns the samples for further checks.
std::vector<RailSample> sample_every_mode(const RawPath& raw, const BakedPath& baked, TimingMode timing, glm::dvec3 up,
                                          int dense = 16) {
  std::vector<RailSample> out;
  for (const RawRail& r : rails_every_mode(raw, baked, timing, up)) {
    CAPTURE(r.name);
    Result<BakedRail> rail = build_rail(r, raw);
    INFO(rail.status().to_string());
    REQUIRE(rail.ok());
    const double t0 = rail->start_time(), t1 = t0 + rail->duration();
    std::vector<double> times = special_values(t0, t1);
    for (int k = 0; k <= dense; ++k) times.push_back(t0 - 0.5 + (2.0 * (t1 - t0) + 1.0) * k / dense);
    RailCursor cursor;
    for (double t : times) {
      CAPTURE(t);
      const RailSample s = rail->sample(t, SampleFields::kVelocities);
      check_sample(s);
      check_sample(rail->sample(t, &cursor, nullptr, SampleFields::kVelocities));
      HARDENING_CHECK(finite3(rail->position_at(t)));
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace

TEST_SUITE("Degenerate") {
  TEST_CASE("all points equal, open and as a zero-length closed loop: every sample is the point") {
    const glm::dvec3 P(3.0, -2.0, 7.0);
    for (PathKind kind : kAllKinds) {
      for (bool closed : {false, true}) {
        for (std::size_t wanted : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{5}}) {
          const std::size_t count = legal_count(kind, closed, wanted);
          RawPath raw = path_of(kind, std::vector<glm::dvec3>(count, P), closed);
          if (!raw.validate().ok()) continue;  // too few points for this kind: not legal input
          CAPTURE(std::string(path_kind_name(kind)));
          CAPTURE(closed);
          CAPTURE(count);
          const BakedPath path = bake_ok(raw);
          HARDENING_CHECK(path.length() == 0.0);
          check_path_queries(path, 0.0);  // a box of zero size: every position is exactly P
          for (double x : special_values(0.0, 1.0)) {
            HARDENING_CHECK(path.evaluate_param(x).d1 == glm::dvec3(0.0));
            HARDENING_CHECK(path.evaluate_distance(x).d1 == glm::dvec3(0.0));  // the path never moves
          }
          for (TimingMode timing : {TimingMode::kSpeed, TimingMode::kDuration, TimingMode::kDistanceKeys, TimingMode::kKeys}) {
            CAPTURE(static_cast<int>(timing));
            for (const RailSample& s : sample_every_mode(raw, path, timing, {0, 1, 0}, 8)) {
              HARDENING_CHECK(s.transform.position == P);
              HARDENING_CHECK(s.velocity == glm::dvec3(0.0));
              HARDENING_CHECK(s.distance == 0.0);
            }
          }
          // project(): the point itself, at distance 0, for any query.
          for (const glm::dvec3& q : {P, glm::dvec3(0.0), P + glm::dvec3(1e-300, 0, 0), glm::dvec3(1e15, -1e15, 3)}) {
            const Projection pr = project(path, q);
            HARDENING_CHECK(pr.point == P);
            HARDENING_CHECK(pr.distance == 0.0);
            HARDENING_CHECK(std::isfinite(pr.squared_distance));
            const Projection ray = project_ray(path, q, {0, 0, 1});
            HARDENING_CHECK(ray.point == P);
            HARDENING_CHECK(std::isfinite(ray.squared_distance));
          }
          // A tracker following a target near a path that never moves stays on the point.
          PathTracker tracker;
          for (const glm::dvec3& q : {P + glm::dvec3(1, 0, 0), P, P - glm::dvec3(0, 5, 0)}) {
            const TrackResult r = tracker.update(path, q);
            HARDENING_CHECK(r.projection.point == P);
            HARDENING_CHECK(r.projection.distance == 0.0);
          }
          // Batch evaluation: every coefficient but c0 is zero.
          if (kind != PathKind::kStep && path.segment_count() > 0) {
            const PowerBasisPath<double> pd(path);
            const PowerBasisPath<float> pf(path);
            for (double u : {0.0, 0.5, 1.0, std::numeric_limits<double>::denorm_min()}) {
              HARDENING_CHECK(pd.position(0, u) == P);
              HARDENING_CHECK(pf.position(0, static_cast<float>(u)) == glm::vec3(P));
            }
          }
          // Markers: a zero-length open path takes markers at 0 (they never fire: it never
          // travels); a zero-length closed loop has no seam to put them on (kUnsupported).
          Result<MarkerSet> markers = build_markers(path, {{"a", 0.0}, {"b", 0.0}});
          if (closed && path.segment_count() > 0) {
            HARDENING_CHECK(markers.status().code() == ErrorCode::kUnsupported);
          } else {
            REQUIRE(markers.ok());
            MarkerCrossing out[8];
            for (double from : special_values(-1.0, 1.0))
              for (double to : {-1.0, 0.0, 1.0, 1e300}) {
                const CrossingQuery q = markers->crossed(from, to, out, 8);
                HARDENING_CHECK(q.count <= 8);
                const CrossingQuery pp = markers->crossed_ping_pong(from, to, out, 8);
                HARDENING_CHECK(pp.count <= 8);
              }
          }
          // Flatten: the polyline is the point (a step path has none: kUnsupported).
          Result<Polyline> flat = flatten_path(path, FlattenOptions{});
          if (kind == PathKind::kStep) {
            HARDENING_CHECK(!flat.ok());
          } else {
            REQUIRE(flat.ok());
            HARDENING_CHECK(flat->points.size() <= path.segment_count() + 1);
            for (const glm::dvec3& p : flat->points) HARDENING_CHECK(p == P);
          }
        }
      }
    }
    // Subdivision of an all-equal polygon: every level is the point.
    for (bool closed : {false, true})
      for (SubdivisionScheme scheme : {SubdivisionScheme::kBSpline, SubdivisionScheme::kChaikin}) {
        SubdivisionOptions o;
        o.scheme = scheme;
        o.levels = 4;
        Result<std::vector<glm::dvec3>> r = subdivide(std::vector<glm::dvec3>(4, P), closed, o);
        REQUIRE(r.ok());
        for (const glm::dvec3& p : *r) HARDENING_CHECK(p == P);
        // The limit weights (1/6, 4/6, 1/6 or 1/8, 6/8, 1/8) are rounded: within a few ulps of P.
        for (const glm::dvec3& p : limit_positions(*r, closed, scheme)) CHECK_VEC3_NEAR(p, P, 4.0 * 0x1p-52 * 8.0);
      }
  }

  TEST_CASE("repeated neighbours: finite frames, the projection no farther than brute force") {
    const glm::dvec3 A(0, 0, 0), B(4, 1, 0), C(6, 5, 2), D(2, 7, -3);
    const std::vector<glm::dvec3> open_points = {A, A, B, C, C, C, D};
    for (PathKind kind : kAllKinds) {
      for (bool closed : {false, true}) {
        std::vector<glm::dvec3> points = open_points;
        if (closed) points.push_back(A);  // the last repeats the first: a zero-length closing segment
        if (kind == PathKind::kBezier) points = closed ? std::vector<glm::dvec3>{A, A, B, B, B, C} : std::vector<glm::dvec3>{A, A, B, B, B, C, C, C, D, D};
        RawPath raw = path_of(kind, points, closed);
        CAPTURE(std::string(path_kind_name(kind)));
        CAPTURE(closed);
        REQUIRE(raw.validate().ok());
        const BakedPath path = bake_ok(raw);
        check_path_queries(path, 1e-9);
        for (TimingMode timing : {TimingMode::kSpeed, TimingMode::kKeys}) sample_every_mode(raw, path, timing, {0, 1, 0});
        // project() against brute force over dense samples (it is exact, so never farther).
        pathrail_test::Random rng(5 + static_cast<int>(kind));
        for (int trial = 0; trial < 20; ++trial) {
          const glm::dvec3 q = pathrail_test::random_point(rng, 10.0);
          const Projection pr = project(path, q);
          REQUIRE(std::isfinite(pr.squared_distance));
          double brute = std::numeric_limits<double>::infinity();
          for (std::size_t s = 0; s < path.segment_count(); ++s)
            for (int k = 0; k <= 200; ++k) {
              const glm::dvec3 d = path.position({s, k / 200.0}) - q;
              brute = std::min(brute, glm::dot(d, d));
            }
          if (path.segment_count() == 0) brute = glm::dot(path.start_point() - q, path.start_point() - q);
          HARDENING_CHECK(pr.squared_distance <= brute + 1e-9);
        }
        if (kind != PathKind::kStep) {
          Result<Polyline> flat = flatten_path(path, FlattenOptions{});
          REQUIRE(flat.ok());
          const Box box = control_box(path, 1e-9);
          for (const glm::dvec3& p : flat->points) HARDENING_CHECK(box.contains(p));
        }
      }
    }
    // Subdivision with repeated vertices stays finite and inside the polygon's box.
    for (bool closed : {false, true}) {
      Result<std::vector<glm::dvec3>> r = subdivide(open_points, closed, SubdivisionOptions{});
      REQUIRE(r.ok());
      for (const glm::dvec3& p : *r) {
        HARDENING_CHECK(finite3(p));
        HARDENING_CHECK(p.x >= -1e-12);  // inside the convex hull of the points: x in [0, 6]
        HARDENING_CHECK(p.x <= 6.0 + 1e-12);
      }
    }
    // Centripetal and chordal catmull-rom reject repeated points with an error naming the index.
    RawPath bad = path_of(PathKind::kCatmullRom, open_points, false);
    bad.alpha = 0.5;
    const Status s = bad.validate();
    HARDENING_CHECK(!s.ok());
    HARDENING_CHECK(s.location() == "points/1");
  }

  TEST_CASE("collinear points with up parallel to the line: rmf and tangent frames look along it") {
    for (const glm::dvec3& dir : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0)}) {
      for (PathKind kind : kAllKinds) {
        if (kind == PathKind::kStep) continue;  // no travel, no tangent
        std::vector<glm::dvec3> points;
        const double spacing[] = {0.0, 1.0, 2.5, 3.0, 7.0, 7.5, 11.0};
        for (double s : spacing) points.push_back(glm::dvec3(1, 2, 3) + s * dir);
        if (kind == PathKind::kBezier) points.resize(7);
        RawPath raw = path_of(kind, points, false);
        raw.alpha = 0.5;  // distinct points: centripetal is legal
        CAPTURE(std::string(path_kind_name(kind)));
        CAPTURE(pathrail_test::to_string(dir));
        const BakedPath path = bake_ok(raw);
        check_path_queries(path, 1e-9);
        for (const RawRail& r : rails_every_mode(raw, path, TimingMode::kSpeed, dir)) {
          if (r.orientation.mode != OrientationMode::kRmf && r.orientation.mode != OrientationMode::kTangent) continue;
          RawRail plain = r;
          plain.roll.clear();  // check the bare frame (roll turns about forward and would keep both checks anyway)
          const BakedRail rail = [&] {
            Result<BakedRail> b = build_rail(plain, raw);
            REQUIRE(b.ok());
            return std::move(b).value();
          }();
          for (int k = 0; k <= 40; ++k) {
            const double t = rail.duration() * k / 40.0;
            const RailSample s = rail.sample(t, SampleFields::kVelocities);
            check_sample(s);
            // Forward (-Z local) along the direction of travel, +dir (the points go that way).
            const glm::dvec3 forward = s.transform.rotation * glm::dvec3(0, 0, -1);
            HARDENING_CHECK(glm::dot(forward, dir) >= 1.0 - 1e-9);
            const glm::dvec3 up = s.transform.rotation * glm::dvec3(0, 1, 0);
            HARDENING_CHECK(std::fabs(glm::dot(up, dir)) <= 1e-9);
          }
        }
        sample_every_mode(raw, path, TimingMode::kDuration, dir);
      }
    }
    // Collinear with a reversal (a cusp where the speed is zero): finite, no NaN.
    for (PathKind kind : {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBSpline, PathKind::kLinear}) {
      RawPath raw = path_of(kind, {{0, 0, 0}, {0, 3, 0}, {0, 1, 0}, {0, 5, 0}}, false);
      CAPTURE(std::string(path_kind_name(kind)));
      const BakedPath path = bake_ok(raw);
      check_path_queries(path, 1e-9);
      sample_every_mode(raw, path, TimingMode::kSpeed, {0, 1, 0});
    }
  }

  TEST_CASE("special queries on ordinary paths of every kind: in range, never NaN") {
    pathrail_test::Random rng(808);
    for (PathKind kind : kAllKinds) {
      for (int trial = 0; trial < pathrail_test::property_count(6); ++trial) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 6);
        CAPTURE(std::string(path_kind_name(kind)));
        CAPTURE(trial);
        const BakedPath path = bake_ok(raw);
        check_path_queries(path, 1e-9 * 10.0);
        if (trial < 2) sample_every_mode(raw, path, kind == PathKind::kStep ? TimingMode::kKeys : TimingMode::kSpeed, {0, 1, 0});
      }
    }
    // Every rail of the golden table (every kind, closure, orientation mode and timing, a look-at
    // target rail included) at the special times around its motion, through RailSet.
    for (const GoldenSet& g : make_all_golden_sets()) {
      CAPTURE(g.label);
      for (std::size_t r = 0; r < g.set.rails().size(); ++r) {
        const BakedRail& rail = g.set.rails()[r];
        CAPTURE(rail.name());
        RailCursor cursor;
        for (double t : special_values(rail.start_time(), rail.start_time() + rail.duration())) {
          CAPTURE(t);
          check_sample(g.set.sample(r, t, nullptr, SampleFields::kVelocities));
          check_sample(g.set.sample(r, t, &cursor, SampleFields::kVelocities));
        }
      }
    }
  }

  TEST_CASE("coordinates at offsets of 1e7, 1e9 and 1e15: builds, samples and projects in bounds") {
    pathrail_test::Random rng(31337);
    // Coordinates are bounded by 1e15 in magnitude (RawPath::validate); 9.9e14 keeps the random
    // points (within 10 of the offset) inside it, at the same ulp (0.125) as 1e15.
    for (double offset : {1e7, 1e9, 9.9e14}) {
      for (PathKind kind : kAllKinds) {
        RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 6);
        if (kind == PathKind::kCatmullRom) raw.alpha = raw.times.empty() ? 0.5 : raw.alpha;
        const glm::dvec3 shift(offset, -offset, 0.5 * offset);
        for (glm::dvec3& p : raw.points) p += shift;
        CAPTURE(offset);
        CAPTURE(std::string(path_kind_name(kind)));
        Result<BakedPath> built = build_path(raw);
        INFO(built.status().to_string());
        REQUIRE(built.ok());
        const BakedPath& path = *built;
        const double ulp = std::nextafter(offset, 2 * offset) - offset;
        check_path_queries(path, 8.0 * ulp);
        sample_every_mode(raw, path, kind == PathKind::kStep ? TimingMode::kKeys : TimingMode::kSpeed, {0, 1, 0});
        const Projection pr = project(path, shift + glm::dvec3(1, 2, 3));
        HARDENING_CHECK(std::isfinite(pr.squared_distance));
        HARDENING_CHECK(std::isfinite(pr.distance));
        if (kind != PathKind::kStep) {
          // A tolerance of 1e-3 is below the coordinates' resolution at 1e15 (ulp 0.125): pieces
          // then stop at the depth cap (rules_met false), and each of the max_depth de Casteljau
          // levels may round by about 2 ulps, so vertices stay within 2 (max_depth + 4) ulps of
          // the control points' box. The vertex count is capped too.
          FlattenOptions o;
          o.tolerance = 1e-3;
          Result<Polyline> flat = flatten_path(path, o);
          REQUIRE(flat.ok());
          HARDENING_CHECK(flat->points.size() <= path.segment_count() * (std::size_t{1} << o.max_depth) + 1);
          if (ulp < 1e-4) HARDENING_CHECK(flat->rules_met);
          const Box box = control_box(path, 2.0 * (o.max_depth + 4) * ulp);
          for (const glm::dvec3& p : flat->points) {
            if (!box.contains(p)) {
              const glm::dvec3 out = glm::max(box.lo - p, p - box.hi);
              INFO("outside the box by ", pathrail_test::to_string(out), ", vertices ", flat->points.size());
              CHECK(box.contains(p));
            }
          }
        }
      }
    }
  }

  TEST_CASE("tiny coordinates (1e-100 to 1e-315): every kind builds, centripetal and chordal too, samples in bounds") {
    // Below about 1e-154 the squares of a point difference underflow. The Catmull-Rom knot spacing
    // |d|^alpha then came out 0 for distinct points and the tangents divided by it: the build
    // refused such a path as overflowing. A segment whose derivative coefficients are all below
    // 1e-140 has no resolvable arc length and counts as length 0 (a rail on it holds its start, as
    // on a zero-length path; README, "Degenerate geometry").
    pathrail_test::Random rng(4242);
    for (double scale : {1e-100, 1e-160, 1e-200, 1e-300, 1e-315}) {  // 1e-315: denormal points
      for (PathKind kind : kAllKinds) {
        for (int variant = 0; variant < 3; ++variant) {
          RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 6);
          if (kind == PathKind::kCatmullRom && raw.times.empty()) {
            raw.alpha = variant == 0 ? 0.5 : variant == 1 ? 1.0 : 0.25;
            raw.alpha_given = true;
          }
          for (std::vector<glm::dvec3>* v : {&raw.points, &raw.tangents, &raw.in_tangents, &raw.out_tangents})
            for (glm::dvec3& p : *v) p *= scale;
          CAPTURE(scale);
          CAPTURE(std::string(path_kind_name(kind)));
          CAPTURE(raw.alpha);
          Result<BakedPath> built = build_path(raw);
          INFO(built.status().to_string());
          REQUIRE(built.ok());
          check_path_queries(*built, 1e-9 * scale);
          if (scale >= 1e-100 && kind != PathKind::kStep) HARDENING_CHECK(built->length() > 0.0);
          sample_every_mode(raw, *built, kind == PathKind::kStep ? TimingMode::kKeys : TimingMode::kSpeed, {0, 1, 0}, 4);
        }
      }
    }
  }

  TEST_CASE("a step path over a denormal time step: every rail mode samples finite, angular velocity included") {
    // The motion lasts 4.9e-324 s: the angular velocity's difference step rounded to 0 and gave
    // 0/0 (tests/regress/builder_numerics/step_denormal_duration_angular_velocity).
    RawPath raw = path_of(PathKind::kStep, {{0, 0, 0}, {1, 2, 3}}, false);
    raw.times = {0.0, std::numeric_limits<double>::denorm_min()};
    Result<BakedPath> built = build_path(raw);
    REQUIRE(built.ok());
    const std::vector<RailSample> samples = sample_every_mode(raw, *built, TimingMode::kKeys, {0, 1, 0});
    for (const RailSample& s : samples) HARDENING_CHECK(finite3(s.angular_velocity));
  }

  TEST_CASE("markers at special and huge travelled distances: bounded answers, no hang") {
    // Unwrapped travel far beyond 2^53 laps cannot tell one lap from the next: the query must
    // still return (crossing nothing or filling the array), never loop.
    for (bool closed : {false, true}) {
      for (double length : {3.0, 1e-300, 1e300}) {
        CAPTURE(closed);
        CAPTURE(length);
        Result<MarkerSet> set = build_markers(length, closed, {{"start", 0.0}, {"mid", 0.5 * length}, {"end", length}});
        REQUIRE(set.ok());
        MarkerCrossing out[16];
        const std::vector<double> values = special_values(0.0, length);
        for (double from : values) {
          for (double to : values) {
            CAPTURE(from);
            CAPTURE(to);
            for (int pass = 0; pass < 2; ++pass) {
              const CrossingQuery q = pass == 0 ? set->crossed(from, to, out, 16) : set->crossed_ping_pong(from, to, out, 16);
              HARDENING_CHECK(q.count <= 16);
              for (std::size_t i = 0; i < q.count; ++i) {
                HARDENING_CHECK(out[i].marker < 3);
                HARDENING_CHECK(std::isfinite(out[i].position));
                HARDENING_CHECK((out[i].direction == 1 || out[i].direction == -1));
              }
              if (!q.complete) HARDENING_CHECK(std::isfinite(q.resume_from));  // meaningful only then
            }
          }
          // One step beyond a huge value: at most one lap's markers.
          const double next = std::nextafter(from, HUGE_VAL);
          if (std::isfinite(from) && std::isfinite(next)) {
            HARDENING_CHECK(set->crossed(from, next, out, 16).count <= 3);
            HARDENING_CHECK(set->crossed(next, from, out, 16).count <= 3);
          }
        }
      }
    }
  }
}
