// build_rail() and build_rail_set(): RawRail (+ RawPath or a shared BakedPath) -> BakedRail /
// RailSet. The builder bakes everything a rail samples: its path (or takes a shared one), the
// path's rotation-minimizing frame table when the orientation uses it (rmf, tangent, look-at; not
// keys), key curves, markers, and the whole-path timings (speed profiles, the auto-dolly track of
// a follow rail) through the motion area, so that sampling reads only baked tables. Rails built on
// one shared path and frame table hold pointers to them, not copies.
#pragma once

#include <cstddef>
#include <memory>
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

/// Builds one rail on an already baked, shared path: no path bake. `frames` is the path's frame
/// table (make_frame_table(*path), or another rail's frames().table() on the same path) or null, in
/// which case one is baked if the rail's orientation uses frames. Passing the same path and table to
/// many rails makes them share both; each rail then costs its own keys and a few hundred bytes.
/// The rail is validated against the path as above; a null path is kMissingField at "path", a
/// table that does not fit the path (RotationMinimizingFrames::fits) kOutOfRange at "frames".
Result<BakedRail> build_rail(const RawRail& rail, std::shared_ptr<const BakedPath> path,
                             std::shared_ptr<const RotationMinimizingFrames> frames = nullptr);

/// Builds every rail of a file. Each path is baked once (and only when a rail uses it), its frame
/// table once when some rail on it uses frames. Errors are prefixed "/rails/I/" or "/paths/J/".
/// Follow rails are built after the rails they follow (order_follow_rails(), rail_check.hpp);
/// rails() stays in file order.
Result<RailSet> build_rail_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const BuildOptions& options = {});

/// Builds only the rails `wanted` (indices into `rails`) and what they depend on: the rails they
/// follow and look at, transitively, and their paths. rails() holds them in file order
/// (RailSet::file_index maps back); errors are located as above, for the rails built, except that
/// the follow chains of every rail are ordered first (a follow cycle or a missing followed rail
/// anywhere in `rails` is an error). An index out of range is kOutOfRange at "rails/K" (K: its
/// place in `wanted`).
Result<RailSet> build_rail_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const std::vector<std::size_t>& wanted, const BuildOptions& options = {});

}  // namespace pathrail
