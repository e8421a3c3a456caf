// RawPath: the authoring side of a path. Plain, editable data (from a rail file, glTF or code);
// validate() says whether PathBuilder can bake it, naming the rule and the key index that failed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/core/status.hpp"
#include "pathrail/path/path_kind.hpp"

namespace pathrail {

/// Default Catmull-Rom knot exponent: centripetal.
inline constexpr double kDefaultAlpha = 0.5;
/// Default tension: tangents are 2 s times the standard ones, so 0.5 is the standard curve.
inline constexpr double kDefaultTension = 0.5;

/// A path as authored. Validity rules (validate() checks them in this order):
///  1. every coordinate, tangent and time is finite;
///  2. enough points for the kind: catmull-rom and bspline >= 2 (>= 3 closed); hermite and
///     linear >= 2; step >= 1; bezier 3n+1 with n >= 1 (3n with n >= 1 closed);
///  3. hermite: `tangents` has one per point, or `in_tangents` and `out_tangents` one per point each
///     (never both forms); no tangents at all means the Catmull-Rom rule with `tension`;
///     other kinds must not have tangents;
///  4. `times`, when present: one per knot (n + 1 for n segments) and strictly increasing;
///     bspline takes none; catmull-rom with times must not set `alpha` (the times are the knots);
///  5. catmull-rom: alpha in [0, 1], tension finite; with alpha > 0 and no times, consecutive points
///     (and, closed, the last and first) must differ, since the knot spacing would be zero.
struct RawPath {
  std::string name;
  PathKind kind = PathKind::kCatmullRom;
  bool closed = false;
  /// Number of coordinates the author wrote per point (2 or 3); 2D points have z = 0. Writers keep it.
  int dimensions = 3;
  std::vector<glm::dvec3> points;
  /// Seconds, one per knot; empty means knot i sits at global parameter i.
  std::vector<double> times;

  // catmull-rom (and hermite's omitted tangents)
  /// Knot exponent in [0, 1]: 0 uniform, 0.5 centripetal, 1 chordal. Ignored unless catmull-rom.
  double alpha = kDefaultAlpha;
  /// True when the author wrote `alpha` (a catmull-rom path with times must not).
  bool alpha_given = false;
  double tension = kDefaultTension;
  EndMode ends = EndMode::kReflect;

  // hermite
  std::vector<glm::dvec3> tangents;      ///< One per point, or empty.
  std::vector<glm::dvec3> in_tangents;   ///< One per point (the first is unused), or empty.
  std::vector<glm::dvec3> out_tangents;  ///< One per point (the last is unused), or empty.

  /// Number of segments this path has once built (0 when too few points to tell).
  std::size_t segment_count() const noexcept;
  /// Number of knots (segment_count() + 1), i.e. how many `times` it takes; 1 for a single-key step.
  std::size_t knot_count() const noexcept;
  /// Fewest points the kind takes (rule 2): 1 step, 2 hermite and linear, 2 catmull-rom and
  /// bspline (3 closed), 4 bezier (3 closed).
  std::size_t minimum_points() const noexcept;

  /// Checks the rules above. The location is relative to the path ("points/7", "times/3"), so an
  /// importer can prefix it with the path's own JSON pointer.
  Status validate() const;
};

}  // namespace pathrail
