#include "random_paths.hpp"

#include <cstdlib>

#include "test_helpers.hpp"

namespace pathrail_test {

namespace {
int g_asserts_seen = 0;
int g_asserts_expected = 0;
}  // namespace

int property_count(int base) {
  const char* scale = std::getenv("PATHRAIL_PROPERTY_SCALE");
  const long factor = scale ? std::strtol(scale, nullptr, 10) : 1;
  return base * static_cast<int>(factor < 1 ? 1 : factor);
}

void note_assert() { ++g_asserts_seen; }
int asserts_expected() { return g_asserts_expected; }
int asserts_seen() { return g_asserts_seen; }
AssertGuard::AssertGuard() : start_(g_asserts_seen) { ++g_asserts_expected; }
AssertGuard::~AssertGuard() { --g_asserts_expected; }
int AssertGuard::fired() const { return g_asserts_seen - start_; }

glm::dvec3 random_point(Random& rng, double extent) {
  return {uniform(rng, -extent, extent), uniform(rng, -extent, extent), uniform(rng, -extent, extent)};
}

pathrail::RawPath random_raw_path(Random& rng, pathrail::PathKind kind, int min_keys, int max_keys) {
  pathrail::RawPath path;
  path.name = "random";
  path.kind = kind;
  path.closed = uniform_int(rng, 0, 3) == 0;
  const int keys = uniform_int(rng, min_keys, max_keys);
  int points = keys;
  if (kind == pathrail::PathKind::kBezier) points = path.closed ? 3 * keys : 3 * keys + 1;
  for (int i = 0; i < points; ++i) path.points.push_back(random_point(rng, 10.0));
  if (kind == pathrail::PathKind::kCatmullRom) {
    const double alphas[] = {0.0, 0.5, 1.0};
    path.alpha = alphas[uniform_int(rng, 0, 2)];
    path.alpha_given = true;
    path.tension = uniform(rng, 0.2, 0.8);
    path.ends = uniform_int(rng, 0, 1) ? pathrail::EndMode::kReflect : pathrail::EndMode::kClamp;
  }
  if (kind == pathrail::PathKind::kHermite) {
    const int form = uniform_int(rng, 0, 2);
    for (int i = 0; i < points && form > 0; ++i) {
      if (form == 1) {
        path.tangents.push_back(random_point(rng, 10.0));
      } else {
        path.in_tangents.push_back(random_point(rng, 10.0));
        path.out_tangents.push_back(random_point(rng, 10.0));
      }
    }
    path.tension = uniform(rng, 0.2, 0.8);
  }
  const bool timed = kind != pathrail::PathKind::kBSpline && uniform_int(rng, 0, 1) == 1;
  if (timed) {
    if (kind == pathrail::PathKind::kCatmullRom) path.alpha_given = false;
    const std::size_t knots = path.knot_count();
    double t = uniform(rng, -5.0, 5.0);
    for (std::size_t i = 0; i < knots; ++i) {
      path.times.push_back(t);
      t += uniform(rng, 0.05, 3.0);
    }
  }
  return path;
}

}  // namespace pathrail_test
