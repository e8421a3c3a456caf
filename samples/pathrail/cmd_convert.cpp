// pathrail convert FILE --to bezier [-o OUT]
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pathrail/bezier_export.hpp"
#include "pathrail/path_builder.hpp"

namespace pathrail::cli {

namespace {
RailFile to_bezier_file(const std::string& filename, const RailFile& file) {
  RailFile out;
  for (const RawPath& raw : file.paths) {
    Result<BakedPath> path = build_path(raw);
    if (!path) input_error(filename + ": " + path.status().to_string());
    out.paths.push_back(to_bezier_path(path.value()));
  }
  out.rails = file.rails;
  return out;
}
}  // namespace

int run_convert(const Argv& argv) {
  const Args args(argv, {"--to", "-o"}, {});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  const std::optional<std::string> to = args.value("--to");
  if (!to) usage_error("--to is required (bezier)");
  const std::string& filename = args.positional()[0];
  if (*to == "bezier") {
    const RailFile file = load_rail_file(filename);
    Result<std::string> text = write_rail_json(to_bezier_file(filename, file));
    if (!text) input_error(filename + ": " + text.status().to_string());
    emit(args.value("-o"), text.value());
    return kExitOk;
  }
  usage_error("--to " + *to + ": unknown target (this build converts to: bezier)");
}

}  // namespace pathrail::cli
