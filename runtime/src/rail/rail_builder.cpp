// The rail builder: RawRail + RawPath -> BakedRail, and a file's rails -> RailSet.
#include "pathrail/rail/rail_builder.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <utility>

#include "detail/quat_math.hpp"
#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/motion/rail_profile.hpp"
#include "pathrail/rail/rail_check.hpp"
#include "rail/timing_curves.hpp"

namespace pathrail {

namespace {

using detail::normalized;
using detail::qdot;
using detail::quat_exp;
using detail::quat_log;

ProfileLimits profile_limits(const RailTiming& timing) {
  ProfileLimits limits;
  limits.max_speed = timing.max_speed;
  limits.max_acceleration = timing.max_acceleration;
  limits.has_max_jerk = timing.has_max_jerk;
  limits.max_jerk = timing.max_jerk;
  limits.has_max_lateral_acceleration = timing.has_max_lateral_acceleration;
  limits.max_lateral_acceleration = timing.max_lateral_acceleration;
  return limits;
}

}  // namespace

class RailBuilderAccess {
 public:
  // `follow_target`: the rail a `follow` timing follows, already built (null for other timings).
  static Result<BakedRail> build(const RawRail& raw, const RawPath& raw_path, const BuildOptions& options,
                                 const BakedRail* follow_target = nullptr) {
    Status s = raw.validate();
    if (!s) return s;
    Result<BakedPath> built = build_path(raw_path, options);
    if (!built) return built.status();
    BakedRail rail;
    rail.path_ = std::move(built).value();
    if (!(s = validate_rail_against_path(raw, rail.path_))) return s;
    const BakedPath& path = rail.path_;
    rail.name_ = raw.name;
    rail.timing_mode_ = raw.timing.mode;
    rail.wrap_ = raw.wrap;
    rail.orientation_ = raw.orientation;
    if (!(s = bake_timing(raw.timing, follow_target, &rail))) return s;
    rail.rmf_ = RotationMinimizingFrames(path, raw.orientation.up);
    if (raw.orientation.mode == OrientationMode::kKeys) bake_rotation_keys(raw.orientation, path.closed(), &rail);
    bake_channels(raw, &rail);
    if (Status m = bake_markers(raw, &rail); !m.ok()) return m;
    return rail;
  }

  static void set_target(BakedRail* rail, int index) { rail->target_rail_ = index; }
  static void set_follow_rail(BakedRail* rail, int index) { rail->follow_rail_ = index; }
  static std::vector<BakedRail>& rails_of(RailSet* set) { return set->rails_; }

 private:
  // Start, duration and what maps time to distance, by the timing mode, over rail->path_.
  static Status bake_timing(const RailTiming& timing, const BakedRail* follow_target, BakedRail* rail) {
    const BakedPath& path = rail->path_;
    switch (timing.mode) {
      case TimingMode::kKeys:
        rail->start_ = path.start_time() + timing.start;
        rail->duration_ = path.end_time() - path.start_time();
        break;
      case TimingMode::kSpeed:
        rail->start_ = timing.start;
        rail->speed_ = timing.speed;
        rail->duration_ = path.length() / timing.speed;
        break;
      case TimingMode::kDuration:
        rail->start_ = timing.start;
        rail->duration_ = timing.duration;
        rail->ease_ = timing.ease;
        break;
      case TimingMode::kDistanceKeys:
        rail->key_offset_ = timing.distance_keys.front().first;
        rail->start_ = rail->key_offset_ + timing.start;
        rail->duration_ = timing.distance_keys.back().first - rail->key_offset_;
        rail->distance_keys_ = MonotoneCubic(timing.distance_keys);
        break;
      case TimingMode::kProfile: return bake_profile_timing(timing, rail);
      case TimingMode::kFollow: return bake_follow_timing(timing, follow_target, rail);
    }
    return Status();
  }

  static Status bake_profile_timing(const RailTiming& timing, BakedRail* rail) {
    // The profile needs the baked path (its length; its curvature for a lateral limit).
    Result<RailProfile> profile = make_rail_profile(profile_limits(timing), rail->path_);
    if (!profile) return profile.status().with_location_prefix("timing/");
    auto curves = std::make_unique<detail::TimingCurves>();
    curves->profile = std::move(profile).value();
    rail->start_ = timing.start;
    rail->duration_ = curves->profile.duration();
    rail->timing_curves_ = std::move(curves);
    return Status();
  }

  // Extension: an auto-dolly simulated over the target's motion, at the target's times, so the
  // rail moves exactly while its target does.
  static Status bake_follow_timing(const RailTiming& timing, const BakedRail* follow_target, BakedRail* rail) {
    if (!follow_target) {
      return Status(ErrorCode::kUnsupported, "timing/target_rail",
                    "follow timing needs the rail it follows: build the rails together (build_rail_set)");
    }
    AutoDollyOptions dolly;
    dolly.smoothing_time = timing.smoothing_time;
    if (timing.has_max_speed) dolly.max_speed = timing.max_speed;
    if (timing.has_window) dolly.tracker.window = timing.window;
    const BakedRail* target = follow_target;
    Result<FollowTrack> track = bake_follow_track(
        rail->path_, [target](double t) { return target->position_at(t); }, target->start_time(), target->duration(),
        timing.rate, dolly);
    if (!track) return follow_bake_error(track.status());
    auto curves = std::make_unique<detail::TimingCurves>();
    curves->follow = std::move(track).value();
    rail->timing_curves_ = std::move(curves);
    rail->start_ = target->start_time();
    rail->duration_ = target->duration();
    return Status();
  }

  // Roll, scale and the camera; key distances wrap with the period L on a closed path.
  static void bake_channels(const RawRail& raw, BakedRail* rail) {
    const double period = rail->path_.closed() ? rail->path_.length() : 0.0;
    if (!raw.roll.empty()) {
      rail->roll_ = KeyCurve<double>(raw.roll, period);
      rail->has_roll_ = true;
    }
    if (!raw.scale.empty()) {
      rail->scale_ = KeyCurve<glm::dvec3>(raw.scale, period);
      rail->has_scale_ = true;
    }
    rail->has_camera_ = raw.has_camera;
    rail->camera_ = raw.camera;
    if (raw.has_camera && !raw.camera.yfov_keys.empty()) {
      rail->yfov_ = KeyCurve<double>(raw.camera.yfov_keys, period);
      rail->has_yfov_keys_ = true;
    }
  }
  // bake_follow_track() names its arguments; the rail file names the timing fields.
  static Status follow_bake_error(const Status& s) {
    const std::string& at = s.location();
    const char* field = at == "rate_hz"          ? "timing/rate"
                        : at == "smoothing_time" ? "timing/smoothing_time"
                        : at == "max_speed"      ? "timing/max_speed"
                        : at == "tracker/window" ? "timing/window"
                                                 : "timing/target_rail";  // start, duration, target
    return Status(s.code(), field, s.message());
  }

  // Markers by the wrap mode: a loop rail repeats every L (closed semantics even on an open path:
  // its end and start are one instant); ping-pong runs over [0, L] and back (open semantics, so a
  // marker at L fires at the far turn); clamp follows the path.
  static Status bake_markers(const RawRail& raw, BakedRail* rail) {
    const BakedPath& path = rail->path_;
    const double length = path.length();
    std::vector<Marker> list;
    list.reserve(raw.markers.size());
    for (const RailMarker& m : raw.markers) {
      // Distances may exceed L by the rail-file tolerance (rail_check.cpp); they are at the end.
      list.push_back(m.key ? marker_at_key(path, *m.key, m.name) : Marker{m.name, std::min(m.distance, length)});
    }
    const bool closed = raw.wrap == WrapMode::kLoop || (raw.wrap == WrapMode::kClamp && path.closed());
    Result<MarkerSet> set = build_markers(length, closed, std::move(list));
    if (!set) return set.status();
    rail->markers_ = std::move(set).value();
    return Status();
  }

  static void bake_rotation_keys(const RailOrientation& o, bool closed, BakedRail* rail) {
    std::vector<glm::dquat>& q = rail->rotations_;
    for (const glm::dquat& r : o.rotations) q.push_back(normalized(r));
    for (std::size_t i = 1; i < q.size(); ++i)
      if (qdot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];  // neighbours in one hemisphere
    if (o.interpolation != RotationInterpolation::kCubic) return;
    // Shoemake's squad inner points s_i = q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4);
    // the ends of an open path use s = q (so the end segments start and finish with the slerp's
    // rate towards their neighbour), a closed path wraps. C1 in u, i.e. in the global parameter.
    const std::size_t n = q.size();
    std::vector<glm::dquat>& s = rail->squad_inner_;
    s.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool end = i == 0 || i + 1 == n;
      if (end && !closed) {
        s[i] = q[i];
        continue;
      }
      // On a closed path the last key equals the first; their neighbours are q[n-2] and q[1].
      const glm::dquat prev = i == 0 ? q[n - 2] : q[i - 1];
      const glm::dquat next = i + 1 == n ? q[1] : q[i + 1];
      const glm::dquat inv = glm::conjugate(q[i]);
      glm::dquat a = inv * next, b = inv * prev;
      if (a.w < 0.0) a = -a;
      if (b.w < 0.0) b = -b;
      const glm::dquat l = quat_log(a) + quat_log(b);
      s[i] = normalized(q[i] * quat_exp(l * -0.25));
    }
  }
};

Result<BakedRail> build_rail(const RawRail& rail, const RawPath& path, const BuildOptions& options) {
  return RailBuilderAccess::build(rail, path, options);
}

Result<RailSet> build_rail_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const BuildOptions& options) {
  RailSet set;
  // Follow rails after the rails they follow; built into file order.
  std::vector<std::size_t> order;
  if (Status s = order_follow_rails(rails, &order); !s.ok()) return s;
  std::vector<BakedRail> built(rails.size());
  for (const std::size_t i : order) {
    const std::string prefix = "/rails/" + std::to_string(i) + "/";
    const RawPath* path = nullptr;
    std::size_t path_index = 0;
    for (std::size_t j = 0; j < paths.size(); ++j)
      if (paths[j].name == rails[i].path) {
        path = &paths[j];
        path_index = j;
      }
    if (!path) return Status(ErrorCode::kUnresolvedName, prefix + "path", "no path named '" + rails[i].path + "'");
    Status path_status = path->validate();
    if (!path_status) return path_status.with_location_prefix("/paths/" + std::to_string(path_index) + "/");
    int follow = -1;
    if (rails[i].timing.mode == TimingMode::kFollow) {
      for (std::size_t j = 0; j < rails.size() && follow < 0; ++j)
        if (rails[j].name == rails[i].timing.target_rail) follow = static_cast<int>(j);
    }
    Result<BakedRail> rail = RailBuilderAccess::build(rails[i], *path, options,
                                                      follow >= 0 ? &built[static_cast<std::size_t>(follow)] : nullptr);
    if (!rail) return rail.status().with_location_prefix(prefix);
    built[i] = std::move(rail).value();
    RailBuilderAccess::set_follow_rail(&built[i], follow);
  }
  RailBuilderAccess::rails_of(&set) = std::move(built);
  for (std::size_t i = 0; i < rails.size(); ++i) {
    const std::string& target = rails[i].orientation.target_rail;
    if (rails[i].orientation.mode != OrientationMode::kLookAt || target.empty()) continue;
    const int index = set.find(target);
    if (index < 0 || static_cast<std::size_t>(index) == i)
      return Status(ErrorCode::kUnresolvedName, "/rails/" + std::to_string(i) + "/orientation/target_rail",
                    "no other rail named '" + target + "'");
    RailBuilderAccess::set_target(&RailBuilderAccess::rails_of(&set)[i], index);
  }
  return set;
}

}  // namespace pathrail
