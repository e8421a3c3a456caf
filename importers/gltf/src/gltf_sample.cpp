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
  if (n == 0 || c == 0 || s.values.size() < n * c) {
    for (std::size_t i = 0; i < c; ++i) out[i] = 0.0;
    return;
  }
  const auto copy = [&](std::size_t k) {
    const double* v = s.value(k);
    for (std::size_t i = 0; i < c; ++i) out[i] = v[i];
  };
  // Clamping (3.11): before the first key (and NaN) the first value; after the last, the last.
  if (!(time > s.times.front())) return copy(0);
  if (time >= s.times.back()) return copy(n - 1);
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(s.times.begin(), s.times.end(), time) - s.times.begin()) - 1;
  if (time == s.times[k] || s.interpolation == GltfInterpolation::kStep) return copy(k);  // exact key; C.2
  const double td = s.times[k + 1] - s.times[k];
  const double t = (time - s.times[k]) / td;
  const double* v0 = s.value(k);
  const double* v1 = s.value(k + 1);
  if (s.interpolation == GltfInterpolation::kLinear) {
    if (!rotation) {  // C.3
      for (std::size_t i = 0; i < c; ++i) out[i] = (1.0 - t) * v0[i] + t * v1[i];
      return;
    }
    // C.4: a = acos(|d|), s = sign(d), v = sin(a(1-t))/sin(a) v0 + s sin(a t)/sin(a) v1.
    double d = 0.0;
    for (std::size_t i = 0; i < 4; ++i) d += v0[i] * v1[i];
    const double sign = d < 0.0 ? -1.0 : 1.0;
    const double a = std::acos(std::min(std::fabs(d), 1.0));
    const double sa = std::sin(a);
    if (!(sa > 1e-12)) {  // the keys (nearly) coincide: the limit of the formula is lerp
      for (std::size_t i = 0; i < 4; ++i) out[i] = (1.0 - t) * v0[i] + sign * t * v1[i];
      return;
    }
    const double w0 = std::sin(a * (1.0 - t)) / sa, w1 = sign * std::sin(a * t) / sa;
    for (std::size_t i = 0; i < 4; ++i) out[i] = w0 * v0[i] + w1 * v1[i];
    return;
  }
  // C.5: v = (2t^3 - 3t^2 + 1) v_k + t_d (t^3 - 2t^2 + t) b_k + (-2t^3 + 3t^2) v_k+1 + t_d (t^3 - t^2) a_k+1.
  const double* b0 = v0 + c;  // out-tangent of key k
  const double* a1 = v1 - c;  // in-tangent of key k + 1
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = td * (t3 - 2 * t2 + t), h01 = -2 * t3 + 3 * t2, h11 = td * (t3 - t2);
  for (std::size_t i = 0; i < c; ++i) out[i] = h00 * v0[i] + h10 * b0[i] + h01 * v1[i] + h11 * a1[i];
  if (rotation) {
    double len = 0.0;
    for (std::size_t i = 0; i < 4; ++i) len += out[i] * out[i];
    len = std::sqrt(len);
    if (len > 0.0)
      for (std::size_t i = 0; i < 4; ++i) out[i] /= len;
  }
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
