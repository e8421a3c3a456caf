// What the player suites share: the Khronos sample files of tests/data/gltf, hand-made documents
// (the bad-input template with a camera pointer channel and morph weights, a sparse one), a
// synthetic file of many nodes of which some are animated, and bit-for-bit comparisons of poses
// and player frames.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "bad_gltf_template.hpp"
#include "pathrail/gltf.hpp"
#include "sparse_files.hpp"

namespace gltf_player_test {

using nlohmann::json;
using namespace pathrail;

inline const std::string& data_dir() {
  static const std::string dir = std::string(PATHRAIL_TEST_DATA) + "/gltf/";
  return dir;
}

/// Every sample file of tests/data/gltf, one per container (all animated but Cameras).
inline const std::vector<std::string>& sample_files() {
  static const std::vector<std::string> files = {
      "InterpolationTest/glTF-Binary/InterpolationTest.glb", "InterpolationTest/glTF/InterpolationTest.gltf",
      "AnimatedTriangle/glTF-Embedded/AnimatedTriangle.gltf", "BoxAnimated/glTF-Binary/BoxAnimated.glb",
      "SimpleSkin/glTF-Embedded/SimpleSkin.gltf",           "RiggedSimple/glTF-Binary/RiggedSimple.glb",
      "SimpleMorph/glTF-Embedded/SimpleMorph.gltf",         "AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb",
      "AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf", "Cameras/glTF-Embedded/Cameras.gltf"};
  return files;
}

/// The bad-input template (node 0: translation and rotation) plus a camera whose yfov and aspect
/// ratio are animated through KHR_animation_pointer, a scale channel (STEP) on node 2, and node 1
/// given a mesh with two morph targets whose weights are animated CUBICSPLINE. Every kind of
/// target, interpolation and rest value in one small file.
inline json mixed_doc() {
  json j = gltf_bad::base();
  std::string bin;
  gltf_bad::put(&bin, {0, 1, 2, 3, 4, 5, 6, 7, 8});  // 3 keys x (a, v, b), two weights each: 18 numbers
  gltf_bad::put(&bin, {0, 0, 1, 0.5f, 0, 0, 0, 0, 0.25f, 1, 0, 0, 0, 0, 0, 0.75f, 0, 0});
  gltf_bad::put(&bin, {1, 1, 1, 2, 2, 2, 0.5f, 3, 1});  // scales
  j["buffers"].push_back({{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + gltf_bad::b64(bin)}});
  j["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 36}, {"byteLength", 72}});  // view 5: weights
  j["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 108}, {"byteLength", 36}});  // view 6: scales
  j["accessors"].push_back({{"bufferView", 5}, {"componentType", 5126}, {"count", 18}, {"type", "SCALAR"}});  // 5
  j["accessors"].push_back({{"bufferView", 6}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});     // 6
  j["accessors"].push_back({{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "SCALAR"}});   // 7: yfov
  j["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", 1}}, {{"POSITION", 1}}});
  j["meshes"][0]["weights"] = {0.125, 0.5};
  j["nodes"][2]["translation"] = {4, 5, 6};
  j["nodes"][2]["rotation"] = {0, 0, 0.6, 0.8};
  j["nodes"][2]["camera"] = 0;
  j["cameras"] = json::array({{{"name", "lens"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"aspectRatio", 1.5}}}}});
  auto& anim = j["animations"][0];
  anim["samplers"].push_back({{"input", 0}, {"output", 5}, {"interpolation", "CUBICSPLINE"}});  // 2
  anim["samplers"].push_back({{"input", 0}, {"output", 6}, {"interpolation", "STEP"}});         // 3
  anim["samplers"].push_back({{"input", 0}, {"output", 7}});                                    // 4
  anim["channels"].push_back({{"sampler", 2}, {"target", {{"node", 1}, {"path", "weights"}}}});
  anim["channels"].push_back({{"sampler", 3}, {"target", {{"node", 2}, {"path", "scale"}}}});
  const auto pointer = [](int sampler, const std::string& p) {
    return json{{"sampler", sampler},
                {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", p}}}}}}}};
  };
  anim["channels"].push_back(pointer(4, "/cameras/0/perspective/yfov"));
  anim["channels"].push_back(pointer(4, "/cameras/0/perspective/aspectRatio"));
  return j;
}

/// A synthetic file of `node_count` nodes; `animated` of them (spread evenly over the node
/// indices) have translation (LINEAR), rotation (LINEAR) and scale (STEP) channels with `keys` keys
/// over 0 .. 10 s. Each animated node has its own three samplers when `shared` is false; when it is
/// true every node's channels use the same three samplers (a small file for many animated nodes).
inline std::string synthetic_gltf(std::size_t node_count, std::size_t animated, std::size_t keys = 32, bool shared = false) {
  const std::size_t sets = shared ? 1 : animated;
  std::string bin;
  json views = json::array(), accessors = json::array(), samplers = json::array(), channels = json::array();
  const auto add = [&](const std::vector<float>& v, std::size_t count, const char* type, bool minmax) {
    views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", v.size() * 4}});
    gltf_bad::put(&bin, v);
    json a = {{"bufferView", views.size() - 1}, {"componentType", 5126}, {"count", count}, {"type", type}};
    if (minmax) {
      a["min"] = {v.front()};
      a["max"] = {v.back()};
    }
    accessors.push_back(a);
    return accessors.size() - 1;
  };
  std::vector<float> times;
  for (std::size_t k = 0; k < keys; ++k) times.push_back(10.0f * float(k) / float(keys - 1));
  const std::size_t input = add(times, keys, "SCALAR", true);
  for (std::size_t s = 0; s < sets; ++s) {
    std::vector<float> t, r, sc;
    for (std::size_t k = 0; k < keys; ++k) {
      const float a = 0.37f * float(k) + 0.01f * float(s);
      t.insert(t.end(), {std::sin(a) * 3.0f, float(k) * 0.5f, std::cos(a) + float(s)});
      const float h = 0.5f * a;
      r.insert(r.end(), {0.0f, std::sin(h), 0.0f, std::cos(h)});
      sc.insert(sc.end(), {1.0f + 0.01f * float(k), 1.0f, 2.0f});
    }
    const std::size_t ot = add(t, keys, "VEC3", false), orr = add(r, keys, "VEC4", false), os = add(sc, keys, "VEC3", false);
    samplers.push_back({{"input", input}, {"output", ot}, {"interpolation", "LINEAR"}});
    samplers.push_back({{"input", input}, {"output", orr}, {"interpolation", "LINEAR"}});
    samplers.push_back({{"input", input}, {"output", os}, {"interpolation", "STEP"}});
  }
  json nodes = json::array();
  for (std::size_t n = 0; n < node_count; ++n) nodes.push_back({{"translation", {double(n), 0.0, 1.0}}});
  const std::size_t stride = animated ? node_count / animated : 1;
  for (std::size_t i = 0; i < animated; ++i) {
    const std::size_t node = i * stride + stride / 2, s = shared ? 0 : i;
    channels.push_back({{"sampler", 3 * s}, {"target", {{"node", node}, {"path", "translation"}}}});
    channels.push_back({{"sampler", 3 * s + 1}, {"target", {{"node", node}, {"path", "rotation"}}}});
    channels.push_back({{"sampler", 3 * s + 2}, {"target", {{"node", node}, {"path", "scale"}}}});
  }
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + gltf_bad::b64(bin)}}})},
      {"bufferViews", views},
      {"accessors", accessors},
      {"nodes", nodes},
      {"animations", json::array({{{"name", "many"}, {"samplers", samplers}, {"channels", channels}}})}};
  return doc.dump();
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(const glm::dvec3& a, const glm::dvec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
inline bool same_bits(const Transform& a, const Transform& b) {
  return same_bits(a.position, b.position) && same_bits(a.scale, b.scale) && same_bits(a.rotation.x, b.rotation.x) &&
         same_bits(a.rotation.y, b.rotation.y) && same_bits(a.rotation.z, b.rotation.z) && same_bits(a.rotation.w, b.rotation.w);
}
inline bool same_bits(const GltfCamera& a, const GltfCamera& b) {
  return a.perspective == b.perspective && same_bits(a.yfov, b.yfov) && same_bits(a.aspect_ratio, b.aspect_ratio) &&
         same_bits(a.xmag, b.xmag) && same_bits(a.ymag, b.ymag) && same_bits(a.znear, b.znear) && same_bits(a.zfar, b.zfar);
}
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

/// Two poses equal bit for bit (nodes, transforms, weights, cameras and their names, in order).
inline void check_same_pose(const GltfAnimationPose& a, const GltfAnimationPose& b) {
  REQUIRE(a.nodes.size() == b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    CAPTURE(i);
    CHECK(a.nodes[i].node == b.nodes[i].node);
    CHECK(same_bits(a.nodes[i].transform, b.nodes[i].transform));
    CHECK(same_bits(a.nodes[i].weights, b.nodes[i].weights));
  }
  REQUIRE(a.cameras.size() == b.cameras.size());
  for (std::size_t i = 0; i < a.cameras.size(); ++i) {
    CHECK(a.cameras[i].camera == b.cameras[i].camera);
    CHECK(a.cameras[i].values.name == b.cameras[i].values.name);
    CHECK(same_bits(a.cameras[i].values, b.cameras[i].values));
  }
}

/// A player frame holds `pose` bit for bit, slot by slot.
inline void check_frame_is_pose(const GltfAnimationPlayer& player, const GltfPlayerFrame& frame, const GltfAnimationPose& pose) {
  REQUIRE(player.node_count() == pose.nodes.size());
  REQUIRE(frame.transforms.size() == pose.nodes.size());
  for (std::size_t s = 0; s < player.node_count(); ++s) {
    CAPTURE(s);
    CHECK(player.node(s) == pose.nodes[s].node);
    CHECK(same_bits(frame.transforms[s], pose.nodes[s].transform));
    const auto first = frame.weights.begin() + static_cast<long>(player.weight_offset(s));
    CHECK(same_bits(std::vector<double>(first, first + static_cast<long>(player.weight_count(s))), pose.nodes[s].weights));
  }
  REQUIRE(player.camera_count() == pose.cameras.size());
  for (std::size_t c = 0; c < player.camera_count(); ++c) {
    CHECK(player.camera(c) == pose.cameras[c].camera);
    CHECK(same_bits(frame.cameras[c], pose.cameras[c].values));
  }
}

/// Times probing an animation of `duration` s: before, at and after its ends, a regular grid, odd
/// fractions between, every key time of every sampler, and NaN / infinities.
inline std::vector<double> probe_times(const GltfAnimation& anim) {
  std::vector<double> t = {-1.0, 0.0, -0.0, anim.duration, anim.duration + 1.0, std::nan(""), INFINITY, -INFINITY};
  for (int i = 0; i <= 200; ++i) t.push_back(anim.duration * i / 200.0);
  for (int i = 0; i < 97; ++i) t.push_back(anim.duration * (i + 0.318) / 97.0);
  for (const GltfSampler& s : anim.samplers)
    for (double k : s.times) t.push_back(k);
  return t;
}

}  // namespace gltf_player_test
