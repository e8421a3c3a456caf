// PathKind and EndMode: the enums every area shares (the builder, the baked path, the readers),
// with the names the rail file writes them by.
#pragma once

#include <string>

namespace pathrail {

/// The kinds of path geometry. Every kind but kStep bakes to piecewise cubic Bézier.
enum class PathKind {
  kCatmullRom,  ///< Interpolating; tangents from neighbours, knot spacing |dp|^alpha, tension s.
  kHermite,     ///< Interpolating; explicit tangents (or in/out pairs), per unit parameter or per second.
  kBezier,      ///< Piecewise cubic Bézier control points: 3n+1 (open) or 3n (closed).
  kBSpline,     ///< Uniform cubic B-spline; open ends reflected so it starts and ends on its points.
  kLinear,      ///< A polyline.
  kStep,        ///< Holds each key's value until the next key.
};

/// How an open Catmull-Rom path makes its phantom end points.
enum class EndMode {
  kReflect,  ///< p[-1] = 2 p0 - p1 and p[n+1] = 2 pn - p[n-1] (three.js).
  kClamp,    ///< p[-1] = p0 and p[n+1] = pn.
};

/// Name used in rail files ("catmull-rom", "hermite", ...).
const char* path_kind_name(PathKind kind) noexcept;
/// Parses a rail-file kind name; false when unknown.
bool parse_path_kind(const std::string& name, PathKind* out) noexcept;
const char* end_mode_name(EndMode mode) noexcept;
bool parse_end_mode(const std::string& name, EndMode* out) noexcept;

}  // namespace pathrail
