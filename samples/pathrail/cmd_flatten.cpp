// pathrail flatten FILE (--tolerance T | --max-length L) [--max-depth D] [--max-points N] [--stats] [-o OUT]
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "drawing_support.hpp"
#include "pathrail/tools/flatten.hpp"
#include "pathrail/path/path_builder.hpp"

namespace pathrail::cli {

namespace {
double positive_number(const Args& args, const char* flag) {
  const std::optional<std::string> text = args.value(flag);
  if (!text) return 0.0;
  const std::optional<double> v = parse_number(*text);
  if (!v || !(*v > 0.0) || !(*v < 1e300)) usage_error(std::string(flag) + ": '" + *text + "' is not a finite number > 0");
  return *v;
}
}  // namespace

int run_flatten(const Argv& argv) {
  const Args args(argv, {"--tolerance", "--max-length", "--max-depth", "--max-points", "-o"}, {"--stats"});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  FlattenOptions options;
  options.tolerance = positive_number(args, "--tolerance");
  options.max_segment_length = positive_number(args, "--max-length");
  if (options.tolerance == 0.0 && options.max_segment_length == 0.0)
    usage_error("--tolerance T (or --max-length L) is required");
  if (const std::optional<std::string> depth = args.value("--max-depth")) {
    const long long d = parse_count(*depth, "--max-depth");
    if (d > 40) usage_error("--max-depth: at most 40");
    options.max_depth = static_cast<int>(d);
  }
  // The budget is on the whole output: every path's vertices together.
  std::size_t budget = kDefaultMaxOutputPoints;
  if (const std::optional<std::string> v = args.value("--max-points"))
    budget = static_cast<std::size_t>(parse_count(*v, "--max-points"));
  const std::string& filename = args.positional()[0];
  const RailFile file = load_rail_file(filename);
  check_rail_lengths(filename, file);  // the rails are written out
  reject_step_paths(file, filename, "flatten");
  std::size_t used = 0;

  std::vector<RawPath> paths;
  KnotMaps knot_maps;
  for (std::size_t i = 0; i < file.paths.size(); ++i) {
    const RawPath& raw = file.paths[i];
    const BakedPath path = bake_file_path(filename, file, i);
    options.max_points = budget - used;
    Result<Polyline> line = flatten_path(path, options);
    if (!line && line.status().code() == ErrorCode::kLimitExceeded)
      input_error(filename + ": /paths/" + std::to_string(i) + ": flattening '" + raw.name + "' (" +
                  std::to_string(path.segment_count()) + " segments, tolerance " + format_number(options.tolerance) +
                  ") gives more than the " + std::to_string(budget - used) + " points left of the budget of " +
                  std::to_string(budget) + " (--max-points)");
    if (!line) input_error(filename + ": /paths/" + std::to_string(i) + ": " + line.status().to_string());
    const Polyline& poly = line.value();
    used += poly.points.size();
    if (!poly.rules_met)
      print_error_line(filename + ": warning: /paths/" + std::to_string(i) + ": the depth cap (" +
                       std::to_string(options.max_depth) + ") stopped flattening '" + raw.name + "' before the rule held");
    RawPath out;
    out.name = raw.name;
    out.kind = PathKind::kLinear;
    out.closed = raw.closed;
    out.dimensions = raw.dimensions;
    const std::size_t count = raw.closed ? poly.points.size() - 1 : poly.points.size();
    std::vector<std::size_t> vertex_knot(poly.points.size());  // the output knot each vertex became
    if (path.has_times()) {
      // Each vertex at the path time it was taken from, so timing survives flattening.
      for (std::size_t k = 0; k < poly.points.size(); ++k) {
        const double p = poly.params[k];
        SegmentLocation at = path.locate_param(p);
        if (k + 1 == poly.points.size()) at = {path.segment_count() - 1, 1.0};
        out.times.push_back(path.time_of(at));
      }
      for (std::size_t k = 0; k < count; ++k) out.points.push_back(poly.points[k]);
      for (std::size_t k = 0; k < poly.points.size(); ++k) vertex_knot[k] = k;
      bool increasing = true;
      for (std::size_t k = 1; k < out.times.size(); ++k) increasing = increasing && out.times[k] > out.times[k - 1];
      if (!increasing) {
        print_error_line(filename + ": warning: /paths/" + std::to_string(i) + ": vertex times of '" + raw.name +
                         "' do not strictly increase; times dropped");
        out.times.clear();
      }
    } else {
      // Without times the vertices are the knots; exact repeats (zero-length pieces) are dropped.
      for (std::size_t k = 0; k < count; ++k) {
        if (out.points.empty() || poly.points[k] != out.points.back()) out.points.push_back(poly.points[k]);
        vertex_knot[k] = out.points.size() - 1;
      }
      if (raw.closed && out.points.size() > 1 && out.points.back() == out.points.front()) out.points.pop_back();
      if (raw.closed) vertex_knot.back() = out.points.size();  // back at the start: the seam knot
      while (out.points.size() < 2) out.points.push_back(out.points.back());
    }
    if (args.has("--stats")) {
      // Only the count of uniform sampling's vertices: making them is segments x steps.
      const std::size_t uniform = uniform_point_count(path, options.tolerance > 0.0 ? options.tolerance : 1.0);
      std::string stats = filename + ": path '" + raw.name + "': " + std::to_string(path.segment_count()) +
                         " Bezier segments -> " + std::to_string(out.points.size()) + " polyline vertices";
      if (options.tolerance > 0.0)
        stats += " (uniform sampling by the a-priori bound: " + std::to_string(uniform - (raw.closed ? 1 : 0)) + ")";
      print_error_line(stats);
    }
    // Every knot of the path is a vertex of the polyline (each segment's polyline ends at its p3,
    // parameter i + 1 exactly): where it went, for the rails' keys and markers placed at knots. The
    // first vertex at an integer parameter is the knot (a piece starting 1 ulp after it rounds to
    // the same parameter, after it).
    std::vector<std::size_t>& knots = knot_maps[raw.name];
    knots.assign(path.segment_count() + 1, SIZE_MAX);
    for (std::size_t k = 0; k < poly.params.size(); ++k) {
      const double knot = std::floor(poly.params[k]);
      if (poly.params[k] != knot || knot < 0.0 || !(knot < static_cast<double>(knots.size()))) continue;
      std::size_t& slot = knots[static_cast<std::size_t>(knot)];
      if (slot == SIZE_MAX) slot = vertex_knot[k];
    }
    paths.push_back(std::move(out));
  }
  const RailFile result = with_surviving_rails(file, std::move(paths), filename, "flatten", &knot_maps);
  Result<std::string> text = write_rail_json(result);
  if (!text) input_error(filename + ": " + text.status().to_string());
  emit(args.value("-o"), text.value());
  return kExitOk;
}

}  // namespace pathrail::cli
