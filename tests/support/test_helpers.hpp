// Helpers shared by the test suites: approximate comparisons with explicit tolerances, an assert
// guard, the property-test count scaled by PATHRAIL_PROPERTY_SCALE, and the seeded generator of
// tests/fixtures.
#pragma once

#include <cmath>
#include <string>

#include <doctest/doctest.h>
#include <glm/glm.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "fixtures/random.hpp"
#include "pathrail/core/assert.hpp"

namespace pathrail_test {

/// The seeded generator of every property test and its uniform doubles and integers (tests/fixtures,
/// shared with the benchmarks): the same numbers on every platform.
using pathrail_fixtures::Random;
using pathrail_fixtures::uniform;
using pathrail_fixtures::uniform_int;

/// How many random cases a property test runs: `base` times PATHRAIL_PROPERTY_SCALE (default 1).
int property_count(int base);

/// Counts PATHRAIL_ASSERT failures; while an AssertGuard is alive, they are expected, not failures.
void note_assert();
int asserts_expected();
int asserts_seen();
class AssertGuard {
 public:
  AssertGuard();
  ~AssertGuard();
  /// Asserts that fired since this guard was made.
  int fired() const;

 private:
  int start_;
};

inline double max_abs_diff(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = glm::abs(a - b);
  return std::fmax(d.x, std::fmax(d.y, d.z));
}
inline std::string to_string(const glm::dvec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

}  // namespace pathrail_test

/// Checks |a - b| <= tol componentwise, printing both vectors on failure.
#define CHECK_VEC3_NEAR(a, b, tol)                                                          \
  do {                                                                                      \
    const glm::dvec3 check_a_ = (a), check_b_ = (b);                                        \
    INFO("a = ", pathrail_test::to_string(check_a_), " b = ", pathrail_test::to_string(check_b_)); \
    CHECK(pathrail_test::max_abs_diff(check_a_, check_b_) <= (tol));                        \
  } while (false)
#define REQUIRE_VEC3_NEAR(a, b, tol)                                                        \
  do {                                                                                      \
    const glm::dvec3 check_a_ = (a), check_b_ = (b);                                        \
    INFO("a = ", pathrail_test::to_string(check_a_), " b = ", pathrail_test::to_string(check_b_)); \
    REQUIRE(pathrail_test::max_abs_diff(check_a_, check_b_) <= (tol));                      \
  } while (false)

// CHECK_QUAT_NEAR, CHECK_TRANSFORM_NEAR and CHECK_FRAMES_MATCH come from the public helpers.
#include "pathrail/tools/doctest_checks.hpp"
