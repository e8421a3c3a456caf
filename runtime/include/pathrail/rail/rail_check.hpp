// Checks of a rail that need its path: the path's shape (a step path taking only `keys` timing,
// rotation keys one per knot, knot keys and knot markers at knots that exist, no ping-pong follow
// on a loop), which the raw path tells, and its length L (roll, scale, yfov, distance keys and
// markers within [0, L]; keys placed by knot or ratio in strictly increasing order), which needs
// the baked path.
#pragma once

#include <cstddef>
#include <vector>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/raw_path.hpp"
#include "pathrail/rail/raw_rail.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// Validates `rail` against the baked path it follows: every rule, shape first, then length.
/// Locations are relative to the rail ("roll/3/0"). Call RawRail::validate() first; this assumes
/// its rules hold.
Status validate_rail_against_path(const RawRail& rail, const BakedPath& path);

/// The shape rules only, from the raw path (validated), without baking it: what a reader checks.
/// The length rules are checked when the rail is built (build_rail, build_rail_set), with the same
/// locations.
Status validate_rail_against_raw_path(const RawRail& rail, const RawPath& path);

/// Follow timing (extension): an order in which to build `rails` so that every rail with
/// `follow` timing comes after the rail it follows (its target's motion is baked into it). Rails
/// keep their file order otherwise. Only follow edges are dependencies: a look-at target_rail is
/// read at sampling time, and a rail's position never depends on its orientation, so a camera may
/// follow a runner and look at it (or be looked at by it). Fails at "/rails/I/timing/target_rail"
/// with kUnresolvedName when the target is missing or the rail itself, kUnsupported when follow
/// rails form a cycle (A follows B follows A). On success *order is a permutation of the indices.
Status order_follow_rails(const std::vector<RawRail>& rails, std::vector<std::size_t>* order);

}  // namespace pathrail
