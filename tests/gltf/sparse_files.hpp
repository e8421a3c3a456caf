// Hand-made glTF files with sparse accessors (glTF 2.0 3.6.2.3), built here byte by byte: a
// buffer of tightly packed blocks, one bufferView each, embedded as a base64 data: URI.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bad_gltf_template.hpp"

namespace gltf_sparse {

using nlohmann::json;

/// Little-endian bytes of `v` (the machines these tests run on are little-endian, as glTF is).
template <class T>
std::string bytes_of(const std::vector<T>& v) {
  std::string out(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(&out[0], v.data(), out.size());
  return out;
}

/// A buffer of blocks, each starting on a 4-byte boundary with its own bufferView.
struct Buffer {
  std::string bytes;
  json views = json::array();

  /// Appends `data` as a new bufferView; returns its index.
  int view(const std::string& data) {
    while (bytes.size() % 4 != 0) bytes.push_back('\0');
    views.push_back({{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", data.size()}});
    bytes += data;
    return static_cast<int>(views.size()) - 1;
  }
  json buffers() const {
    return json::array({{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + gltf_bad::b64(bytes)}}});
  }
};

/// The base translations of sparse_doc: element e is (e, 2e, -e).
inline std::vector<float> base_translations(int count) {
  std::vector<float> v;
  for (int e = 0; e < count; ++e) v.insert(v.end(), {float(e), float(2 * e), float(-e)});
  return v;
}

/// The bytes of sparse indices of componentType 5121, 5123 or 5125.
inline std::string index_bytes(const std::vector<std::uint32_t>& indices, int component_type) {
  if (component_type == 5121) return bytes_of(std::vector<std::uint8_t>(indices.begin(), indices.end()));
  if (component_type == 5123) return bytes_of(std::vector<std::uint16_t>(indices.begin(), indices.end()));
  return bytes_of(indices);
}

/// One node (0) whose translation is animated LINEAR over 5 keys at t = 0, 1, 2, 3, 4 (accessor 0),
/// through accessor 1: 5 VEC3 floats, base (e, 2e, -e) from bufferView 1 (none when !with_base:
/// zeros), with the sparse substitutions `indices` (componentType `index_type`, bufferView 2) and
/// `values` (VEC3 floats, bufferView 3).
inline json sparse_doc(const std::vector<std::uint32_t>& indices = {1, 3}, int index_type = 5123,
                       const std::vector<float>& values = {10, 11, 12, 30, 31, 32}, bool with_base = true) {
  Buffer b;
  b.view(bytes_of(std::vector<float>{0, 1, 2, 3, 4}));
  b.view(bytes_of(base_translations(5)));
  b.view(index_bytes(indices, index_type));
  b.view(bytes_of(values));
  json output = {{"componentType", 5126},
                 {"count", 5},
                 {"type", "VEC3"},
                 {"sparse",
                  {{"count", indices.size()},
                   {"indices", {{"bufferView", 2}, {"componentType", index_type}}},
                   {"values", {{"bufferView", 3}}}}}};
  if (with_base) output["bufferView"] = 1;
  return {{"asset", {{"version", "2.0"}}},
          {"buffers", b.buffers()},
          {"bufferViews", b.views},
          {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 5}, {"type", "SCALAR"},
                                      {"min", {0.0}}, {"max", {4.0}}},
                                     output})},
          {"nodes", json::array({{{"name", "moved"}}})},
          {"animations", json::array({{{"samplers", json::array({{{"input", 0}, {"output", 1}, {"interpolation", "LINEAR"}}})},
                                       {"channels", json::array({{{"sampler", 0},
                                                                  {"target", {{"node", 0}, {"path", "translation"}}}}})}}})}};
}

}  // namespace gltf_sparse
