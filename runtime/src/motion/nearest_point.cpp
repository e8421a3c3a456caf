#include "pathrail/motion/nearest_point.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

using detail::dot;
using detail::finite3;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A polynomial c[0] + c[1] u + ... + c[deg] u^deg of degree at most 6.
struct Poly {
  std::array<double, 7> c{};
  int deg = 0;
};

double poly_eval(const Poly& p, double u) noexcept {
  double r = p.c[static_cast<std::size_t>(p.deg)];
  for (int i = p.deg - 1; i >= 0; --i) r = r * u + p.c[static_cast<std::size_t>(i)];
  return r;
}

Poly poly_derivative(const Poly& p) noexcept {
  Poly d;
  d.deg = p.deg > 0 ? p.deg - 1 : 0;
  for (int i = 1; i <= p.deg; ++i) d.c[static_cast<std::size_t>(i - 1)] = i * p.c[static_cast<std::size_t>(i)];
  return d;
}

// Drops exactly-zero leading coefficients.
void poly_trim(Poly* p) noexcept {
  while (p->deg > 0 && p->c[static_cast<std::size_t>(p->deg)] == 0.0) --p->deg;
}

struct Solver {
  const ProjectOptions* options;
  int newton = 0;

  // The root of p in [l, r], where p(l) and p(r) have opposite signs and p is monotone: Newton steps
  // kept in the bracket, bisection when a step leaves it or does not halve it.
  double polish(const Poly& p, const Poly& dp, double l, double r, double fl) noexcept {
    double u = 0.5 * (l + r);
    double last_width = r - l;
    for (int it = 0; it < options->max_iterations; ++it) {
      const double f = poly_eval(p, u);
      if (f == 0.0) return u;
      if ((f < 0.0) == (fl < 0.0)) {
        l = u;
        fl = f;
      } else {
        r = u;
      }
      if (r - l <= options->u_tolerance) break;
      const double df = poly_eval(dp, u);
      double next = df != 0.0 ? u - f / df : l - 1.0;
      if (!(next > l && next < r) || std::fabs(next - u) > 0.5 * last_width) {
        next = 0.5 * (l + r);  // bisection fallback
      } else {
        ++newton;
        if (std::fabs(next - u) <= options->u_tolerance) return next;
      }
      last_width = std::fabs(next - u);
      u = next;
    }
    return 0.5 * (l + r);
  }

  // The real roots of p in the open interval (a, b), ascending, written to out (at most p.deg of
  // them); returns how many. Recursion on derivatives: p is monotone between the roots of p'.
  int roots(Poly p, double a, double b, double* out) noexcept {
    poly_trim(&p);
    if (p.deg <= 0) return 0;
    if (p.deg == 1) {
      const double u = -p.c[0] / p.c[1];
      if (u > a && u < b) {
        out[0] = u;
        return 1;
      }
      return 0;
    }
    const Poly dp = poly_derivative(p);
    double crit[6];
    const int m = roots(dp, a, b, crit);
    int count = 0;
    double l = a;
    double fl = poly_eval(p, a);
    for (int k = 0; k <= m; ++k) {
      const double r = k < m ? crit[k] : b;
      const double fr = poly_eval(p, r);
      if (k > 0 && fl == 0.0) out[count++] = l;  // a double root at a critical point
      if ((fl < 0.0 && fr > 0.0) || (fl > 0.0 && fr < 0.0)) out[count++] = polish(p, dp, l, r, fl);
      l = r;
      fl = fr;
    }
    return count;
  }
};

// Half the derivative of |q(u)|^2 for q(u) = a0 + a1 u + a2 u^2 + a3 u^3: g = q . q' (degree 5).
Poly half_square_derivative(const std::array<glm::dvec3, 4>& a) noexcept {
  Poly g;
  g.deg = 5;
  for (int i = 1; i <= 3; ++i) {
    for (int j = 0; j <= 3; ++j) {
      const glm::dvec3& ai = a[static_cast<std::size_t>(i)];
      const glm::dvec3& aj = a[static_cast<std::size_t>(j)];
      g.c[static_cast<std::size_t>(i + j - 1)] += i * (ai.x * aj.x + ai.y * aj.y + ai.z * aj.z);
    }
  }
  return g;
}

double box_distance2(const BezierSegment& s, const glm::dvec3& x) noexcept {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    double lo = s.p[0][k], hi = s.p[0][k];
    for (int i = 1; i < 4; ++i) {
      lo = std::min(lo, s.p[static_cast<std::size_t>(i)][k]);
      hi = std::max(hi, s.p[static_cast<std::size_t>(i)][k]);
    }
    const double e = x[k] < lo ? lo - x[k] : (x[k] > hi ? x[k] - hi : 0.0);
    d2 += e * e;
  }
  return d2;
}

// Visits the candidate points of segment `index` restricted to u in [ua, ub], in ascending u: both
// ends and the interior critical points of |p(u) - x|^2; visit(u, f, is_min) where is_min is false
// for an interior local maximum.
template <typename Visit>
void segment_candidates(const BezierSegment& s, const glm::dvec3& x, double ua, double ub, Solver* solver,
                        Visit&& visit) noexcept {
  std::array<glm::dvec3, 4> a = to_power_basis(s);
  a[0] -= x;
  const Poly g = half_square_derivative(a);
  const Poly dg = poly_derivative(g);
  double r[5];
  const int m = solver->roots(g, ua, ub, r);
  auto f_at = [&](double u) {
    const glm::dvec3 q = evaluate(s, u) - x;
    return dot(q, q);
  };
  visit(ua, f_at(ua), true);
  for (int k = 0; k < m; ++k) visit(r[k], f_at(r[k]), poly_eval(dg, r[k]) >= 0.0);
  if (ub > ua) visit(ub, f_at(ub), true);
}

struct Best {
  double f = kInf;
  SegmentLocation at{};
};

// Searches segments first.segment .. last.segment (ascending, no wrap) between the two locations.
void search_range(const BakedPath& path, const glm::dvec3& x, SegmentLocation first, SegmentLocation last,
                  double bound, Solver* solver, Best* best, int* examined) noexcept {
  const auto& segments = path.segments();
  for (std::size_t i = first.segment; i <= last.segment; ++i) {
    const BezierSegment& s = segments[i];
    if (box_distance2(s, x) > std::min(bound, best->f)) continue;
    ++*examined;
    const double ua = i == first.segment ? first.u : 0.0;
    const double ub = i == last.segment ? last.u : 1.0;
    segment_candidates(s, x, ua, ub, solver, [&](double u, double f, bool) {
      if (f < best->f) {
        best->f = f;
        best->at = SegmentLocation{i, u};
      }
    });
  }
}

Projection finish(const BakedPath& path, const glm::dvec3& x, const Best& best, const Solver& solver,
                  int examined) noexcept {
  Projection out;
  out.location = best.at;
  const std::size_t n = path.segment_count();
  if (path.closed() && best.at.segment + 1 == n && best.at.u >= 1.0) out.location = SegmentLocation{0, 0.0};
  out.point = path.position(out.location);
  const glm::dvec3 q = out.point - x;
  out.squared_distance = dot(q, q);
  out.distance = path.distance_of(out.location);
  if (path.closed() && out.distance >= path.length()) out.distance = 0.0;
  out.newton_iterations = solver.newton;
  out.segments_examined = examined;
  return out;
}

Projection project_step(const BakedPath& path, const glm::dvec3& x) noexcept {
  Projection out;
  const std::size_t n = path.segment_count();
  double best = kInf;
  for (std::size_t i = 0; i <= n; ++i) {
    const SegmentLocation at = i < n ? SegmentLocation{i, 0.0} : SegmentLocation{n == 0 ? 0 : n - 1, 1.0};
    const glm::dvec3 p = i < n ? path.segments()[i].p[0] : path.end_point();
    const glm::dvec3 q = p - x;
    const double f = dot(q, q);
    if (f < best || (i == 0)) {
      best = f;
      out.location = at;
      out.point = p;
      out.squared_distance = f;
    }
  }
  return out;
}

double wrap_distance(double d, double length) noexcept {
  if (!std::isfinite(d)) return 0.0;
  double r = std::fmod(d, length);
  if (r < 0.0) r += length;
  if (r >= length) r = 0.0;
  return r;
}

}  // namespace

Projection project(const BakedPath& path, const glm::dvec3& point, const ProjectOptions& options) noexcept {
  if (path.kind() == PathKind::kStep || path.segment_count() == 0) return project_step(path, point);
  const std::size_t n = path.segment_count();
  Solver solver{&options};
  if (!finite3(point)) {
    Best b;
    b.at = SegmentLocation{0, 0.0};
    Projection out = finish(path, point, b, solver, 0);
    return out;
  }
  // An upper bound from the knots, so that pruning bites from the first segment on.
  double bound = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 q = path.segments()[i].p[0] - point;
    bound = std::min(bound, dot(q, q));
  }
  {
    const glm::dvec3 q = path.segments()[n - 1].p[3] - point;
    bound = std::min(bound, dot(q, q));
  }
  Best best;
  int examined = 0;
  search_range(path, point, SegmentLocation{0, 0.0}, SegmentLocation{n - 1, 1.0}, bound, &solver, &best, &examined);
  return finish(path, point, best, solver, examined);
}

Projection project_between(const BakedPath& path, const glm::dvec3& point, double from_distance,
                           double to_distance, const ProjectOptions& options) noexcept {
  if (path.kind() == PathKind::kStep || path.segment_count() == 0) return project_step(path, point);
  const std::size_t n = path.segment_count();
  const double length = path.length();
  Solver solver{&options};
  Best best;
  int examined = 0;
  const SegmentLocation end{n - 1, 1.0};
  if (path.closed() && length > 0.0) {
    const double a = wrap_distance(from_distance, length);
    const double b = wrap_distance(to_distance, length);
    const SegmentLocation la = path.locate_distance_exact(a);
    const SegmentLocation lb = path.locate_distance_exact(b);
    if (a <= b) {
      search_range(path, point, la, lb, kInf, &solver, &best, &examined);
    } else {  // through the seam
      search_range(path, point, la, end, kInf, &solver, &best, &examined);
      search_range(path, point, SegmentLocation{0, 0.0}, lb, kInf, &solver, &best, &examined);
    }
  } else {
    double a = std::isfinite(from_distance) ? std::clamp(from_distance, 0.0, length) : 0.0;
    double b = std::isfinite(to_distance) ? std::clamp(to_distance, 0.0, length) : 0.0;
    if (a > b) std::swap(a, b);
    const SegmentLocation la = path.locate_distance_exact(a);
    const SegmentLocation lb = b >= length ? end : path.locate_distance_exact(b);
    search_range(path, point, la, lb, kInf, &solver, &best, &examined);
  }
  return finish(path, point, best, solver, examined);
}

Projection project_ray(const BakedPath& path, const glm::dvec3& origin, const glm::dvec3& direction,
                       const ProjectOptions& options) noexcept {
  const double dlen = std::sqrt(dot(direction, direction));
  if (!(dlen > 0.0) || !std::isfinite(dlen)) return project(path, origin, options);
  const glm::dvec3 d = direction / dlen;
  auto ray_distance2 = [&](const glm::dvec3& p, double* t) {
    const glm::dvec3 q = p - origin;
    const double s = dot(q, d);
    *t = std::max(s, 0.0) / dlen;
    if (s <= 0.0) return dot(q, q);
    const glm::dvec3 perp = q - s * d;
    return dot(perp, perp);
  };
  Projection out;
  double best = kInf;
  double best_t = 0.0;
  SegmentLocation best_at{};
  Solver solver{&options};
  auto consider = [&](std::size_t i, double u, const glm::dvec3& p) {
    double t = 0.0;
    const double f = ray_distance2(p, &t);
    if (f < best) {
      best = f;
      best_t = t;
      best_at = SegmentLocation{i, u};
    }
  };
  if (path.kind() == PathKind::kStep || path.segment_count() == 0) {
    const std::size_t n = path.segment_count();
    for (std::size_t i = 0; i < n; ++i) consider(i, 0.0, path.segments()[i].p[0]);
    consider(n == 0 ? 0 : n - 1, n == 0 ? 0.0 : 1.0, path.end_point());
    out.location = best_at;
    out.point = path.position(best_at);
    out.squared_distance = best;
    out.ray_t = best_t;
    return out;
  }
  const auto& segments = path.segments();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const BezierSegment& s = segments[i];
    std::array<glm::dvec3, 4> a = to_power_basis(s);
    a[0] -= origin;
    // Along the ray: s(u) = q . d (cubic); across it: the perpendicular curve, a cubic too.
    Poly along;
    along.deg = 3;
    std::array<glm::dvec3, 4> perp{};
    for (std::size_t k = 0; k < 4; ++k) {
      along.c[k] = dot(a[k], d);
      perp[k] = a[k] - along.c[k] * d;
    }
    double r[5];
    consider(i, 0.0, s.p[0]);
    consider(i, 1.0, s.p[3]);
    int m = solver.roots(along, 0.0, 1.0, r);  // where the closest ray point switches to the origin
    for (int k = 0; k < m; ++k) consider(i, r[k], evaluate(s, r[k]));
    m = solver.roots(half_square_derivative(perp), 0.0, 1.0, r);  // minima of the distance to the line
    for (int k = 0; k < m; ++k) consider(i, r[k], evaluate(s, r[k]));
    m = solver.roots(half_square_derivative(a), 0.0, 1.0, r);  // minima of the distance to the origin
    for (int k = 0; k < m; ++k) consider(i, r[k], evaluate(s, r[k]));
  }
  Best b;
  b.f = best;
  b.at = best_at;
  out = finish(path, origin, b, solver, static_cast<int>(segments.size()));
  double t = 0.0;
  out.squared_distance = ray_distance2(out.point, &t);
  out.ray_t = t;
  return out;
}

std::size_t count_near_minima(const BakedPath& path, const glm::dvec3& point, double best, double tolerance,
                              double separation, double* out, std::size_t capacity,
                              const ProjectOptions& options) noexcept {
  if (path.kind() == PathKind::kStep || path.segment_count() == 0 || !finite3(point)) return 1;
  const double limit_root = std::sqrt(std::max(best, 0.0)) + std::max(tolerance, 0.0);
  const double limit = limit_root * limit_root;
  const double length = path.length();
  Solver solver{&options};
  // A cluster is the minima within `separation` of its first one (not a chain of neighbours: the
  // evenly spaced minima round a circle's center must count as many clusters, not one).
  std::size_t clusters = 0;
  double first = 0.0, anchor = -kInf;
  const auto& segments = path.segments();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (box_distance2(segments[i], point) > limit) continue;
    segment_candidates(segments[i], point, 0.0, 1.0, &solver, [&](double u, double f, bool is_min) {
      if (!is_min || f > limit) return;
      const double d = path.distance_of(SegmentLocation{i, u});
      if (clusters == 0 || d - anchor > separation) {
        if (clusters < capacity && out != nullptr) out[clusters] = d;
        if (clusters == 0) first = d;
        anchor = d;
        ++clusters;
      }
    });
  }
  // On a closed path, the last cluster may lie within `separation` of the first through the seam.
  if (path.closed() && clusters >= 2 && first + length - anchor <= separation) --clusters;
  return clusters == 0 ? 1 : clusters;
}

TrackResult PathTracker::update(const BakedPath& path, const glm::dvec3& target) noexcept {
  const double length = path.length();
  const double window = options_.window > 0.0 ? options_.window : 0.05 * length;
  const double margin = options_.jump_margin > 0.0 ? options_.jump_margin : 0.01 * length;
  const double ambiguity = options_.ambiguity_tolerance > 0.0 ? options_.ambiguity_tolerance : 1e-3 * length;
  TrackResult result;
  result.global = project(path, target, options_.project);
  result.near_minima =
      count_near_minima(path, target, result.global.squared_distance, ambiguity, window, nullptr, 0, options_.project);
  result.ambiguous = result.near_minima >= 2;
  if (!has_last_ || !(length > 0.0)) {
    result.projection = result.global;
    result.jumped = !has_last_;
    has_last_ = true;
    pending_ = 0;
    last_distance_ = result.projection.distance;
    return result;
  }
  const bool whole = path.closed() ? 2.0 * window >= length : window >= length;
  const Projection local = whole ? result.global
                                 : project_between(path, target, last_distance_ - window, last_distance_ + window,
                                                   options_.project);
  double gap = std::fabs(result.global.distance - last_distance_);
  if (path.closed()) gap = std::min(gap, length - gap);
  const bool better = gap > window && std::sqrt(result.global.squared_distance) <
                                          std::sqrt(local.squared_distance) - margin;
  pending_ = better ? pending_ + 1 : 0;
  if (pending_ >= std::max(options_.jump_frames, 1)) {
    result.projection = result.global;
    result.jumped = true;
    pending_ = 0;
  } else {
    result.projection = local;
  }
  last_distance_ = result.projection.distance;
  return result;
}

}  // namespace pathrail
