// Helpers of the drawing tests: random cubic segments (some degenerate), distances to segments.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "pathrail/path/bezier.hpp"
#include "random_paths.hpp"

namespace drawing_test {

inline double distance_to_segment(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(q - (a + t * ab));
}

/// A random cubic in [-extent, extent]^3: general (half), planar, with a straight part (inner points
/// on the chord), a cusp (p1 == p2... folded back), or with coincident control points.
inline pathrail::BezierSegment random_segment(pathrail_test::Random& rng, double extent) {
  using pathrail_test::random_point;
  pathrail::BezierSegment s;
  for (glm::dvec3& p : s.p) p = random_point(rng, extent);
  switch (pathrail_test::uniform_int(rng, 0, 7)) {
    case 0:  // straight, evenly or unevenly spaced
      s.p[1] = glm::mix(s.p[0], s.p[3], pathrail_test::uniform(rng, -0.2, 0.6));
      s.p[2] = glm::mix(s.p[0], s.p[3], pathrail_test::uniform(rng, 0.4, 1.2));
      break;
    case 1:  // cusp-like: inner points swapped across
      std::swap(s.p[1], s.p[2]);
      s.p[1] = s.p[3] + (s.p[3] - s.p[0]);
      break;
    case 2:  // coincident handles
      s.p[1] = s.p[0];
      s.p[2] = s.p[3];
      break;
    case 3:  // planar
      for (glm::dvec3& p : s.p) p.z = 0.0;
      break;
    case 4:  // all four points equal (zero length)
      if (pathrail_test::uniform_int(rng, 0, 3) == 0) s.p = {s.p[0], s.p[0], s.p[0], s.p[0]};
      break;
    default: break;
  }
  return s;
}

}  // namespace drawing_test
