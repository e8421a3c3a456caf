// glTF import and sampling against the spec's formulas computed independently (oracle.hpp), on the
// Khronos sample files copied into tests/data/gltf.
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "oracle.hpp"
#include "pathrail/gltf.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

const std::string kData = std::string(PATHRAIL_TEST_DATA) + "/gltf/";

const std::vector<std::string> kAllSamples = {
    "InterpolationTest/glTF-Binary/InterpolationTest.glb", "InterpolationTest/glTF/InterpolationTest.gltf",
    "AnimatedTriangle/glTF-Embedded/AnimatedTriangle.gltf", "BoxAnimated/glTF-Binary/BoxAnimated.glb",
    "SimpleSkin/glTF-Embedded/SimpleSkin.gltf",           "RiggedSimple/glTF-Binary/RiggedSimple.glb",
    "SimpleMorph/glTF-Embedded/SimpleMorph.gltf",         "AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb",
    "AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf", "Cameras/glTF-Embedded/Cameras.gltf"};

GltfDocument load(const std::string& rel) {
  Result<GltfDocument> doc = read_gltf_file(kData + rel);
  INFO(rel, ": ", doc.status().to_string());
  REQUIRE(doc.ok());
  return std::move(doc).value();
}

// Samples every animation of `rel` through the importer and compares with the oracle at many times;
// returns the largest difference seen.
double compare_with_oracle(const std::string& rel) {
  const GltfDocument doc = load(rel);
  const oracle::File file(kData + rel);
  double worst = 0.0;
  REQUIRE(doc.animations.size() == file.doc["animations"].size());
  for (std::size_t a = 0; a < doc.animations.size(); ++a) {
    const std::vector<oracle::Track> tracks = oracle::tracks(file, a);
    const GltfAnimation& anim = doc.animations[a];
    REQUIRE(anim.channels.size() == tracks.size());
    double duration = 0.0;
    for (const oracle::Track& t : tracks) duration = std::fmax(duration, t.times.back());
    CHECK(anim.duration == duration);
    for (std::size_t c = 0; c < tracks.size(); ++c) {
      const oracle::Track& track = tracks[c];
      const GltfChannel& ch = anim.channels[c];
      CHECK(ch.node == track.node);
      CHECK(std::string(gltf_target_path_name(ch.path)) == track.path);
      for (double t : oracle::probe_times(track.times)) {
        const std::vector<double> want = oracle::evaluate(track, t);
        // Through the animation-level API (rest values elsewhere, one clock).
        const GltfAnimationPose pose = sample_gltf_animation(doc, a, t);
        const GltfNodePose* np = nullptr;
        for (const GltfNodePose& p : pose.nodes)
          if (p.node == track.node) np = &p;
        REQUIRE(np != nullptr);
        std::vector<double> got;
        if (track.path == "translation") got = {np->transform.position.x, np->transform.position.y, np->transform.position.z};
        if (track.path == "scale") got = {np->transform.scale.x, np->transform.scale.y, np->transform.scale.z};
        if (track.path == "rotation")
          got = {np->transform.rotation.x, np->transform.rotation.y, np->transform.rotation.z, np->transform.rotation.w};
        if (track.path == "weights") got = np->weights;
        REQUIRE(got.size() == want.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
          INFO(rel, " animation ", a, " channel ", c, " t=", t, " component ", i);
          CHECK(std::fabs(got[i] - want[i]) <= 1e-6);
          worst = std::fmax(worst, std::fabs(got[i] - want[i]));
        }
        // Exact key times give the stored value bit for bit.
        for (std::size_t k = 0; k < track.times.size(); ++k)
          if (t == track.times[k]) {
            const std::vector<double> stored = oracle::evaluate(track, track.times[k]);
            for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i] == stored[i]);
          }
      }
    }
  }
  MESSAGE(rel, ": largest difference from the spec formulas ", worst);
  return worst;
}

}  // namespace

TEST_CASE("every sample file imports") {
  for (const std::string& rel : kAllSamples) {
    Result<GltfDocument> doc = read_gltf_file(kData + rel);
    INFO(rel, ": ", doc.status().to_string());
    CHECK(doc.ok());
  }
}

TEST_CASE("InterpolationTest all nine animations match the spec formulas") {
  const GltfDocument doc = load("InterpolationTest/glTF-Binary/InterpolationTest.glb");
  REQUIRE(doc.animations.size() == 9);
  CHECK(doc.animations[0].name == "Step Scale");
  CHECK(doc.animations[4].samplers[0].interpolation == GltfInterpolation::kCubicSpline);
  CHECK(compare_with_oracle("InterpolationTest/glTF-Binary/InterpolationTest.glb") <= 1e-6);
  CHECK(compare_with_oracle("InterpolationTest/glTF/InterpolationTest.gltf") <= 1e-6);
}

TEST_CASE("InterpolationTest clamps before the first key") {
  const GltfDocument doc = load("InterpolationTest/glTF-Binary/InterpolationTest.glb");
  const GltfSampler& s = doc.animations[2].samplers[0];  // CubicSpline Scale, first key at 0.0417 s
  REQUIRE(s.times.front() > 0.04);
  double at0[3], at_first[3];
  sample_gltf_sampler(s, false, 0.0, at0);
  sample_gltf_sampler(s, false, s.times.front(), at_first);
  for (int i = 0; i < 3; ++i) CHECK(at0[i] == at_first[i]);
}

TEST_CASE("AnimatedTriangle rotation matches the spec slerp") {
  CHECK(compare_with_oracle("AnimatedTriangle/glTF-Embedded/AnimatedTriangle.gltf") <= 1e-6);
  // Hand-computed: halfway between the first two keys (0 and 90 degrees about z) is 45 degrees.
  const GltfDocument doc = load("AnimatedTriangle/glTF-Embedded/AnimatedTriangle.gltf");
  const GltfAnimationPose pose = sample_gltf_animation(doc, 0, 0.125);
  const double half = std::sin(M_PI / 8.0);
  CHECK(std::fabs(pose.nodes[0].transform.rotation.z - half) < 2e-4);  // keys store 0.707
}

TEST_CASE("BoxAnimated shares one clock across channels of different lengths") {
  CHECK(compare_with_oracle("BoxAnimated/glTF-Binary/BoxAnimated.glb") <= 1e-6);
  const GltfDocument doc = load("BoxAnimated/glTF-Binary/BoxAnimated.glb");
  CHECK(std::fabs(doc.animations[0].duration - 3.708) < 1e-3);
  const GltfAnimationPose pose = sample_gltf_animation(doc, 0, 3.0);
  REQUIRE(pose.nodes.size() == 2);
  CHECK(pose.nodes[0].node == 0);  // ascending node index
  CHECK(pose.nodes[1].node == 2);
}

TEST_CASE("RiggedSimple and SimpleSkin joints match the spec formulas") {
  CHECK(compare_with_oracle("RiggedSimple/glTF-Binary/RiggedSimple.glb") <= 1e-6);
  CHECK(compare_with_oracle("SimpleSkin/glTF-Embedded/SimpleSkin.gltf") <= 1e-6);
}

TEST_CASE("morph weights match the spec formulas, float and normalized unsigned byte") {
  CHECK(compare_with_oracle("SimpleMorph/glTF-Embedded/SimpleMorph.gltf") <= 1e-6);
  CHECK(compare_with_oracle("AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb") <= 1e-6);
  CHECK(compare_with_oracle("AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf") <= 1e-6);
  const GltfDocument q = load("AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf");
  bool warned = false;
  for (const std::string& w : q.warnings) warned = warned || w.find("KHR_mesh_quantization") != std::string::npos;
  CHECK(warned);
  // The quantized weights are multiples of 1/255.
  for (double v : q.animations[0].samplers[0].values) CHECK(std::fabs(v * 255.0 - std::round(v * 255.0)) < 1e-9);
}

TEST_CASE("Cameras are imported with their nodes") {
  const GltfDocument doc = load("Cameras/glTF-Embedded/Cameras.gltf");
  REQUIRE(doc.cameras.size() == 2);
  CHECK(doc.cameras[0].perspective);
  CHECK(doc.cameras[0].yfov == doctest::Approx(0.7));
  CHECK(doc.cameras[0].aspect_ratio == doctest::Approx(1.0));
  CHECK(doc.cameras[0].znear == doctest::Approx(0.01));
  CHECK(doc.cameras[0].zfar == doctest::Approx(100));
  CHECK_FALSE(doc.cameras[1].perspective);
  CHECK(doc.cameras[1].xmag == doctest::Approx(1.0));
  CHECK(doc.nodes[1].camera == 0);
  CHECK(doc.nodes[2].camera == 1);
  CHECK_VEC3_NEAR(doc.nodes[1].rest.position, glm::dvec3(0.5, 0.5, 3.0), 1e-12);
}

TEST_CASE("quaternion order is x y z w in files and w first in glm") {
  const GltfDocument doc = load("AnimatedTriangle/glTF-Embedded/AnimatedTriangle.gltf");
  const GltfSampler& s = doc.animations[0].samplers[0];
  const double* k1 = s.value(1);  // 90 degrees about z: (0, 0, 0.707, 0.707)
  const GltfAnimationPose pose = sample_gltf_animation(doc, 0, s.times[1]);
  CHECK(pose.nodes[0].transform.rotation.z == k1[2]);
  CHECK(pose.nodes[0].transform.rotation.w == k1[3]);
  CHECK(pose.nodes[0].transform.rotation.x == 0.0);
}

TEST_CASE("an animated node converts to a rail of the matching kind") {
  const GltfDocument doc = load("InterpolationTest/glTF-Binary/InterpolationTest.glb");
  struct Case {
    std::size_t animation;
    int node;
    PathKind kind;
  };
  for (const Case& c : {Case{6, 8, PathKind::kStep}, Case{7, 9, PathKind::kHermite}, Case{8, 10, PathKind::kLinear}}) {
    Result<GltfRail> rail = gltf_node_to_rail(doc, c.animation, c.node);
    REQUIRE(rail.ok());
    CHECK(rail->path.kind == c.kind);
    Result<BakedRail> baked = build_rail(rail->rail, rail->path);
    INFO(baked.status().to_string());
    REQUIRE(baked.ok());
    const GltfSampler& s = doc.animations[c.animation].samplers[0];
    for (double t : oracle::probe_times(s.times)) {
      double want[3];
      sample_gltf_sampler(s, false, t, want);
      const RailSample got = baked->sample(t, SampleFields::kVelocities);
      INFO("animation ", c.animation, " t=", t);
      CHECK_VEC3_NEAR(got.transform.position, glm::dvec3(want[0], want[1], want[2]), 1e-9);
    }
  }
  // Rotation only: a rotation channel on a standing path.
  Result<GltfRail> rot = gltf_node_to_rail(doc, 5, 7);
  REQUIRE(rot.ok());
  CHECK(rot->rail.channels.rotation.times == doc.animations[5].samplers[0].times);
  CHECK(rot->path.points.size() == 1);
  Result<BakedRail> baked = build_rail(rot->rail, rot->path);
  REQUIRE(baked.ok());
  const GltfSampler& s = doc.animations[5].samplers[0];
  for (double t : oracle::probe_times(s.times)) {
    double q[4];
    sample_gltf_sampler(s, true, t, q);
    CHECK_QUAT_NEAR(baked->sample(t, SampleFields::kVelocities).transform.rotation, glm::normalize(glm::dquat(q[3], q[0], q[1], q[2])), 1e-6);
  }
  CHECK_FALSE(gltf_node_to_rail(doc, 0, 8).ok());  // node 8 is not animated by animation 0
}
