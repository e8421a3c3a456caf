// RawRail: rail-file names of the enums, the named eases, and RawRail::validate() (the rules that do
// not need the path; rail_check.cpp has the others).
#include "pathrail/rail/raw_rail.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "detail/vec_math.hpp"
#include "pathrail/rail/curves_1d.hpp"

namespace pathrail {

namespace {

using detail::finite3;

// Shortest round-trip text of a double, for messages.
std::string number_text(double value) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

std::string index_location(const char* prefix, std::size_t index) {
  return std::string(prefix) + "/" + std::to_string(index);
}

std::string index_location(const char* prefix, std::size_t index, int component) {
  return index_location(prefix, index) + "/" + std::to_string(component);
}

// First non-finite component of v (0, 1, 2), or -1.
int first_non_finite(const glm::dvec3& v) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) return i;
  }
  return -1;
}

// The failures the checks below share; `what` names the quantity ("speed", "distance").
Status not_finite(std::string location, const std::string& what) {
  return Status(ErrorCode::kNotFinite, std::move(location), what + " must be finite");
}

Status negative_distance(std::string location, double distance) {
  return Status(ErrorCode::kOutOfRange, std::move(location), "distance " + number_text(distance) + " is negative");
}

// kNotIncreasing: "time 2 does not increase (previous key 0 is at 3)", `how` being "does not
// increase" or "decreases".
Status out_of_order(std::string location, const char* what, double value, const char* how, std::size_t previous_key,
                    double previous_value) {
  return Status(ErrorCode::kNotIncreasing, std::move(location),
                std::string(what) + " " + number_text(value) + " " + how + " (previous key " +
                    std::to_string(previous_key) + " is at " + number_text(previous_value) + ")");
}

// A field at `location` ("timing/speed") called `name` ("speed") in the message.
Status check_finite(double value, const char* location, const char* name) {
  if (!std::isfinite(value)) return not_finite(location, name);
  return Status();
}

Status check_positive(double value, const char* location, const char* name) {
  if (Status s = check_finite(value, location, name); !s.ok()) return s;
  if (!(value > 0.0)) {
    return Status(ErrorCode::kOutOfRange, location, std::string(name) + " must be > 0, got " + number_text(value));
  }
  return Status();
}

Status check_non_negative(double value, const char* location, const char* name) {
  if (Status s = check_finite(value, location, name); !s.ok()) return s;
  if (!(value >= 0.0)) {
    return Status(ErrorCode::kOutOfRange, location, std::string(name) + " must be >= 0, got " + number_text(value));
  }
  return Status();
}

// A field that may be absent: checked only when given.
struct OptionalField {
  const char* location;
  const char* name;
  bool given;
  double value;
};

// Each field given finite and > 0, in order.
Status check_positive_fields(std::initializer_list<OptionalField> fields) {
  for (const OptionalField& f : fields) {
    if (!f.given) continue;
    if (Status s = check_positive(f.value, f.location, f.name); !s.ok()) return s;
  }
  return Status();
}

// Finite components; the location names the first that is not ("orientation/up/1").
Status check_finite3(const glm::dvec3& v, const std::string& location, const char* name) {
  if (const int c = first_non_finite(v); c >= 0) return not_finite(location + "/" + std::to_string(c), name);
  return Status();
}

// The value of a key (roll, camera/yfov_keys: a number; scale: three) at `location`: "roll/I/1"
// in a pair, "roll/I/value" in a knot or ratio key.
Status check_key_value(double value, const std::string& location) {
  if (!std::isfinite(value)) return not_finite(location, "value");
  return Status();
}

Status check_key_value(const glm::dvec3& scale, const std::string& location) {
  if (finite3(scale)) return Status();
  return check_finite3(scale, location, "scale");
}

// Where key i's value is: a distance key is a pair [distance, value], the others are objects.
std::string value_location(const char* what, std::size_t i, const KeyAnchor& anchor) {
  if (anchor.kind == KeyAnchor::Kind::kDistance) return index_location(what, i, 1);
  return index_location(what, i) + "/value";
}

// Keys [[distance, value], ...] over distance: finite, distances >= 0 and strictly increasing.
// `what` names the list ("roll", "camera/yfov_keys").
template <typename Value>
Status check_distance_list(const std::vector<std::pair<double, Value>>& keys, const char* what) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double d = keys[i].first;
    if (!std::isfinite(d)) return not_finite(index_location(what, i, 0), "distance");
    if (Status s = check_key_value(keys[i].second, index_location(what, i, 1)); !s.ok()) return s;
    if (!(d >= 0.0)) return negative_distance(index_location(what, i, 0), d);
    if (i > 0 && !(d > keys[i - 1].first)) {
      return out_of_order(index_location(what, i, 0), "distance", d, "does not increase", i - 1, keys[i - 1].first);
    }
  }
  return Status();
}

// A ratio (of a key or a marker) at `location`: finite and in [0, 1].
Status check_ratio(double ratio, const std::string& location) {
  if (!std::isfinite(ratio)) return not_finite(location, "ratio");
  if (!(ratio >= 0.0 && ratio <= 1.0)) {
    return Status(ErrorCode::kOutOfRange, location, "ratio must be in [0, 1], got " + number_text(ratio));
  }
  return Status();
}

// One key of a list with knot or ratio keys: its anchor's own rules and a finite value, in the
// order check_distance_list uses (finiteness, the value, then ranges). Knots are checked against
// the path, and the order once the keys are placed on it (rail_check.cpp).
template <typename Value>
Status check_anchored_key(const std::pair<double, Value>& key, const KeyAnchor& anchor, const char* what,
                          std::size_t i) {
  const std::string at = index_location(what, i);
  const bool distance = anchor.kind == KeyAnchor::Kind::kDistance;
  const bool ratio = anchor.kind == KeyAnchor::Kind::kRatio;
  if (distance && !std::isfinite(key.first)) return not_finite(at + "/0", "distance");
  if (ratio && !std::isfinite(anchor.ratio)) return not_finite(at + "/ratio", "ratio");
  if (Status s = check_key_value(key.second, value_location(what, i, anchor)); !s.ok()) return s;
  if (ratio) return check_ratio(anchor.ratio, at + "/ratio");
  if (distance && !(key.first >= 0.0)) return negative_distance(at + "/0", key.first);
  return Status();
}

// A key list with its anchors: all distances keep the distance-list rules (and their locations);
// with knot or ratio keys each key is checked on its own.
template <typename Value>
Status check_key_list(const std::vector<std::pair<double, Value>>& keys, const std::vector<KeyAnchor>& anchors,
                      const char* what) {
  if (!anchors.empty() && anchors.size() != keys.size()) {
    return Status(ErrorCode::kBadCount, what,
                  "expected " + std::to_string(keys.size()) + " anchors (one per key), got " +
                      std::to_string(anchors.size()));
  }
  if (!uses_path_anchors(anchors)) return check_distance_list(keys, what);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (Status s = check_anchored_key(keys[i], anchors[i], what, i); !s.ok()) return s;
  }
  return Status();
}

constexpr double kUnitQuatTolerance = 1e-3;
constexpr double kPi = 3.14159265358979323846;

// Timing, by mode.

Status check_cubic_ease(const Ease& ease) {
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(ease.bezier[i])) return not_finite(index_location("timing/ease", i), "ease values");
  }
  for (std::size_t i : {std::size_t{0}, std::size_t{2}}) {
    const double x = ease.bezier[i];
    if (!(x >= 0.0 && x <= 1.0)) {
      return Status(ErrorCode::kOutOfRange, index_location("timing/ease", i),
                    "cubic-bezier x values must be in [0, 1], got " + number_text(x));
    }
  }
  for (std::size_t i : {std::size_t{1}, std::size_t{3}}) {
    const double y = ease.bezier[i];
    if (!(std::fabs(y) <= kMaxEaseY)) {
      return Status(ErrorCode::kOutOfRange, index_location("timing/ease", i),
                    "cubic-bezier y values must be in [-1e6, 1e6] (larger ones overflow the ease curve), got " +
                        number_text(y));
    }
  }
  return Status();
}

Status check_duration_timing(const RailTiming& timing) {
  if (Status s = check_positive(timing.duration, "timing/duration", "duration"); !s.ok()) return s;
  if (timing.ease.kind == Ease::Kind::kCubicBezier) return check_cubic_ease(timing.ease);
  return Status();
}

// [[t, d], ...]: finite, t strictly increasing, d >= 0 and non-decreasing.
Status check_time_distance_keys(const std::vector<std::pair<double, double>>& keys) {
  if (keys.size() < 2) {
    return Status(ErrorCode::kTooFewPoints, "timing/keys",
                  "distance-keys timing needs at least 2 keys, got " + std::to_string(keys.size()));
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double t = keys[i].first;
    const double d = keys[i].second;
    if (!std::isfinite(t)) return not_finite(index_location("timing/keys", i, 0), "time");
    if (!std::isfinite(d)) return not_finite(index_location("timing/keys", i, 1), "distance");
    if (i > 0 && !(t > keys[i - 1].first)) {
      return out_of_order(index_location("timing/keys", i, 0), "time", t, "does not increase", i - 1, keys[i - 1].first);
    }
    if (!(d >= 0.0)) return negative_distance(index_location("timing/keys", i, 1), d);
    if (i > 0 && !(d >= keys[i - 1].second)) {
      return out_of_order(index_location("timing/keys", i, 1), "distance", d, "decreases", i - 1, keys[i - 1].second);
    }
    // The differences and the slopes of the monotone cubic (up to 3 times a key step's) must be
    // doubles: keys from -1e308 to 1e308 s, or 1 unit in 5e-324 s, would give NaN distances.
    if (i > 0) {
      const double dt = t - keys[i - 1].first;
      if (!std::isfinite(dt) || !std::isfinite(t - keys.front().first))
        return Status(ErrorCode::kOutOfRange, index_location("timing/keys", i, 0),
                      "the key times span more than a double holds (" + number_text(keys.front().first) + " to " +
                          number_text(t) + ")");
      if (!std::isfinite(3.0 * ((d - keys[i - 1].second) / dt)))
        return Status(ErrorCode::kOutOfRange, index_location("timing/keys", i, 0),
                      "the distance rises too fast for a double: " + number_text(d - keys[i - 1].second) + " in " +
                          number_text(dt) + " s");
    }
  }
  return Status();
}

Status check_profile_timing(const RailTiming& timing) {
  // Each limit given must be finite and positive; the optional two cannot be combined.
  if (Status s = check_positive_fields({
          {"timing/max_speed", "max_speed", true, timing.max_speed},
          {"timing/max_acceleration", "max_acceleration", true, timing.max_acceleration},
          {"timing/max_jerk", "max_jerk", timing.has_max_jerk, timing.max_jerk},
          {"timing/max_lateral_acceleration", "max_lateral_acceleration", timing.has_max_lateral_acceleration,
           timing.max_lateral_acceleration},
      });
      !s.ok()) {
    return s;
  }
  if (timing.has_max_jerk && timing.has_max_lateral_acceleration) {
    return Status(ErrorCode::kUnsupported, "timing/max_jerk",
                  "max_jerk cannot be combined with max_lateral_acceleration (the curvature-limited "
                  "profile is acceleration-limited)");
  }
  return Status();
}

// Extension: the auto-dolly's options; whether target_rail names another rail (and forms no follow
// cycle) needs the other rails: order_follow_rails() in rail_check.hpp.
Status check_follow_timing(const RailTiming& timing, const std::string& rail_name) {
  if (timing.target_rail.empty()) {
    return Status(ErrorCode::kMissingField, "timing/target_rail", "follow timing needs `target_rail`");
  }
  if (timing.target_rail == rail_name) {
    return Status(ErrorCode::kUnresolvedName, "timing/target_rail",
                  "rail \"" + rail_name + "\" cannot follow itself");
  }
  if (Status s = check_non_negative(timing.smoothing_time, "timing/smoothing_time", "smoothing_time"); !s.ok()) {
    return s;
  }
  if (Status s = check_positive_fields({
          {"timing/max_speed", "max_speed", timing.has_max_speed, timing.max_speed},
          {"timing/rate", "rate", timing.has_rate, timing.rate},
      });
      !s.ok()) {
    return s;
  }
  if (timing.has_window) return check_non_negative(timing.window, "timing/window", "window");
  return Status();
}

Status check_timing(const RailTiming& timing, const std::string& rail_name) {
  if (Status s = check_finite(timing.start, "timing/start", "start"); !s.ok()) return s;
  switch (timing.mode) {
    case TimingMode::kKeys: break;
    case TimingMode::kSpeed: return check_positive(timing.speed, "timing/speed", "speed");
    case TimingMode::kDuration: return check_duration_timing(timing);
    case TimingMode::kDistanceKeys: return check_time_distance_keys(timing.distance_keys);
    case TimingMode::kProfile: return check_profile_timing(timing);
    case TimingMode::kFollow: return check_follow_timing(timing, rail_name);
  }
  return Status();
}

// Orientation, by mode.

Status check_look_at(const RailOrientation& o, const std::string& rail_name) {
  const bool has_rail = !o.target_rail.empty();
  if (o.has_target && has_rail) {
    return Status(ErrorCode::kUnsupported, "orientation/target_rail", "look-at takes `target` or `target_rail`, not both");
  }
  if (!o.has_target && !has_rail) {
    return Status(ErrorCode::kMissingField, "orientation/target", "look-at needs `target` [x, y, z] or `target_rail`");
  }
  if (o.has_target) return check_finite3(o.target, "orientation/target", "target");
  if (o.target_rail == rail_name) {
    return Status(ErrorCode::kUnresolvedName, "orientation/target_rail",
                  "rail \"" + rail_name + "\" cannot look at itself");
  }
  return Status();
}

Status check_rotation_keys(const std::vector<glm::dquat>& rotations) {
  if (rotations.empty()) {
    return Status(ErrorCode::kMissingField, "orientation/rotations",
                  "keys orientation needs `rotations`, one quaternion [x, y, z, w] per knot");
  }
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    const glm::dquat& q = rotations[i];
    // File order is x, y, z, w.
    const double c[4] = {q.x, q.y, q.z, q.w};
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(c[k])) {
        return not_finite(index_location("orientation/rotations", i, k), "quaternion components");
      }
    }
    const double length = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    if (!(std::fabs(length - 1.0) <= kUnitQuatTolerance)) {
      return Status(ErrorCode::kOutOfRange, index_location("orientation/rotations", i),
                    "not a unit quaternion (length " + number_text(length) + ", allowed 1 +- 0.001)");
    }
  }
  return Status();
}

Status check_orientation(const RailOrientation& o, const std::string& rail_name) {
  if (Status s = check_finite3(o.up, "orientation/up", "up"); !s.ok()) return s;
  if (o.up.x == 0.0 && o.up.y == 0.0 && o.up.z == 0.0) {
    return Status(ErrorCode::kOutOfRange, "orientation/up", "up must not be the zero vector");
  }
  if (o.mode == OrientationMode::kLookAt) return check_look_at(o, rail_name);
  if (o.mode == OrientationMode::kKeys) return check_rotation_keys(o.rotations);
  return Status();
}

bool valid_yfov(double yfov) { return yfov > 0.0 && yfov < kPi; }

Status yfov_out_of_range(std::string location, double yfov) {
  return Status(ErrorCode::kOutOfRange, std::move(location),
                "yfov must be in (0, pi) radians, got " + number_text(yfov));
}

Status check_camera(const RailCamera& camera) {
  if (Status s = check_finite(camera.yfov, "camera/yfov", "yfov"); !s.ok()) return s;
  if (!valid_yfov(camera.yfov)) return yfov_out_of_range("camera/yfov", camera.yfov);
  if (Status s = check_positive(camera.znear, "camera/znear", "znear"); !s.ok()) return s;
  if (Status s = check_finite(camera.zfar, "camera/zfar", "zfar"); !s.ok()) return s;
  if (!(camera.zfar > camera.znear)) {
    return Status(ErrorCode::kOutOfRange, "camera/zfar",
                  "zfar must be > znear (" + number_text(camera.znear) + "), got " + number_text(camera.zfar));
  }
  const char* what = "camera/yfov_keys";
  if (Status s = check_key_list(camera.yfov_keys, camera.yfov_anchors, what); !s.ok()) return s;
  for (std::size_t i = 0; i < camera.yfov_keys.size(); ++i) {
    const double v = camera.yfov_keys[i].second;
    if (!valid_yfov(v)) return yfov_out_of_range(value_location(what, i, anchor_of(camera.yfov_anchors, i)), v);
  }
  return Status();
}

// Names appear unquoted in `sample --crossings` CSV (docs/cli.md: no quoting).
bool csv_safe(const std::string& name) {
  for (const char c : name) {
    if (c == ',' || c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  }
  return true;
}

// Markers (extension): named, at a finite distance >= 0, at a knot (checked against the path in
// rail_check.cpp) or at a ratio in [0, 1].
Status check_marker(const RailMarker& m, std::size_t i) {
  const std::string where = index_location("markers", i);
  if (m.name.empty()) return Status(ErrorCode::kMissingField, where + "/name", "a marker needs a non-empty name");
  if (!csv_safe(m.name)) {
    return Status(ErrorCode::kOutOfRange, where + "/name",
                  "a marker name may not contain commas, quotes or control characters");
  }
  if (m.key && m.ratio) {
    return Status(ErrorCode::kUnsupported, where + "/ratio", "a marker takes one of distance, key and ratio");
  }
  if (m.ratio) return check_ratio(*m.ratio, where + "/ratio");
  if (m.key) return Status();
  if (!std::isfinite(m.distance)) return not_finite(where + "/distance", "distance");
  if (!(m.distance >= 0.0)) return negative_distance(where + "/distance", m.distance);
  return Status();
}

}  // namespace

bool parse_ease_name(const std::string& name, Ease* out) noexcept {
  struct Named {
    const char* name;
    Ease::Kind kind;
    double b[4];
  };
  static constexpr Named kNamed[] = {
      {"linear", Ease::Kind::kLinear, {0.0, 0.0, 1.0, 1.0}},
      {"smoothstep", Ease::Kind::kSmoothstep, {0.0, 0.0, 1.0, 1.0}},
      {"ease-in", Ease::Kind::kCubicBezier, {0.42, 0.0, 1.0, 1.0}},
      {"ease-out", Ease::Kind::kCubicBezier, {0.0, 0.0, 0.58, 1.0}},
      {"ease-in-out", Ease::Kind::kCubicBezier, {0.42, 0.0, 0.58, 1.0}},
  };
  for (const Named& n : kNamed) {
    if (name == n.name) {
      out->kind = n.kind;
      out->bezier = {n.b[0], n.b[1], n.b[2], n.b[3]};
      out->name = n.name;  // at most 11 characters: fits the small-string buffer, no allocation
      return true;
    }
  }
  return false;
}

namespace {

// Time-keyed channels: each valid, and none with the key list or orientation it replaces.
Status check_channels(const RawRail& rail) {
  const RailChannels& ch = rail.channels;
  if (Status s = ch.validate(); !s.ok()) return s;
  if (!ch.rotation.empty() && rail.orientation.mode != OrientationMode::kRmf)
    return Status(ErrorCode::kUnsupported, "channels/rotation",
                  "a rotation channel is the rail's orientation: not with an `orientation` object");
  if (!ch.rotation.empty() && !rail.roll.empty())
    return Status(ErrorCode::kUnsupported, "channels/rotation", "a rotation channel is the rail's orientation: not with `roll`");
  if (!ch.scale.empty() && !rail.scale.empty())
    return Status(ErrorCode::kUnsupported, "channels/scale", "a scale channel replaces `scale` keys: not both");
  if (!ch.yfov.empty() && !rail.camera.yfov_keys.empty())
    return Status(ErrorCode::kUnsupported, "channels/yfov", "a yfov channel replaces the camera's yfov keys: not both");
  const char* camera_channel = !ch.yfov.empty() ? "channels/yfov" : !ch.znear.empty() ? "channels/znear"
                               : !ch.zfar.empty() ? "channels/zfar" : nullptr;
  if (camera_channel && !rail.has_camera)
    return Status(ErrorCode::kMissingField, camera_channel, "a camera channel needs the rail's `camera` object");
  return Status();
}

}  // namespace

Status RawRail::validate() const {
  if (name.empty()) return Status(ErrorCode::kMissingField, "name", "a rail needs a non-empty name");
  if (path.empty()) return Status(ErrorCode::kMissingField, "path", "a rail needs the name of its path");
  if (Status s = check_timing(timing, name); !s.ok()) return s;
  if (Status s = check_orientation(orientation, name); !s.ok()) return s;
  if (Status s = check_key_list(roll, roll_anchors, "roll"); !s.ok()) return s;
  if (Status s = check_key_list(scale, scale_anchors, "scale"); !s.ok()) return s;
  if (has_camera) {
    if (Status s = check_camera(camera); !s.ok()) return s;
  }
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (Status s = check_marker(markers[i], i); !s.ok()) return s;
  }
  return check_channels(*this);
}

}  // namespace pathrail
