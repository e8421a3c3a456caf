#include "svg_export.hpp"

#include "cli_activity.hpp"

#include <optional>

#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/path_builder.hpp"

namespace pathrail::cli {

const std::vector<std::string>& svg_value_flags() {
  static const std::vector<std::string> flags = {"--plane", "--layers", "--path", "--tolerance", "--width"};
  return flags;
}

SvgLayers parse_svg_layers(const std::string& list) {
  SvgLayers layers;
  layers.knots = false;
  layers.legend = false;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item == "control") layers.control_polygon = true;
    else if (item == "knots") layers.knots = true;
    else if (item == "handles") layers.handles = true;
    else if (item == "flat") layers.flattened = true;
    else if (item == "curvature") layers.curvature = true;
    else if (item == "legend") layers.legend = true;
    else if (item == "frames") layers.frames = true;
    else if (item == "speed") layers.speed = true;
    else if (item == "all") layers = {true, true, true, true, true, true, true, true};
    else if (item == "none") layers = {false, false, false, false, false, false, false, false};
    else
      usage_error("--layers: '" + item +
                  "' is not one of control, knots, handles, flat, curvature, legend, frames, speed, all, none");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return layers;
}

std::string render_svg(const RailFile& file, const std::string& filename, const std::optional<std::string>& path_name,
                       const SvgOptions& options) {
  std::vector<BakedPath> baked;
  std::vector<const RawPath*> raws;
  for (std::size_t i = 0; i < file.paths.size(); ++i) {
    const RawPath& raw = file.paths[i];
    if (path_name && raw.name != *path_name) continue;
    baked.push_back(bake_file_path(filename, file, i));
    raws.push_back(&raw);
  }
  if (path_name && baked.empty()) input_error(filename + ": no path named '" + *path_name + "'");
  std::vector<SvgPath> paths(baked.size());
  for (std::size_t i = 0; i < baked.size(); ++i) {
    paths[i].path = &baked[i];
    paths[i].control_polygon = raws[i]->points;
  }
  // Rails (frames and speed layers): every rail of the file, or those on the named path.
  std::optional<RailSet> set;
  std::vector<SvgRail> rails;
  if ((options.layers.frames || options.layers.speed) && !file.rails.empty()) {
    doing(filename, "building rails");
    Result<RailSet> built = build_rail_set(file.paths, file.rails);
    if (!built) input_error(filename + ": " + built.status().to_string());
    set.emplace(std::move(built).value());
    for (std::size_t r = 0; r < file.rails.size(); ++r) {
      if (path_name && file.rails[r].path != *path_name) continue;
      SvgRail rail;
      rail.set = &*set;
      rail.index = r;
      rail.forward = file.rails[r].orientation.forward;
      rails.push_back(rail);
    }
  }
  Result<std::string> svg = write_svg(paths, options, rails);
  if (!svg) input_error(filename + ": " + svg.status().to_string());
  return std::move(svg).value();
}

int convert_to_svg(const Args& args, const std::string& filename) {
  SvgOptions options;
  if (const std::optional<std::string> plane = args.value("--plane"))
    if (!parse_svg_plane(*plane, &options.plane)) usage_error("--plane: '" + *plane + "' is not xy, xz or yz");
  if (const std::optional<std::string> layers = args.value("--layers")) options.layers = parse_svg_layers(*layers);
  if (const std::optional<std::string> tol = args.value("--tolerance")) {
    const std::optional<double> v = parse_number(*tol);
    if (!v || !(*v > 0.0) || !(*v < 1e300)) usage_error("--tolerance: '" + *tol + "' is not a finite number > 0");
    options.flatten_tolerance = *v;
  }
  if (const std::optional<std::string> width = args.value("--width")) {
    const std::optional<double> v = parse_number(*width);
    if (!v || !(*v > 0.0) || !(*v <= 1e5)) usage_error("--width: '" + *width + "' is not a number in (0, 100000]");
    options.width_px = *v;
  }
  options.title = filename;
  const RailFile file = load_rail_file(filename);
  emit(args.value("-o"), render_svg(file, filename, args.value("--path"), options));
  return kExitOk;
}

}  // namespace pathrail::cli
