#include "pathrail/path/baked_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "detail/arc_length_quadrature.hpp"
#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

// Wraps x into [lo, lo + period) by floor-modulo; a rounding result of exactly lo + period maps to lo.
double wrap_into(double x, double lo, double period) noexcept {
  if (x >= lo && x < lo + period) return x;  // untouched, so knot times stay exact
  double r = x - lo;
  r -= period * std::floor(r / period);
  if (!(r < period) || r < 0.0) r = 0.0;
  return lo + r;
}

// |v| that keeps its digits at any magnitude (a unit vector made with it has length 1).
double norm(const glm::dvec3& v) { return detail::safe_norm(v); }

// Size of a segment's control polygon, the scale below which a derivative counts as zero.
double control_extent(const BezierSegment& s) {
  return std::max({norm(s.p[1] - s.p[0]), norm(s.p[2] - s.p[1]), norm(s.p[3] - s.p[2]), norm(s.p[3] - s.p[0])});
}

// Direction of travel on one segment at u: the first derivative or, where it vanishes, the next
// non-zero term of the hodograph (the second derivative looking ahead, its negative arriving at
// u = 1, then the third). Zero if the segment is constant.
glm::dvec3 segment_direction(const BezierSegment& s, double u) {
  const double tiny = 1e-12 * control_extent(s);
  if (!(tiny > 0.0)) return glm::dvec3(0.0);
  const SegmentDerivatives d = evaluate_derivatives(s, u);
  double length = norm(d.d1);
  if (length > tiny) return detail::safe_unit(d.d1, length);
  length = norm(d.d2);
  if (length > tiny) return (u >= 1.0 ? -1.0 : 1.0) * detail::safe_unit(d.d2, length);
  length = norm(d.d3);
  if (length > tiny) return detail::safe_unit(d.d3, length);
  return glm::dvec3(0.0);
}

// |v|_1 = |x| + |y| + |z| >= |v|: a bound of a difference's length without a square root.
double l1_norm(const glm::dvec3& v) { return std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z); }

// segment_direction's first branch where it is sure to be taken, without measuring the control
// polygon: when |d1| exceeds twice the threshold computed from L1 bounds of the polygon's sides
// (each >= the side's length), it exceeds segment_direction's own threshold 1e-12 * extent too,
// so the result is bit for bit segment_direction's. False where that is not sure (then call it).
bool clear_direction(const BezierSegment& s, double u, glm::dvec3* out) {
  const glm::dvec3 q0 = s.p[1] - s.p[0];
  const glm::dvec3 q1 = s.p[2] - s.p[1];
  const glm::dvec3 q2 = s.p[3] - s.p[2];
  const double bound = std::max({l1_norm(q0), l1_norm(q1), l1_norm(q2), l1_norm(s.p[3] - s.p[0])});
  // Below 1e-290 the threshold's product could underflow where segment_direction's does not.
  if (!(bound >= 1e-290 && bound <= 1e290)) return false;
  const double v = 1.0 - u;
  // evaluate_derivatives' d1, written the same way so it rounds the same.
  const glm::dvec3 d1 = 3.0 * (v * v * q0 + 2.0 * v * u * q1 + u * u * q2);
  const double length = norm(d1);
  if (!(length > 2e-12 * bound)) return false;
  *out = detail::safe_unit(d1, length);
  return true;
}

}  // namespace

glm::dvec3 BakedPath::start_point() const noexcept {
  return (arc_.segment_count() == 0) ? final_value_ : arc_.segment(0).p[0];
}

glm::dvec3 BakedPath::end_point() const noexcept { return final_value_; }

SegmentLocation BakedPath::locate_time(double time) const noexcept {
  const std::size_t n = arc_.segment_count();
  if (n == 0) return {};
  const double first = knots_.front();
  const double last = knots_.back();
  if (std::isnan(time)) time = first;
  if (closed_) {
    time = std::isfinite(time) ? wrap_into(time, first, last - first) : first;
  } else {
    if (time <= first) return {0, 0.0};
    if (time >= last) return {n - 1, 1.0};
  }
  // The segment i with knots[i] <= time < knots[i + 1].
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), time);
  std::size_t i = static_cast<std::size_t>(it - knots_.begin());
  i = i == 0 ? 0 : i - 1;
  if (i >= n) return {n - 1, 1.0};
  const double u = (time - knots_[i]) / (knots_[i + 1] - knots_[i]);
  return {i, std::clamp(u, 0.0, 1.0)};
}

SegmentLocation BakedPath::locate_param(double param) const noexcept {
  const std::size_t n = arc_.segment_count();
  if (n == 0) return {};
  const double count = static_cast<double>(n);
  if (std::isnan(param)) param = 0.0;
  if (closed_) {
    param = std::isfinite(param) ? wrap_into(param, 0.0, count) : 0.0;
  } else {
    if (param <= 0.0) return {0, 0.0};
    if (param >= count) return {n - 1, 1.0};
  }
  const double whole = std::floor(param);
  std::size_t i = static_cast<std::size_t>(whole);  // param in [0, n): safe to convert
  if (i >= n) return {n - 1, 1.0};
  return {i, param - whole};
}

double BakedPath::param_of(SegmentLocation at) const noexcept {
  return static_cast<double>(at.segment) + at.u;
}

SegmentLocation BakedPath::locate_distance(double distance) const noexcept {
  const double total = length();
  if (closed_ && total > 0.0) distance = std::isfinite(distance) ? wrap_into(distance, 0.0, total) : 0.0;
  SegmentLocation at;
  arc_.locate(distance, &at.segment, &at.u);
  return at;
}

SegmentLocation BakedPath::locate_distance(double distance, DistanceCursor* cursor) const noexcept {
  const double total = length();
  if (closed_ && total > 0.0) distance = std::isfinite(distance) ? wrap_into(distance, 0.0, total) : 0.0;
  SegmentLocation at;
  arc_.locate(distance, cursor, &at.segment, &at.u);
  return at;
}

SegmentLocation BakedPath::locate_distance_exact(double distance) const noexcept {
  const double total = length();
  if (closed_ && total > 0.0) distance = std::isfinite(distance) ? wrap_into(distance, 0.0, total) : 0.0;
  SegmentLocation at;
  arc_.locate_exact(distance, &at.segment, &at.u);
  return at;
}

double BakedPath::distance_of(SegmentLocation at) const noexcept {
  if ((arc_.segment_count() == 0)) return 0.0;
  const std::vector<double>& knots = arc_.knot_distances();
  if (at.u <= 0.0) return knots[at.segment];
  if (at.u >= 1.0) return knots[at.segment + 1];
  if (kind_ == PathKind::kStep) return knots[at.segment];
  const double partial = detail::segment_arc_length(arc_.segment(at.segment), 1e-13, 0.0, at.u);
  return std::min(knots[at.segment] + partial, knots[at.segment + 1]);
}

glm::dvec3 BakedPath::unit_tangent(SegmentLocation at) const noexcept {
  const std::size_t n = arc_.segment_count();
  if (n == 0 || kind_ == PathKind::kStep) return glm::dvec3(0.0);
  glm::dvec3 t;
  if (clear_direction(arc_.segment(at.segment), at.u, &t)) return t;
  t = segment_direction(arc_.segment(at.segment), at.u);
  if (t != glm::dvec3(0.0)) return t;
  // A segment that does not move: borrow the direction from the nearest segment that does, ahead
  // first (wrapping on a closed path), then behind.
  for (std::size_t k = 1; k < n; ++k) {
    if (at.segment + k < n || closed_) {
      t = segment_direction(arc_.segment((at.segment + k) % n), 0.0);
      if (t != glm::dvec3(0.0)) return t;
    }
    if (at.segment >= k || closed_) {
      t = segment_direction(arc_.segment((at.segment + n - k) % n), 1.0);
      if (t != glm::dvec3(0.0)) return t;
    }
  }
  return glm::dvec3(0.0);
}

PathPoint BakedPath::evaluate_distance(double distance) const noexcept {
  const SegmentLocation at = locate_distance(distance);
  const SegmentDerivatives d = derivatives(at);
  PathPoint p;
  p.position = d.position;
  p.d1 = unit_tangent(at);
  const double speed2 = d.d1.x * d.d1.x + d.d1.y * d.d1.y + d.d1.z * d.d1.z;
  if (speed2 > 0.0 && kind_ != PathKind::kStep) {
    const double along = d.d2.x * p.d1.x + d.d2.y * p.d1.y + d.d2.z * p.d1.z;
    const glm::dvec3 k = (d.d2 - along * p.d1) / speed2;
    if (std::isfinite(k.x + k.y + k.z)) p.d2 = k;
  }
  return p;
}

double BakedPath::time_of(SegmentLocation at) const noexcept {
  if ((arc_.segment_count() == 0)) return knots_.front();
  const double a = knots_[at.segment];
  const double b = knots_[at.segment + 1];
  if (at.u >= 1.0) return b;
  return a + at.u * (b - a);
}

glm::dvec3 BakedPath::position(SegmentLocation at) const noexcept {
  const std::size_t n = arc_.segment_count();
  if (n == 0) return final_value_;
  PATHRAIL_ASSERT(at.segment < n, "segment index out of range");
  if (kind_ == PathKind::kStep) {
    if (at.u >= 1.0) return at.segment + 1 < n ? arc_.segment(at.segment + 1).p[0] : final_value_;
    return arc_.segment(at.segment).p[0];
  }
  return evaluate(arc_.segment(at.segment), at.u);
}

void BakedPath::position_and_tangent(SegmentLocation at, const DistanceCursor* cursor, glm::dvec3* position,
                                     glm::dvec3* tangent) const noexcept {
  const BezierSegment* s = cursor && kind_ != PathKind::kStep ? arc_.cursor_segment(*cursor, at.segment) : nullptr;
  if (!s) {
    *position = this->position(at);
    *tangent = unit_tangent(at);
    return;
  }
  *position = evaluate(*s, at.u);
  if (!clear_direction(*s, at.u, tangent)) *tangent = unit_tangent(at);
}

void BakedPath::positions_at_distances(double first, double step, std::size_t count, glm::dvec3* out) const noexcept {
  DistanceCursor cursor;
  constexpr std::size_t kRun = 256;
  double u[kRun];
  std::size_t k = 0;
  while (k < count) {
    // One sample as a single call makes it (it may wrap, clamp or move the cursor on), then the
    // distances that follow it inside the same sub-interval: their u as the single calls find
    // them (bit for bit), in one pass, and their positions in another, by Horner's rule on the
    // segment's power basis (within rounding of de Casteljau; exact at u = 0 and u = 1).
    out[k] = position(locate_distance(first + static_cast<double>(k) * step, &cursor));
    ++k;
    const BezierSegment* s = kind_ != PathKind::kStep ? arc_.cursor_segment(cursor, cursor.segment) : nullptr;
    if (!s) continue;
    const std::array<glm::dvec3, 4> c = to_power_basis(*s);
    for (;;) {
      const std::size_t n = arc_.locate_run(cursor, first, step, k, std::min(count, k + kRun), u);
      for (std::size_t j = 0; j < n; ++j) {
        const double t = u[j];
        glm::dvec3& p = out[k + j];
        p.x = ((c[3].x * t + c[2].x) * t + c[1].x) * t + c[0].x;
        p.y = ((c[3].y * t + c[2].y) * t + c[1].y) * t + c[0].y;
        p.z = ((c[3].z * t + c[2].z) * t + c[1].z) * t + c[0].z;
        if (t == 1.0) p = s->p[3];  // the segment's end exactly
      }
      k += n;
      if (n < kRun) break;
    }
  }
}

SegmentDerivatives BakedPath::derivatives(SegmentLocation at) const noexcept {
  if ((arc_.segment_count() == 0) || kind_ == PathKind::kStep) {
    SegmentDerivatives d;
    d.position = position(at);
    return d;
  }
  PATHRAIL_ASSERT(at.segment < arc_.segment_count(), "segment index out of range");
  return evaluate_derivatives(arc_.segment(at.segment), at.u);
}

PathPoint BakedPath::evaluate_param(double param) const noexcept {
  const SegmentDerivatives d = derivatives(locate_param(param));
  return {d.position, d.d1, d.d2, d.d3};
}

PathPoint BakedPath::evaluate_time(double time) const noexcept {
  const SegmentLocation at = locate_time(time);
  const SegmentDerivatives d = derivatives(at);
  if ((arc_.segment_count() == 0)) return {d.position, d.d1, d.d2, d.d3};
  const double k = 1.0 / (knots_[at.segment + 1] - knots_[at.segment]);  // du/dt
  // Zero stays zero: a step path's derivatives over a denormal time step (k = inf) are 0, not NaN.
  // (For the other kinds build_path refuses time steps whose derivatives would overflow.)
  const auto per_second = [](glm::dvec3 v, double factor) {
    for (int i = 0; i < 3; ++i)
      if (v[i] != 0.0) v[i] *= factor;
    return v;
  };
  return {d.position, per_second(d.d1, k), per_second(d.d2, k * k), per_second(d.d3, k * k * k)};
}

}  // namespace pathrail
