// The rail builder: RawRail + RawPath -> BakedRail, and a file's rails -> RailSet.
#include "pathrail/rail/rail_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

#include "detail/quat_math.hpp"
#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/motion/rail_profile.hpp"
#include "pathrail/rail/key_anchors.hpp"
#include "pathrail/rail/rail_check.hpp"
#include "rail/rail_extras.hpp"

namespace pathrail {

namespace {

using detail::normalized;
using detail::qdot;
using detail::quat_exp;
using detail::quat_log;
using detail::TimingExtras;

// A whole count as digits (counts here may pass 2^64 as doubles: then in exponent form).
std::string count_text(double v) {
  if (v >= 0.0 && v < 1e18) return std::to_string(static_cast<unsigned long long>(v));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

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
  // `path`: the rail's baked path (shared, not null). `frames`: the path's frame table, or null to
  // bake one when the rail uses frames. `follow_target`: the rail a `follow` timing follows, already
  // built (null for other timings).
  static Result<BakedRail> build(const RawRail& raw, std::shared_ptr<const BakedPath> path,
                                 std::shared_ptr<const RotationMinimizingFrames> frames,
                                 const BakedRail* follow_target = nullptr, const BuildOptions& options = {}) {
    Status s = raw.validate();
    if (!s) return s;
    if (!(s = validate_rail_against_path(raw, *path))) return s;
    BakedRail rail;
    rail.path_ = std::move(path);
    rail.name_ = raw.name;
    rail.timing_mode_ = raw.timing.mode;
    rail.wrap_ = raw.wrap;
    rail.orientation_mode_ = raw.orientation.mode;
    rail.forward_ = raw.orientation.forward;
    // A target rail is resolved to its index by the set (set_target); built alone, it is named only.
    if (raw.orientation.mode == OrientationMode::kLookAt && !raw.orientation.target_rail.empty()) rail.target_rail_ = -2;
    auto extras = std::make_unique<detail::RailExtras>();
    if (!(s = bake_timing(raw.timing, follow_target, options, &rail, extras.get()))) return s;
    if (!(s = bake_time_channels(raw, &rail, extras.get()))) return s;
    // A rotation channel is the orientation: no frames are needed.
    if (uses_frames(raw.orientation.mode) && raw.channels.rotation.empty()) {
      if (!frames) frames = make_frame_table(*rail.path_);
      rail.frames_ = RailFrames(std::move(frames), *rail.path_, raw.orientation.up);
    } else {
      bake_rotation_keys(raw.orientation, *rail.path_, extras.get());
    }
    extras->up = raw.orientation.up;
    extras->target = raw.orientation.target;
    bake_channels(raw, &rail, extras.get());
    if (Status m = bake_markers(raw, *rail.path_, extras.get()); !m.ok()) return m;
    // A plain rail reads none of the extras: it keeps only its core.
    if (needs_extras(raw)) rail.extras_ = std::move(extras);
    return rail;
  }

  static void set_target(BakedRail* rail, int index) { rail->target_rail_ = index; }
  static void set_follow_rail(BakedRail* rail, int index) { rail->follow_rail_ = index; }
  static void fill(RailSet* set, std::vector<BakedRail> rails, std::vector<std::size_t> file_indices,
                   std::vector<std::shared_ptr<const BakedPath>> paths) {
    set->rails_ = std::move(rails);
    set->file_indices_ = std::move(file_indices);
    set->paths_ = std::move(paths);
  }

 private:
  // What only some rails have: an ease, distance keys or timing curves, an up or target (tangent,
  // look-at), rotation keys, key curves, a camera, markers.
  static bool needs_extras(const RawRail& raw) {
    const bool plain_timing = raw.timing.mode == TimingMode::kSpeed || raw.timing.mode == TimingMode::kKeys;
    // Samples carry the camera values even without a camera (RailSample's defaults when unchanged).
    const RailCamera defaults;
    const bool camera_values = raw.camera.yfov != defaults.yfov || raw.camera.znear != defaults.znear ||
                               raw.camera.zfar != defaults.zfar;
    return !plain_timing || raw.orientation.mode != OrientationMode::kRmf || !raw.roll.empty() || !raw.scale.empty() ||
           raw.has_camera || camera_values || !raw.markers.empty() || raw.channels.any();
  }

  // Time-keyed channels, on the clock of the timing's own keys: the path's key times for `keys`
  // timing (whose motion then spans the channels' keys as well as the path's, as a glTF
  // animation's clock spans all its samplers), the distance keys' for `distance-keys`, the
  // motion's start for the others.
  static Status bake_time_channels(const RawRail& raw, BakedRail* rail, detail::RailExtras* x) {
    if (!raw.channels.any()) return Status();
    detail::KeyExtras& keys = x->keys_to_fill();
    keys.channels = raw.channels;
    rail->has_channels_ = true;
    if (raw.timing.mode == TimingMode::kDistanceKeys) keys.channel_clock = raw.timing.distance_keys.front().first;
    if (raw.timing.mode != TimingMode::kKeys) return Status();
    double first = 0.0, last = 0.0;
    raw.channels.key_span(&first, &last);
    const BakedPath& path = *rail->path_;
    const double begin = std::min(first, path.start_time()), end = std::max(last, path.end_time());
    if (!std::isfinite(end - begin))
      return Status(ErrorCode::kOutOfRange, "channels", "the channels' and the path's key times span more than a double holds");
    keys.channel_clock = begin;
    rail->start_ = begin + raw.timing.start;
    rail->duration_ = end - begin;
    return Status();
  }

  // Start, duration and what maps time to distance, by the timing mode, over the rail's path.
  static Status bake_timing(const RailTiming& timing, const BakedRail* follow_target, const BuildOptions& options,
                            BakedRail* rail, detail::RailExtras* x) {
    const BakedPath& path = *rail->path_;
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
        x->timing_to_fill().ease = timing.ease;
        break;
      case TimingMode::kDistanceKeys:
      {
        TimingExtras& keys = x->timing_to_fill();
        keys.key_offset = timing.distance_keys.front().first;
        rail->start_ = keys.key_offset + timing.start;
        rail->duration_ = timing.distance_keys.back().first - keys.key_offset;
        keys.distance_keys = MonotoneCubic(timing.distance_keys);
      }
        break;
      case TimingMode::kProfile: return bake_profile_timing(timing, rail, x);
      case TimingMode::kFollow: return bake_follow_timing(timing, follow_target, options, rail, x);
    }
    return Status();
  }

  static Status bake_profile_timing(const RailTiming& timing, BakedRail* rail, detail::RailExtras* x) {
    // The profile needs the baked path (its length; its curvature for a lateral limit).
    Result<RailProfile> profile = make_rail_profile(profile_limits(timing), *rail->path_);
    if (!profile) return profile.status().with_location_prefix("timing/");
    rail->start_ = timing.start;
    rail->duration_ = profile->duration();
    x->timing_to_fill().profile = std::make_unique<const RailProfile>(std::move(profile).value());
    return Status();
  }

  // Extension: an auto-dolly simulated over the target's motion, at the target's times, so the
  // rail moves exactly while its target does.
  static Status bake_follow_timing(const RailTiming& timing, const BakedRail* follow_target,
                                   const BuildOptions& options, BakedRail* rail, detail::RailExtras* x) {
    if (!follow_target) {
      return Status(ErrorCode::kUnsupported, "timing/target_rail",
                    "follow timing needs the rail it follows: build the rails together (build_rail_set)");
    }
    if (Status s = check_follow_work(timing, *follow_target, *rail->path_, options); !s) return s;
    AutoDollyOptions dolly;
    dolly.smoothing_time = timing.smoothing_time;
    if (timing.has_max_speed) dolly.max_speed = timing.max_speed;
    if (timing.has_window) dolly.tracker.window = timing.window;
    const BakedRail* target = follow_target;
    Result<FollowTrack> track = bake_follow_track(
        *rail->path_, [target](double t) { return target->position_at(t); }, target->start_time(), target->duration(),
        timing.rate, dolly);
    if (!track) return follow_bake_error(track.status());
    x->timing_to_fill().follow = std::make_unique<const FollowTrack>(std::move(track).value());
    rail->start_ = target->start_time();
    rail->duration_ = target->duration();
    return Status();
  }

  // Each bake sample runs a tracker search that may visit every segment of the path (a jump), so
  // the cost is samples x segments: refused before the simulation when over the budget. A sample
  // count over the track's own cap is left to bake_follow_track, which names that cap.
  static Status check_follow_work(const RailTiming& timing, const BakedRail& target, const BakedPath& path,
                                  const BuildOptions& options) {
    const double steps = target.duration() * timing.rate;
    if (!(steps <= static_cast<double>(kMaxFollowTrackSamples))) return Status();
    const double samples = std::floor(steps) + 2.0;
    const double segments = std::max(1.0, static_cast<double>(path.segment_count()));
    const double work = samples * segments;
    if (work <= options.max_follow_work) return Status();
    return Status(ErrorCode::kLimitExceeded, "timing/rate",
                  "a follow rail bakes " + count_text(samples) + " samples (rate x duration) on a path of " +
                      count_text(segments) + " segments: " + count_text(work) +
                      " tracker steps, more than the budget of " + count_text(options.max_follow_work) +
                      " (max_follow_work)");
  }

  // Roll, scale and the camera; key distances wrap with the period L on a closed path. Knot and
  // ratio keys are placed on the path first, then curved exactly as distance keys.
  static void bake_channels(const RawRail& raw, BakedRail* rail, detail::RailExtras* x) {
    const BakedPath& path = *rail->path_;
    const double period = path.closed() ? path.length() : 0.0;
    if (!raw.roll.empty()) {
      x->keys_to_fill().roll = KeyCurve<double>(resolve_keys(raw.roll, raw.roll_anchors, path), period);
      rail->has_roll_ = true;
    }
    if (!raw.scale.empty()) {
      x->keys_to_fill().scale = KeyCurve<glm::dvec3>(resolve_keys(raw.scale, raw.scale_anchors, path), period);
      rail->has_scale_ = true;
    }
    rail->has_camera_ = raw.has_camera;
    x->yfov_value = raw.camera.yfov;
    x->znear = raw.camera.znear;
    x->zfar = raw.camera.zfar;
    if (raw.has_camera && !raw.camera.yfov_keys.empty()) {
      x->keys_to_fill().yfov = KeyCurve<double>(resolve_keys(raw.camera.yfov_keys, raw.camera.yfov_anchors, path), period);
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
  static Status bake_markers(const RawRail& raw, const BakedPath& path, detail::RailExtras* x) {
    if (raw.markers.empty()) return Status();  // none: no keys part for them
    const double length = path.length();
    std::vector<Marker> list;
    list.reserve(raw.markers.size());
    for (const RailMarker& m : raw.markers) {
      // Distances may exceed L by the rail-file tolerance (rail_check.cpp); they are at the end.
      list.push_back(m.key ? marker_at_key(path, *m.key, m.name) : Marker{m.name, resolve_marker_distance(m, path)});
    }
    const bool closed = raw.wrap == WrapMode::kLoop || (raw.wrap == WrapMode::kClamp && path.closed());
    Result<MarkerSet> set = build_markers(length, closed, std::move(list));
    if (!set) return set.status();
    x->keys_to_fill().markers = std::move(set).value();
    return Status();
  }

  static void bake_rotation_keys(const RailOrientation& o, const BakedPath& path, detail::RailExtras* x) {
    const bool closed = path.closed();
    std::vector<glm::dquat>& q = x->keys_to_fill().rotations;
    for (const glm::dquat& r : o.rotations) q.push_back(normalized(r));
    for (std::size_t i = 1; i < q.size(); ++i)
      if (qdot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];  // neighbours in one hemisphere
    if (o.interpolation == RotationInterpolation::kCubicC1) {
      bake_rotation_c1(q, path, &x->keys_to_fill().c1);
      return;
    }
    if (o.interpolation != RotationInterpolation::kCubic) return;
    // Shoemake's squad inner points s_i = q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4);
    // the ends of an open path use s = q (so the end segments start and finish with the slerp's
    // rate towards their neighbour), a closed path wraps. C1 in u, i.e. in the global parameter.
    const std::size_t n = q.size();
    std::vector<glm::dquat>& s = x->keys_to_fill().squad_inner;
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

  // The cubic-c1 spline: C1 in distance. Per segment i of length ds_i, v_i = 2 log(q_i^-1 q_i+1)
  // (the rotation vector, the same in q_i's and q_i+1's body frames) and the chord rate
  // w_i = v_i / ds_i. The knot's angular velocity per unit distance (body frame) is the
  // length-weighted three-point estimate w_k = (ds_k w_k-1 + ds_k-1 w_k) / (ds_k-1 + ds_k); open
  // ends take their one segment's w, a closed path wraps (the last knot is the first), a knot
  // beside a segment of no length takes its other side's (none: zero). On segment i,
  // q(f) = q_i Exp(h(f)) with h the cubic Hermite h(0) = 0, h(1) = v_i, h'(0) = ds_i w_i,
  // h'(1) = Jr^-1(v_i) ds_i w_i+1: the body angular velocity is Jr(h) h' (Jr the right Jacobian of
  // SO(3), Jr(0) = I), so d/ds at f = 0 is w_i and at f = 1 (q = q_i+1) is w_i+1 on both sides
  // of every knot.
  static glm::dvec3 right_jacobian_inverse(const glm::dvec3& phi, const glm::dvec3& x) {
    const double theta = detail::norm(phi);
    // Jr^-1 = I + [phi]x / 2 + (1 / theta^2 - cot(theta / 2) / (2 theta)) [phi]x^2, finite for theta < 2 pi.
    const double c = theta < 1e-4 ? 1.0 / 12.0 + theta * theta / 720.0
                                  : 1.0 / (theta * theta) - std::cos(0.5 * theta) / (2.0 * theta * std::sin(0.5 * theta));
    const glm::dvec3 px = detail::cross(phi, x);
    return x + 0.5 * px + c * detail::cross(phi, px);
  }

  static void bake_rotation_c1(const std::vector<glm::dquat>& q, const BakedPath& path,
                               std::vector<detail::RotationC1Segment>* out) {
    const std::vector<double>& knots = path.cumulative_lengths();
    const std::size_t n = q.size();
    if (n < 2 || knots.size() != n) return;  // one key, or no segments: the key itself
    const std::size_t segments = n - 1;
    const double tiny = 1e-12 * std::max(1.0, path.length());
    std::vector<double> ds(segments);
    std::vector<glm::dvec3> v(segments), w(segments, glm::dvec3(0.0));
    for (std::size_t i = 0; i < segments; ++i) {
      glm::dquat r = glm::conjugate(q[i]) * q[i + 1];
      if (r.w < 0.0) r = -r;
      const glm::dquat l = quat_log(r);
      v[i] = 2.0 * glm::dvec3(l.x, l.y, l.z);
      ds[i] = knots[i + 1] - knots[i];
      if (ds[i] > tiny) w[i] = v[i] / ds[i];
    }
    auto live = [&](std::size_t i) { return ds[i] > tiny; };
    const bool closed = path.closed();
    std::vector<glm::dvec3> omega(n, glm::dvec3(0.0));
    for (std::size_t k = 0; k < n; ++k) {
      const bool has_prev = k > 0 || closed, has_next = k + 1 < n || closed;
      const std::size_t prev = k > 0 ? k - 1 : segments - 1, next = k + 1 < n ? k : 0;
      const bool a = has_prev && live(prev), b = has_next && live(next);
      if (a && b) omega[k] = (ds[next] * w[prev] + ds[prev] * w[next]) / (ds[prev] + ds[next]);
      else if (a) omega[k] = w[prev];
      else if (b) omega[k] = w[next];
    }
    out->resize(segments);
    for (std::size_t i = 0; i < segments; ++i) {
      detail::RotationC1Segment& c = (*out)[i];
      c.v = v[i];
      c.start = knots[i];
      if (!live(i)) continue;  // slerp
      c.inv_length = 1.0 / ds[i];
      c.m0 = omega[i] * ds[i];
      c.m1 = right_jacobian_inverse(v[i], omega[i + 1] * ds[i]);
    }
  }
};

Result<BakedRail> build_rail(const RawRail& rail, const RawPath& path, const BuildOptions& options) {
  Status s = rail.validate();  // the rail's own errors first, as before the path is baked
  if (!s) return s;
  Result<BakedPath> built = build_path(path, options);
  if (!built) return built.status();
  return RailBuilderAccess::build(rail, std::make_shared<const BakedPath>(std::move(built).value()), nullptr, nullptr,
                                  options);
}

Result<BakedRail> build_rail(const RawRail& rail, std::shared_ptr<const BakedPath> path,
                             std::shared_ptr<const RotationMinimizingFrames> frames) {
  if (!path) return Status(ErrorCode::kMissingField, "path", "no baked path given");
  if (frames && !frames->fits(*path))
    return Status(ErrorCode::kOutOfRange, "frames", "the frame table was not baked from this path (make_frame_table)");
  return RailBuilderAccess::build(rail, std::move(path), std::move(frames));
}

namespace {

// The first rail of each name, so that resolving every rail's targets stays linear in the rails.
class RailNames {
 public:
  explicit RailNames(const std::vector<RawRail>& rails) {
    index_.reserve(rails.size());
    for (std::size_t j = 0; j < rails.size(); ++j) index_.emplace(rails[j].name, j);  // keeps the first
  }
  // Index of the first rail named `name`, or -1.
  int find(const std::string& name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? -1 : static_cast<int>(it->second);
  }

 private:
  std::unordered_map<std::string, std::size_t> index_;
};

// The rail a rail follows (follow timing) or looks at (look-at a target rail): -1 when none.
int followed_rail(const RawRail& rail, const RailNames& names) {
  return rail.timing.mode == TimingMode::kFollow ? names.find(rail.timing.target_rail) : -1;
}
int looked_at_rail(const RawRail& rail, const RailNames& names) {
  const std::string& target = rail.orientation.target_rail;
  return rail.orientation.mode == OrientationMode::kLookAt && !target.empty() ? names.find(target) : -1;
}

// Marks the rails `wanted` and, transitively, the rails they follow and look at (a missing one is
// reported later, where the full build reports it).
std::vector<bool> needed_rails(const std::vector<RawRail>& rails, const RailNames& names,
                               const std::vector<std::size_t>& wanted) {
  std::vector<bool> needed(rails.size(), false);
  std::vector<std::size_t> pending;  // needed, their own dependencies not yet marked
  const auto need = [&](int j) {
    if (j < 0 || needed[static_cast<std::size_t>(j)]) return;
    needed[static_cast<std::size_t>(j)] = true;
    pending.push_back(static_cast<std::size_t>(j));
  };
  for (const std::size_t i : wanted) need(static_cast<int>(i));
  while (!pending.empty()) {
    const RawRail& rail = rails[pending.back()];
    pending.pop_back();
    need(followed_rail(rail, names));
    need(looked_at_rail(rail, names));
  }
  return needed;
}

// The baked paths (each built once, on first use) and their frame tables (baked when a rail uses
// them) that the rails of one set share.
class PathCache {
 public:
  PathCache(const std::vector<RawPath>& paths, const BuildOptions& options)
      : paths_(paths), options_(options), baked_(paths.size()), frames_(paths.size()) {
    for (std::size_t k = 0; k < paths.size(); ++k) index_[paths[k].name] = k;  // the last of a repeated name
  }

  // The rail's path: /rails/I/path when none has its name, /paths/J/... when it does not build.
  Status get(const RawRail& rail, const std::string& prefix, std::size_t* index) {
    const auto found = index_.find(rail.path);
    if (found == index_.end()) return Status(ErrorCode::kUnresolvedName, prefix + "path", "no path named '" + rail.path + "'");
    const std::size_t j = found->second;
    if (!baked_[j]) {
      const std::string path_prefix = "/paths/" + std::to_string(j) + "/";
      if (Status s = paths_[j].validate(); !s) return s.with_location_prefix(path_prefix);
      // The rail's own errors come before a bake error of its path.
      if (Status s = rail.validate(); !s) return s.with_location_prefix(prefix);
      Result<BakedPath> built = build_path(paths_[j], options_);
      if (!built) {  // located at the path, as the reader locates its errors ("/paths/J" for the table limit)
        const Status& e = built.status();
        return Status(e.code(), e.location().empty() ? "/paths/" + std::to_string(j) : path_prefix + e.location(), e.message());
      }
      baked_[j] = std::make_shared<const BakedPath>(std::move(built).value());
    }
    *index = j;
    return Status();
  }
  const std::shared_ptr<const BakedPath>& path(std::size_t j) const { return baked_[j]; }
  std::shared_ptr<const RotationMinimizingFrames>& frames(std::size_t j) { return frames_[j]; }
  std::vector<std::shared_ptr<const BakedPath>> built_paths() const {
    std::vector<std::shared_ptr<const BakedPath>> out;
    for (const auto& p : baked_)
      if (p) out.push_back(p);
    return out;
  }

 private:
  const std::vector<RawPath>& paths_;
  const BuildOptions& options_;
  std::vector<std::shared_ptr<const BakedPath>> baked_;
  std::vector<std::shared_ptr<const RotationMinimizingFrames>> frames_;
  std::unordered_map<std::string, std::size_t> index_;
};

// Every rail bakes or reads tables that grow with its path's segments, so rails x segments is what
// a set costs: refused before any path is baked when over the budget. Rails naming no path count
// nothing here (that error is reported where the build meets them).
Status check_rail_segments(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                           const std::vector<bool>& needed, const BuildOptions& options) {
  std::unordered_map<std::string, std::size_t> segments;
  for (const RawPath& p : paths) segments[p.name] = p.segment_count();  // the last of a repeated name, as PathCache
  double total = 0.0, most = 0.0, least = -1.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < rails.size(); ++i) {
    if (!needed[i]) continue;
    const auto it = segments.find(rails[i].path);
    if (it == segments.end()) continue;
    const double n = static_cast<double>(it->second);
    total += n;
    most = std::max(most, n);
    least = least < 0.0 ? n : std::min(least, n);
    ++count;
  }
  if (total <= static_cast<double>(options.max_rail_segments)) return Status();
  const std::string each = least == most ? count_text(most) : "up to " + count_text(most);
  return Status(ErrorCode::kLimitExceeded, "/rails",
                std::to_string(count) + " rails x " + each + " segments = " + count_text(total) +
                    " rail segments, more than the budget of " + count_text(static_cast<double>(options.max_rail_segments)) +
                    " (max_rail_segments)");
}

Result<RailSet> build_selected(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const RailNames& names, const std::vector<bool>& needed, const BuildOptions& options) {
  if (Status s = check_rail_segments(paths, rails, needed, options); !s) return s;
  // Follow rails after the rails they follow; built into file order.
  std::vector<std::size_t> order;
  if (Status s = order_follow_rails(rails, &order); !s.ok()) return s;
  // Set index of each needed rail (file order).
  std::vector<int> slot(rails.size(), -1);
  std::vector<std::size_t> file_indices;
  for (std::size_t i = 0; i < rails.size(); ++i)
    if (needed[i]) {
      slot[i] = static_cast<int>(file_indices.size());
      file_indices.push_back(i);
    }
  PathCache cache(paths, options);
  std::vector<BakedRail> built(file_indices.size());
  for (const std::size_t i : order) {
    if (!needed[i]) continue;
    const std::string prefix = "/rails/" + std::to_string(i) + "/";
    std::size_t j = 0;
    if (Status s = cache.get(rails[i], prefix, &j); !s) return s;
    const int follow = followed_rail(rails[i], names);
    const BakedRail* follow_rail = follow >= 0 ? &built[static_cast<std::size_t>(slot[static_cast<std::size_t>(follow)])] : nullptr;
    Result<BakedRail> rail = RailBuilderAccess::build(rails[i], cache.path(j), cache.frames(j), follow_rail, options);
    if (!rail) return rail.status().with_location_prefix(prefix);
    if (!cache.frames(j)) cache.frames(j) = rail->frames().table();  // the next rails on the path share it
    BakedRail& slot_rail = built[static_cast<std::size_t>(slot[i])];
    slot_rail = std::move(rail).value();
    RailBuilderAccess::set_follow_rail(&slot_rail, follow >= 0 ? slot[static_cast<std::size_t>(follow)] : -1);
  }
  for (std::size_t k = 0; k < file_indices.size(); ++k) {
    const RawRail& raw = rails[file_indices[k]];
    const std::string& target = raw.orientation.target_rail;
    if (raw.orientation.mode != OrientationMode::kLookAt || target.empty()) continue;
    const int index = names.find(target);
    if (index < 0 || static_cast<std::size_t>(index) == file_indices[k])
      return Status(ErrorCode::kUnresolvedName, "/rails/" + std::to_string(file_indices[k]) + "/orientation/target_rail",
                    "no other rail named '" + target + "'");
    RailBuilderAccess::set_target(&built[k], slot[static_cast<std::size_t>(index)]);
  }
  RailSet set;
  RailBuilderAccess::fill(&set, std::move(built), std::move(file_indices), cache.built_paths());
  return set;
}

}  // namespace

Result<RailSet> build_rail_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const BuildOptions& options) {
  return build_selected(paths, rails, RailNames(rails), std::vector<bool>(rails.size(), true), options);
}

Result<RailSet> build_rail_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const std::vector<std::size_t>& wanted, const BuildOptions& options) {
  for (std::size_t k = 0; k < wanted.size(); ++k)
    if (wanted[k] >= rails.size())
      return Status(ErrorCode::kOutOfRange, "rails/" + std::to_string(k),
                    "rail index " + std::to_string(wanted[k]) + " is out of range (" + std::to_string(rails.size()) +
                        " rails)");
  const RailNames names(rails);
  return build_selected(paths, rails, names, needed_rails(rails, names, wanted), options);
}

}  // namespace pathrail
