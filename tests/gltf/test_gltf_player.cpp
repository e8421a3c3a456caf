// GltfAnimationPlayer: the same values as sample_gltf_animation, and as the implementation before
// the player (legacy_sample.hpp), bit for bit, on every Khronos sample file and on hand-made
// files; its slots, tables, rest values, raw-storage form and misuse.
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "legacy_sample.hpp"
#include "pathrail/gltf.hpp"
#include "player_files.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using namespace gltf_player_test;

namespace {

GltfDocument load_file(const std::string& rel) {
  Result<GltfDocument> doc = read_gltf_file(data_dir() + rel);
  INFO(rel, ": ", doc.status().to_string());
  REQUIRE(doc.ok());
  return std::move(doc).value();
}

GltfDocument load_text(const std::string& text) {
  Result<GltfDocument> doc = read_gltf_memory(text, "");
  INFO(doc.status().to_string());
  REQUIRE(doc.ok());
  return std::move(doc).value();
}

// Every animation of `doc`: at every probe time, the player's frame (one frame reused for every
// time, and in both directions) is the pose of sample_gltf_animation and of the old implementation.
// Returns the number of times compared.
std::size_t check_document(const GltfDocument& doc) {
  std::size_t compared = 0;
  for (std::size_t a = 0; a < doc.animations.size(); ++a) {
    CAPTURE(a);
    Result<GltfAnimationPlayer> player = GltfAnimationPlayer::create(doc, a);
    REQUIRE(player.ok());
    GltfPlayerFrame frame = player->make_frame();
    std::vector<double> times = probe_times(doc.animations[a]);
    const std::vector<double> forward = times;
    times.insert(times.end(), forward.rbegin(), forward.rend());  // backwards too: no state between frames
    for (double t : times) {
      CAPTURE(t);
      const GltfAnimationPose now = sample_gltf_animation(doc, a, t);
      check_same_pose(now, legacy::sample_gltf_animation(doc, a, t));
      player->sample(t, frame);
      check_frame_is_pose(*player, frame, now);
      ++compared;
    }
  }
  return compared;
}

}  // namespace

TEST_SUITE("gltf player") {
  TEST_CASE("gltf player: every Khronos sample file, bit for bit sample_gltf_animation and the implementation before it") {
    for (const std::string& rel : sample_files()) {
      CAPTURE(rel);
      const GltfDocument doc = load_file(rel);
      const std::size_t n = check_document(doc);
      CHECK((n > 0 || doc.animations.empty()));  // Cameras has none
    }
  }

  TEST_CASE("gltf player: hand-made files (camera pointers, CUBICSPLINE weights, STEP scale, sparse, many nodes)") {
    check_document(load_text(mixed_doc().dump()));
    check_document(load_text(gltf_sparse::sparse_doc().dump()));
    check_document(load_text(gltf_sparse::sparse_doc({0, 4}, 5121, {1, 2, 3, 5, 6, 7}, false).dump()));
    check_document(load_text(synthetic_gltf(500, 7, 9)));
    check_document(load_text(synthetic_gltf(300, 300, 5, true)));
  }

  TEST_CASE("gltf player: slots, O(1) tables by node and camera, rest values of what is not animated") {
    const GltfDocument doc = load_text(mixed_doc().dump());
    Result<GltfAnimationPlayer> made = GltfAnimationPlayer::create(doc, 0);
    REQUIRE(made.ok());
    const GltfAnimationPlayer& p = *made;
    // Nodes 0 (translation, rotation), 1 (weights), 2 (scale); camera 0 (yfov, aspect ratio).
    REQUIRE(p.node_count() == 3);
    CHECK(p.node(0) == 0);
    CHECK(p.node(2) == 2);
    CHECK(p.node_slot(1) == 1);
    CHECK(p.node_slot(3) == -1);
    CHECK(p.node_slot(-1) == -1);
    CHECK(p.weight_count(0) == 0);
    CHECK(p.weight_count(1) == 2);
    CHECK(p.weight_offset(1) == 0);
    CHECK(p.weight_offset(2) == 2);
    CHECK(p.weight_total() == 2);
    REQUIRE(p.camera_count() == 1);
    CHECK(p.camera(0) == 0);
    CHECK(p.camera_slot(0) == 0);
    CHECK(p.camera_slot(1) == -1);
    CHECK(p.duration() == 2.0);

    GltfPlayerFrame frame = p.make_frame();
    CHECK(frame.cameras[0].name == "lens");
    // A frame scribbled on is fully rewritten: rest values where nothing is animated.
    for (Transform& t : frame.transforms) t.position = glm::dvec3(99.0);
    for (double& w : frame.weights) w = 99.0;
    frame.cameras[0].znear = 99.0;
    p.sample(1.5, frame);
    CHECK(frame.transforms[1].position == doc.nodes[1].rest.position);  // node 1: only weights animated
    CHECK(frame.transforms[2].position == glm::dvec3(4, 5, 6));         // node 2: only scale animated
    CHECK(frame.transforms[2].rotation == glm::dquat(0.8, 0, 0, 0.6));
    CHECK(frame.transforms[2].scale == glm::dvec3(2, 2, 2));            // STEP holds key 1
    CHECK(frame.cameras[0].znear == doc.cameras[0].znear);
    CHECK(frame.cameras[0].yfov == doctest::Approx(1.5));
    CHECK(frame.cameras[0].aspect_ratio == doctest::Approx(1.5));
    CHECK(frame.weights[0] != 99.0);

    // The raw-storage form writes the same numbers.
    std::vector<Transform> transforms(p.node_count());
    std::vector<double> weights(p.weight_total());
    std::vector<GltfCamera> cameras(p.camera_count());
    p.sample(0.7, transforms.data(), weights.data(), cameras.data());
    p.sample(0.7, frame);
    for (std::size_t s = 0; s < p.node_count(); ++s) CHECK(same_bits(transforms[s], frame.transforms[s]));
    CHECK(same_bits(weights, frame.weights));
    CHECK(same_bits(cameras[0], frame.cameras[0]));
    CHECK(cameras[0].name.empty());  // names are not written
  }

  TEST_CASE("gltf player: an animation that does not exist, a frame of other sizes, an empty player") {
    const GltfDocument doc = load_text(mixed_doc().dump());
    Result<GltfAnimationPlayer> none = GltfAnimationPlayer::create(doc, 1);
    REQUIRE_FALSE(none.ok());
    CHECK(none.status().code() == ErrorCode::kOutOfRange);
    CHECK(none.status().location() == "animations[1]");

    Result<GltfAnimationPlayer> p = GltfAnimationPlayer::create(doc, 0);
    REQUIRE(p.ok());
    GltfPlayerFrame small = p->make_frame();
    small.transforms.pop_back();
    small.weights.assign(small.weights.size(), 7.0);
    {
      pathrail_test::AssertGuard guard;
      p->sample(1.0, small);
#if !defined(NDEBUG) || defined(PATHRAIL_ENABLE_ASSERTS)
      CHECK(guard.fired() == 1);
#endif
    }
    for (double w : small.weights) CHECK(w == 7.0);  // left unchanged

    const GltfAnimationPlayer empty;
    GltfPlayerFrame frame = empty.make_frame();
    empty.sample(1.0, frame);
    CHECK(empty.node_count() == 0);
    CHECK(empty.node_slot(0) == -1);
    CHECK(frame.transforms.empty());
  }

  TEST_CASE("gltf player: built once, it plays many frames of a 50,000-node file where 3 nodes move") {
    const GltfDocument doc = load_text(synthetic_gltf(50000, 3, 16));
    REQUIRE(doc.nodes.size() == 50000);
    Result<GltfAnimationPlayer> p = GltfAnimationPlayer::create(doc, 0);
    REQUIRE(p.ok());
    CHECK(p->node_count() == 3);
    CHECK(p->node_slot(8333) == 0);  // stride 16,666, the middle of the first stretch
    CHECK(p->node_slot(8334) == -1);
    GltfPlayerFrame frame = p->make_frame();
    for (int i = 0; i <= 40; ++i) {
      const double t = 0.25 * i;
      p->sample(t, frame);
      check_frame_is_pose(*p, frame, legacy::sample_gltf_animation(doc, 0, t));
    }
  }
}
