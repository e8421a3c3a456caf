// GltfAnimationPlayer (gltf.hpp): one animation's channels resolved once to their samplers and
// target slots, then sampled frame after frame into caller storage without allocating.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "pathrail/core/assert.hpp"
#include "pathrail/gltf.hpp"

namespace pathrail {

namespace {

// The slot of `index` in the sorted, unique `slots` (present by construction).
std::size_t slot_in(const std::vector<int>& slots, int index) {
  return static_cast<std::size_t>(std::lower_bound(slots.begin(), slots.end(), index) - slots.begin());
}

void sort_unique(std::vector<int>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

// Index -> slot for indices 0 .. count-1 (-1 where not animated).
std::vector<int> slot_table(const std::vector<int>& slots, std::size_t count) {
  std::vector<int> table(count, -1);
  for (std::size_t s = 0; s < slots.size(); ++s) table[static_cast<std::size_t>(slots[s])] = static_cast<int>(s);
  return table;
}

// A camera's numbers (not its name, which would be a string copy).
void copy_camera_values(const GltfCamera& from, GltfCamera* to) noexcept {
  to->perspective = from.perspective;
  to->yfov = from.yfov;
  to->aspect_ratio = from.aspect_ratio;
  to->xmag = from.xmag;
  to->ymag = from.ymag;
  to->znear = from.znear;
  to->zfar = from.zfar;
}

}  // namespace

GltfAnimationPlayer GltfAnimationPlayer::build(const GltfDocument& doc, std::size_t animation, bool index_tables) {
  GltfAnimationPlayer p;
  if (animation >= doc.animations.size()) return p;
  const GltfAnimation& anim = doc.animations[animation];
  p.duration_ = anim.duration;
  // Channels with a target the document has and a sampler of the target's width (a validated
  // document has no others).
  const auto usable = [&](const GltfChannel& ch) {
    if (ch.sampler >= anim.samplers.size()) return false;
    const std::size_t width = anim.samplers[ch.sampler].components;
    if (ch.path != GltfTargetPath::kWeights &&
        width != (ch.path == GltfTargetPath::kRotation ? 4u : ch.path == GltfTargetPath::kCameraProperty ? 1u : 3u))
      return false;
    if (ch.node >= 0) return static_cast<std::size_t>(ch.node) < doc.nodes.size() && ch.path != GltfTargetPath::kCameraProperty;
    return ch.camera >= 0 && static_cast<std::size_t>(ch.camera) < doc.cameras.size() &&
           ch.path == GltfTargetPath::kCameraProperty;
  };
  for (const GltfChannel& ch : anim.channels) {
    if (!usable(ch)) continue;
    if (ch.node >= 0) p.nodes_.push_back(ch.node);
    else p.cameras_.push_back(ch.camera);
  }
  sort_unique(&p.nodes_);
  sort_unique(&p.cameras_);

  // Weights per node slot: as many as an animated weights sampler gives, else the rest weights.
  // weight_offsets_[s + 1] holds slot s's count until the running sum turns counts into offsets.
  p.weight_offsets_.assign(p.nodes_.size() + 1, 0);
  for (std::size_t s = 0; s < p.nodes_.size(); ++s)
    p.weight_offsets_[s + 1] = doc.nodes[static_cast<std::size_t>(p.nodes_[s])].weights.size();
  for (const GltfChannel& ch : anim.channels)
    if (usable(ch) && ch.node >= 0 && ch.path == GltfTargetPath::kWeights)
      p.weight_offsets_[slot_in(p.nodes_, ch.node) + 1] = anim.samplers[ch.sampler].components;
  for (std::size_t s = 0; s < p.nodes_.size(); ++s) p.weight_offsets_[s + 1] += p.weight_offsets_[s];
  p.rest_weights_.assign(p.weight_offsets_.back(), 0.0);
  p.rest_transforms_.reserve(p.nodes_.size());
  for (std::size_t s = 0; s < p.nodes_.size(); ++s) {
    const GltfNode& node = doc.nodes[static_cast<std::size_t>(p.nodes_[s])];
    p.rest_transforms_.push_back(node.rest);
    // The rest weights (animated ones are all rewritten by their sampler every frame; a sampler
    // of another width than the rest weights starts from zeros).
    if (node.weights.size() == p.weight_offsets_[s + 1] - p.weight_offsets_[s])
      std::copy(node.weights.begin(), node.weights.end(), p.rest_weights_.begin() + static_cast<long>(p.weight_offsets_[s]));
  }
  p.rest_cameras_.reserve(p.cameras_.size());
  for (int c : p.cameras_) p.rest_cameras_.push_back(doc.cameras[static_cast<std::size_t>(c)]);

  p.targets_.reserve(anim.channels.size());
  for (const GltfChannel& ch : anim.channels) {
    if (!usable(ch)) continue;
    Target t;
    t.sampler = &anim.samplers[ch.sampler];
    t.path = ch.path;
    t.property = ch.property;
    if (ch.node >= 0) {
      t.slot = slot_in(p.nodes_, ch.node);
      t.weight_offset = p.weight_offsets_[t.slot];
    } else {
      t.slot = slot_in(p.cameras_, ch.camera);
    }
    p.targets_.push_back(t);
  }
  if (index_tables) {
    p.node_slots_ = slot_table(p.nodes_, doc.nodes.size());
    p.camera_slots_ = slot_table(p.cameras_, doc.cameras.size());
  }
  return p;
}

Result<GltfAnimationPlayer> GltfAnimationPlayer::create(const GltfDocument& doc, std::size_t animation) {
  if (animation >= doc.animations.size())
    return Status(ErrorCode::kOutOfRange, "animations[" + std::to_string(animation) + "]",
                  "no such animation (the document has " + std::to_string(doc.animations.size()) + ")");
  return build(doc, animation, true);
}

int GltfAnimationPlayer::node_slot(int node) const noexcept {
  if (node < 0 || static_cast<std::size_t>(node) >= node_slots_.size()) return -1;
  return node_slots_[static_cast<std::size_t>(node)];
}

int GltfAnimationPlayer::camera_slot(int camera) const noexcept {
  if (camera < 0 || static_cast<std::size_t>(camera) >= camera_slots_.size()) return -1;
  return camera_slots_[static_cast<std::size_t>(camera)];
}

GltfPlayerFrame GltfAnimationPlayer::make_frame() const { return {rest_transforms_, rest_weights_, rest_cameras_}; }

void GltfAnimationPlayer::sample(double time, GltfPlayerFrame& frame) const noexcept {
  const bool sized = frame.transforms.size() == rest_transforms_.size() && frame.weights.size() == rest_weights_.size() &&
                     frame.cameras.size() == rest_cameras_.size();
  PATHRAIL_ASSERT(sized, "the frame was not made by this player (make_frame)");
  if (!sized) return;
  sample(time, frame.transforms.data(), frame.weights.data(), frame.cameras.data());
}

void GltfAnimationPlayer::sample(double time, Transform* transforms, double* weights, GltfCamera* cameras) const noexcept {
  std::copy(rest_transforms_.begin(), rest_transforms_.end(), transforms);
  std::copy(rest_weights_.begin(), rest_weights_.end(), weights);
  for (std::size_t c = 0; c < rest_cameras_.size(); ++c) copy_camera_values(rest_cameras_[c], &cameras[c]);
  double buf[4];
  for (const Target& t : targets_) {
    switch (t.path) {
      case GltfTargetPath::kTranslation:
        sample_gltf_sampler(*t.sampler, false, time, buf);
        transforms[t.slot].position = glm::dvec3(buf[0], buf[1], buf[2]);
        break;
      case GltfTargetPath::kScale:
        sample_gltf_sampler(*t.sampler, false, time, buf);
        transforms[t.slot].scale = glm::dvec3(buf[0], buf[1], buf[2]);
        break;
      case GltfTargetPath::kRotation:
        sample_gltf_sampler(*t.sampler, true, time, buf);
        transforms[t.slot].rotation = glm::dquat(buf[3], buf[0], buf[1], buf[2]);  // stored x, y, z, w
        break;
      case GltfTargetPath::kWeights: sample_gltf_sampler(*t.sampler, false, time, weights + t.weight_offset); break;
      case GltfTargetPath::kCameraProperty: {
        sample_gltf_sampler(*t.sampler, false, time, buf);
        GltfCamera& cam = cameras[t.slot];
        switch (t.property) {
          case GltfCameraProperty::kYfov: cam.yfov = buf[0]; break;
          case GltfCameraProperty::kAspectRatio: cam.aspect_ratio = buf[0]; break;
          case GltfCameraProperty::kPerspectiveZnear:
          case GltfCameraProperty::kOrthoZnear: cam.znear = buf[0]; break;
          case GltfCameraProperty::kPerspectiveZfar:
          case GltfCameraProperty::kOrthoZfar: cam.zfar = buf[0]; break;
          case GltfCameraProperty::kXmag: cam.xmag = buf[0]; break;
          case GltfCameraProperty::kYmag: cam.ymag = buf[0]; break;
        }
        break;
      }
    }
  }
}

}  // namespace pathrail
