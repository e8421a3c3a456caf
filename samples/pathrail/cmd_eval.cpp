// pathrail eval FILE [--path NAME] (--param P,... | --time T,... | --distance D,... | --nearest X,Y,Z,...)
//               [--derivatives] [--exact] [--ambiguity T] [--format csv|json] [-o OUT]
#include <algorithm>
#include <cmath>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pathrail/motion/nearest_point.hpp"
#include "pathrail/path/path_builder.hpp"

namespace pathrail::cli {

namespace {

// --nearest (an extension): the closest point of the path to each query point, globally
// (project()), and how many distinct near-best minima there are (count_near_minima()).
// The default of `eval --max-work`: query points x path segments (each query searches every
// segment twice: project() and count_near_minima()), a few seconds at most.
constexpr double kDefaultMaxNearestWork = 67108864.0;

Table nearest_table(const BakedPath& path, const std::string& filename, const std::vector<double>& values,
                    double ambiguity, double max_work) {
  const double queries = static_cast<double>(values.size() / 3);
  const double segments = std::max<double>(1.0, static_cast<double>(path.segment_count()));
  if (queries * segments > max_work)
    input_error(filename + ": --nearest: " + std::to_string(values.size() / 3) + " points x " +
                std::to_string(path.segment_count()) + " segments of '" + path.name() + "' = " +
                std::to_string(static_cast<long long>(queries * segments)) + ", more than the budget of " +
                std::to_string(static_cast<long long>(max_work)) + " (--max-work)");
  Table table;
  table.columns = {"qx", "qy", "qz", "distance", "segment", "u", "px", "py", "pz", "separation", "ambiguous", "minima"};
  const double length = path.length();
  const double tolerance = ambiguity > 0.0 ? ambiguity : 1e-3 * length;
  // Minima closer than this along the path are one minimum (the tracker's default window).
  const double separation = 0.05 * length;
  for (std::size_t i = 0; i + 2 < values.size(); i += 3) {
    const glm::dvec3 q(values[i], values[i + 1], values[i + 2]);
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      input_error(filename + ": --nearest point " + std::to_string(i / 3) + ": not finite");
    const Projection p = project(path, q);
    const std::size_t minima = count_near_minima(path, q, p.squared_distance, tolerance, separation, nullptr, 0);
    table.rows.push_back({q.x, q.y, q.z, p.distance, static_cast<double>(p.location.segment), p.location.u, p.point.x,
                          p.point.y, p.point.z, std::sqrt(p.squared_distance), minima > 1 ? 1.0 : 0.0,
                          static_cast<double>(minima)});
  }
  return table;
}

}  // namespace

int run_eval(const Argv& argv) {
  const Args args(argv, {"--path", "--param", "--time", "--distance", "--nearest", "--ambiguity", "--max-work", "--format", "-o"},
                  {"--derivatives", "--exact"});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  const int queries = (args.has("--param") ? 1 : 0) + (args.has("--time") ? 1 : 0) + (args.has("--distance") ? 1 : 0) +
                      (args.has("--nearest") ? 1 : 0);
  if (queries != 1) usage_error("give exactly one of --param, --time, --distance or --nearest");
  const std::string format = args.value("--format").value_or("csv");
  if (format != "csv" && format != "json") usage_error("--format must be csv or json");
  const std::string variable = args.has("--param")      ? "param"
                               : args.has("--time")     ? "time"
                               : args.has("--distance") ? "distance"
                                                        : "nearest";
  const std::vector<double> values = parse_number_list(*args.value("--" + variable), "--" + variable);
  double ambiguity = 0.0;
  if (variable == "nearest") {
    if (values.size() % 3 != 0)
      usage_error("--nearest takes points X,Y,Z[,X,Y,Z...]: " + std::to_string(values.size()) +
                  " numbers is not a multiple of 3");
    if (args.has("--derivatives") || args.has("--exact")) usage_error("--derivatives and --exact do not apply to --nearest");
    if (auto a = args.value("--ambiguity")) {
      const auto v = parse_number(*a);
      if (!v || !(*v > 0.0) || !std::isfinite(*v)) usage_error("--ambiguity must be a positive number");
      ambiguity = *v;
    }
  } else if (args.has("--ambiguity")) {
    usage_error("--ambiguity applies to --nearest only");
  }
  double max_work = kDefaultMaxNearestWork;
  if (auto w = args.value("--max-work")) {
    if (variable != "nearest") usage_error("--max-work applies to --nearest only");
    max_work = static_cast<double>(parse_count(*w, "--max-work"));
  }

  const std::string& filename = args.positional()[0];
  const RailFile file = load_rail_file(filename);
  const RawPath& raw = select_path(file, filename, args.value("--path"));
  const BakedPath path = bake_file_path(filename, file, static_cast<std::size_t>(&raw - file.paths.data()));
  const double n = static_cast<double>(path.segment_count());

  if (variable == "nearest") {
    const Table table = nearest_table(path, filename, values, ambiguity, max_work);
    emit(args.value("-o"), format == "csv" ? table.to_csv() : table.to_json());
    return kExitOk;
  }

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
