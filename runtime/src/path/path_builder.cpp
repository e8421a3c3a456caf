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
                                glm::dvec3 final_value, const BuildOptions& options) {
    // The table is the one part whose size the points alone do not bound (up to
    // max_subintervals_per_segment per segment), so it is built first and may refuse.
    Result<ArcLengthTable> arc = ArcLengthTable::build(segments, options.arc_length);
    if (!arc) return Status(arc.status().code(), "", "path \"" + raw.name + "\": " + arc.status().message());
    // Control points up to DBL_MAX are finite, but speeds (square roots of sums of squares) overflow
    // from about 1e154: the length then is not finite and no distance could be located.
    const std::vector<double>& knot_distances = arc->knot_distances();
    for (std::size_t k = 1; k < knot_distances.size(); ++k)
      if (!std::isfinite(knot_distances[k]))
        return Status(ErrorCode::kOutOfRange, segment_location(raw, k - 1),
                      "the length of segment " + std::to_string(k - 1) + " overflows a double (coordinates too large)");
    BakedPath path;
    path.name_ = raw.name;
    path.kind_ = raw.kind;
    path.closed_ = raw.closed;
    path.has_times_ = !raw.times.empty();
    path.dimensions_ = raw.dimensions;
    path.final_value_ = final_value;
    // Step segments are constant, so their table is all zero lengths: a step path does not travel.
    path.arc_ = std::move(arc).value();
    path.segments_ = std::move(segments);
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

// The points and knots of a Catmull-Rom rule, extended by one entry at each end, so that entry
// e + 1 is point e for e in -1 .. n + 1 (n = number of segments). Tangent at each point 0 .. n.
struct ExtendedKnots {
  std::vector<glm::dvec3> points;  // n + 3 entries
  std::vector<double> knots;       // n + 3 entries
};

ExtendedKnots extend_for_catmull_rom(const RawPath& raw, double alpha) {
  const std::vector<glm::dvec3>& p = raw.points;
  const std::size_t count = p.size();
  const std::size_t n = raw.closed ? count : count - 1;
  ExtendedKnots ext;
  ext.points.resize(n + 3);
  for (std::size_t e = 0; e <= n; ++e) ext.points[e + 1] = p[e % count];
  if (raw.closed) {
    ext.points[0] = p[count - 1];
    ext.points[n + 2] = p[1 % count];
  } else if (raw.ends == EndMode::kReflect) {
    ext.points[0] = 2.0 * p[0] - p[1];
    ext.points[n + 2] = 2.0 * p[n] - p[n - 1];
  } else {
    ext.points[0] = p[0];
    ext.points[n + 2] = p[n];
  }
  ext.knots.resize(n + 3);
  if (!raw.times.empty()) {
    for (std::size_t e = 0; e <= n; ++e) ext.knots[e + 1] = raw.times[e];
  } else {
    ext.knots[1] = 0.0;
    for (std::size_t e = 1; e <= n; ++e)
      ext.knots[e + 1] = ext.knots[e] + knot_spacing(ext.points[e], ext.points[e + 1], alpha);
  }
  // Phantom knots mirror the neighbouring interval (periodically on a closed path). Mirroring, not
  // |phantom - p0|^alpha, keeps clamped ends (phantom == p0) from giving a zero spacing.
  const double first = raw.closed ? ext.knots[n + 1] - ext.knots[n] : ext.knots[2] - ext.knots[1];
  const double last = raw.closed ? ext.knots[2] - ext.knots[1] : ext.knots[n + 1] - ext.knots[n];
  ext.knots[0] = ext.knots[1] - first;
  ext.knots[n + 2] = ext.knots[n + 1] + last;
  return ext;
}

// Tangents (per unit of knot parameter) at points 0 .. n by the non-uniform Catmull-Rom rule
// (Barry-Goldman; Yuksel, Schaefer, Keyser 2011), times 2 s:
//   m_i = (p_i - p_i-1)/(t_i - t_i-1) - (p_i+1 - p_i-1)/(t_i+1 - t_i-1) + (p_i+1 - p_i)/(t_i+1 - t_i).
// With uniform knots it is (p_i+1 - p_i-1)/2, so 2 s m_i = s (p_i+1 - p_i-1), the notes' rule.
std::vector<glm::dvec3> catmull_rom_tangents(const ExtendedKnots& ext, double tension) {
  const std::size_t n = ext.points.size() - 3;
  std::vector<glm::dvec3> m(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    const glm::dvec3& p0 = ext.points[i];
    const glm::dvec3& p1 = ext.points[i + 1];
    const glm::dvec3& p2 = ext.points[i + 2];
    const double t0 = ext.knots[i], t1 = ext.knots[i + 1], t2 = ext.knots[i + 2];
    const glm::dvec3 tangent = (p1 - p0) / (t1 - t0) - (p2 - p0) / (t2 - t0) + (p2 - p1) / (t2 - t1);
    m[i] = (2.0 * tension) * tangent;
  }
  return m;
}

std::vector<BezierSegment> build_catmull_rom(const RawPath& raw, double alpha) {
  const ExtendedKnots ext = extend_for_catmull_rom(raw, alpha);
  const std::vector<glm::dvec3> m = catmull_rom_tangents(ext, raw.tension);
  const std::size_t n = m.size() - 1;
  std::vector<BezierSegment> segments(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double span = ext.knots[i + 2] - ext.knots[i + 1];
    segments[i] = hermite_to_bezier(ext.points[i + 1], ext.points[i + 2], span * m[i], span * m[i + 1]);
  }
  return segments;
}

std::vector<BezierSegment> build_hermite(const RawPath& raw) {
  const bool single = !raw.tangents.empty();
  const bool pair = !raw.in_tangents.empty();
  if (!single && !pair) {
    // Omitted tangents follow the Catmull-Rom rule with uniform knots (or the times as knots).
    return build_catmull_rom(raw, 0.0);
  }
  const std::size_t count = raw.points.size();
  const std::size_t n = raw.closed ? count : count - 1;
  std::vector<BezierSegment> segments(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % count;
    const double span = raw.times.empty() ? 1.0 : raw.times[i + 1] - raw.times[i];
    const glm::dvec3 out = single ? raw.tangents[i] : raw.out_tangents[i];
    const glm::dvec3 in = single ? raw.tangents[j] : raw.in_tangents[j];
    segments[i] = hermite_to_bezier(raw.points[i], raw.points[j], span * out, span * in);
  }
  return segments;
}

std::vector<BezierSegment> build_bezier(const RawPath& raw) {
  const std::size_t count = raw.points.size();
  const std::size_t n = raw.segment_count();
  std::vector<BezierSegment> segments(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 4; ++k) segments[i].p[k] = raw.points[(3 * i + k) % count];
  return segments;
}

std::vector<BezierSegment> build_bspline(const RawPath& raw) {
  const std::vector<glm::dvec3>& p = raw.points;
  const std::size_t count = p.size();
  const std::size_t n = raw.closed ? count : count - 1;
  // Control points with one phantom at each end: ctrl[e + 1] is point e for e = -1 .. n + 1.
  std::vector<glm::dvec3> ctrl(n + 3);
  for (std::size_t e = 0; e <= n; ++e) ctrl[e + 1] = p[e % count];
  if (raw.closed) {
    ctrl[0] = p[count - 1];
    ctrl[n + 2] = p[1 % count];
  } else {
    ctrl[0] = 2.0 * p[0] - p[1];
    ctrl[n + 2] = 2.0 * p[n] - p[n - 1];
  }
  // Knot points (p_i-1 + 4 p_i + p_i+1) / 6, computed once so joins are bit-exact.
  std::vector<glm::dvec3> knot_points(n + 1);
  for (std::size_t i = 0; i <= n; ++i) knot_points[i] = (ctrl[i] + 4.0 * ctrl[i + 1] + ctrl[i + 2]) / 6.0;
  if (!raw.closed) {
    knot_points[0] = p[0];  // exactly, as the reflected phantoms make it in exact arithmetic
    knot_points[n] = p[n];
  } else {
    knot_points[n] = knot_points[0];
  }
  std::vector<BezierSegment> segments(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = ctrl[i + 1];
    const glm::dvec3& b = ctrl[i + 2];
    segments[i].p = {knot_points[i], (2.0 * a + b) / 3.0, (a + 2.0 * b) / 3.0, knot_points[i + 1]};
  }
  return segments;
}

std::vector<BezierSegment> build_linear(const RawPath& raw) {
  const std::size_t count = raw.points.size();
  const std::size_t n = raw.closed ? count : count - 1;
  std::vector<BezierSegment> segments(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = raw.points[i];
    const glm::dvec3& b = raw.points[(i + 1) % count];
    segments[i].p = {a, a + (b - a) / 3.0, b + (a - b) / 3.0, b};
  }
  return segments;
}

std::vector<BezierSegment> build_step(const RawPath& raw) {
  const std::size_t n = raw.segment_count();
  std::vector<BezierSegment> segments(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& v = raw.points[i];
    segments[i].p = {v, v, v, v};
  }
  return segments;
}

}  // namespace

Result<BakedPath> build_path(const RawPath& raw, const BuildOptions& options) {
  Status status = raw.validate();
  if (!status) return status;
  // From here on only the arc-length table's size limit can fail.
  std::vector<BezierSegment> segments;
  switch (raw.kind) {
    case PathKind::kCatmullRom: segments = build_catmull_rom(raw, raw.times.empty() ? raw.alpha : 0.0); break;
    case PathKind::kHermite: segments = build_hermite(raw); break;
    case PathKind::kBezier: segments = build_bezier(raw); break;
    case PathKind::kBSpline: segments = build_bspline(raw); break;
    case PathKind::kLinear: segments = build_linear(raw); break;
    case PathKind::kStep: segments = build_step(raw); break;
  }
  // Finite inputs can still overflow while baking: differences of coordinates near DBL_MAX, knot
  // spacings or tangents of huge magnitude, tangents per second over a denormal time step. Refuse
  // those (naming the segment's first point) instead of baking infinities into a NaN table.
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for (const glm::dvec3& p : segments[i].p)
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
        return Status(ErrorCode::kOutOfRange, segment_location(raw, i),
                      "segment " + std::to_string(i) + " overflows a double while baking (coordinates, tangents or "
                      "tension too large, or a time step too small)");
    // Speeds are square roots of sums of squares of 3 x these differences: beyond 1e150 they overflow.
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 d = segments[i].p[k + 1] - segments[i].p[k];
      if (!(std::fabs(d.x) <= 1e150 && std::fabs(d.y) <= 1e150 && std::fabs(d.z) <= 1e150))
        return Status(ErrorCode::kOutOfRange, segment_location(raw, i),
                      "the length of segment " + std::to_string(i) +
                          " overflows a double (control points more than 1e150 apart)");
    }
  }
  glm::dvec3 final_value = raw.points.back();
  if (raw.closed) final_value = raw.points.front();
  if (!segments.empty() && raw.kind != PathKind::kStep) final_value = segments.back().p[3];
  std::vector<double> knots = global_knots(raw, segments.size());
  if (!raw.times.empty() && raw.kind != PathKind::kStep) {
    for (std::size_t i = 0; i < segments.size(); ++i)
      if (Status st = check_time_step(segments[i], knots[i + 1] - knots[i], i + 1); !st) return st;
  }
  return PathBuilderAccess::make(raw, std::move(segments), std::move(knots), final_value, options);
}

}  // namespace pathrail
