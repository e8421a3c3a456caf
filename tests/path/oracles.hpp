// Independent evaluators of each path kind, written from the definitions (not from the builder):
// the tests compare the baked Bézier form against them.
#pragma once

#include <vector>

#include "pathrail/path/raw_path.hpp"

namespace oracle {

/// Barry-Goldman pyramid (the centripetal/chordal Catmull-Rom of Yuksel et al. 2011, s = 1/2):
/// the curve of p0..p3 with knots t0..t3 at t in [t1, t2].
glm::dvec3 barry_goldman(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3,
                         double t0, double t1, double t2, double t3, double t);

/// Position of `raw` at global parameter P in [0, n] (segment i covers [i, i + 1]), evaluated from
/// the kind's own definition through its power-basis matrix (basis.hpp) rather than de Casteljau.
glm::dvec3 evaluate_raw(const pathrail::RawPath& raw, double param);

}  // namespace oracle
