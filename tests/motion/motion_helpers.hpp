// Shared builders and brute-force oracles for the motion tests (nearest point, tracker, auto-dolly,
// speed profiles).
#pragma once

#include <cmath>
#include <vector>

#include "pathrail/path/path_builder.hpp"
#include "test_helpers.hpp"

namespace motion_test {

using namespace pathrail;

constexpr double kPi = 3.14159265358979323846;

inline BakedPath build(const RawPath& raw) {
  Result<BakedPath> built = build_path(raw);
  REQUIRE(built.ok());
  return std::move(built).value();
}

inline RawPath make_path(PathKind kind, std::vector<glm::dvec3> points, bool closed) {
  RawPath raw;
  raw.name = "t";
  raw.kind = kind;
  raw.closed = closed;
  raw.points = std::move(points);
  return raw;
}

/// A closed centripetal Catmull-Rom circle of `keys` points, radius r, in the z = 0 plane.
inline BakedPath circle(int keys, double r) {
  std::vector<glm::dvec3> pts;
  for (int i = 0; i < keys; ++i) {
    const double a = 2.0 * kPi * i / keys;
    pts.push_back({r * std::cos(a), r * std::sin(a), 0.0});
  }
  return build(make_path(PathKind::kCatmullRom, pts, true));
}

/// Brute-force squared distance from x to the path: dense samples of u on every segment, then a
/// golden-section refinement around every sampled local minimum (independent of the library's
/// root finding).
inline double brute_force_distance2(const BakedPath& path, const glm::dvec3& x, int samples) {
  double best = INFINITY;
  for (const BezierSegment& s : path.segments()) {
    auto f = [&](double u) {
      const glm::dvec3 q = evaluate(s, u) - x;
      return glm::dot(q, q);
    };
    std::vector<double> v(static_cast<std::size_t>(samples) + 1);
    for (int k = 0; k <= samples; ++k) v[static_cast<std::size_t>(k)] = f(static_cast<double>(k) / samples);
    for (int k = 0; k <= samples; ++k) {
      const double fk = v[static_cast<std::size_t>(k)];
      best = std::fmin(best, fk);
      const bool left = k == 0 || v[static_cast<std::size_t>(k - 1)] >= fk;
      const bool right = k == samples || v[static_cast<std::size_t>(k + 1)] >= fk;
      if (!left || !right) continue;
      double a = std::fmax(0.0, (k - 1.0) / samples), b = std::fmin(1.0, (k + 1.0) / samples);
      const double g = 0.5 * (std::sqrt(5.0) - 1.0);
      double c = b - g * (b - a), d = a + g * (b - a);
      for (int it = 0; it < 80; ++it) {
        if (f(c) < f(d)) b = d; else a = c;
        c = b - g * (b - a);
        d = a + g * (b - a);
      }
      best = std::fmin(best, f(0.5 * (a + b)));
    }
  }
  return best;
}

inline bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace motion_test
