// Private to pathrail::json's reader: JSON pointers, typed access to DOM values (json_values.cpp)
// and the Reader that maps the DOM to RawPath / RawRail, one file per part of the format
// (json_read_path.cpp, json_read_rail.cpp, json_read_file.cpp).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "pathrail/json.hpp"

namespace pathrail::json_reader {

using Json = nlohmann::ordered_json;

// ----- JSON pointers (RFC 6901) ------------------------------------------------------------------

/// `pointer` + "/" + the key escaped ("~" -> "~0", "/" -> "~1").
std::string child(const std::string& pointer, const std::string& key);
std::string child(const std::string& pointer, const char* key);
std::string child(const std::string& pointer, std::size_t index);

/// Prefixes a location relative to an object ("points/7") with that object's pointer ("/paths/2").
Status nest(const Status& s, const std::string& pointer);

/// The pre-pass's dialect: JSON pointers, and the rail format's messages.
std::string pointer_member(const std::string& parent, const std::string& key);
std::string pointer_element(const std::string& parent, std::size_t index);
std::string too_deep_message(int max_depth);
std::string duplicate_key_message(const std::string& key);

// ----- typed access (every type checked before any get<>) ----------------------------------------

Status wrong_type(const std::string& pointer, const std::string& expected, const Json& got);
const Json* find_field(const Json& object, const char* key);
Status missing(const std::string& object_pointer, const char* key);
Status unknown_value(const std::string& pointer, const char* what, const std::string& value, const char* allowed);

Status get_number(const Json& v, const std::string& pointer, double* out);
Status get_string(const Json& v, const std::string& pointer, std::string* out);
Status get_bool(const Json& v, const std::string& pointer, bool* out);
/// A non-empty string.
Status get_name(const Json& v, const std::string& pointer, std::string* out);
/// An array of exactly n numbers.
Status get_numbers(const Json& v, const std::string& pointer, std::size_t n, double* out);
Status get_vec3(const Json& v, const std::string& pointer, glm::dvec3* out);
/// A point [x, y, z] or [x, y] (z = 0). *dimensions is 0 when not yet known (the first point
/// decides), else 2 or 3 and the point must have that many numbers.
Status get_point(const Json& v, const std::string& pointer, int* dimensions, glm::dvec3* out);

// ----- the mapping -------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const JsonReadOptions& options) : options_(options) {}

  /// Unknown fields (when not strict), in file order.
  ImportReport report;

  /// The whole document: version, paths, rails, then the rails checked against their paths.
  Status read_file(const Json& root, RailFile* out);

 private:
  // json_read_file.cpp: the top level.
  Status read_paths(const Json& paths, RailFile* out, std::unordered_map<std::string, std::size_t>* index);
  Status read_rails(const Json& rails, RailFile* out, std::unordered_map<std::string, std::size_t>* index);
  Status check_rails(const RailFile& file, const std::unordered_map<std::string, std::size_t>& path_index,
                     const std::unordered_map<std::string, std::size_t>& rail_index);

  // json_read_path.cpp: shared list readers and paths.
  Status check_array(const Json& v, const std::string& pointer, std::size_t limit, const char* what);
  /// Fields not in `known` are warnings ("POINTER: unknown field"), or errors in strict mode.
  Status unknown_fields(const Json& object, const std::string& pointer, std::initializer_list<const char*> known);
  Status expect_object(const Json& v, const std::string& pointer);
  /// A list of points (or tangents) of the given dimension (0: decided by the first element).
  Status read_points(const Json& v, const std::string& pointer, int* dimensions, std::vector<glm::dvec3>* out);
  Status read_number_list(const Json& v, const std::string& pointer, std::vector<double>* out);
  /// [[a, b], ...]
  Status read_pairs(const Json& v, const std::string& pointer, std::vector<std::pair<double, double>>* out);
  Status read_path(const Json& v, const std::string& pointer, RawPath* path);
  Status read_path_kind_fields(const Json& v, const std::string& pointer, RawPath* path);
  Status read_hermite_tangents(const Json& v, const std::string& pointer, RawPath* path);

  // json_read_rail.cpp: rails.
  Status read_ease(const Json& v, const std::string& pointer, Ease* ease);
  Status read_timing(const Json& v, const std::string& pointer, RailTiming* timing);
  Status read_timing_mode_fields(const Json& v, const std::string& pointer, RailTiming* timing);
  Status read_profile_timing(const Json& v, const std::string& pointer, RailTiming* timing);
  Status read_follow_timing(const Json& v, const std::string& pointer, RailTiming* timing);
  Status read_orientation(const Json& v, const std::string& pointer, RailOrientation* o);
  Status read_look_at(const Json& v, const std::string& pointer, RailOrientation* o);
  Status read_orientation_keys(const Json& v, const std::string& pointer, RailOrientation* o);
  /// Roll, scale or yfov keys: [distance, value] pairs and (version 2) objects placed by `key` or
  /// `ratio`; *anchors is set only when some key is an object (else left empty, as version 1 reads).
  template <typename Value>
  Status read_keys(const Json& v, const std::string& pointer, std::vector<std::pair<double, Value>>* out,
                   std::vector<KeyAnchor>* anchors);
  template <typename Value>
  Status read_object_key(const Json& key, const std::string& pointer, std::pair<double, Value>* out, KeyAnchor* anchor);
  Status read_key_anchor(const Json& key, const std::string& pointer, KeyAnchor* anchor);
  /// A knot index: an integer >= 0, at most max_points_per_path.
  Status read_knot_index(const Json& v, const std::string& pointer, std::size_t* out);
  Status read_camera(const Json& v, const std::string& pointer, RailCamera* camera);
  Status read_markers(const Json& v, const std::string& pointer, std::vector<RailMarker>* out);
  Status read_marker(const Json& m, const std::string& item, RailMarker* marker);
  Status read_rail(const Json& v, const std::string& pointer, RawRail* rail);
  Status read_channels(const Json& v, const std::string& pointer, RailChannels* out);
  Status read_channel(const Json& v, const std::string& pointer, std::size_t components, TimeChannel* out);

  const JsonReadOptions& options_;
  /// The file's format version ("pathrail"), read first: version-2 syntax is refused in a version-1 file.
  int version_ = 1;
};

}  // namespace pathrail::json_reader
