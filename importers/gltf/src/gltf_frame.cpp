// glTF's frame (+Y up, metres) and the application's (gltf.hpp: gltf_to_app, app_to_gltf,
// check_gltf_axes), and the loaded document converted from one to the other (gltf_loader.hpp).
#include <cmath>
#include <string>
#include <vector>

#include "gltf_loader.hpp"

namespace pathrail {

Transform gltf_to_app(const Transform& gltf, GltfUpAxis up_axis, double unit_scale) noexcept {
  Transform app = gltf;
  if (up_axis == GltfUpAxis::kZUp) {
    // A = +90 degrees about X: (x, y, z) -> (x, -z, y). A q A^-1 keeps w and rotates (x, y, z).
    app.position = glm::dvec3(gltf.position.x, -gltf.position.z, gltf.position.y);
    app.rotation = glm::dquat(gltf.rotation.w, gltf.rotation.x, -gltf.rotation.z, gltf.rotation.y);
    app.scale = glm::dvec3(gltf.scale.x, gltf.scale.z, gltf.scale.y);
  }
  app.position *= unit_scale;
  return app;
}

Transform app_to_gltf(const Transform& app, GltfUpAxis up_axis, double unit_scale) noexcept {
  Transform gltf = app;
  const glm::dvec3 p = app.position / unit_scale;
  gltf.position = p;
  if (up_axis == GltfUpAxis::kZUp) {
    // A^-1 = -90 degrees about X: (x, y, z) -> (x, z, -y).
    gltf.position = glm::dvec3(p.x, p.z, -p.y);
    gltf.rotation = glm::dquat(app.rotation.w, app.rotation.x, app.rotation.z, -app.rotation.y);
    gltf.scale = glm::dvec3(app.scale.x, app.scale.z, app.scale.y);
  }
  return gltf;
}

Status check_gltf_axes(GltfUpAxis up_axis, double unit_scale) {
  if (up_axis != GltfUpAxis::kYUp && up_axis != GltfUpAxis::kZUp)
    return Status(ErrorCode::kOutOfRange, "up_axis", "must be Y-up or Z-up");
  if (!std::isfinite(unit_scale) || !(unit_scale > 0.0))
    return Status(ErrorCode::kOutOfRange, "unit_scale",
                  "must be a finite number > 0 (application units per glTF metre), not " + std::to_string(unit_scale));
  return Status();
}

namespace gltf_loader {

namespace {

// How a sampler's values change between the glTF and the application frame.
enum class FrameClass { kNone, kPosition, kRotation, kScale, kLength };

FrameClass frame_class(const GltfChannel& ch) {
  switch (ch.path) {
    case GltfTargetPath::kTranslation: return FrameClass::kPosition;
    case GltfTargetPath::kRotation: return FrameClass::kRotation;
    case GltfTargetPath::kScale: return FrameClass::kScale;
    case GltfTargetPath::kWeights: return FrameClass::kNone;
    case GltfTargetPath::kCameraProperty:
      switch (ch.property) {
        case GltfCameraProperty::kYfov:
        case GltfCameraProperty::kAspectRatio: return FrameClass::kNone;
        default: return FrameClass::kLength;
      }
  }
  return FrameClass::kNone;
}

// Converts every value (keys and CUBICSPLINE tangents) of a sampler of class `c` with gltf_to_app.
void sampler_to_app(FrameClass c, GltfUpAxis up, double scale, GltfSampler* s) {
  const std::size_t n = s->components;
  if (c == FrameClass::kNone || n == 0) return;
  for (std::size_t e = 0; e + n <= s->values.size(); e += n) {
    double* v = &s->values[e];
    Transform t;
    switch (c) {
      case FrameClass::kPosition:
        t.position = glm::dvec3(v[0], v[1], v[2]);
        t = gltf_to_app(t, up, scale);
        v[0] = t.position.x, v[1] = t.position.y, v[2] = t.position.z;
        break;
      case FrameClass::kRotation:
        t.rotation = glm::dquat(v[3], v[0], v[1], v[2]);  // stored x, y, z, w
        t = gltf_to_app(t, up, scale);
        v[0] = t.rotation.x, v[1] = t.rotation.y, v[2] = t.rotation.z, v[3] = t.rotation.w;
        break;
      case FrameClass::kScale:
        t.scale = glm::dvec3(v[0], v[1], v[2]);
        t = gltf_to_app(t, up, scale);
        v[0] = t.scale.x, v[1] = t.scale.y, v[2] = t.scale.z;
        break;
      case FrameClass::kLength: v[0] *= scale; break;
      case FrameClass::kNone: break;
    }
  }
}

// A sampler shared by channels that convert differently (say a translation and a scale) is
// duplicated so each channel gets its own converted copy.
void animation_to_app(GltfUpAxis up, double scale, GltfAnimation* anim) {
  std::vector<FrameClass> classes(anim->samplers.size(), FrameClass::kNone);
  std::vector<bool> claimed(anim->samplers.size(), false);
  for (GltfChannel& ch : anim->channels) {
    const FrameClass c = frame_class(ch);
    if (!claimed[ch.sampler]) {
      claimed[ch.sampler] = true;
      classes[ch.sampler] = c;
    } else if (classes[ch.sampler] != c) {
      anim->samplers.push_back(anim->samplers[ch.sampler]);
      classes.push_back(c);
      claimed.push_back(true);
      ch.sampler = anim->samplers.size() - 1;
    }
  }
  for (std::size_t i = 0; i < anim->samplers.size(); ++i) sampler_to_app(classes[i], up, scale, &anim->samplers[i]);
}

}  // namespace

void document_to_app(const GltfReadOptions& options, GltfDocument* doc) {
  const GltfUpAxis up = options.up_axis;
  const double scale = options.unit_scale;
  if (up == GltfUpAxis::kYUp && scale == 1.0) return;
  for (GltfNode& node : doc->nodes) node.rest = gltf_to_app(node.rest, up, scale);
  for (GltfCamera& cam : doc->cameras) {
    cam.znear *= scale;
    cam.zfar *= scale;  // 0 (infinite) stays 0
    cam.xmag *= scale;
    cam.ymag *= scale;
  }
  for (GltfAnimation& anim : doc->animations) animation_to_app(up, scale, &anim);
}

}  // namespace gltf_loader

}  // namespace pathrail
