#include "pathrail/tools/continuity.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

using detail::norm;

bool near(const glm::dvec3& a, const glm::dvec3& b, double tolerance, double floor_scale) {
  return norm(a - b) <= tolerance * std::max({norm(a), norm(b), floor_scale});
}

// Tangent direction at a join: the first non-zero derivative (a zero velocity takes its direction
// from the next term of the hodograph). Zero when the curve is constant there.
glm::dvec3 direction(const SegmentDerivatives& d, double tiny) {
  for (const glm::dvec3* v : {&d.d1, &d.d2, &d.d3}) {
    const double length = norm(*v);
    if (length > tiny) return *v / length;
  }
  return glm::dvec3(0.0);
}

// Curvature vector (d2 - (d2.T) T) / |d1|^2; zero where the velocity vanishes.
glm::dvec3 curvature_vector(const glm::dvec3& d1, const glm::dvec3& d2) {
  const double speed2 = d1.x * d1.x + d1.y * d1.y + d1.z * d1.z;
  if (!(speed2 > 0.0)) return glm::dvec3(0.0);
  const glm::dvec3 t = d1 / std::sqrt(speed2);
  const double along = d2.x * t.x + d2.y * t.y + d2.z * t.z;
  return (d2 - along * t) / speed2;
}

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 c(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
  return std::atan2(norm(c), a.x * b.x + a.y * b.y + a.z * b.z);
}

double path_extent(const BakedPath& path) {
  if (path.segments().empty()) return 0.0;
  glm::dvec3 lo = path.segments().front().p[0], hi = lo;
  for (const BezierSegment& s : path.segments())
    for (const glm::dvec3& p : s.p) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return norm(hi - lo);
}

}  // namespace

const char* continuity_parameter_name(ContinuityParameter p) noexcept {
  return p == ContinuityParameter::kTime ? "time" : "global";
}

JoinContinuity join_continuity(const BezierSegment& a, const BezierSegment& b, double extent,
                               const ContinuityOptions& options, double duration_a, double duration_b) {
  SegmentDerivatives left = evaluate_derivatives(a, 1.0);
  SegmentDerivatives right = evaluate_derivatives(b, 0.0);
  const double ka = 1.0 / duration_a, kb = 1.0 / duration_b;
  left.d1 *= ka;
  left.d2 *= ka * ka;
  left.d3 *= ka * ka * ka;
  right.d1 *= kb;
  right.d2 *= kb * kb;
  right.d3 *= kb * kb * kb;

  const double tol = options.tolerance;
  const double tiny = 1e-300;
  JoinContinuity j;
  j.position_gap = norm(right.position - left.position);
  j.derivative_jump = norm(right.d1 - left.d1);
  j.second_derivative_jump = norm(right.d2 - left.d2);
  const double speed_left = norm(left.d1), speed_right = norm(right.d1);
  j.tangent_ratio = speed_left > 0.0 ? speed_right / speed_left : (speed_right > 0.0 ? INFINITY : 1.0);
  const glm::dvec3 dir_left = direction(left, tiny), dir_right = direction(right, tiny);
  j.tangent_angle = angle_between(dir_left, dir_right);
  const glm::dvec3 k_left = curvature_vector(left.d1, left.d2);
  const glm::dvec3 k_right = curvature_vector(right.d1, right.d2);
  j.curvature_jump = norm(k_right - k_left);

  const bool c0 = j.position_gap <= tol * std::max(extent, tiny);
  if (!c0) {
    j.c = j.g = -1;
    return j;
  }
  j.c = 0;
  if (near(left.d1, right.d1, tol, extent)) {
    j.c = 1;
    if (near(left.d2, right.d2, tol, extent)) j.c = 2;
  }
  j.g = 0;
  // Direction tolerance grows where the velocity is small next to the extent (the derivative is a
  // difference of nearby control points there, and carries their rounding).
  const double speed = std::max(std::min(speed_left, speed_right), tiny);
  const double dir_tol = tol * std::max(1.0, extent / speed);
  if (norm(dir_right - dir_left) <= dir_tol) {
    j.g = 1;
    const double curvature_scale = std::max({norm(k_left), norm(k_right), 1.0 / std::max(extent, tiny)});
    if (j.curvature_jump <= dir_tol * curvature_scale) j.g = 2;
  }
  return j;
}

std::vector<JoinContinuity> analyze_continuity(const BakedPath& path, const ContinuityOptions& options) {
  std::vector<JoinContinuity> joins;
  const std::size_t n = path.segment_count();
  if (n == 0) return joins;
  const double extent = path_extent(path);
  const ContinuityParameter parameter = path.has_times() ? ContinuityParameter::kTime : ContinuityParameter::kGlobal;
  const std::vector<double>& knots = path.knots();
  auto duration = [&](std::size_t i) { return path.has_times() ? knots[i + 1] - knots[i] : 1.0; };
  auto join = [&](std::size_t before, std::size_t after, std::size_t knot) {
    JoinContinuity j;
    if (path.kind() == PathKind::kStep) {
      // A step path jumps unless the two keys are equal, in which case it is constant there.
      const glm::dvec3 a = path.segments()[before].p[0];
      const glm::dvec3 b = after == 0 && path.closed() ? path.segments()[0].p[0] : path.segments()[after].p[0];
      j.position_gap = norm(b - a);
      j.c = j.g = j.position_gap <= options.tolerance * std::max(extent, 1e-300) ? 2 : -1;
    } else {
      j = join_continuity(path.segments()[before], path.segments()[after], extent, options, duration(before),
                          duration(after));
    }
    j.knot = knot;
    j.parameter = parameter;
    joins.push_back(j);
  };
  for (std::size_t k = 1; k < n; ++k) join(k - 1, k, k);
  if (path.closed()) join(n - 1, 0, 0);
  return joins;
}

}  // namespace pathrail
