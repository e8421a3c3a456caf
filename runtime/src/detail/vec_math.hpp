// The runtime's small vector math, in one place (private: not installed). dot, norm and cross are
// written out component by component, in this order, so every caller rounds the same way;
// safe_norm and safe_unit keep their length at any magnitude: the plain formula where the sum of
// squares is safe, and otherwise taken of v scaled by its largest component, so that neither tiny
// (below about 1e-154) nor huge vectors lose their length to underflow or overflow of the squares.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

// Inlines a small function on a sampling path whatever the compiler's size heuristics decide (a
// call there costs as much as the arithmetic it saves).
#if defined(__GNUC__) || defined(__clang__)
#define PATHRAIL_HOT_INLINE __attribute__((always_inline)) inline
#else
#define PATHRAIL_HOT_INLINE inline
#endif

namespace pathrail::detail {

inline double dot(const glm::dvec3& a, const glm::dvec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// sqrt(x² + y² + z²), the plain formula (see safe_norm for any magnitude).
inline double norm(const glm::dvec3& v) noexcept { return std::sqrt(dot(v, v)); }

inline glm::dvec3 cross(const glm::dvec3& a, const glm::dvec3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline bool finite3(const glm::dvec3& v) noexcept {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// The largest |component| of v.
inline double largest_component(const glm::dvec3& v) noexcept {
  return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

/// |v|; bit for bit the plain sqrt(x² + y² + z²) where that sum lies in [1e-290, 1e290].
inline double safe_norm(const glm::dvec3& v) noexcept {
  const double sum = v.x * v.x + v.y * v.y + v.z * v.z;
  if (sum >= 1e-290 && sum <= 1e290) return std::sqrt(sum);
  const double m = largest_component(v);
  if (!(m > 0.0) || !std::isfinite(m)) return std::sqrt(sum);
  const glm::dvec3 w = v / m;
  return m * std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
}

/// v / |v| for a non-zero finite v whose safe_norm is `length` (the caller has it already). Where
/// the length is out of the safe range, v is first scaled by its largest component, since dividing
/// by a denormal length (itself rounded to the denormal grid) gave vectors of length 0.97 (found
/// by fuzz_builder_numerics); in the range it is v / length, bit for bit.
inline glm::dvec3 safe_unit(const glm::dvec3& v, double length) noexcept {
  if (length >= 1e-145 && length <= 1e145) return v / length;
  const double m = largest_component(v);
  if (!(m > 0.0) || !std::isfinite(m)) return v / length;
  const glm::dvec3 w = v / m;
  return w / std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
}

}  // namespace pathrail::detail
