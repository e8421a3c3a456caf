// sample_gltf_animation as it was before GltfAnimationPlayer, kept as it was (moved into this
// namespace, without its assert) as the tests' reference: the player and today's sample_gltf_animation must give
// its results bit for bit, and the cost test measures it against the player in one binary. Per
// call it builds two std::sets and the pose's vectors, and finds each channel's node by a linear
// search over the animated nodes (channels x animated nodes per frame).
#pragma once

#include <algorithm>
#include <cstddef>
#include <set>
#include <vector>

#include "pathrail/gltf.hpp"

namespace legacy {

using namespace pathrail;

inline GltfAnimationPose sample_gltf_animation(const GltfDocument& doc, std::size_t animation, double time) {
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

}  // namespace legacy
