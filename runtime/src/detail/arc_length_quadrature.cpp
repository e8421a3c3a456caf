#include "detail/arc_length_quadrature.hpp"

#include <cmath>

namespace pathrail::detail {

namespace {

// 10-point Gauss-Legendre nodes and weights on [-1, 1] (positive half; symmetric).
constexpr double kNodes[5] = {0.1488743389816312108848260, 0.4333953941292471907992659,
                              0.6794095682990244062343274, 0.8650633666889845107320967,
                              0.9739065285171717200779640};
constexpr double kWeights[5] = {0.2955242247147528701738930, 0.2692667193099963550912269,
                                0.2190863625159820439955349, 0.1494513491505805931457763,
                                0.0666713443086881375935688};

double speed(const BezierSegment& s, double u) noexcept {
  const glm::dvec3 d = evaluate_derivatives(s, u).d1;
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

double adaptive(const BezierSegment& s, double a, double b, double whole, double tolerance, int depth) noexcept {
  const double mid = 0.5 * (a + b);
  const double left = gauss_legendre_length(s, a, mid);
  const double right = gauss_legendre_length(s, mid, b);
  const double both = left + right;
  // `tolerance` is absolute (relative to the whole segment's length), so tiny sub-intervals near a
  // cusp stop early instead of chasing a relative error of their own.
  if (depth >= 40 || std::fabs(both - whole) <= tolerance) return both;
  return adaptive(s, a, mid, left, tolerance, depth + 1) + adaptive(s, mid, b, right, tolerance, depth + 1);
}

}  // namespace

double gauss_legendre_length(const BezierSegment& s, double a, double b) noexcept {
  const double half = 0.5 * (b - a);
  const double center = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double offset = half * kNodes[i];
    sum += kWeights[i] * (speed(s, center - offset) + speed(s, center + offset));
  }
  return half * sum;
}

double segment_arc_length(const BezierSegment& s, double relative_tolerance, double u0, double u1) noexcept {
  if (!(u1 > u0)) return 0.0;
  const double estimate = gauss_legendre_length(s, u0, u1);
  // The chord is a lower bound of the length that a cusp cannot hide, unlike the estimate.
  const glm::dvec3 chord = evaluate(s, u1) - evaluate(s, u0);
  const double scale = std::fmax(estimate, std::sqrt(chord.x * chord.x + chord.y * chord.y + chord.z * chord.z));
  return adaptive(s, u0, u1, estimate, relative_tolerance * scale + 1e-300, 0);
}

}  // namespace pathrail::detail
