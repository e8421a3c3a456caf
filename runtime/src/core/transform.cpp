#include "pathrail/core/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace pathrail {

namespace {

// T * R * S, column-major, in the precision of the arguments.
template <typename T>
glm::mat<4, 4, T> trs(const glm::vec<3, T>& position, const glm::qua<T>& rotation, const glm::vec<3, T>& scale) {
  glm::mat<4, 4, T> m = glm::mat4_cast(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::vec<4, T>(position, T(1));
  return m;
}

}  // namespace

glm::dmat4 Transform::to_mat4() const noexcept { return trs(position, rotation, scale); }

glm::mat4 Transform::to_mat4f(const glm::dvec3& origin) const noexcept {
  glm::dmat4 m = to_mat4();
  m[3] = glm::dvec4(position - origin, 1.0);
  return glm::mat4(m);
}

TransformF Transform::to_float(const glm::dvec3& origin) const noexcept {
  TransformF f;
  f.position = glm::vec3(position - origin);
  f.rotation = glm::quat(rotation);
  f.scale = glm::vec3(scale);
  return f;
}

glm::mat4 TransformF::to_mat4() const noexcept { return trs(position, rotation, scale); }

}  // namespace pathrail
