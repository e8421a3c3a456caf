// glTF animation sampling exactly per the glTF 2.0 specification (3.11, Appendix C).
#include <algorithm>
#include <cmath>
#include <set>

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
  const GltfAnimation& anim = doc.animations[animation];
  std::set<int> nodes, cameras;
  for (const GltfChannel& ch : anim.channels) {
    if (ch.node >= 0) nodes.insert(ch.node);
    if (ch.camera >= 0) cameras.insert(ch.camera);
  }
  GltfAnimationPose pose;
  for (int n : nodes) {
    const GltfNode& node = doc.nodes[static_cast<std::size_t>(n)];
    pose.nodes.push_back({n, node.rest, node.weights});
  }
  for (int c : cameras) pose.cameras.push_back({c, doc.cameras[static_cast<std::size_t>(c)]});
  double buf[4];
  for (const GltfChannel& ch : anim.channels) {
    const GltfSampler& s = anim.samplers[ch.sampler];
    if (ch.node >= 0) {
      GltfNodePose& p = *std::find_if(pose.nodes.begin(), pose.nodes.end(), [&](const GltfNodePose& x) { return x.node == ch.node; });
      switch (ch.path) {
        case GltfTargetPath::kTranslation:
          sample_gltf_sampler(s, false, time, buf);
          p.transform.position = glm::dvec3(buf[0], buf[1], buf[2]);
          break;
        case GltfTargetPath::kScale:
          sample_gltf_sampler(s, false, time, buf);
          p.transform.scale = glm::dvec3(buf[0], buf[1], buf[2]);
          break;
        case GltfTargetPath::kRotation:
          sample_gltf_sampler(s, true, time, buf);
          p.transform.rotation = glm::dquat(buf[3], buf[0], buf[1], buf[2]);  // stored x, y, z, w
          break;
        case GltfTargetPath::kWeights:
          p.weights.assign(s.components, 0.0);
          sample_gltf_sampler(s, false, time, p.weights.data());
          break;
        case GltfTargetPath::kCameraProperty: break;
      }
    } else if (ch.camera >= 0) {
      GltfCamera& cam = std::find_if(pose.cameras.begin(), pose.cameras.end(), [&](const GltfCameraPose& x) {
                          return x.camera == ch.camera;
                        })->values;
      sample_gltf_sampler(s, false, time, buf);
      switch (ch.property) {
        case GltfCameraProperty::kYfov: cam.yfov = buf[0]; break;
        case GltfCameraProperty::kAspectRatio: cam.aspect_ratio = buf[0]; break;
        case GltfCameraProperty::kPerspectiveZnear:
        case GltfCameraProperty::kOrthoZnear: cam.znear = buf[0]; break;
        case GltfCameraProperty::kPerspectiveZfar:
        case GltfCameraProperty::kOrthoZfar: cam.zfar = buf[0]; break;
        case GltfCameraProperty::kXmag: cam.xmag = buf[0]; break;
        case GltfCameraProperty::kYmag: cam.ymag = buf[0]; break;
      }
    }
  }
  return pose;
}

}  // namespace pathrail
