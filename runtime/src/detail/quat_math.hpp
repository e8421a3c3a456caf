// The rails' quaternion helpers (private: not installed): normalization with an identity
// fallback, the 4D dot product, shortest-arc slerp, and log/exp for Shoemake's squad.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "detail/vec_math.hpp"

namespace pathrail::detail {

/// q / |q|, or the identity for a zero quaternion.
inline glm::dquat normalized(const glm::dquat& q) noexcept {
  const double l = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return l > 0.0 ? q / l : glm::dquat(1, 0, 0, 0);
}

inline double qdot(const glm::dquat& a, const glm::dquat& b) noexcept {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

/// Shortest-arc slerp of unit quaternions, exact at both ends, normalized.
inline glm::dquat slerp_short(const glm::dquat& a, glm::dquat b, double t) noexcept {
  if (t <= 0.0) return a;
  if (t >= 1.0) return b;
  double c = qdot(a, b);
  if (c < 0.0) {
    b = -b;
    c = -c;
  }
  if (c > 1.0 - 1e-12) return normalized(a + t * (b - a));  // nearly equal: lerp is exact enough
  const double theta = std::acos(std::min(c, 1.0));
  const double s = std::sin(theta);
  return normalized(a * (std::sin((1.0 - t) * theta) / s) + b * (std::sin(t * theta) / s));
}

/// log of a unit quaternion: (0, half angle times axis).
inline glm::dquat quat_log(const glm::dquat& q) noexcept {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = norm(v);
  if (s < 1e-15) return glm::dquat(0.0, v.x, v.y, v.z);
  const double angle = std::atan2(s, q.w);
  const glm::dvec3 r = v * (angle / s);
  return glm::dquat(0.0, r.x, r.y, r.z);
}

/// exp of a pure quaternion (0, v).
inline glm::dquat quat_exp(const glm::dquat& q) noexcept {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double a = norm(v);
  if (a < 1e-15) return normalized(glm::dquat(1.0, v.x, v.y, v.z));
  const glm::dvec3 r = v * (std::sin(a) / a);
  return glm::dquat(std::cos(a), r.x, r.y, r.z);
}

}  // namespace pathrail::detail
