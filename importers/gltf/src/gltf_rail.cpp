// An animated glTF node turned into a RawPath + RawRail (see gltf.hpp, gltf_node_to_rail): the
// translation keys become the path, every other channel a time-keyed channel of the rail, so the
// rail samples as the glTF sampler does at every time.
#include <algorithm>
#include <cmath>
#include <string>

#include "pathrail/gltf.hpp"

namespace pathrail {

namespace {

// The sampler's keys as they are: same times, same values (tangents included), same interpolation.
TimeChannel channel_of(const GltfSampler& s) {
  TimeChannel c;
  c.interpolation = key_interpolation(s.interpolation);
  c.times = s.times;
  c.values = s.values;
  return c;
}

// A channel holding one value (a rest value the animation does not drive).
TimeChannel constant_channel(double time, const double* value, std::size_t components) {
  TimeChannel c;
  c.interpolation = KeyInterpolation::kStep;
  c.times = {time};
  c.values.assign(value, value + components);
  return c;
}

// The path: the translation keys (STEP -> step, LINEAR -> linear, CUBICSPLINE -> hermite with the
// file's tangents, per second), or the node standing at its rest translation.
void translation_path(const GltfSampler* translation, const glm::dvec3& rest, double first_time, RawPath* path) {
  if (!translation) {
    path->kind = PathKind::kStep;
    path->points = {rest};
    path->times = {first_time};
    return;
  }
  const GltfSampler& s = *translation;
  path->times = s.times;
  for (std::size_t k = 0; k < s.key_count(); ++k) {
    const double* v = s.value(k);
    path->points.emplace_back(v[0], v[1], v[2]);
  }
  switch (s.interpolation) {
    case GltfInterpolation::kStep: path->kind = PathKind::kStep; break;
    case GltfInterpolation::kLinear: path->kind = s.key_count() >= 2 ? PathKind::kLinear : PathKind::kStep; break;
    case GltfInterpolation::kCubicSpline:
      path->kind = s.key_count() >= 2 ? PathKind::kHermite : PathKind::kStep;
      if (path->kind == PathKind::kStep) break;
      for (std::size_t k = 0; k < s.key_count(); ++k) {
        const double* a = s.value(k) - 3;  // in-tangent, per second
        const double* b = s.value(k) + 3;  // out-tangent, per second
        path->in_tangents.emplace_back(a[0], a[1], a[2]);
        path->out_tangents.emplace_back(b[0], b[1], b[2]);
      }
      break;
  }
}

}  // namespace

Result<GltfRail> gltf_node_to_rail(const GltfDocument& doc, std::size_t animation, int node) {
  if (animation >= doc.animations.size())
    return Status(ErrorCode::kOutOfRange, "animations", "animation " + std::to_string(animation) + " does not exist");
  if (node < 0 || static_cast<std::size_t>(node) >= doc.nodes.size())
    return Status(ErrorCode::kOutOfRange, "nodes", "node " + std::to_string(node) + " does not exist");
  const GltfAnimation& anim = doc.animations[animation];
  const GltfNode& n = doc.nodes[static_cast<std::size_t>(node)];
  const GltfSampler* translation = nullptr;
  const GltfSampler* rotation = nullptr;
  const GltfSampler* scale = nullptr;
  const GltfSampler* camera_property[3] = {nullptr, nullptr, nullptr};  // yfov, znear, zfar
  GltfRail out;
  for (const GltfChannel& ch : anim.channels) {
    const GltfSampler* sampler = &anim.samplers[ch.sampler];
    if (ch.path == GltfTargetPath::kCameraProperty) {
      if (n.camera < 0 || ch.camera != n.camera) continue;
      switch (ch.property) {
        case GltfCameraProperty::kYfov: camera_property[0] = sampler; break;
        case GltfCameraProperty::kPerspectiveZnear: camera_property[1] = sampler; break;
        case GltfCameraProperty::kPerspectiveZfar: camera_property[2] = sampler; break;
        default: out.warnings.push_back("camera property keys other than yfov, znear and zfar are not carried into the rail");
      }
      continue;
    }
    if (ch.node != node) continue;
    if (ch.path == GltfTargetPath::kTranslation) translation = sampler;
    else if (ch.path == GltfTargetPath::kRotation) rotation = sampler;
    else if (ch.path == GltfTargetPath::kScale) scale = sampler;
    else out.warnings.push_back(std::string(gltf_target_path_name(ch.path)) + " keys are not carried into the rail");
  }
  const std::string where = "animations[" + std::to_string(animation) + "]";
  const bool animated_camera = camera_property[0] || camera_property[1] || camera_property[2];
  if (!translation && !rotation && !scale && !animated_camera)
    return Status(ErrorCode::kUnsupported, where, "node " + std::to_string(node) + " is not animated by it");

  // The earliest key of what is animated: where a node standing still has its one path key.
  double first_time = 0.0;
  bool found = false;
  for (const GltfSampler* s : {translation, rotation, scale, camera_property[0], camera_property[1], camera_property[2]}) {
    if (!s || s->times.empty()) continue;
    first_time = found ? std::min(first_time, s->times.front()) : s->times.front();
    found = true;
  }

  const std::string name = n.name.empty() ? "node " + std::to_string(node) : n.name;
  out.path.name = name;
  translation_path(translation, n.rest.position, first_time, &out.path);

  RawRail& rail = out.rail;
  rail.name = name;
  rail.path = name;
  rail.timing.mode = TimingMode::kKeys;
  // Rotation and scale: the node's channels exactly, or its rest values (a node whose animation
  // drives only its translation keeps its rest rotation, as glTF says unanimated values do).
  const glm::dquat& r = n.rest.rotation;
  const double rest_rotation[4] = {r.x, r.y, r.z, r.w};
  rail.channels.rotation = rotation ? channel_of(*rotation) : constant_channel(first_time, rest_rotation, 4);
  const double rest_scale[3] = {n.rest.scale.x, n.rest.scale.y, n.rest.scale.z};
  if (scale) rail.channels.scale = channel_of(*scale);
  else if (n.rest.scale != glm::dvec3(1.0)) rail.channels.scale = constant_channel(first_time, rest_scale, 3);

  if (n.camera >= 0) {
    const GltfCamera& cam = doc.cameras[static_cast<std::size_t>(n.camera)];
    rail.has_camera = true;
    if (cam.perspective) rail.camera.yfov = cam.yfov;
    else out.warnings.push_back("an orthographic camera becomes a rail camera with the default yfov");
    rail.camera.znear = cam.znear > 0.0 ? cam.znear : 0.1;
    // An infinite projection (zfar absent) gets a finite far plane: rails have one.
    rail.camera.zfar = cam.zfar > rail.camera.znear ? cam.zfar : 1000.0 * rail.camera.znear;
    if (camera_property[0]) rail.channels.yfov = channel_of(*camera_property[0]);
    if (camera_property[1]) rail.channels.znear = channel_of(*camera_property[1]);
    if (camera_property[2]) rail.channels.zfar = channel_of(*camera_property[2]);
  }
  return out;
}

}  // namespace pathrail
