// pathrail inspect FILE.glb|.gltf [--json]: what a glTF asset animates (see cmd_gltf.hpp).
#include <cstddef>
#include <cstdio>
#include <string>

#include "cmd_gltf.hpp"
#include "cli_output.hpp"
#include "pathrail/gltf.hpp"

namespace pathrail::cli {

namespace {

// What a channel drives: "node 3 rotation" or "camera 0 yfov".
std::string target_of(const GltfChannel& ch) {
  if (ch.path != GltfTargetPath::kCameraProperty)
    return "node " + std::to_string(ch.node) + " " + gltf_target_path_name(ch.path);
  const std::size_t slash = ch.pointer.find_last_of('/');
  return "camera " + std::to_string(ch.camera) + " " + (slash == std::string::npos ? ch.pointer : ch.pointer.substr(slash + 1));
}

std::string label(const std::string& kind, std::size_t index, const std::string& name) {
  return kind + " " + std::to_string(index) + (name.empty() ? "" : " " + json_string(name));
}

std::string text_report(const std::string& filename, const GltfDocument& doc) {
  std::string out = filename + ": glTF 2.0, " + std::to_string(doc.nodes.size()) + " nodes, " +
                    std::to_string(doc.cameras.size()) + " cameras, " + std::to_string(doc.animations.size()) +
                    " animations\n";
  for (std::size_t a = 0; a < doc.animations.size(); ++a) {
    const GltfAnimation& anim = doc.animations[a];
    out += label("animation", a, anim.name) + ": duration " + format_number(anim.duration) + " s, " +
           std::to_string(anim.channels.size()) + " channels\n";
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
      const GltfChannel& ch = anim.channels[c];
      const GltfSampler& s = anim.samplers[ch.sampler];
      out += "  channel " + std::to_string(c) + ": " + target_of(ch) + ", " + gltf_interpolation_name(s.interpolation) +
             ", " + std::to_string(s.key_count()) + " keys, " + format_number(s.times.front()) + " .. " +
             format_number(s.times.back()) + " s\n";
    }
  }
  for (std::size_t n = 0; n < doc.nodes.size(); ++n) {
    const GltfNode& node = doc.nodes[n];
    std::string animated;
    for (std::size_t a = 0; a < doc.animations.size(); ++a)
      for (const GltfChannel& ch : doc.animations[a].channels)
        if (ch.node == static_cast<int>(n) || (node.camera >= 0 && ch.camera == node.camera)) {
          animated += (animated.empty() ? "" : ", ") + std::to_string(a);
          break;
        }
    out += label("node", n, node.name) + ":" + (node.camera >= 0 ? " camera " + std::to_string(node.camera) + "," : "") +
           (node.mesh >= 0 ? " mesh " + std::to_string(node.mesh) + "," : "") +
           (animated.empty() ? " not animated" : " animated by " + animated) + "\n";
  }
  for (std::size_t c = 0; c < doc.cameras.size(); ++c) {
    const GltfCamera& cam = doc.cameras[c];
    out += label("camera", c, cam.name) + ": " +
           (cam.perspective ? "perspective, yfov " + format_number(cam.yfov) + ", znear " + format_number(cam.znear) +
                                  ", zfar " + (cam.zfar > 0.0 ? format_number(cam.zfar) : std::string("infinite"))
                            : "orthographic, xmag " + format_number(cam.xmag) + ", ymag " + format_number(cam.ymag)) +
           "\n";
  }
  return out;
}

std::string json_report(const GltfDocument& doc) {
  JsonOut j;
  j.begin_object().key("nodes").value(doc.nodes.size()).key("animations").begin_array();
  for (const GltfAnimation& anim : doc.animations) {
    j.begin_object().key("name").value(anim.name).key("duration").value(anim.duration).key("channels").begin_array();
    for (const GltfChannel& ch : anim.channels) {
      const GltfSampler& s = anim.samplers[ch.sampler];
      j.begin_object().key("target").value(target_of(ch)).key("interpolation").value(gltf_interpolation_name(s.interpolation));
      j.key("keys").value(s.key_count()).key("first_time").value(s.times.front()).key("last_time").value(s.times.back());
      j.end_object();
    }
    j.end_array().end_object();
  }
  j.end_array().key("node_list").begin_array();
  for (const GltfNode& node : doc.nodes) {
    j.begin_object().key("name").value(node.name).key("camera").value(node.camera).key("mesh").value(node.mesh).end_object();
  }
  j.end_array().key("cameras").begin_array();
  for (const GltfCamera& cam : doc.cameras) {
    j.begin_object().key("name").value(cam.name).key("type").value(cam.perspective ? "perspective" : "orthographic");
    if (cam.perspective) {
      j.key("yfov").value(cam.yfov).key("znear").value(cam.znear).key("zfar");
      if (cam.zfar > 0.0) j.value(cam.zfar);
      else j.null();
    } else {
      j.key("xmag").value(cam.xmag).key("ymag").value(cam.ymag).key("znear").value(cam.znear).key("zfar").value(cam.zfar);
    }
    j.end_object();
  }
  j.end_array().end_object();
  return j.str() + "\n";
}

}  // namespace

int inspect_gltf(const Args& args, const std::string& filename) {
  for (const char* flag : {"--tol", "--max-rail-segments", "--max-follow-work"})
    if (args.has(flag)) usage_error(std::string(flag) + " is for rail files");
  Result<GltfDocument> doc = read_gltf_file(filename);
  if (!doc) input_error(file_error_line(filename, doc.status()));
  for (const std::string& w : doc->warnings) print_error_line(filename + ": warning: " + w);
  emit(std::nullopt, args.has("--json") ? json_report(doc.value()) : text_report(filename, doc.value()));
  return kExitOk;
}

}  // namespace pathrail::cli
