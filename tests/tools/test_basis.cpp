// Basis matrices against the notes and against independent closed forms; conversions between
// every pair of bases.
#include "pathrail/tools/basis.hpp"

#include <cmath>
#include <vector>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>

#include "random_paths.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::random_point;
using pathrail_test::uniform;

namespace {

double max_entry_diff(const Mat4& a, const Mat4& b) {
  double d = 0.0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) d = std::fmax(d, std::fabs(a[r][c] - b[r][c]));
  return d;
}

Geometry4 random_geometry(Random& rng) {
  return {random_point(rng, 5.0), random_point(rng, 5.0), random_point(rng, 5.0), random_point(rng, 5.0)};
}

// Weights of the four geometry entries at u: row vector (1 u u^2 u^3) M.
std::array<double, 4> weights(const Mat4& m, double u) {
  const double powers[4] = {1.0, u, u * u, u * u * u};
  std::array<double, 4> w{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) w[c] += powers[r] * m[r][c];
  return w;
}

}  // namespace

TEST_SUITE("Basis") {
  TEST_CASE("bezier matrix gives the Bernstein polynomials") {
    for (double u = 0.0; u <= 1.0; u += 0.0625) {
      const auto w = weights(bezier_basis(), u);
      const double v = 1.0 - u;
      CHECK(w[0] == doctest::Approx(v * v * v).epsilon(1e-15));
      CHECK(w[1] == doctest::Approx(3 * v * v * u).epsilon(1e-15));
      CHECK(w[2] == doctest::Approx(3 * v * u * u).epsilon(1e-15));
      CHECK(w[3] == doctest::Approx(u * u * u).epsilon(1e-15));
    }
  }

  TEST_CASE("hermite matrix matches glm::hermite (order p0, p3, r0, r3)") {
    Random rng(11);
    for (int trial = 0; trial < 50; ++trial) {
      const Geometry4 g = random_geometry(rng);
      for (double u = 0.0; u <= 1.0; u += 0.125) {
        const glm::dvec3 ours = evaluate_basis(hermite_basis(), g, u);
        const glm::dvec3 oracle = glm::hermite(g[0], g[2], g[1], g[3], u);
        CHECK_VEC3_NEAR(ours, oracle, 1e-12);
      }
    }
  }

  TEST_CASE("catmull-rom matrix at s = 1/2 is the notes' standard matrix and matches glm::catmullRom") {
    const Mat4 standard = {{{0, 1, 0, 0}, {-0.5, 0, 0.5, 0}, {1, -2.5, 2, -0.5}, {-0.5, 1.5, -1.5, 0.5}}};
    CHECK(max_entry_diff(catmull_rom_basis(0.5), standard) == 0.0);
    // GLM's own test values: points (0,0),(1,0),(1,1),(0,1) at u = 0.5 give (1.125, 0.5).
    const Geometry4 g = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)};
    CHECK_VEC3_NEAR(evaluate_basis(catmull_rom_basis(0.5), g, 0.5), glm::dvec3(1.125, 0.5, 0), 1e-15);
    Random rng(12);
    for (int trial = 0; trial < 50; ++trial) {
      const Geometry4 r = random_geometry(rng);
      for (double u = 0.0; u <= 1.0; u += 0.125)
        CHECK_VEC3_NEAR(evaluate_basis(catmull_rom_basis(0.5), r, u), glm::catmullRom(r[0], r[1], r[2], r[3], u), 1e-12);
    }
  }

  TEST_CASE("catmull-rom with tension s is the Hermite segment with tangents s (p(i+1) - p(i-1))") {
    Random rng(13);
    for (int trial = 0; trial < 100; ++trial) {
      const double s = uniform(rng, 0.0, 1.5);
      const Geometry4 g = random_geometry(rng);
      const Geometry4 hermite = {g[1], g[2], s * (g[2] - g[0]), s * (g[3] - g[1])};
      for (double u = 0.0; u <= 1.0; u += 0.125)
        CHECK_VEC3_NEAR(evaluate_basis(catmull_rom_basis(s), g, u), evaluate_basis(hermite_basis(), hermite, u), 1e-12);
    }
  }

  TEST_CASE("b-spline matrix gives the notes' basis functions, which sum to one and are non-negative") {
    for (double u = 0.0; u <= 1.0; u += 0.0625) {
      const auto w = weights(bspline_basis(), u);
      const double b1 = std::pow(1 - u, 3) / 6, b2 = (3 * u * u * u - 6 * u * u + 4) / 6;
      const double b3 = (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, b4 = u * u * u / 6;
      CHECK(w[0] == doctest::Approx(b1).epsilon(1e-15));
      CHECK(w[1] == doctest::Approx(b2).epsilon(1e-15));
      CHECK(w[2] == doctest::Approx(b3).epsilon(1e-15));
      CHECK(w[3] == doctest::Approx(b4).epsilon(1e-15));
      CHECK(b1 + b2 + b3 + b4 == doctest::Approx(1.0).epsilon(1e-15));
      CHECK(std::fmin(std::fmin(b1, b2), std::fmin(b3, b4)) >= 0.0);
    }
  }

  TEST_CASE("every basis reproduces constants: its weights sum to one (tangent weights to zero)") {
    for (double u = 0.0; u <= 1.0; u += 0.25) {
      for (const Mat4& m : {bezier_basis(), catmull_rom_basis(0.3), bspline_basis()}) {
        const auto w = weights(m, u);
        CHECK(w[0] + w[1] + w[2] + w[3] == doctest::Approx(1.0).epsilon(1e-15));
      }
      const auto h = weights(hermite_basis(), u);
      CHECK(h[0] + h[1] == doctest::Approx(1.0).epsilon(1e-15));
    }
  }

  TEST_CASE("the bezier-to-hermite matrix of the notes is reproduced exactly") {
    const Mat4 notes = {{{1, 0, 0, 0}, {0, 0, 0, 1}, {-3, 3, 0, 0}, {0, 0, -3, 3}}};
    Mat4 c;
    REQUIRE(conversion_matrix(bezier_basis(), hermite_basis(), &c));
    CHECK(max_entry_diff(c, notes) == 0.0);
  }

  TEST_CASE("conversions between every pair of invertible bases round-trip to 1e-12 relative") {
    const std::vector<Mat4> bases = {bezier_basis(), hermite_basis(), catmull_rom_basis(0.5), catmull_rom_basis(0.2),
                                     catmull_rom_basis(1.0), bspline_basis(), power_basis()};
    Random rng(14);
    for (std::size_t a = 0; a < bases.size(); ++a)
      for (std::size_t b = 0; b < bases.size(); ++b) {
        for (int trial = 0; trial < 20; ++trial) {
          const Geometry4 g = random_geometry(rng);
          Geometry4 there, back;
          REQUIRE(convert_geometry(bases[a], bases[b], g, &there));
          REQUIRE(convert_geometry(bases[b], bases[a], there, &back));
          for (int k = 0; k < 4; ++k) CHECK_VEC3_NEAR(back[k], g[k], 1e-12 * 5.0);
          // The converted geometry describes the same curve.
          for (double u = 0.0; u <= 1.0; u += 0.25)
            CHECK_VEC3_NEAR(evaluate_basis(bases[b], there, u), evaluate_basis(bases[a], g, u), 1e-12 * 20.0);
        }
      }
  }

  TEST_CASE("catmull-rom at s = 0 is singular and cannot be a conversion target") {
    Mat4 out;
    CHECK_FALSE(invert(catmull_rom_basis(0.0), &out));
    CHECK_FALSE(conversion_matrix(bezier_basis(), catmull_rom_basis(0.0), &out));
    // It is still a fine source: the segment is the straight line p[i-2] -> p[i-1] with zero end speeds.
    const Geometry4 g = {glm::dvec3(9, 9, 9), glm::dvec3(0, 0, 0), glm::dvec3(3, 0, 0), glm::dvec3(7, 7, 7)};
    Geometry4 bez;
    REQUIRE(convert_geometry(catmull_rom_basis(0.0), bezier_basis(), g, &bez));
    CHECK_VEC3_NEAR(bez[1], glm::dvec3(0, 0, 0), 1e-15);
    CHECK_VEC3_NEAR(bez[2], glm::dvec3(3, 0, 0), 1e-15);
  }

  TEST_CASE("inverse times matrix is the identity") {
    for (const Mat4& m : {bezier_basis(), hermite_basis(), catmull_rom_basis(0.5), bspline_basis()}) {
      Mat4 inv;
      REQUIRE(invert(m, &inv));
      CHECK(max_entry_diff(multiply(m, inv), power_basis()) <= 1e-14);
    }
  }
}
