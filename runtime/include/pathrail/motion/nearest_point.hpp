// Nearest point on a baked path: global projection of a point (and of a ray, for picking), and a
// PathTracker that follows a moving target along the rail with temporal coherence.
//
// project() is global and exact to a tolerance: every segment whose control-point bounding box is
// farther than the best answer so far is skipped (a cubic Bézier lies in the hull of its control
// points); on every other segment the critical points of f(u) = |p(u) - x|^2 (the real roots in
// [0, 1] of the quintic g(u) = (p(u) - x) . p'(u)) are isolated by recursion on the derivatives (g is
// monotone between the roots of g', and so on down to a line), and each root is polished by Newton
// steps kept inside its bracket, with bisection when a step leaves it or does not shrink it enough.
// Segment ends are always candidates, so open ends, kinks and zero-length segments are covered.
// Nothing here allocates or throws; all functions are const and thread-safe on a const BakedPath.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"

namespace pathrail {

/// The answer of a projection.
struct Projection {
  /// Distance along the path from its start to the closest point, in world units, in [0, length()]
  /// (a closed path reports [0, length()); 0 for a step path, which has no length).
  double distance = 0.0;
  /// The closest point as (segment, u).
  SegmentLocation location{};
  /// The closest point of the path, in world units.
  glm::dvec3 point{0.0};
  /// Squared distance from the query to `point` (for a ray: from the ray to `point`), world units^2.
  double squared_distance = 0.0;
  /// Parameter along the ray of its closest approach (world units when the direction is a unit
  /// vector, >= 0); 0 for point queries.
  double ray_t = 0.0;
  /// Newton steps taken (diagnostics; bisection steps are not counted).
  int newton_iterations = 0;
  /// Segments examined (not pruned by their bounding box).
  int segments_examined = 0;
};

/// Options of a projection.
struct ProjectOptions {
  /// Root tolerance in u (segment parameter, in [0, 1]); roots are polished until the bracket or
  /// the Newton step is below it. Default 1e-13, i.e. positions exact to ~1e-13 of a segment's size.
  double u_tolerance = 1e-13;
  /// Cap on Newton/bisection steps per root (default 100; bisection alone needs ~45 for 1e-13).
  int max_iterations = 100;
};

/// The closest point of `path` to `point` (world units). Global and exact to `options.u_tolerance`:
/// among several equally close points, the first along the path wins. A single-key step path
/// answers its key; a step path answers its nearest key (distance 0). Never NaN for finite input;
/// a non-finite `point` gives the start of the path with an infinite or NaN squared distance.
Projection project(const BakedPath& path, const glm::dvec3& point, const ProjectOptions& options = {}) noexcept;

/// The closest point of `path` to the ray origin + t * direction, t >= 0 (picking): the point of
/// the path whose distance to the ray is smallest; `ray_t` says where along the ray. `direction`
/// need not be unit length (ray_t is then in units of |direction|); a zero direction degenerates to
/// project(origin). No bounding-box pruning (every segment is examined).
Projection project_ray(const BakedPath& path, const glm::dvec3& origin, const glm::dvec3& direction,
                       const ProjectOptions& options = {}) noexcept;

/// The same as project() restricted to the stretch of the path whose distance along it lies in
/// [from_distance, to_distance] (world units). On a closed path the stretch may wrap through the
/// seam (from > to means "from, through the seam, to"; values are wrapped into [0, length()) first);
/// on an open path both are clamped to [0, length()] and swapped if from > to. Used by PathTracker
/// for its window; exact within the stretch, its ends included.
Projection project_between(const BakedPath& path, const glm::dvec3& point, double from_distance, double to_distance,
                           const ProjectOptions& options = {}) noexcept;

/// Counts the distinct local minima of |p - point| along the whole path whose distance is within
/// `tolerance` (world units) of the global minimum `best` (its squared distance, as project()
/// returns it): 1 for a clear answer, several at the center of a circle or midway between the two
/// legs of a hairpin. Minima within `separation` (world units, along the path) of the first of a
/// group count once; the group is not chained, so the evenly spaced minima round a circle's center
/// give about length / separation groups. Writes the distances along the path of the first `capacity` of them into `out` (may be
/// null when capacity is 0). Exact like project().
std::size_t count_near_minima(const BakedPath& path, const glm::dvec3& point, double best, double tolerance,
                              double separation, double* out, std::size_t capacity,
                              const ProjectOptions& options = {}) noexcept;

/// Options of a PathTracker. Distances are world units along the path; 0 picks the default shown.
struct TrackerOptions {
  /// Half-width of the search window around the last answer (default 0: 5% of the path length).
  /// The tracker moves at most this far along the rail per update unless it jumps.
  double window = 0.0;
  /// A point elsewhere on the path must be closer to the target than the local answer by more than
  /// this margin (world units, on distances, not squared) before the tracker considers jumping
  /// (default 0: 1% of the path length).
  double jump_margin = 0.0;
  /// ...and it must stay so for this many consecutive updates (default 3; 1 jumps at once).
  int jump_frames = 3;
  /// Minima within this much of the best distance (world units) make the answer ambiguous
  /// (default 0: 1e-3 of the path length).
  double ambiguity_tolerance = 0.0;
  /// Options of the underlying projections.
  ProjectOptions project{};
};

/// The answer of one PathTracker update.
struct TrackResult {
  /// The tracked closest point (distance along the path, point, squared distance...).
  Projection projection{};
  /// True when this update jumped to another part of the path (or was the first one).
  bool jumped = false;
  /// True when several distinct minima lie within the ambiguity tolerance of the global best
  /// (e.g. the target at the center of a circle). Informational: the tracker still keeps its local
  /// answer unless the hysteresis rule (jump_margin, jump_frames) says jump, which a near-tie never does.
  bool ambiguous = false;
  /// How many distinct near-best minima there are (>= 1 for a non-empty path).
  std::size_t near_minima = 0;
  /// The global closest point this update (equal to `projection` unless the tracker held on).
  Projection global{};
};

/// Follows a moving target along one path, frame after frame: searches a window around its last
/// answer first, so it slides continuously along the rail instead of jumping when another part of
/// the path becomes about as close; jumps only when the global answer is better by more than
/// jump_margin for jump_frames consecutive updates (hysteresis), and reports ambiguity. Holds only
/// its state; one tracker per target and path; not thread-safe itself (the path is only read).
class PathTracker {
 public:
  /// A tracker with these options (see TrackerOptions for units and defaults).
  explicit PathTracker(const TrackerOptions& options = {}) noexcept : options_(options) {}

  /// Forgets the last answer: the next update() is global.
  void reset() noexcept {
    has_last_ = false;
    pending_ = 0;
  }
  /// True once update() has been called since construction or reset().
  bool has_last() const noexcept { return has_last_; }
  /// The last answer's distance along the path (0 before the first update).
  double distance() const noexcept { return last_distance_; }

  /// Tracks `target` (world units) on `path`; use the same path on every call (reset() otherwise).
  /// No allocation; never NaN for a finite target.
  TrackResult update(const BakedPath& path, const glm::dvec3& target) noexcept;

 private:
  TrackerOptions options_;
  bool has_last_ = false;
  double last_distance_ = 0.0;
  int pending_ = 0;  // consecutive updates the global answer has beaten the local one
};

}  // namespace pathrail
