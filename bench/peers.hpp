// Two peer methods of uniform-speed motion, re-implemented here on the same baked curves:
//  - three.js Curve.getPointAt: getLengths() sums 200 chords over the whole curve
//    (arcLengthDivisions = 200), getUtoTmapping() binary-searches them and lerps; then getPoint(t)
//    with t mapped linearly onto the segments (CatmullRomCurve3: p = (points - 1) t).
//  - Unreal USplineComponent: ReparamStepsPerSegment = 10 keys per segment, each key the 5-point
//    Gauss-Legendre length from the segment start (GetSegmentLength), an FInterpCurve with linear
//    keys, evaluated by GetPointIndexForInputValue's binary search and a lerp. (Unreal stores the
//    table in float; this keeps double, the same precision as ours, which only helps it.)
// Both return (segment, u) so the position evaluation is the same BakedPath::position as ours.
#pragma once

#include <cstddef>
#include <vector>

#include "pathrail/path/baked_path.hpp"

namespace pathrail_bench {

class ThreeJsTable {
 public:
  explicit ThreeJsTable(const pathrail::BakedPath& path, int divisions = 200);
  /// The total (chord) length the table believes in.
  double length() const noexcept { return lengths_.back(); }
  /// getPointAt's parameter mapping: u in [0, 1] of the length -> (segment, u).
  pathrail::SegmentLocation locate_ratio(double ratio) const noexcept;
  std::size_t memory_bytes() const noexcept { return lengths_.size() * sizeof(double); }

 private:
  std::vector<double> lengths_;  // divisions + 1 cumulative chord lengths
  std::size_t segments_ = 0;
};

class UnrealTable {
 public:
  explicit UnrealTable(const pathrail::BakedPath& path, int steps_per_segment = 10);
  /// The total (GL5) length the table believes in.
  double length() const noexcept { return keys_.back().in; }
  /// GetInputKeyAtDistanceAlongSpline: distance -> (segment, u).
  pathrail::SegmentLocation locate_distance(double distance) const noexcept;
  std::size_t memory_bytes() const noexcept { return keys_.size() * sizeof(Key); }

 private:
  struct Key {
    double in;   // distance
    double out;  // global parameter
  };
  std::vector<Key> keys_;
  std::size_t segments_ = 0;
};

}  // namespace pathrail_bench
