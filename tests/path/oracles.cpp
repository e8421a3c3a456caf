#include "oracles.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "pathrail/tools/basis.hpp"

using namespace pathrail;

namespace oracle {

glm::dvec3 barry_goldman(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3,
                         double t0, double t1, double t2, double t3, double t) {
  const glm::dvec3 a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
  const glm::dvec3 a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
  const glm::dvec3 a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
  const glm::dvec3 b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
  const glm::dvec3 b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
  return (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
}

namespace {

// Point e of the path for e in -1 .. count, with the kind's phantom rule at open ends.
glm::dvec3 point_at(const RawPath& raw, long e, bool reflect) {
  const long count = static_cast<long>(raw.points.size());
  if (raw.closed) return raw.points[static_cast<std::size_t>(((e % count) + count) % count)];
  if (e < 0) return reflect ? 2.0 * raw.points[0] - raw.points[1] : raw.points[0];
  if (e >= count) return reflect ? 2.0 * raw.points[count - 1] - raw.points[count - 2] : raw.points[count - 1];
  return raw.points[static_cast<std::size_t>(e)];
}

double knot_value(const RawPath& raw, const std::vector<double>& knots, long e) {
  // knots holds the n + 1 real knots; phantoms mirror the neighbouring interval (periodic if closed).
  const long n = static_cast<long>(knots.size()) - 1;
  if (e < 0) return raw.closed ? knots[0] - (knots[n] - knots[n - 1]) : knots[0] - (knots[1] - knots[0]);
  if (e > n) return raw.closed ? knots[n] + (knots[1] - knots[0]) : knots[n] + (knots[n] - knots[n - 1]);
  return knots[static_cast<std::size_t>(e)];
}

std::vector<double> catmull_rom_knots(const RawPath& raw, double alpha) {
  const std::size_t n = raw.segment_count();
  std::vector<double> knots(n + 1, 0.0);
  if (!raw.times.empty()) return raw.times;
  for (std::size_t i = 1; i <= n; ++i) {
    const double d = glm::length(point_at(raw, (long)i, true) - point_at(raw, (long)i - 1, true));
    knots[i] = knots[i - 1] + std::pow(d, alpha);
  }
  return knots;
}

// Tangent per unit knot at point i by the non-uniform formula, times 2 s.
glm::dvec3 catmull_rom_tangent(const RawPath& raw, const std::vector<double>& knots, long i) {
  const bool reflect = raw.ends == EndMode::kReflect || raw.kind == PathKind::kHermite;
  const glm::dvec3 pm = point_at(raw, i - 1, reflect), p = point_at(raw, i, reflect), pp = point_at(raw, i + 1, reflect);
  const double tm = knot_value(raw, knots, i - 1), t = knot_value(raw, knots, i), tp = knot_value(raw, knots, i + 1);
  const glm::dvec3 v = (p - pm) / (t - tm) - (pp - pm) / (tp - tm) + (pp - p) / (tp - t);
  return 2.0 * raw.tension * v;
}

glm::dvec3 hermite_segment(const RawPath& raw, const std::vector<double>& knots, std::size_t i, double u) {
  const std::size_t count = raw.points.size();
  const std::size_t j = (i + 1) % count;
  const double span = knots[i + 1] - knots[i];
  glm::dvec3 r0, r3;
  if (!raw.tangents.empty()) {
    r0 = raw.tangents[i];
    r3 = raw.tangents[j];
  } else if (!raw.out_tangents.empty()) {
    r0 = raw.out_tangents[i];
    r3 = raw.in_tangents[j];
  } else {
    r0 = catmull_rom_tangent(raw, knots, (long)i);
    r3 = catmull_rom_tangent(raw, knots, (long)i + 1);
  }
  const Geometry4 g = {raw.points[i], raw.points[j], span * r0, span * r3};
  return evaluate_basis(hermite_basis(), g, u);
}

}  // namespace

glm::dvec3 evaluate_raw(const RawPath& raw, double param) {
  const std::size_t n = raw.segment_count();
  std::size_t i = param >= (double)n ? n - 1 : (std::size_t)std::floor(param);
  const double u = param - (double)i;
  const long li = (long)i;
  switch (raw.kind) {
    case PathKind::kCatmullRom: {
      const std::vector<double> knots = catmull_rom_knots(raw, raw.times.empty() ? raw.alpha : 0.0);
      const RawPath& r = raw;
      const glm::dvec3 m0 = catmull_rom_tangent(r, knots, li), m1 = catmull_rom_tangent(r, knots, li + 1);
      const double span = knots[i + 1] - knots[i];
      const Geometry4 g = {point_at(r, li, true), point_at(r, li + 1, true), span * m0, span * m1};
      return evaluate_basis(hermite_basis(), g, u);
    }
    case PathKind::kHermite: {
      std::vector<double> knots = raw.times;
      if (knots.empty())
        for (std::size_t k = 0; k <= n; ++k) knots.push_back((double)k);
      return hermite_segment(raw, knots, i, u);
    }
    case PathKind::kBezier: {
      const std::size_t count = raw.points.size();
      const Geometry4 g = {raw.points[3 * i], raw.points[3 * i + 1], raw.points[3 * i + 2], raw.points[(3 * i + 3) % count]};
      return evaluate_basis(bezier_basis(), g, u);
    }
    case PathKind::kBSpline: {
      const Geometry4 g = {point_at(raw, li - 1, true), point_at(raw, li, true), point_at(raw, li + 1, true),
                           point_at(raw, li + 2, true)};
      return evaluate_basis(bspline_basis(), g, u);
    }
    case PathKind::kLinear: {
      const glm::dvec3 a = raw.points[i], b = raw.points[(i + 1) % raw.points.size()];
      return a + u * (b - a);
    }
    case PathKind::kStep: return raw.points[i];
  }
  return glm::dvec3(0.0);
}

}  // namespace oracle
