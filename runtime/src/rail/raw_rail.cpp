// RawRail: rail-file names of the enums, the named eases, and RawRail::validate() (the rules that do
// not need the path; rail_check.cpp has the others).
#include "pathrail/rail/raw_rail.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>

#include "detail/vec_math.hpp"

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

// Keys [[distance, value], ...] over distance: finite, distances >= 0 and strictly increasing.
// `what` names the list ("roll", "camera/yfov_keys").
Status check_distance_list(const std::vector<std::pair<double, double>>& keys, const char* what) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double d = keys[i].first;
    if (!std::isfinite(d)) return Status(ErrorCode::kNotFinite, index_location(what, i, 0), "distance must be finite");
    if (!std::isfinite(keys[i].second)) {
      return Status(ErrorCode::kNotFinite, index_location(what, i, 1), "value must be finite");
    }
    if (!(d >= 0.0)) {
      return Status(ErrorCode::kOutOfRange, index_location(what, i, 0),
                    "distance " + number_text(d) + " is negative");
    }
    if (i > 0 && !(d > keys[i - 1].first)) {
      return Status(ErrorCode::kNotIncreasing, index_location(what, i, 0),
                    "distance " + number_text(d) + " does not increase (previous key " + std::to_string(i - 1) +
                        " is at " + number_text(keys[i - 1].first) + ")");
    }
  }
  return Status();
}

constexpr double kUnitQuatTolerance = 1e-3;
constexpr double kPi = 3.14159265358979323846;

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

Status RawRail::validate() const {
  if (name.empty()) return Status(ErrorCode::kMissingField, "name", "a rail needs a non-empty name");
  if (path.empty()) return Status(ErrorCode::kMissingField, "path", "a rail needs the name of its path");

  // Timing.
  if (!std::isfinite(timing.start)) return Status(ErrorCode::kNotFinite, "timing/start", "start must be finite");
  switch (timing.mode) {
    case TimingMode::kKeys: break;
    case TimingMode::kSpeed:
      if (!std::isfinite(timing.speed)) return Status(ErrorCode::kNotFinite, "timing/speed", "speed must be finite");
      if (!(timing.speed > 0.0)) {
        return Status(ErrorCode::kOutOfRange, "timing/speed",
                      "speed must be > 0, got " + number_text(timing.speed));
      }
      break;
    case TimingMode::kDuration: {
      if (!std::isfinite(timing.duration)) {
        return Status(ErrorCode::kNotFinite, "timing/duration", "duration must be finite");
      }
      if (!(timing.duration > 0.0)) {
        return Status(ErrorCode::kOutOfRange, "timing/duration",
                      "duration must be > 0, got " + number_text(timing.duration));
      }
      if (timing.ease.kind == Ease::Kind::kCubicBezier) {
        for (std::size_t i = 0; i < 4; ++i) {
          if (!std::isfinite(timing.ease.bezier[i])) {
            return Status(ErrorCode::kNotFinite, index_location("timing/ease", i), "ease values must be finite");
          }
        }
        for (std::size_t i : {std::size_t{0}, std::size_t{2}}) {
          const double x = timing.ease.bezier[i];
          if (!(x >= 0.0 && x <= 1.0)) {
            return Status(ErrorCode::kOutOfRange, index_location("timing/ease", i),
                          "cubic-bezier x values must be in [0, 1], got " + number_text(x));
          }
        }
      }
      break;
    }
    case TimingMode::kDistanceKeys: {
      const auto& keys = timing.distance_keys;
      if (keys.size() < 2) {
        return Status(ErrorCode::kTooFewPoints, "timing/keys",
                      "distance-keys timing needs at least 2 keys, got " + std::to_string(keys.size()));
      }
      for (std::size_t i = 0; i < keys.size(); ++i) {
        const double t = keys[i].first;
        const double d = keys[i].second;
        if (!std::isfinite(t)) return Status(ErrorCode::kNotFinite, index_location("timing/keys", i, 0), "time must be finite");
        if (!std::isfinite(d)) {
          return Status(ErrorCode::kNotFinite, index_location("timing/keys", i, 1), "distance must be finite");
        }
        if (i > 0 && !(t > keys[i - 1].first)) {
          return Status(ErrorCode::kNotIncreasing, index_location("timing/keys", i, 0),
                        "time " + number_text(t) + " does not increase (previous key " + std::to_string(i - 1) +
                            " is at " + number_text(keys[i - 1].first) + ")");
        }
        if (!(d >= 0.0)) {
          return Status(ErrorCode::kOutOfRange, index_location("timing/keys", i, 1),
                        "distance " + number_text(d) + " is negative");
        }
        if (i > 0 && !(d >= keys[i - 1].second)) {
          return Status(ErrorCode::kNotIncreasing, index_location("timing/keys", i, 1),
                        "distance " + number_text(d) + " decreases (previous key " + std::to_string(i - 1) +
                            " is at " + number_text(keys[i - 1].second) + ")");
        }
      }
      break;
    }
    case TimingMode::kProfile: {
      // Each limit given must be finite and positive; the optional two cannot be combined.
      struct Limit {
        const char* location;
        const char* what;
        bool given;
        double value;
      };
      const Limit limits[] = {
          {"timing/max_speed", "max_speed", true, timing.max_speed},
          {"timing/max_acceleration", "max_acceleration", true, timing.max_acceleration},
          {"timing/max_jerk", "max_jerk", timing.has_max_jerk, timing.max_jerk},
          {"timing/max_lateral_acceleration", "max_lateral_acceleration", timing.has_max_lateral_acceleration,
           timing.max_lateral_acceleration},
      };
      for (const Limit& l : limits) {
        if (!l.given) continue;
        if (!std::isfinite(l.value)) return Status(ErrorCode::kNotFinite, l.location, std::string(l.what) + " must be finite");
        if (!(l.value > 0.0)) {
          return Status(ErrorCode::kOutOfRange, l.location,
                        std::string(l.what) + " must be > 0, got " + number_text(l.value));
        }
      }
      if (timing.has_max_jerk && timing.has_max_lateral_acceleration) {
        return Status(ErrorCode::kUnsupported, "timing/max_jerk",
                      "max_jerk cannot be combined with max_lateral_acceleration (the curvature-limited "
                      "profile is acceleration-limited)");
      }
      break;
    }
    case TimingMode::kFollow: {
      // Extension: the auto-dolly's options; whether target_rail names another rail (and
      // forms no follow cycle) needs the other rails: order_follow_rails() in rail_check.hpp.
      if (timing.target_rail.empty()) {
        return Status(ErrorCode::kMissingField, "timing/target_rail", "follow timing needs `target_rail`");
      }
      if (timing.target_rail == name) {
        return Status(ErrorCode::kUnresolvedName, "timing/target_rail", "rail \"" + name + "\" cannot follow itself");
      }
      if (!std::isfinite(timing.smoothing_time)) {
        return Status(ErrorCode::kNotFinite, "timing/smoothing_time", "smoothing_time must be finite");
      }
      if (!(timing.smoothing_time >= 0.0)) {
        return Status(ErrorCode::kOutOfRange, "timing/smoothing_time",
                      "smoothing_time must be >= 0, got " + number_text(timing.smoothing_time));
      }
      struct Positive {
        const char* location;
        const char* what;
        bool given;
        double value;
        bool zero_allowed;
      };
      const Positive options[] = {
          {"timing/max_speed", "max_speed", timing.has_max_speed, timing.max_speed, false},
          {"timing/rate", "rate", timing.has_rate, timing.rate, false},
          {"timing/window", "window", timing.has_window, timing.window, true},
      };
      for (const Positive& o : options) {
        if (!o.given) continue;
        if (!std::isfinite(o.value)) return Status(ErrorCode::kNotFinite, o.location, std::string(o.what) + " must be finite");
        if (!(o.zero_allowed ? o.value >= 0.0 : o.value > 0.0)) {
          return Status(ErrorCode::kOutOfRange, o.location,
                        std::string(o.what) + (o.zero_allowed ? " must be >= 0, got " : " must be > 0, got ") +
                            number_text(o.value));
        }
      }
      break;
    }
  }

  // Orientation.
  const RailOrientation& o = orientation;
  if (const int c = first_non_finite(o.up); c >= 0) {
    return Status(ErrorCode::kNotFinite, "orientation/up/" + std::to_string(c), "up must be finite");
  }
  if (o.up.x == 0.0 && o.up.y == 0.0 && o.up.z == 0.0) {
    return Status(ErrorCode::kOutOfRange, "orientation/up", "up must not be the zero vector");
  }
  if (o.mode == OrientationMode::kLookAt) {
    const bool has_rail = !o.target_rail.empty();
    if (o.has_target && has_rail) {
      return Status(ErrorCode::kUnsupported, "orientation/target_rail",
                    "look-at takes `target` or `target_rail`, not both");
    }
    if (!o.has_target && !has_rail) {
      return Status(ErrorCode::kMissingField, "orientation/target",
                    "look-at needs `target` [x, y, z] or `target_rail`");
    }
    if (o.has_target) {
      if (const int c = first_non_finite(o.target); c >= 0) {
        return Status(ErrorCode::kNotFinite, "orientation/target/" + std::to_string(c), "target must be finite");
      }
    }
    if (has_rail && o.target_rail == name) {
      return Status(ErrorCode::kUnresolvedName, "orientation/target_rail",
                    "rail \"" + name + "\" cannot look at itself");
    }
  }
  if (o.mode == OrientationMode::kKeys) {
    if (o.rotations.empty()) {
      return Status(ErrorCode::kMissingField, "orientation/rotations",
                    "keys orientation needs `rotations`, one quaternion [x, y, z, w] per knot");
    }
    for (std::size_t i = 0; i < o.rotations.size(); ++i) {
      const glm::dquat& q = o.rotations[i];
      // File order is x, y, z, w.
      const double c[4] = {q.x, q.y, q.z, q.w};
      for (int k = 0; k < 4; ++k) {
        if (!std::isfinite(c[k])) {
          return Status(ErrorCode::kNotFinite, index_location("orientation/rotations", i, k),
                        "quaternion components must be finite");
        }
      }
      const double length = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
      if (!(std::fabs(length - 1.0) <= kUnitQuatTolerance)) {
        return Status(ErrorCode::kOutOfRange, index_location("orientation/rotations", i),
                      "not a unit quaternion (length " + number_text(length) + ", allowed 1 +- 0.001)");
      }
    }
  }

  // Roll, scale, camera.
  if (Status s = check_distance_list(roll, "roll"); !s.ok()) return s;
  for (std::size_t i = 0; i < scale.size(); ++i) {
    const double d = scale[i].first;
    if (!std::isfinite(d)) return Status(ErrorCode::kNotFinite, index_location("scale", i, 0), "distance must be finite");
    if (!finite3(scale[i].second)) {
      return Status(ErrorCode::kNotFinite,
                    index_location("scale", i, 1) + "/" + std::to_string(first_non_finite(scale[i].second)),
                    "scale must be finite");
    }
    if (!(d >= 0.0)) {
      return Status(ErrorCode::kOutOfRange, index_location("scale", i, 0), "distance " + number_text(d) + " is negative");
    }
    if (i > 0 && !(d > scale[i - 1].first)) {
      return Status(ErrorCode::kNotIncreasing, index_location("scale", i, 0),
                    "distance " + number_text(d) + " does not increase (previous key " + std::to_string(i - 1) +
                        " is at " + number_text(scale[i - 1].first) + ")");
    }
  }
  if (has_camera) {
    if (!std::isfinite(camera.yfov)) return Status(ErrorCode::kNotFinite, "camera/yfov", "yfov must be finite");
    if (!(camera.yfov > 0.0 && camera.yfov < kPi)) {
      return Status(ErrorCode::kOutOfRange, "camera/yfov",
                    "yfov must be in (0, pi) radians, got " + number_text(camera.yfov));
    }
    if (!std::isfinite(camera.znear)) return Status(ErrorCode::kNotFinite, "camera/znear", "znear must be finite");
    if (!(camera.znear > 0.0)) {
      return Status(ErrorCode::kOutOfRange, "camera/znear", "znear must be > 0, got " + number_text(camera.znear));
    }
    if (!std::isfinite(camera.zfar)) return Status(ErrorCode::kNotFinite, "camera/zfar", "zfar must be finite");
    if (!(camera.zfar > camera.znear)) {
      return Status(ErrorCode::kOutOfRange, "camera/zfar",
                    "zfar must be > znear (" + number_text(camera.znear) + "), got " + number_text(camera.zfar));
    }
    if (Status s = check_distance_list(camera.yfov_keys, "camera/yfov_keys"); !s.ok()) return s;
    for (std::size_t i = 0; i < camera.yfov_keys.size(); ++i) {
      const double v = camera.yfov_keys[i].second;
      if (!(v > 0.0 && v < kPi)) {
        return Status(ErrorCode::kOutOfRange, index_location("camera/yfov_keys", i, 1),
                      "yfov must be in (0, pi) radians, got " + number_text(v));
      }
    }
  }
  // Markers (extension): named, at a finite distance >= 0 or at a knot (checked against the path
  // in rail_check.cpp).
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const RailMarker& m = markers[i];
    const std::string where = index_location("markers", i);
    if (m.name.empty()) return Status(ErrorCode::kMissingField, where + "/name", "a marker needs a non-empty name");
    // Names appear unquoted in `sample --crossings` CSV (docs/cli.md: no quoting).
    for (const char c : m.name) {
      if (c == ',' || c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        return Status(ErrorCode::kOutOfRange, where + "/name",
                      "a marker name may not contain commas, quotes or control characters");
      }
    }
    if (m.key) continue;
    if (!std::isfinite(m.distance)) return Status(ErrorCode::kNotFinite, where + "/distance", "distance must be finite");
    if (!(m.distance >= 0.0)) {
      return Status(ErrorCode::kOutOfRange, where + "/distance", "distance " + number_text(m.distance) + " is negative");
    }
  }
  return Status();
}

}  // namespace pathrail
