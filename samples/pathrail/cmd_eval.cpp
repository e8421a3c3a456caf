// pathrail eval FILE [--path NAME] (--param P,... | --time T,...) [--derivatives] [--format csv|json] [-o OUT]
#include <cmath>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pathrail/path_builder.hpp"

namespace pathrail::cli {

int run_eval(const Argv& argv) {
  const Args args(argv, {"--path", "--param", "--time", "--distance", "--format", "-o"}, {"--derivatives", "--exact"});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  const int queries = (args.has("--param") ? 1 : 0) + (args.has("--time") ? 1 : 0) + (args.has("--distance") ? 1 : 0);
  if (queries != 1) usage_error("give exactly one of --param, --time or --distance");
  const std::string format = args.value("--format").value_or("csv");
  if (format != "csv" && format != "json") usage_error("--format must be csv or json");
  const std::string variable = args.has("--param") ? "param" : (args.has("--time") ? "time" : "distance");
  const std::vector<double> values = parse_number_list(*args.value("--" + variable), "--" + variable);

  const std::string& filename = args.positional()[0];
  const RailFile file = load_rail_file(filename);
  const RawPath& raw = select_path(file, filename, args.value("--path"));
  Result<BakedPath> built = build_path(raw);
  if (!built) input_error(filename + ": " + built.status().to_string());
  const BakedPath& path = built.value();
  const double n = static_cast<double>(path.segment_count());

  Table table;
  table.columns = {variable, "px", "py", "pz"};
  const bool derivatives = args.has("--derivatives");
  if (derivatives) table.columns.insert(table.columns.end(), {"dx", "dy", "dz", "ddx", "ddy", "ddz"});
  for (double v : values) {
    if (std::isnan(v)) input_error(filename + ": --" + variable + ": NaN is not a " + variable);
    if (variable == "param" && !path.closed() && (v < 0.0 || v > n))
      input_error(filename + ": --param " + format_number(v) + ": outside [0, " + format_number(n) +
                  "] of open path '" + path.name() + "'");
    if (variable == "distance" && !path.closed() && (v < 0.0 || v > path.length()))
      input_error(filename + ": --distance " + format_number(v) + ": outside [0, " + format_number(path.length()) +
                  "] of open path '" + path.name() + "'");
    if (variable != "time" && !std::isfinite(v))
      input_error(filename + ": --" + variable + " " + format_number(v) + ": not finite");
    PathPoint p;
    if (variable == "param") {
      p = path.evaluate_param(v);
    } else if (variable == "time") {
      p = path.evaluate_time(v);
    } else if (args.has("--exact")) {
      const SegmentLocation at = path.locate_distance_exact(v);
      p = path.evaluate_distance(path.distance_of(at));
      p.position = path.position(at);
    } else {
      p = path.evaluate_distance(v);
    }
    std::vector<double> row = {v, p.position.x, p.position.y, p.position.z};
    if (derivatives) row.insert(row.end(), {p.d1.x, p.d1.y, p.d1.z, p.d2.x, p.d2.y, p.d2.z});
    table.rows.push_back(std::move(row));
  }
  emit(args.value("-o"), format == "csv" ? table.to_csv() : table.to_json());
  return kExitOk;
}

}  // namespace pathrail::cli
