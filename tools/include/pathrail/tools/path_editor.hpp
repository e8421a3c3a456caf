// PathEditor: live editing of a baked path. Each edit (move, insert or remove a point, change a
// tangent or a time) checks the change locally, makes the edited raw path, and re-bakes only the
// segments the change touches (rebuild_path) and their frames (RotationMinimizingFrames::edited):
// the result is a new immutable BakedPath and frame table, bit for bit what a full build of the
// edited raw path gives, sharing every untouched chunk with the previous ones. The previous path
// and frames stay valid for whoever still holds them (a sampling thread), so an engine swaps the
// new shared pointers in when it likes. A failed edit changes nothing and names the edit.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/core/status.hpp"
#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/path/raw_path.hpp"
#include "pathrail/rail/frames.hpp"

namespace pathrail {

class PathEditor {
 public:
  /// Validates and bakes `raw` (and its frame table, seeded with kFrameTableUp, as a rail set
  /// shares it). The error is build_path's.
  static Result<PathEditor> create(RawPath raw, const BuildOptions& options = {});

  const RawPath& raw() const noexcept { return raw_; }
  /// The current baked path and frame table (shared: keep them as long as you sample them).
  const std::shared_ptr<const BakedPath>& path() const noexcept { return path_; }
  const std::shared_ptr<const RotationMinimizingFrames>& frames() const noexcept { return frames_; }
  /// Segments the last successful edit re-baked (for tests and the bench).
  std::size_t last_rebaked_segments() const noexcept { return last_rebaked_; }

  /// Point i moves to `p` (a Bézier path's points are its control points).
  Status move_point(std::size_t i, const glm::dvec3& p);
  /// A new point at index i (0 .. point count; a Bézier path: a new anchor at knot i, 1 .. knots - 1
  /// on an open path, splitting the segment it falls in, with handles along the old segment's chord).
  /// `time` for a path with times (NaN: halfway between its neighbours, or one interval beyond an
  /// end); `tangent` for a Hermite path with tangents (NaN: the Catmull-Rom rule's tangent there).
  Status insert_point(std::size_t i, const glm::dvec3& p, double time = std::numeric_limits<double>::quiet_NaN(),
                      const glm::dvec3& tangent = glm::dvec3(std::numeric_limits<double>::quiet_NaN()));
  /// A new point where the path is `distance` along it, keeping the shape as far as the kind
  /// allows: exactly for linear and Bézier paths (de Casteljau split) and Hermite paths with
  /// times (the tangent there); through that point for Catmull-Rom and Hermite without tangents; a
  /// B-spline gets the control point that puts its curve through that point. Not for step paths.
  Status insert_at_distance(double distance);
  /// Point i removed (a Bézier path: anchor i with its two handles). Refused below the kind's minimum.
  Status remove_point(std::size_t i);
  /// Hermite tangent of point i: `tangents` (set_tangent), or `in_tangents` / `out_tangents`.
  Status set_tangent(std::size_t i, const glm::dvec3& tangent);
  Status set_in_tangent(std::size_t i, const glm::dvec3& tangent);
  Status set_out_tangent(std::size_t i, const glm::dvec3& tangent);
  /// Time of knot i (a path with times); must stay strictly between its neighbours.
  Status set_time(std::size_t i, double time);

 /// Puts the raw path back after an edit that failed to bake (internal).
  using Undo = std::function<void(RawPath&)>;

 private:
  PathEditor() = default;
  // raw_ already holds the edit (checked locally). commit() re-bakes the segments that read point
  // `index` (in the numbering where it exists; `delta` is the change in point count: +1 insert,
  // -1 remove, 0 otherwise); commit_changes() the given windows; rebuild_all() everything (small
  // paths, and edits that move a closed Bézier loop's start). On failure they undo raw_.
  Status commit(std::ptrdiff_t index, int delta, const char* what, const Undo& undo);
  Status commit_changes(const SegmentChange* changes, std::size_t count, const char* what, const Undo& undo);
  Status rebuild_all(const char* what, const Undo& undo);
  Status set_tangent_in(std::vector<glm::dvec3> RawPath::*field, const char* field_name, const char* what, std::size_t i,
                        const glm::dvec3& tangent);
  Status insert_bezier_anchor(std::size_t i, const glm::dvec3& p, double time);
  Status remove_bezier_anchor(std::size_t i);

  RawPath raw_;
  BuildOptions options_;
  std::shared_ptr<const BakedPath> path_;
  std::shared_ptr<const RotationMinimizingFrames> frames_;
  std::size_t last_rebaked_ = 0;
};

}  // namespace pathrail
