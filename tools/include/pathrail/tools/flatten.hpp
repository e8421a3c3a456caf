// Adaptive flattening: a curve turned into a polyline by recursive de Casteljau subdivision, with
// a stopping rule of flatness (how far the inner control points are from the chord) and/or a
// maximum piece length, depth-capped. A piece that breaks a rule is cut into k equal pieces at once
// (k = ceil(sqrt(flatness / tolerance)) or ceil(length / max length), 2 .. 16, since a piece's
// deviation shrinks as 1/k^2), each tested again, so the counts do not overshoot by the factor of
// up to 2 that plain halving does. Straight parts get few pieces, tight bends many. Also the
// uniform-sampling baseline with the step count an a-priori bound asks for the same tolerance.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/bezier.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// Stopping rule of adaptive flattening. A piece is accepted when every enabled rule holds (or the
/// depth cap is reached); at least one of tolerance and max_segment_length must be > 0.
struct FlattenOptions {
  /// Largest allowed distance, world units, between the curve and the polyline, both ways (every
  /// curve point is within it of the polyline and every polyline point within it of the curve).
  /// 0 disables the flatness rule. Default 1e-3.
  double tolerance = 1e-3;
  /// Longest allowed polyline edge, world units (measured on the piece's control polygon, which is
  /// at least its arc length); 0 disables the rule. Default 0.
  double max_segment_length = 0.0;
  /// Depth cap: no piece is narrower than 2^-max_depth of its segment's parameter range (so at most
  /// 2^max_depth pieces per segment), in [0, 40]. Default 20.
  int max_depth = 20;
  /// Budget on the polyline's size: the most vertices flatten_path returns (all segments, the
  /// first point included) or flatten_segment appends. Segments x depth can ask for 2^40 pieces
  /// per segment, so the count is checked as the vertices are made, and going over it stops the
  /// work at once (flatten_path: kLimitExceeded at "max_points"). Default 4,000,000 (about 100 MB
  /// with the parameters; the rail-file reader takes 10^6 points per path).
  std::size_t max_points = 4000000;
};

/// A flattened path.
struct Polyline {
  /// Vertices in order. An open path's first and last vertices are its end points; a closed path's
  /// last vertex equals its first (callers writing a closed `linear` path drop it).
  std::vector<glm::dvec3> points;
  /// Global parameter (segment index + u) of each vertex, same size as points.
  std::vector<double> params;
  /// False when the depth cap stopped a piece before its rules held (then the tolerance may be
  /// exceeded there).
  bool rules_met = true;
};

/// A bound on the distance between the cubic and its chord p0-p3, both ways (world units): the
/// smaller of the convex-hull bound (inner control points to the chord segment) and the largest
/// size of p(u) - chord(u), a cubic Bézier with control points 0, e1, e2, 0 where e1, e2 are p1, p2
/// minus the chord's thirds (only their parts across the chord when p1, p2 project inside it),
/// bounded by max 3 u (1-u) ((1-u)|e1| + u|e2|), at most 3/4 max|e|. 0 for a straight segment with
/// its inner points on the chord.
double flatness(const BezierSegment& segment) noexcept;

/// Appends the adaptive polyline of one segment to `out`, without its first point (so segments can
/// be chained): the end point of every accepted piece, in order, p3 exactly last; and, when `us` is
/// given, each of those points' u in (0, 1]. Returns false when the depth cap was hit. Never loops
/// forever: at most 2^max_depth pieces; degenerate and zero-length segments stop at once; a NaN or
/// infinite flatness is treated as "not flat" and ends at the cap. Also false, stopping at once,
/// when `out` would pass options.max_points vertices. Asserts on invalid options (see validate_flatten_options).
bool flatten_segment(const BezierSegment& segment, const FlattenOptions& options, std::vector<glm::dvec3>* out,
                     std::vector<double>* us = nullptr);

/// Checks options: finite, tolerance and max_segment_length >= 0 and not both 0, max_depth in
/// [0, 40]. kOutOfRange naming the field ("tolerance", "max_segment_length", "max_depth").
Status validate_flatten_options(const FlattenOptions& options);

/// Flattens every segment of a path (through its Bézier form). A step path jumps, so it has no
/// polyline: kUnsupported. Invalid options give validate_flatten_options' error. A polyline of more
/// than options.max_points vertices is kLimitExceeded at "max_points" (found while flattening, so
/// the work stops there).
Result<Polyline> flatten_path(const BakedPath& path, const FlattenOptions& options);

/// Steps of uniform sampling that an a-priori bound says suffice for `tolerance` (> 0) on this
/// segment: the chord error of a C2 curve over a parameter step h is at most h^2/8 max|p''|, and a
/// cubic's |p''| is at most 6 times its largest second difference of control points. At least 1.
std::size_t uniform_steps_for_tolerance(const BezierSegment& segment, double tolerance) noexcept;

/// Vertices flatten_path_uniform would return (1 + the steps of every segment), without making
/// them; saturates at SIZE_MAX. 0 for a step path.
std::size_t uniform_point_count(const BakedPath& path, double tolerance) noexcept;

/// Uniform sampling of every segment with uniform_steps_for_tolerance steps (the baseline the
/// adaptive polyline is compared with). Same errors as flatten_path; tolerance must be > 0; more
/// than `max_points` vertices (uniform_point_count, checked first) is kLimitExceeded at "max_points".
Result<Polyline> flatten_path_uniform(const BakedPath& path, double tolerance,
                                      std::size_t max_points = FlattenOptions{}.max_points);

}  // namespace pathrail
