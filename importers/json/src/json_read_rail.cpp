// Rail-file reader, part 2: rails, with their timing, orientation, roll, scale, camera and markers
// (json_reader.hpp).
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "json_reader.hpp"

namespace pathrail::json_reader {

Status Reader::read_ease(const Json& v, const std::string& pointer, Ease* ease) {
  if (v.is_string()) {
    const std::string& name = v.get_ref<const std::string&>();
    if (!parse_ease_name(name, ease)) {
      return unknown_value(pointer, "ease", name, "linear, smoothstep, ease-in, ease-out, ease-in-out or [x1, y1, x2, y2]");
    }
    return Status();
  }
  if (v.is_array()) {
    double c[4];
    if (Status s = get_numbers(v, pointer, 4, c); !s.ok()) return s;
    ease->kind = Ease::Kind::kCubicBezier;
    ease->bezier = {c[0], c[1], c[2], c[3]};
    ease->name.clear();
    return Status();
  }
  return wrong_type(pointer, "an ease name or [x1, y1, x2, y2]", v);
}

// mode and start, then the mode's own fields.
Status Reader::read_timing(const Json& v, const std::string& pointer, RailTiming* timing) {
  if (Status s = expect_object(v, pointer); !s.ok()) return s;
  const Json* mode = find_field(v, "mode");
  if (!mode) return missing(pointer, "mode");
  std::string mode_name;
  if (Status s = get_string(*mode, child(pointer, "mode"), &mode_name); !s.ok()) return s;
  if (!parse_timing_mode(mode_name, &timing->mode)) {
    return unknown_value(child(pointer, "mode"), "timing mode", mode_name,
                         "keys, speed, duration, distance-keys, profile or follow");
  }
  if (const Json* start = find_field(v, "start")) {
    if (Status s = get_number(*start, child(pointer, "start"), &timing->start); !s.ok()) return s;
    timing->start_given = true;
  }
  return read_timing_mode_fields(v, pointer, timing);
}

Status Reader::read_timing_mode_fields(const Json& v, const std::string& pointer, RailTiming* timing) {
  switch (timing->mode) {
    case TimingMode::kKeys: return unknown_fields(v, pointer, {"mode", "start"});
    case TimingMode::kSpeed: {
      const Json* speed = find_field(v, "speed");
      if (!speed) return missing(pointer, "speed");
      if (Status s = get_number(*speed, child(pointer, "speed"), &timing->speed); !s.ok()) return s;
      return unknown_fields(v, pointer, {"mode", "start", "speed"});
    }
    case TimingMode::kDuration: {
      const Json* duration = find_field(v, "duration");
      if (!duration) return missing(pointer, "duration");
      if (Status s = get_number(*duration, child(pointer, "duration"), &timing->duration); !s.ok()) return s;
      if (const Json* ease = find_field(v, "ease")) {
        if (Status s = read_ease(*ease, child(pointer, "ease"), &timing->ease); !s.ok()) return s;
      }
      return unknown_fields(v, pointer, {"mode", "start", "duration", "ease"});
    }
    case TimingMode::kDistanceKeys: {
      const Json* keys = find_field(v, "keys");
      if (!keys) return missing(pointer, "keys");
      if (Status s = read_pairs(*keys, child(pointer, "keys"), &timing->distance_keys); !s.ok()) return s;
      return unknown_fields(v, pointer, {"mode", "start", "keys"});
    }
    case TimingMode::kProfile: return read_profile_timing(v, pointer, timing);
    case TimingMode::kFollow: return read_follow_timing(v, pointer, timing);
  }
  return Status();
}

// Extension: max_speed and max_acceleration required, max_jerk / max_lateral_acceleration optional.
Status Reader::read_profile_timing(const Json& v, const std::string& pointer, RailTiming* timing) {
  const std::pair<const char*, double*> required[] = {{"max_speed", &timing->max_speed},
                                                       {"max_acceleration", &timing->max_acceleration}};
  for (const auto& [name, out] : required) {
    const Json* limit = find_field(v, name);
    if (!limit) return missing(pointer, name);
    if (Status s = get_number(*limit, child(pointer, name), out); !s.ok()) return s;
  }
  if (const Json* jerk = find_field(v, "max_jerk")) {
    if (Status s = get_number(*jerk, child(pointer, "max_jerk"), &timing->max_jerk); !s.ok()) return s;
    timing->has_max_jerk = true;
  }
  if (const Json* lateral = find_field(v, "max_lateral_acceleration")) {
    const std::string where = child(pointer, "max_lateral_acceleration");
    if (Status s = get_number(*lateral, where, &timing->max_lateral_acceleration); !s.ok()) return s;
    timing->has_max_lateral_acceleration = true;
  }
  return unknown_fields(v, pointer,
                        {"mode", "start", "max_speed", "max_acceleration", "max_jerk", "max_lateral_acceleration"});
}

// Extension: target_rail and smoothing_time required; max_speed, rate, window optional. The start
// is the target's: a `start` here is not used (an unknown field).
Status Reader::read_follow_timing(const Json& v, const std::string& pointer, RailTiming* timing) {
  timing->start = 0.0;
  timing->start_given = false;
  const Json* target = find_field(v, "target_rail");
  if (!target) return missing(pointer, "target_rail");
  if (Status s = get_name(*target, child(pointer, "target_rail"), &timing->target_rail); !s.ok()) return s;
  const Json* smoothing = find_field(v, "smoothing_time");
  if (!smoothing) return missing(pointer, "smoothing_time");
  if (Status s = get_number(*smoothing, child(pointer, "smoothing_time"), &timing->smoothing_time); !s.ok()) {
    return s;
  }
  const std::tuple<const char*, double*, bool*> optional[] = {{"max_speed", &timing->max_speed, &timing->has_max_speed},
                                                               {"rate", &timing->rate, &timing->has_rate},
                                                               {"window", &timing->window, &timing->has_window}};
  for (const auto& [name, out, given] : optional) {
    const Json* f = find_field(v, name);
    if (!f) continue;
    if (Status s = get_number(*f, child(pointer, name), out); !s.ok()) return s;
    *given = true;
  }
  return unknown_fields(v, pointer, {"mode", "target_rail", "smoothing_time", "max_speed", "rate", "window"});
}

// mode, forward and (except for keys) up, then the mode's own fields.
Status Reader::read_orientation(const Json& v, const std::string& pointer, RailOrientation* o) {
  if (Status s = expect_object(v, pointer); !s.ok()) return s;
  if (const Json* mode = find_field(v, "mode")) {
    std::string mode_name;
    if (Status s = get_string(*mode, child(pointer, "mode"), &mode_name); !s.ok()) return s;
    if (!parse_orientation_mode(mode_name, &o->mode)) {
      return unknown_value(child(pointer, "mode"), "orientation mode", mode_name, "rmf, tangent, look-at or keys");
    }
  }
  if (const Json* forward = find_field(v, "forward")) {
    std::string axis;
    if (Status s = get_string(*forward, child(pointer, "forward"), &axis); !s.ok()) return s;
    if (!parse_forward_axis(axis, &o->forward)) {
      return unknown_value(child(pointer, "forward"), "forward axis", axis, "-z, +z, -x, +x, -y or +y");
    }
  }
  if (o->mode != OrientationMode::kKeys) {
    if (const Json* up = find_field(v, "up")) {
      if (Status s = get_vec3(*up, child(pointer, "up"), &o->up); !s.ok()) return s;
    }
  }
  switch (o->mode) {
    case OrientationMode::kRmf:
    case OrientationMode::kTangent: return unknown_fields(v, pointer, {"mode", "forward", "up"});
    case OrientationMode::kLookAt: return read_look_at(v, pointer, o);
    case OrientationMode::kKeys: return read_orientation_keys(v, pointer, o);
  }
  return Status();
}

Status Reader::read_look_at(const Json& v, const std::string& pointer, RailOrientation* o) {
  if (const Json* target = find_field(v, "target")) {
    if (Status s = get_vec3(*target, child(pointer, "target"), &o->target); !s.ok()) return s;
    o->has_target = true;
  }
  if (const Json* target_rail = find_field(v, "target_rail")) {
    if (Status s = get_name(*target_rail, child(pointer, "target_rail"), &o->target_rail); !s.ok()) return s;
  }
  return unknown_fields(v, pointer, {"mode", "forward", "up", "target", "target_rail"});
}

// rotations (one per knot, x, y, z, w as in glTF) and the interpolation between them.
Status Reader::read_orientation_keys(const Json& v, const std::string& pointer, RailOrientation* o) {
  const Json* rotations = find_field(v, "rotations");
  if (!rotations) return missing(pointer, "rotations");
  const std::string list_pointer = child(pointer, "rotations");
  if (Status s = check_array(*rotations, list_pointer, options_.max_points_per_path, "rotations"); !s.ok()) return s;
  o->rotations.reserve(rotations->size());
  for (std::size_t i = 0; i < rotations->size(); ++i) {
    double c[4];  // file order x, y, z, w (glTF); glm::dquat's constructor takes w first
    if (Status s = get_numbers((*rotations)[i], child(list_pointer, i), 4, c); !s.ok()) return s;
    o->rotations.push_back(glm::dquat(c[3], c[0], c[1], c[2]));
  }
  if (const Json* interpolation = find_field(v, "interpolation")) {
    std::string name;
    if (Status s = get_string(*interpolation, child(pointer, "interpolation"), &name); !s.ok()) return s;
    if (!parse_rotation_interpolation(name, &o->interpolation)) {
      return unknown_value(child(pointer, "interpolation"), "interpolation", name, "slerp, cubic or cubic-c1");
    }
    // A version-1 reader does not know it.
    if (o->interpolation == RotationInterpolation::kCubicC1 && version_ < 2) {
      return Status(ErrorCode::kUnsupported, child(pointer, "interpolation"),
                    "interpolation \"cubic-c1\" needs \"pathrail\": 2");
    }
  }
  return unknown_fields(v, pointer, {"mode", "forward", "rotations", "interpolation"});
}

namespace {

// [distance, value]: two numbers for roll and yfov, a distance and [sx, sy, sz] for scale.
Status read_pair(const Json& key, const std::string& pointer, std::pair<double, double>* out) {
  double c[2];
  if (Status s = get_numbers(key, pointer, 2, c); !s.ok()) return s;
  *out = {c[0], c[1]};
  return Status();
}

Status read_pair(const Json& key, const std::string& pointer, std::pair<double, glm::dvec3>* out) {
  if (!key.is_array()) return wrong_type(pointer, "[distance, [sx, sy, sz]]", key);
  if (key.size() != 2) {
    return Status(ErrorCode::kWrongType, pointer,
                  "expected [distance, [sx, sy, sz]] (2 elements), got " + std::to_string(key.size()) + " elements");
  }
  if (Status s = get_number(key[0], child(pointer, std::size_t{0}), &out->first); !s.ok()) return s;
  return get_vec3(key[1], child(pointer, std::size_t{1}), &out->second);
}

Status read_value(const Json& v, const std::string& pointer, double* out) { return get_number(v, pointer, out); }
Status read_value(const Json& v, const std::string& pointer, glm::dvec3* out) { return get_vec3(v, pointer, out); }

}  // namespace

// The knot or ratio that places an object key: exactly one of `key` and `ratio`.
Status Reader::read_key_anchor(const Json& key, const std::string& pointer, KeyAnchor* anchor) {
  const Json* knot = find_field(key, "key");
  const Json* ratio = find_field(key, "ratio");
  if (knot && ratio) return Status(ErrorCode::kUnsupported, child(pointer, "ratio"), "give either `key` or `ratio`, not both");
  if (!knot && !ratio) {
    return Status(ErrorCode::kMissingField, child(pointer, "key"),
                  "an object key needs `key` (a knot index) or `ratio` (a fraction of the length); a key at a "
                  "distance is [distance, value]");
  }
  if (knot) {
    anchor->kind = KeyAnchor::Kind::kKnot;
    return read_knot_index(*knot, child(pointer, "key"), &anchor->knot);
  }
  anchor->kind = KeyAnchor::Kind::kRatio;
  return get_number(*ratio, child(pointer, "ratio"), &anchor->ratio);  // its range: RawRail::validate
}

// {"key": K, "value": V} or {"ratio": R, "value": V}. A version-1 reader would misread (or refuse)
// them, so a version-1 file may not hold them.
template <typename Value>
Status Reader::read_object_key(const Json& key, const std::string& pointer, std::pair<double, Value>* out,
                               KeyAnchor* anchor) {
  if (version_ < 2) {
    return Status(ErrorCode::kUnsupported, pointer,
                  "a key placed by `key` or `ratio` (an object) needs \"pathrail\": 2");
  }
  if (Status s = read_key_anchor(key, pointer, anchor); !s.ok()) return s;
  const Json* value = find_field(key, "value");
  if (!value) return missing(pointer, "value");
  out->first = 0.0;  // not used: the builder places the key on the path
  if (Status s = read_value(*value, child(pointer, "value"), &out->second); !s.ok()) return s;
  return unknown_fields(key, pointer, {"key", "ratio", "value"});
}

template <typename Value>
Status Reader::read_keys(const Json& v, const std::string& pointer, std::vector<std::pair<double, Value>>* out,
                         std::vector<KeyAnchor>* anchors) {
  if (Status s = check_array(v, pointer, options_.max_points_per_path, "keys"); !s.ok()) return s;
  out->reserve(v.size());
  std::vector<KeyAnchor> placed;  // allocated at the first object key
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string key_pointer = child(pointer, i);
    std::pair<double, Value> key{};
    if (!v[i].is_object()) {
      if (Status s = read_pair(v[i], key_pointer, &key); !s.ok()) return s;
    } else {
      if (placed.empty()) placed.resize(v.size());
      if (Status s = read_object_key(v[i], key_pointer, &key, &placed[i]); !s.ok()) return s;
    }
    out->push_back(key);
  }
  *anchors = std::move(placed);
  return Status();
}

Status Reader::read_camera(const Json& v, const std::string& pointer, RailCamera* camera) {
  if (Status s = expect_object(v, pointer); !s.ok()) return s;
  const char* names[] = {"yfov", "znear", "zfar"};
  double* values[] = {&camera->yfov, &camera->znear, &camera->zfar};
  for (int k = 0; k < 3; ++k) {
    if (const Json* f = find_field(v, names[k])) {
      if (Status s = get_number(*f, child(pointer, names[k]), values[k]); !s.ok()) return s;
    }
  }
  if (const Json* keys = find_field(v, "yfov_keys")) {
    if (Status s = read_keys(*keys, child(pointer, "yfov_keys"), &camera->yfov_keys, &camera->yfov_anchors); !s.ok()) {
      return s;
    }
  }
  return unknown_fields(v, pointer, {"yfov", "znear", "zfar", "yfov_keys"});
}

// Markers (extension): [{"name": N, "distance": D}, {"name": N, "key": K} or (version 2)
// {"name": N, "ratio": R}, ...].
Status Reader::read_markers(const Json& v, const std::string& pointer, std::vector<RailMarker>* out) {
  if (Status s = check_array(v, pointer, options_.max_points_per_path, "markers"); !s.ok()) return s;
  out->reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    RailMarker marker;
    if (Status s = read_marker(v[i], child(pointer, i), &marker); !s.ok()) return s;
    out->push_back(std::move(marker));
  }
  return Status();
}

Status Reader::read_knot_index(const Json& v, const std::string& pointer, std::size_t* out) {
  const bool integer = v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
  if (!integer && v.is_number()) {
    return Status(ErrorCode::kWrongType, pointer, "expected a knot index (an integer >= 0), got " + v.dump());
  }
  if (!integer) return wrong_type(pointer, "a knot index (an integer >= 0)", v);
  const std::uint64_t k = v.get<std::uint64_t>();
  if (k > options_.max_points_per_path) {
    return Status(ErrorCode::kOutOfRange, pointer, "knot " + std::to_string(k) + " does not exist");
  }
  *out = static_cast<std::size_t>(k);
  return Status();
}

// One marker: a name and exactly one of distance, key (a knot index) and ratio (version 2).
Status Reader::read_marker(const Json& m, const std::string& item, RailMarker* marker) {
  if (Status s = expect_object(m, item); !s.ok()) return s;
  const Json* name = find_field(m, "name");
  if (!name) return missing(item, "name");
  if (Status s = get_name(*name, child(item, "name"), &marker->name); !s.ok()) return s;
  const Json* distance = find_field(m, "distance");
  const Json* key = find_field(m, "key");
  const Json* ratio = find_field(m, "ratio");
  if (ratio && version_ < 2) {
    return Status(ErrorCode::kUnsupported, child(item, "ratio"), "a marker's `ratio` needs \"pathrail\": 2");
  }
  if (distance && key) {
    return Status(ErrorCode::kUnsupported, child(item, "key"), "give either `distance` or `key`, not both");
  }
  if (ratio && (distance || key)) {
    return Status(ErrorCode::kUnsupported, child(item, "ratio"), "give one of `distance`, `key` and `ratio`");
  }
  if (!distance && !key && !ratio) {
    return Status(ErrorCode::kMissingField, child(item, "distance"),
                  version_ < 2 ? "a marker needs `distance` or `key`" : "a marker needs `distance`, `key` or `ratio`");
  }
  if (distance) {
    if (Status s = get_number(*distance, child(item, "distance"), &marker->distance); !s.ok()) return s;
  } else if (key) {
    std::size_t k = 0;
    if (Status s = read_knot_index(*key, child(item, "key"), &k); !s.ok()) return s;
    marker->key = k;
  } else {
    double r = 0.0;
    if (Status s = get_number(*ratio, child(item, "ratio"), &r); !s.ok()) return s;
    marker->ratio = r;
  }
  return unknown_fields(m, item, {"name", "distance", "key", "ratio"});
}

Status Reader::read_rail(const Json& v, const std::string& pointer, RawRail* rail) {
  if (Status s = expect_object(v, pointer); !s.ok()) return s;
  const Json* name = find_field(v, "name");
  if (!name) return missing(pointer, "name");
  if (Status s = get_name(*name, child(pointer, "name"), &rail->name); !s.ok()) return s;
  const Json* path = find_field(v, "path");
  if (!path) return missing(pointer, "path");
  if (Status s = get_name(*path, child(pointer, "path"), &rail->path); !s.ok()) return s;

  if (const Json* timing = find_field(v, "timing")) {
    if (Status s = read_timing(*timing, child(pointer, "timing"), &rail->timing); !s.ok()) return s;
  }
  if (const Json* wrap = find_field(v, "wrap")) {
    std::string wrap_name;
    if (Status s = get_string(*wrap, child(pointer, "wrap"), &wrap_name); !s.ok()) return s;
    if (!parse_wrap_mode(wrap_name, &rail->wrap)) {
      return unknown_value(child(pointer, "wrap"), "wrap mode", wrap_name, "clamp, loop or ping-pong");
    }
  }
  if (const Json* orientation = find_field(v, "orientation")) {
    if (Status s = read_orientation(*orientation, child(pointer, "orientation"), &rail->orientation); !s.ok()) return s;
  }
  if (const Json* roll = find_field(v, "roll")) {
    if (Status s = read_keys(*roll, child(pointer, "roll"), &rail->roll, &rail->roll_anchors); !s.ok()) return s;
  }
  if (const Json* scale = find_field(v, "scale")) {
    if (Status s = read_keys(*scale, child(pointer, "scale"), &rail->scale, &rail->scale_anchors); !s.ok()) return s;
  }
  if (const Json* camera = find_field(v, "camera")) {
    if (Status s = read_camera(*camera, child(pointer, "camera"), &rail->camera); !s.ok()) return s;
    rail->has_camera = true;
  }
  if (const Json* markers = find_field(v, "markers")) {
    if (Status s = read_markers(*markers, child(pointer, "markers"), &rail->markers); !s.ok()) return s;
  }
  if (const Json* channels = find_field(v, "channels")) {
    if (Status s = read_channels(*channels, child(pointer, "channels"), &rail->channels); !s.ok()) return s;
  }
  return unknown_fields(v, pointer,
                        {"name", "path", "timing", "wrap", "orientation", "roll", "scale", "camera", "markers", "channels"});
}

// Version 2: time-keyed channels, each {interpolation, times, values[, in_tangents, out_tangents]}.
Status Reader::read_channels(const Json& v, const std::string& pointer, RailChannels* out) {
  if (version_ < 2) {
    return Status(ErrorCode::kUnsupported, pointer, "time-keyed channels need rail file version 2 (\"pathrail\": 2)");
  }
  if (Status s = expect_object(v, pointer); !s.ok()) return s;
  const std::tuple<const char*, std::size_t, TimeChannel*> channels[] = {
      {"rotation", 4, &out->rotation}, {"scale", 3, &out->scale}, {"yfov", 1, &out->yfov},
      {"znear", 1, &out->znear},       {"zfar", 1, &out->zfar}};
  for (const auto& [name, components, channel] : channels) {
    if (const Json* c = find_field(v, name)) {
      if (Status s = read_channel(*c, child(pointer, name), components, channel); !s.ok()) return s;
    }
  }
  return unknown_fields(v, pointer, {"rotation", "scale", "yfov", "znear", "zfar"});
}

// Values are numbers (one component) or arrays of `components` numbers; CUBICSPLINE also needs
// in_tangents and out_tangents, one per key, stored glTF's way (in, value, out per key).
Status Reader::read_channel(const Json& v, const std::string& pointer, std::size_t components, TimeChannel* out) {
  if (Status s = expect_object(v, pointer); !s.ok()) return s;
  if (const Json* interpolation = find_field(v, "interpolation")) {
    std::string name;
    if (Status s = get_string(*interpolation, child(pointer, "interpolation"), &name); !s.ok()) return s;
    if (!parse_key_interpolation(name, &out->interpolation))
      return unknown_value(child(pointer, "interpolation"), "interpolation", name, "STEP, LINEAR or CUBICSPLINE");
  }
  const Json* times = find_field(v, "times");
  if (!times) return missing(pointer, "times");
  if (Status s = read_number_list(*times, child(pointer, "times"), &out->times); !s.ok()) return s;
  if (out->times.empty()) return Status(ErrorCode::kTooFewPoints, child(pointer, "times"), "a channel needs at least one key");
  const bool cubic = out->interpolation == KeyInterpolation::kCubicSpline;
  const char* const lists[] = {"in_tangents", "values", "out_tangents"};
  std::vector<double> element[3];
  for (int l = 0; l < 3; ++l) {
    const bool used = cubic || l == 1;
    const Json* list = find_field(v, lists[l]);
    if (!used) continue;
    if (!list) return missing(pointer, lists[l]);
    const std::string at = child(pointer, lists[l]);
    if (Status s = check_array(*list, at, options_.max_points_per_path, lists[l]); !s.ok()) return s;
    if (list->size() != out->times.size()) {
      return Status(ErrorCode::kBadCount, at, std::to_string(list->size()) + " " + lists[l] + " for " +
                                                  std::to_string(out->times.size()) + " key times");
    }
    element[l].resize(list->size() * components);
    for (std::size_t k = 0; k < list->size(); ++k) {
      double* e = element[l].data() + k * components;
      const Status s = components == 1 ? get_number((*list)[k], child(at, k), e)
                                       : get_numbers((*list)[k], child(at, k), components, e);
      if (!s.ok()) return s;
    }
  }
  for (std::size_t k = 0; k < out->times.size(); ++k) {
    for (int l = cubic ? 0 : 1; l < (cubic ? 3 : 2); ++l) {
      const double* e = element[l].data() + k * components;
      out->values.insert(out->values.end(), e, e + components);
    }
  }
  return unknown_fields(v, pointer, cubic ? std::initializer_list<const char*>{"interpolation", "times", "values", "in_tangents", "out_tangents"}
                                          : std::initializer_list<const char*>{"interpolation", "times", "values"});
}

}  // namespace pathrail::json_reader
