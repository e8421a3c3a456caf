// glTF in the `pathrail` verbs (see cmd_gltf.hpp).
#include "cmd_gltf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "budget_options.hpp"
#include "cli_activity.hpp"
#include "cli_output.hpp"
#include "output_stream.hpp"
#include "pathrail/gltf.hpp"

namespace pathrail::cli {

bool is_gltf_filename(const std::string& filename) {
  std::string lower;
  for (char c : filename) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  const auto ends = [&](const std::string& ext) {
    return lower.size() >= ext.size() && lower.compare(lower.size() - ext.size(), ext.size(), ext) == 0;
  };
  return ends(".glb") || ends(".gltf");
}

namespace {
// --up y|z and --unit-scale S (application units per glTF metre); bad values are usage errors.
void parse_axes(const Args& args, GltfUpAxis* up_axis, double* unit_scale) {
  if (auto v = args.value("--up")) {
    if (*v == "y") *up_axis = GltfUpAxis::kYUp;
    else if (*v == "z") *up_axis = GltfUpAxis::kZUp;
    else usage_error("--up must be y or z");
  }
  if (auto v = args.value("--unit-scale")) {
    const auto f = parse_number(*v);
    if (!f || !(*f > 0.0) || !std::isfinite(*f)) usage_error("--unit-scale must be a positive finite number");
    *unit_scale = *f;
  }
}

// The pose's nodes, and the camera nodes it does not move but whose camera it animates (at their
// rest transform), in ascending node index.
std::vector<GltfNodePose> with_camera_nodes(const GltfDocument& doc, const GltfAnimationPose& pose) {
  std::vector<GltfNodePose> nodes = pose.nodes;
  for (const GltfCameraPose& c : pose.cameras) {
    for (std::size_t n = 0; n < doc.nodes.size(); ++n) {
      if (doc.nodes[n].camera != c.camera) continue;
      const int node = static_cast<int>(n);
      if (std::any_of(nodes.begin(), nodes.end(), [&](const GltfNodePose& p) { return p.node == node; })) continue;
      GltfNodePose p;
      p.node = node;
      p.transform = doc.nodes[n].rest;
      nodes.push_back(p);
    }
  }
  std::sort(nodes.begin(), nodes.end(), [](const GltfNodePose& a, const GltfNodePose& b) { return a.node < b.node; });
  return nodes;
}

// The camera values of `node` at the pose (its camera's rest values where not animated), or null
// when the node has no camera. An infinite zfar (absent) is 0, as in the file.
const GltfCamera* camera_values(const GltfDocument& doc, const GltfAnimationPose& pose, int node) {
  const int camera = doc.nodes[static_cast<std::size_t>(node)].camera;
  if (camera < 0) return nullptr;
  for (const GltfCameraPose& c : pose.cameras)
    if (c.camera == camera) return &c.values;
  return &doc.cameras[static_cast<std::size_t>(camera)];
}

// "<animation>/<node>", made unique within the file by the node's index when names repeat.
std::string rail_name(const GltfDocument& doc, std::size_t a, int node, const std::set<std::string>& taken) {
  const std::string& animation = doc.animations[a].name;
  const std::string& node_name = doc.nodes[static_cast<std::size_t>(node)].name;
  std::string name = (animation.empty() ? "animation " + std::to_string(a) : animation) + "/" +
                     (node_name.empty() ? "node " + std::to_string(node) : node_name);
  if (taken.count(name)) name += " #" + std::to_string(a) + "." + std::to_string(node);
  return name;
}

// The nodes an animation moves or whose camera it animates, ascending.
std::set<int> converted_nodes(const GltfDocument& doc, const GltfAnimation& anim) {
  std::set<int> nodes;
  for (const GltfChannel& ch : anim.channels) {
    if (ch.node >= 0 && ch.path != GltfTargetPath::kWeights) nodes.insert(ch.node);
    if (ch.path == GltfTargetPath::kCameraProperty)
      for (std::size_t n = 0; n < doc.nodes.size(); ++n)
        if (doc.nodes[n].camera == ch.camera) nodes.insert(static_cast<int>(n));
  }
  return nodes;
}

}  // namespace

RailFile load_gltf_rail_file(const std::string& filename, const Args* args) {
  GltfReadOptions read_options;
  if (args) parse_axes(*args, &read_options.up_axis, &read_options.unit_scale);
  Result<GltfDocument> doc = read_gltf_file(filename, read_options);
  if (!doc) input_error(file_error_line(filename, doc.status()));
  for (const std::string& w : doc->warnings) print_error_line(filename + ": warning: " + w);
  RailFile file;
  std::set<std::string> taken;
  for (std::size_t a = 0; a < doc->animations.size(); ++a) {
    for (int node : converted_nodes(doc.value(), doc->animations[a])) {
      Result<GltfRail> rail = gltf_node_to_rail(doc.value(), a, node);
      if (!rail) input_error(filename + ": " + rail.status().to_string());
      const std::string name = rail_name(doc.value(), a, node, taken);
      taken.insert(name);
      for (const std::string& w : rail->warnings)
        print_error_line(filename + ": warning: animations[" + std::to_string(a) + "], node " + std::to_string(node) + ": " + w);
      rail->path.name = rail->rail.name = rail->rail.path = name;
      file.paths.push_back(std::move(rail->path));
      file.rails.push_back(std::move(rail->rail));
    }
  }
  if (file.rails.empty()) input_error(filename + ": animations: nothing in the file is animated (no node to make a rail of)");
  return file;
}

void write_rails_gltf(const RailSet& set, const std::string& filename) {
  const Status s = write_gltf_file(set, filename);
  if (!s) input_error(filename + ": " + s.to_string());
}

int convert_to_gltf(const Args& args, const std::string& filename) {
  GltfExportOptions options;
  if (auto v = args.value("--fps")) {
    const auto f = parse_number(*v);
    if (!f || !(*f > 0.0) || !std::isfinite(*f)) usage_error("--fps must be a positive number");
    options.fps = *f;
  }
  if (auto v = args.value("--max-keys")) options.max_keys = static_cast<std::size_t>(parse_count(*v, "--max-keys"));
  if (auto v = args.value("--keys")) {
    if (*v != "cubic" && *v != "sampled") usage_error("--keys must be cubic or sampled");
    options.dcc_safe = *v == "sampled";
  }
  parse_axes(args, &options.up_axis, &options.unit_scale);
  const BuildOptions budgets = build_budget_options(args);
  const RailFile file = load_rail_file(filename);
  doing(filename, "building rails");
  Result<RailSet> set = build_rail_set(file.paths, file.rails, budgets);
  if (!set) input_error(filename + ": " + set.status().to_string());
  const std::optional<std::string> out = args.value("-o");
  if (!out) {
    options.binary = false;
    Result<std::string> text = export_gltf(set.value(), options);
    if (!text) input_error(filename + ": " + text.status().to_string());
    emit(std::nullopt, text.value());
    return kExitOk;
  }
  if (!is_gltf_filename(*out)) usage_error("-o " + *out + ": a glTF output must end in .glb or .gltf");
  const Status s = write_gltf_file(set.value(), *out, options);
  if (!s) input_error(filename + ": " + s.to_string());
  return kExitOk;
}

int sample_gltf(const Args& args, const std::string& filename, double fps, std::optional<double> start,
                long long frames, std::optional<double> duration, const std::string& format) {
  GltfReadOptions read_options;
  parse_axes(args, &read_options.up_axis, &read_options.unit_scale);
  unsigned long long max_rows = kDefaultMaxGltfRows;
  if (auto v = args.value("--max-rows")) max_rows = static_cast<unsigned long long>(parse_count(*v, "--max-rows"));
  doing(filename, "reading the glTF file");
  Result<GltfDocument> doc = read_gltf_file(filename, read_options);
  if (!doc) input_error(file_error_line(filename, doc.status()));
  for (const std::string& w : doc->warnings) print_error_line(filename + ": warning: " + w);
  if (doc->animations.empty()) input_error(filename + ": animations: the file has no animation");
  int index = 0;
  if (auto a = args.value("--animation")) {
    index = doc->find_animation(*a);
    const std::vector<std::size_t> named = doc->animations_named(*a);
    if (named.size() > 1) {
      std::string list;
      for (std::size_t i : named) list += (list.empty() ? "" : ", ") + std::string("animations[") + std::to_string(i) + "]";
      input_error(filename + ": animations: " + std::to_string(named.size()) + " animations are named '" + *a + "' (" + list +
                  "); choose one with --animation INDEX");
    }
    if (index < 0) input_error(filename + ": animations: no animation named or numbered '" + *a + "'");
  } else if (doc->animations.size() > 1) {
    input_error(filename + ": animations: the file has " + std::to_string(doc->animations.size()) +
                " animations; choose one with --animation NAME|INDEX");
  }
  const GltfAnimation& anim = doc->animations[static_cast<std::size_t>(index)];
  const double t0 = start.value_or(0.0);
  if (frames < 0) {
    const double last = std::floor(duration.value_or(anim.duration) * fps + 1e-9);
    if (!(last < 1e8)) usage_error("too many frames (more than 1e8)");
    frames = static_cast<long long>(last) + 1;
  }
  if (frames > 100000000) usage_error("too many frames (more than 1e8)");
  // --camera: yfov, znear, zfar appended, on the rows of camera nodes (also those that only zoom);
  // other nodes' rows leave them empty.
  const bool camera = args.has("--camera");
  // The budget: frames x (animated nodes + animated cameras), refused before any work.
  {
    const GltfAnimationPose pose = sample_gltf_animation(doc.value(), static_cast<std::size_t>(index), t0);
    const std::size_t nodes = camera ? with_camera_nodes(doc.value(), pose).size() : pose.nodes.size();
    const unsigned long long per_frame = static_cast<unsigned long long>(nodes + pose.cameras.size());
    unsigned long long rows = 0;
    if (__builtin_mul_overflow(static_cast<unsigned long long>(frames), per_frame, &rows) || rows > max_rows)
      input_error(filename + ": " + "animations[" + std::to_string(index) + "]: " + std::to_string(frames) + " frames x " +
                  std::to_string(per_frame) + " animated nodes and cameras = " + std::to_string(rows) +
                  " rows, more than the budget of " + std::to_string(max_rows) + " (--max-rows N raises it)");
  }
  std::vector<std::string> columns = {"frame", "time", "node", "px", "py", "pz", "qx", "qy", "qz", "qw", "sx", "sy", "sz"};
  if (camera) columns.insert(columns.end(), {"yfov", "znear", "zfar"});
  const bool json = format == "json";
  // Streamed: each frame's rows are written as they are sampled (bounded memory).
  OutputStream out(args.value("-o"));
  std::string line;
  if (json) {
    line = "{\"columns\": [";
    for (const std::string& c : columns) line += json_string(c) + ", ";
    line += "\"weights\"], \"rows\": [";
  } else {
    for (std::size_t c = 0; c < columns.size(); ++c) line += (c ? "," : "") + columns[c];
    line += "\n";
  }
  out.write(line);
  bool first_row = true;
  std::vector<double> row;
  for (long long k = 0; k < frames; ++k) {
    const double time = t0 + static_cast<double>(k) / fps;
    const GltfAnimationPose pose = sample_gltf_animation(doc.value(), static_cast<std::size_t>(index), time);
    const std::vector<GltfNodePose> nodes = camera ? with_camera_nodes(doc.value(), pose) : pose.nodes;
    for (const GltfNodePose& p : nodes) {
      const Transform& x = p.transform;
      row = {static_cast<double>(k), time, static_cast<double>(p.node), x.position.x, x.position.y,
             x.position.z, x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w, x.scale.x, x.scale.y,
             x.scale.z};
      const GltfCamera* values = camera ? camera_values(doc.value(), pose, p.node) : nullptr;
      if (values) row.insert(row.end(), {values->yfov, values->znear, values->zfar});
      line.clear();
      if (json) {
        line += first_row ? "\n  [" : ",\n  [";
        first_row = false;
        for (double v : row) line += format_number(v) + ", ";
        line += "[";
        for (std::size_t i = 0; i < p.weights.size(); ++i) line += (i ? ", " : "") + format_number(p.weights[i]);
        line += "]]";
      } else {
        for (std::size_t c = 0; c < row.size(); ++c) line += (c ? "," : "") + format_number(row[c]);
        line += camera && !values ? ",,,\n" : "\n";
      }
      out.write(line);
    }
  }
  if (json) out.write("\n]}\n");
  out.finish();
  return kExitOk;
}

}  // namespace pathrail::cli
