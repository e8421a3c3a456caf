// pathrail convert FILE --to bezier|rail|svg|gltf [-o OUT]
#include <string>

#include "budget_options.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "svg_export.hpp"
#include "cmd_gltf.hpp"
#include "pathrail/path/bezier_export.hpp"
#include "pathrail/path/path_builder.hpp"

namespace pathrail::cli {

namespace {
RailFile to_bezier_file(const std::string& filename, const RailFile& file) {
  RailFile out;
  for (std::size_t i = 0; i < file.paths.size(); ++i) out.paths.push_back(to_bezier_path(bake_file_path(filename, file, i)));
  out.rails = file.rails;
  return out;
}
}  // namespace

int run_convert(const Argv& argv) {
  std::vector<std::string> value_flags = {"--to", "-o", "--fps", "--max-keys", "--keys", "--up", "--unit-scale"};
  value_flags.insert(value_flags.end(), std::begin(kBudgetFlags), std::end(kBudgetFlags));
  value_flags.insert(value_flags.end(), svg_value_flags().begin(), svg_value_flags().end());
  const Args args(argv, value_flags, {});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  const std::optional<std::string> to = args.value("--to");
  if (!to) usage_error("--to is required (bezier)");
  const std::string& filename = args.positional()[0];
  if (*to != "gltf")
    for (const char* flag : {"--up", "--unit-scale", "--max-rail-segments", "--max-follow-work", "--fps", "--max-keys", "--keys"})
      if (args.has(flag)) usage_error(std::string(flag) + " goes with --to gltf");
  if (*to == "bezier") {
    const RailFile file = load_rail_file(filename);
    check_rail_lengths(filename, file);  // the rails are written out
    Result<std::string> text = write_rail_json(to_bezier_file(filename, file));
    if (!text) input_error(filename + ": " + text.status().to_string());
    emit(args.value("-o"), text.value());
    return kExitOk;
  }
  if (*to == "rail") {
    // A glTF file's animated nodes as a rail file (load_rail_file converts), or a rail file rewritten.
    const RailFile file = load_rail_file(filename);
    Result<std::string> text = write_rail_json(file);
    if (!text) input_error(filename + ": " + text.status().to_string());
    emit(args.value("-o"), text.value());
    return kExitOk;
  }
  if (*to == "svg") return convert_to_svg(args, filename);
  if (*to == "gltf") return convert_to_gltf(args, filename);
  for (const std::string& flag : svg_value_flags())
    if (args.has(flag)) usage_error(flag + " goes with --to svg");
  usage_error("--to " + *to + ": unknown target (this build converts to: bezier, rail, svg, gltf)");
}

}  // namespace pathrail::cli
