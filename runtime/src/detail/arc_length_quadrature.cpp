#include "detail/arc_length_quadrature.hpp"

#include <algorithm>

namespace pathrail::detail {

namespace {

// 10-point Gauss-Legendre nodes and weights on [-1, 1] (positive half; symmetric).
constexpr double kNodes[5] = {0.1488743389816312108848260, 0.4333953941292471907992659,
                              0.6794095682990244062343274, 0.8650633666889845107320967,
                              0.9739065285171717200779640};
constexpr double kWeights[5] = {0.2955242247147528701738930, 0.2692667193099963550912269,
                                0.2190863625159820439955349, 0.1494513491505805931457763,
                                0.0666713443086881375935688};

}  // namespace

double gauss_length(const Hodograph& h, double a, double b) noexcept {
  const double half = 0.5 * (b - a), center = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double offset = half * kNodes[i];
    sum += kWeights[i] * (h.speed(center - offset) + h.speed(center + offset));
  }
  return half * sum;
}

namespace {

// The recursion of adaptive_length; `budget` counts the bisections left to the whole call.
double adaptive_part(const Hodograph& h, double a, double b, double whole, double tolerance, int depth, int* budget) {
  const double mid = 0.5 * (a + b);
  const double left = gauss_length(h, a, mid), right = gauss_length(h, mid, b);
  if (depth >= 30 || *budget <= 0 || std::fabs(left + right - whole) <= tolerance) return left + right;
  --*budget;
  return adaptive_part(h, a, mid, left, tolerance, depth + 1, budget) +
         adaptive_part(h, mid, b, right, tolerance, depth + 1, budget);
}

}  // namespace

double adaptive_length(const Hodograph& h, double a, double b, double whole, double tolerance, int depth) noexcept {
  int budget = 4096;
  return adaptive_part(h, a, b, whole, tolerance, depth, &budget);
}

double segment_arc_length(const BezierSegment& s, double relative_tolerance, double u0, double u1) noexcept {
  const Hodograph h(s);
  if (!(u1 > u0) || !h.resolved()) return 0.0;
  const double estimate = gauss_length(h, u0, u1);
  const glm::dvec3 chord = evaluate(s, u1) - evaluate(s, u0);
  const double scale = std::max(estimate, std::sqrt(chord.x * chord.x + chord.y * chord.y + chord.z * chord.z));
  if (!(scale > 0.0)) return 0.0;
  return adaptive_length(h, u0, u1, estimate, relative_tolerance * scale);
}

}  // namespace pathrail::detail
