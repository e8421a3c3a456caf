// An animated glTF node turned into a RawPath + RawRail (see gltf.hpp, gltf_node_to_rail).
#include <cmath>
#include <string>

#include "pathrail/gltf.hpp"

namespace pathrail {

Result<GltfRail> gltf_node_to_rail(const GltfDocument& doc, std::size_t animation, int node) {
  if (animation >= doc.animations.size())
    return Status(ErrorCode::kOutOfRange, "animations", "animation " + std::to_string(animation) + " does not exist");
  if (node < 0 || static_cast<std::size_t>(node) >= doc.nodes.size())
    return Status(ErrorCode::kOutOfRange, "nodes", "node " + std::to_string(node) + " does not exist");
  const GltfAnimation& anim = doc.animations[animation];
  const GltfNode& n = doc.nodes[static_cast<std::size_t>(node)];
  const GltfSampler* translation = nullptr;
  const GltfSampler* rotation = nullptr;
  GltfRail out;
  for (const GltfChannel& ch : anim.channels) {
    if (ch.node != node) continue;
    if (ch.path == GltfTargetPath::kTranslation) translation = &anim.samplers[ch.sampler];
    else if (ch.path == GltfTargetPath::kRotation) rotation = &anim.samplers[ch.sampler];
    else out.warnings.push_back(std::string(gltf_target_path_name(ch.path)) + " keys are not carried into the rail");
  }
  const std::string where = "animations[" + std::to_string(animation) + "]";
  if (!translation && !rotation)
    return Status(ErrorCode::kUnsupported, where, "node " + std::to_string(node) + " has no translation or rotation channel");

  const std::string name = n.name.empty() ? "node " + std::to_string(node) : n.name;
  RawPath& path = out.path;
  path.name = name;
  if (translation) {
    const GltfSampler& s = *translation;
    path.times = s.times;
    for (std::size_t k = 0; k < s.key_count(); ++k) {
      const double* v = s.value(k);
      path.points.emplace_back(v[0], v[1], v[2]);
    }
    switch (s.interpolation) {
      case GltfInterpolation::kStep: path.kind = PathKind::kStep; break;
      case GltfInterpolation::kLinear: path.kind = s.key_count() >= 2 ? PathKind::kLinear : PathKind::kStep; break;
      case GltfInterpolation::kCubicSpline:
        path.kind = PathKind::kHermite;
        for (std::size_t k = 0; k < s.key_count(); ++k) {
          const double* a = s.value(k) - 3;  // in-tangent, per second
          const double* b = s.value(k) + 3;  // out-tangent, per second
          path.in_tangents.emplace_back(a[0], a[1], a[2]);
          path.out_tangents.emplace_back(b[0], b[1], b[2]);
        }
        break;
    }
  } else {
    // Rotation only: the node stands still at its rest translation, at the rotation's key times.
    path.times = rotation->times;
    path.points.assign(rotation->key_count(), n.rest.position);
    path.kind = rotation->key_count() >= 2 ? PathKind::kLinear : PathKind::kStep;
  }

  RawRail& rail = out.rail;
  rail.name = name;
  rail.path = name;
  rail.timing.mode = TimingMode::kKeys;
  if (rotation) {
    rail.orientation.mode = OrientationMode::kKeys;
    bool same_times = rotation->times == path.times && rotation->interpolation == GltfInterpolation::kLinear;
    if (!same_times)
      out.warnings.push_back(std::string("rotation (") + gltf_interpolation_name(rotation->interpolation) +
                             ") resampled at the translation's key times");
    double q[4];
    for (double t : path.times) {
      sample_gltf_sampler(*rotation, true, t, q);
      glm::dquat r(q[3], q[0], q[1], q[2]);
      r = glm::normalize(r);
      rail.orientation.rotations.push_back(r);
    }
  }
  if (n.camera >= 0) {
    const GltfCamera& cam = doc.cameras[static_cast<std::size_t>(n.camera)];
    rail.has_camera = true;
    if (cam.perspective) rail.camera.yfov = cam.yfov;
    rail.camera.znear = cam.znear > 0.0 ? cam.znear : 0.1;
    rail.camera.zfar = cam.zfar > rail.camera.znear ? cam.zfar : 1000.0 * rail.camera.znear;
  }
  return out;
}

}  // namespace pathrail
