// Rail-file reader, part 1: the list readers every part uses, and paths (json_reader.hpp).
#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "json_reader.hpp"

namespace pathrail::json_reader {

namespace {
const char* kKindNames = "catmull-rom, hermite, bezier, bspline, linear or step";
}  // namespace

Status Reader::check_array(const Json& v, const std::string& pointer, std::size_t limit, const char* what) {
  if (!v.is_array()) return wrong_type(pointer, "an array", v);
  if (v.size() > limit) {
    return Status(ErrorCode::kLimitExceeded, pointer,
                  std::to_string(v.size()) + " " + what + " is more than the limit of " + std::to_string(limit));
  }
  return Status();
}

Status Reader::unknown_fields(const Json& object, const std::string& pointer, std::initializer_list<const char*> known) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string& key = it.key();
    const bool is_known = std::any_of(known.begin(), known.end(), [&](const char* k) { return key == k; });
    if (is_known) continue;
    const std::string location = child(pointer, key);
    if (options_.strict) return Status(ErrorCode::kUnsupported, location, "unknown field");
    report.warn(location, "unknown field");
  }
  return Status();
}

Status Reader::expect_object(const Json& v, const std::string& pointer) {
  if (!v.is_object()) return wrong_type(pointer, "an object", v);
  return Status();
}

Status Reader::read_points(const Json& v, const std::string& pointer, int* dimensions, std::vector<glm::dvec3>* out) {
  if (Status s = check_array(v, pointer, options_.max_points_per_path, "points"); !s.ok()) return s;
  out->reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    glm::dvec3 p;
    if (Status s = get_point(v[i], child(pointer, i), dimensions, &p); !s.ok()) return s;
    out->push_back(p);
  }
  return Status();
}

Status Reader::read_number_list(const Json& v, const std::string& pointer, std::vector<double>* out) {
  if (Status s = check_array(v, pointer, options_.max_points_per_path, "values"); !s.ok()) return s;
  out->reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    double d = 0.0;
    if (Status s = get_number(v[i], child(pointer, i), &d); !s.ok()) return s;
    out->push_back(d);
  }
  return Status();
}

Status Reader::read_pairs(const Json& v, const std::string& pointer, std::vector<std::pair<double, double>>* out) {
  if (Status s = check_array(v, pointer, options_.max_points_per_path, "keys"); !s.ok()) return s;
  out->reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    double c[2];
    if (Status s = get_numbers(v[i], child(pointer, i), 2, c); !s.ok()) return s;
    out->emplace_back(c[0], c[1]);
  }
  return Status();
}

// The fields every kind has (name, kind, closed, points, times), then the kind's own.
Status Reader::read_path(const Json& v, const std::string& pointer, RawPath* path) {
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
  return read_path_kind_fields(v, pointer, path);
}

// Catmull-Rom: alpha, tension, ends; Hermite: tension, ends and the tangent lists; then every field
// the kind does not know is reported.
Status Reader::read_path_kind_fields(const Json& v, const std::string& pointer, RawPath* path) {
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
    if (Status s = read_hermite_tangents(v, pointer, path); !s.ok()) return s;
  }

  if (catmull_rom) return unknown_fields(v, pointer, {"name", "kind", "closed", "points", "times", "alpha", "tension", "ends"});
  if (hermite) {
    return unknown_fields(v, pointer,
                          {"name", "kind", "closed", "points", "times", "tension", "ends", "tangents", "in_tangents",
                           "out_tangents"});
  }
  return unknown_fields(v, pointer, {"name", "kind", "closed", "points", "times"});
}

// tangents, in_tangents, out_tangents: each of the path's dimension.
Status Reader::read_hermite_tangents(const Json& v, const std::string& pointer, RawPath* path) {
  int tangent_dimensions = path->dimensions;
  const char* names[] = {"tangents", "in_tangents", "out_tangents"};
  std::vector<glm::dvec3>* lists[] = {&path->tangents, &path->in_tangents, &path->out_tangents};
  for (int k = 0; k < 3; ++k) {
    if (const Json* list = find_field(v, names[k])) {
      if (Status s = read_points(*list, child(pointer, names[k]), &tangent_dimensions, lists[k]); !s.ok()) return s;
    }
  }
  return Status();
}

}  // namespace pathrail::json_reader
