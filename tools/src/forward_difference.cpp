#include "pathrail/tools/forward_difference.hpp"

#include <algorithm>
#include <cmath>

namespace pathrail {

namespace {

// Position and the three forward differences at u with step h, from the power basis c (relative to
// the segment's first point), in double.
struct Differences {
  glm::dvec3 p, d1, d2, d3;
};

Differences differences_at(const std::array<glm::dvec3, 4>& c, double u, double h) {
  const double h2 = h * h, h3 = h2 * h;
  Differences d;
  d.p = ((c[3] * u + c[2]) * u + c[1]) * u + c[0];
  d.d1 = c[1] * h + c[2] * (2.0 * u * h + h2) + c[3] * (3.0 * u * u * h + 3.0 * u * h2 + h3);
  d.d2 = c[2] * (2.0 * h2) + c[3] * (6.0 * u * h2 + 6.0 * h3);
  d.d3 = c[3] * (6.0 * h3);
  return d;
}

template <typename Vec>
void run(const BezierSegment& segment, std::size_t steps, const ForwardDifferenceOptions& options, Vec* work) {
  using T = typename Vec::value_type;
  std::array<glm::dvec3, 4> c = to_power_basis(segment);
  c[0] = glm::dvec3(0.0);  // relative to the first point
  if (steps == 0) {
    work[0] = Vec(T(0));
    return;
  }
  const double h = 1.0 / static_cast<double>(steps);
  const std::size_t every = options.reanchor_every == 0 ? steps : options.reanchor_every;
  Vec p(T(0)), d1(T(0)), d2(T(0)), d3(T(0));
  for (std::size_t k = 0; k <= steps; ++k) {
    if (k % every == 0) {
      const Differences d = differences_at(c, static_cast<double>(k) * h, h);
      p = Vec(d.p);
      d1 = Vec(d.d1);
      d2 = Vec(d.d2);
      d3 = Vec(d.d3);
    }
    work[k] = p;
    p += d1;
    d1 += d2;
    d2 += d3;
  }
  work[0] = Vec(T(0));
}

}  // namespace

void evaluate_uniform(const BezierSegment& segment, std::size_t steps, glm::dvec3* out) noexcept {
  if (steps == 0) {
    out[0] = segment.p[0];
    return;
  }
  for (std::size_t k = 0; k <= steps; ++k)
    out[k] = evaluate(segment, static_cast<double>(k) / static_cast<double>(steps));
}

void forward_difference(const BezierSegment& segment, std::size_t steps, const ForwardDifferenceOptions& options,
                        glm::dvec3* out) noexcept {
  run(segment, steps, options, out);
  for (std::size_t k = 0; k <= steps; ++k) out[k] += segment.p[0];
  out[0] = segment.p[0];
}

void forward_difference(const BezierSegment& segment, std::size_t steps, const ForwardDifferenceOptions& options,
                        glm::vec3* out) noexcept {
  run(segment, steps, options, out);
  for (std::size_t k = 0; k <= steps; ++k) out[k] = glm::vec3(segment.p[0] + glm::dvec3(out[k]));
}

double forward_difference_error_bound(const BezierSegment& segment, std::size_t steps,
                                      const ForwardDifferenceOptions& options, bool single_precision) noexcept {
  const std::array<glm::dvec3, 4> c = to_power_basis(segment);
  double s = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    s = std::max(s, std::fabs(c[1][axis]) + std::fabs(c[2][axis]) + std::fabs(c[3][axis]));
  const std::size_t k = options.reanchor_every == 0 ? steps : std::min(steps, options.reanchor_every);
  double m = 0.0;
  for (const glm::dvec3& p : segment.p)
    for (int axis = 0; axis < 3; ++axis) m = std::max(m, std::fabs(p[axis]));
  const double eps = single_precision ? 0x1.0p-24 : 0x1.0p-53;
  const double rounding = 8.0 * 0x1.0p-53 * m + (single_precision ? 0x1.0p-24 * m : 0.0);
  return eps * (7.0 * static_cast<double>(k) + 32.0) * s + rounding;
}

}  // namespace pathrail
