// Pictures of paths: an SVG 1.1 document with every path as exact cubic Bézier `C` commands (the
// baked control points, projected onto a view plane, written in shortest round-trip form), and
// optional layers: the control polygon, knots marked by their continuity class, tangent handles, a
// flattened polyline with its vertex count, a curvature heat-map, for rails their frames as small
// axes and a speed heat-map, and a legend. World +up is drawn
// up (the curves sit in a group with transform="scale(1,-1)", so path data are world coordinates).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/core/status.hpp"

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
  /// Rails (SvgRail): small axes at evenly spaced times, the world images of the local forward and
  /// up axes (frames.hpp forward_axis_vector, local_up_vector) projected onto the plane.
  bool frames = false;
  /// Rails: the path as short pieces between consecutive samples, coloured by |velocity|.
  bool speed = false;
};

struct SvgOptions {
  SvgPlane plane = SvgPlane::kXY;
  SvgLayers layers;
  /// Tolerance of the flattened layer, world units; 0 means 1e-3 of the drawing's extent.
  double flatten_tolerance = 0.0;
  /// Pieces per segment of the curvature heat-map, in [1, 1024]. Default 16.
  int curvature_pieces = 16;
  /// Frames drawn per rail by the frames layer, at times start + duration * k / (N - 1), k = 0..N-1
  /// (one, at the start, when the duration is 0), in [0, 1024]. 0 (the default) chooses N from the
  /// duration: svg_auto_frame_count.
  int frames_per_rail = 0;
  /// Pieces per rail of the speed heat-map, in [1, 100000]: piece k joins the samples at
  /// start + duration * k / M and (k + 1) / M, coloured by |velocity| at its middle time. Default 200.
  int speed_pieces = 200;
  /// Length of the frames layer's axes, world units, finite and >= 0; 0 (the default) means 4% of
  /// the picture's extent (the larger side of the projected bounds).
  double frame_axis_length = 0.0;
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

/// One rail to draw (frames and speed layers), sampled through RailSet::sample.
struct SvgRail {
  const RailSet* set = nullptr;  ///< Required; must outlive the call.
  std::size_t index = 0;         ///< The rail within set->rails().
  /// The rail's local forward axis (RawRail::orientation.forward); the frames layer draws it and
  /// local_up_vector(forward).
  ForwardAxis forward = ForwardAxis::kNegZ;
};

/// The frame count the frames layer uses when SvgOptions::frames_per_rail is 0: 1 for a duration
/// of 0 (or not finite), else round(2 * duration) + 1 clamped to [3, 24].
int svg_auto_frame_count(double duration) noexcept;

/// The picture as SVG 1.1 text. Each non-step path is one <path class="curve"> whose d is
/// "M x y C x1 y1 x2 y2 x3 y3 ..." (and "Z" when closed) in projected world coordinates; a step
/// path (which jumps) is drawn as its held values, dots joined by dashed jump lines. Errors:
/// kOutOfRange for options outside their ranges or a rail index past the end, kMissingField for a
/// null path or rail set. Never throws.
///
/// Rails (drawn by the frames and speed layers only; the extent includes their samples): each rail
/// is a <g class="rail-frames"> (its <title> the rail's name) in <g class="frames">, with per frame
/// two <line>s, class "frame-forward" from the projected sample
/// position p to the projection of p + L * (rotation * local forward) and class "frame-up" likewise
/// with the local up axis, L = SvgOptions::frame_axis_length; each speed piece is one
/// <line class="speed-piece" stroke="#rrggbb">, the colour of (|v| - min) / (max - min) on the ramp
/// (min and max over every piece of every rail; the top colour when they are equal), the ramp and
/// range shown in the legend.
Result<std::string> write_svg(const std::vector<SvgPath>& paths, const SvgOptions& options,
                              const std::vector<SvgRail>& rails = {});

}  // namespace pathrail
