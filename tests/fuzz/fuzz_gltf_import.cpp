// Fuzz target 2: glTF / GLB bytes through the hardened loader with the file system off
// (read_gltf_memory with an empty base_dir and allow_external_files = false: only data: URIs and
// the GLB chunk). A clean error is the common outcome; on success:
//  - every sampler, sampled at each key time (up to 64 per sampler), between keys, before the
//    first, after the last and at NaN / infinities, gives finite numbers; an exact key time gives
//    the stored key (STEP and LINEAR, and every non-rotation CUBICSPLINE); rotations stay near
//    unit length (the loader accepts keys within 0.00769 of it; CUBICSPLINE ones are normalized);
//  - sample_gltf_animation at those times gives finite poses for every driven node and camera,
//    and a GltfAnimationPlayer of the animation the same numbers, bit for bit, in the same slots;
//  - every animated node that gltf_node_to_rail converts and build_rail accepts samples to finite
//    positions and unit quaternions.
// An odd input size reads Z-up with unit_scale 0.01 (the conversion path), an even one as stored.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/gltf.hpp"

namespace {

using pathrail::GltfInterpolation;
using pathrail::GltfSampler;

void check_sampler(const GltfSampler& s, bool rotation) {
  // A sampler no channel uses (a channel without a node is ignored, per the spec) has no layout.
  FUZZ_CHECK(s.components <= 4096);
  if (s.components == 0) return;
  FUZZ_CHECK(s.values.size() == s.key_count() * s.components * (s.interpolation == GltfInterpolation::kCubicSpline ? 3 : 1));
  std::vector<double> out(s.components);
  std::vector<double> times = {-1.0, std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY};
  const std::size_t keys = std::min<std::size_t>(s.key_count(), 64);
  for (std::size_t k = 0; k < keys; ++k) {
    const double t = s.times[k];
    sample_gltf_sampler(s, rotation, t, out.data());
    const double* key = s.value(k);
    const bool normalized = rotation && s.interpolation == GltfInterpolation::kCubicSpline;
    if (!normalized)
      for (std::size_t i = 0; i < s.components; ++i) FUZZ_CHECK(out[i] == key[i]);
    times.push_back(t);
    if (k + 1 < s.key_count()) times.push_back(t + 0.37 * (s.times[k + 1] - t));
  }
  if (s.key_count() > 0) times.push_back(s.times.back() + 1.0);
  for (double t : times) {
    sample_gltf_sampler(s, rotation, t, out.data());
    for (double v : out) FUZZ_CHECK(std::isfinite(v));
    if (rotation && s.components == 4) {
      const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
      // Keys (and the clamped ends) are returned as stored, within the loader's 0.00769 of unit;
      // CUBICSPLINE values between keys are normalized (zero only if the Hermite sum is).
      const bool between_keys = t > s.times.front() && t < s.times.back() &&
                                !std::binary_search(s.times.begin(), s.times.end(), t);
      if (s.interpolation == GltfInterpolation::kCubicSpline && between_keys)
        FUZZ_CHECK(len == 0.0 || std::fabs(len - 1.0) < 1e-9);
      else
        FUZZ_CHECK(std::fabs(len - 1.0) < 0.02);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  pathrail::GltfReadOptions options;
  options.allow_external_files = false;
  options.max_file_bytes = options.max_external_bytes = std::size_t{1} << 20;
  options.max_keys = 4096;
  if (size % 2 == 1) {
    options.up_axis = pathrail::GltfUpAxis::kZUp;
    options.unit_scale = 0.01;
  }
  pathrail::Result<pathrail::GltfDocument> read = pathrail::read_gltf_memory(bytes, "", options);
  if (!read) return 0;
  const pathrail::GltfDocument& doc = read.value();
  fuzz::note("imported");

  for (std::size_t a = 0; a < doc.animations.size(); ++a) {
    const pathrail::GltfAnimation& anim = doc.animations[a];
    FUZZ_CHECK(std::isfinite(anim.duration) && anim.duration >= 0.0);
    std::set<int> nodes;
    for (const pathrail::GltfChannel& ch : anim.channels) {
      FUZZ_CHECK(ch.sampler < anim.samplers.size());
      FUZZ_CHECK(ch.node >= 0 ? static_cast<std::size_t>(ch.node) < doc.nodes.size()
                              : ch.camera >= 0 && static_cast<std::size_t>(ch.camera) < doc.cameras.size());
      if (ch.node >= 0) nodes.insert(ch.node);
    }
    for (const pathrail::GltfSampler& s : anim.samplers) {
      bool rotation = false;
      for (const pathrail::GltfChannel& ch : anim.channels)
        if (&anim.samplers[ch.sampler] == &s && ch.path == pathrail::GltfTargetPath::kRotation) rotation = true;
      check_sampler(s, rotation);
    }
    const double times[] = {0.0, anim.duration, anim.duration / 3.0, -1.0, std::numeric_limits<double>::quiet_NaN()};
    pathrail::Result<pathrail::GltfAnimationPlayer> player = pathrail::GltfAnimationPlayer::create(doc, a);
    FUZZ_CHECK(player.ok());
    pathrail::GltfPlayerFrame frame = player->make_frame();
    for (double t : times) {
      const pathrail::GltfAnimationPose pose = pathrail::sample_gltf_animation(doc, a, t);
      for (const pathrail::GltfNodePose& p : pose.nodes) {
        FUZZ_CHECK(fuzz::finite(p.transform.position) && fuzz::finite(p.transform.scale) && fuzz::finite(p.transform.rotation));
        for (double w : p.weights) FUZZ_CHECK(std::isfinite(w));
      }
      for (const pathrail::GltfCameraPose& c : pose.cameras)
        FUZZ_CHECK(std::isfinite(c.values.yfov) && std::isfinite(c.values.znear) && std::isfinite(c.values.zfar));
      // The player gives the same numbers, bit for bit, in the same slots.
      player->sample(t, frame);
      FUZZ_CHECK(player->node_count() == pose.nodes.size() && player->camera_count() == pose.cameras.size());
      for (std::size_t s = 0; s < pose.nodes.size(); ++s) {
        const pathrail::Transform& x = frame.transforms[s];
        const pathrail::Transform& y = pose.nodes[s].transform;
        FUZZ_CHECK(player->node(s) == pose.nodes[s].node && player->node_slot(pose.nodes[s].node) == static_cast<int>(s));
        FUZZ_CHECK(std::memcmp(&x.position, &y.position, sizeof x.position) == 0 &&
                   std::memcmp(&x.rotation, &y.rotation, sizeof x.rotation) == 0 &&
                   std::memcmp(&x.scale, &y.scale, sizeof x.scale) == 0);
        FUZZ_CHECK(player->weight_count(s) == pose.nodes[s].weights.size());
        if (!pose.nodes[s].weights.empty())
          FUZZ_CHECK(std::memcmp(frame.weights.data() + player->weight_offset(s), pose.nodes[s].weights.data(),
                                 pose.nodes[s].weights.size() * sizeof(double)) == 0);
      }
      for (std::size_t c = 0; c < pose.cameras.size(); ++c)
        FUZZ_CHECK(player->camera(c) == pose.cameras[c].camera &&
                   std::memcmp(&frame.cameras[c].yfov, &pose.cameras[c].values.yfov, sizeof(double)) == 0 &&
                   std::memcmp(&frame.cameras[c].znear, &pose.cameras[c].values.znear, sizeof(double)) == 0 &&
                   std::memcmp(&frame.cameras[c].zfar, &pose.cameras[c].values.zfar, sizeof(double)) == 0);
    }
    // Animated nodes as rails.
    for (int node : nodes) {
      pathrail::Result<pathrail::GltfRail> rail = pathrail::gltf_node_to_rail(doc, a, node);
      if (!rail) continue;
      pathrail::Result<pathrail::BakedRail> baked = pathrail::build_rail(rail->rail, rail->path);
      if (!baked) continue;
      const pathrail::BakedRail& r = baked.value();
      fuzz::note("node rail built");
      const double rail_times[] = {r.start_time(), r.start_time() + r.duration(), r.start_time() + 0.41 * r.duration(),
                                   -1.0, std::numeric_limits<double>::quiet_NaN()};
      for (double t : rail_times) {
        const pathrail::RailSample s = r.sample(t, pathrail::SampleFields::kVelocities);
        FUZZ_CHECK(fuzz::finite(s.transform.position) && fuzz::unit(s.transform.rotation));
        FUZZ_CHECK(fuzz::finite(s.velocity) && std::isfinite(s.yfov));
      }
    }
  }
  return 0;
}
