// Builds every path kind into piecewise cubic Bézier. Each kind's conversion is the closed form of
// G_bezier = M_bezier^-1 M_kind G_kind (tests check it against the matrix product); the closed forms
// keep the shared end points bit-exact, which the matrix product would round.
#include "pathrail/path/path_builder.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "detail/vec_math.hpp"

namespace pathrail {

namespace {
// Where a segment's trouble is reported: its first point ("points/3"; bezier: 3 per segment).
std::string segment_location(const RawPath& raw, std::size_t segment) {
  return "points/" + std::to_string(raw.kind == PathKind::kBezier ? 3 * segment : segment);
}

double max_abs(const glm::dvec3& v) { return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))); }

// Per-second derivatives are the per-u ones times k = 1 / dt, k^2 and k^3: a time step so small
// that their bounds (from the control points' differences) overflow is refused at its end time,
// so evaluate_time never returns an infinity (or 0 * inf = NaN).
Status check_time_step(const BezierSegment& s, double dt, std::size_t end_key) {
  const auto& p = s.p;
  const double b1 = 3.0 * std::fmax(max_abs(p[1] - p[0]), std::fmax(max_abs(p[2] - p[1]), max_abs(p[3] - p[2])));
  const double b2 = 6.0 * std::fmax(max_abs(p[2] - 2.0 * p[1] + p[0]), max_abs(p[3] - 2.0 * p[2] + p[1]));
  const double b3 = 6.0 * max_abs(p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]);
  const double k = 1.0 / dt;
  const double limit = 0.125 * std::numeric_limits<double>::max();
  if (std::isfinite(k) && b1 * k <= limit && b2 * k * k <= limit && b3 * k * k * k <= limit) return Status();
  return Status(ErrorCode::kOutOfRange, "times/" + std::to_string(end_key),
                "the time step ending at key " + std::to_string(end_key) +
                    " is too small for the points: derivatives per second overflow a double");
}
}  // namespace

class PathBuilderAccess {
 public:
  static Result<BakedPath> make(const RawPath& raw, std::vector<BezierSegment> segments, std::vector<double> knots,
                                const BuildOptions& options) {
    // The table is the one part whose size the points alone do not bound (up to
    // max_subintervals_per_segment per segment), so it is built first and may refuse.
    return finish(raw, ArcLengthTable::build(segments, options.arc_length), std::move(knots));
  }

  static Result<BakedPath> rebuild(const BakedPath& old, const RawPath& raw, std::vector<BezierSegment> changed,
                                   SegmentChange change, std::vector<double> knots, const BuildOptions& options) {
    return finish(raw, ArcLengthTable::replaced(old.arc_, change.first, change.removed, changed, options.arc_length),
                  std::move(knots));
  }

 private:
  static Result<BakedPath> finish(const RawPath& raw, Result<ArcLengthTable> arc, std::vector<double> knots) {
    if (!arc) return Status(arc.status().code(), "", "path \"" + raw.name + "\": " + arc.status().message());
    // Control points up to DBL_MAX are finite, but speeds (square roots of sums of squares) overflow
    // from about 1e154: the length then is not finite and no distance could be located.
    // The distances only grow, so the total is finite unless one of them is not (then find it).
    const std::vector<double>& knot_distances = arc->knot_distances();
    for (std::size_t k = 1; !std::isfinite(arc->length()) && k < knot_distances.size(); ++k)
      if (!std::isfinite(knot_distances[k]))
        return Status(ErrorCode::kOutOfRange, segment_location(raw, k - 1),
                      "the length of segment " + std::to_string(k - 1) + " overflows a double (coordinates too large)");
    BakedPath path;
    path.name_ = raw.name;
    path.kind_ = raw.kind;
    path.closed_ = raw.closed;
    path.has_times_ = !raw.times.empty();
    path.dimensions_ = raw.dimensions;
    const std::size_t n = arc->segment_count();
    path.final_value_ = raw.closed ? raw.points.front() : raw.points.back();
    if (n > 0 && raw.kind != PathKind::kStep) path.final_value_ = arc->segment(n - 1).p[3];
    // Step segments are constant, so their table is all zero lengths: a step path does not travel.
    path.arc_ = std::move(arc).value();
    path.knots_ = std::move(knots);
    return path;
  }
};

namespace {

// Knot values: the times, or 0, 1, ..., n.
std::vector<double> global_knots(const RawPath& raw, std::size_t segments) {
  if (!raw.times.empty()) return raw.times;
  std::vector<double> knots(segments + 1);
  for (std::size_t i = 0; i <= segments; ++i) knots[i] = static_cast<double>(i);
  return knots;
}

// A Hermite segment (p0, p3, r0, r3 in u) as Bézier: p1 = p0 + r0 / 3, p2 = p3 - r3 / 3.
BezierSegment hermite_to_bezier(const glm::dvec3& p0, const glm::dvec3& p3, const glm::dvec3& r0, const glm::dvec3& r3) {
  BezierSegment s;
  s.p = {p0, p0 + r0 / 3.0, p3 - r3 / 3.0, p3};
  return s;
}

// |d|^alpha for the Catmull-Rom knot spacing; sqrt(sqrt()) for 0.5 since it is correctly rounded.
// Where |d|² would underflow (points closer than about 1e-145), |d| is taken scaled, so distinct
// points never get a zero spacing (that divided the tangents by zero). Huge spacings are left to
// overflow: the build refuses them.
double knot_spacing(const glm::dvec3& a, const glm::dvec3& b, double alpha) {
  if (alpha == 0.0) return 1.0;
  const glm::dvec3 d = b - a;
  const double d2 = d.x * d.x + d.y * d.y + d.z * d.z;
  if (d2 < 1e-290) {
    const double length = detail::safe_norm(d);
    return alpha == 1.0 ? length : std::pow(length, alpha);
  }
  if (alpha == 0.5) return std::sqrt(std::sqrt(d2));
  if (alpha == 1.0) return std::sqrt(d2);
  return std::pow(d2, 0.5 * alpha);
}

// The Catmull-Rom rule (and Hermite with omitted tangents) read locally: segment i depends on
// points i - 1 .. i + 2 (phantoms past open ends) and the knot spacings between them only, so a
// path edited at one point re-bakes just the segments near it, bit for bit as a full build does.
// Extended index e runs over -1 .. n + 1 (n = number of segments); point e for 0 <= e <= n.
struct CatmullRomRule {
  const RawPath& raw;
  double alpha;
  std::size_t count, n;

  CatmullRomRule(const RawPath& r, double a)
      : raw(r), alpha(a), count(r.points.size()), n(r.closed ? r.points.size() : r.points.size() - 1) {}

  glm::dvec3 point(std::ptrdiff_t e) const {
    const std::vector<glm::dvec3>& p = raw.points;
    if (e >= 0 && static_cast<std::size_t>(e) <= n) return p[static_cast<std::size_t>(e) % count];
    if (raw.closed) return e < 0 ? p[count - 1] : p[1 % count];
    const bool reflect = raw.ends == EndMode::kReflect;
    if (e < 0) return reflect ? 2.0 * p[0] - p[1] : p[0];
    return reflect ? 2.0 * p[n] - p[n - 1] : p[n];
  }
  // Knot difference from e to e + 1, e in -1 .. n. Phantom intervals mirror the neighbouring one
  // (periodically on a closed path): mirroring, not |phantom - p0|^alpha, keeps clamped ends
  // (phantom == p0) from giving a zero spacing.
  double spacing(std::ptrdiff_t e) const {
    if (e < 0) return spacing(raw.closed ? static_cast<std::ptrdiff_t>(n) - 1 : 0);
    if (static_cast<std::size_t>(e) >= n) return spacing(raw.closed ? 0 : static_cast<std::ptrdiff_t>(n) - 1);
    const std::size_t i = static_cast<std::size_t>(e);
    if (!raw.times.empty()) return raw.times[i + 1] - raw.times[i];
    return knot_spacing(point(e), point(e + 1), alpha);
  }
  // Tangent (per unit of knot parameter) at point e by the non-uniform Catmull-Rom rule
  // (Barry-Goldman; Yuksel, Schaefer, Keyser 2011), times 2 s, with d0, d1 the spacings before and after:
  //   m = (p_e - p_e-1)/d0 - (p_e+1 - p_e-1)/(d0 + d1) + (p_e+1 - p_e)/d1.
  // With uniform knots it is (p_e+1 - p_e-1)/2, so 2 s m = s (p_e+1 - p_e-1), the notes' rule.
  glm::dvec3 tangent(std::ptrdiff_t e, double d0, double d1) const {
    const glm::dvec3 p0 = point(e - 1), p1 = point(e), p2 = point(e + 1);
    const glm::dvec3 t = (p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1;
    return (2.0 * raw.tension) * t;
  }
  BezierSegment segment(std::size_t i) const {
    const std::ptrdiff_t e = static_cast<std::ptrdiff_t>(i);
    const double before = spacing(e - 1), span = spacing(e), after = spacing(e + 1);
    return hermite_to_bezier(point(e), point(e + 1), span * tangent(e, before, span),
                             span * tangent(e + 1, span, after));
  }
};

BezierSegment hermite_segment(const RawPath& raw, std::size_t i) {
  const bool single = !raw.tangents.empty();
  const std::size_t count = raw.points.size();
  const std::size_t j = (i + 1) % count;
  const double span = raw.times.empty() ? 1.0 : raw.times[i + 1] - raw.times[i];
  const glm::dvec3 out = single ? raw.tangents[i] : raw.out_tangents[i];
  const glm::dvec3 in = single ? raw.tangents[j] : raw.in_tangents[j];
  return hermite_to_bezier(raw.points[i], raw.points[j], span * out, span * in);
}

BezierSegment bezier_segment(const RawPath& raw, std::size_t i) {
  BezierSegment s;
  for (std::size_t k = 0; k < 4; ++k) s.p[k] = raw.points[(3 * i + k) % raw.points.size()];
  return s;
}

// Uniform cubic B-spline: segment i from control points i - 1 .. i + 2, one reflected phantom at
// each open end. Knot points (p_i-1 + 4 p_i + p_i+1) / 6 are computed from the same three points
// wherever they are needed, so joins are bit-exact.
struct BSplineRule {
  const RawPath& raw;
  std::size_t count, n;
  explicit BSplineRule(const RawPath& r)
      : raw(r), count(r.points.size()), n(r.closed ? r.points.size() : r.points.size() - 1) {}
  glm::dvec3 control(std::ptrdiff_t e) const {
    const std::vector<glm::dvec3>& p = raw.points;
    if (e >= 0 && static_cast<std::size_t>(e) <= n) return p[static_cast<std::size_t>(e) % count];
    if (raw.closed) return e < 0 ? p[count - 1] : p[1 % count];
    return e < 0 ? 2.0 * p[0] - p[1] : 2.0 * p[n] - p[n - 1];
  }
  glm::dvec3 knot_point(std::size_t e) const {
    if (!raw.closed && e == 0) return raw.points[0];  // exactly, as the reflected phantoms make it in exact arithmetic
    if (!raw.closed && e == n) return raw.points[n];
    if (raw.closed && e == n) e = 0;
    const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(e);
    return (control(k - 1) + 4.0 * control(k) + control(k + 1)) / 6.0;
  }
  BezierSegment segment(std::size_t i) const {
    const glm::dvec3 a = control(static_cast<std::ptrdiff_t>(i)), b = control(static_cast<std::ptrdiff_t>(i) + 1);
    BezierSegment s;
    s.p = {knot_point(i), (2.0 * a + b) / 3.0, (a + 2.0 * b) / 3.0, knot_point(i + 1)};
    return s;
  }
};

BezierSegment linear_segment(const RawPath& raw, std::size_t i) {
  const glm::dvec3& a = raw.points[i];
  const glm::dvec3& b = raw.points[(i + 1) % raw.points.size()];
  BezierSegment s;
  s.p = {a, a + (b - a) / 3.0, b + (a - b) / 3.0, b};
  return s;
}

BezierSegment step_segment(const RawPath& raw, std::size_t i) {
  const glm::dvec3& v = raw.points[i];
  BezierSegment s;
  s.p = {v, v, v, v};
  return s;
}

// Finite inputs can still overflow while baking: differences of coordinates near DBL_MAX, knot
// spacings or tangents of huge magnitude, tangents per second over a denormal time step. Refuse
// those (naming the segment's first point) instead of baking infinities into a NaN table.
Status check_segment(const RawPath& raw, std::size_t i, const BezierSegment& segment) {
  for (const glm::dvec3& p : segment.p)
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
      return Status(ErrorCode::kOutOfRange, segment_location(raw, i),
                    "segment " + std::to_string(i) + " overflows a double while baking (coordinates, tangents or "
                    "tension too large, or a time step too small)");
  // Speeds are square roots of sums of squares of 3 x these differences: beyond 1e150 they overflow.
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 d = segment.p[k + 1] - segment.p[k];
    if (!(std::fabs(d.x) <= 1e150 && std::fabs(d.y) <= 1e150 && std::fabs(d.z) <= 1e150))
      return Status(ErrorCode::kOutOfRange, segment_location(raw, i),
                    "the length of segment " + std::to_string(i) +
                        " overflows a double (control points more than 1e150 apart)");
  }
  if (!raw.times.empty() && raw.kind != PathKind::kStep)
    return check_time_step(segment, raw.times[i + 1] - raw.times[i], i + 1);
  return Status();
}

}  // namespace

BezierSegment path_segment(const RawPath& raw, std::size_t i) {
  switch (raw.kind) {
    case PathKind::kCatmullRom: return CatmullRomRule(raw, raw.times.empty() ? raw.alpha : 0.0).segment(i);
    case PathKind::kHermite:
      // Omitted tangents follow the Catmull-Rom rule with uniform knots (or the times as knots).
      if (raw.tangents.empty() && raw.in_tangents.empty()) return CatmullRomRule(raw, 0.0).segment(i);
      return hermite_segment(raw, i);
    case PathKind::kBezier: return bezier_segment(raw, i);
    case PathKind::kBSpline: return BSplineRule(raw).segment(i);
    case PathKind::kLinear: return linear_segment(raw, i);
    case PathKind::kStep: return step_segment(raw, i);
  }
  return {};
}

Result<BakedPath> build_path(const RawPath& raw, const BuildOptions& options) {
  Status status = raw.validate();
  if (!status) return status;
  // From here on only the arc-length table's size limit can fail.
  std::vector<BezierSegment> segments(raw.segment_count());
  for (std::size_t i = 0; i < segments.size(); ++i) segments[i] = path_segment(raw, i);
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (Status st = check_segment(raw, i, segments[i]); !st) return st;
  std::vector<double> knots = global_knots(raw, segments.size());
  return PathBuilderAccess::make(raw, std::move(segments), std::move(knots), options);
}

Result<BakedPath> rebuild_path(const BakedPath& old, const RawPath& raw, SegmentChange change,
                               const BuildOptions& options) {
  const std::size_t old_count = old.segment_count();
  const std::size_t count = raw.segment_count();
  if (change.first > old_count || change.removed > old_count - change.first ||
      old_count - change.removed + change.inserted != count)
    return Status(ErrorCode::kOutOfRange, "",
                  "the change (segments " + std::to_string(change.first) + ", " + std::to_string(change.removed) +
                      " removed, " + std::to_string(change.inserted) + " inserted) does not turn " +
                      std::to_string(old_count) + " segments into the raw path's " + std::to_string(count));
  std::vector<BezierSegment> changed(change.inserted);
  for (std::size_t k = 0; k < change.inserted; ++k) {
    changed[k] = path_segment(raw, change.first + k);
    if (Status st = check_segment(raw, change.first + k, changed[k]); !st) return st;
  }
  std::vector<double> knots;
  if (!raw.times.empty() || count != old_count) {
    knots = global_knots(raw, count);
  } else {
    knots = old.knots();
  }
  return PathBuilderAccess::rebuild(old, raw, std::move(changed), change, std::move(knots), options);
}

}  // namespace pathrail
