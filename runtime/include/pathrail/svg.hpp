// Pictures of paths: an SVG 1.1 document with every path as exact cubic Bézier `C` commands (the
// baked control points, projected onto a view plane, written in shortest round-trip form), and
// optional layers: the control polygon, knots marked by their continuity class, tangent handles, a
// flattened polyline with its vertex count, a curvature heat-map, and a legend. World +up is drawn
// up (the curves sit in a group with transform="scale(1,-1)", so path data are world coordinates).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/baked_path.hpp"
#include "pathrail/status.hpp"

namespace pathrail {

/// The view plane: the first axis is drawn to the right, the second up (xy: looking down -z;
/// xz: x right, z up; yz: y right, z up). The third coordinate is dropped.
enum class SvgPlane { kXY, kXZ, kYZ };
/// "xy", "xz", "yz".
const char* svg_plane_name(SvgPlane plane) noexcept;
/// Parses a plane name; false (and *out unchanged) when unknown.
bool parse_svg_plane(const std::string& name, SvgPlane* out) noexcept;

/// Which layers to draw besides the curves themselves.
struct SvgLayers {
  bool control_polygon = false;  ///< The authored points (SvgPath::control_polygon), dashed.
  bool knots = true;             ///< Segment joins by continuity class (C2, C1, G1, corner); ends.
  bool handles = false;          ///< Bézier tangent handles p0-p1 and p3-p2 of every segment.
  bool flattened = false;        ///< The adaptive polyline (flatten_path) with its vertex count.
  bool curvature = false;        ///< Curvature |p' x p''| / |p'|^3 as colour under the curve.
  bool legend = true;            ///< A legend below the drawing.
};

struct SvgOptions {
  SvgPlane plane = SvgPlane::kXY;
  SvgLayers layers;
  /// Tolerance of the flattened layer, world units; 0 means 1e-3 of the drawing's extent.
  double flatten_tolerance = 0.0;
  /// Pieces per segment of the curvature heat-map, in [1, 1024]. Default 16.
  int curvature_pieces = 16;
  /// The picture's width in pixels (the height follows the aspect ratio), in (0, 1e5]. Default 960.
  double width_px = 960.0;
  /// Text of the document's <title> (escaped). Default "pathrail".
  std::string title = "pathrail";
};

/// One path to draw.
struct SvgPath {
  const BakedPath* path = nullptr;  ///< Required; must outlive the call.
  /// The authored control points (e.g. RawPath::points), for the control-polygon layer. Empty: the
  /// Bézier control points are used.
  std::vector<glm::dvec3> control_polygon;
};

/// The picture as SVG 1.1 text. Each non-step path is one <path class="curve"> whose d is
/// "M x y C x1 y1 x2 y2 x3 y3 ..." (and "Z" when closed) in projected world coordinates; a step
/// path (which jumps) is drawn as its held values, dots joined by dashed jump lines. Errors:
/// kOutOfRange for options outside their ranges, kMissingField for a null path. Never throws.
Result<std::string> write_svg(const std::vector<SvgPath>& paths, const SvgOptions& options);

}  // namespace pathrail
