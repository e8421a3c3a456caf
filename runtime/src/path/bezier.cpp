#include "pathrail/path/bezier.hpp"

namespace pathrail {

glm::dvec3 evaluate(const BezierSegment& s, double u) noexcept {
  // de Casteljau: stable for u in [0, 1], and exact at both ends (p0 at u = 0, p3 at u = 1).
  if (u == 1.0) return s.p[3];
  const double v = 1.0 - u;
  const glm::dvec3 a = v * s.p[0] + u * s.p[1];
  const glm::dvec3 b = v * s.p[1] + u * s.p[2];
  const glm::dvec3 c = v * s.p[2] + u * s.p[3];
  const glm::dvec3 d = v * a + u * b;
  const glm::dvec3 e = v * b + u * c;
  return v * d + u * e;
}

SegmentDerivatives evaluate_derivatives(const BezierSegment& s, double u) noexcept {
  const double v = 1.0 - u;
  // The hodograph is a quadratic Bézier of 3 (p[i+1] - p[i]); its own hodograph a line.
  const glm::dvec3 q0 = s.p[1] - s.p[0];
  const glm::dvec3 q1 = s.p[2] - s.p[1];
  const glm::dvec3 q2 = s.p[3] - s.p[2];
  const glm::dvec3 r0 = q1 - q0;
  const glm::dvec3 r1 = q2 - q1;
  SegmentDerivatives out;
  out.position = evaluate(s, u);
  out.d1 = 3.0 * (v * v * q0 + 2.0 * v * u * q1 + u * u * q2);
  out.d2 = 6.0 * (v * r0 + u * r1);
  out.d3 = 6.0 * (r1 - r0);
  return out;
}

void split(const BezierSegment& s, double u, BezierSegment* left, BezierSegment* right) noexcept {
  const double v = 1.0 - u;
  const glm::dvec3 a = v * s.p[0] + u * s.p[1];
  const glm::dvec3 b = v * s.p[1] + u * s.p[2];
  const glm::dvec3 c = v * s.p[2] + u * s.p[3];
  const glm::dvec3 d = v * a + u * b;
  const glm::dvec3 e = v * b + u * c;
  const glm::dvec3 m = v * d + u * e;
  const BezierSegment original = s;  // `left` or `right` may alias `s`
  if (left) left->p = {original.p[0], a, d, m};
  if (right) right->p = {m, e, c, original.p[3]};
}

std::array<glm::dvec3, 4> to_power_basis(const BezierSegment& s) noexcept {
  const glm::dvec3& p0 = s.p[0];
  const glm::dvec3& p1 = s.p[1];
  const glm::dvec3& p2 = s.p[2];
  const glm::dvec3& p3 = s.p[3];
  return {p0, 3.0 * (p1 - p0), 3.0 * (p0 - 2.0 * p1 + p2), (p3 - p0) + 3.0 * (p1 - p2)};
}

glm::dvec3 evaluate_bezier(const std::vector<glm::dvec3>& control, double u) {
  if (control.empty()) return glm::dvec3(0.0);
  std::vector<glm::dvec3> work = control;
  const double v = 1.0 - u;
  for (std::size_t level = work.size() - 1; level > 0; --level)
    for (std::size_t i = 0; i < level; ++i) work[i] = v * work[i] + u * work[i + 1];
  return work[0];
}

glm::dvec3 bezier_start_tangent(const std::vector<glm::dvec3>& control) {
  if (control.size() < 2) return glm::dvec3(0.0);
  const double n = static_cast<double>(control.size() - 1);
  return n * (control[1] - control[0]);
}

glm::dvec3 bezier_end_tangent(const std::vector<glm::dvec3>& control) {
  if (control.size() < 2) return glm::dvec3(0.0);
  const std::size_t last = control.size() - 1;
  return static_cast<double>(last) * (control[last] - control[last - 1]);
}

std::vector<glm::dvec3> elevate_degree(const std::vector<glm::dvec3>& control) {
  if (control.empty()) return {};
  const std::size_t n = control.size() - 1;
  std::vector<glm::dvec3> out(n + 2);
  out[0] = control[0];
  out[n + 1] = control[n];
  const double inv = 1.0 / static_cast<double>(n + 1);
  for (std::size_t i = 1; i <= n; ++i) {
    const double a = static_cast<double>(i) * inv;
    out[i] = a * control[i - 1] + (1.0 - a) * control[i];
  }
  return out;
}

}  // namespace pathrail
