// Reading rail files (json.hpp): a SAX pre-pass (depth, duplicate keys, string sizes, syntax), then
// the DOM is mapped field by field to RawPath / RawRail with every type checked before any get<>,
// then each path and rail is validated and each rail is checked against its baked path.
// No exception escapes: nlohmann's are caught at the boundary.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "pathrail/json.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_check.hpp"

namespace pathrail {

const RawPath* RailFile::find_path(std::string_view name) const noexcept {
  for (const RawPath& p : paths) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const RawRail* RailFile::find_rail(std::string_view name) const noexcept {
  for (const RawRail& r : rails) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

namespace {

using Json = nlohmann::ordered_json;

// ----- JSON pointers (RFC 6901) ------------------------------------------------------------------

std::string escape_token(const std::string& key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string child(const std::string& pointer, const std::string& key) { return pointer + "/" + escape_token(key); }
std::string child(const std::string& pointer, const char* key) { return child(pointer, std::string(key)); }
std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

// Prefixes a location relative to an object ("points/7") with that object's pointer ("/paths/2").
Status nest(const Status& s, const std::string& pointer) {
  if (s.ok()) return s;
  const std::string& loc = s.location();
  if (loc.empty()) return Status(s.code(), pointer, s.message());
  if (loc.front() == '/') return Status(s.code(), pointer + loc, s.message());
  return Status(s.code(), pointer + "/" + loc, s.message());
}

// The text after nlohmann's "[json.exception.parse_error.101] " tag.
std::string exception_detail(const char* what) {
  const char* close = std::strstr(what, "] ");
  return close ? std::string(close + 2) : std::string(what);
}

// ----- SAX pre-pass ------------------------------------------------------------------------------

// Walks the text once without building anything, tracking the JSON pointer of every value, and
// stops at the first of: nesting deeper than max_depth, a key repeated in one object, a string or
// key longer than max_string_bytes, a syntax error, or a number too large for a double.
class PrePass {
 public:
  explicit PrePass(const JsonReadOptions& options) : options_(options) {}

  const Status& status() const { return status_; }

  bool null() { return scalar(); }
  bool boolean(bool) { return scalar(); }
  bool number_integer(Json::number_integer_t) { return scalar(); }
  bool number_unsigned(Json::number_unsigned_t) { return scalar(); }
  bool number_float(Json::number_float_t, const Json::string_t&) { return scalar(); }
  bool string(Json::string_t& value) {
    if (value.size() > options_.max_string_bytes) {
      return fail(ErrorCode::kLimitExceeded, value_pointer(),
                  "string of " + std::to_string(value.size()) + " bytes is longer than the limit of " +
                      std::to_string(options_.max_string_bytes));
    }
    return scalar();
  }
  bool binary(Json::binary_t&) { return scalar(); }

  bool start_object(std::size_t) { return open(false); }
  bool key(Json::string_t& key) {
    Frame& top = stack_.back();
    if (key.size() > options_.max_string_bytes) {
      return fail(ErrorCode::kLimitExceeded, top.pointer,
                  "key of " + std::to_string(key.size()) + " bytes is longer than the limit of " +
                      std::to_string(options_.max_string_bytes));
    }
    if (!top.keys.insert(key).second) {
      return fail(ErrorCode::kDuplicateName, child(top.pointer, key),
                  "duplicate key \"" + key + "\" (JSON keeps only one; say it once)");
    }
    top.key = key;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(true); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    if (ex.id == 406) {  // out_of_range.406: a number literal that overflows a double (1e400)
      fail(ErrorCode::kNotFinite, value_pointer(),
           "number at byte " + std::to_string(position) + " is too large for a double (" + exception_detail(ex.what()) +
               ")");
    } else {
      fail(ErrorCode::kParseError, "", "syntax error at byte " + std::to_string(position) + ": " +
                                           exception_detail(ex.what()));
    }
    return false;
  }

 private:
  struct Frame {
    std::string pointer;  // of this container
    bool array = false;
    std::size_t next_index = 0;  // arrays: index of the next element
    std::string key;             // objects: the key just read
    std::unordered_set<std::string> keys;
  };

  // Pointer of the value about to be read.
  std::string value_pointer() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    return top.array ? child(top.pointer, top.next_index) : child(top.pointer, top.key);
  }
  void advance() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().next_index;
  }
  bool scalar() {
    advance();
    return true;
  }
  bool open(bool array) {
    std::string pointer = value_pointer();
    if (stack_.size() + 1 > static_cast<std::size_t>(std::max(options_.max_depth, 0))) {
      return fail(ErrorCode::kLimitExceeded, std::move(pointer),
                  "nesting deeper than the limit of " + std::to_string(options_.max_depth) + " arrays and objects");
    }
    advance();
    Frame frame;
    frame.pointer = std::move(pointer);
    frame.array = array;
    stack_.push_back(std::move(frame));
    return true;
  }
  bool close() {
    if (!stack_.empty()) stack_.pop_back();
    return true;
  }
  bool fail(ErrorCode code, std::string location, std::string message) {
    if (status_.ok()) status_ = Status(code, std::move(location), std::move(message));
    return false;
  }

  const JsonReadOptions& options_;
  std::vector<Frame> stack_;
  Status status_;
};

// ----- typed access ------------------------------------------------------------------------------

const char* type_name(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::binary: return "binary data";
    case Json::value_t::discarded: return "nothing";
  }
  return "an unknown type";
}

Status wrong_type(const std::string& pointer, const std::string& expected, const Json& got) {
  return Status(ErrorCode::kWrongType, pointer, "expected " + expected + ", got " + type_name(got));
}

const Json* find_field(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

Status missing(const std::string& object_pointer, const char* key) {
  return Status(ErrorCode::kMissingField, child(object_pointer, key), std::string("missing required field `") + key + "`");
}

Status get_number(const Json& v, const std::string& pointer, double* out) {
  if (!v.is_number()) return wrong_type(pointer, "a number", v);
  const double d = v.get<double>();
  if (!std::isfinite(d)) return Status(ErrorCode::kNotFinite, pointer, "number is not finite");
  *out = d;
  return Status();
}

Status get_string(const Json& v, const std::string& pointer, std::string* out) {
  if (!v.is_string()) return wrong_type(pointer, "a string", v);
  *out = v.get_ref<const std::string&>();
  return Status();
}

Status get_bool(const Json& v, const std::string& pointer, bool* out) {
  if (!v.is_boolean()) return wrong_type(pointer, "a boolean (true or false)", v);
  *out = v.get<bool>();
  return Status();
}

Status get_name(const Json& v, const std::string& pointer, std::string* out) {
  if (Status s = get_string(v, pointer, out); !s.ok()) return s;
  if (out->empty()) return Status(ErrorCode::kOutOfRange, pointer, "a name must not be empty");
  return Status();
}

// An array of exactly n numbers.
Status get_numbers(const Json& v, const std::string& pointer, std::size_t n, double* out) {
  if (!v.is_array()) return wrong_type(pointer, "an array of " + std::to_string(n) + " numbers", v);
  if (v.size() != n) {
    return Status(ErrorCode::kWrongType, pointer,
                  "expected " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (Status s = get_number(v[i], child(pointer, i), &out[i]); !s.ok()) return s;
  }
  return Status();
}

Status get_vec3(const Json& v, const std::string& pointer, glm::dvec3* out) {
  double c[3];
  if (Status s = get_numbers(v, pointer, 3, c); !s.ok()) return s;
  *out = glm::dvec3(c[0], c[1], c[2]);
  return Status();
}

// A point [x, y, z] or [x, y] (z = 0). *dimensions is 0 when not yet known (the first point decides),
// else 2 or 3 and the point must have that many numbers.
Status get_point(const Json& v, const std::string& pointer, int* dimensions, glm::dvec3* out) {
  const std::string expected = *dimensions == 0 ? std::string("2 or 3") : std::to_string(*dimensions);
  if (!v.is_array()) return wrong_type(pointer, "an array of " + expected + " numbers", v);
  const std::size_t n = v.size();
  const bool ok = *dimensions == 0 ? (n == 2 || n == 3) : n == static_cast<std::size_t>(*dimensions);
  if (!ok) {
    return Status(ErrorCode::kWrongType, pointer, "expected " + expected + " numbers, got " + std::to_string(n));
  }
  double c[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    if (Status s = get_number(v[i], child(pointer, i), &c[i]); !s.ok()) return s;
  }
  *dimensions = static_cast<int>(n);
  *out = glm::dvec3(c[0], c[1], c[2]);
  return Status();
}

const char* kKindNames = "catmull-rom, hermite, bezier, bspline, linear or step";

Status unknown_value(const std::string& pointer, const char* what, const std::string& value, const char* allowed) {
  return Status(ErrorCode::kUnknownValue, pointer,
                std::string("unknown ") + what + " \"" + value + "\" (expected " + allowed + ")");
}

// ----- the mapping -------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const JsonReadOptions& options) : options_(options) {}

  std::vector<std::string> warnings;

  Status read_file(const Json& root, RailFile* out) {
    if (!root.is_object()) return wrong_type("", "an object at the top level", root);

    const Json* version = find_field(root, "pathrail");
    if (!version) return missing("", "pathrail");
    if (!version->is_number_integer()) return wrong_type("/pathrail", "the integer format version 1", *version);
    const bool is_one = version->is_number_unsigned() ? version->get<std::uint64_t>() == 1
                                                      : version->get<std::int64_t>() == 1;
    if (!is_one) {
      return Status(ErrorCode::kUnsupported, "/pathrail",
                    "unsupported format version " + version->dump() + " (this reader knows version 1)");
    }

    const Json* paths = find_field(root, "paths");
    if (!paths) return missing("", "paths");
    if (Status s = check_array(*paths, "/paths", options_.max_paths, "paths"); !s.ok()) return s;
    const Json* rails = find_field(root, "rails");
    if (rails) {
      if (Status s = check_array(*rails, "/rails", options_.max_paths, "rails"); !s.ok()) return s;
    }
    if (Status s = unknown_fields(root, "", {"pathrail", "paths", "rails"}); !s.ok()) return s;

    // Paths: map, validate, unique names.
    std::unordered_map<std::string, std::size_t> path_index;
    out->paths.reserve(paths->size());
    for (std::size_t i = 0; i < paths->size(); ++i) {
      const std::string pointer = child("/paths", i);
      RawPath path;
      if (Status s = read_path((*paths)[i], pointer, &path); !s.ok()) return s;
      if (Status s = path.validate(); !s.ok()) return nest(s, pointer);
      const auto inserted = path_index.emplace(path.name, i);
      if (!inserted.second) {
        return Status(ErrorCode::kDuplicateName, child(pointer, "name"),
                      "path name \"" + path.name + "\" is already used by /paths/" +
                          std::to_string(inserted.first->second));
      }
      out->paths.push_back(std::move(path));
    }

    // Rails: map, validate, unique names.
    std::unordered_map<std::string, std::size_t> rail_index;
    if (rails) {
      out->rails.reserve(rails->size());
      for (std::size_t i = 0; i < rails->size(); ++i) {
        const std::string pointer = child("/rails", i);
        RawRail rail;
        if (Status s = read_rail((*rails)[i], pointer, &rail); !s.ok()) return s;
        if (Status s = rail.validate(); !s.ok()) return nest(s, pointer);
        const auto inserted = rail_index.emplace(rail.name, i);
        if (!inserted.second) {
          return Status(ErrorCode::kDuplicateName, child(pointer, "name"),
                        "rail name \"" + rail.name + "\" is already used by /rails/" +
                            std::to_string(inserted.first->second));
        }
        out->rails.push_back(std::move(rail));
      }
    }

    // References, then each rail against its baked path (each path built once).
    std::vector<std::optional<BakedPath>> baked(out->paths.size());
    for (std::size_t i = 0; i < out->rails.size(); ++i) {
      const RawRail& rail = out->rails[i];
      const std::string pointer = child("/rails", i);
      const auto found = path_index.find(rail.path);
      if (found == path_index.end()) {
        return Status(ErrorCode::kUnresolvedName, child(pointer, "path"), "no path named \"" + rail.path + "\"");
      }
      const std::string& target = rail.orientation.target_rail;
      if (rail.orientation.mode == OrientationMode::kLookAt && !target.empty() &&
          rail_index.find(target) == rail_index.end()) {
        return Status(ErrorCode::kUnresolvedName, pointer + "/orientation/target_rail",
                      "no rail named \"" + target + "\"");
      }
      const std::size_t p = found->second;
      if (!baked[p]) {
        Result<BakedPath> built = build_path(out->paths[p], options_.build);
        if (!built.ok()) return nest(built.status(), child("/paths", p));
        baked[p].emplace(std::move(built).value());
      }
      if (Status s = validate_rail_against_path(rail, *baked[p]); !s.ok()) return nest(s, pointer);
    }
    // Follow timing (extension): each target rail exists and follow rails form no cycle.
    std::vector<std::size_t> follow_order;
    if (Status s = order_follow_rails(out->rails, &follow_order); !s.ok()) return s;
    return Status();
  }

 private:
  Status check_array(const Json& v, const std::string& pointer, std::size_t limit, const char* what) {
    if (!v.is_array()) return wrong_type(pointer, "an array", v);
    if (v.size() > limit) {
      return Status(ErrorCode::kLimitExceeded, pointer,
                    std::to_string(v.size()) + " " + what + " is more than the limit of " + std::to_string(limit));
    }
    return Status();
  }

  // Fields not in `known` are warnings ("POINTER: unknown field"), or errors in strict mode.
  Status unknown_fields(const Json& object, const std::string& pointer, std::initializer_list<const char*> known) {
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string& key = it.key();
      const bool is_known =
          std::any_of(known.begin(), known.end(), [&](const char* k) { return key == k; });
      if (is_known) continue;
      const std::string location = child(pointer, key);
      if (options_.strict) return Status(ErrorCode::kUnsupported, location, "unknown field");
      warnings.push_back(location + ": unknown field");
    }
    return Status();
  }

  Status expect_object(const Json& v, const std::string& pointer) {
    if (!v.is_object()) return wrong_type(pointer, "an object", v);
    return Status();
  }

  // A list of points (or tangents) of the given dimension (0: decided by the first element).
  Status read_points(const Json& v, const std::string& pointer, int* dimensions, std::vector<glm::dvec3>* out) {
    if (Status s = check_array(v, pointer, options_.max_points_per_path, "points"); !s.ok()) return s;
    out->reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      glm::dvec3 p;
      if (Status s = get_point(v[i], child(pointer, i), dimensions, &p); !s.ok()) return s;
      out->push_back(p);
    }
    return Status();
  }

  Status read_number_list(const Json& v, const std::string& pointer, std::vector<double>* out) {
    if (Status s = check_array(v, pointer, options_.max_points_per_path, "values"); !s.ok()) return s;
    out->reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      double d = 0.0;
      if (Status s = get_number(v[i], child(pointer, i), &d); !s.ok()) return s;
      out->push_back(d);
    }
    return Status();
  }

  // [[a, b], ...]
  Status read_pairs(const Json& v, const std::string& pointer, std::vector<std::pair<double, double>>* out) {
    if (Status s = check_array(v, pointer, options_.max_points_per_path, "keys"); !s.ok()) return s;
    out->reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      double c[2];
      if (Status s = get_numbers(v[i], child(pointer, i), 2, c); !s.ok()) return s;
      out->emplace_back(c[0], c[1]);
    }
    return Status();
  }

  Status read_path(const Json& v, const std::string& pointer, RawPath* path) {
    if (Status s = expect_object(v, pointer); !s.ok()) return s;

    const Json* name = find_field(v, "name");
    if (!name) return missing(pointer, "name");
    if (Status s = get_name(*name, child(pointer, "name"), &path->name); !s.ok()) return s;

    const Json* kind = find_field(v, "kind");
    if (!kind) return missing(pointer, "kind");
    std::string kind_name;
    if (Status s = get_string(*kind, child(pointer, "kind"), &kind_name); !s.ok()) return s;
    if (!parse_path_kind(kind_name, &path->kind)) {
      return unknown_value(child(pointer, "kind"), "kind", kind_name, kKindNames);
    }

    if (const Json* closed = find_field(v, "closed")) {
      if (Status s = get_bool(*closed, child(pointer, "closed"), &path->closed); !s.ok()) return s;
    }

    const Json* points = find_field(v, "points");
    if (!points) return missing(pointer, "points");
    int dimensions = 0;
    if (Status s = read_points(*points, child(pointer, "points"), &dimensions, &path->points); !s.ok()) return s;
    path->dimensions = dimensions == 0 ? 3 : dimensions;

    if (const Json* times = find_field(v, "times")) {
      if (Status s = read_number_list(*times, child(pointer, "times"), &path->times); !s.ok()) return s;
    }

    const bool catmull_rom = path->kind == PathKind::kCatmullRom;
    const bool hermite = path->kind == PathKind::kHermite;
    if (catmull_rom) {
      if (const Json* alpha = find_field(v, "alpha")) {
        if (Status s = get_number(*alpha, child(pointer, "alpha"), &path->alpha); !s.ok()) return s;
        path->alpha_given = true;
      }
    }
    if (catmull_rom || hermite) {
      if (const Json* tension = find_field(v, "tension")) {
        if (Status s = get_number(*tension, child(pointer, "tension"), &path->tension); !s.ok()) return s;
      }
      if (const Json* ends = find_field(v, "ends")) {
        std::string ends_name;
        if (Status s = get_string(*ends, child(pointer, "ends"), &ends_name); !s.ok()) return s;
        if (!parse_end_mode(ends_name, &path->ends)) {
          return unknown_value(child(pointer, "ends"), "ends", ends_name, "reflect or clamp");
        }
      }
    }
    if (hermite) {
      int tangent_dimensions = path->dimensions;
      const char* names[] = {"tangents", "in_tangents", "out_tangents"};
      std::vector<glm::dvec3>* lists[] = {&path->tangents, &path->in_tangents, &path->out_tangents};
      for (int k = 0; k < 3; ++k) {
        if (const Json* list = find_field(v, names[k])) {
          if (Status s = read_points(*list, child(pointer, names[k]), &tangent_dimensions, lists[k]); !s.ok()) {
            return s;
          }
        }
      }
    }

    if (catmull_rom) return unknown_fields(v, pointer, {"name", "kind", "closed", "points", "times", "alpha", "tension", "ends"});
    if (hermite) {
      return unknown_fields(v, pointer,
                            {"name", "kind", "closed", "points", "times", "tension", "ends", "tangents", "in_tangents",
                             "out_tangents"});
    }
    return unknown_fields(v, pointer, {"name", "kind", "closed", "points", "times"});
  }

  Status read_ease(const Json& v, const std::string& pointer, Ease* ease) {
    if (v.is_string()) {
      const std::string& name = v.get_ref<const std::string&>();
      if (!parse_ease_name(name, ease)) {
        return unknown_value(pointer, "ease", name,
                             "linear, smoothstep, ease-in, ease-out, ease-in-out or [x1, y1, x2, y2]");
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

  Status read_timing(const Json& v, const std::string& pointer, RailTiming* timing) {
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
      case TimingMode::kProfile: {
        // Extension: max_speed and max_acceleration required, max_jerk / max_lateral_acceleration optional.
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
      case TimingMode::kFollow: {
        // Extension: target_rail and smoothing_time required; max_speed, rate, window
        // optional. The start is the target's: a `start` here is not used (an unknown field).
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
        const std::tuple<const char*, double*, bool*> optional[] = {
            {"max_speed", &timing->max_speed, &timing->has_max_speed},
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
    }
    return Status();
  }

  Status read_orientation(const Json& v, const std::string& pointer, RailOrientation* o) {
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
      case OrientationMode::kLookAt: {
        if (const Json* target = find_field(v, "target")) {
          if (Status s = get_vec3(*target, child(pointer, "target"), &o->target); !s.ok()) return s;
          o->has_target = true;
        }
        if (const Json* target_rail = find_field(v, "target_rail")) {
          if (Status s = get_name(*target_rail, child(pointer, "target_rail"), &o->target_rail); !s.ok()) return s;
        }
        return unknown_fields(v, pointer, {"mode", "forward", "up", "target", "target_rail"});
      }
      case OrientationMode::kKeys: {
        const Json* rotations = find_field(v, "rotations");
        if (!rotations) return missing(pointer, "rotations");
        const std::string list_pointer = child(pointer, "rotations");
        if (Status s = check_array(*rotations, list_pointer, options_.max_points_per_path, "rotations"); !s.ok()) {
          return s;
        }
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
            return unknown_value(child(pointer, "interpolation"), "interpolation", name, "slerp or cubic");
          }
        }
        return unknown_fields(v, pointer, {"mode", "forward", "rotations", "interpolation"});
      }
    }
    return Status();
  }

  Status read_scale(const Json& v, const std::string& pointer, std::vector<std::pair<double, glm::dvec3>>* out) {
    if (Status s = check_array(v, pointer, options_.max_points_per_path, "keys"); !s.ok()) return s;
    out->reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Json& key = v[i];
      const std::string key_pointer = child(pointer, i);
      if (!key.is_array()) return wrong_type(key_pointer, "[distance, [sx, sy, sz]]", key);
      if (key.size() != 2) {
        return Status(ErrorCode::kWrongType, key_pointer,
                      "expected [distance, [sx, sy, sz]] (2 elements), got " + std::to_string(key.size()) + " elements");
      }
      double d = 0.0;
      glm::dvec3 s3;
      if (Status s = get_number(key[0], child(key_pointer, std::size_t{0}), &d); !s.ok()) return s;
      if (Status s = get_vec3(key[1], child(key_pointer, std::size_t{1}), &s3); !s.ok()) return s;
      out->emplace_back(d, s3);
    }
    return Status();
  }

  Status read_camera(const Json& v, const std::string& pointer, RailCamera* camera) {
    if (Status s = expect_object(v, pointer); !s.ok()) return s;
    const char* names[] = {"yfov", "znear", "zfar"};
    double* values[] = {&camera->yfov, &camera->znear, &camera->zfar};
    for (int k = 0; k < 3; ++k) {
      if (const Json* f = find_field(v, names[k])) {
        if (Status s = get_number(*f, child(pointer, names[k]), values[k]); !s.ok()) return s;
      }
    }
    if (const Json* keys = find_field(v, "yfov_keys")) {
      if (Status s = read_pairs(*keys, child(pointer, "yfov_keys"), &camera->yfov_keys); !s.ok()) return s;
    }
    return unknown_fields(v, pointer, {"yfov", "znear", "zfar", "yfov_keys"});
  }

  // Markers (extension): [{"name": N, "distance": D} or {"name": N, "key": K}, ...], exactly one
  // of distance and key; key a non-negative integer (a knot index).
  Status read_markers(const Json& v, const std::string& pointer, std::vector<RailMarker>* out) {
    if (Status s = check_array(v, pointer, options_.max_points_per_path, "markers"); !s.ok()) return s;
    out->reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Json& m = v[i];
      const std::string item = child(pointer, i);
      if (Status s = expect_object(m, item); !s.ok()) return s;
      RailMarker marker;
      const Json* name = find_field(m, "name");
      if (!name) return missing(item, "name");
      if (Status s = get_name(*name, child(item, "name"), &marker.name); !s.ok()) return s;
      const Json* distance = find_field(m, "distance");
      const Json* key = find_field(m, "key");
      if (distance && key) {
        return Status(ErrorCode::kUnsupported, child(item, "key"), "give either `distance` or `key`, not both");
      }
      if (!distance && !key) {
        return Status(ErrorCode::kMissingField, child(item, "distance"), "a marker needs `distance` or `key`");
      }
      if (distance) {
        if (Status s = get_number(*distance, child(item, "distance"), &marker.distance); !s.ok()) return s;
      } else {
        const bool integer = key->is_number_unsigned() || (key->is_number_integer() && key->get<std::int64_t>() >= 0);
        if (!integer && key->is_number()) {
          return Status(ErrorCode::kWrongType, child(item, "key"),
                        "expected a knot index (an integer >= 0), got " + key->dump());
        }
        if (!integer) return wrong_type(child(item, "key"), "a knot index (an integer >= 0)", *key);
        const std::uint64_t k = key->get<std::uint64_t>();
        if (k > options_.max_points_per_path) {
          return Status(ErrorCode::kOutOfRange, child(item, "key"), "knot " + std::to_string(k) + " does not exist");
        }
        marker.key = static_cast<std::size_t>(k);
      }
      if (Status s = unknown_fields(m, item, {"name", "distance", "key"}); !s.ok()) return s;
      out->push_back(std::move(marker));
    }
    return Status();
  }

  Status read_rail(const Json& v, const std::string& pointer, RawRail* rail) {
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
      if (Status s = read_orientation(*orientation, child(pointer, "orientation"), &rail->orientation); !s.ok()) {
        return s;
      }
    }
    if (const Json* roll = find_field(v, "roll")) {
      if (Status s = read_pairs(*roll, child(pointer, "roll"), &rail->roll); !s.ok()) return s;
    }
    if (const Json* scale = find_field(v, "scale")) {
      if (Status s = read_scale(*scale, child(pointer, "scale"), &rail->scale); !s.ok()) return s;
    }
    if (const Json* camera = find_field(v, "camera")) {
      if (Status s = read_camera(*camera, child(pointer, "camera"), &rail->camera); !s.ok()) return s;
      rail->has_camera = true;
    }
    if (const Json* markers = find_field(v, "markers")) {
      if (Status s = read_markers(*markers, child(pointer, "markers"), &rail->markers); !s.ok()) return s;
    }
    return unknown_fields(v, pointer, {"name", "path", "timing", "wrap", "orientation", "roll", "scale", "camera", "markers"});
  }

  const JsonReadOptions& options_;
};

Result<RailFile> read_text(std::string_view text, const JsonReadOptions& options, ImportReport* report) {
  if (text.size() > options.max_file_bytes) {
    return Status(ErrorCode::kLimitExceeded, "",
                  "input of " + std::to_string(text.size()) + " bytes is larger than the limit of " +
                      std::to_string(options.max_file_bytes));
  }
  PrePass pre(options);
  const bool well_formed = Json::sax_parse(text.begin(), text.end(), &pre);
  if (!well_formed) {
    if (!pre.status().ok()) return pre.status();
    return Status(ErrorCode::kParseError, "", "the text is not well-formed JSON");
  }
  // The pre-pass bounded the depth, so the DOM (and its recursive destructor) is safe.
  const Json root = Json::parse(text.begin(), text.end());
  Reader reader(options);
  RailFile file;
  if (Status s = reader.read_file(root, &file); !s.ok()) return s;
  if (report) {
    report->warnings.insert(report->warnings.end(), reader.warnings.begin(), reader.warnings.end());
  }
  return file;
}

}  // namespace

Result<RailFile> read_rail_json(std::string_view text, const JsonReadOptions& options, ImportReport* report) {
  try {
    return read_text(text, options, report);
  } catch (const nlohmann::json::parse_error& e) {
    return Status(ErrorCode::kParseError, "", "syntax error at byte " + std::to_string(e.byte) + ": " +
                                                  exception_detail(e.what()));
  } catch (const std::bad_alloc&) {
    return Status(ErrorCode::kLimitExceeded, "", "out of memory while reading the rail file");
  } catch (const std::exception& e) {
    return Status(ErrorCode::kParseError, "", std::string("cannot read the rail file: ") + e.what());
  } catch (...) {
    return Status(ErrorCode::kParseError, "", "cannot read the rail file: unknown exception");
  }
}

Result<RailFile> read_rail_file(const std::string& filename, const JsonReadOptions& options, ImportReport* report) {
  // O_NONBLOCK so that a FIFO does not hang the open; only regular files are read.
  const int fd = ::open(filename.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    const int err = errno;
    return Status(ErrorCode::kIoError, filename, std::string("cannot open: ") + std::strerror(err));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};

  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int err = errno;
    return Status(ErrorCode::kIoError, filename, std::string("cannot stat: ") + std::strerror(err));
  }
  if (!S_ISREG(info.st_mode)) return Status(ErrorCode::kIoError, filename, "cannot read: not a regular file");
  if (info.st_size < 0 || static_cast<std::uint64_t>(info.st_size) > options.max_file_bytes) {
    return Status(ErrorCode::kLimitExceeded, filename,
                  "the file is " + std::to_string(info.st_size) + " bytes, larger than the limit of " +
                      std::to_string(options.max_file_bytes));
  }

  std::string text;
  try {
    text.resize(static_cast<std::size_t>(info.st_size) + 1);  // one more, to see a file that grew
    std::size_t total = 0;
    for (;;) {
      if (total == text.size()) {
        if (text.size() > options.max_file_bytes) {
          return Status(ErrorCode::kLimitExceeded, filename,
                        "the file grew larger than the limit of " + std::to_string(options.max_file_bytes) +
                            " bytes while being read");
        }
        text.resize(std::min(text.size() * 2, options.max_file_bytes + 1));
      }
      const ssize_t got = ::read(fd, &text[total], text.size() - total);
      if (got < 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        return Status(ErrorCode::kIoError, filename, std::string("cannot read: ") + std::strerror(err));
      }
      if (got == 0) break;
      total += static_cast<std::size_t>(got);
    }
    text.resize(total);
  } catch (const std::bad_alloc&) {
    return Status(ErrorCode::kLimitExceeded, filename, "out of memory while reading");
  }
  return read_rail_json(text, options, report);
}

}  // namespace pathrail
