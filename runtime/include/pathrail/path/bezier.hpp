// Cubic Bézier segments: the one canonical form every path kind bakes to. Evaluation of position
// and derivatives, de Casteljau splitting, and general degree-n Bézier helpers.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace pathrail {

/// One cubic Bézier segment, p(u) = sum_i B_i^3(u) p[i] for u in [0, 1].
struct BezierSegment {
  std::array<glm::dvec3, 4> p{};
};

/// Position, and the first three derivatives with respect to u, at one u.
struct SegmentDerivatives {
  glm::dvec3 position{0.0};
  glm::dvec3 d1{0.0};  ///< dp/du
  glm::dvec3 d2{0.0};  ///< d2p/du2
  glm::dvec3 d3{0.0};  ///< d3p/du3 (constant on a cubic)
};

/// Position at u (any real u; [0, 1] is the segment). Exact at u = 0 and u = 1 (returns p0, p3).
glm::dvec3 evaluate(const BezierSegment& s, double u) noexcept;
/// Position and derivatives with respect to u.
SegmentDerivatives evaluate_derivatives(const BezierSegment& s, double u) noexcept;

/// Splits at u in [0, 1] by de Casteljau: `left` covers [0, u], `right` [u, 1], each reparameterized
/// to [0, 1]. Both halves reproduce the original curve; left.p[3] == right.p[0] exactly.
void split(const BezierSegment& s, double u, BezierSegment* left, BezierSegment* right) noexcept;

/// The power-basis coefficients c such that p(u) = c0 + c1 u + c2 u^2 + c3 u^3.
std::array<glm::dvec3, 4> to_power_basis(const BezierSegment& s) noexcept;

/// Degree-n Bézier of n + 1 control points (n >= 0) at u, by de Casteljau. Empty input gives 0.
glm::dvec3 evaluate_bezier(const std::vector<glm::dvec3>& control, double u);
/// End tangents of a degree-n Bézier: p'(0) = n (p1 - p0), p'(1) = n (pn - pn-1); zero when n = 0.
glm::dvec3 bezier_start_tangent(const std::vector<glm::dvec3>& control);
glm::dvec3 bezier_end_tangent(const std::vector<glm::dvec3>& control);
/// Degree elevation: the n + 2 control points of the same curve at degree n + 1.
std::vector<glm::dvec3> elevate_degree(const std::vector<glm::dvec3>& control);

}  // namespace pathrail
