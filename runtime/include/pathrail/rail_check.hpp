// Checks of a rail that need its baked path: roll, scale and yfov key distances within [0, L],
// distance keys within [0, L], rotation keys one per knot, a step path taking only `keys` timing.
#pragma once

#include "pathrail/baked_path.hpp"
#include "pathrail/raw_rail.hpp"
#include "pathrail/status.hpp"

namespace pathrail {

/// Validates `rail` against the baked path it follows. Locations are relative to the rail
/// ("roll/3/0"). Call RawRail::validate() first; this assumes its rules hold.
Status validate_rail_against_path(const RawRail& rail, const BakedPath& path);

}  // namespace pathrail
