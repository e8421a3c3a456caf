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

// 15-point Gauss-Kronrod nodes (positive half, the last one 0) and weights, with the embedded
// 7-point Gauss weights on the odd nodes (QUADPACK's qk15).
constexpr double kKronrodNodes[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                     0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                     0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                     0.207784955007898467600689403773245, 0.0};
constexpr double kKronrodWeights[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                       0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                       0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                       0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kGaussWeights7[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                      0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// Kronrod estimate of [a, b], and the embedded Gauss estimate's difference from it.
double kronrod_length(const Hodograph& h, double a, double b, double* error) noexcept {
  const double half = 0.5 * (b - a), center = 0.5 * (a + b);
  const double mid = h.speed(center);
  double kronrod = kKronrodWeights[7] * mid, gauss = kGaussWeights7[3] * mid;
  for (int i = 0; i < 7; ++i) {
    const double offset = half * kKronrodNodes[i];
    const double pair = h.speed(center - offset) + h.speed(center + offset);
    kronrod += kKronrodWeights[i] * pair;
    if (i % 2 == 1) gauss += kGaussWeights7[i / 2] * pair;
  }
  *error = std::fabs(half * (kronrod - gauss));
  return half * kronrod;
}

double kronrod_part(const Hodograph& h, double a, double b, double tolerance, int depth, int* budget) noexcept {
  double error;
  const double estimate = kronrod_length(h, a, b, &error);
  if (error <= tolerance || depth >= 30 || *budget <= 0) return estimate;
  --*budget;
  const double mid = 0.5 * (a + b);
  return kronrod_part(h, a, mid, 0.5 * tolerance, depth + 1, budget) +
         kronrod_part(h, mid, b, 0.5 * tolerance, depth + 1, budget);
}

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

double kronrod_adaptive_length(const Hodograph& h, double a, double b, double tolerance) noexcept {
  int budget = 4096;
  return kronrod_part(h, a, b, tolerance, 0, &budget);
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
