// Arc length of a cubic Bézier segment by adaptive Gauss-Legendre quadrature of |p'(u)|.
#pragma once

#include "pathrail/bezier.hpp"

namespace pathrail::detail {

/// Length of the segment over [u0, u1] (0 <= u0 <= u1 <= 1), to `relative_tolerance` of the result
/// (with an absolute floor of 1e-300 so a degenerate segment returns 0 quickly). Subdivision depth
/// is capped at 40, so it always terminates.
double segment_arc_length(const BezierSegment& s, double relative_tolerance, double u0 = 0.0, double u1 = 1.0) noexcept;

/// Gauss-Legendre (10 points) of |p'(u)| over [a, b], no adaptivity.
double gauss_legendre_length(const BezierSegment& s, double a, double b) noexcept;

}  // namespace pathrail::detail
