// BakedPath: the immutable runtime form of a path, made by build_path() (path_builder.hpp).
// Piecewise cubic Bézier segments side by side with their knot values and arc lengths. Move-only;
// const access is thread-safe; nothing here allocates or throws after building.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/arc_length.hpp"
#include "pathrail/path/bezier.hpp"
#include "pathrail/path/raw_path.hpp"

namespace pathrail {

/// A point of a path as (segment index, u within the segment in [0, 1]).
struct SegmentLocation {
  std::size_t segment = 0;
  double u = 0.0;
};

/// Position and derivatives at one point of a path, with respect to the parameter that was asked
/// for (the global parameter, or time in seconds).
struct PathPoint {
  glm::dvec3 position{0.0};
  glm::dvec3 d1{0.0};
  glm::dvec3 d2{0.0};
  glm::dvec3 d3{0.0};
};

class BakedPath {
 public:
  BakedPath() = default;
  BakedPath(BakedPath&&) noexcept = default;
  BakedPath& operator=(BakedPath&&) noexcept = default;
  BakedPath(const BakedPath&) = delete;
  BakedPath& operator=(const BakedPath&) = delete;

  const std::string& name() const noexcept { return name_; }
  /// The kind it was authored as; a kStep path's segments are constant (each holds its key).
  PathKind kind() const noexcept { return kind_; }
  bool closed() const noexcept { return closed_; }
  /// 2 or 3: how many coordinates the author wrote (writers keep it).
  int dimensions() const noexcept { return dimensions_; }
  /// True when the path had `times`: then knots() are seconds, and "time" is that clock.
  bool has_times() const noexcept { return has_times_; }

  /// Number of segments n. 0 only for a single-key step path (which holds one value).
  std::size_t segment_count() const noexcept { return arc_.segment_count(); }
  /// The segments by index (a view into the shared chunks that hold them).
  SegmentView segments() const noexcept { return arc_.segments(); }
  const BezierSegment& segment(std::size_t i) const noexcept { return arc_.segment(i); }
  /// The n + 1 knot values in the path's own time: its times (seconds), or 0, 1, ..., n.
  const std::vector<double>& knots() const noexcept { return knots_; }
  double start_time() const noexcept { return knots_.front(); }
  double end_time() const noexcept { return knots_.back(); }

  /// Total arc length in world units (0 for a step path: it jumps, it does not travel).
  double length() const noexcept { return arc_.length(); }
  /// Arc length from the start to each knot (n + 1 values, first 0).
  const std::vector<double>& cumulative_lengths() const noexcept { return arc_.knot_distances(); }
  /// Arc length of segment i alone, measured on its own (i < segment_count()).
  double segment_length(std::size_t i) const noexcept { return arc_.segment_length(i); }
  /// The baked distance -> (segment, u) map.
  const ArcLengthTable& arc_length_table() const noexcept { return arc_; }

  /// The first and the final position (a step path's final key, a closed path's start).
  glm::dvec3 start_point() const noexcept;
  glm::dvec3 end_point() const noexcept;

  /// Global parameter P -> (segment, u): segment i covers [i, i + 1]; integer P = i gives u = 0 of
  /// segment i, and P = n gives u = 1 of the last segment. Open paths clamp P to [0, n]; closed
  /// paths wrap it (floor-modulo n). NaN maps to the start.
  SegmentLocation locate_param(double param) const noexcept;
  /// Path time -> (segment, u), time mapping linearly to u inside each segment. Same rules as
  /// locate_param over [start_time(), end_time()]: a knot time is u = 0 of the segment it starts.
  SegmentLocation locate_time(double time) const noexcept;
  /// Distance along the path (world units) -> location, through the baked table (relative speed
  /// error below its tolerance, default 1e-6). Open paths clamp to [0, length()]; closed paths wrap
  /// by floor-modulo the length. 0 is the start exactly, length() the end exactly (the start again
  /// on a closed path), each knot's cumulative distance u = 0 of its segment. NaN maps to 0.
  SegmentLocation locate_distance(double distance) const noexcept;
  /// The same with a caller-held cursor: O(1) for frame-to-frame sampling.
  SegmentLocation locate_distance(double distance, DistanceCursor* cursor) const noexcept;
  /// The same refined by a safeguarded Newton step (about 1e-9 relative speed error; several
  /// times the cost).
  SegmentLocation locate_distance_exact(double distance) const noexcept;
  /// Ratio in [0, 1] of the length -> location (ratio * length(), then as locate_distance).
  SegmentLocation locate_ratio(double ratio) const noexcept { return locate_distance(ratio * length()); }

  /// The global parameter, the path time, and the distance from the start (by adaptive quadrature,
  /// about 1e-13 relative) of a location.
  double param_of(SegmentLocation at) const noexcept;
  double time_of(SegmentLocation at) const noexcept;
  double distance_of(SegmentLocation at) const noexcept;

  /// Position at a location (a step path gives the key being held; its final key at the very end).
  glm::dvec3 position(SegmentLocation at) const noexcept;
  /// Positions at `count` evenly spaced distances first + k * step, k = 0 .. count-1 (the batch form
  /// of uniform-speed sampling): position(locate_distance(first + k * step, &cursor)) with one cursor
  /// through the batch, the locations bit for bit, the positions by Horner's rule on each segment's
  /// power basis (within 1e-12 of the path's scale of de Casteljau; a segment's ends exactly).
  /// About 3x faster than the single calls. No allocation.
  void positions_at_distances(double first, double step, std::size_t count, glm::dvec3* out) const noexcept;
  /// position(at) and unit_tangent(at), bit for bit, reading the segment through `cursor` when it
  /// located `at` (no table lookup then).
  void position_and_tangent(SegmentLocation at, const DistanceCursor* cursor, glm::dvec3* position,
                            glm::dvec3* tangent) const noexcept;
  /// Position and derivatives with respect to u of that segment (zero derivatives for a step path).
  SegmentDerivatives derivatives(SegmentLocation at) const noexcept;

  /// Position and derivatives with respect to the global parameter (d/dP = d/du).
  PathPoint evaluate_param(double param) const noexcept;
  /// Position and derivatives with respect to path time in seconds (d/dt = d/du / segment duration).
  PathPoint evaluate_time(double time) const noexcept;
  /// Position and derivatives with respect to distance: d1 is the unit tangent, d2 the curvature
  /// vector, d3 zero. Where the speed is zero (a repeated point), the tangent falls back to the
  /// next non-zero derivative, or to a neighbouring segment's, and d2 is zero; never NaN.
  PathPoint evaluate_distance(double distance) const noexcept;
  /// Unit tangent (direction of increasing distance) at a location; the same fallbacks as above;
  /// (0, 0, 0) only for a path that never moves.
  glm::dvec3 unit_tangent(SegmentLocation at) const noexcept;

 private:
  friend class PathBuilderAccess;
  std::string name_;
  PathKind kind_ = PathKind::kLinear;
  bool closed_ = false;
  bool has_times_ = false;
  int dimensions_ = 3;
  std::vector<double> knots_{0.0};
  ArcLengthTable arc_;
  glm::dvec3 final_value_{0.0};  // the step path's last key (and the single-key step's value)
};

}  // namespace pathrail
