// Transform: position, rotation and scale, as engines consume them.
#pragma once

#include <cstddef>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace pathrail {

// The API passes glm types as they are; these layouts are what it relies on. An engine's
// GLM_FORCE_* macros that change them (GLM_FORCE_QUAT_DATA_WXYZ, aligned or SIMD types) fail here
// at compile time instead of corrupting data at run time.
static_assert(sizeof(glm::dvec3) == 3 * sizeof(double), "pathrail needs a packed glm::dvec3");
static_assert(sizeof(glm::dquat) == 4 * sizeof(double), "pathrail needs a packed glm::dquat");
static_assert(offsetof(glm::dquat, x) == 0 && offsetof(glm::dquat, w) == 3 * sizeof(double),
              "pathrail needs glm quaternions stored x, y, z, w (no GLM_FORCE_QUAT_DATA_WXYZ)");

struct TransformF;

/// A rigid transform with scale: p_world = position + rotation * (scale * p_local).
/// Defaults to the identity (a default-constructed glm::dquat is not the identity).
struct Transform {
  glm::dvec3 position{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z
  glm::dvec3 scale{1.0};

  /// The column-major 4x4 matrix T * R * S.
  glm::dmat4 to_mat4() const noexcept;
  /// The same in float; position is rounded last (for precision far from the origin, subtract the
  /// camera origin in double first and pass the offset).
  glm::mat4 to_mat4f(const glm::dvec3& origin = glm::dvec3(0.0)) const noexcept;
  /// The transform in float, as engines store it: position - origin (in double, then rounded),
  /// rotation and scale rounded.
  TransformF to_float(const glm::dvec3& origin = glm::dvec3(0.0)) const noexcept;
};

/// A transform in float (40 bytes), what an engine's scene graph holds; position relative to the
/// origin it was made for (Transform::to_float).
struct TransformF {
  glm::vec3 position{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};

  /// The column-major 4x4 matrix T * R * S.
  glm::mat4 to_mat4() const noexcept;
};

}  // namespace pathrail
