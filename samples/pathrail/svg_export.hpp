// `pathrail convert FILE --to svg`: the picture options on the command line, and the SVG itself
// written by pathrail::write_svg (svg.hpp).
#pragma once

#include <string>
#include <vector>

#include "cli_common.hpp"
#include "pathrail/tools/svg.hpp"

namespace pathrail::cli {

/// The value flags `convert --to svg` takes besides --to and -o.
const std::vector<std::string>& svg_value_flags();

/// Parses a --layers list (control, knots, handles, flat, curvature, legend, frames, speed, all,
/// none); usage error on an unknown name.
SvgLayers parse_svg_layers(const std::string& list);

/// Renders every path of `file` (or the one named) as SVG text, with the file's rails (those on the
/// named path) when the frames or speed layer is on; bad input exits 1.
std::string render_svg(const RailFile& file, const std::string& filename, const std::optional<std::string>& path_name,
                       const SvgOptions& options);

/// The whole `convert --to svg` verb after argument parsing: reads FILE, writes -o or stdout.
int convert_to_svg(const Args& args, const std::string& filename);

}  // namespace pathrail::cli
