#include "pathrail/core/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace pathrail {

glm::dmat4 Transform::to_mat4() const noexcept {
  glm::dmat4 m = glm::mat4_cast(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::dvec4(position, 1.0);
  return m;
}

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

glm::mat4 TransformF::to_mat4() const noexcept {
  glm::mat4 m = glm::mat4_cast(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::vec4(position, 1.0f);
  return m;
}

}  // namespace pathrail
