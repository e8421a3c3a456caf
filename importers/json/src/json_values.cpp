// JSON pointers and typed access to DOM values for the rail-file reader (json_reader.hpp).
#include <cmath>
#include <cstddef>
#include <string>

#include "json_reader.hpp"

namespace pathrail::json_reader {

// ----- JSON pointers (RFC 6901) ------------------------------------------------------------------

namespace {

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

}  // namespace

std::string child(const std::string& pointer, const std::string& key) { return pointer + "/" + escape_token(key); }
std::string child(const std::string& pointer, const char* key) { return child(pointer, std::string(key)); }
std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

Status nest(const Status& s, const std::string& pointer) {
  if (s.ok()) return s;
  const std::string& loc = s.location();
  if (loc.empty()) return Status(s.code(), pointer, s.message());
  if (loc.front() == '/') return Status(s.code(), pointer + loc, s.message());
  return Status(s.code(), pointer + "/" + loc, s.message());
}

std::string pointer_member(const std::string& parent, const std::string& key) { return child(parent, key); }
std::string pointer_element(const std::string& parent, std::size_t index) { return child(parent, index); }

std::string too_deep_message(int max_depth) {
  return "nesting deeper than the limit of " + std::to_string(max_depth) + " arrays and objects";
}

std::string duplicate_key_message(const std::string& key) {
  return "duplicate key \"" + key + "\" (JSON keeps only one; say it once)";
}

// ----- typed access ------------------------------------------------------------------------------

namespace {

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

}  // namespace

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

Status unknown_value(const std::string& pointer, const char* what, const std::string& value, const char* allowed) {
  return Status(ErrorCode::kUnknownValue, pointer,
                std::string("unknown ") + what + " \"" + value + "\" (expected " + allowed + ")");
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

}  // namespace pathrail::json_reader
