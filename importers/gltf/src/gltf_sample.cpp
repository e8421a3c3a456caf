// glTF animation sampling exactly per the glTF 2.0 specification (3.11, Appendix C).
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "pathrail/gltf.hpp"

namespace pathrail {

void sample_gltf_sampler(const GltfSampler& s, bool rotation, double time, double* out) noexcept {
  const std::size_t n = s.times.size();
  const std::size_t c = s.components;
  const std::size_t per_key = s.interpolation == GltfInterpolation::kCubicSpline ? 3 : 1;
  if (n == 0 || c == 0 || s.values.size() < n * c * per_key) {
    for (std::size_t i = 0; i < c; ++i) out[i] = 0.0;
    return;
  }
  // The rails' time-keyed channels sample glTF's way: one implementation for both.
  sample_keys(s.times.data(), n, s.values.data(), c, key_interpolation(s.interpolation), rotation, time, out);
}

KeyInterpolation key_interpolation(GltfInterpolation interpolation) noexcept {
  switch (interpolation) {
    case GltfInterpolation::kStep: return KeyInterpolation::kStep;
    case GltfInterpolation::kLinear: return KeyInterpolation::kLinear;
    case GltfInterpolation::kCubicSpline: return KeyInterpolation::kCubicSpline;
  }
  return KeyInterpolation::kLinear;
}

GltfAnimationPose sample_gltf_animation(const GltfDocument& doc, std::size_t animation, double time) {
  PATHRAIL_ASSERT(animation < doc.animations.size(), "animation index out of range");
  // One frame of a player built for this call (without its tables by node index, which would
  // cost a pass over every node of the document).
  const GltfAnimationPlayer player = GltfAnimationPlayer::build(doc, animation, false);
  GltfPlayerFrame frame = player.make_frame();
  player.sample(time, frame);
  GltfAnimationPose pose;
  pose.nodes.reserve(player.node_count());
  for (std::size_t s = 0; s < player.node_count(); ++s) {
    const auto first = frame.weights.begin() + static_cast<long>(player.weight_offset(s));
    pose.nodes.push_back({player.node(s), frame.transforms[s],
                          std::vector<double>(first, first + static_cast<long>(player.weight_count(s)))});
  }
  pose.cameras.reserve(player.camera_count());
  for (std::size_t c = 0; c < player.camera_count(); ++c) pose.cameras.push_back({player.camera(c), std::move(frame.cameras[c])});
  return pose;
}

}  // namespace pathrail
