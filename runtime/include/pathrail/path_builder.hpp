// build_path(): RawPath -> BakedPath. Validates first (RawPath::validate); after that, building
// cannot fail. Every kind but step becomes piecewise cubic Bézier exactly (G_bezier = M_bezier^-1
// M G for any cubic basis M), and the arc-length table is baked.
#pragma once

#include "pathrail/baked_path.hpp"
#include "pathrail/raw_path.hpp"
#include "pathrail/status.hpp"

namespace pathrail {

/// Options for building. Defaults suit paths in metres from millimetres to kilometres.
struct BuildOptions {
  /// The distance -> (segment, u) table: its relative speed-error tolerance (default 1e-6) and the
  /// cap on sub-intervals per segment. Segment lengths themselves are integrated to 1e-13.
  ArcLengthOptions arc_length;
};

/// Validates `raw` and bakes it. The error's location is relative to the path ("points/3").
Result<BakedPath> build_path(const RawPath& raw, const BuildOptions& options = {});

}  // namespace pathrail
