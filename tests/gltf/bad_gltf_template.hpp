// The bad-input template shared by the glTF bad-input suites: a small valid asset with an embedded
// buffer, which each case breaks in one place.
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gltf_bad {

using nlohmann::json;

inline std::string b64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {t[(v >> 18) & 63], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += {t[(v >> 18) & 63], t[(v >> 12) & 63], i + 1 < bytes.size() ? t[(v >> 6) & 63] : '=', '='};
  }
  return out;
}

inline void put(std::string* bin, const std::vector<float>& v) {
  const std::size_t at = bin->size();
  bin->resize(at + v.size() * 4);
  std::memcpy(&(*bin)[at], v.data(), v.size() * 4);
}

// A small valid asset: node 0 animated (translation LINEAR, rotation LINEAR), node 1 with a mesh
// without morph targets, node 2 plain. Accessors: 0 times, 1 translations (3 VEC3), 2 rotations
// (3 VEC4), 3 cubic translations (9 VEC3), 4 a times accessor of 1 key.
inline json base(std::vector<float> times = {0.0f, 1.0f, 2.0f}, std::vector<float> translations = {0, 0, 0, 1, 0, 0, 2, 1, 0},
          std::vector<float> rotations = {0, 0, 0, 1, 0, 0.70710677f, 0, 0.70710677f, 0, 1, 0, 0}) {
  std::string bin;
  put(&bin, times);         // 0..12
  put(&bin, translations);  // 12..48
  put(&bin, rotations);     // 48..96
  std::vector<float> cubic(27, 0.0f);
  put(&bin, cubic);         // 96..204
  put(&bin, {0.5f});        // 204..208
  json j = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + b64(bin)}}})},
      {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 12}},
                                   {{"buffer", 0}, {"byteOffset", 12}, {"byteLength", 36}},
                                   {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
                                   {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 108}},
                                   {{"buffer", 0}, {"byteOffset", 204}, {"byteLength", 4}}})},
      {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "SCALAR"},
                                  {"min", {times.front()}}, {"max", {times.back()}}},
                                 {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                 {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}},
                                 {{"bufferView", 3}, {"componentType", 5126}, {"count", 9}, {"type", "VEC3"}},
                                 {{"bufferView", 4}, {"componentType", 5126}, {"count", 1}, {"type", "SCALAR"},
                                  {"min", {0.5}}, {"max", {0.5}}}})},
      {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 1}}}}})}}})},
      {"nodes", json::array({{{"name", "a"}}, {{"name", "b"}, {"mesh", 0}}, {{"name", "c"}}})},
      {"animations", json::array({{{"samplers", json::array({{{"input", 0}, {"output", 1}, {"interpolation", "LINEAR"}},
                                                             {{"input", 0}, {"output", 2}, {"interpolation", "LINEAR"}}})},
                                   {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                                                             {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}})}}})}};
  return j;
}

}  // namespace gltf_bad
