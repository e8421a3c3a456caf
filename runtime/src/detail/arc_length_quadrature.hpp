// Arc length of a cubic Bézier segment by adaptive Gauss-Legendre quadrature of |p'(u)|, with the
// speed taken from the hodograph in power form (a handful of multiply-adds per evaluation).
#pragma once

#include <algorithm>
#include <cmath>

#include "pathrail/path/bezier.hpp"

namespace pathrail::detail {

/// The hodograph of a cubic Bézier in power form: p'(u) = a + u (b + u c), p''(u) = b + 2 u c.
struct Hodograph {
  glm::dvec3 a, b, c;
  explicit Hodograph(const BezierSegment& s) noexcept {
    const glm::dvec3 q0 = s.p[1] - s.p[0], q1 = s.p[2] - s.p[1], q2 = s.p[3] - s.p[2];
    a = 3.0 * q0;
    b = 6.0 * (q1 - q0);
    c = 3.0 * (q0 - 2.0 * q1 + q2);
  }
  /// False when every coefficient is below 1e-140 in magnitude: the speed's squares are then
  /// denormal or zero (a few significant digits at most), so a length cannot be integrated to any
  /// relative tolerance, and the adaptive quadrature used to bisect to its depth cap everywhere (a
  /// hang). Such a segment's arc length counts as 0, as for a segment that does not move.
  bool resolved() const noexcept {
    const double m = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z), std::fabs(b.x), std::fabs(b.y),
                               std::fabs(b.z), std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)});
    return m >= 1e-140;
  }
  /// |p'(u)|.
  double speed(double u) const noexcept {
    const glm::dvec3 d = a + u * (b + u * c);
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  }
  /// |p'(u)| and its derivative (p'.p'') / |p'| (0 where the speed is 0).
  void speed_and_slope(double u, double* v, double* dv) const noexcept {
    const glm::dvec3 d1 = a + u * (b + u * c);
    const glm::dvec3 d2 = b + (2.0 * u) * c;
    *v = std::sqrt(d1.x * d1.x + d1.y * d1.y + d1.z * d1.z);
    *dv = *v > 0.0 ? (d1.x * d2.x + d1.y * d2.y + d1.z * d2.z) / *v : 0.0;
  }
};

/// Gauss-Legendre (10 points) of the speed over [a, b], no adaptivity.
double gauss_length(const Hodograph& h, double a, double b) noexcept;

/// Adaptive Gauss-Legendre over [a, b] to an absolute `tolerance`, starting from the 10-point
/// estimate `whole` of the interval; depth-capped at 30 and limited to 4096 bisections in all, so
/// it ends quickly even where noise in the speed keeps the tolerance from being met anywhere.
double adaptive_length(const Hodograph& h, double a, double b, double whole, double tolerance, int depth = 0) noexcept;
/// Adaptive 15-point Gauss-Kronrod over [a, b] to an absolute `tolerance` (the embedded 7-point
/// Gauss rule's difference, halved per bisection); capped as adaptive_length. Half the speed
/// evaluations of a 10-point estimate checked against its halves, for the same accuracy on the
/// smooth spans where the table needs lengths.
double kronrod_adaptive_length(const Hodograph& h, double a, double b, double tolerance) noexcept;

/// Length of the segment over [u0, u1] (0 <= u0 <= u1 <= 1), to `relative_tolerance` of the larger
/// of the 10-point estimate and the chord (a near-cusp cannot hide the chord); a degenerate or
/// unresolved segment (Hodograph::resolved) returns 0 at once.
double segment_arc_length(const BezierSegment& s, double relative_tolerance, double u0 = 0.0, double u1 = 1.0) noexcept;

}  // namespace pathrail::detail
