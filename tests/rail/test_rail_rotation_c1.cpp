// Rotation keys with `cubic-c1` interpolation: they hit every key at its knot, and the angular
// velocity per unit distance is continuous across every knot for strongly non-uniform knot
// spacing (where `cubic`, Shoemake's squad, jumps), on closed paths across the seam too; unit
// length, no NaN on repeated points, the same rotation at a distance under every timing, and the
// rail file: a round trip, and a version-1 file refused.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fixtures/random.hpp"
#include "rail_helpers.hpp"
#ifdef PATHRAIL_TEST_HAS_JSON
#include "pathrail/json.hpp"
#endif

using namespace rails_test;
using pathrail_fixtures::uniform;
using pathrail_fixtures::uniform_int;

namespace {

// A linear path through knots at strongly non-uniform distances (gaps from 0.02 to 4, shuffled:
// neighbouring segments' lengths differ by up to 200 times), wandering in 3D.
RawPath uneven_path(pathrail_fixtures::Random& rng, int knots, bool closed = false) {
  std::vector<glm::dvec3> points{{0, 0, 0}};
  glm::dvec3 dir{1, 0, 0};
  for (int k = 1; k < knots; ++k) {
    const double gap = uniform_int(rng, 0, 1) ? uniform(rng, 0.02, 0.1) : uniform(rng, 1.0, 4.0);
    dir = unit3(dir + glm::dvec3(uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6)));
    points.push_back(points.back() + gap * dir);
  }
  return linear_path(points, closed);
}

// A random walk of rotations, each up to 1.5 rad from the last (the keys' signs are random).
std::vector<glm::dquat> random_keys(pathrail_fixtures::Random& rng, std::size_t count) {
  std::vector<glm::dquat> keys{glm::angleAxis(uniform(rng, -3, 3), unit3({uniform(rng, -1, 1), uniform(rng, -1, 1), 1}))};
  while (keys.size() < count) {
    const glm::dvec3 axis = unit3({uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)});
    glm::dquat q = glm::normalize(glm::angleAxis(uniform(rng, 0.1, 1.5), axis) * keys.back());
    if (uniform_int(rng, 0, 1)) q = -q;
    keys.push_back(q);
  }
  return keys;
}

RawRail keys_rail(const std::vector<glm::dquat>& keys, RotationInterpolation interpolation) {
  RawRail r = speed_rail(OrientationMode::kKeys);
  r.orientation.rotations = keys;
  r.orientation.interpolation = interpolation;
  return r;
}

glm::dquat at(const BakedRail& rail, double d) { return rail.sample_at_distance(d).transform.rotation; }

// One-sided angular velocities (world axis times rate per unit distance) just before and just after
// distance d: differences over [d - h, d] and [d, d + h], each within O(h) of its side's derivative.
double jump_at(const BakedRail& rail, double d, double h, double* rate = nullptr) {
  const glm::dvec3 left = angular_velocity(at(rail, d - h), at(rail, d), h);
  const glm::dvec3 right = angular_velocity(at(rail, d), at(rail, d + h), h);
  if (rate) *rate = std::max(len3(left), len3(right));
  return len3(left - right);
}

// The jump at interior knot k relative to the rate and to the rotation's second derivative there
// (up to about rate / the shorter neighbouring segment, times h).
double relative_jump(const BakedRail& rail, const std::vector<double>& d, std::size_t k, double h, double* raw = nullptr) {
  double rate = 0.0;
  const double jump = jump_at(rail, d[k], h, &rate);
  if (raw) *raw = jump;
  return jump / (1.0 + rate + rate / std::min(d[k] - d[k - 1], d[k + 1] - d[k]));
}

}  // namespace

TEST_SUITE("RailRotationC1") {
  TEST_CASE("cubic-c1: keys at their knots, C1 in distance at every knot for uneven spacing; squad jumps there") {
    pathrail_fixtures::Random rng(0xc1c1c1);
    const int count = pathrail_test::property_count(300);
    const double h = 1e-7;
    double worst_c1 = 0.0, worst_key = 0.0, worst_norm = 0.0, least_factor = 1e300, worst_ratio = 0.0;
    for (int c = 0; c < count; ++c) {
      CAPTURE(c);
      const int knots = uniform_int(rng, 3, 9);
      const RawPath raw = uneven_path(rng, knots);
      const std::vector<glm::dquat> keys = random_keys(rng, knots);
      const BakedRail c1 = make_rail(keys_rail(keys, RotationInterpolation::kCubicC1), raw);
      const BakedRail squad = make_rail(keys_rail(keys, RotationInterpolation::kCubic), raw);
      const std::vector<double>& d = c1.path().cumulative_lengths();
      REQUIRE(d.size() == keys.size());
      for (std::size_t k = 0; k < keys.size(); ++k) worst_key = std::fmax(worst_key, quat_distance(at(c1, d[k]), keys[k]));
      double c1_max = 0.0, squad_max = 0.0;
      for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
        CAPTURE(k);
        double jump = 0.0, squad_jump = 0.0;
        const double relative = relative_jump(c1, d, k, h, &jump);
        worst_c1 = std::fmax(worst_c1, relative);
        CHECK(relative <= 1e-4);
        relative_jump(squad, d, k, h, &squad_jump);
        c1_max = std::fmax(c1_max, jump);
        squad_max = std::fmax(squad_max, squad_jump);
      }
      // The test can fail: squad (same keys, same knots) jumps, by orders of magnitude more.
      least_factor = std::fmin(least_factor, squad_max / std::fmax(c1_max, 1e-300));
      CHECK(squad_max >= 1e-3);
      CHECK(squad_max >= 100.0 * c1_max);
      // O(h): ten times the step, about ten times the jump (a discontinuity would not shrink).
      const std::size_t k = 1;
      const double coarse = jump_at(c1, d[k], 10 * h), fine = jump_at(c1, d[k], h);
      if (coarse > 1e-6) worst_ratio = std::fmax(worst_ratio, fine / coarse);
      for (int s = 0; s <= 200; ++s) {
        const glm::dquat q = at(c1, d.back() * s / 200.0);
        worst_norm = std::fmax(worst_norm, std::fabs(quat_norm(q) - 1.0));
        REQUIRE(std::isfinite(q.w + q.x + q.y + q.z));
      }
    }
    MESSAGE("cubic-c1, ", count, " rails: worst key error ", worst_key, ", worst relative angular-velocity jump ",
            worst_c1, " (h = ", h, "; jump(h) / jump(10h) at most ", worst_ratio, "), worst |q| - 1 ", worst_norm,
            "; squad's largest jump per rail at least ", least_factor, " times cubic-c1's");
    CHECK(worst_key <= 1e-15);
    CHECK(worst_norm <= 1e-15);
    CHECK(worst_ratio <= 0.2);
  }

  TEST_CASE("cubic-c1: the angular velocity per distance is a function of distance under every timing") {
    pathrail_fixtures::Random rng(0x71e5);
    const RawPath raw = uneven_path(rng, 6);
    const std::vector<glm::dquat> keys = random_keys(rng, 6);
    const BakedRail by_distance = make_rail(keys_rail(keys, RotationInterpolation::kCubicC1), raw);
    RawRail eased = keys_rail(keys, RotationInterpolation::kCubicC1);
    eased.timing.mode = TimingMode::kDuration;
    eased.timing.duration = 3.0;
    eased.timing.ease.kind = Ease::Kind::kSmoothstep;
    const BakedRail timed = make_rail(eased, raw);
    double worst = 0.0;
    for (int s = 0; s <= 300; ++s) {
      const RailSample x = timed.sample(3.0 * s / 300.0);
      worst = std::fmax(worst, quat_distance(x.transform.rotation, at(by_distance, x.distance)));
    }
    CHECK(worst <= 1e-15);
    // Keys timing on a path whose knot times are not proportional to the distances.
    RawPath keyed = raw;
    for (std::size_t k = 0; k < keyed.points.size(); ++k) keyed.times.push_back(static_cast<double>(k));
    RawRail path_timed = keys_rail(keys, RotationInterpolation::kCubicC1);
    path_timed.timing.mode = TimingMode::kKeys;
    const BakedRail on_keys = make_rail(path_timed, keyed);
    const BakedRail on_keys_distance = make_rail(keys_rail(keys, RotationInterpolation::kCubicC1), keyed);
    worst = 0.0;
    for (int s = 0; s <= 250; ++s) {
      const RailSample x = on_keys.sample(5.0 * s / 250.0);
      worst = std::fmax(worst, quat_distance(x.transform.rotation, at(on_keys_distance, x.distance)));
    }
    CHECK(worst <= 1e-15);
  }

  TEST_CASE("cubic-c1: closed paths are C1 across the seam") {
    pathrail_fixtures::Random rng(0x5ea4);
    double worst = 0.0;
    for (int c = 0; c < 40; ++c) {
      CAPTURE(c);
      const RawPath raw = uneven_path(rng, uniform_int(rng, 3, 7), true);
      const std::size_t knots = bake(raw).cumulative_lengths().size();
      std::vector<glm::dquat> keys = random_keys(rng, knots - 1);
      keys.push_back(-keys.front());  // the last knot is the first (either sign)
      RawRail r = keys_rail(keys, RotationInterpolation::kCubicC1);
      r.wrap = WrapMode::kLoop;
      const BakedRail rail = make_rail(r, raw);
      const std::vector<double>& d = rail.path().cumulative_lengths();
      const double L = d.back(), h = 1e-7;
      const glm::dvec3 left = angular_velocity(at(rail, L - h), at(rail, L), h);
      const glm::dvec3 right = angular_velocity(at(rail, 0.0), at(rail, h), h);
      const double rate = std::max(len3(left), len3(right));
      const double relative = len3(left - right) / (1.0 + rate + rate / std::min(d[1] - d[0], L - d[d.size() - 2]));
      worst = std::fmax(worst, relative);
      CHECK(relative <= 1e-4);
      for (std::size_t k = 1; k + 1 < d.size(); ++k) CHECK(relative_jump(rail, d, k, h) <= 1e-4);
      CHECK(quat_distance(at(rail, 0.0), keys.front()) <= 1e-15);
      CHECK(quat_distance(at(rail, L), keys.front()) <= 1e-15);
    }
    MESSAGE("cubic-c1 closed: worst relative angular-velocity jump across the seam ", worst);
  }

  TEST_CASE("cubic-c1: repeated points give no NaN; two keys are the slerp") {
    const RawPath raw = linear_path({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {3, 0, 0}, {3, 0, 0}});
    const std::vector<glm::dquat> keys = {glm::dquat(1, 0, 0, 0), glm::angleAxis(0.7, glm::dvec3(0, 1, 0)),
                                          glm::angleAxis(1.4, glm::dvec3(0, 1, 0)),
                                          glm::angleAxis(1.0, unit3({1, 1, 0})), glm::angleAxis(-0.5, glm::dvec3(1, 0, 0)),
                                          glm::angleAxis(0.2, glm::dvec3(0, 0, 1))};
    RawRail r = keys_rail(keys, RotationInterpolation::kCubicC1);
    const BakedRail rail = make_rail(r, raw);
    for (int s = -10; s <= 310; ++s) {
      const RailSample x = rail.sample(s / 100.0, SampleFields::kVelocities);
      const glm::dquat& q = x.transform.rotation;
      REQUIRE(std::isfinite(q.w + q.x + q.y + q.z));
      REQUIRE(finite3(x.angular_velocity));
      CHECK(std::fabs(quat_norm(q) - 1.0) <= 1e-15);
    }
    CHECK(quat_distance(at(rail, 0.0), keys[0]) <= 1e-15);
    CHECK(quat_distance(at(rail, 3.0), keys[5]) <= 1e-15);
    // Keys timing walks through the zero-length segments in time: slerp there, finite.
    RawPath keyed = raw;
    keyed.times = {0, 1, 2, 3, 4, 5};
    r.timing.mode = TimingMode::kKeys;
    const BakedRail on_keys = make_rail(r, keyed);
    for (int s = 0; s <= 500; ++s) {
      const RailSample x = on_keys.sample(s / 100.0, SampleFields::kVelocities);
      const glm::dquat& q = x.transform.rotation;
      REQUIRE(std::isfinite(q.w + q.x + q.y + q.z));
      REQUIRE(finite3(x.angular_velocity));
    }
    CHECK(quat_distance(on_keys.sample(2.5).transform.rotation, glm::slerp(keys[2], keys[3], 0.5)) <= 1e-13);
    // Two keys: a single segment with one-sided (chord) tangents is the slerp.
    const RawPath two = linear_path({{0, 0, 0}, {2, 0, 0}});
    const BakedRail pair = make_rail(keys_rail({keys[0], keys[3]}, RotationInterpolation::kCubicC1), two);
    for (double d : {0.0, 0.3, 1.0, 1.7, 2.0}) CHECK(quat_distance(at(pair, d), glm::slerp(keys[0], keys[3], d / 2.0)) <= 1e-14);
  }

#ifdef PATHRAIL_TEST_HAS_JSON
  TEST_CASE("cubic-c1: rail-file round trip (version 2), refused in a version-1 file") {
    RailFile file;
    file.paths.push_back(linear_path({{0, 0, 0}, {1, 0, 0}, {4, 0, 0}}));
    file.rails.push_back(keys_rail({glm::dquat(1, 0, 0, 0), glm::angleAxis(0.5, glm::dvec3(0, 1, 0)),
                                    glm::angleAxis(1.0, glm::dvec3(0, 1, 0))},
                                   RotationInterpolation::kCubicC1));
    const Result<std::string> text = write_rail_json(file);
    REQUIRE(text.ok());
    CHECK(text.value().find("\"pathrail\": 2") != std::string::npos);
    CHECK(text.value().find("\"interpolation\": \"cubic-c1\"") != std::string::npos);
    const Result<RailFile> back = read_rail_json(text.value());
    INFO(back.status().to_string());
    REQUIRE(back.ok());
    REQUIRE(back.value().rails.size() == 1);
    CHECK(back.value().rails[0].orientation.interpolation == RotationInterpolation::kCubicC1);
    // `cubic` alone stays a version-1 file.
    file.rails[0].orientation.interpolation = RotationInterpolation::kCubic;
    CHECK(write_rail_json(file).value().find("\"pathrail\": 1") != std::string::npos);
    // A version-1 file with cubic-c1.
    std::string v1 = text.value();
    v1.replace(v1.find("\"pathrail\": 2"), 13, "\"pathrail\": 1");
    const Result<RailFile> refused = read_rail_json(v1);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.status().code() == ErrorCode::kUnsupported);
    CHECK(refused.status().location() == "/rails/0/orientation/interpolation");
    CHECK(refused.status().message().find("needs \"pathrail\": 2") != std::string::npos);
  }
#endif
}
