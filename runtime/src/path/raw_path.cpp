#include <cmath>
#include <cstdio>
#include <string>

#include "pathrail/path/raw_path.hpp"

#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

using detail::finite3;

std::string index_location(const char* field, std::size_t i) { return std::string(field) + "/" + std::to_string(i); }

Status check_finite_points(const std::vector<glm::dvec3>& points, const char* field) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!finite3(points[i]))
      return Status(ErrorCode::kNotFinite, index_location(field, i), "coordinates must be finite numbers");
  return Status();
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// Minimum point count for the kind, or 0 for bezier (whose rule is 3n+1 / 3n).
std::size_t minimum_points(PathKind kind, bool closed) {
  switch (kind) {
    case PathKind::kStep: return 1;
    case PathKind::kBezier: return 0;
    case PathKind::kHermite:
    case PathKind::kLinear: return 2;  // closed with 2: there and back, legal if degenerate for linear
    case PathKind::kCatmullRom:
    case PathKind::kBSpline: return closed ? 3 : 2;
  }
  return 2;
}

Status check_tangent_count(const std::vector<glm::dvec3>& tangents, std::size_t points, const char* field) {
  if (tangents.size() != points)
    return Status(ErrorCode::kBadCount, field,
                  "expected " + std::to_string(points) + " tangents (one per point), got " +
                      std::to_string(tangents.size()));
  return Status();
}

Status check_counts(const RawPath& p) {
  const std::size_t n = p.points.size();
  if (p.kind == PathKind::kBezier) {
    const bool ok = p.closed ? (n >= 3 && n % 3 == 0) : (n >= 4 && n % 3 == 1);
    if (!ok)
      return Status(p.closed || n >= 4 ? ErrorCode::kBadCount : ErrorCode::kTooFewPoints, "points",
                    std::string(p.closed ? "a closed" : "an open") + " bezier path needs " +
                        (p.closed ? "3n" : "3n+1") + " control points (n >= 1), got " + std::to_string(n));
    return Status();
  }
  const std::size_t minimum = minimum_points(p.kind, p.closed);
  if (n < minimum)
    return Status(ErrorCode::kTooFewPoints, "points",
                  std::string("a ") + (p.closed ? "closed " : "") + path_kind_name(p.kind) + " path needs at least " +
                      std::to_string(minimum) + " points, got " + std::to_string(n));
  return Status();
}

Status check_tangents(const RawPath& p) {
  const bool has_single = !p.tangents.empty();
  const bool has_pair = !p.in_tangents.empty() || !p.out_tangents.empty();
  if (p.kind != PathKind::kHermite) {
    if (has_single) return Status(ErrorCode::kUnsupported, "tangents", std::string("a ") + path_kind_name(p.kind) + " path takes no tangents");
    if (has_pair)
      return Status(ErrorCode::kUnsupported, p.in_tangents.empty() ? "out_tangents" : "in_tangents",
                    std::string("a ") + path_kind_name(p.kind) + " path takes no tangents");
    return Status();
  }
  if (has_single && has_pair)
    return Status(ErrorCode::kUnsupported, "tangents", "give either tangents or in_tangents and out_tangents, not both");
  if (has_single) return check_tangent_count(p.tangents, p.points.size(), "tangents");
  if (has_pair) {
    if (p.in_tangents.empty()) return Status(ErrorCode::kMissingField, "in_tangents", "out_tangents given without in_tangents");
    if (p.out_tangents.empty()) return Status(ErrorCode::kMissingField, "out_tangents", "in_tangents given without out_tangents");
    Status s = check_tangent_count(p.in_tangents, p.points.size(), "in_tangents");
    if (!s) return s;
    return check_tangent_count(p.out_tangents, p.points.size(), "out_tangents");
  }
  return Status();
}

Status check_times(const RawPath& p) {
  if (p.times.empty()) return Status();
  if (p.kind == PathKind::kBSpline)
    return Status(ErrorCode::kUnsupported, "times", "a bspline path takes no times");
  if (p.kind == PathKind::kCatmullRom && p.alpha_given)
    return Status(ErrorCode::kUnsupported, "alpha",
                  "a catmull-rom path with times takes no alpha: the times are its knots");
  const std::size_t knots = p.knot_count();
  if (p.times.size() != knots)
    return Status(ErrorCode::kBadCount, "times",
                  "expected " + std::to_string(knots) + " times (one per knot" +
                      (p.closed ? ", the last when back at point 0" : "") + "), got " + std::to_string(p.times.size()));
  for (std::size_t i = 1; i < p.times.size(); ++i)
    if (!(p.times[i] > p.times[i - 1]))
      return Status(ErrorCode::kNotIncreasing, index_location("times", i),
                    "times must strictly increase (" + number(p.times[i]) + " after " + number(p.times[i - 1]) + ")");
  // Every duration and time difference taken from the times must be a double too (a path timed
  // from -1e308 to 1e308 would have an infinite duration, and its rails NaN positions).
  const double span = p.times.back() - p.times.front();
  if (!std::isfinite(span))
    return Status(ErrorCode::kOutOfRange, index_location("times", p.times.size() - 1),
                  "the times span more than a double holds (" + number(p.times.front()) + " to " +
                      number(p.times.back()) + ")");
  return Status();
}

Status check_catmull_rom(const RawPath& p) {
  if (!(p.alpha >= 0.0 && p.alpha <= 1.0))
    return Status(ErrorCode::kOutOfRange, "alpha", "alpha must be in [0, 1], got " + number(p.alpha));
  if (p.alpha == 0.0 || !p.times.empty()) return Status();
  const std::size_t n = p.points.size();
  for (std::size_t i = 1; i < n; ++i)
    if (p.points[i] == p.points[i - 1])
      return Status(ErrorCode::kRepeatedPoint, index_location("points", i),
                    "repeats point " + std::to_string(i - 1) + ": with alpha > 0 the knot spacing would be zero");
  if (p.closed && n > 1 && p.points[n - 1] == p.points[0])
    return Status(ErrorCode::kRepeatedPoint, index_location("points", n - 1),
                  "repeats point 0, which a closed path returns to: with alpha > 0 the knot spacing would be zero");
  return Status();
}

}  // namespace

std::size_t RawPath::segment_count() const noexcept {
  const std::size_t n = points.size();
  if (kind == PathKind::kBezier) return closed ? n / 3 : (n >= 1 ? (n - 1) / 3 : 0);
  if (n == 0) return 0;
  return closed ? n : n - 1;
}

std::size_t RawPath::knot_count() const noexcept { return segment_count() + 1; }

std::size_t RawPath::minimum_points() const noexcept {
  if (kind == PathKind::kBezier) return closed ? 3 : 4;
  return pathrail::minimum_points(kind, closed);
}

Status RawPath::validate() const {
  if (dimensions != 2 && dimensions != 3)
    return Status(ErrorCode::kOutOfRange, "points", "points must have 2 or 3 coordinates");
  Status s = check_finite_points(points, "points");
  if (!s) return s;
  if (!(s = check_finite_points(tangents, "tangents"))) return s;
  if (!(s = check_finite_points(in_tangents, "in_tangents"))) return s;
  if (!(s = check_finite_points(out_tangents, "out_tangents"))) return s;
  for (std::size_t i = 0; i < times.size(); ++i)
    if (!std::isfinite(times[i])) return Status(ErrorCode::kNotFinite, index_location("times", i), "times must be finite");
  if (!std::isfinite(tension)) return Status(ErrorCode::kNotFinite, "tension", "tension must be finite");
  if (!(s = check_counts(*this))) return s;
  if (!(s = check_tangents(*this))) return s;
  if (!(s = check_times(*this))) return s;
  if (kind == PathKind::kCatmullRom) return check_catmull_rom(*this);
  return Status();
}

}  // namespace pathrail
