// Shared by `flatten`, `subdivide` and `edit`: assembling the output rail file from new paths,
// keeping only the rails that are still valid on them (warning about the rest).
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pathrail/json.hpp"
#include "pathrail/path/baked_path.hpp"

namespace pathrail::cli {

/// The default of `flatten --max-points` and `subdivide --max-points`: the most points the output
/// paths may hold together (FlattenOptions::max_points' default; the reader takes 10^6 per path).
inline constexpr std::size_t kDefaultMaxOutputPoints = 4000000;

/// Exits 1 ("FILE: /paths/I/kind: ...") when path I is a step path: it jumps, so neither a
/// polyline nor a control polygon of it means anything.
void reject_step_paths(const RailFile& file, const std::string& filename, const char* verb);

/// Per path name, the knot of the new path each old knot became (old knot i -> knots[i]), or
/// kRemovedKnot (a rail placed there is dropped).
inline constexpr std::size_t kRemovedKnot = static_cast<std::size_t>(-1);
using KnotMaps = std::map<std::string, std::vector<std::size_t>>;
/// Per path name, a path already baked (not baked again to check the rails on it).
using BakedPaths = std::map<std::string, std::shared_ptr<const BakedPath>>;

/// A rail file with `paths` (same order and names as the input) and the input's rails that stay
/// valid on them (validate_rail_against_path, and a look-at target_rail that is itself kept). Keys
/// and markers placed at knots move to the knots `knot_maps` gives; without a map for the path
/// (the old knots are not knots of the new path) a rail that has them is dropped. Each dropped rail
/// is one stderr line: "FILE: warning: /rails/I: rail 'NAME' dropped: REASON".
RailFile with_surviving_rails(const RailFile& input, std::vector<RawPath> paths, const std::string& filename,
                              const char* verb, const KnotMaps* knot_maps = nullptr,
                              const BakedPaths* already_baked = nullptr);

}  // namespace pathrail::cli
