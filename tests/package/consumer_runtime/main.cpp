// A runtime-only program outside the pathrail tree: a tiny path built and sampled (and, with
// CONSUMER_WITH_TOOLS, its joins analysed by pathrail::tools).
#include <cstdio>

#include "pathrail/path/path_builder.hpp"
#ifdef CONSUMER_WITH_TOOLS
#include "pathrail/tools/continuity.hpp"
#endif

int main() {
  pathrail::RawPath raw;
  raw.name = "corner";
  raw.kind = pathrail::PathKind::kLinear;
  raw.points = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};
  pathrail::Result<pathrail::BakedPath> path = pathrail::build_path(raw);
  if (!path) {
    std::printf("error: %s\n", path.status().to_string().c_str());
    return 1;
  }
  const glm::dvec3 p = path->position(path->locate_distance(5.0));
  std::printf("length %g, at 5: (%g, %g, %g)\n", path->length(), p.x, p.y, p.z);
#ifdef CONSUMER_WITH_TOOLS
  const std::vector<pathrail::JoinContinuity> joins = pathrail::analyze_continuity(*path);
  if (joins.size() != 1) return 1;
  std::printf("joins %zu, knot %zu: C%d G%d\n", joins.size(), joins[0].knot, joins[0].c, joins[0].g);
#endif
  return 0;
}
