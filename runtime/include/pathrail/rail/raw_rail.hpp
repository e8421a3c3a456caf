// RawRail: how something moves along a path (the rail file's "rails", docs/rail-file.md): timing, wrap, orientation,
// roll, scale and camera. Plain data, as authored; validate() checks what it can without the path.
// What needs the path (distances within its length, a step path taking only `keys` timing, one
// rotation key per knot) is checked by validate_rail_against_path() in rail_check.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/core/status.hpp"
#include "pathrail/rail/rail_modes.hpp"
#include "pathrail/rail/time_channels.hpp"

namespace pathrail {

/// An easing curve mapping the fraction of time to the fraction of distance.
struct Ease {
  enum class Kind { kLinear, kSmoothstep, kCubicBezier };
  Kind kind = Kind::kLinear;
  /// CSS cubic-bezier(x1, y1, x2, y2) control values; x1 and x2 in [0, 1]. Used by kCubicBezier.
  std::array<double, 4> bezier{0.0, 0.0, 1.0, 1.0};
  /// The name it was written with ("ease-in", "linear"...), or empty for an explicit [x1,y1,x2,y2].
  /// The writer writes the name when it is a named cubic ease whose values match `bezier` exactly,
  /// else the four numbers; kLinear and kSmoothstep are always written by name.
  std::string name = "linear";
};

/// Parses an ease name (linear, smoothstep, ease-in, ease-out, ease-in-out); false when unknown
/// (then *out is unchanged). The named cubic eases are CSS's: ease-in = cubic-bezier(.42, 0, 1, 1),
/// ease-out = (0, 0, .58, 1), ease-in-out = (.42, 0, .58, 1). Sets kind, bezier and name.
bool parse_ease_name(const std::string& name, Ease* out) noexcept;

struct RailTiming {
  TimingMode mode = TimingMode::kKeys;
  double speed = 0.0;      ///< World units per second, > 0 (kSpeed).
  double duration = 0.0;   ///< Seconds, > 0 (kDuration).
  Ease ease;               ///< kDuration.
  std::vector<std::pair<double, double>> distance_keys;  ///< (seconds, distance), >= 2 keys (kDistanceKeys).
  // kProfile (extension): a trapezoid (max_speed, max_acceleration), an S-curve with max_jerk, or a
  // curvature-limited profile with max_lateral_acceleration (not both of the optional two).
  double max_speed = 0.0;         ///< World units / s, > 0 (kProfile).
  double max_acceleration = 0.0;  ///< World units / s^2 along the path, > 0 (kProfile).
  bool has_max_jerk = false;
  double max_jerk = 0.0;          ///< World units / s^3, > 0, when has_max_jerk (S-curve).
  bool has_max_lateral_acceleration = false;
  double max_lateral_acceleration = 0.0;  ///< v^2 kappa limit, world units / s^2, > 0, when has_... .
  // kFollow (extension): the distance along this rail's path follows the projection of
  // `target_rail`'s position at the same time, smoothed by a critically damped spring (AutoDolly),
  // baked by bake_follow_track() over the target's motion at `rate` Hz. Start and duration are the
  // target's; `start` is not used. max_speed (above) is the optional speed cap (has_max_speed).
  std::string target_rail;      ///< Name of the rail followed; non-empty, not this rail (kFollow).
  double smoothing_time = 0.25; ///< Seconds, finite and >= 0 (kFollow; 0 = no smoothing; required in files).
  bool has_max_speed = false;   ///< kFollow: max_speed given (else no cap).
  bool has_rate = false;
  double rate = 120.0;          ///< Hz of the bake, finite and > 0 (kFollow; 120 when not given).
  bool has_window = false;
  double window = 0.0;          ///< Tracker window, world units, finite and >= 0 (kFollow; 0 = its default).
  double start = 0.0;      ///< Seconds: when the motion begins (kSpeed, kDuration, kProfile; also kKeys/kDistanceKeys offsets).
  bool start_given = false;  ///< True when the file had `start` (the writer then writes it back).
};

struct RailOrientation {
  OrientationMode mode = OrientationMode::kRmf;
  glm::dvec3 up{0.0, 1.0, 0.0};   ///< World up hint; non-zero.
  ForwardAxis forward = ForwardAxis::kNegZ;
  // look-at
  bool has_target = false;
  glm::dvec3 target{0.0};         ///< World point (kLookAt with a fixed target).
  std::string target_rail;        ///< Or another rail's name, sampled at the same time.
  // keys
  /// One unit quaternion per knot (kKeys); on a closed path the last (back at point 0) must be the
  /// same rotation as the first (q or -q, within 1e-6 per component after normalizing). Files store
  /// [x, y, z, w]; glm::dquat's constructor takes (w, x, y, z).
  std::vector<glm::dquat> rotations;
  RotationInterpolation interpolation = RotationInterpolation::kSlerp;
};

/// Where a roll, scale or yfov key sits along the path (rail file version 2): at its pair's
/// distance, at a knot (its cumulative distance, so the key follows the knot when the path changes
/// and can be moved by remap_knot_anchors(), key_anchors.hpp), or at a fraction of the length
/// (ratio * L, so it keeps its place when the path is stretched). A key list's anchors are kept in
/// a vector parallel to its pairs (RawRail::roll_anchors...); an empty one means every key is at
/// its distance, which is all a version-1 file holds. For a knot or ratio key the pair's distance
/// is not used (the reader sets it to 0): the builder resolves it from the path.
struct KeyAnchor {
  enum class Kind { kDistance, kKnot, kRatio };
  Kind kind = Kind::kDistance;
  std::size_t knot = 0;  ///< kKnot: the knot index, 0 .. segments.
  double ratio = 0.0;    ///< kRatio: the fraction of the path's length, in [0, 1].

  static KeyAnchor at_distance() noexcept { return KeyAnchor{}; }
  static KeyAnchor at_knot(std::size_t k) noexcept { return KeyAnchor{Kind::kKnot, k, 0.0}; }
  static KeyAnchor at_ratio(double r) noexcept { return KeyAnchor{Kind::kRatio, 0, r}; }
};

/// The anchor of key i of a list (distance when the list is empty or shorter).
inline KeyAnchor anchor_of(const std::vector<KeyAnchor>& anchors, std::size_t i) noexcept {
  return i < anchors.size() ? anchors[i] : KeyAnchor{};
}

/// True when some anchor is a knot or a ratio: the keys' places then need the path (and the list
/// needs rail file version 2).
inline bool uses_path_anchors(const std::vector<KeyAnchor>& anchors) noexcept {
  for (const KeyAnchor& a : anchors)
    if (a.kind != KeyAnchor::Kind::kDistance) return true;
  return false;
}

struct RailCamera {
  double yfov = 0.8;    ///< Radians, in (0, pi).
  double znear = 0.1;   ///< World units, > 0.
  double zfar = 1000;   ///< World units, > znear.
  std::vector<std::pair<double, double>> yfov_keys;  ///< (distance, radians).
  std::vector<KeyAnchor> yfov_anchors{};  ///< Parallel to yfov_keys, or empty (all distances).
};

/// A named marker on a rail's path (rail-file `markers`, an extension of the rail file format): at a
/// distance along the path, at a knot, or at a fraction of the length. Baked into the rail's
/// MarkerSet (markers.hpp).
struct RailMarker {
  std::string name;  ///< Non-empty; need not be unique (crossings report the marker's index).
  /// World units along the path, in [0, L] (used when `key` and `ratio` are empty). On a closed
  /// path L is the seam, the same place as 0.
  double distance = 0.0;
  /// Knot index in [0, segments]: the marker sits at that knot's cumulative distance. The file
  /// keeps it as a key (the writer writes `key`, not the distance).
  std::optional<std::size_t> key;
  /// Fraction of the path's length in [0, 1] (rail file version 2): the marker sits at ratio * L.
  /// Not with `key`.
  std::optional<double> ratio{};
};

struct RawRail {
  std::string name;
  std::string path;  ///< Name of the path it follows.
  RailTiming timing;
  WrapMode wrap = WrapMode::kClamp;
  RailOrientation orientation;
  std::vector<std::pair<double, double>> roll;  ///< (distance, radians), distances strictly increasing.
  std::vector<KeyAnchor> roll_anchors{};  ///< Parallel to roll, or empty (all distances); KeyAnchor.
  std::vector<std::pair<double, glm::dvec3>> scale;  ///< (distance, [sx, sy, sz]).
  std::vector<KeyAnchor> scale_anchors{};  ///< Parallel to scale, or empty (all distances).
  bool has_camera = false;  ///< True when the rail has a `camera` object (the sampler then outputs yfov).
  RailCamera camera;
  std::vector<RailMarker> markers;  ///< Optional, in file order (extension; see RailMarker).
  /// Time-keyed rotation, scale and camera channels (rail file version 2; time_channels.hpp). A
  /// present channel overrides what the rail's other fields give: rotation the orientation (then
  /// no `orientation` object and no roll), scale the (1, 1, 1) default (not with `scale` keys),
  /// yfov/znear/zfar the camera's values (a camera needed; yfov not with yfov keys). Sampled at
  /// the rail's time less its timing's `start`, on the clock of the path's key times for `keys`
  /// timing and from the motion's start for the other timings; on a loop or ping-pong rail at the
  /// wrapped time. Under `keys` timing the rail's motion spans the channels' keys too.
  RailChannels channels;

  /// Checks every rule that does not need the path, in this order (first failure returned; the
  /// location is relative to the rail, e.g. "timing/speed", "roll/3/0"):
  ///  1. `name` and `path` non-empty (kMissingField);
  ///  2. timing: `start` finite; kSpeed: speed finite and > 0; kDuration: duration finite and > 0,
  ///     a kCubicBezier ease finite with x1, x2 in [0, 1] ("timing/ease/0" or "/2"); kDistanceKeys:
  ///     at least 2 keys (kTooFewPoints), finite, t strictly increasing (kNotIncreasing at
  ///     "timing/keys/I/0"), d >= 0 (kOutOfRange) and non-decreasing ("timing/keys/I/1");
  ///     kProfile: max_speed, max_acceleration (and max_jerk, max_lateral_acceleration when given)
  ///     finite (kNotFinite) and > 0 (kOutOfRange) at "timing/max_speed" etc.; max_jerk with
  ///     max_lateral_acceleration is kUnsupported at "timing/max_jerk"; kFollow: target_rail
  ///     non-empty (kMissingField) and not this rail (kUnresolvedName) at "timing/target_rail",
  ///     smoothing_time finite and >= 0, max_speed (when given) and rate (when given) finite and > 0,
  ///     window (when given) finite and >= 0 (kNotFinite / kOutOfRange at "timing/<field>");
  ///  3. orientation: `up` finite and non-zero; kLookAt: exactly one of `target` (has_target, finite)
  ///     and `target_rail` (kMissingField at "orientation/target" when neither, kUnsupported at
  ///     "orientation/target_rail" when both), and target_rail != name (kUnresolvedName); kKeys: at
  ///     least one rotation (kMissingField), each finite ("orientation/rotations/I/K", K in file order
  ///     x, y, z, w) and of length 1 within 1e-3 (kOutOfRange; they are normalized when baked);
  ///  4. roll, scale (and camera yfov_keys): an anchor list empty or one per key (kBadCount at
  ///     "roll"); values finite; distances finite and >= 0; ratios finite (kNotFinite) and in
  ///     [0, 1] (kOutOfRange at "roll/I/ratio"). Distances strictly increasing when every key is
  ///     at a distance; a list with knot or ratio keys is checked for order once the keys are
  ///     placed on the path (validate_rail_against_path). Locations of a knot or ratio key (an
  ///     object in the file): "roll/I/key", "roll/I/ratio", "roll/I/value" ("scale/I/value/K");
  ///  5. with has_camera: yfov in (0, pi), znear > 0, zfar > znear, yfov_keys values in (0, pi);
  ///  6. markers: a non-empty name (kMissingField at "markers/I/name"); not both key and ratio
  ///     (kUnsupported at "markers/I/ratio"); a ratio finite and in [0, 1] ("markers/I/ratio");
  ///     else, without a key, a finite distance (kNotFinite) >= 0 (kOutOfRange at
  ///     "markers/I/distance");
  ///  7. channels: RailChannels::validate(), then kUnsupported for a rotation
  ///     channel with an orientation other than rmf or with roll, a scale channel with scale keys,
  ///     a yfov channel with yfov keys, and kMissingField for a camera channel without has_camera,
  ///     at "channels/<name>".
  /// Fields that do not belong to the modes in use (e.g. `speed` in kKeys timing) are not checked.
  /// The path-dependent rules (distances <= L, one rotation per knot, step paths, knot anchors
  /// at knots that exist, the order of keys placed by knot or ratio) are in
  /// validate_rail_against_path() (rail_check.hpp). Whether target_rail names an existing rail is
  /// the reader's check (it needs the other rails).
  Status validate() const;
};

}  // namespace pathrail
