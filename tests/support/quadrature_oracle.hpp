// An arc-length oracle independent of the library: adaptive Gauss-Kronrod 7/15 of |p'(u)| on a
// cubic Bézier, written from the textbook nodes (the library uses Gauss-Legendre 10).
#pragma once

#include <cmath>

#include "pathrail/path/bezier.hpp"

namespace pathrail_test {

inline double gk_speed(const pathrail::BezierSegment& s, double u) {
  const double v = 1.0 - u;
  const glm::dvec3 d = 3.0 * (v * v * (s.p[1] - s.p[0]) + 2.0 * v * u * (s.p[2] - s.p[1]) + u * u * (s.p[3] - s.p[2]));
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

/// Length of `s` over [a, b] to about `tolerance` absolute, by adaptive Gauss-Kronrod 7/15.
inline double gk_length(const pathrail::BezierSegment& s, double a, double b, double tolerance, int depth = 0) {
  static const double xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
  static const double wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  static const double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                               0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double kronrod = wgk[7] * gk_speed(s, c);
  double gauss = wg[3] * gk_speed(s, c);
  for (int j = 0; j < 7; ++j) {
    const double f = gk_speed(s, c - h * xgk[j]) + gk_speed(s, c + h * xgk[j]);
    kronrod += wgk[j] * f;
    if (j % 2 == 1) gauss += wg[j / 2] * f;
  }
  kronrod *= h;
  gauss *= h;
  if (std::fabs(kronrod - gauss) <= tolerance || depth > 50) return kronrod;
  return gk_length(s, a, c, 0.5 * tolerance, depth + 1) + gk_length(s, c, b, 0.5 * tolerance, depth + 1);
}

}  // namespace pathrail_test
