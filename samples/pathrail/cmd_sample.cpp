// pathrail sample FILE [--rail NAME] [--fps 60] [--start S] [--frames N | --duration S]
//                 [--format csv|json] [--velocity | --crossings [--max-crossings N]]
//                 [--max-rail-segments N] [--max-follow-work N] [-o OUT]
// pathrail sample FILE [--rail NAME] --at-distance D,... [--format csv|json] [-o OUT]
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "cli_activity.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "budget_options.hpp"
#include "output_stream.hpp"
#include "sample_table.hpp"
#include "cmd_gltf.hpp"

namespace pathrail::cli {

int run_sample(const Argv& argv) {
  const Args args(argv, {"--rail", "--animation", "--fps", "--start", "--frames", "--duration", "--format", "-o", "--up", "--unit-scale",
                         "--at-distance", "--max-crossings", "--max-rail-segments", "--max-follow-work", "--max-rows"},
                  {"--velocity", "--crossings", "--camera"});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  if (args.has("--frames") && args.has("--duration")) usage_error("give --frames or --duration, not both");
  const std::string format = args.value("--format").value_or("csv");
  if (format != "csv" && format != "json") usage_error("--format must be csv or json");
  double fps = 60.0;
  if (auto v = args.value("--fps")) {
    const auto f = parse_number(*v);
    if (!f || !(*f > 0.0) || !std::isfinite(*f)) usage_error("--fps must be a positive number");
    fps = *f;
  }
  std::optional<double> start;
  if (auto v = args.value("--start")) {
    start = parse_number(*v);
    if (!start || !std::isfinite(*start)) usage_error("--start must be a finite number");
  }
  std::optional<double> duration;
  if (auto v = args.value("--duration")) {
    duration = parse_number(*v);
    if (!duration || !(*duration >= 0.0) || !std::isfinite(*duration)) usage_error("--duration must be a non-negative number");
  }
  long long frames = -1;
  if (auto v = args.value("--frames")) frames = parse_count(*v, "--frames");
  double max_crossings = kDefaultMaxCrossings;
  if (auto v = args.value("--max-crossings")) {
    if (!args.has("--crossings")) usage_error("--max-crossings goes with --crossings");
    max_crossings = static_cast<double>(parse_count(*v, "--max-crossings"));
  }
  const BuildOptions build_options = build_budget_options(args);

  const std::string& filename = args.positional()[0];
  if (args.has("--crossings") && args.has("--velocity")) usage_error("give --crossings or --velocity, not both");
  if (args.has("--at-distance")) {
    for (const char* flag : {"--fps", "--start", "--frames", "--duration", "--velocity", "--crossings"})
      if (args.has(flag)) usage_error(std::string("--at-distance places the rail without time: ") + flag + " does not apply");
  }
  // A glTF file is sampled per the glTF spec (its own columns), or with --rail as the rails its
  // animated nodes convert to (the rail columns).
  if (is_gltf_filename(filename) && !args.has("--rail")) {
    if (args.has("--at-distance")) usage_error("--at-distance is for rail files");
    if (args.has("--crossings")) usage_error("--crossings is for rail files (glTF has no markers)");
    for (const char* flag : {"--max-rail-segments", "--max-follow-work"})
      if (args.has(flag)) usage_error(std::string(flag) + " is for rail files");
    return sample_gltf(args, filename, fps, start, frames, duration, format);
  }
  for (const char* flag : {"--animation", "--up", "--unit-scale", "--camera", "--max-rows"})
    if (args.has(flag)) usage_error(std::string(flag) + " is for glTF files (.glb, .gltf)");
  const RailFile file = load_rail_file(filename);
  const RawRail& chosen = select_rail(file, filename, args.value("--rail"));
  // Only the chosen rail and what it follows or looks at are built (and their paths baked).
  const std::size_t chosen_index = static_cast<std::size_t>(&chosen - file.rails.data());
  doing(filename, "building rails");
  Result<RailSet> set = build_rail_set(file.paths, file.rails, std::vector<std::size_t>{chosen_index}, build_options);
  if (!set) input_error(filename + ": " + set.status().to_string());
  const int index = set->find(chosen.name);
  const BakedRail& rail = set->rails()[static_cast<std::size_t>(index)];

  if (auto v = args.value("--at-distance")) {
    const std::vector<double> distances = parse_number_list(*v, "--at-distance");
    for (double d : distances)
      if (!std::isfinite(d)) usage_error("--at-distance: distances must be finite numbers");
    if (rail.looks_at_rail())
      input_error(filename + ": rail '" + chosen.name + "' looks at another rail, whose position depends on time: "
                  "--at-distance cannot place it");
    doing(filename, "sampling the rail");
    const Table table = distance_table(rail, distances);
    emit(args.value("-o"), format == "csv" ? table.to_csv() : table.to_json());
    return kExitOk;
  }
  doing(filename, "sampling the rail");
  const double t0 = start.value_or(rail.start_time());
  const bool json = format == "json";
  if (args.has("--crossings")) {
    // Marker crossings instead of the frames (an extension), over the same frames. Laps x markers
    // can be huge for a fast loop rail: bounded first, from the travel alone.
    const long long count = frame_count(rail, fps, frames, duration);
    const double bound = crossing_bound(rail, fps, t0, count);
    if (bound > max_crossings)
      input_error(filename + ": /rails/" + std::to_string(chosen_index) + "/markers: " +
                  std::to_string(rail.markers().size()) + " markers over " + std::to_string(count) +
                  " frames may give up to " + format_number(std::ceil(bound)) +
                  " crossings, more than the budget of " + std::to_string(static_cast<long long>(max_crossings)) +
                  " (--max-crossings)");
    OutputStream out(args.value("-o"));
    TableStream table(&out, json, crossing_columns());
    for_each_crossing(rail, chosen, fps, t0, count, [&](const CrossingRow& r) {
      table.text_row(json ? crossing_json_row(r) : crossing_csv_line(r));
    });
    table.finish();
    out.finish();
    return kExitOk;
  }
  // Streamed: a row is written as it is sampled, so any frame count runs in bounded memory.
  const bool velocity = args.has("--velocity");
  const std::size_t at = static_cast<std::size_t>(index);
  frame_count(rail, fps, frames, duration);  // a usage error before the output is opened
  OutputStream out(args.value("-o"));
  TableStream table(&out, json, sample_columns(rail, velocity));
  for_each_sample_row(set.value(), at, fps, t0, frames, duration, velocity,
                      [&](const std::vector<double>& row) { table.row(row); });
  table.finish();
  out.finish();
  return kExitOk;
}

}  // namespace pathrail::cli
