// Drawing a cubic segment at uniform parameter steps: direct evaluation (the baseline) and forward
// differencing (three additions per coordinate per step after set-up), in double and in float, with
// an optional re-anchoring every K steps that bounds the drift, and the documented error bound.
//
// Error model (see forward_difference_error_bound): with power-basis coefficients c1, c2, c3 of the
// segment measured from its first point and step h = 1/N, each step rounds three additions. An
// error made in the second difference (size ~h^2 |c|) is summed twice more, one in the first
// difference (~h |c|) once, so every kind of rounding contributes at most ~eps |c| per step and the
// drift after K steps since the last (direct) anchor is at most eps * (7 K + 32) * S per
// coordinate, S = |c1| + |c2| + |c3| (worst coordinate) and eps the unit roundoff of the scalar type
// (2^-53 double, 2^-24 float); the constants are the worst-case sums rounded up. It grows linearly
// in K, not cubically, because the increments shrink with the step. The bound also covers the
// rounding of direct evaluation and of the final p0 + offset (8 * 2^-53 * M, plus 2^-24 * M for
// float output, M the largest control-point coordinate). Measured on a unit-size segment
// (tests/tools, docs/drawing.md): double drifts 8e-14 at 10^3 steps and 2e-11 at 10^6; float 3e-5 at 10^3
// and 4e-2 at 10^6; float re-anchored every 64 steps stays below 2e-6 at any length. Float work is done relative to the
// segment's first point, and the result is rounded to float once, at the end, so precision holds
// far from the world origin.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>

#include "pathrail/path/bezier.hpp"

namespace pathrail {

/// Options of forward differencing.
struct ForwardDifferenceOptions {
  /// Re-evaluate position and differences directly every this many steps (0: never). Bounds the
  /// drift to that of `reanchor_every` steps at the cost of one direct set-up per anchor.
  std::size_t reanchor_every = 0;
};

/// Direct evaluation at u_k = k / steps, k = 0 .. steps: writes steps + 1 points to out (which must
/// hold that many). steps >= 1 (0 writes the single point p0). out[0] = p0 and out[steps] = p3
/// exactly.
void evaluate_uniform(const BezierSegment& segment, std::size_t steps, glm::dvec3* out) noexcept;

/// Forward differencing in double at u_k = k / steps: steps + 1 points to out. After set-up each
/// step is p += d1, d1 += d2, d2 += d3 (three additions per coordinate). out[0] = p0 exactly; the
/// last point is within forward_difference_error_bound() of p3 (not forced to it).
void forward_difference(const BezierSegment& segment, std::size_t steps, const ForwardDifferenceOptions& options,
                        glm::dvec3* out) noexcept;

/// The same in float arithmetic, relative to the segment's first point; each output is the double
/// sum p0 + offset rounded once to float. Same layout and bound (with float's eps, plus the final
/// rounding of the absolute position, 2^-24 |p| per coordinate).
void forward_difference(const BezierSegment& segment, std::size_t steps, const ForwardDifferenceOptions& options,
                        glm::vec3* out) noexcept;

/// The documented worst-case drift (max over coordinates and steps of |forward - direct|, world
/// units) between forward differencing with `steps` steps and the given re-anchoring, in double
/// (`single_precision` false) or float arithmetic, and direct evaluation in double: eps * (7 K + 32) * S + 8 * 2^-53 * M (+ 2^-24 * M in float), with K = min(steps,
/// reanchor_every or steps), S the largest over coordinates of |c1| + |c2| + |c3| (power basis
/// from p0), M the largest |coordinate| of the control points and eps the unit roundoff.
double forward_difference_error_bound(const BezierSegment& segment, std::size_t steps,
                                      const ForwardDifferenceOptions& options, bool single_precision) noexcept;

}  // namespace pathrail
