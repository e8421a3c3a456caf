// glTF in the `pathrail` verbs (see cmd_gltf.hpp).
#include "cmd_gltf.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_activity.hpp"
#include "cli_output.hpp"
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
}  // namespace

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
  parse_axes(args, &options.up_axis, &options.unit_scale);
  const RailFile file = load_rail_file(filename);
  doing(filename, "building rails");
  Result<RailSet> set = build_rail_set(file.paths, file.rails);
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
  if (args.has("--rail")) usage_error("--rail is for rail files; a glTF file takes --animation NAME|INDEX");
  GltfReadOptions read_options;
  parse_axes(args, &read_options.up_axis, &read_options.unit_scale);
  doing(filename, "reading the glTF file");
  Result<GltfDocument> doc = read_gltf_file(filename, read_options);
  if (!doc) input_error(file_error_line(filename, doc.status()));
  for (const std::string& w : doc->warnings) print_error_line(filename + ": warning: " + w);
  if (doc->animations.empty()) input_error(filename + ": animations: the file has no animation");
  int index = 0;
  if (auto a = args.value("--animation")) {
    index = doc->find_animation(*a);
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
  const std::vector<std::string> columns = {"frame", "time", "node", "px", "py", "pz", "qx", "qy", "qz", "qw", "sx", "sy", "sz"};
  Table table;
  table.columns = columns;
  std::string json = "{\"columns\": [";
  for (const std::string& c : columns) json += json_string(c) + ", ";
  json += "\"weights\"], \"rows\": [";
  bool first_row = true;
  for (long long k = 0; k < frames; ++k) {
    const double time = t0 + static_cast<double>(k) / fps;
    const GltfAnimationPose pose = sample_gltf_animation(doc.value(), static_cast<std::size_t>(index), time);
    for (const GltfNodePose& p : pose.nodes) {
      const Transform& x = p.transform;
      std::vector<double> row = {static_cast<double>(k), time, static_cast<double>(p.node), x.position.x, x.position.y,
                                 x.position.z, x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w, x.scale.x, x.scale.y,
                                 x.scale.z};
      if (format == "json") {
        json += first_row ? "\n  [" : ",\n  [";
        first_row = false;
        for (double v : row) json += format_number(v) + ", ";
        json += "[";
        for (std::size_t i = 0; i < p.weights.size(); ++i) json += (i ? ", " : "") + format_number(p.weights[i]);
        json += "]]";
      } else {
        table.rows.push_back(std::move(row));
      }
    }
  }
  json += "\n]}\n";
  emit(args.value("-o"), format == "csv" ? table.to_csv() : json);
  return kExitOk;
}

}  // namespace pathrail::cli
