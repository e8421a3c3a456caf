// The document's structure, on the checked JSON before tinygltf sees it (gltf_loader.hpp): the
// asset's version, the node hierarchy (disjoint strict trees) and the scenes' root nodes, every
// accessor's min/max, every camera's fields, and animation names. What the specification says
// MUST is an error; what it says SHOULD is a warning.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gltf_loader.hpp"

namespace pathrail::gltf_loader {

namespace {

bool is_index(const json& v) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() < (std::uint64_t{1} << 31);
  if (v.is_number_integer()) {
    const std::int64_t i = v.get<std::int64_t>();
    return i >= 0 && i < (std::int64_t{1} << 31);
  }
  return false;
}

// The shortest text that reads back as v ("3", "0.1").
std::string number_text(double v) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// ----- asset -------------------------------------------------------------------------------------

// "MAJOR.MINOR" as the schema's pattern ^[0-9]+\.[0-9]+$ has it; false when malformed.
bool parse_version(const std::string& text, unsigned long* major, unsigned long* minor) {
  const std::size_t dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 >= text.size()) return false;
  const auto digits = [](const std::string& s, unsigned long* out) {
    if (s.empty() || s.size() > 9) return false;
    unsigned long v = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return false;
      v = v * 10 + static_cast<unsigned long>(c - '0');
    }
    *out = v;
    return true;
  };
  return digits(text.substr(0, dot), major) && digits(text.substr(dot + 1), minor);
}

// A version field: a string "MAJOR.MINOR" (kWrongType, kParseError otherwise).
Status version_field(const json& asset, const char* key, unsigned long* major, unsigned long* minor) {
  const std::string where = std::string("asset.") + key;
  const json& v = asset[key];
  if (!v.is_string()) return fail(ErrorCode::kWrongType, where, "expected a string such as \"2.0\"");
  if (!parse_version(v.get_ref<const std::string&>(), major, minor))
    return fail(ErrorCode::kParseError, where, "'" + v.get<std::string>() + "' is not a version MAJOR.MINOR such as \"2.0\"");
  return Status();
}

// asset (required) with version (required) 2.x; minVersion, when given, at most 2.0 (the version
// this importer implements) and not above version.
Status check_asset(const json& doc, ImportReport* report) {
  const auto it = doc.find("asset");
  if (it == doc.end()) return fail(ErrorCode::kMissingField, "asset", "missing (a glTF file must have asset.version)");
  if (!it->is_object()) return fail(ErrorCode::kWrongType, "asset", "expected an object");
  if (!it->contains("version")) return fail(ErrorCode::kMissingField, "asset.version", "missing");
  unsigned long major = 0, minor = 0;
  if (Status s = version_field(*it, "version", &major, &minor); !s) return s;
  if (major != 2)
    return fail(ErrorCode::kUnsupported, "asset.version",
                "glTF " + (*it)["version"].get<std::string>() + " is not supported (only glTF 2.x)");
  if (it->contains("minVersion")) {
    unsigned long min_major = 0, min_minor = 0;
    if (Status s = version_field(*it, "minVersion", &min_major, &min_minor); !s) return s;
    const std::string text = (*it)["minVersion"].get<std::string>();
    if (min_major > major || (min_major == major && min_minor > minor))
      return fail(ErrorCode::kOutOfRange, "asset.minVersion",
                  text + " is greater than asset.version " + (*it)["version"].get<std::string>());
    if (min_major != 2 || min_minor > 0)
      return fail(ErrorCode::kUnsupported, "asset.minVersion", "the file needs glTF " + text + "; this importer reads glTF 2.0");
  }
  if (minor > 0)
    report->warn("asset.version", "glTF " + (*it)["version"].get<std::string>() +
                                      " is newer than 2.0; read as 2.0 (what a 2.0 reader does, per the spec)");
  return Status();
}

// ----- nodes and scenes --------------------------------------------------------------------------

// "a -> b -> c" for the cycle through `start` (parent to child), at most 8 nodes shown.
std::string cycle_text(std::size_t start, const std::vector<std::int64_t>& parent) {
  std::vector<std::size_t> up = {start};  // start, its parent, its grandparent ... back to start
  for (std::size_t n = static_cast<std::size_t>(parent[start]); n != start; n = static_cast<std::size_t>(parent[n]))
    up.push_back(n);
  std::string out = std::to_string(start);
  const std::size_t shown = up.size() > 8 ? 8 : up.size();
  // Parent to child: start's parent chain reversed, i.e. start, then the child of start in the
  // cycle (the last one found going up), and so on.
  for (std::size_t k = 1; k < shown; ++k) out += " -> " + std::to_string(up[up.size() - k]);
  if (shown < up.size()) out += " -> ... (" + std::to_string(up.size()) + " nodes)";
  return out + " -> " + std::to_string(start);
}

// Every node's children: indices of existing nodes, never the node itself, never listed twice,
// and no node with two parents; then no cycles (each node is at most one node's child, so a
// cycle is a loop of parent links). The glTF nodes MUST form disjoint strict trees (3.5.1).
// *parent_out gets each node's parent, or -1 for a root.
Status check_node_tree(const json& doc, std::vector<std::int64_t>* parent_out) {
  const auto it = doc.find("nodes");
  if (it == doc.end() || !it->is_array()) return Status();  // the pre-pass refuses a non-array
  const std::size_t n = it->size();
  std::vector<std::int64_t> parent(n, -1);
  std::vector<std::size_t> slot(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const json& node = (*it)[i];
    const std::string w = idx("nodes", i);
    if (!node.is_object()) return fail(ErrorCode::kWrongType, w, "expected an object");
    const auto ch = node.find("children");
    if (ch == node.end()) continue;
    if (!ch->is_array()) return fail(ErrorCode::kWrongType, w + ".children", "expected an array of node indices");
    for (std::size_t j = 0; j < ch->size(); ++j) {
      const std::string cw = w + "." + idx("children", j);
      const json& c = (*ch)[j];
      if (!is_index(c)) return fail(ErrorCode::kWrongType, cw, "expected a node index (integer in 0 .. 2^31-1)");
      const std::size_t child = c.get<std::size_t>();
      if (child >= n)
        return fail(ErrorCode::kOutOfRange, cw, "node " + std::to_string(child) + " does not exist (" + std::to_string(n) + " nodes)");
      if (child == i) return fail(ErrorCode::kOutOfRange, cw, "node " + std::to_string(i) + " lists itself as its child");
      if (parent[child] == static_cast<std::int64_t>(i))
        return fail(ErrorCode::kDuplicateName, cw,
                    "node " + std::to_string(child) + " is listed twice (also at children[" + std::to_string(slot[child]) + "])");
      if (parent[child] >= 0)
        return fail(ErrorCode::kOutOfRange, cw,
                    "node " + std::to_string(child) + " is already a child of " +
                        idx("nodes", static_cast<std::size_t>(parent[child])) +
                        " (nodes must form disjoint trees: one parent per node)");
      parent[child] = static_cast<std::int64_t>(i);
      slot[child] = j;
    }
  }
  // 0 not seen, 1 on the current walk up, 2 known to reach a root.
  std::vector<unsigned char> state(n, 0);
  std::vector<std::size_t> walk;
  for (std::size_t i = 0; i < n; ++i) {
    walk.clear();
    std::size_t at = i;
    while (state[at] == 0) {
      state[at] = 1;
      walk.push_back(at);
      if (parent[at] < 0) break;
      at = static_cast<std::size_t>(parent[at]);
    }
    if (state[at] == 1 && parent[at] >= 0) {
      // `at` was reached twice on this walk: it is on a cycle. Report the cycle's lowest node at
      // the children entry that makes it its own ancestor.
      std::size_t lowest = at;
      for (std::size_t m = static_cast<std::size_t>(parent[at]); m != at; m = static_cast<std::size_t>(parent[m]))
        if (m < lowest) lowest = m;
      const std::size_t p = static_cast<std::size_t>(parent[lowest]);
      return fail(ErrorCode::kOutOfRange, idx("nodes", p) + "." + idx("children", slot[lowest]),
                  "node " + std::to_string(lowest) + " is its own ancestor (cycle " + cycle_text(lowest, parent) +
                      "; nodes must form strict trees)");
    }
    for (std::size_t m : walk) state[m] = 2;
  }
  *parent_out = std::move(parent);
  return Status();
}

// scenes[i].nodes: existing root nodes, each once; `scene` an existing scene.
Status check_scenes(const json& doc, const std::vector<std::int64_t>& parent) {
  std::size_t scene_count = 0;
  if (const auto it = doc.find("scenes"); it != doc.end()) {
    if (!it->is_array()) return fail(ErrorCode::kWrongType, "scenes", "expected an array");
    scene_count = it->size();
    for (std::size_t s = 0; s < it->size(); ++s) {
      const json& scene = (*it)[s];
      const std::string w = idx("scenes", s);
      if (!scene.is_object()) return fail(ErrorCode::kWrongType, w, "expected an object");
      const auto nodes = scene.find("nodes");
      if (nodes == scene.end()) continue;
      if (!nodes->is_array()) return fail(ErrorCode::kWrongType, w + ".nodes", "expected an array of node indices");
      std::map<std::size_t, std::size_t> seen;
      for (std::size_t j = 0; j < nodes->size(); ++j) {
        const std::string nw = w + "." + idx("nodes", j);
        const json& v = (*nodes)[j];
        if (!is_index(v)) return fail(ErrorCode::kWrongType, nw, "expected a node index (integer in 0 .. 2^31-1)");
        const std::size_t node = v.get<std::size_t>();
        if (node >= parent.size())
          return fail(ErrorCode::kOutOfRange, nw,
                      "node " + std::to_string(node) + " does not exist (" + std::to_string(parent.size()) + " nodes)");
        if (parent[node] >= 0)
          return fail(ErrorCode::kOutOfRange, nw,
                      "node " + std::to_string(node) + " is not a root node (it is a child of " +
                          idx("nodes", static_cast<std::size_t>(parent[node])) + ")");
        if (const auto dup = seen.find(node); dup != seen.end())
          return fail(ErrorCode::kDuplicateName, nw,
                      "node " + std::to_string(node) + " is listed twice (also at nodes[" + std::to_string(dup->second) + "])");
        seen.emplace(node, j);
      }
    }
  }
  if (const auto it = doc.find("scene"); it != doc.end()) {
    if (!is_index(*it)) return fail(ErrorCode::kWrongType, "scene", "expected a scene index (integer in 0 .. 2^31-1)");
    if (it->get<std::size_t>() >= scene_count)
      return fail(ErrorCode::kOutOfRange, "scene",
                  "scene " + it->dump() + " does not exist (" + std::to_string(scene_count) + " scenes)");
  }
  return Status();
}

// ----- accessors ---------------------------------------------------------------------------------

std::size_t components_of(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// Every accessor's min and max: arrays of finite numbers, one per component, and min[k] <= max[k].
Status check_accessor_bounds(const json& doc) {
  const auto it = doc.find("accessors");
  if (it == doc.end() || !it->is_array()) return Status();
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& a = (*it)[i];
    if (!a.is_object()) continue;  // tinygltf refuses it
    const std::string w = idx("accessors", i);
    std::size_t components = 0;
    if (const auto t = a.find("type"); t != a.end() && t->is_string()) components = components_of(t->get<std::string>());
    for (const char* key : {"min", "max"}) {
      const auto b = a.find(key);
      if (b == a.end()) continue;
      const std::string bw = w + "." + key;
      if (!b->is_array()) return fail(ErrorCode::kWrongType, bw, "expected an array of numbers");
      if (components > 0 && b->size() != components)
        return fail(ErrorCode::kBadCount, bw,
                    std::to_string(b->size()) + " numbers for a " + a["type"].get<std::string>() + " accessor (" +
                        std::to_string(components) + " components)");
      for (std::size_t k = 0; k < b->size(); ++k) {
        if (!(*b)[k].is_number()) return fail(ErrorCode::kWrongType, bw + "[" + std::to_string(k) + "]", "expected a number");
        if (!std::isfinite((*b)[k].get<double>()))
          return fail(ErrorCode::kNotFinite, bw + "[" + std::to_string(k) + "]", "not finite");
      }
    }
    const auto mn = a.find("min");
    const auto mx = a.find("max");
    if (mn == a.end() || mx == a.end()) continue;
    if (mn->size() != mx->size())
      return fail(ErrorCode::kBadCount, w + ".max",
                  std::to_string(mx->size()) + " numbers but min has " + std::to_string(mn->size()));
    for (std::size_t k = 0; k < mn->size(); ++k) {
      const double lo = (*mn)[k].get<double>(), hi = (*mx)[k].get<double>();
      if (lo > hi)
        return fail(ErrorCode::kOutOfRange, w + ".min[" + std::to_string(k) + "]",
                    number_text(lo) + " is greater than max[" + std::to_string(k) + "] = " + number_text(hi));
    }
  }
  return Status();
}

// ----- cameras -----------------------------------------------------------------------------------

// A number field of a camera's projection: present when `required`; *out gets it (NaN if absent).
Status camera_number(const json& projection, const char* key, const std::string& where, bool required, double* out) {
  *out = std::numeric_limits<double>::quiet_NaN();
  const auto it = projection.find(key);
  const std::string fw = where + "." + key;
  if (it == projection.end()) return required ? fail(ErrorCode::kMissingField, fw, "missing") : Status();
  if (!it->is_number()) return fail(ErrorCode::kWrongType, fw, "expected a number");
  *out = it->get<double>();
  if (!std::isfinite(*out)) return fail(ErrorCode::kNotFinite, fw, "not finite");
  return Status();
}

// perspective (3.10.3): yfov > 0 (SHOULD be < pi: a warning), znear > 0, aspectRatio > 0 when
// given, zfar > 0 and > znear when given (absent: infinite).
Status check_perspective(const json& p, const std::string& w, ImportReport* report) {
  double yfov, znear, aspect, zfar;
  if (Status s = camera_number(p, "yfov", w, true, &yfov); !s) return s;
  if (Status s = camera_number(p, "znear", w, true, &znear); !s) return s;
  if (Status s = camera_number(p, "aspectRatio", w, false, &aspect); !s) return s;
  if (Status s = camera_number(p, "zfar", w, false, &zfar); !s) return s;
  if (!(yfov > 0.0)) return fail(ErrorCode::kOutOfRange, w + ".yfov", number_text(yfov) + " must be > 0 (radians)");
  if (yfov >= 3.14159265358979323846)
    report->warn(w + ".yfov", number_text(yfov) + " radians is not below pi (it should be: the projection is degenerate)");
  if (!(znear > 0.0)) return fail(ErrorCode::kOutOfRange, w + ".znear", number_text(znear) + " must be > 0");
  if (!std::isnan(aspect) && !(aspect > 0.0))
    return fail(ErrorCode::kOutOfRange, w + ".aspectRatio", number_text(aspect) + " must be > 0 (or absent: the viewport's)");
  if (!std::isnan(zfar) && !(zfar > 0.0 && zfar > znear))
    return fail(ErrorCode::kOutOfRange, w + ".zfar",
                number_text(zfar) + " must be > 0 and greater than znear " + number_text(znear) + " (or absent: infinite)");
  return Status();
}

// orthographic (3.10.3): xmag and ymag non-zero (SHOULD NOT be negative: a warning), znear >= 0,
// zfar > 0 and > znear; all four required.
Status check_orthographic(const json& o, const std::string& w, ImportReport* report) {
  double xmag, ymag, znear, zfar;
  if (Status s = camera_number(o, "xmag", w, true, &xmag); !s) return s;
  if (Status s = camera_number(o, "ymag", w, true, &ymag); !s) return s;
  if (Status s = camera_number(o, "zfar", w, true, &zfar); !s) return s;
  if (Status s = camera_number(o, "znear", w, true, &znear); !s) return s;
  for (const auto& [key, v] : {std::pair<const char*, double>{"xmag", xmag}, {"ymag", ymag}}) {
    if (v == 0.0) return fail(ErrorCode::kOutOfRange, w + "." + key, "must not be zero");
    if (v < 0.0) report->warn(w + "." + key, number_text(v) + " is negative (it should not be: the image is mirrored)");
  }
  if (!(znear >= 0.0)) return fail(ErrorCode::kOutOfRange, w + ".znear", number_text(znear) + " must be >= 0");
  if (!(zfar > 0.0 && zfar > znear))
    return fail(ErrorCode::kOutOfRange, w + ".zfar",
                number_text(zfar) + " must be > 0 and greater than znear " + number_text(znear));
  return Status();
}

// Every camera: a type, perspective or orthographic, with exactly that projection object.
Status check_cameras(const json& doc, ImportReport* report) {
  const auto it = doc.find("cameras");
  if (it == doc.end()) return Status();
  if (!it->is_array()) return fail(ErrorCode::kWrongType, "cameras", "expected an array");
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& c = (*it)[i];
    const std::string w = idx("cameras", i);
    if (!c.is_object()) return fail(ErrorCode::kWrongType, w, "expected an object");
    const auto type = c.find("type");
    if (type == c.end()) return fail(ErrorCode::kMissingField, w + ".type", "missing");
    if (!type->is_string()) return fail(ErrorCode::kWrongType, w + ".type", "expected a string");
    const std::string t = type->get<std::string>();
    if (t != "perspective" && t != "orthographic")
      return fail(ErrorCode::kUnknownValue, w + ".type", "'" + t + "' is not perspective or orthographic");
    const char* other = t == "perspective" ? "orthographic" : "perspective";
    if (c.contains(other))
      return fail(ErrorCode::kWrongType, w + "." + other, "a camera of type " + t + " must not define " + other);
    const auto projection = c.find(t);
    if (projection == c.end()) return fail(ErrorCode::kMissingField, w + "." + t, "missing (the camera's type is " + t + ")");
    if (!projection->is_object()) return fail(ErrorCode::kWrongType, w + "." + t, "expected an object");
    const Status s = t == "perspective" ? check_perspective(*projection, w + "." + t, report)
                                        : check_orthographic(*projection, w + "." + t, report);
    if (!s) return s;
  }
  return Status();
}

// ----- animation names ---------------------------------------------------------------------------

// Names need not be unique (3.11), so a repeated name is a warning (find_animation then picks
// none by that name).
Status check_animation_names(const json& doc, ImportReport* report) {
  const auto it = doc.find("animations");
  if (it == doc.end() || !it->is_array()) return Status();
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& a = (*it)[i];
    if (!a.is_object() || !a.contains("name")) continue;
    if (!a["name"].is_string()) return fail(ErrorCode::kWrongType, idx("animations", i) + ".name", "expected a string");
    const std::string& name = a["name"].get_ref<const std::string&>();
    if (name.empty()) continue;
    const auto [at, inserted] = first.emplace(name, i);
    if (!inserted)
      report->warn(idx("animations", i) + ".name",
                   "'" + name + "' is also the name of " + idx("animations", at->second) +
                       " (names need not be unique; choosing one by this name is ambiguous: use its index)");
  }
  return Status();
}

}  // namespace

Status validate_structure(const json& doc, ImportReport* report) {
  if (Status s = check_asset(doc, report); !s) return s;
  std::vector<std::int64_t> parent;
  if (Status s = check_node_tree(doc, &parent); !s) return s;
  if (Status s = check_scenes(doc, parent); !s) return s;
  if (Status s = check_accessor_bounds(doc); !s) return s;
  if (Status s = check_cameras(doc, report); !s) return s;
  return check_animation_names(doc, report);
}

}  // namespace pathrail::gltf_loader
