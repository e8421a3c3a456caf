// BakedRail: a path plus how something moves along it (the rail file's rails), baked for sampling:
// time -> wrapped time -> distance -> (segment, u) -> position, rotation, scale and camera values,
// every channel through the same chain so they agree frame by frame. Immutable and move-only;
// sampling is const, allocation-free, noexcept and thread-safe. The baked path and its
// rotation-minimizing frame table are shared (immutable, held by shared_ptr) by every rail built on
// them: a rail itself holds only its timing, keys and a constant roll of the shared frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "pathrail/core/transform.hpp"
#include "pathrail/path/baked_path.hpp"
#include "pathrail/rail/curves_1d.hpp"
#include "pathrail/rail/frames.hpp"
#include "pathrail/rail/markers.hpp"
#include "pathrail/rail/rail_modes.hpp"
#include "pathrail/rail/raw_rail.hpp"

namespace pathrail {

class FollowTrack;  // motion/auto_dolly.hpp
namespace detail {
struct RailExtras;  // what only some rails have (rail/rail_extras.hpp in the sources, not installed)
}  // namespace detail

/// Everything one sample of a rail gives. Units: seconds, world units, radians.
struct RailSample {
  double time = 0.0;      ///< The requested time.
  double distance = 0.0;  ///< Position on the path after wrapping, in [0, length].
  Transform transform;    ///< Position, rotation (local forward axis along travel), scale.
  double yfov = 0.8, znear = 0.1, zfar = 1000.0;  ///< Camera values (meaningful when has_camera()).
  glm::dvec3 velocity{0.0};          ///< World units per second (zero while clamped or static; only
                                     ///< computed when asked for: SampleFields::kVelocity).
  glm::dvec3 angular_velocity{0.0};  ///< Radians per second, world axis times rate (only computed
                                     ///< when asked for: SampleFields::kAngularVelocity).
};

/// What a sample computes besides its distance, transform and camera values. Velocities are opt-in:
/// the angular velocity alone costs more than all the rest of a sample.
enum class SampleFields : std::uint8_t {
  kTransform = 0,        ///< distance, position, rotation, scale, camera values (the default)
  kVelocity = 1,         ///< and the linear velocity
  kAngularVelocity = 2,  ///< and the angular velocity
  kVelocities = 3,       ///< and both
};
constexpr SampleFields operator|(SampleFields a, SampleFields b) noexcept {
  return static_cast<SampleFields>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
/// Whether `fields` asks for every field of `wanted`.
constexpr bool has_fields(SampleFields fields, SampleFields wanted) noexcept {
  return (static_cast<std::uint8_t>(fields) & static_cast<std::uint8_t>(wanted)) == static_cast<std::uint8_t>(wanted);
}

/// Caller-held state that makes frame-to-frame sampling O(1). One per camera and thread.
struct RailCursor {
  DistanceCursor distance;
  FrameCursor frames;
};

class BakedRail {
 public:
  BakedRail() noexcept;
  BakedRail(BakedRail&&) noexcept;
  BakedRail& operator=(BakedRail&&) noexcept;
  ~BakedRail();

  const std::string& name() const noexcept { return name_; }
  const BakedPath& path() const noexcept { return path_ ? *path_ : *empty_path(); }
  /// The shared baked path (other rails built on it hold the same pointer).
  const std::shared_ptr<const BakedPath>& shared_path() const noexcept { return path_; }
  /// The rail's rotation-minimizing frames: the path's shared frame table and the rail's seed
  /// angle about the tangent. Empty (no table) for `keys` orientation, which does not use them.
  const RailFrames& frames() const noexcept { return frames_; }
  bool has_camera() const noexcept { return has_camera_; }
  WrapMode wrap() const noexcept { return wrap_; }
  TimingMode timing_mode() const noexcept { return timing_mode_; }
  OrientationMode orientation_mode() const noexcept { return orientation_mode_; }
  /// When the motion begins, and how long it lasts (seconds): T of the rail file format.
  double start_time() const noexcept { return start_; }
  double duration() const noexcept { return duration_; }
  /// The distances along the path of the rail's roll, scale and yfov keys, ascending (where those
  /// curves' second derivatives can jump: exporters put a key there).
  std::vector<double> key_distances() const;
  /// The time-keyed channels (rail file `channels`; all empty when the rail has none).
  const RailChannels& channels() const noexcept;
  /// The rail time at which channel time 0 falls: a channel key at time k plays at rail time
  /// channel_origin() + k (on a clamp rail; loop and ping-pong rails repeat the motion's span).
  /// Under `keys` timing, path key times are on the same clock.
  double channel_origin() const noexcept;
  /// Index of the rail a look-at `target_rail` names, within the set it was built in; -1 if none.
  int target_rail_index() const noexcept { return target_rail_ >= 0 ? target_rail_ : -1; }
  /// Whether the rail looks at another rail (look-at with a `target_rail`), built in a set or not:
  /// a rail built alone then needs the target's position passed to sample().
  bool looks_at_rail() const noexcept { return target_rail_ != -1; }
  /// Follow timing (extension): the baked auto-dolly track (time -> unwrapped distance along this
  /// rail's path; include motion/auto_dolly.hpp to query it) and the index of the rail it follows
  /// within its set; an empty track and -1 for other timings.
  const FollowTrack& follow_track() const noexcept;
  int follow_rail_index() const noexcept { return follow_rail_; }

  /// Rail time -> motion time in [0, duration()] by the wrap mode (clamp, loop: floor-modulo,
  /// ping-pong: period 2T); *direction is +1, or -1 on ping-pong's way back. NaN gives 0;
  /// infinite times clamp (clamp) or give 0 (loop, ping-pong).
  double wrap_time(double time, double* direction = nullptr) const noexcept;

  /// The rail's markers (rail-file `markers`), built on its path: knot markers at their knot's
  /// distance. The set is closed (repeating every L, L stored as the seam 0) on a loop rail, even
  /// on an open path (its end and start are one instant), and on a clamp rail of a closed path;
  /// open on a ping-pong rail (a marker at L stays there: the far turn). A rail without markers has
  /// an empty set (of length 0: nothing is stored for it).
  const MarkerSet& markers() const noexcept;
  /// Unwrapped travel at `time`, in world units, what the marker queries take: clamp, the distance
  /// along the path; loop, lap * L + distance (laps counted from the start, negative before it);
  /// ping-pong, the phase distance of MarkerSet::crossed_ping_pong (lap * L + distance on the way
  /// out, lap * L + L - distance on the way back). Non-decreasing in time when the timing is
  /// (every timing but an overshooting cubic-bezier ease). NaN for NaN; +-inf for +-inf on loop and
  /// ping-pong (no crossings), the held ends on clamp. A rail of zero duration stays at 0.
  double travel(double time) const noexcept;
  /// The markers crossed while travel goes from `from` to `to` (values of travel()), by the wrap
  /// mode: MarkerSet::crossed, or crossed_ping_pong on a ping-pong rail. Half-open: a marker fires
  /// on arrival, so splitting one interval into frames fires the same markers in the same order.
  /// In travel order, into the caller's out[0 .. capacity); when not complete, call again with
  /// from = resume_from. No allocation.
  CrossingQuery crossed_travel(double from, double to, MarkerCrossing* out, std::size_t capacity) const noexcept;
  /// The markers crossed between rail times t0 and t1 (t0 < t1 for forward time):
  /// crossed_travel(travel(t0), travel(t1), ...). Resume with crossed_travel(resume_from, travel(t1)).
  CrossingQuery crossed(double t0, double t1, MarkerCrossing* out, std::size_t capacity) const noexcept;

  /// Samples at `time`. `target_position` is where a look-at rail with a target_rail looks (pass
  /// the target rail's position at the same time); the angular velocity then treats that point as
  /// still. RailSet::sample follows the target rail instead, its motion included. Never allocates.
  /// `fields` says which velocities to compute (none by default; those not asked for stay zero).
  /// Velocities are zero outside the motion of a clamp rail and at a NaN or infinite time. The
  /// angular velocity is in closed form for rmf, tangent and look-at frames (the tangent's turn
  /// t x dt/dtime from the curvature, the closing twist's and the roll's rates about the forward
  /// axis; an up frame's turn about it from the derivative of up made perpendicular). Elsewhere
  /// (keys orientation; where up is parallel to the direction, a look-at rail stands on its
  /// target, or the path does not move) it is a central difference of the rotation over
  /// +-1e-4 max(1, T) of motion time, one-sided (second order) where that would cross a wrap seam
  /// or an end (from the side the sample is on: a loop at the start, ping-pong at T arriving).
  RailSample sample(double time, RailCursor* cursor = nullptr, const glm::dvec3* target_position = nullptr,
                    SampleFields fields = SampleFields::kTransform) const noexcept;
  /// The same with the fields first: sample(time, cursor, nullptr, fields).
  RailSample sample(double time, SampleFields fields, RailCursor* cursor = nullptr) const noexcept {
    return sample(time, cursor, nullptr, fields);
  }
  /// The transform alone (what sample() gives as .transform), without the rest of a RailSample.
  Transform transform_at(double time, RailCursor* cursor = nullptr,
                         const glm::dvec3* target_position = nullptr) const noexcept;
  /// The transform in float, its position relative to `origin` (subtracted in double first, so
  /// that a large world keeps its precision near the camera).
  TransformF transform_at_f(double time, const glm::dvec3& origin = glm::dvec3(0.0), RailCursor* cursor = nullptr,
                            const glm::dvec3* target_position = nullptr) const noexcept;
  /// Samples at a distance along the path (world units) instead of a time, as engines ask for a
  /// transform at a distance: the placement, orientation and key channels there, with `time` and
  /// the velocities 0 (no timing is involved). Open paths clamp to [0, L], closed paths wrap.
  RailSample sample_at_distance(double distance, RailCursor* cursor = nullptr,
                                const glm::dvec3* target_position = nullptr) const noexcept;
  /// The same at a ratio of the length in [0, 1] (ratio * L).
  RailSample sample_at_ratio(double ratio, RailCursor* cursor = nullptr,
                             const glm::dvec3* target_position = nullptr) const noexcept;

  /// Asks the processor to load what the next sample with `cursor` will read: the rail's path,
  /// frame table and extras, and the table entries, curve and frame sample the cursor kept. A hint
  /// for batches over many rails (call it a few rails ahead); it changes no result.
  void prefetch(const RailCursor& cursor) const noexcept;

  /// Position only (what a target rail provides to the rail that looks at it).
  glm::dvec3 position_at(double time) const noexcept;

 private:
  friend class RailBuilderAccess;
  friend class RailSet;
  struct Motion {
    double tau = 0.0;        // motion time in [0, T] (wrap_time)
    double direction = 1.0;  // +1, or -1 on ping-pong's way back
    bool moving = false;     // inside the motion (not held by clamp) at a finite time
    double channel_time = 0.0;  // time less the motion's start: unwrapped on clamp, else tau
  };
  struct Placement {
    SegmentLocation at;
    double distance = 0.0;
    double speed = 0.0;  // d distance / d time (0 in keys timing), signed by direction
    glm::dvec3 position{0.0};  // of `at`, evaluated once for every channel
    glm::dvec3 tangent{0.0};   // unit tangent at `at` (zero on a path that never moves)
    FrameCursor* frames = nullptr;  // the caller's frame cursor, if any
    double channel_time = 0.0;  // Motion::channel_time (0 when placed by distance)
  };
  Motion motion(double time) const noexcept;
  // `keys` timing: the path time at motion time 0 (before the path's first key when time-keyed
  // channels begin earlier).
  double path_clock() const noexcept;
  double follow_travel(double time) const noexcept;  // travel() of a kFollow rail
  Placement place(const Motion& m, RailCursor* cursor) const noexcept;
  Placement place_at_distance(double distance, RailCursor* cursor) const noexcept;
  glm::dvec3 velocity(const Motion& m, const Placement& p) const noexcept;  // world units per second
  // The transform and camera values of a placement (the part of a sample every field set has).
  void fill_pose(const Placement& p, const glm::dvec3* target, RailSample* s) const noexcept;
  // The time-keyed scale (into *transform) and camera channels (into *s, when given).
  void apply_channels(double channel_time, Transform* transform, RailSample* s) const noexcept;
  glm::dquat orientation(const Placement& p, const glm::dvec3* target) const noexcept;
  glm::dvec3 angular_velocity(double time, const Motion& m, const glm::dvec3* target, const BakedRail* target_rail) const noexcept;
  // The angular velocity in closed form (rmf, tangent, look-at); false where the frame has none
  // there (then angular_velocity's finite difference). `target_velocity` is the look-at target's.
  bool analytic_angular_velocity(const Motion& m, const Placement& p, const glm::dvec3& rail_velocity,
                                 const glm::dvec3* target, const glm::dvec3& target_velocity,
                                 glm::dvec3* out) const noexcept;
  RailSample sample_impl(double time, RailCursor* cursor, const glm::dvec3* target, const BakedRail* target_rail,
                         SampleFields fields) const noexcept;

  static const std::shared_ptr<const BakedPath>& empty_path() noexcept;
  const detail::RailExtras& extras() const noexcept;  // *extras_, or the defaults when null

  // What every sample reads, 128 B: rails on one path share the path and the frame table, and the
  // rest of a rail is only what it has (extras_).
  std::shared_ptr<const BakedPath> path_ = empty_path();
  RailFrames frames_;  // the path's shared frame table and this rail's seed (rmf, tangent, look-at)
  std::string name_;
  double start_ = 0.0;     // motion start time
  double duration_ = 0.0;  // T
  double speed_ = 0.0;     // kSpeed
  int target_rail_ = -1;   // look-at target_rail: index of the target in the set, -2 when built alone
  int follow_rail_ = -1;   // kFollow timing: index of the followed rail in the set
  TimingMode timing_mode_ = TimingMode::kKeys;
  WrapMode wrap_ = WrapMode::kClamp;
  OrientationMode orientation_mode_ = OrientationMode::kRmf;
  ForwardAxis forward_ = ForwardAxis::kNegZ;
  // One byte of flags keeps the core at 128 B.
  bool has_roll_ : 1, has_scale_ : 1, has_yfov_keys_ : 1, has_camera_ : 1;
  bool has_channels_ : 1;  // time-keyed channels (in extras_)
  // What only some rails have (an ease, distance keys, profile and follow curves, an up or target,
  // rotation keys, roll, scale and yfov curves, the camera, markers), held behind a pointer that is
  // null for a rail with none of it (rmf orientation, speed or keys timing, no keys, no camera).
  std::unique_ptr<const detail::RailExtras> extras_;
};

}  // namespace pathrail
