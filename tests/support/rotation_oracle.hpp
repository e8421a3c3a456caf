// Rotations written out from the rotation matrix of a unit quaternion, independent of the library's
// and glm's quaternion code: the oracle of the transform and rail orientation tests.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace pathrail_test {

/// The rotation matrix of a unit quaternion (w, x, y, z), written out (columns).
inline glm::dmat3 quat_matrix(const glm::dquat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  glm::dmat3 m;
  m[0] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
  m[1] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
  m[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
  return m;
}
inline glm::dvec3 rotate(const glm::dquat& q, const glm::dvec3& v) { return quat_matrix(q) * v; }

}  // namespace pathrail_test
