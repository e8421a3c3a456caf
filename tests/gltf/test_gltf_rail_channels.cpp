// glTF nodes as rails with time-keyed channels: every animated node of every Khronos sample file
// converts to a rail that samples as the spec sampler does (sample_gltf_animation, itself checked
// against the independent oracle in test_gltf_import.cpp) at every time; rest rotation and scale
// where the animation does not drive them; animated camera properties; and rails with channels
// exported to glTF and read back unchanged.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "oracle.hpp"
#include "pathrail/gltf.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

const std::string kData = std::string(PATHRAIL_TEST_DATA) + "/gltf/";

GltfDocument load(const std::string& rel) {
  Result<GltfDocument> doc = read_gltf_file(kData + rel);
  INFO(rel, ": ", doc.status().to_string());
  REQUIRE(doc.ok());
  return std::move(doc).value();
}

glm::dquat unit(const glm::dquat& q) { return glm::normalize(q); }

// Largest |component| difference of two rotations, up to sign.
double rotation_difference(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat c = glm::dot(a, b) < 0.0 ? -b : b;
  return std::max({std::fabs(a.x - c.x), std::fabs(a.y - c.y), std::fabs(a.z - c.z), std::fabs(a.w - c.w)});
}

double vec_difference(const glm::dvec3& a, const glm::dvec3& b) {
  return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}

// Every key time of the animation's channels on `node`, probed before, on, between and after.
std::vector<double> probe_times_of(const GltfDocument& doc, std::size_t a, int node) {
  std::vector<double> keys;
  const GltfAnimation& anim = doc.animations[a];
  const int camera = doc.nodes[static_cast<std::size_t>(node)].camera;
  for (const GltfChannel& ch : anim.channels)
    if (ch.node == node || (camera >= 0 && ch.camera == camera))
      for (double t : anim.samplers[ch.sampler].times) keys.push_back(t);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return oracle::probe_times(keys);
}

// The node's pose per the spec sampler vs the rail converted from it, at every probe time.
void check_node(const GltfDocument& doc, std::size_t a, int node, const std::string& label) {
  Result<GltfRail> converted = gltf_node_to_rail(doc, a, node);
  INFO(label, " animation ", a, " node ", node, ": ", converted.status().to_string());
  REQUIRE(converted.ok());
  Result<BakedRail> rail = build_rail(converted->rail, converted->path);
  INFO(rail.status().to_string());
  REQUIRE(rail.ok());
  for (double t : probe_times_of(doc, a, node)) {
    const GltfAnimationPose pose = sample_gltf_animation(doc, a, t);
    // A node the animation does not move (a camera that only zooms) stands at its rest values.
    GltfNodePose rest;
    rest.node = node;
    rest.transform = doc.nodes[static_cast<std::size_t>(node)].rest;
    const GltfNodePose* want = &rest;
    for (const GltfNodePose& p : pose.nodes)
      if (p.node == node) want = &p;
    const RailSample got = rail->sample(t);
    INFO("t=", t);
    const double scale = std::max(1.0, glm::length(want->transform.position));
    CHECK(vec_difference(got.transform.position, want->transform.position) <= 1e-12 * scale);
    CHECK(rotation_difference(got.transform.rotation, unit(want->transform.rotation)) <= 1e-12);
    CHECK(vec_difference(got.transform.scale, want->transform.scale) <= 1e-12 * std::max(1.0, glm::length(want->transform.scale)));
    for (const GltfCameraPose& c : pose.cameras) {
      if (c.camera != doc.nodes[static_cast<std::size_t>(node)].camera) continue;
      CHECK(std::fabs(got.yfov - c.values.yfov) <= 1e-12);
      CHECK(std::fabs(got.znear - c.values.znear) <= 1e-12 * std::max(1.0, c.values.znear));
      if (c.values.zfar > 0.0) CHECK(std::fabs(got.zfar - c.values.zfar) <= 1e-12 * std::max(1.0, c.values.zfar));
    }
  }
}

// The nodes an animation drives (translation, rotation, scale; weights alone are not a rail's).
std::set<int> animated_nodes(const GltfAnimation& anim) {
  std::set<int> nodes;
  for (const GltfChannel& ch : anim.channels)
    if (ch.node >= 0 && ch.path != GltfTargetPath::kWeights) nodes.insert(ch.node);
  return nodes;
}

}  // namespace

TEST_CASE("every animated node of the Khronos samples converts to a rail that samples as the spec sampler") {
  const std::vector<std::string> files = {
      "InterpolationTest/glTF-Binary/InterpolationTest.glb", "AnimatedTriangle/glTF-Embedded/AnimatedTriangle.gltf",
      "BoxAnimated/glTF-Binary/BoxAnimated.glb",            "SimpleSkin/glTF-Embedded/SimpleSkin.gltf",
      "RiggedSimple/glTF-Binary/RiggedSimple.glb",          "AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf"};
  std::size_t nodes_checked = 0;
  for (const std::string& rel : files) {
    const GltfDocument doc = load(rel);
    for (std::size_t a = 0; a < doc.animations.size(); ++a)
      for (int node : animated_nodes(doc.animations[a])) {
        check_node(doc, a, node, rel);
        ++nodes_checked;
      }
  }
  CHECK(nodes_checked >= 14);
}

TEST_CASE("a node whose animation drives only its translation keeps its rest rotation and scale") {
  GltfDocument doc = load("InterpolationTest/glTF-Binary/InterpolationTest.glb");
  // Animation 8 drives node 10's translation only (LINEAR). Its rest rotation is the identity; give
  // it a rest rotation and scale of its own too, which the rail must show at every time.
  REQUIRE(animated_nodes(doc.animations[8]) == std::set<int>{10});
  for (const glm::dquat& rest : {glm::dquat(1, 0, 0, 0), glm::normalize(glm::dquat(0.8, 0.1, -0.5, 0.3))}) {
    GltfNode& n = doc.nodes[10];
    n.rest.rotation = rest;
    n.rest.scale = rest.w == 1.0 ? glm::dvec3(1.0) : glm::dvec3(2.0, 0.5, 3.0);
    Result<GltfRail> converted = gltf_node_to_rail(doc, 8, 10);
    REQUIRE(converted.ok());
    Result<BakedRail> rail = build_rail(converted->rail, converted->path);
    REQUIRE(rail.ok());
    for (double t : {0.0, 0.3, 1.0, 2.5, 100.0}) {
      const RailSample s = rail->sample(t);
      CHECK(rotation_difference(s.transform.rotation, rest) == 0.0);
      CHECK(s.transform.scale == n.rest.scale);
    }
  }
  check_node(doc, 8, 10, "InterpolationTest with a rest rotation");
}

namespace {

// A document made in memory: node 0 a perspective camera that moves (LINEAR translation) while its
// yfov (CUBICSPLINE), znear (STEP) and zfar (LINEAR) are animated through KHR_animation_pointer;
// node 1 a camera that stands still and only zooms (one yfov channel, keys from t = 0.5).
GltfDocument animated_cameras() {
  GltfDocument doc;
  GltfCamera cam;
  cam.yfov = 0.7;
  cam.znear = 0.05;
  cam.zfar = 500.0;
  doc.cameras = {cam, cam};
  GltfNode moving, still;
  moving.name = "moving";
  moving.camera = 0;
  still.name = "still";
  still.camera = 1;
  still.rest.position = glm::dvec3(3, 4, 5);
  still.rest.rotation = glm::normalize(glm::dquat(0.9, 0.0, 0.4, 0.0));
  doc.nodes = {moving, still};
  GltfAnimation anim;
  auto sampler = [&](GltfInterpolation i, std::vector<double> times, std::vector<double> values, std::size_t c) {
    GltfSampler s;
    s.interpolation = i;
    s.times = std::move(times);
    s.values = std::move(values);
    s.components = c;
    anim.samplers.push_back(s);
    return anim.samplers.size() - 1;
  };
  auto channel = [&](std::size_t sampler_index, GltfTargetPath path, int node, int camera, GltfCameraProperty p) {
    GltfChannel ch;
    ch.sampler = sampler_index;
    ch.path = path;
    ch.node = node;
    ch.camera = camera;
    ch.property = p;
    anim.channels.push_back(ch);
  };
  channel(sampler(GltfInterpolation::kLinear, {0, 1, 2}, {0, 0, 0, 1, 0, 0, 1, 2, 0}, 3), GltfTargetPath::kTranslation, 0,
          -1, GltfCameraProperty::kYfov);
  // yfov: in-tangent, value, out-tangent per key.
  channel(sampler(GltfInterpolation::kCubicSpline, {0, 0.75, 2}, {0, 0.6, 0.4, -0.2, 0.9, 0.1, 0.3, 0.5, 0}, 1),
          GltfTargetPath::kCameraProperty, -1, 0, GltfCameraProperty::kYfov);
  channel(sampler(GltfInterpolation::kStep, {0, 1.5}, {0.05, 0.2}, 1), GltfTargetPath::kCameraProperty, -1, 0,
          GltfCameraProperty::kPerspectiveZnear);
  channel(sampler(GltfInterpolation::kLinear, {0.25, 1.75}, {500, 800}, 1), GltfTargetPath::kCameraProperty, -1, 0,
          GltfCameraProperty::kPerspectiveZfar);
  channel(sampler(GltfInterpolation::kLinear, {0.5, 3.0}, {0.4, 1.2}, 1), GltfTargetPath::kCameraProperty, -1, 1,
          GltfCameraProperty::kYfov);
  anim.duration = 3.0;
  doc.animations = {anim};
  return doc;
}

}  // namespace

TEST_CASE("animated yfov, znear and zfar carry into the rail, also on a camera that only zooms") {
  const GltfDocument doc = animated_cameras();
  check_node(doc, 0, 0, "moving camera");
  check_node(doc, 0, 1, "zooming camera");
  // Checked against the sampler directly too (the pose's camera values are the spec sampler's).
  Result<GltfRail> still = gltf_node_to_rail(doc, 0, 1);
  REQUIRE(still.ok());
  Result<BakedRail> rail = build_rail(still->rail, still->path);
  REQUIRE(rail.ok());
  for (double t : {0.0, 0.5, 1.0, 2.9, 3.0, 4.0}) {
    double want = 0.0;
    sample_gltf_sampler(doc.animations[0].samplers[4], false, t, &want);
    const RailSample s = rail->sample(t);
    CHECK(s.yfov == doctest::Approx(want).epsilon(1e-14));
    CHECK(s.transform.position == glm::dvec3(3, 4, 5));
  }
}

TEST_CASE("a rail with time-keyed channels exports to glTF and converts back unchanged") {
  const GltfDocument doc = animated_cameras();
  for (int node : {0, 1}) {
    Result<GltfRail> converted = gltf_node_to_rail(doc, 0, node);
    REQUIRE(converted.ok());
    Result<BakedRail> rail = build_rail(converted->rail, converted->path);
    REQUIRE(rail.ok());
    const BakedRail* rails[] = {&rail.value()};
    Result<std::string> bytes = export_gltf(std::vector<const BakedRail*>(rails, rails + 1));
    INFO(bytes.status().to_string());
    REQUIRE(bytes.ok());
    Result<GltfDocument> back = read_gltf_memory(bytes.value(), "");
    INFO(back.status().to_string());
    REQUIRE(back.ok());
    REQUIRE(back->animations.size() == 1);
    Result<GltfRail> again = gltf_node_to_rail(back.value(), 0, 0);
    REQUIRE(again.ok());
    // Every channel back as it went out (the test's values are exact in float32 or within its rounding).
    const RailChannels& a = converted->rail.channels;
    const RailChannels& b = again->rail.channels;
    for (auto [x, y] : {std::pair{&a.rotation, &b.rotation}, {&a.yfov, &b.yfov}, {&a.znear, &b.znear}, {&a.zfar, &b.zfar}}) {
      REQUIRE(x->times.size() == y->times.size());
      CHECK(x->interpolation == y->interpolation);
      for (std::size_t k = 0; k < x->times.size(); ++k) CHECK(y->times[k] == static_cast<double>(static_cast<float>(x->times[k])));
      REQUIRE(x->values.size() == y->values.size());
      for (std::size_t k = 0; k < x->values.size(); ++k) CHECK(y->values[k] == static_cast<double>(static_cast<float>(x->values[k])));
    }
    Result<BakedRail> rail_back = build_rail(again->rail, again->path);
    REQUIRE(rail_back.ok());
    for (double t : {0.0, 0.3, 0.75, 1.6, 2.0, 3.0}) {
      const RailSample s0 = rail->sample(t), s1 = rail_back->sample(t);
      CHECK(std::fabs(s0.yfov - s1.yfov) <= 1e-6);
      CHECK(std::fabs(s0.znear - s1.znear) <= 1e-6);
      CHECK(std::fabs(s0.zfar - s1.zfar) <= 1e-4);
      CHECK(vec_difference(s0.transform.position, s1.transform.position) <= 1e-6);
    }
  }
}

TEST_CASE("a cubic rotation whose interpolant passes through zero takes the nearer key, never (0, 0, 0, 0)") {
  // Keys q and -q with zero tangents: the Hermite form is exactly zero half way.
  GltfSampler s;
  s.interpolation = GltfInterpolation::kCubicSpline;
  s.components = 4;
  s.times = {0.0, 1.0};
  s.values = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, /* key 1 */ 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0};
  for (double t : {0.25, 0.5, 0.75}) {
    double q[4];
    sample_gltf_sampler(s, true, t, q);
    INFO("t=", t);
    CHECK(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) == doctest::Approx(1.0));
    CHECK(std::fabs(q[3]) == doctest::Approx(1.0));
  }
  // The same through a rail's time-keyed channel.
  TimeChannel ch;
  ch.interpolation = KeyInterpolation::kCubicSpline;
  ch.times = s.times;
  ch.values = s.values;
  RailChannels channels;
  channels.rotation = ch;
  const glm::dquat mid = channels.rotation_at(0.5);
  CHECK(std::fabs(mid.w) == 1.0);
}
