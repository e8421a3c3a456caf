// Fuzz target 3: builder numerics. Bytes -> a RawPath of any kind with hostile numbers
// (NaN, infinities, denormals, 1e300, DBL_MAX, raw bits; fuzz_support.hpp decode_path) -> build_path.
// Either the build fails cleanly (RawPath::validate() fails, or, after it, baking refuses with
// kOutOfRange on overflow or kLimitExceeded on the arc-length table's size), or:
//  - length, knots and every sampled position and derivative are finite, at finite and at
//    non-finite queries (NaN and infinities must clamp or map to the start, never give NaN);
//  - Bézier, B-spline, linear and step paths stay inside the bounding box of their control points
//    (convex hull property; tolerance relative to the coordinates' magnitude and the box size);
//  - a rail on the path (rmf or tangent orientation, any wrap) samples to unit quaternions.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "fuzz_support.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/path_builder.hpp"

namespace {

using pathrail::BakedPath;
using pathrail::PathKind;
using pathrail::PathPoint;

struct Box {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
  double tolerance = 0.0;

  explicit Box(const std::vector<glm::dvec3>& points) {
    double magnitude = 0.0;
    for (const glm::dvec3& p : points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      magnitude = std::max({magnitude, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    }
    // Basis conversion and de Casteljau round relative to the coordinates, not the box: allow a
    // few hundred ulps of the largest coordinate, plus a sliver of the box.
    const glm::dvec3 size = hi - lo;
    tolerance = 256.0 * DBL_EPSILON * magnitude + 1e-9 * std::max({size.x, size.y, size.z}) +
                64.0 * std::numeric_limits<double>::denorm_min();
  }
  bool contains(const glm::dvec3& p) const {
    for (int i = 0; i < 3; ++i)
      if (!(p[i] >= lo[i] - tolerance && p[i] <= hi[i] + tolerance)) return false;
    return true;
  }
};

bool hull_kind(PathKind kind) {
  return kind == PathKind::kBezier || kind == PathKind::kBSpline || kind == PathKind::kLinear || kind == PathKind::kStep;
}

void check_point(const PathPoint& p) {
  FUZZ_CHECK(fuzz::finite(p.position));
  FUZZ_CHECK(fuzz::finite(p.d1) && fuzz::finite(p.d2) && fuzz::finite(p.d3));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  const pathrail::RawPath raw = fuzz::decode_path(in, /*hostile=*/true);
  pathrail::Result<BakedPath> built = pathrail::build_path(raw);
  // Validation failures come first; after it only the documented baking limits may refuse a path:
  // kOutOfRange where finite input overflows while baking, kLimitExceeded for the table's size.
  const bool valid = raw.validate().ok();
  FUZZ_CHECK(!built.ok() || valid);
  if (!built && valid)
    FUZZ_CHECK(built.status().code() == pathrail::ErrorCode::kOutOfRange ||
               built.status().code() == pathrail::ErrorCode::kLimitExceeded);
  if (!built) {
    fuzz::note(built.status().to_string().c_str());
    return 0;
  }
  const BakedPath& path = built.value();
  fuzz::note("path built");
  const std::size_t n = path.segment_count();
  FUZZ_CHECK(n == raw.segment_count());
  FUZZ_CHECK(std::isfinite(path.length()) && path.length() >= 0.0);
  for (std::size_t k = 0; k < path.knots().size(); ++k) {
    FUZZ_CHECK(std::isfinite(path.knots()[k]));
    FUZZ_CHECK(k == 0 || path.knots()[k] > path.knots()[k - 1]);
  }
  for (const pathrail::BezierSegment& s : path.segments())
    for (const glm::dvec3& p : s.p) FUZZ_CHECK(fuzz::finite(p));

  // Queries: the ends, -0.0, non-finite values, huge values, a grid, and values from the input.
  const double nn = static_cast<double>(n), L = path.length();
  std::vector<double> params = {0.0, -0.0, nn, nn / 2, -1.0, nn + 1.0, 1e300, -1e300, DBL_MAX,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY};
  for (int i = 0; i <= 32; ++i) params.push_back(nn * i / 32.0);
  for (int i = 0; i < 4 && !in.empty(); ++i) params.push_back(in.wild());

  const Box box(raw.points);
  const bool check_hull = hull_kind(raw.kind);
  for (double q : params) {
    const PathPoint by_param = path.evaluate_param(q);
    check_point(by_param);
    if (check_hull) FUZZ_CHECK(box.contains(by_param.position));
    // The same query as a time (on the path's own clock) and as a fraction of the length.
    const double time = path.start_time() + (n > 0 ? q / nn : 0.0) * (path.end_time() - path.start_time());
    const PathPoint by_time = path.evaluate_time(std::isfinite(q) ? time : q);
    check_point(by_time);
    if (check_hull) FUZZ_CHECK(box.contains(by_time.position));
    const double distance = n > 0 && std::isfinite(q) ? q / nn * L : q;
    const PathPoint by_distance = path.evaluate_distance(distance);
    check_point(by_distance);
    if (check_hull) FUZZ_CHECK(box.contains(by_distance.position));
    const double tangent_length = glm::length(by_distance.d1);
    FUZZ_CHECK(tangent_length == 0.0 || std::fabs(tangent_length - 1.0) < 1e-6);
  }

  // A rail on the path: rotations are unit quaternions, positions and velocities finite.
  pathrail::RawRail rail;
  rail.name = "fuzz";
  rail.path = raw.name;
  const std::uint8_t mode = in.u8();
  rail.orientation.mode = (mode & 1u) != 0 ? pathrail::OrientationMode::kTangent : pathrail::OrientationMode::kRmf;
  rail.wrap = static_cast<pathrail::WrapMode>((mode >> 1) % 3);
  if ((mode & 0x08u) != 0) {
    const double x = in.moderate(), y = in.moderate(), z = in.moderate();  // in this order
    rail.orientation.up = glm::dvec3(x, y, z);
  }
  // The timing from hostile numbers too (a denormal duration, a huge ease, distance keys across
  // the whole double range): accepted ones must still sample finite.
  switch ((mode >> 4) % 4) {
    case 1:
      rail.timing.mode = pathrail::TimingMode::kSpeed;
      rail.timing.speed = std::fabs(in.wild());
      break;
    case 2:
      rail.timing.mode = pathrail::TimingMode::kDuration;
      rail.timing.duration = std::fabs(in.wild());
      if ((mode & 0x40u) != 0) {
        rail.timing.ease.kind = pathrail::Ease::Kind::kCubicBezier;
        const double x1 = in.u8() / 255.0, y1 = in.wild(), x2 = in.u8() / 255.0, y2 = in.wild();
        rail.timing.ease.bezier = {x1, y1, x2, y2};
      }
      break;
    case 3: {
      rail.timing.mode = pathrail::TimingMode::kDistanceKeys;
      const double t0 = in.wild(), t1 = in.wild();
      rail.timing.distance_keys = {{t0, 0.0}, {t1, 0.0}};
      break;
    }
    default: break;  // keys
  }
  pathrail::Result<pathrail::BakedRail> baked = pathrail::build_rail(rail, raw);
  if (!baked) return 0;  // e.g. a zero up vector, an overflowing timing; the rail's own rules
  const pathrail::BakedRail& r = baked.value();
  fuzz::note("rail built");
  for (double q : params) {
    const double t = std::isfinite(q) ? r.start_time() + (n > 0 ? q / nn : 0.0) * r.duration() : q;
    const pathrail::RailSample s = r.sample(t, pathrail::SampleFields::kVelocities);
    FUZZ_CHECK(fuzz::finite(s.transform.position) && fuzz::finite(s.transform.scale));
    FUZZ_CHECK(fuzz::unit(s.transform.rotation));
    FUZZ_CHECK(fuzz::finite(s.velocity) && fuzz::finite(s.angular_velocity));
    FUZZ_CHECK(std::isfinite(s.distance) && s.distance >= 0.0 && s.distance <= L);
    FUZZ_CHECK(std::isfinite(s.yfov) && std::isfinite(s.znear) && std::isfinite(s.zfar));
    FUZZ_CHECK(std::isfinite(s.time) || !std::isfinite(t));  // the time column is the time asked
  }
  return 0;
}
