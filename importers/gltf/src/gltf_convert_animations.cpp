// Animations out of tinygltf's model and the pre-pass's pointer channels (gltf_loader.hpp): every
// channel in file order resolved to its target and checked (one channel per target, one kind of
// target per sampler), then every sampler read with the layout its channels need.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gltf_loader.hpp"

namespace pathrail::gltf_loader {

namespace {

// ----- KHR_animation_pointer pointers ------------------------------------------------------------

// What a pointer targets: a property pathrail animates, one it does not (a warning; the channel is
// ignored), or something that cannot be (an error).
enum class PointerVerdict { kAnimated, kIgnored, kError };

std::vector<std::string> pointer_tokens(const std::string& pointer) {
  std::vector<std::string> parts;
  std::size_t pos = 1;
  while (true) {
    const std::size_t next = pointer.find('/', pos);
    parts.push_back(pointer.substr(pos, next == std::string::npos ? std::string::npos : next - pos));
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return parts;
}

// A decimal index without leading zeros, at most 9 digits.
bool parse_index(const std::string& s, std::size_t* out) {
  if (s.empty() || s.size() > 9 || (s.size() > 1 && s[0] == '0')) return false;
  std::size_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  *out = v;
  return true;
}

// "/nodes/N/translation" (rotation, scale, weights): a plain node channel.
PointerVerdict node_pointer(const std::vector<std::string>& parts, std::size_t i, const GltfDocument& doc, GltfChannel* ch,
                            std::string* why) {
  if (i >= doc.nodes.size()) {
    *why = "node " + std::to_string(i) + " does not exist";
    return PointerVerdict::kError;
  }
  if (parts.size() == 3) {
    static const std::pair<const char*, GltfTargetPath> kPaths[] = {{"translation", GltfTargetPath::kTranslation},
                                                                    {"rotation", GltfTargetPath::kRotation},
                                                                    {"scale", GltfTargetPath::kScale},
                                                                    {"weights", GltfTargetPath::kWeights}};
    for (const auto& p : kPaths)
      if (parts[2] == p.first) {
        ch->node = static_cast<int>(i);
        ch->path = p.second;
        return PointerVerdict::kAnimated;
      }
  }
  *why = "this node property is not animated by pathrail";
  return PointerVerdict::kIgnored;
}

// "/cameras/N/perspective/yfov"-style: a camera property of the camera's own projection, one the
// camera has (aspectRatio and zfar may be absent).
PointerVerdict camera_pointer(const std::vector<std::string>& parts, std::size_t i, const GltfDocument& doc, GltfChannel* ch,
                              std::string* why) {
  if (i >= doc.cameras.size()) {
    *why = "camera " + std::to_string(i) + " does not exist";
    return PointerVerdict::kError;
  }
  const GltfCamera& cam = doc.cameras[i];
  struct Prop {
    const char* kind;
    const char* name;
    GltfCameraProperty property;
  };
  static const Prop kProps[] = {{"perspective", "yfov", GltfCameraProperty::kYfov},
                                {"perspective", "aspectRatio", GltfCameraProperty::kAspectRatio},
                                {"perspective", "znear", GltfCameraProperty::kPerspectiveZnear},
                                {"perspective", "zfar", GltfCameraProperty::kPerspectiveZfar},
                                {"orthographic", "xmag", GltfCameraProperty::kXmag},
                                {"orthographic", "ymag", GltfCameraProperty::kYmag},
                                {"orthographic", "znear", GltfCameraProperty::kOrthoZnear},
                                {"orthographic", "zfar", GltfCameraProperty::kOrthoZfar}};
  for (const Prop& p : kProps) {
    if (parts[2] != p.kind || parts[3] != p.name) continue;
    if ((parts[2] == "perspective") != cam.perspective) {
      *why = "camera " + std::to_string(i) + " is not " + parts[2];
      return PointerVerdict::kError;
    }
    if ((p.property == GltfCameraProperty::kAspectRatio && cam.aspect_ratio == 0.0) ||
        (p.property == GltfCameraProperty::kPerspectiveZfar && cam.zfar == 0.0)) {
      *why = "camera " + std::to_string(i) + " has no " + parts[3] + " to animate";
      return PointerVerdict::kError;
    }
    ch->camera = static_cast<int>(i);
    ch->path = GltfTargetPath::kCameraProperty;
    ch->property = p.property;
    return PointerVerdict::kAnimated;
  }
  *why = "this property is not animated by pathrail";
  return PointerVerdict::kIgnored;
}

// Parses "/cameras/N/perspective/yfov"-style and "/nodes/N/rotation"-style pointers into `ch`; for
// the others, *why says why not.
PointerVerdict parse_pointer(const std::string& pointer, const GltfDocument& doc, GltfChannel* ch, std::string* why) {
  if (pointer.empty() || pointer[0] != '/') {
    *why = "not a JSON pointer";
    return PointerVerdict::kError;
  }
  const std::vector<std::string> parts = pointer_tokens(pointer);
  std::size_t i = 0;
  if (parts.size() >= 3 && parts[0] == "nodes" && parse_index(parts[1], &i)) return node_pointer(parts, i, doc, ch, why);
  if (parts.size() == 4 && parts[0] == "cameras" && parse_index(parts[1], &i)) return camera_pointer(parts, i, doc, ch, why);
  *why = "this property is not animated by pathrail";
  return PointerVerdict::kIgnored;
}

// ----- channels ----------------------------------------------------------------------------------

// One channel as the file has it: from tinygltf (a node channel) or from the pre-pass (no node).
struct ChannelSource {
  std::size_t file_index = 0;
  int sampler = -1;
  int node = -1;
  std::string path;     // translation | rotation | scale | weights | pointer
  std::string pointer;  // KHR_animation_pointer
};

// The layout each sampler is read with (fixed by the first channel that uses it).
struct Layout {
  bool used = false;
  GltfTargetPath path = GltfTargetPath::kTranslation;
  std::size_t targets = 1;
  std::size_t first_channel = 0;
};

// What the channels so far animate: (node, path) and (camera, property) -> file index of the channel.
struct Targets {
  std::map<std::pair<int, int>, std::size_t> nodes;
  std::map<std::pair<int, int>, std::size_t> cameras;
};

// The channel's KHR_animation_pointer pointer, or nullptr when it has none.
const json* animation_pointer(const json& target) {
  if (target.contains("extensions") && target["extensions"].is_object() &&
      target["extensions"].contains("KHR_animation_pointer") && target["extensions"]["KHR_animation_pointer"].is_object() &&
      target["extensions"]["KHR_animation_pointer"].contains("pointer"))
    return &target["extensions"]["KHR_animation_pointer"]["pointer"];
  return nullptr;
}

// Every channel of animation `a` in file order: the ones tinygltf read, and the pointer channels
// read here (a channel with neither a node nor a pointer is ignored with a warning).
Status gather_sources(const tinygltf::Animation& anim, std::size_t a, const std::string& aw, const Prepass& pre,
                      ImportReport* report, std::vector<ChannelSource>* sources) {
  for (std::size_t k = 0; k < anim.channels.size(); ++k) {
    const tinygltf::AnimationChannel& c = anim.channels[k];
    sources->push_back({pre.kept_channels[a][k], c.sampler, c.target_node, c.target_path, {}});
  }
  for (const PointerChannel& pc : pre.pointer_channels) {
    if (pc.animation != a) continue;
    ChannelSource s;
    s.file_index = pc.file_index;
    s.sampler = pc.channel["sampler"].get<int>();
    s.path = pc.channel["target"]["path"].get<std::string>();
    const std::string cw = aw + "." + idx("channels", pc.file_index) + ".target";
    if (s.path != "pointer") {
      report->warn(cw, "channel without a node ignored");
      continue;
    }
    const json* p = animation_pointer(pc.channel["target"]);
    if (!p || !p->is_string())
      return fail(ErrorCode::kMissingField, cw + ".extensions.KHR_animation_pointer.pointer", "missing or not a string");
    s.pointer = p->get<std::string>();
    sources->push_back(std::move(s));
  }
  std::sort(sources->begin(), sources->end(),
            [](const ChannelSource& x, const ChannelSource& y) { return x.file_index < y.file_index; });
  return Status();
}

// The channel's sampler (in range) and target: a pointer parsed (*ignored when pathrail does not
// animate its property), or a node and path.
Status resolve_channel(const ChannelSource& s, const std::string& cw, std::size_t sampler_count, const GltfDocument& doc,
                       ImportReport* report, GltfChannel* ch, bool* ignored) {
  *ignored = false;
  if (s.sampler < 0 || static_cast<std::size_t>(s.sampler) >= sampler_count)
    return fail(ErrorCode::kOutOfRange, cw + ".sampler",
                "sampler " + std::to_string(s.sampler) + " does not exist (" + std::to_string(sampler_count) + " samplers)");
  ch->sampler = static_cast<std::size_t>(s.sampler);
  ch->file_index = s.file_index;
  ch->pointer = s.pointer;
  if (!s.pointer.empty()) {
    std::string why;
    const PointerVerdict verdict = parse_pointer(s.pointer, doc, ch, &why);
    if (verdict == PointerVerdict::kAnimated) return Status();
    const std::string where = cw + ".target.extensions.KHR_animation_pointer.pointer";
    if (verdict == PointerVerdict::kError) return fail(ErrorCode::kOutOfRange, where, "'" + s.pointer + "': " + why);
    report->warn(where, "'" + s.pointer + "': " + why + "; channel ignored");
    *ignored = true;
    return Status();
  }
  if (s.node < 0 || static_cast<std::size_t>(s.node) >= doc.nodes.size())
    return fail(ErrorCode::kOutOfRange, cw + ".target.node", "node " + std::to_string(s.node) + " does not exist");
  ch->node = s.node;
  if (s.path == "translation") ch->path = GltfTargetPath::kTranslation;
  else if (s.path == "rotation") ch->path = GltfTargetPath::kRotation;
  else if (s.path == "scale") ch->path = GltfTargetPath::kScale;
  else if (s.path == "weights") ch->path = GltfTargetPath::kWeights;
  else return fail(ErrorCode::kUnknownValue, cw + ".target.path", "'" + s.path + "' is not translation, rotation, scale or weights");
  return Status();
}

// A node target: TRS (no matrix), morph targets for weights (*target_count of them), and no other
// channel on the same node and path.
Status claim_node_target(const ChannelSource& s, const std::string& cw, const GltfChannel& ch, const GltfDocument& doc,
                         Targets* targets, std::size_t* target_count) {
  const GltfNode& node = doc.nodes[static_cast<std::size_t>(ch.node)];
  const std::string tw = s.pointer.empty() ? cw + ".target.node" : cw + ".target.extensions.KHR_animation_pointer.pointer";
  if (node.has_matrix)
    return fail(ErrorCode::kUnsupported, tw, "node " + std::to_string(ch.node) + " has a matrix; animated nodes must use TRS");
  if (ch.path == GltfTargetPath::kWeights) {
    if (node.morph_targets == 0)
      return fail(ErrorCode::kUnsupported, tw, "node " + std::to_string(ch.node) + " has no morph targets to weight");
    *target_count = node.morph_targets;
  }
  const auto key = std::make_pair(ch.node, static_cast<int>(ch.path));
  if (const auto it = targets->nodes.find(key); it != targets->nodes.end())
    return fail(ErrorCode::kDuplicateName, cw + ".target",
                "node " + std::to_string(ch.node) + " " + gltf_target_path_name(ch.path) + " is already animated by channels[" +
                    std::to_string(it->second) + "]");
  targets->nodes[key] = s.file_index;
  return Status();
}

// A camera target: no other channel on the same camera property.
Status claim_camera_target(const ChannelSource& s, const std::string& cw, const GltfChannel& ch, Targets* targets) {
  const auto key = std::make_pair(ch.camera, static_cast<int>(ch.property));
  if (const auto it = targets->cameras.find(key); it != targets->cameras.end())
    return fail(ErrorCode::kDuplicateName, cw + ".target",
                "'" + s.pointer + "' is already animated by channels[" + std::to_string(it->second) + "]");
  targets->cameras[key] = s.file_index;
  return Status();
}

// The sampler's layout: fixed by its first channel; a later channel must want the same.
Status claim_layout(const ChannelSource& s, const std::string& cw, const GltfChannel& ch, std::size_t target_count,
                    Layout* layout) {
  if (!layout->used) {
    *layout = {true, ch.path, target_count, s.file_index};
    return Status();
  }
  if (layout->path != ch.path || layout->targets != target_count)
    return fail(ErrorCode::kUnsupported, cw + ".sampler",
                "sampler " + std::to_string(ch.sampler) + " is shared with channels[" + std::to_string(layout->first_channel) +
                    "] for a different kind of target");
  return Status();
}

// Every channel resolved and claimed, into *channels; *layouts gets each sampler's layout.
Status convert_channels(const std::vector<ChannelSource>& sources, const std::string& aw, std::size_t sampler_count,
                        const GltfDocument& doc, ImportReport* report, std::vector<GltfChannel>* channels,
                        std::vector<Layout>* layouts) {
  Targets targets;
  for (const ChannelSource& s : sources) {
    const std::string cw = aw + "." + idx("channels", s.file_index);
    GltfChannel ch;
    bool ignored = false;
    if (Status st = resolve_channel(s, cw, sampler_count, doc, report, &ch, &ignored); !st) return st;
    if (ignored) continue;
    std::size_t target_count = 1;
    if (ch.node >= 0) {
      if (Status st = claim_node_target(s, cw, ch, doc, &targets, &target_count); !st) return st;
    } else {
      if (Status st = claim_camera_target(s, cw, ch, &targets); !st) return st;
    }
    if (Status st = claim_layout(s, cw, ch, target_count, &(*layouts)[ch.sampler]); !st) return st;
    channels->push_back(std::move(ch));
  }
  return Status();
}

// ----- samplers ----------------------------------------------------------------------------------

Status parse_interpolation(const tinygltf::AnimationSampler& src, const std::string& sw, GltfSampler* dst) {
  if (src.interpolation == "LINEAR") dst->interpolation = GltfInterpolation::kLinear;
  else if (src.interpolation == "STEP") dst->interpolation = GltfInterpolation::kStep;
  else if (src.interpolation == "CUBICSPLINE") dst->interpolation = GltfInterpolation::kCubicSpline;
  else return fail(ErrorCode::kUnknownValue, sw + ".interpolation", "'" + src.interpolation + "' is not LINEAR, STEP or CUBICSPLINE");
  return Status();
}

// Input: SCALAR float with min/max, finite, >= 0, strictly increasing; CUBICSPLINE needs 2 keys.
Status read_input(const tinygltf::Model& m, const tinygltf::AnimationSampler& src, const std::string& sw,
                  const GltfReadOptions& options, GltfSampler* dst, std::size_t* keys) {
  const tinygltf::Accessor* in_acc = nullptr;
  if (Status st = read_accessor(m, src.input, sw + ".input", {TINYGLTF_TYPE_SCALAR, false, false}, options.max_keys,
                                &dst->times, keys, &in_acc);
      !st)
    return st;
  if (in_acc->minValues.size() != 1 || in_acc->maxValues.size() != 1)
    return fail(ErrorCode::kMissingField, sw + ".input",
                idx("accessors", static_cast<std::size_t>(src.input)) + " has no min/max (required for animation input)");
  for (std::size_t k = 0; k < *keys; ++k) {
    const double t = dst->times[k];
    if (!std::isfinite(t)) return fail(ErrorCode::kNotFinite, sw + ".input", "time at key " + std::to_string(k) + " is not finite");
    if (t < 0.0) return fail(ErrorCode::kOutOfRange, sw + ".input", "negative time at key " + std::to_string(k));
    if (k > 0 && !(t > dst->times[k - 1]))
      return fail(ErrorCode::kNotIncreasing, sw + ".input", "times not increasing at key " + std::to_string(k));
  }
  if (dst->interpolation == GltfInterpolation::kCubicSpline && *keys < 2)
    return fail(ErrorCode::kTooFewPoints, sw + ".input", "CUBICSPLINE needs at least 2 keys, got " + std::to_string(*keys));
  return Status();
}

// The accessor format and numbers per element an output of this layout has.
void output_format(const Layout& layout, AccessorRule* rule, std::size_t* components) {
  *rule = {TINYGLTF_TYPE_VEC3, false, false};
  *components = 3;
  switch (layout.path) {
    case GltfTargetPath::kTranslation:
    case GltfTargetPath::kScale: break;
    case GltfTargetPath::kRotation:
      *rule = {TINYGLTF_TYPE_VEC4, true, false};
      *components = 4;
      break;
    case GltfTargetPath::kWeights:
      *rule = {TINYGLTF_TYPE_SCALAR, true, false};
      *components = layout.targets;
      break;
    case GltfTargetPath::kCameraProperty:
      *rule = {TINYGLTF_TYPE_SCALAR, true, true};
      *components = 1;
      break;
  }
}

// Every key's rotation (the middle element of a CUBICSPLINE key) within the spec's unit tolerance.
Status check_unit_rotations(const std::vector<double>& raw, std::size_t keys, bool cubic, const std::string& sw) {
  for (std::size_t k = 0; k < keys; ++k) {
    const double* q = raw.data() + (cubic ? 3 * k + 1 : k) * 4;
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::fabs(len - 1.0) <= 0.00769))
      return fail(ErrorCode::kOutOfRange, sw + ".output",
                  "rotation at key " + std::to_string(k) + " is not a unit quaternion (length " + std::to_string(len) + ")");
  }
  return Status();
}

// Output: the layout's format, one element per key (three for CUBICSPLINE; times the morph targets
// for weights), finite; rotations unit.
Status read_output(const tinygltf::Model& m, const tinygltf::AnimationSampler& src, const std::string& sw,
                   const Layout& layout, std::size_t keys, const GltfReadOptions& options, GltfSampler* dst) {
  const bool cubic = dst->interpolation == GltfInterpolation::kCubicSpline;
  AccessorRule rule{TINYGLTF_TYPE_VEC3, false, false};
  std::size_t components = 3;
  output_format(layout, &rule, &components);
  std::size_t elements = 0;
  std::vector<double> raw;
  std::uint64_t limit = 0;
  checked_mul(static_cast<std::uint64_t>(options.max_keys) * 3, static_cast<std::uint64_t>(components), &limit);
  if (Status st = read_accessor(m, src.output, sw + ".output", rule, static_cast<std::size_t>(limit), &raw, &elements); !st)
    return st;
  // Elements are scalars for weights (targets per key), vectors otherwise (one per key).
  const std::uint64_t per_key = layout.path == GltfTargetPath::kWeights ? layout.targets : 1;
  const std::uint64_t expected = static_cast<std::uint64_t>(keys) * (cubic ? 3 : 1) * per_key;
  if (elements != expected)
    return fail(ErrorCode::kBadCount, sw + ".output",
                "count " + std::to_string(elements) + ", expected " + std::to_string(expected) + " (" + (cubic ? "3 x " : "") +
                    std::to_string(keys) + " keys" + (per_key > 1 ? " x " + std::to_string(per_key) + " morph targets" : "") +
                    ")");
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (!std::isfinite(raw[i]))
      return fail(ErrorCode::kNotFinite, sw + ".output", "value " + std::to_string(i / components) + " is not finite");
  if (layout.path == GltfTargetPath::kRotation) {
    if (Status st = check_unit_rotations(raw, keys, cubic, sw); !st) return st;
  }
  dst->values = std::move(raw);
  dst->components = components;
  return Status();
}

// Sampler si: interpolation, input (which extends the animation's duration), then, when a channel
// uses it, output; an unused sampler is a warning.
Status convert_sampler(const tinygltf::Model& m, const tinygltf::AnimationSampler& src, const std::string& sw,
                       const Layout& layout, const GltfReadOptions& options, ImportReport* report, GltfSampler* dst,
                       double* duration) {
  if (Status st = parse_interpolation(src, sw, dst); !st) return st;
  dst->input_accessor = src.input;
  dst->output_accessor = src.output;
  std::size_t keys = 0;
  if (Status st = read_input(m, src, sw, options, dst, &keys); !st) return st;
  *duration = std::max(*duration, dst->times.back());
  if (!layout.used) {
    report->warn(sw, "not used by any channel");
    return Status();
  }
  return read_output(m, src, sw, layout, keys, options, dst);
}

Status convert_animation(const tinygltf::Model& m, std::size_t a, const Prepass& pre, const GltfReadOptions& options,
                         const GltfDocument& doc, ImportReport* report, GltfAnimation* out) {
  const tinygltf::Animation& anim = m.animations[a];
  const std::string aw = idx("animations", a);
  if (anim.samplers.size() != pre.sampler_counts[a] || anim.channels.size() != pre.kept_channels[a].size())
    return fail(ErrorCode::kParseError, aw, "tinygltf dropped channels or samplers");
  out->name = anim.name;
  out->samplers.resize(anim.samplers.size());

  std::vector<ChannelSource> sources;
  if (Status st = gather_sources(anim, a, aw, pre, report, &sources); !st) return st;
  std::vector<Layout> layouts(anim.samplers.size());
  if (Status st = convert_channels(sources, aw, anim.samplers.size(), doc, report, &out->channels, &layouts); !st) return st;
  for (std::size_t si = 0; si < anim.samplers.size(); ++si) {
    const std::string sw = aw + "." + idx("samplers", si);
    if (Status st = convert_sampler(m, anim.samplers[si], sw, layouts[si], options, report, &out->samplers[si], &out->duration);
        !st)
      return st;
  }
  return Status();
}

}  // namespace

Status convert_animations(const tinygltf::Model& m, const Prepass& pre, const GltfReadOptions& options, GltfDocument* doc,
                          ImportReport* report) {
  if (m.animations.size() != pre.kept_channels.size())
    return fail(ErrorCode::kParseError, "animations", "tinygltf read a different number of animations");
  for (std::size_t a = 0; a < m.animations.size(); ++a) {
    GltfAnimation out;
    if (Status st = convert_animation(m, a, pre, options, *doc, report, &out); !st) return st;
    doc->animations.push_back(std::move(out));
  }
  return Status();
}

}  // namespace pathrail::gltf_loader
