// The rows of `pathrail sample` for one rail (DESIGN.md §7), shared by `sample` and `demo`.
#pragma once

#include <optional>

#include "cli_common.hpp"
#include "pathrail/baked_rail.hpp"

namespace pathrail::cli {

/// Frame k at time start + k / fps. `frames` >= 0 gives k = 0 .. frames-1; otherwise k runs over
/// 0 .. floor(S fps + 1e-9) with S = `duration` or, without it, the rail's own duration.
/// Columns frame,time,distance,px,py,pz,qx,qy,qz,qw,sx,sy,sz, then yfov when the rail has a
/// camera, then vx,vy,vz,wx,wy,wz with `velocity`. Usage error past 1e8 frames.
Table sample_table(const RailSet& set, std::size_t rail, double fps, double start, long long frames,
                   std::optional<double> duration, bool velocity);

}  // namespace pathrail::cli
