// pathrail subdivide FILE --levels N [--scheme bspline|chaikin|custom --weights a,b,c] [--limit]
//                    [--max-points N] [-o OUT]
#include <cstdint>
#include <cstdio>
#include <string>

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "drawing_support.hpp"
#include "pathrail/tools/subdivision_curve.hpp"

namespace pathrail::cli {

int run_subdivide(const Argv& argv) {
  const Args args(argv, {"--levels", "--scheme", "--weights", "--max-points", "-o"}, {"--limit"});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  const std::optional<std::string> levels = args.value("--levels");
  if (!levels) usage_error("--levels N is required");
  SubdivisionOptions options;
  const long long n = parse_count(*levels, "--levels");
  if (n > 24) usage_error("--levels: at most 24 (each level doubles the points)");
  options.levels = static_cast<int>(n);
  const std::string scheme = args.value("--scheme").value_or("bspline");
  if (!parse_subdivision_scheme(scheme.c_str(), &options.scheme))
    usage_error("--scheme: '" + scheme + "' is not bspline, chaikin or custom");
  if (options.scheme == SubdivisionScheme::kCustom) {
    const std::optional<std::string> w = args.value("--weights");
    if (!w) usage_error("--scheme custom needs --weights a,b,c");
    const std::vector<double> v = parse_number_list(*w, "--weights");
    if (v.size() != 3) usage_error("--weights: expected 3 numbers a,b,c, got " + std::to_string(v.size()));
    options.weights = {v[0], v[1], v[2]};
    const Status st = validate_weights(options.weights);
    if (!st) usage_error("--weights: " + st.message());
  } else if (args.has("--weights")) {
    usage_error("--weights goes with --scheme custom");
  }
  if (args.has("--limit") && options.scheme == SubdivisionScheme::kCustom)
    usage_error("--limit: custom weights have no closed-form limit positions");

  // The budget is on the whole output (every path's points together), checked before any work:
  // points x 2^levels is known in advance.
  std::size_t budget = kDefaultMaxOutputPoints;
  if (const std::optional<std::string> v = args.value("--max-points"))
    budget = static_cast<std::size_t>(parse_count(*v, "--max-points"));
  const std::string& filename = args.positional()[0];
  const RailFile file = load_rail_file(filename);
  check_rail_lengths(filename, file);  // the rails are written out
  reject_step_paths(file, filename, "subdivide");
  std::size_t total = 0;
  for (std::size_t i = 0; i < file.paths.size(); ++i) {
    const RawPath& raw = file.paths[i];
    const std::size_t count = subdivided_point_count(raw.points.size(), raw.closed, options.scheme, options.levels);
    total = count > SIZE_MAX - total ? SIZE_MAX : total + count;
    if (total > budget)
      input_error(filename + ": /paths/" + std::to_string(i) + ": " + std::to_string(options.levels) +
                  " levels of subdivision take the points to more than " + std::to_string(budget) +
                  " (the budget, --max-points): " + std::to_string(raw.points.size()) + " points of '" + raw.name +
                  "' give " + std::to_string(count) + ", all paths up to here " + std::to_string(total));
  }
  std::vector<RawPath> paths;
  for (std::size_t i = 0; i < file.paths.size(); ++i) {
    const RawPath& raw = file.paths[i];
    Result<std::vector<glm::dvec3>> refined = subdivide(raw.points, raw.closed, options);
    if (!refined) input_error(filename + ": /paths/" + std::to_string(i) + "/" + refined.status().to_string());
    if (!raw.times.empty())
      print_error_line(filename + ": warning: /paths/" + std::to_string(i) + "/times: '" + raw.name +
                       "' has times; the subdivided polygon has none");
    RawPath out;
    out.name = raw.name;
    out.kind = PathKind::kLinear;
    out.closed = raw.closed;
    out.dimensions = raw.dimensions;
    out.points = args.has("--limit") ? limit_positions(refined.value(), raw.closed, options.scheme) : refined.value();
    paths.push_back(std::move(out));
  }
  const RailFile result = with_surviving_rails(file, std::move(paths), filename, "subdivide");
  Result<std::string> text = write_rail_json(result);
  if (!text) input_error(filename + ": " + text.status().to_string());
  emit(args.value("-o"), text.value());
  return kExitOk;
}

}  // namespace pathrail::cli
