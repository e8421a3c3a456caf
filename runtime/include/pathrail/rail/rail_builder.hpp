// build_rail() and build_rail_set(): RawRail (+ RawPath) -> BakedRail / RailSet. The builder bakes
// everything a rail samples: its path, rotation-minimizing frames, key curves, markers, and the
// whole-path timings (speed profiles, the auto-dolly track of a follow rail) through the motion
// area, so that sampling reads only baked tables.
#pragma once

#include <vector>

#include "pathrail/core/status.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/path/raw_path.hpp"
#include "pathrail/rail/baked_rail.hpp"
#include "pathrail/rail/rail_set.hpp"
#include "pathrail/rail/raw_rail.hpp"

namespace pathrail {

/// Builds one rail on its path. Validates both (RawPath::validate, RawRail::validate,
/// validate_rail_against_path); a look-at with `target_rail` needs RailSet (its index is resolved
/// there), and `follow` timing needs it too (kUnsupported at "timing/target_rail": the target's
/// motion is baked in). Errors are relative to the rail ("timing/speed") or the path ("points/3").
Result<BakedRail> build_rail(const RawRail& rail, const RawPath& path, const BuildOptions& options = {});

/// Builds every rail of a file. Errors are prefixed "/rails/I/" or "/paths/J/". Follow rails are
/// built after the rails they follow (order_follow_rails(), rail_check.hpp); rails() stays in file
/// order.
Result<RailSet> build_rail_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const BuildOptions& options = {});

}  // namespace pathrail
