#include "fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "pathrail/path/path_builder.hpp"

namespace pathrail_bench {

std::vector<glm::dvec3> walk_points() {
  // Heading turns a little each step, pitch stays gentle, steps of 5-15 units: a camera rail.
  SplitMix64 rng{kSeed};
  std::vector<glm::dvec3> points;
  points.reserve(kPointCount);
  glm::dvec3 p(0.0);
  double yaw = 0.0, pitch = 0.0;
  for (int i = 0; i < kPointCount; ++i) {
    points.push_back(p);
    yaw += rng.uniform(-0.6, 0.6);
    pitch = std::clamp(pitch + rng.uniform(-0.15, 0.15), -0.4, 0.4);
    const double step = rng.uniform(5.0, 15.0);
    p += step * glm::dvec3(std::cos(pitch) * std::cos(yaw), std::sin(pitch), std::cos(pitch) * std::sin(yaw));
  }
  return points;
}

std::vector<glm::dvec3> cube_points() {
  SplitMix64 rng{kSeed ^ 0xC0BEull};
  std::vector<glm::dvec3> points(kPointCount);
  for (glm::dvec3& p : points) {
    const double x = rng.uniform(0.0, 100.0);
    const double y = rng.uniform(0.0, 100.0);
    p = {x, y, rng.uniform(0.0, 100.0)};
  }
  return points;
}

std::vector<glm::dvec3> extended_points(const std::vector<glm::dvec3>& points) {
  std::vector<glm::dvec3> e;
  e.reserve(points.size() + 2);
  e.push_back(2.0 * points[0] - points[1]);
  e.insert(e.end(), points.begin(), points.end());
  const std::size_t n = points.size() - 1;
  e.push_back(2.0 * points[n] - points[n - 1]);
  return e;
}

namespace {

Fixture make(const std::string& name, bool smooth, std::vector<glm::dvec3> points, double alpha) {
  Fixture f;
  f.name = name;
  f.smooth = smooth;
  f.points = std::move(points);
  f.raw.name = name;
  f.raw.kind = pathrail::PathKind::kCatmullRom;
  f.raw.points = f.points;
  f.raw.alpha = alpha;
  f.raw.alpha_given = true;
  f.raw.tension = 0.5;
  f.raw.ends = pathrail::EndMode::kReflect;
  pathrail::Result<pathrail::BakedPath> built = pathrail::build_path(f.raw);
  if (!built.ok()) {
    std::fprintf(stderr, "fixture %s does not build\n", name.c_str());
    std::abort();
  }
  f.path = std::move(built).value();
  return f;
}

}  // namespace

const Fixture& fixture(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Fixture>> built;
  std::unique_ptr<Fixture>& slot = built[name];
  if (!slot) {
    if (name == "walk-uniform") slot = std::make_unique<Fixture>(make(name, true, walk_points(), 0.0));
    else if (name == "walk-centripetal") slot = std::make_unique<Fixture>(make(name, true, walk_points(), 0.5));
    else if (name == "cube-uniform") slot = std::make_unique<Fixture>(make(name, false, cube_points(), 0.0));
    else if (name == "cube-centripetal") slot = std::make_unique<Fixture>(make(name, false, cube_points(), 0.5));
    else {
      std::fprintf(stderr, "no fixture %s\n", name.c_str());
      std::abort();
    }
  }
  return *slot;
}

const std::vector<std::reference_wrapper<const Fixture>>& fixtures() {
  static const std::vector<std::reference_wrapper<const Fixture>> all = {
      fixture("walk-uniform"), fixture("walk-centripetal"), fixture("cube-uniform"), fixture("cube-centripetal")};
  return all;
}

}  // namespace pathrail_bench
