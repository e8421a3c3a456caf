#include "pathrail/tools/flatten.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <glm/geometric.hpp>

#include "pathrail/core/assert.hpp"

namespace pathrail {

namespace {

double distance_to_segment(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  double t = len2 > 0.0 ? glm::dot(q - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);  // NaN-free: len2 == 0 gives t = 0
  return glm::length(q - (a + t * ab));
}

// max over u in [0, 1] of 3 u (1 - u) ((1 - u) a + u b) for a, b >= 0: the largest size of a cubic
// Bézier with control points 0, e1, e2, 0 given |e1| = a and |e2| = b (triangle inequality), at
// most 3/4 max(a, b) and 4/9 of it when one is zero.
double bump_max(double a, double b) {
  auto g = [&](double u) { return 3.0 * u * (1.0 - u) * ((1.0 - u) * a + u * b); };
  double best = std::max(g(0.5), 0.0);
  // g'(u) / 3 = 3 (a - b) u^2 + (2 b - 4 a) u + a
  const double qa = 3.0 * (a - b), qb = 2.0 * b - 4.0 * a, qc = a;
  if (qa == 0.0) {
    if (qb != 0.0) {
      const double u = -qc / qb;
      if (u >= 0.0 && u <= 1.0) best = std::max(best, g(u));
    }
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      for (double u : {(-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa)})
        if (u >= 0.0 && u <= 1.0) best = std::max(best, g(u));
    }
  }
  // Guard against rounding in the root: never report less than the sampled maximum, never more
  // than the simple bound.
  best = std::max(best, std::max(g(1.0 / 3.0), g(2.0 / 3.0)));
  return std::min(best * (1.0 + 1e-12), 0.75 * std::max(a, b));
}

double polygon_length(const BezierSegment& s) {
  return glm::length(s.p[1] - s.p[0]) + glm::length(s.p[2] - s.p[1]) + glm::length(s.p[3] - s.p[2]);
}

// How many equal pieces (in u) a piece should be cut into next: 1 when every rule holds, else the
// count the rules' scaling suggests (deviation ~ 1/k^2, length ~ 1/k), in [2, 16].
int pieces_needed(const BezierSegment& s, const FlattenOptions& o) {
  double k = 1.0;
  if (o.tolerance > 0.0) {
    const double f = flatness(s);
    if (!(f <= o.tolerance)) k = std::max(k, std::isfinite(f) ? std::sqrt(f / o.tolerance) : 16.0);
  }
  if (o.max_segment_length > 0.0) {
    const double len = polygon_length(s);
    if (!(len <= o.max_segment_length)) k = std::max(k, std::isfinite(len) ? len / o.max_segment_length : 16.0);
  }
  if (k == 1.0) return 1;
  return static_cast<int>(std::clamp(std::ceil(k), 2.0, 16.0));
}

// Explicit stack instead of recursion. A piece that breaks a rule is cut by de Casteljau into k
// equal pieces (k from pieces_needed), each tested again; pieces narrower than 2^-max_depth in u
// are accepted as they are.
// The result of flatten_into: every rule met, the depth cap hit somewhere, or the vertex budget
// reached (the work stopped there).
enum class Flattened { kMet, kCapped, kOverBudget };

Flattened flatten_into(const BezierSegment& segment, const FlattenOptions& o, double u0, double u1,
                       std::vector<glm::dvec3>* out, std::vector<double>* us) {
  struct Item {
    BezierSegment s;
    double a, b;
  };
  const double min_width = std::ldexp(u1 - u0, -o.max_depth);
  bool met = true;
  std::vector<Item> stack;
  stack.push_back({segment, u0, u1});
  std::vector<Item> pieces;
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    int k = pieces_needed(item.s, o);
    const double width = item.b - item.a;
    if (k > 1 && width * 0.5 < min_width) {
      met = false;
      k = 1;
    }
    if (k > 1) k = static_cast<int>(std::min<double>(k, std::floor(width / min_width)));
    if (k <= 1) {
      if (out->size() >= o.max_points) return Flattened::kOverBudget;
      out->push_back(item.s.p[3]);
      if (us) us->push_back(item.b);
      continue;
    }
    // Cut into k pieces: split off 1/(k - j) of the rest each time; push in reverse so the first
    // piece is processed first.
    pieces.clear();
    BezierSegment rest = item.s;
    for (int j = 0; j < k; ++j) {
      const double a = item.a + width * j / k;
      const double b = j + 1 == k ? item.b : item.a + width * (j + 1) / k;
      BezierSegment piece;
      if (j + 1 < k) split(rest, 1.0 / (k - j), &piece, &rest);
      else piece = rest;
      pieces.push_back({piece, a, b});
    }
    for (std::size_t j = pieces.size(); j-- > 0;) stack.push_back(pieces[j]);
  }
  return met ? Flattened::kMet : Flattened::kCapped;
}

Status over_budget(std::size_t max_points) {
  return Status(ErrorCode::kLimitExceeded, "max_points",
                "the polyline needs more than " + std::to_string(max_points) + " vertices (the budget, max_points)");
}

}  // namespace

double flatness(const BezierSegment& s) noexcept {
  const glm::dvec3 &p0 = s.p[0], &p1 = s.p[1], &p2 = s.p[2], &p3 = s.p[3];
  // The curve lies in the hull of its control points, and distance to the chord segment is convex,
  // so its largest value on the curve is at p1 or p2; the same bound holds chord -> curve since the
  // curve's projection runs continuously from p0 to p3.
  const double hull = std::max(distance_to_segment(p1, p0, p3), distance_to_segment(p2, p0, p3));
  // p(u) - chord(u) is a cubic Bézier with control points 0, e1, e2, 0: see bump_max.
  glm::dvec3 e1 = p1 - (2.0 * p0 + p3) / 3.0;
  glm::dvec3 e2 = p2 - (p0 + 2.0 * p3) / 3.0;
  const glm::dvec3 chord = p3 - p0;
  const double len2 = glm::dot(chord, chord);
  if (len2 > 0.0) {
    // When p1 and p2 project inside the chord, so does the whole curve (hull), and only the parts
    // of e1, e2 across the chord count: distance to the chord's line is then distance to the chord.
    const double t1 = glm::dot(p1 - p0, chord) / len2, t2 = glm::dot(p2 - p0, chord) / len2;
    if (t1 >= 0.0 && t1 <= 1.0 && t2 >= 0.0 && t2 <= 1.0) {
      e1 -= (glm::dot(e1, chord) / len2) * chord;
      e2 -= (glm::dot(e2, chord) / len2) * chord;
    }
  }
  const double param = bump_max(glm::length(e1), glm::length(e2));
  return std::min(hull, param);
}

bool flatten_segment(const BezierSegment& segment, const FlattenOptions& options, std::vector<glm::dvec3>* out,
                     std::vector<double>* us) {
  PATHRAIL_ASSERT(validate_flatten_options(options).ok(), "flatten_segment: invalid options");
  return flatten_into(segment, options, 0.0, 1.0, out, us) == Flattened::kMet;
}

Status validate_flatten_options(const FlattenOptions& o) {
  if (!std::isfinite(o.tolerance) || o.tolerance < 0.0)
    return Status(ErrorCode::kOutOfRange, "tolerance", "the tolerance must be a finite number >= 0");
  if (!std::isfinite(o.max_segment_length) || o.max_segment_length < 0.0)
    return Status(ErrorCode::kOutOfRange, "max_segment_length", "the maximum segment length must be a finite number >= 0");
  if (o.tolerance == 0.0 && o.max_segment_length == 0.0)
    return Status(ErrorCode::kOutOfRange, "tolerance", "give a tolerance > 0 or a maximum segment length > 0");
  if (o.max_depth < 0 || o.max_depth > 40)
    return Status(ErrorCode::kOutOfRange, "max_depth", "the depth cap must be in [0, 40]");
  return Status();
}

namespace {
Status check_drawable(const BakedPath& path) {
  if (path.kind() == PathKind::kStep || path.segment_count() == 0)
    return Status(ErrorCode::kUnsupported, "kind",
                  "path '" + path.name() + "' is a step path: it jumps from key to key, so it has no polyline");
  return Status();
}
}  // namespace

Result<Polyline> flatten_path(const BakedPath& path, const FlattenOptions& options) {
  Status st = validate_flatten_options(options);
  if (!st) return st;
  st = check_drawable(path);
  if (!st) return st;
  if (options.max_points < 1) return over_budget(options.max_points);
  Polyline line;
  line.points.push_back(path.segments().front().p[0]);
  line.params.push_back(0.0);
  std::vector<double> us;
  for (std::size_t i = 0; i < path.segment_count(); ++i) {
    us.clear();
    const std::size_t first = line.points.size();
    const Flattened f = flatten_into(path.segments()[i], options, 0.0, 1.0, &line.points, &us);
    if (f == Flattened::kOverBudget) return over_budget(options.max_points);
    if (f == Flattened::kCapped) line.rules_met = false;
    for (std::size_t k = 0; k < us.size(); ++k) line.params.push_back(static_cast<double>(i) + us[k]);
    PATHRAIL_ASSERT(line.points.size() == first + us.size(), "flatten: one parameter per vertex");
  }
  return line;
}

std::size_t uniform_steps_for_tolerance(const BezierSegment& s, double tolerance) noexcept {
  const double m = 6.0 * std::max(glm::length(s.p[0] - 2.0 * s.p[1] + s.p[2]), glm::length(s.p[1] - 2.0 * s.p[2] + s.p[3]));
  if (!(tolerance > 0.0) || !(m > 0.0)) return 1;
  const double steps = std::ceil(std::sqrt(m / (8.0 * tolerance)));
  if (!(steps < 1e9)) return 1000000000;
  return std::max<std::size_t>(1, static_cast<std::size_t>(steps));
}

std::size_t uniform_point_count(const BakedPath& path, double tolerance) noexcept {
  if (path.kind() == PathKind::kStep || path.segment_count() == 0) return 0;
  std::size_t count = 1;
  for (std::size_t i = 0; i < path.segment_count(); ++i) {
    const std::size_t steps = uniform_steps_for_tolerance(path.segments()[i], tolerance);
    if (steps > SIZE_MAX - count) return SIZE_MAX;
    count += steps;
  }
  return count;
}

Result<Polyline> flatten_path_uniform(const BakedPath& path, double tolerance, std::size_t max_points) {
  if (!std::isfinite(tolerance) || !(tolerance > 0.0))
    return Status(ErrorCode::kOutOfRange, "tolerance", "the tolerance must be a finite number > 0");
  Status st = check_drawable(path);
  if (!st) return st;
  // Segments x steps (each step up to 1e9) is made only when it fits the budget.
  if (uniform_point_count(path, tolerance) > max_points) return over_budget(max_points);
  Polyline line;
  line.points.push_back(path.segments().front().p[0]);
  line.params.push_back(0.0);
  for (std::size_t i = 0; i < path.segment_count(); ++i) {
    const BezierSegment& s = path.segments()[i];
    const std::size_t steps = uniform_steps_for_tolerance(s, tolerance);
    for (std::size_t k = 1; k <= steps; ++k) {
      const double u = static_cast<double>(k) / static_cast<double>(steps);
      line.points.push_back(evaluate(s, u));
      line.params.push_back(static_cast<double>(i) + u);
    }
  }
  return line;
}

}  // namespace pathrail
