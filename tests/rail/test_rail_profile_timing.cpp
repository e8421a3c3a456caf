// Rails with `profile` timing : each profile (trapezoid, S-curve, curvature-limited) sampled
// through the rail reaches the path's end exactly at start + duration, never moves faster than
// max_speed (finite differences of the sampled distance and the sampled velocity), keeps the
// lateral acceleration within its limit, and wraps like the other timings; bad limits are errors
// naming the field.
#include <cmath>
#include <vector>

#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/motion/rail_profile.hpp"
#include "rail_helpers.hpp"

using namespace pathrail;
using namespace rails_test;

namespace {

RawPath s_curve_path() {
  RawPath p;
  p.name = "track";
  p.kind = PathKind::kCatmullRom;
  p.points = {{0, 0, 0}, {6, 0, 2}, {8, 1, 6}, {4, 2, 9}, {10, 2, 12}};
  return p;
}

RawRail profile_rail(double v, double a) {
  RawRail r;
  r.name = "dolly";
  r.path = "track";
  r.timing.mode = TimingMode::kProfile;
  r.timing.max_speed = v;
  r.timing.max_acceleration = a;
  return r;
}

double curvature_at(const BakedPath& path, double s) { return len3(path.evaluate_distance(s).d2); }

// Samples the whole motion densely and checks the contracts common to every profile.
void check_motion(const BakedRail& rail, double v_max, double a_lat) {
  const BakedPath& path = rail.path();
  const double T = rail.duration(), start = rail.start_time(), L = path.length();
  REQUIRE(T > 0.0);
  REQUIRE(std::isfinite(T));
  // At start + duration the rail is exactly at the path's end, and holds there (clamp).
  const RailSample end = rail.sample(start + T, SampleFields::kVelocities);
  CHECK(end.distance == L);
  CHECK(end.transform.position == path.end_point());
  CHECK(rail.sample(start + T + 5.0, SampleFields::kVelocities).transform.position == path.end_point());
  CHECK(rail.sample(start, SampleFields::kVelocities).transform.position == path.start_point());
  CHECK(rail.sample(start - 1.0, SampleFields::kVelocities).distance == 0.0);
  RailCursor cursor;
  const int n = 3000;
  double prev = 0.0, worst_speed = 0.0, worst_lateral = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double t = start + T * k / n;
    const RailSample s = rail.sample(t, &cursor, nullptr, SampleFields::kVelocities);
    const double h = T / n;
    CHECK(s.distance >= prev);
    CHECK((s.distance - prev) / h <= v_max * (1.0 + 1e-9) + 1e-12 * L / h);
    const double speed = len3(s.velocity);
    CHECK(speed <= v_max * (1.0 + 1e-12));
    worst_speed = std::fmax(worst_speed, speed / v_max);
    if (a_lat > 0.0) {
      const double lateral = speed * speed * curvature_at(path, s.distance) / a_lat;
      CHECK(lateral <= 1.01 * (1.0 + 1e-6));
      worst_lateral = std::fmax(worst_lateral, lateral);
    }
    prev = s.distance;
  }
  CHECK(prev == L);
  MESSAGE("duration ", T, " s over ", L, ": worst |velocity| / max_speed ", worst_speed,
          ", worst v^2 kappa / a_lat (0 without a lateral limit) ", worst_lateral);
}

}  // namespace

TEST_CASE("profile timing: trapezoid rail reaches the end at its duration within max_speed") {
  const RawPath raw = s_curve_path();
  RawRail r = profile_rail(3.0, 1.5);
  r.timing.start = 2.0;
  const BakedRail rail = make_rail(r, raw);
  const double L = rail.path().length();
  // The duration is the trapezoid's closed form (L >= v^2 / a here).
  REQUIRE(L >= 3.0 * 3.0 / 1.5);
  CHECK(rail.duration() == doctest::Approx(L / 3.0 + 3.0 / 1.5).epsilon(1e-12));
  CHECK(rail.start_time() == 2.0);
  CHECK(rail.timing_mode() == TimingMode::kProfile);
  check_motion(rail, 3.0, 0.0);
  // Mid-cruise the velocity is max_speed along the tangent.
  const RailSample mid = rail.sample(2.0 + 0.5 * rail.duration(), SampleFields::kVelocities);
  CHECK(len3(mid.velocity) == doctest::Approx(3.0).epsilon(1e-12));
}

TEST_CASE("profile timing: S-curve rail with max_jerk") {
  const RawPath raw = s_curve_path();
  RawRail r = profile_rail(3.0, 1.5);
  r.timing.has_max_jerk = true;
  r.timing.max_jerk = 0.75;
  const BakedRail rail = make_rail(r, raw);
  const double L = rail.path().length();
  // Closed form when v_max and a_max are both reached: L/v + v/a + a/j.
  REQUIRE(L >= 3.0 * (3.0 / 1.5 + 1.5 / 0.75));
  CHECK(rail.duration() == doctest::Approx(L / 3.0 + 3.0 / 1.5 + 1.5 / 0.75).epsilon(1e-12));
  check_motion(rail, 3.0, 0.0);
  // Acceleration continuous: the sampled speed's second difference stays within the jerk limit.
  const double h = 1e-2;
  for (double t = h; t + h < rail.duration(); t += 0.1) {
    const double a0 = (len3(rail.sample(t + h, SampleFields::kVelocities).velocity) - len3(rail.sample(t, SampleFields::kVelocities).velocity)) / h;
    const double a1 = (len3(rail.sample(t, SampleFields::kVelocities).velocity) - len3(rail.sample(t - h, SampleFields::kVelocities).velocity)) / h;
    CHECK(std::fabs(a0) <= 1.5 * (1.0 + 1e-6));
    CHECK(std::fabs(a0 - a1) <= 0.75 * h * (1.0 + 1e-6) + 1e-9);
  }
}

TEST_CASE("profile timing: curvature-limited rail slows in bends") {
  const RawPath raw = s_curve_path();
  RawRail r = profile_rail(6.0, 2.0);
  r.timing.has_max_lateral_acceleration = true;
  r.timing.max_lateral_acceleration = 0.8;
  const BakedRail rail = make_rail(r, raw);
  // Slower than the same rail without the lateral limit (the bends are tight enough to matter).
  const BakedRail free = make_rail(profile_rail(6.0, 2.0), raw);
  CHECK(rail.duration() > free.duration() * 1.05);
  check_motion(rail, 6.0, 0.8);
  // The duration is the profile's own.
  const BakedPath path = bake(raw);
  CHECK(rail.duration() == make_curvature_profile(path, 6.0, 2.0, 0.8).value().duration());
}

TEST_CASE("profile timing: loop and ping-pong wrap over the profile's duration") {
  const RawPath raw = s_curve_path();
  RawRail r = profile_rail(2.0, 1.0);
  r.timing.has_max_jerk = true;
  r.timing.max_jerk = 2.0;
  r.wrap = WrapMode::kLoop;
  const BakedRail loop = make_rail(r, raw);
  r.wrap = WrapMode::kPingPong;
  const BakedRail pong = make_rail(r, raw);
  const double T = loop.duration();
  for (double t : {0.1, 1.0, 0.37 * T, 0.9 * T}) {
    CHECK(loop.sample(t + T, SampleFields::kVelocities).distance == doctest::Approx(loop.sample(t, SampleFields::kVelocities).distance).epsilon(1e-9));
    CHECK(loop.sample(t + 3.0 * T, SampleFields::kVelocities).transform.position.x == doctest::Approx(loop.sample(t, SampleFields::kVelocities).transform.position.x).epsilon(1e-9));
    // Ping-pong's way back retraces the way out.
    CHECK(pong.sample(2.0 * T - t, SampleFields::kVelocities).distance == doctest::Approx(pong.sample(t, SampleFields::kVelocities).distance).epsilon(1e-9));
  }
}

TEST_CASE("profile timing: bad limits are errors naming the field") {
  const RawPath raw = s_curve_path();
  auto error_at = [&](const RawRail& r) { return build_rail(r, raw).status(); };
  RawRail r = profile_rail(0.0, 1.0);
  CHECK(error_at(r).location() == "timing/max_speed");
  CHECK(error_at(r).code() == ErrorCode::kOutOfRange);
  r = profile_rail(1.0, NAN);
  CHECK(error_at(r).location() == "timing/max_acceleration");
  CHECK(error_at(r).code() == ErrorCode::kNotFinite);
  r = profile_rail(1.0, 1.0);
  r.timing.has_max_jerk = true;
  r.timing.max_jerk = -1.0;
  CHECK(error_at(r).location() == "timing/max_jerk");
  r.timing.max_jerk = 1.0;
  r.timing.has_max_lateral_acceleration = true;
  r.timing.max_lateral_acceleration = 1.0;
  CHECK(error_at(r).location() == "timing/max_jerk");
  CHECK(error_at(r).code() == ErrorCode::kUnsupported);
  r.timing.has_max_jerk = false;
  r.timing.max_lateral_acceleration = INFINITY;
  CHECK(error_at(r).location() == "timing/max_lateral_acceleration");
  // A rail set prefixes the rail's index; a step path takes only keys timing.
  Result<RailSet> set = build_rail_set({raw}, {profile_rail(-2.0, 1.0)});
  CHECK(set.status().location() == "/rails/0/timing/max_speed");
  RawPath step;
  step.name = "track";
  step.kind = PathKind::kStep;
  step.points = {{0, 0, 0}, {1, 0, 0}};
  CHECK(build_rail(profile_rail(1.0, 1.0), step).status().location() == "timing/mode");
  // Limits of a mode not in use are not checked.
  RawRail speed = profile_rail(-1.0, -1.0);
  speed.timing.mode = TimingMode::kSpeed;
  speed.timing.speed = 1.0;
  CHECK(build_rail(speed, raw).ok());
}

TEST_CASE("profile timing: a zero-length path has duration 0 and holds its start") {
  RawPath still;
  still.name = "track";
  still.kind = PathKind::kLinear;
  still.points = {{1, 2, 3}, {1, 2, 3}};
  for (bool jerk : {false, true}) {
    RawRail r = profile_rail(1.0, 1.0);
    r.timing.has_max_jerk = jerk;
    r.timing.max_jerk = 1.0;
    const BakedRail rail = make_rail(r, still);
    CHECK(rail.duration() == 0.0);
    CHECK(rail.sample(0.5, SampleFields::kVelocities).transform.position == glm::dvec3(1, 2, 3));
    CHECK(len3(rail.sample(0.5, SampleFields::kVelocities).velocity) == 0.0);
  }
}
