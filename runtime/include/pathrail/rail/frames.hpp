// Orientation frames along a baked path: rotation-minimizing frames by double reflection (Wang,
// Jüttler, Zheng, Liu 2008), baked at build time and seeded by an up vector; and the conversion of
// a (forward, up) frame to a quaternion for a chosen local forward axis.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/rail/raw_rail.hpp"

namespace pathrail {

/// Rotation-minimizing frames baked at `samples_per_segment` points per segment. Between baked
/// points, one more double-reflection step from the nearest baked point below gives the frame, so
/// it stays orthonormal and continuous. Where the tangent jumps at a point (a polyline's corner, a
/// join that is only C0), the frame turns by the minimal rotation between the two tangents. On a
/// closed path the twist left at the seam is spread along the loop in proportion to distance, so
/// the loop closes exactly.
class RotationMinimizingFrames {
 public:
  RotationMinimizingFrames() = default;
  /// `up` is the world up hint; the first normal is `up` made perpendicular to the first tangent
  /// (or, where they are parallel, +Z made so, and failing that the world axis least aligned with
  /// the tangent). A path that never moves gets no frames (normal_at returns `up` normalized).
  RotationMinimizingFrames(const BakedPath& path, const glm::dvec3& up, int samples_per_segment = 16);

  /// Unit normal ("local up") at a location of the path, whose distance from the start is
  /// `distance` (it sets the share of a closed path's twist; the start location {0, 0} takes none,
  /// even when a closed path located distance L there); perpendicular to path.unit_tangent(at).
  glm::dvec3 normal_at(const BakedPath& path, SegmentLocation at, double distance) const noexcept;
  /// The same when the caller already has the location's position and unit tangent (the sampler
  /// does), so they are not evaluated again.
  glm::dvec3 normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                       const glm::dvec3& tangent) const noexcept;
  /// The twist (radians) spread along a closed loop; 0 on an open path.
  double closing_twist() const noexcept { return twist_; }

 private:
  struct Sample {
    glm::dvec3 position, tangent, normal;
    double distance;
  };
  std::vector<Sample> samples_;  // segment-major, samples_per_segment + 1 per segment
  int per_segment_ = 16;
  double twist_ = 0.0;
  double length_ = 0.0;
  glm::dvec3 up_{0.0, 1.0, 0.0};
};

/// The unit local axis of a ForwardAxis (e.g. kNegZ -> (0, 0, -1)).
glm::dvec3 forward_axis_vector(ForwardAxis axis) noexcept;
/// The local up axis paired with a forward axis: +Y, or +Z when forward is along Y.
glm::dvec3 local_up_vector(ForwardAxis axis) noexcept;

/// The rotation taking the local forward axis to `forward` and the local up axis to `up` (both unit
/// and perpendicular in world space). Normalized, w >= 0.
glm::dquat frame_rotation(const glm::dvec3& forward, const glm::dvec3& up, ForwardAxis axis) noexcept;

/// `hint` made perpendicular to unit `forward` and normalized; when they are (nearly) parallel,
/// `fallback` made so, and failing that any unit perpendicular. Never NaN.
glm::dvec3 perpendicular_up(const glm::dvec3& forward, const glm::dvec3& hint, const glm::dvec3& fallback) noexcept;

}  // namespace pathrail
