// Writing rail files (json.hpp): RailFile -> an ordered JSON tree (checking every number is finite
// on the way, with its JSON pointer) -> text, printed by a small pretty-printer of our own so that
// arrays of numbers stay on one line and doubles use the shortest round-trip form.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pathrail/json.hpp"

namespace pathrail {

namespace {

using Json = nlohmann::ordered_json;

std::string child(const std::string& pointer, const char* key) { return pointer + "/" + key; }
std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const glm::dvec3& a, const glm::dvec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// Version 2 features (docs/rail-file.md): keys placed by knot or ratio, markers placed by ratio,
// time-keyed channels.
// Only what is written counts (a camera's keys only with the camera, a marker's ratio only
// without a key).
bool needs_version_2(const RawRail& r) {
  if (uses_path_anchors(r.roll_anchors) || uses_path_anchors(r.scale_anchors)) return true;
  if (r.has_camera && uses_path_anchors(r.camera.yfov_anchors)) return true;
  for (const RailMarker& m : r.markers)
    if (!m.key && m.ratio) return true;
  if (r.orientation.mode == OrientationMode::kKeys && r.orientation.interpolation == RotationInterpolation::kCubicC1)
    return true;
  return r.channels.any();
}

// A file is written as version 1 unless it uses a version-2 feature, so that version-1 readers
// keep reading what they can.
int file_version(const RailFile& file) {
  for (const RawRail& r : file.rails)
    if (needs_version_2(r)) return 2;
  return 1;
}

class Writer {
 public:
  Status file(const RailFile& file, Json* root) {
    (*root)["pathrail"] = file_version(file);
    Json paths = Json::array();
    for (std::size_t i = 0; i < file.paths.size(); ++i) {
      Json p = Json::object();
      if (Status s = path(file.paths[i], child("/paths", i), &p); !s.ok()) return s;
      paths.push_back(std::move(p));
    }
    (*root)["paths"] = std::move(paths);
    Json rails = Json::array();
    for (std::size_t i = 0; i < file.rails.size(); ++i) {
      Json r = Json::object();
      if (Status s = rail(file.rails[i], child("/rails", i), &r); !s.ok()) return s;
      rails.push_back(std::move(r));
    }
    (*root)["rails"] = std::move(rails);
    return Status();
  }

 private:
  static Status number(double v, const std::string& pointer, Json* out) {
    if (!std::isfinite(v)) {
      return Status(ErrorCode::kNotFinite, pointer, std::string("cannot write ") + (std::isnan(v) ? "NaN" : "an infinity") +
                                                        " (JSON has no non-finite numbers)");
    }
    *out = v;
    return Status();
  }

  static Status put(Json* object, const char* key, double v, const std::string& pointer) {
    Json n;
    if (Status s = number(v, child(pointer, key), &n); !s.ok()) return s;
    (*object)[key] = n;
    return Status();
  }

  static Status string(const std::string& value, const std::string& pointer, Json* out) {
    Json j = value;
    try {
      (void)j.dump();  // throws type_error.316 on invalid UTF-8
    } catch (const nlohmann::json::type_error&) {
      return Status(ErrorCode::kWrongType, pointer, "string is not valid UTF-8");
    }
    *out = std::move(j);
    return Status();
  }

  static Status put_string(Json* object, const char* key, const std::string& value, const std::string& pointer) {
    Json j;
    if (Status s = string(value, child(pointer, key), &j); !s.ok()) return s;
    (*object)[key] = std::move(j);
    return Status();
  }

  // [x, y, z], or [x, y] when dimensions == 2 (z must then be zero).
  static Status vec(const glm::dvec3& v, int dimensions, const std::string& pointer, Json* out) {
    *out = Json::array();
    for (int k = 0; k < dimensions; ++k) {
      Json n;
      if (Status s = number(v[k], child(pointer, static_cast<std::size_t>(k)), &n); !s.ok()) return s;
      out->push_back(n);
    }
    if (dimensions == 2 && v.z != 0.0) {
      if (!std::isfinite(v.z)) return Status(ErrorCode::kNotFinite, child(pointer, std::size_t{2}), "z is not finite");
      return Status(ErrorCode::kOutOfRange, pointer, "a 2D path must have z = 0");
    }
    return Status();
  }

  static Status vec_list(const std::vector<glm::dvec3>& list, int dimensions, const std::string& pointer, Json* out) {
    *out = Json::array();
    for (std::size_t i = 0; i < list.size(); ++i) {
      Json v;
      if (Status s = vec(list[i], dimensions, child(pointer, i), &v); !s.ok()) return s;
      out->push_back(std::move(v));
    }
    return Status();
  }

  static Status pair_list(const std::vector<std::pair<double, double>>& list, const std::string& pointer, Json* out) {
    *out = Json::array();
    for (std::size_t i = 0; i < list.size(); ++i) {
      Json a, b;
      if (Status s = number(list[i].first, child(child(pointer, i), std::size_t{0}), &a); !s.ok()) return s;
      if (Status s = number(list[i].second, child(child(pointer, i), std::size_t{1}), &b); !s.ok()) return s;
      out->push_back(Json::array({a, b}));
    }
    return Status();
  }

  static Status key_value(double v, const std::string& pointer, Json* out) { return number(v, pointer, out); }
  static Status key_value(const glm::dvec3& v, const std::string& pointer, Json* out) { return vec(v, 3, pointer, out); }

  // A key at a distance: [distance, value].
  template <typename Value>
  static Status pair_key(const std::pair<double, Value>& key, const std::string& pointer, Json* out) {
    Json d, v;
    if (Status s = number(key.first, child(pointer, std::size_t{0}), &d); !s.ok()) return s;
    if (Status s = key_value(key.second, child(pointer, std::size_t{1}), &v); !s.ok()) return s;
    *out = Json::array({d, v});
    return Status();
  }

  // A key at a knot or ratio (version 2): {"key": K, "value": V} or {"ratio": R, "value": V}.
  template <typename Value>
  static Status object_key(const Value& value, const KeyAnchor& anchor, const std::string& pointer, Json* out) {
    *out = Json::object();
    if (anchor.kind == KeyAnchor::Kind::kKnot) {
      (*out)["key"] = static_cast<std::uint64_t>(anchor.knot);
    } else if (Status s = put(out, "ratio", anchor.ratio, pointer); !s.ok()) {
      return s;
    }
    Json v;
    if (Status s = key_value(value, child(pointer, "value"), &v); !s.ok()) return s;
    (*out)["value"] = std::move(v);
    return Status();
  }

  // Roll, scale or yfov keys, each as its anchor says.
  template <typename Value>
  static Status key_list(const std::vector<std::pair<double, Value>>& keys, const std::vector<KeyAnchor>& anchors,
                         const std::string& pointer, Json* out) {
    if (!anchors.empty() && anchors.size() != keys.size()) {
      return Status(ErrorCode::kBadCount, pointer,
                    "expected " + std::to_string(keys.size()) + " anchors (one per key), got " +
                        std::to_string(anchors.size()));
    }
    *out = Json::array();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const KeyAnchor anchor = anchor_of(anchors, i);
      Json key;
      const Status s = anchor.kind == KeyAnchor::Kind::kDistance
                           ? pair_key(keys[i], child(pointer, i), &key)
                           : object_key(keys[i].second, anchor, child(pointer, i), &key);
      if (!s.ok()) return s;
      out->push_back(std::move(key));
    }
    return Status();
  }

  static Status path(const RawPath& p, const std::string& pointer, Json* out) {
    if (Status s = put_string(out, "name", p.name, pointer); !s.ok()) return s;
    (*out)["kind"] = path_kind_name(p.kind);
    if (p.closed) (*out)["closed"] = true;
    if (p.dimensions != 2 && p.dimensions != 3) {
      return Status(ErrorCode::kOutOfRange, pointer, "dimensions must be 2 or 3, got " + std::to_string(p.dimensions));
    }
    const bool catmull_rom = p.kind == PathKind::kCatmullRom;
    const bool hermite = p.kind == PathKind::kHermite;
    if (catmull_rom) {
      // With times, alpha is not allowed (the times are the knots): write it only if it was given.
      const bool write_alpha = p.times.empty() ? (p.alpha_given || !same_bits(p.alpha, kDefaultAlpha)) : p.alpha_given;
      if (write_alpha) {
        if (Status s = put(out, "alpha", p.alpha, pointer); !s.ok()) return s;
      }
    }
    if (catmull_rom || hermite) {
      if (!same_bits(p.tension, kDefaultTension)) {
        if (Status s = put(out, "tension", p.tension, pointer); !s.ok()) return s;
      }
      if (p.ends != EndMode::kReflect) (*out)["ends"] = end_mode_name(p.ends);
    }
    Json list;
    if (Status s = vec_list(p.points, p.dimensions, child(pointer, "points"), &list); !s.ok()) return s;
    (*out)["points"] = std::move(list);
    if (hermite) {
      const char* names[] = {"tangents", "in_tangents", "out_tangents"};
      const std::vector<glm::dvec3>* lists[] = {&p.tangents, &p.in_tangents, &p.out_tangents};
      for (int k = 0; k < 3; ++k) {
        if (lists[k]->empty()) continue;
        if (Status s = vec_list(*lists[k], p.dimensions, child(pointer, names[k]), &list); !s.ok()) return s;
        (*out)[names[k]] = std::move(list);
      }
    }
    if (!p.times.empty()) {
      Json times = Json::array();
      for (std::size_t i = 0; i < p.times.size(); ++i) {
        Json n;
        if (Status s = number(p.times[i], child(child(pointer, "times"), i), &n); !s.ok()) return s;
        times.push_back(n);
      }
      (*out)["times"] = std::move(times);
    }
    return Status();
  }

  static Status ease(const Ease& e, const std::string& pointer, Json* out, bool* write) {
    *write = true;
    switch (e.kind) {
      case Ease::Kind::kLinear: *write = false; return Status();  // the default
      case Ease::Kind::kSmoothstep: *out = "smoothstep"; return Status();
      case Ease::Kind::kCubicBezier: {
        Ease named;
        if (!e.name.empty() && parse_ease_name(e.name, &named) && named.kind == Ease::Kind::kCubicBezier &&
            same_bits(named.bezier[0], e.bezier[0]) && same_bits(named.bezier[1], e.bezier[1]) &&
            same_bits(named.bezier[2], e.bezier[2]) && same_bits(named.bezier[3], e.bezier[3])) {
          *out = e.name;
          return Status();
        }
        *out = Json::array();
        for (std::size_t i = 0; i < 4; ++i) {
          Json n;
          if (Status s = number(e.bezier[i], child(pointer, i), &n); !s.ok()) return s;
          out->push_back(n);
        }
        return Status();
      }
    }
    *write = false;
    return Status();
  }

  static Status timing(const RailTiming& t, const std::string& pointer, Json* out) {
    (*out)["mode"] = timing_mode_name(t.mode);
    switch (t.mode) {
      case TimingMode::kKeys: break;
      case TimingMode::kSpeed:
        if (Status s = put(out, "speed", t.speed, pointer); !s.ok()) return s;
        break;
      case TimingMode::kDuration: {
        if (Status s = put(out, "duration", t.duration, pointer); !s.ok()) return s;
        Json e;
        bool write = false;
        if (Status s = ease(t.ease, child(pointer, "ease"), &e, &write); !s.ok()) return s;
        if (write) (*out)["ease"] = std::move(e);
        break;
      }
      case TimingMode::kDistanceKeys: {
        Json keys;
        if (Status s = pair_list(t.distance_keys, child(pointer, "keys"), &keys); !s.ok()) return s;
        (*out)["keys"] = std::move(keys);
        break;
      }
      case TimingMode::kProfile:
        if (Status s = put(out, "max_speed", t.max_speed, pointer); !s.ok()) return s;
        if (Status s = put(out, "max_acceleration", t.max_acceleration, pointer); !s.ok()) return s;
        if (t.has_max_jerk) {
          if (Status s = put(out, "max_jerk", t.max_jerk, pointer); !s.ok()) return s;
        }
        if (t.has_max_lateral_acceleration) {
          if (Status s = put(out, "max_lateral_acceleration", t.max_lateral_acceleration, pointer); !s.ok()) return s;
        }
        break;
      case TimingMode::kFollow:  // extension: the optional fields only when given
        if (Status s = put_string(out, "target_rail", t.target_rail, pointer); !s.ok()) return s;
        if (Status s = put(out, "smoothing_time", t.smoothing_time, pointer); !s.ok()) return s;
        if (t.has_max_speed) {
          if (Status s = put(out, "max_speed", t.max_speed, pointer); !s.ok()) return s;
        }
        if (t.has_rate) {
          if (Status s = put(out, "rate", t.rate, pointer); !s.ok()) return s;
        }
        if (t.has_window) {
          if (Status s = put(out, "window", t.window, pointer); !s.ok()) return s;
        }
        break;
    }
    // A follow timing starts with its target (it has no `start` of its own).
    if (t.mode != TimingMode::kFollow && (t.start_given || !same_bits(t.start, 0.0))) {
      if (Status s = put(out, "start", t.start, pointer); !s.ok()) return s;
    }
    return Status();
  }

  static Status orientation(const RailOrientation& o, const std::string& pointer, Json* out) {
    if (o.mode != OrientationMode::kRmf) (*out)["mode"] = orientation_mode_name(o.mode);
    if (o.mode != OrientationMode::kKeys && !same_bits(o.up, glm::dvec3(0.0, 1.0, 0.0))) {
      Json up;
      if (Status s = vec(o.up, 3, child(pointer, "up"), &up); !s.ok()) return s;
      (*out)["up"] = std::move(up);
    }
    if (o.forward != ForwardAxis::kNegZ) (*out)["forward"] = forward_axis_name(o.forward);
    if (o.mode == OrientationMode::kLookAt) {
      if (o.has_target) {
        Json target;
        if (Status s = vec(o.target, 3, child(pointer, "target"), &target); !s.ok()) return s;
        (*out)["target"] = std::move(target);
      }
      if (!o.target_rail.empty()) {
        if (Status s = put_string(out, "target_rail", o.target_rail, pointer); !s.ok()) return s;
      }
    }
    if (o.mode == OrientationMode::kKeys) {
      Json rotations = Json::array();
      const std::string list_pointer = child(pointer, "rotations");
      for (std::size_t i = 0; i < o.rotations.size(); ++i) {
        const glm::dquat& q = o.rotations[i];
        const double c[4] = {q.x, q.y, q.z, q.w};  // file order x, y, z, w
        Json r = Json::array();
        for (std::size_t k = 0; k < 4; ++k) {
          Json n;
          if (Status s = number(c[k], child(child(list_pointer, i), k), &n); !s.ok()) return s;
          r.push_back(n);
        }
        rotations.push_back(std::move(r));
      }
      (*out)["rotations"] = std::move(rotations);
      if (o.interpolation != RotationInterpolation::kSlerp) {
        (*out)["interpolation"] = rotation_interpolation_name(o.interpolation);
      }
    }
    return Status();
  }

  static Status rail(const RawRail& r, const std::string& pointer, Json* out) {
    if (Status s = put_string(out, "name", r.name, pointer); !s.ok()) return s;
    if (Status s = put_string(out, "path", r.path, pointer); !s.ok()) return s;
    const RailTiming& t = r.timing;
    if (t.mode != TimingMode::kKeys || t.start_given || !same_bits(t.start, 0.0)) {
      Json timing_json = Json::object();
      if (Status s = timing(t, child(pointer, "timing"), &timing_json); !s.ok()) return s;
      (*out)["timing"] = std::move(timing_json);
    }
    if (r.wrap != WrapMode::kClamp) (*out)["wrap"] = wrap_mode_name(r.wrap);
    Json orientation_json = Json::object();
    if (Status s = orientation(r.orientation, child(pointer, "orientation"), &orientation_json); !s.ok()) return s;
    if (!orientation_json.empty()) (*out)["orientation"] = std::move(orientation_json);
    if (!r.roll.empty()) {
      Json roll;
      if (Status s = key_list(r.roll, r.roll_anchors, child(pointer, "roll"), &roll); !s.ok()) return s;
      (*out)["roll"] = std::move(roll);
    }
    if (!r.scale.empty()) {
      Json scale;
      if (Status s = key_list(r.scale, r.scale_anchors, child(pointer, "scale"), &scale); !s.ok()) return s;
      (*out)["scale"] = std::move(scale);
    }
    if (r.has_camera) {
      const std::string camera_pointer = child(pointer, "camera");
      Json camera = Json::object();
      if (Status s = put(&camera, "yfov", r.camera.yfov, camera_pointer); !s.ok()) return s;
      if (Status s = put(&camera, "znear", r.camera.znear, camera_pointer); !s.ok()) return s;
      if (Status s = put(&camera, "zfar", r.camera.zfar, camera_pointer); !s.ok()) return s;
      if (!r.camera.yfov_keys.empty()) {
        Json keys;
        const std::string keys_pointer = child(camera_pointer, "yfov_keys");
        if (Status s = key_list(r.camera.yfov_keys, r.camera.yfov_anchors, keys_pointer, &keys); !s.ok()) return s;
        camera["yfov_keys"] = std::move(keys);
      }
      (*out)["camera"] = std::move(camera);
    }
    if (!r.markers.empty()) {
      // Markers (extension): a knot or ratio marker stays one (its distance follows the path).
      Json markers = Json::array();
      for (std::size_t i = 0; i < r.markers.size(); ++i) {
        const RailMarker& m = r.markers[i];
        const std::string marker_pointer = child(child(pointer, "markers"), i);
        Json marker = Json::object();
        if (Status s = put_string(&marker, "name", m.name, marker_pointer); !s.ok()) return s;
        if (m.key) {
          marker["key"] = static_cast<std::uint64_t>(*m.key);
        } else if (m.ratio) {
          if (Status s = put(&marker, "ratio", *m.ratio, marker_pointer); !s.ok()) return s;
        } else if (Status s = put(&marker, "distance", m.distance, marker_pointer); !s.ok()) {
          return s;
        }
        markers.push_back(std::move(marker));
      }
      (*out)["markers"] = std::move(markers);
    }
    if (r.channels.any()) {
      Json channels = Json::object();
      if (Status s = time_channels(r.channels, child(pointer, "channels"), &channels); !s.ok()) return s;
      (*out)["channels"] = std::move(channels);
    }
    return Status();
  }

  static Status time_channels(const RailChannels& c, const std::string& pointer, Json* out) {
    const std::tuple<const char*, std::size_t, const TimeChannel*> channels[] = {
        {"rotation", 4, &c.rotation}, {"scale", 3, &c.scale}, {"yfov", 1, &c.yfov}, {"znear", 1, &c.znear}, {"zfar", 1, &c.zfar}};
    for (const auto& [name, components, channel] : channels) {
      if (channel->empty()) continue;
      Json j = Json::object();
      if (Status s = time_channel(*channel, components, child(pointer, name), &j); !s.ok()) return s;
      (*out)[name] = std::move(j);
    }
    return Status();
  }

  // {interpolation, times, values[, in_tangents, out_tangents]}: glTF's in, value, out per key
  // split into three lists.
  static Status time_channel(const TimeChannel& ch, std::size_t components, const std::string& pointer, Json* out) {
    (*out)["interpolation"] = key_interpolation_name(ch.interpolation);
    Json times = Json::array();
    for (std::size_t k = 0; k < ch.times.size(); ++k) {
      Json n;
      if (Status s = number(ch.times[k], child(child(pointer, "times"), k), &n); !s.ok()) return s;
      times.push_back(n);
    }
    (*out)["times"] = std::move(times);
    const std::size_t per_key = ch.elements_per_key();
    if (ch.values.size() != ch.times.size() * per_key * components)
      return Status(ErrorCode::kBadCount, child(pointer, "values"), "values do not match the key times");
    const char* const lists[] = {"in_tangents", "values", "out_tangents"};
    for (std::size_t l = 0; l < 3; ++l) {
      if (per_key == 1 && l != 1) continue;
      const std::string at = child(pointer, lists[l]);
      Json list = Json::array();
      for (std::size_t k = 0; k < ch.times.size(); ++k) {
        const double* e = ch.values.data() + (k * per_key + (per_key == 3 ? l : 0)) * components;
        Json element = Json::array();
        for (std::size_t i = 0; i < components; ++i) {
          Json n;
          if (Status s = number(e[i], components == 1 ? child(at, k) : child(child(at, k), i), &n); !s.ok()) return s;
          element.push_back(n);
        }
        list.push_back(components == 1 ? element[0] : std::move(element));
      }
      (*out)[lists[l]] = std::move(list);
    }
    return Status();
  }
};

// ----- printing ----------------------------------------------------------------------------------

// Shortest text that reads back as the same double; always with a '.' or an exponent, so that it
// reads back as a floating-point number (this keeps -0.0 negative).
void print_double(double v, std::string* out) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v);
  const std::string text(buffer, r.ptr);
  *out += text;
  if (text.find_first_of(".eE") == std::string::npos) *out += ".0";
}

bool is_container(const Json& v) { return v.is_array() || v.is_object(); }

// An array goes on one line when it holds no object and at least one scalar: points, keys
// [t, d], scale keys [d, [sx, sy, sz]], times. Lists of lists get one element per line.
bool inline_array(const Json& v) {
  bool any_scalar = v.empty();
  for (const Json& e : v) {
    if (e.is_object()) return false;
    if (!is_container(e)) any_scalar = true;
  }
  return any_scalar;
}

void print(const Json& v, int indent, std::string* out);

void print_inline(const Json& v, std::string* out) {
  if (!v.is_array()) {
    print(v, 0, out);
    return;
  }
  *out += '[';
  bool first = true;
  for (const Json& e : v) {
    if (!first) *out += ", ";
    first = false;
    print_inline(e, out);
  }
  *out += ']';
}

void print(const Json& v, int indent, std::string* out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  switch (v.type()) {
    case Json::value_t::object: {
      if (v.empty()) {
        *out += "{}";
        return;
      }
      *out += "{\n";
      bool first = true;
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) *out += ",\n";
        first = false;
        *out += inner;
        *out += Json(it.key()).dump();
        *out += ": ";
        print(it.value(), indent + 2, out);
      }
      *out += "\n" + pad + "}";
      return;
    }
    case Json::value_t::array: {
      if (inline_array(v)) {
        print_inline(v, out);
        return;
      }
      *out += "[\n";
      bool first = true;
      for (const Json& e : v) {
        if (!first) *out += ",\n";
        first = false;
        *out += inner;
        print(e, indent + 2, out);
      }
      *out += "\n" + pad + "]";
      return;
    }
    case Json::value_t::number_float: print_double(v.get<double>(), out); return;
    default: *out += v.dump(); return;  // integers, strings (checked UTF-8), booleans, null
  }
}

}  // namespace

Result<std::string> write_rail_json(const RailFile& file) {
  try {
    Json root = Json::object();
    Writer writer;
    if (Status s = writer.file(file, &root); !s.ok()) return s;
    std::string text;
    print(root, 0, &text);
    text += '\n';
    return text;
  } catch (const std::bad_alloc&) {
    return Status(ErrorCode::kLimitExceeded, "", "out of memory while writing the rail file");
  } catch (const std::exception& e) {
    return Status(ErrorCode::kWrongType, "", std::string("cannot write the rail file: ") + e.what());
  }
}

}  // namespace pathrail
