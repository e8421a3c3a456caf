// Transform (pathrail/core/transform.hpp): to_mat4 against glm's translate * mat4_cast * scale and
// the documented p_world = position + rotation * (scale * p_local) by an independent rotation
// matrix, the float form relative to an origin, and the pinned quaternion layout.
#include <cmath>
#include <cstddef>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "pathrail/core/transform.hpp"
#include "rotation_oracle.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

TEST_SUITE("Transform") {
  TEST_CASE("Transform to_mat4 is translate * mat4_cast * scale, and the layout is pinned") {
    Transform t;
    CHECK(t.rotation.w == 1.0);  // identity by default (a default glm::dquat is not)
    CHECK(t.to_mat4() == glm::dmat4(1.0));
    t.position = {1.5, -2.0, 300.25};
    t.rotation = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2));
    t.scale = {2.0, 0.5, 3.0};
    const glm::dmat4 expected = glm::translate(glm::dmat4(1.0), t.position) * glm::mat4_cast(t.rotation) *
                                glm::scale(glm::dmat4(1.0), t.scale);
    const glm::dmat4 m = t.to_mat4();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) CHECK(std::fabs(m[c][r] - expected[c][r]) <= 1e-15);
    // The documented meaning: p_world = position + rotation * (scale * p_local).
    const glm::dvec3 local(0.3, -0.7, 1.1);
    CHECK_VEC3_NEAR(glm::dvec3(m * glm::dvec4(local, 1.0)), t.position + pathrail_test::rotate(t.rotation, t.scale * local), 1e-14);
    // Float form relative to an origin.
    const glm::dvec3 origin(1.0, -2.0, 300.0);
    const glm::mat4 f = t.to_mat4f(origin);
    CHECK(f[3][0] == 0.5f);
    CHECK(f[3][1] == 0.0f);
    CHECK(f[3][2] == 0.25f);
    CHECK(f[3][3] == 1.0f);
    CHECK(f[0][0] == static_cast<float>(m[0][0]));
    // glm::dquat's constructor takes w first; memory is x, y, z, w (static_asserts in transform.hpp).
    static_assert(sizeof(glm::dquat) == 4 * sizeof(double), "packed dquat");
    static_assert(offsetof(glm::dquat, x) == 0 && offsetof(glm::dquat, w) == 3 * sizeof(double), "x, y, z, w");
    const glm::dquat q(4.0, 1.0, 2.0, 3.0);  // (w, x, y, z)
    CHECK(q.w == 4.0);
    CHECK(q.x == 1.0);
    double raw[4];
    std::memcpy(raw, &q, sizeof raw);
    CHECK(raw[0] == 1.0);
    CHECK(raw[1] == 2.0);
    CHECK(raw[2] == 3.0);
    CHECK(raw[3] == 4.0);
    // A glTF [x, y, z, w] rotation converts with the explicit constructor.
    const double gltf[4] = {0.0, 0.7071067811865476, 0.0, 0.7071067811865476};
    const glm::dquat g(gltf[3], gltf[0], gltf[1], gltf[2]);
    CHECK_VEC3_NEAR(pathrail_test::rotate(g, {1, 0, 0}), glm::dvec3(0, 0, -1), 1e-15);
  }
}
