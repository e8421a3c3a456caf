// Batch evaluation (PowerBasisPath): the batch forms equal per-point evaluation, and both match the
// baked path's de Casteljau positions.
#include <cmath>
#include <vector>

#include "pathrail/path/batch_eval.hpp"
#include "pathrail/path/path_builder.hpp"
#include "random_paths.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

double extent_of(const BakedPath& path) {
  double e = 1.0;
  for (const BezierSegment& s : path.segments())
    for (const glm::dvec3& p : s.p) e = std::fmax(e, std::fmax(std::fabs(p.x), std::fmax(std::fabs(p.y), std::fabs(p.z))));
  return e;
}

template <typename T>
void check_path(const BakedPath& path, pathrail_test::Random& rng, double tolerance) {
  const PowerBasisPath<T> power(path);
  REQUIRE(power.segment_count() == path.segment_count());
  CHECK(power.memory_bytes() == path.segment_count() * 12 * sizeof(T));
  const double extent = extent_of(path);
  constexpr std::size_t kCount = 37;  // not a multiple of any vector width: the loop tails run too
  std::vector<T> u(kCount), x(kCount), y(kCount), z(kCount), ux(kCount), uy(kCount), uz(kCount);
  std::vector<glm::vec<3, T>> aos(kCount);
  for (std::size_t s = 0; s < power.segment_count(); ++s) {
    for (std::size_t i = 0; i < kCount; ++i) u[i] = static_cast<T>(pathrail_test::uniform(rng, 0.0, 1.0));
    u[0] = T(0);
    u[kCount - 1] = T(1);
    power.evaluate(s, u.data(), kCount, x.data(), y.data(), z.data());
    power.evaluate(s, u.data(), kCount, aos.data());
    const T du = T(1) / T(kCount - 1);
    power.evaluate_uniform(s, T(0), du, kCount, ux.data(), uy.data(), uz.data());
    for (std::size_t i = 0; i < kCount; ++i) {
      const glm::vec<3, T> p = power.position(s, u[i]);
      // Batch and per-point run the same Horner steps, so they agree exactly (same flags).
      CHECK(x[i] == p.x);
      CHECK(y[i] == p.y);
      CHECK(z[i] == p.z);
      CHECK(aos[i].x == p.x);
      CHECK(aos[i].y == p.y);
      CHECK(aos[i].z == p.z);
      const glm::vec<3, T> q = power.position(s, T(0) + static_cast<T>(i) * du);
      CHECK(ux[i] == q.x);
      CHECK(uy[i] == q.y);
      CHECK(uz[i] == q.z);
      // And they are the baked path's curve (de Casteljau in double), to rounding.
      const glm::dvec3 ref = path.position({s, static_cast<double>(u[i])});
      CHECK(std::fabs(static_cast<double>(p.x) - ref.x) <= tolerance * extent);
      CHECK(std::fabs(static_cast<double>(p.y) - ref.y) <= tolerance * extent);
      CHECK(std::fabs(static_cast<double>(p.z) - ref.z) <= tolerance * extent);
    }
  }
}

}  // namespace

TEST_CASE("batch evaluation equals per-point evaluation, float and double") {
  pathrail_test::Random rng(20240603);
  const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                            PathKind::kLinear};
  for (int round = 0; round < pathrail_test::property_count(20); ++round) {
    for (PathKind kind : kinds) {
      const RawPath raw = pathrail_test::random_raw_path(rng, kind, 2, 12);
      Result<BakedPath> built = build_path(raw);
      REQUIRE(built.ok());
      check_path<double>(*built, rng, 1e-12);
      check_path<float>(*built, rng, 2e-6);
    }
  }
}

TEST_CASE("batch evaluation of an empty path has no segments") {
  const PowerBasisPath<float> empty;
  CHECK(empty.segment_count() == 0);
  CHECK(empty.memory_bytes() == 0);
}
