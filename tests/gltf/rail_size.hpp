// The size the glTF export tests measure position errors against: the path's bounding-box
// diagonal, from 401 placements along it.
#pragma once

#include <algorithm>

#include <glm/glm.hpp>

#include "pathrail/rail/baked_rail.hpp"

inline double rail_path_diagonal(const pathrail::BakedRail& rail) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (int i = 0; i <= 400; ++i) {
    const glm::dvec3 p = rail.sample_at_ratio(i / 400.0).transform.position;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return std::max(glm::length(hi - lo), 1e-9);
}
