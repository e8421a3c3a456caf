// What write_svg draws, sampled and analysed up front (the extent and the legend need it): rail
// frames and speeds, knots by continuity class, flattened polylines, the curvature colour scale.
// Private to svg.cpp and svg_layers.cpp.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/bezier.hpp"
#include "pathrail/rail/rail_set.hpp"
#include "pathrail/tools/continuity.hpp"
#include "pathrail/tools/flatten.hpp"
#include "pathrail/tools/svg.hpp"
#include "svg_canvas.hpp"

namespace pathrail::svg_detail {

struct KnotClass {
  const char* name;
  const char* colour;
  const char* description;
};
/// C2, C1, G1, corner, then the open end.
inline constexpr int kKnotClassCount = 5;
inline constexpr int kOpenEndClass = 4;
extern const KnotClass kKnotClasses[kKnotClassCount];
/// The index in kKnotClasses of a join.
int knot_class(const JoinContinuity& j);

/// Curvature |p' x p''| / |p'|^3 at u; 0 where it is not defined or not finite.
double curvature(const BezierSegment& s, double u);

/// True for a path drawn as a curve: not a step path (which jumps) and with segments.
bool drawn_as_curve(const BakedPath& path);

// What the rail layers draw.
struct RailInfo {
  std::string name;
  std::vector<RailSample> frames;        // frames layer
  std::vector<glm::dvec3> speed_points;  // speed layer: M + 1 positions
  std::vector<double> speeds;            // speed layer: |velocity| at each piece's middle time
};

struct RailSamples {
  std::vector<RailInfo> rails;  // one per SvgRail
  // Over every speed piece of every rail.
  double min_speed = std::numeric_limits<double>::infinity(), max_speed = -min_speed;
  bool any_frames = false, any_speed = false;
};

/// Rail samples: frames at evenly spaced times, speed pieces between consecutive samples.
RailSamples sample_rails(const std::vector<SvgRail>& rails, const SvgOptions& options);

/// Extent: every Bézier control point (the hull holds the curve) and control-polygon point, and
/// the rails' samples.
Bounds picture_bounds(const std::vector<SvgPath>& paths, const SvgOptions& options, const RailSamples& rails);

// The analyses of one path that the legend reports.
struct PathInfo {
  std::vector<JoinContinuity> joins;
  bool has_polyline = false;
  Polyline polyline;
};

struct PathAnalysis {
  std::vector<PathInfo> paths;  // one per SvgPath
  double max_curvature = 0.0;   // top of the curvature colour scale
  bool has_class[kKnotClassCount] = {false, false, false, false, false};  // knot classes drawn
};

/// Joins (knots layer), flattened polylines at `tolerance` (flattened layer) and the curvature
/// scale over `options.curvature_pieces` pieces per segment (curvature layer).
PathAnalysis analyze_paths(const std::vector<SvgPath>& paths, const SvgOptions& options, double tolerance);

}  // namespace pathrail::svg_detail
