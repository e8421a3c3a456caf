// build_path(): RawPath -> BakedPath. Validates first (RawPath::validate); after that, building
// fails only on the arc-length table's size limit (ArcLengthOptions::max_table_entries). Every kind
// but step becomes piecewise cubic Bézier exactly (G_bezier = M_bezier^-1 M G for any cubic basis
// M), and the arc-length table is baked.
#pragma once

#include <cstddef>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/raw_path.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// Options for building. Defaults suit paths in metres from millimetres to kilometres.
struct BuildOptions {
  /// The distance -> (segment, u) table: its relative speed-error tolerance (default 1e-6) and the
  /// cap on sub-intervals per segment. Segment lengths themselves are integrated to 1e-13.
  ArcLengthOptions arc_length;

  // Budgets on what grows with a product of input sizes, checked before the work starts (a file
  // of a few megabytes must not cost gigabytes or minutes). Inclusive: a build at the budget runs.

  /// build_rail_set: the sum, over the rails it builds, of their path's segment count (each rail
  /// bakes or reads per-segment tables: frames, profiles, keys by knot). Default 2^22 = 4,194,304
  /// (65,536 rails on 64-segment paths, or 2,000 rails on a 2,097-segment one). Over it:
  /// kLimitExceeded at "/rails", before any path or rail is baked.
  std::size_t max_rail_segments = std::size_t{1} << 22;
  /// A `follow` rail's bake: its samples (rate x the followed rail's duration, + 2) times the
  /// segments of its path (what one tracker search may visit per sample). Default 2^27 =
  /// 134,217,728 (an hour at 60 Hz on a 600-segment path; a few seconds of baking at worst). Over
  /// it: kLimitExceeded at "timing/rate" of the rail, before the simulation starts.
  double max_follow_work = 134217728.0;
};

/// Validates `raw` and bakes it. The error's location is relative to the path ("points/3").
/// Failures after validation: kOutOfRange at a segment's first point ("points/I") when the
/// numbers overflow while baking (control points more than about 1e150 apart, or non-finite
/// control points from huge tangents or tension), and kLimitExceeded (empty location, the message
/// names the path) when the arc-length table would need more than
/// options.arc_length.max_table_entries entries.
Result<BakedPath> build_path(const RawPath& raw, const BuildOptions& options = {});

/// Segment i (< raw.segment_count()) of a valid raw path, exactly as build_path bakes it. Each
/// kind's rule is local: Catmull-Rom, B-spline and Hermite with omitted tangents read points
/// i - 1 .. i + 2; Hermite with tangents, linear and step points i and i + 1; Bézier its four
/// control points. So an edit re-bakes only the segments whose points it changed.
BezierSegment path_segment(const RawPath& raw, std::size_t i);

/// Which segments an edit changed: old segments [first, first + removed) are new segments
/// [first, first + inserted); every other segment is unchanged (shifted by inserted - removed
/// after the range).
struct SegmentChange {
  std::size_t first = 0;
  std::size_t removed = 0;
  std::size_t inserted = 0;
};

/// `old` (baked from some raw path with `options`) re-baked for `raw`, an edit of that raw path
/// whose segments differ only as `change` says: bakes and measures only the changed segments,
/// shares the rest with `old` (left as it was) and redoes the distances after them. Bit for bit
/// build_path(raw, options). `raw` must be valid (the editor in pathrail::tools checks the edit
/// locally, since RawPath::validate reads every point); the segment counts must agree with
/// `change` (kOutOfRange otherwise). Errors of the changed segments as build_path's.
Result<BakedPath> rebuild_path(const BakedPath& old, const RawPath& raw, SegmentChange change,
                               const BuildOptions& options = {});

}  // namespace pathrail
