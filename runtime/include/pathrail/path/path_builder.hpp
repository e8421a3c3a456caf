// build_path(): RawPath -> BakedPath. Validates first (RawPath::validate); after that, building
// fails only on the arc-length table's size limit (ArcLengthOptions::max_table_entries). Every kind
// but step becomes piecewise cubic Bézier exactly (G_bezier = M_bezier^-1 M G for any cubic basis
// M), and the arc-length table is baked.
#pragma once

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/raw_path.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// Options for building. Defaults suit paths in metres from millimetres to kilometres.
struct BuildOptions {
  /// The distance -> (segment, u) table: its relative speed-error tolerance (default 1e-6) and the
  /// cap on sub-intervals per segment. Segment lengths themselves are integrated to 1e-13.
  ArcLengthOptions arc_length;
};

/// Validates `raw` and bakes it. The error's location is relative to the path ("points/3").
/// Failures after validation: kOutOfRange at a segment's first point ("points/I") when the
/// numbers overflow while baking (control points more than about 1e150 apart, or non-finite
/// control points from huge tangents or tension), and kLimitExceeded (empty location, the message
/// names the path) when the arc-length table would need more than
/// options.arc_length.max_table_entries entries.
Result<BakedPath> build_path(const RawPath& raw, const BuildOptions& options = {});

}  // namespace pathrail
