// Continuity at every join of a baked path: the highest k (0, 1, 2) with C^k (derivatives equal in
// the path's parameter) and with G^k (same point, tangent direction, curvature vector), and the
// numbers behind the verdict.
#pragma once

#include <cstddef>
#include <vector>

#include "pathrail/path/baked_path.hpp"

namespace pathrail {

/// The parameter C^k is measured in: the global parameter (segment i covers [i, i + 1]), or time
/// in seconds when the path has times.
enum class ContinuityParameter { kGlobal, kTime };
const char* continuity_parameter_name(ContinuityParameter p) noexcept;

/// Continuity at one knot, from the segment ending there to the one starting there.
struct JoinContinuity {
  std::size_t knot = 0;  ///< 1 .. n-1 for interior joins; 0 for a closed path's seam.
  int c = 0;             ///< Highest k <= 2 with C^k; -1 when the two sides do not even meet (step).
  int g = 0;             ///< Highest k <= 2 with G^k; -1 likewise.
  ContinuityParameter parameter = ContinuityParameter::kGlobal;
  double position_gap = 0.0;         ///< |p+ - p-|, world units.
  double tangent_ratio = 1.0;        ///< |p'+| / |p'-| (1 when C1; 0/0 is reported as 1).
  double tangent_angle = 0.0;        ///< Angle between the tangent directions, radians.
  double derivative_jump = 0.0;      ///< |p'+ - p'-| in the measured parameter.
  double second_derivative_jump = 0.0;  ///< |p''+ - p''-| in the measured parameter.
  double curvature_jump = 0.0;       ///< |k+ - k-|, curvature vectors, 1 / world units.
};

struct ContinuityOptions {
  /// Relative tolerance: values agree when they differ by at most tolerance times their size (or
  /// the path's extent, for positions). Default 1e-9.
  double tolerance = 1e-9;
};

/// One entry per interior knot (1 .. n-1) and, on a closed path, one for the seam (knot 0) last.
std::vector<JoinContinuity> analyze_continuity(const BakedPath& path, const ContinuityOptions& options = {});

/// Continuity between two cubic Bézier segments `a` then `b`, derivatives in their own u (each
/// scaled by 1/duration when durations are given, i.e. measured in time).
JoinContinuity join_continuity(const BezierSegment& a, const BezierSegment& b, double extent,
                               const ContinuityOptions& options = {}, double duration_a = 1.0,
                               double duration_b = 1.0);

}  // namespace pathrail
