// Orientation frames along a baked path: rotation-minimizing frames by double reflection (Wang,
// Jüttler, Zheng, Liu 2008), baked at build time and seeded by an up vector; and the conversion of
// a (forward, up) frame to a quaternion for a chosen local forward axis.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/rail/raw_rail.hpp"

namespace pathrail {

/// Caller-held state for frame lookups that stay on one segment (part of RailCursor): where that
/// segment's frames are, valid while `table` is the identity of the frame table that filled it
/// (never reused, so a cursor from another table or an earlier edit is simply refilled).
struct FrameCursor {
  std::uint64_t table = 0;
  std::size_t segment = 0;
  const void* samples = nullptr;        // the segment's first frame sample (internal)
  const void* last = nullptr;           // the sample read last (what a batch prefetches)
  const std::uint8_t* odd = nullptr;    // its mirror parities
  double scale = 0.0, cos = 1.0, sin = 0.0;
  bool mirrored = false;
};

/// Rotation-minimizing frames baked at `samples_per_segment` points per segment. Between baked
/// points, one more double-reflection step from the nearest baked point below gives the frame, so
/// it stays orthonormal and continuous. Where the tangent jumps at a point (a polyline's corner, a
/// join that is only C0), the frame turns by the minimal rotation between the two tangents. On a
/// closed path the twist left at the seam is spread along the loop in proportion to distance, so
/// the loop closes exactly.
///
/// Laid out for edits: each segment's frames are transported from a seed of its own (its start
/// tangent and `up`), and one turn about the tangent per segment carries them onto the frames
/// arriving from the segment before. Since transport commutes with a turn about the tangent, those
/// turns are a running product of one local turn per join, so an edit re-transports only the
/// segments it changed and redoes the running product after them (edited()). Segments are stored
/// in immutable chunks shared between a table and the tables edited from it.
class RotationMinimizingFrames {
 public:
  RotationMinimizingFrames() = default;
  /// `up` is the world up hint; the first normal is `up` made perpendicular to the first tangent
  /// (or, where they are parallel, +Z made so, and failing that the world axis least aligned with
  /// the tangent). A path that never moves gets no frames (normal_at returns `up` normalized).
  RotationMinimizingFrames(const BakedPath& path, const glm::dvec3& up, int samples_per_segment = 16);

  /// The frames of `path`, an edit of the path `old` was made for, in which old segments
  /// [first, first + removed) became path's [first, first + inserted) and every other segment is
  /// unchanged (shifted by inserted - removed after the range). Re-transports only the segments
  /// whose frames can differ (the range, the segment before it, and runs of segments that do not
  /// move next to them, whose tangents are borrowed) and shares the other chunks with `old`. Bit
  /// for bit RotationMinimizingFrames(path, up, samples) with old's up and samples.
  static RotationMinimizingFrames edited(const RotationMinimizingFrames& old, const BakedPath& path, std::size_t first,
                                         std::size_t removed, std::size_t inserted);

  /// Unit normal ("local up") at a location of the path, whose distance from the start is
  /// `distance` (it sets the share of a closed path's twist; the start location {0, 0} takes none,
  /// even when a closed path located distance L there); perpendicular to path.unit_tangent(at).
  glm::dvec3 normal_at(const BakedPath& path, SegmentLocation at, double distance) const noexcept;
  /// The same when the caller already has the location's position and unit tangent (the sampler
  /// does), so they are not evaluated again.
  glm::dvec3 normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                       const glm::dvec3& tangent) const noexcept;
  /// The same, and whether the transport from the start to `at` is a mirror rather than a rotation
  /// (an odd number of steps where the path reversed and only one reflection could be made).
  glm::dvec3 normal_at(SegmentLocation at, double distance, const glm::dvec3& position, const glm::dvec3& tangent,
                       bool* mirrored, FrameCursor* cursor = nullptr) const noexcept;
  /// The twist (radians) spread along a closed loop; 0 on an open path.
  double closing_twist() const noexcept { return twist_; }
  /// The rate (radians per unit distance) at which that twist turns the frames about the tangent.
  double twist_per_distance() const noexcept { return length_ > 0.0 ? twist_ / length_ : 0.0; }
  /// Whether the transport once round a closed loop (seam included) is a mirror.
  bool loop_mirrored() const noexcept { return loop_mirrored_; }
  /// False for a path that never moves (normal_at then returns `up`).
  bool has_frames() const noexcept { return !placements_.empty(); }
  /// The normal at the path's start (the seeded one); `up` normalized on a path without frames.
  glm::dvec3 first_normal() const noexcept;
  /// Whether this table could have been baked from `path`: as many segments and the same length
  /// (a table of another path would be read out of its bounds).
  bool fits(const BakedPath& path) const noexcept;
  /// Bytes of the baked table.
  std::size_t memory_bytes() const noexcept;
  /// Number of storage chunks, and whether chunk c is shared with chunk d of `other` (tests, bench).
  std::size_t chunk_count() const noexcept { return chunks_.size(); }
  bool shares_chunk(std::size_t c, const RotationMinimizingFrames& other, std::size_t d) const noexcept;

  struct Chunk;  // internal: a run of segments' local frames

 private:
  // Where segment j's local frames are, and the turn that places them: the running product of
  // the joins' turns (a unit complex number), and whether the transport to its start mirrors.
  struct Placement {
    const Chunk* chunk = nullptr;
    std::uint32_t index = 0;  // the segment within the chunk
    bool mirrored = false;
    double cos = 1.0, sin = 0.0;
  };
  void place(std::size_t from);
  void close_loop(const BakedPath& path);

  // Identity for cursors (copies share the chunks the cursors point into; see ArcLengthTable).
  std::uint64_t identity_ = detail::next_table_identity();
  std::vector<std::shared_ptr<const Chunk>> chunks_;
  std::vector<std::uint32_t> chunk_first_;  // first segment of each chunk
  std::vector<Placement> placements_;       // per segment (empty: a path that never moves)
  bool loop_mirrored_ = false;
  bool closed_ = false;
  int per_segment_ = 16;
  double twist_ = 0.0;
  double length_ = 0.0;
  glm::dvec3 up_{0.0, 1.0, 0.0};
};

/// The up hint every shared frame table is seeded with (world +Y, the rail file's default `up`).
inline constexpr glm::dvec3 kFrameTableUp{0.0, 1.0, 0.0};

/// The frame table the rails of `path` share: RotationMinimizingFrames(path, kFrameTableUp).
std::shared_ptr<const RotationMinimizingFrames> make_frame_table(const BakedPath& path);

/// Whether rails of this orientation mode read rotation-minimizing frames (rmf; tangent and
/// look-at where their up is parallel to the direction); `keys` does not.
constexpr bool uses_frames(OrientationMode mode) noexcept { return mode != OrientationMode::kKeys; }

/// One rail's rotation-minimizing frames on a frame table shared by every rail of its path. The
/// transport is the same for every rail on a path, and it commutes with a rotation about the
/// tangent, so a rail seeded by another `up` has the table's normals turned about the tangent by
/// one constant angle: the angle, at the path's start, from the table's first normal to the rail's.
/// A rail whose first normal is the table's (every rail with the default up) reads the table as it
/// is, bit for bit the frames a table of its own would give. A loop's closing twist is the table's
/// (the same for every seed) unless the loop's transport is a mirror, where the turn reverses its
/// sense once round and the rail's own twist is spread instead. Copyable and small: two shared pointers (32 B), the second null for
/// a rail that reads the table as it is.
class RailFrames {
 public:
  RailFrames() = default;
  /// `table` is RotationMinimizingFrames(path, kFrameTableUp) of the rail's path (null on a path
  /// without frames is allowed); `up` the rail's up hint.
  RailFrames(std::shared_ptr<const RotationMinimizingFrames> table, const BakedPath& path, const glm::dvec3& up);

  /// The rail's unit normal at a location with its position and unit tangent, as
  /// RotationMinimizingFrames::normal_at. A path that never moves gives the rail's `up`.
  glm::dvec3 normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                       const glm::dvec3& tangent, FrameCursor* cursor = nullptr) const noexcept;
  /// The shared table (null when the rail was built without frames).
  const std::shared_ptr<const RotationMinimizingFrames>& table() const noexcept { return table_; }
  /// The rate (radians per unit distance) at which the rail's normals turn about the tangent beyond
  /// the transport: the closing twist spread along a loop (0 on an open path). The transport
  /// itself does not turn about the tangent, so a rotation-minimizing frame's angular velocity is
  /// t x dt/dtime plus this rate times d distance / dtime about t.
  double twist_per_distance() const noexcept;
  /// The constant turn (radians) about the tangent from the table's frames to this rail's.
  double seed_angle() const noexcept { return seed_ ? seed_->angle : 0.0; }

 private:
  // What a rail whose frames are not the table's own needs: its up (a path that never moves
  // returns it) and the turn. Shared, so that copies stay small; null for a rail that reads the
  // table as it is (and up == kFrameTableUp on a path without frames).
  struct Seed {
    glm::dvec3 up{0.0, 1.0, 0.0};  // the rail's up, normalized
    double angle = 0.0, cos = 1.0, sin = 0.0;
    double loop_twist_delta = 0.0;  // the rail's closing twist minus the table's (mirrored loops)
    double length = 0.0;
  };
  std::shared_ptr<const RotationMinimizingFrames> table_;
  std::shared_ptr<const Seed> seed_;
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
/// Whether perpendicular_up(forward, hint, ...) takes `hint` (it is not parallel to `forward`), so
/// that a caller can skip computing a fallback it would not use.
bool has_perpendicular_up(const glm::dvec3& forward, const glm::dvec3& hint) noexcept;
/// Both at once: when `hint` is not parallel to `forward`, *up = perpendicular_up(forward, hint, ...)
/// and true; otherwise false (*up untouched).
bool perpendicular_up_of(const glm::dvec3& forward, const glm::dvec3& hint, glm::dvec3* up) noexcept;

}  // namespace pathrail
