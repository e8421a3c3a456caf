// pathrail demo [--out DIR] [--input FILE]: the main job on the shipped camera rail.
#include <cstdio>
#include <string>
#include <sys/stat.h>

#include "cli_activity.hpp"
#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "svg_export.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/bezier_export.hpp"
#include "sample_table.hpp"
#include "cmd_gltf.hpp"
#include "pathrail/tools/continuity.hpp"
#include "pathrail/path/path_builder.hpp"

#ifndef PATHRAIL_SAMPLES_DATA
#define PATHRAIL_SAMPLES_DATA "samples/data"
#endif

namespace pathrail::cli {

namespace {
void make_directory(const std::string& dir) {
  struct stat st;
  if (stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) input_error(dir + ": exists and is not a directory");
    return;
  }
  if (mkdir(dir.c_str(), 0755) != 0) input_error(dir + ": cannot create the output directory");
}
}  // namespace

int run_demo(const Argv& argv) {
  const Args args(argv, {"--out", "--input"}, {});
  if (!args.positional().empty()) usage_error("demo takes no positional arguments");
  const std::string input = args.value("--input").value_or(std::string(PATHRAIL_SAMPLES_DATA) + "/camera_rail.json");
  const std::string out = args.value("--out").value_or("pathrail-demo");
  make_directory(out);

  const RailFile file = load_rail_file(input);
  RailFile bezier;
  bezier.rails = file.rails;
  std::string report;
  for (std::size_t i = 0; i < file.paths.size(); ++i) {
    const BakedPath path = bake_file_path(input, file, i);
    bezier.paths.push_back(to_bezier_path(path));
    int worst_c = 2, worst_g = 2;
    for (const JoinContinuity& j : analyze_continuity(path)) {
      worst_c = j.c < worst_c ? j.c : worst_c;
      worst_g = j.g < worst_g ? j.g : worst_g;
    }
    report += "path " + path.name() + ": " + path_kind_name(path.kind()) + ", " + std::to_string(path.segment_count()) +
              " segments, length " + format_number(path.length()) + ", at least C" + std::to_string(worst_c) + " and G" +
              std::to_string(worst_g) + " at every join (C^k in the " + (path.has_times() ? "time" : "global") +
              " parameter)\n";
  }
  Result<std::string> text = write_rail_json(bezier);
  if (!text) input_error(input + ": " + text.status().to_string());
  const std::string bezier_file = out + "/camera_rail.bezier.json";
  emit(bezier_file, text.value());

  write_stdout(strprintf("pathrail demo: %s\n%s", input.c_str(), report.c_str()));
  write_stdout(strprintf("wrote %s (every path as exact cubic Bezier control points)\n", bezier_file.c_str()));

  // A picture of the rail: top view (x right, z up), every layer but the tangent handles.
  SvgOptions picture;
  picture.plane = SvgPlane::kXZ;
  picture.layers = {true, true, false, true, true, true, true, true};
  picture.flatten_tolerance = 0.01;
  picture.title = "pathrail demo: camera_rail.json (top view, x right, z up)";
  const std::string svg_file = out + "/camera_rail.svg";
  emit(svg_file, render_svg(file, input, std::nullopt, picture));
  write_stdout(strprintf("wrote %s (picture: curves, control points, knots, flattened polyline, curvature, rail frames, speed)\n", svg_file.c_str()));

  // The main job: bake every rail and sample it at 60 fps over its whole duration.
  doing(input, "building rails");
  Result<RailSet> set = build_rail_set(file.paths, file.rails);
  if (!set) input_error(input + ": " + set.status().to_string());
  for (std::size_t r = 0; r < set->rails().size(); ++r) {
    const BakedRail& rail = set->rails()[r];
    const std::string csv_file = out + "/" + rail.name() + ".samples.csv";
    emit(csv_file, sample_table(set.value(), r, 60.0, rail.start_time(), -1, std::nullopt, false).to_csv());
    write_stdout(strprintf("wrote %s (rail '%s' sampled at 60 fps for %s s: frame, time, distance, position, rotation, scale%s)\n",
                csv_file.c_str(), rail.name().c_str(), format_number(rail.duration()).c_str(),
                rail.has_camera() ? ", yfov" : ""));
  }
  // The rails as a glTF 2.0 asset (camera nodes, one animation), for any glTF viewer.
  const std::string gltf_file = out + "/camera_rail.glb";
  write_rails_gltf(set.value(), gltf_file);
  write_stdout(strprintf("wrote %s (every rail as a glTF camera node and animation: CUBICSPLINE translation, LINEAR rotation, "
              "yfov via KHR_animation_pointer)\n",
              gltf_file.c_str()));
  return kExitOk;
}

}  // namespace pathrail::cli
