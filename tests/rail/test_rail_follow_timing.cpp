// Follow timing (an extension of the rail file format): a camera rail whose distance follows the
// projection of a runner rail, baked by an AutoDolly. Checked against an AutoDolly stepped here by
// hand at the bake rate (exactly, at the bake times), against the steady-state lag of a critically
// damped spring chasing a constant-speed goal (v * smoothing_time, a closed form), the short way
// round a closed loop whose seam the runner crosses, and every validation error with its location.
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_check.hpp"
#include "random_paths.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::property_count;
using pathrail_test::Random;
using pathrail_test::uniform;
using pathrail_test::uniform_int;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

RawPath linear(const std::string& name, std::vector<glm::dvec3> points) {
  RawPath p;
  p.name = name;
  p.kind = PathKind::kLinear;
  p.points = std::move(points);
  return p;
}

// A closed Catmull-Rom ring of n points of radius r in the xz plane, its first point at angle a0.
RawPath ring(const std::string& name, double r, double a0, int n = 12) {
  RawPath p;
  p.name = name;
  p.kind = PathKind::kCatmullRom;
  p.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + 2.0 * kPi * i / n;
    p.points.push_back({r * std::cos(a), 0.0, r * std::sin(a)});
  }
  return p;
}

RawRail speed_rail(const std::string& name, const std::string& path, double speed, double start = 0.0) {
  RawRail r;
  r.name = name;
  r.path = path;
  r.timing.mode = TimingMode::kSpeed;
  r.timing.speed = speed;
  r.timing.start = start;
  return r;
}

RawRail follow_rail(const std::string& name, const std::string& path, const std::string& target,
                    double smoothing_time, double rate = 120.0) {
  RawRail r;
  r.name = name;
  r.path = path;
  r.timing.mode = TimingMode::kFollow;
  r.timing.target_rail = target;
  r.timing.smoothing_time = smoothing_time;
  r.timing.rate = rate;
  r.timing.has_rate = true;
  return r;
}

RailSet build_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails) {
  Result<RailSet> set = build_rail_set(paths, rails);
  INFO(set.status().to_string());
  REQUIRE(set.ok());
  return std::move(set).value();
}

void expect_set_error(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails, ErrorCode code,
                      const std::string& location) {
  const Result<RailSet> set = build_rail_set(paths, rails);
  REQUIRE_FALSE(set.ok());
  INFO(set.status().to_string());
  CHECK(std::string(error_code_name(set.status().code())) == error_code_name(code));
  CHECK(set.status().location() == location);
  CHECK_FALSE(set.status().message().empty());
}

// The AutoDolly the rail file asks for, stepped by hand over the target's bake times: returns the
// unwrapped distance and velocity after each of the n + 1 steps (t_k = start + k / rate).
struct HandTrack {
  std::vector<double> times, distances, velocities;
};
HandTrack step_by_hand(const BakedPath& camera_path, const BakedRail& target, const AutoDollyOptions& options,
                       double rate, std::size_t steps) {
  Result<AutoDolly> made = make_auto_dolly(camera_path, options);
  REQUIRE(made.ok());
  AutoDolly dolly = std::move(made).value();
  HandTrack h;
  const double start = target.start_time();
  dolly.reset(target.position_at(start));
  h.times.push_back(start);
  h.distances.push_back(dolly.unwrapped_distance());
  h.velocities.push_back(dolly.velocity());
  for (std::size_t k = 1; k <= steps; ++k) {
    const double t = start + static_cast<double>(k) / rate;
    dolly.update(target.position_at(t), 1.0 / rate);
    h.times.push_back(t);
    h.distances.push_back(dolly.unwrapped_distance());
    h.velocities.push_back(dolly.velocity());
  }
  return h;
}

}  // namespace

TEST_SUITE("rail follow timing") {
  TEST_CASE("a camera on a parallel path matches a hand-stepped auto-dolly and lags by v * smoothing_time") {
    // Runner along x at 4 units/s for 5 s; the camera 3 units to the side: its projection is the
    // runner's x. A critically damped spring chasing g = v t settles at x - g = -2 v / omega =
    // -v * smoothing_time.
    const double v = 4.0, smoothing = 0.25, rate = 120.0;
    const std::vector<RawPath> paths = {linear("lane", {{0, 0, 0}, {20, 0, 0}}),
                                        linear("side", {{0, 0, 3}, {10, 0, 3}, {20, 0, 3}})};
    const std::vector<RawRail> rails = {speed_rail("runner", "lane", v), follow_rail("camera", "side", "runner", smoothing, rate)};
    const RailSet set = build_set(paths, rails);
    const BakedRail& runner = set.rails()[0];
    const BakedRail& camera = set.rails()[1];
    CHECK(camera.timing_mode() == TimingMode::kFollow);
    CHECK(camera.follow_rail_index() == 0);
    CHECK(camera.start_time() == runner.start_time());
    CHECK(camera.duration() == runner.duration());
    const FollowTrack& track = camera.follow_track();
    const std::size_t steps = 600;  // 5 s at 120 Hz
    REQUIRE(track.sample_count() == steps + 1);

    AutoDollyOptions options;
    options.smoothing_time = smoothing;
    const HandTrack hand = step_by_hand(camera.path(), runner, options, rate, steps);
    for (std::size_t k = 0; k <= steps; ++k) {
      CAPTURE(k);
      const double t = hand.times[k];
      CHECK(track.sample_time(k) == t);
      CHECK(track.sample_distance(k) == hand.distances[k]);
      const RailSample s = set.sample(1, t, nullptr, SampleFields::kVelocities);
      CHECK(s.distance == hand.distances[k]);  // open path: the unwrapped distance is the distance
      CHECK(camera.travel(t) == hand.distances[k]);
      // Velocity along the path (the rail's tangent is +x).
      CHECK(s.velocity.x == doctest::Approx(hand.velocities[k]).epsilon(1e-12));
      if (t >= 8.0 * smoothing && t <= runner.duration()) {
        const double projection = runner.position_at(t).x;
        // Lag v * smoothing; the held goal of each step moves it by at most v / rate.
        CHECK(std::fabs(s.distance - (projection - v * smoothing)) <= v / rate + 1e-9);
      }
    }
    // Before the start and after the end the camera holds (clamp wrap), as the bake clamps.
    CHECK(set.sample(1, -3.0, nullptr, SampleFields::kVelocities).distance == hand.distances.front());
    CHECK(set.sample(1, 100.0, nullptr, SampleFields::kVelocities).distance == hand.distances.back());
    CHECK(set.sample(1, 100.0, nullptr, SampleFields::kVelocities).velocity == glm::dvec3(0.0));
  }

  TEST_CASE("the same path with a start offset: the camera starts with its target") {
    const std::vector<RawPath> paths = {linear("lane", {{0, 0, 0}, {5, 0, 0}, {5, 5, 0}})};
    const std::vector<RawRail> rails = {follow_rail("camera", "lane", "runner", 0.5, 60.0),
                                        speed_rail("runner", "lane", 2.0, 1.5)};  // follow rail first in the file
    const RailSet set = build_set(paths, rails);
    const BakedRail& camera = set.rails()[0];
    const BakedRail& runner = set.rails()[1];
    CHECK(camera.follow_rail_index() == 1);
    CHECK(camera.start_time() == 1.5);
    CHECK(camera.duration() == runner.duration());
    AutoDollyOptions options;
    options.smoothing_time = 0.5;
    const FollowTrack& track = camera.follow_track();
    const std::size_t steps = track.sample_count() - 1;
    const HandTrack hand = step_by_hand(camera.path(), runner, options, 60.0, steps);
    for (std::size_t k = 0; k <= steps; ++k) {
      // The last sample may be a shorter step; compare the whole steps exactly.
      if (k == steps && track.sample_time(k) != hand.times[k]) break;
      CHECK(track.sample_distance(k) == hand.distances[k]);
      // Rail time t -> motion time t - start -> start + that: within round-off of the sample time.
      CHECK(set.sample(0, hand.times[k], nullptr, SampleFields::kVelocities).distance == doctest::Approx(hand.distances[k]).epsilon(1e-12));
    }
    // From rest toward a goal moving forward, the camera never goes backward and ends behind it.
    for (std::size_t k = 0; k <= steps; ++k) CHECK(track.sample_velocity(k) >= 0.0);
    CHECK(track.sample_distance(steps) <= camera.path().length());
  }

  TEST_CASE("a closed loop whose seam the runner crosses: the camera takes the short way") {
    // Runner on an inner ring whose first point is at 90 degrees; the camera on an outer ring whose
    // seam is at 0 degrees: the runner's lap crosses the camera's seam three quarters of the way.
    const std::vector<RawPath> paths = {ring("inner", 5.0, 0.5 * kPi), ring("outer", 8.0, 0.0)};
    for (const double smoothing : {0.0, 0.2, 0.6}) {
      CAPTURE(smoothing);
      std::vector<RawRail> rails = {speed_rail("runner", "inner", 6.0), follow_rail("camera", "outer", "runner", smoothing)};
      rails[1].wrap = WrapMode::kClamp;
      rails[1].markers = {RailMarker{"seam", 0.0, {}}};  // the camera passes its seam once
      const RailSet set = build_set(paths, rails);
      const BakedRail& camera = set.rails()[1];
      const FollowTrack& track = camera.follow_track();
      const double L = camera.path().length();
      REQUIRE(track.closed());
      AutoDollyOptions options;
      options.smoothing_time = smoothing;
      const HandTrack hand = step_by_hand(camera.path(), set.rails()[0], options, 120.0, track.sample_count() - 1);
      int seam_crossings = 0;
      double previous = set.sample(1, 0.0, nullptr, SampleFields::kVelocities).distance;
      for (std::size_t k = 0; k < track.sample_count(); ++k) {
        CAPTURE(k);
        if (track.sample_time(k) == hand.times[k]) CHECK(track.sample_distance(k) == hand.distances[k]);
        // Unwrapped: steps of at most the runner's projected speed per frame (no jump of ~L).
        if (k > 0) CHECK(std::fabs(track.sample_distance(k) - track.sample_distance(k - 1)) < 0.05 * L);
        CHECK(track.sample_velocity(k) >= -1e-9);  // forward only: never the long way back
        const double t = track.sample_time(k);
        const double d = set.sample(1, t, nullptr, SampleFields::kVelocities).distance;
        CHECK(d >= 0.0);
        CHECK(d < L);
        CHECK(d == doctest::Approx(std::fmod(track.sample_distance(k), L) + (track.sample_distance(k) < 0 ? L : 0.0)).epsilon(1e-12));
        if (d < previous - 0.5 * L) ++seam_crossings;
        previous = d;
        // travel() keeps the unwrapped follow distance (what the markers take).
        CHECK(camera.travel(t) == track.distance(t));
      }
      CHECK(seam_crossings == 1);
      // Marker crossings take the unwrapped travel: the seam marker fires once, going forward.
      MarkerCrossing crossings[4];
      const CrossingQuery q = camera.crossed(camera.start_time(), camera.start_time() + camera.duration(), crossings, 4);
      REQUIRE(q.count == 1);
      CHECK(crossings[0].marker == 0);
      CHECK(crossings[0].direction == 1);
      // One lap of the runner is one lap of the camera, less the lag (v_camera * smoothing at most).
      const double net = track.sample_distance(track.sample_count() - 1) - track.sample_distance(0);
      const double camera_speed = 6.0 * L / set.rails()[0].path().length();
      CHECK(net <= L + 1e-6);
      CHECK(net >= L - camera_speed * smoothing - camera_speed / 120.0 - 0.02 * L);
    }
  }

  TEST_CASE("a looping follow rail: travel modulo L is the sampled distance, and each restart is a short move") {
    const std::vector<RawPath> paths = {ring("inner", 5.0, 0.5 * kPi), ring("outer", 8.0, 0.0)};
    std::vector<RawRail> rails = {speed_rail("runner", "inner", 6.0), follow_rail("camera", "outer", "runner", 0.3)};
    rails[1].wrap = WrapMode::kLoop;
    rails[1].markers = {RailMarker{"seam", 0.0, {}}, RailMarker{"half", 0.0, {}}};
    const RailSet probe = build_set(paths, rails);
    rails[1].markers[1].distance = 0.5 * probe.rails()[1].path().length();
    const RailSet set = build_set(paths, rails);
    const BakedRail& camera = set.rails()[1];
    const double L = camera.path().length();
    const double T = camera.duration();
    REQUIRE(T > 0.0);
    const double fps = 60.0;
    double previous_travel = camera.travel(camera.start_time());
    std::size_t fired = 0;
    for (int k = 1; k <= static_cast<int>(4.0 * T * fps); ++k) {
      const double t = camera.start_time() + k / fps;
      CAPTURE(t);
      const double travel = camera.travel(t);
      const double d = set.sample(1, t, nullptr, SampleFields::kVelocities).distance;
      CHECK(std::fabs(std::remainder(travel - d, L)) <= 1e-9 * (L + std::fabs(travel)));
      // The camera never moves more than a small part of a lap per frame, restarts included.
      CHECK(std::fabs(travel - previous_travel) < 0.25 * L);
      MarkerCrossing out[8];
      fired += camera.crossed(t - 1.0 / fps, t, out, 8).count;
      previous_travel = travel;
    }
    // About one lap per period, so each marker fires about once per period (four periods).
    CHECK(fired >= 6);
    CHECK(fired <= 10);
  }

  TEST_CASE("a follow rail on a closed path cannot ping-pong") {
    const std::vector<RawPath> paths = {ring("inner", 5.0, 0.5 * kPi), ring("outer", 8.0, 0.0)};
    std::vector<RawRail> rails = {speed_rail("runner", "inner", 6.0), follow_rail("camera", "outer", "runner", 0.3)};
    rails[1].wrap = WrapMode::kPingPong;
    const Result<RailSet> made = build_rail_set(paths, rails);
    REQUIRE_FALSE(made.ok());
    CHECK(made.status().code() == ErrorCode::kUnsupported);
    CHECK(made.status().location() == "/rails/1/wrap");
  }

  TEST_CASE("a chain of follow rails builds in dependency order and look-at edges are no cycle") {
    const std::vector<RawPath> paths = {linear("a", {{0, 0, 0}, {30, 0, 0}}), linear("b", {{0, 1, 0}, {30, 1, 0}}),
                                        linear("c", {{0, 2, 0}, {30, 2, 0}})};
    std::vector<RawRail> rails = {follow_rail("third", "c", "second", 0.1), follow_rail("second", "b", "first", 0.1),
                                  speed_rail("first", "a", 10.0)};
    // The second camera looks at the third, and the runner at the second: orientation only.
    rails[1].orientation.mode = OrientationMode::kLookAt;
    rails[1].orientation.target_rail = "third";
    rails[2].orientation.mode = OrientationMode::kLookAt;
    rails[2].orientation.target_rail = "second";
    std::vector<std::size_t> order;
    REQUIRE(order_follow_rails(rails, &order).ok());
    CHECK(order == std::vector<std::size_t>{2, 1, 0});
    const RailSet set = build_set(paths, rails);
    CHECK(set.rails()[0].name() == "third");  // file order kept
    CHECK(set.rails()[0].follow_rail_index() == 1);
    CHECK(set.rails()[1].follow_rail_index() == 2);
    CHECK(set.rails()[2].follow_rail_index() == -1);
    AutoDollyOptions options;
    options.smoothing_time = 0.1;
    const FollowTrack& third = set.rails()[0].follow_track();
    const HandTrack hand = step_by_hand(set.rails()[0].path(), set.rails()[1], options, 120.0, third.sample_count() - 1);
    for (std::size_t k = 0; k + 1 < third.sample_count(); ++k) CHECK(third.sample_distance(k) == hand.distances[k]);
    // Each camera behind the one it follows once settled (lags add up).
    const double t = 2.0;
    CHECK(set.sample(1, t, nullptr, SampleFields::kVelocities).distance < set.sample(2, t, nullptr, SampleFields::kVelocities).distance);
    CHECK(set.sample(0, t, nullptr, SampleFields::kVelocities).distance < set.sample(1, t, nullptr, SampleFields::kVelocities).distance);
  }

  TEST_CASE("follow timing validation errors name the field") {
    const std::vector<RawPath> paths = {linear("lane", {{0, 0, 0}, {10, 0, 0}}),
                                        [] {
                                          RawPath s = linear("steps", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
                                          s.kind = PathKind::kStep;
                                          s.times = {0.0, 1.0, 2.0};
                                          return s;
                                        }()};
    const RawRail runner = speed_rail("runner", "lane", 2.0);
    auto with = [&](auto change) {
      RawRail camera = follow_rail("camera", "lane", "runner", 0.25);
      change(camera);
      return std::vector<RawRail>{runner, camera};
    };
    auto set_error = [&](auto change, ErrorCode code, const std::string& field) {
      CAPTURE(field);
      const std::vector<RawRail> rails = with(change);
      expect_set_error(paths, rails, code, "/rails/1/" + field);
      // RawRail::validate() agrees where it can decide without the other rails or the path.
      const Status own = rails[1].validate();
      if (!own.ok()) CHECK(own.location() == field);
    };
    set_error([](RawRail& r) { r.timing.target_rail.clear(); }, ErrorCode::kMissingField, "timing/target_rail");
    set_error([](RawRail& r) { r.timing.target_rail = "nobody"; }, ErrorCode::kUnresolvedName, "timing/target_rail");
    set_error([](RawRail& r) { r.timing.target_rail = "camera"; }, ErrorCode::kUnresolvedName, "timing/target_rail");
    set_error([](RawRail& r) { r.timing.smoothing_time = kNaN; }, ErrorCode::kNotFinite, "timing/smoothing_time");
    set_error([](RawRail& r) { r.timing.smoothing_time = -0.1; }, ErrorCode::kOutOfRange, "timing/smoothing_time");
    set_error([](RawRail& r) { r.timing.smoothing_time = kInf; }, ErrorCode::kNotFinite, "timing/smoothing_time");
    auto max_speed = [](double v) { return [v](RawRail& r) { r.timing.has_max_speed = true; r.timing.max_speed = v; }; };
    set_error(max_speed(0.0), ErrorCode::kOutOfRange, "timing/max_speed");
    set_error(max_speed(-2.0), ErrorCode::kOutOfRange, "timing/max_speed");
    set_error(max_speed(kInf), ErrorCode::kNotFinite, "timing/max_speed");
    auto rate = [](double v) { return [v](RawRail& r) { r.timing.has_rate = true; r.timing.rate = v; }; };
    set_error(rate(0.0), ErrorCode::kOutOfRange, "timing/rate");
    set_error(rate(kNaN), ErrorCode::kNotFinite, "timing/rate");
    // 5 s at 1e9 Hz is more samples than a FollowTrack may hold.
    set_error(rate(1e9), ErrorCode::kLimitExceeded, "timing/rate");
    auto window = [](double v) { return [v](RawRail& r) { r.timing.has_window = true; r.timing.window = v; }; };
    set_error(window(-1.0), ErrorCode::kOutOfRange, "timing/window");
    set_error(window(kNaN), ErrorCode::kNotFinite, "timing/window");
    // A step path takes only keys timing.
    set_error([](RawRail& r) { r.path = "steps"; }, ErrorCode::kUnsupported, "timing/mode");
    // The limits themselves pass: window 0 (the tracker's default), max_speed given.
    CHECK(build_rail_set(paths, with(window(0.0))).ok());
    CHECK(build_rail_set(paths, with(max_speed(1.0))).ok());

    // Cycles of follow rails, of two and of three.
    expect_set_error(paths, {follow_rail("a", "lane", "b", 0.1), follow_rail("b", "lane", "a", 0.1)},
                     ErrorCode::kUnsupported, "/rails/1/timing/target_rail");
    expect_set_error(paths,
                     {runner, follow_rail("a", "lane", "b", 0.1), follow_rail("b", "lane", "c", 0.1),
                      follow_rail("c", "lane", "a", 0.1)},
                     ErrorCode::kUnsupported, "/rails/3/timing/target_rail");

    // build_rail alone cannot follow: the target's motion is baked in.
    const Result<BakedRail> alone = build_rail(with([](RawRail&) {})[1], paths[0]);
    REQUIRE_FALSE(alone.ok());
    CHECK(alone.status().code() == ErrorCode::kUnsupported);
    CHECK(alone.status().location() == "timing/target_rail");
  }

  TEST_CASE("max_speed caps the camera and window bounds the tracker") {
    // Runner at 6 units/s, the camera capped at 2: it falls behind linearly (at most 2 per s).
    const std::vector<RawPath> paths = {linear("lane", {{0, 0, 0}, {30, 0, 0}})};
    std::vector<RawRail> rails = {speed_rail("runner", "lane", 6.0), follow_rail("camera", "lane", "runner", 0.1)};
    rails[1].timing.has_max_speed = true;
    rails[1].timing.max_speed = 2.0;
    const RailSet set = build_set(paths, rails);
    const FollowTrack& track = set.rails()[1].follow_track();
    for (std::size_t k = 0; k < track.sample_count(); ++k) {
      CHECK(std::fabs(track.sample_velocity(k)) <= 2.0 + 1e-12);
      CHECK(track.sample_distance(k) <= 2.0 * track.sample_time(k) + 1e-9);
    }
    // Capped all the way but for the first frames of the spring's start from rest.
    const double end = track.sample_distance(track.sample_count() - 1);
    CHECK(end <= 2.0 * set.rails()[0].duration() + 1e-9);
    CHECK(end >= 2.0 * set.rails()[0].duration() - 0.1);
  }

  TEST_CASE("property: random runners and cameras match a hand-stepped auto-dolly") {
    Random rng(0x70110d011ull);
    const int cases = property_count(40);
    int built = 0;
    for (int c = 0; c < cases; ++c) {
      CAPTURE(c);
      const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kLinear, PathKind::kBezier, PathKind::kBSpline};
      RawPath runner_path = pathrail_test::random_raw_path(rng, kinds[uniform_int(rng, 0, 3)], 2, 6);
      runner_path.name = "r";
      RawPath camera_path = pathrail_test::random_raw_path(rng, kinds[uniform_int(rng, 0, 3)], 2, 6);
      camera_path.name = "c";
      if (!runner_path.validate().ok() || !camera_path.validate().ok()) continue;
      const Result<BakedPath> rp = build_path(runner_path);
      if (!rp.ok() || !(rp.value().length() > 1e-3)) continue;
      const double rate = uniform(rng, 10.0, 90.0);
      const double smoothing = uniform_int(rng, 0, 4) == 0 ? 0.0 : uniform(rng, 0.01, 1.0);
      RawRail runner = speed_rail("runner", "r", rp.value().length() / uniform(rng, 0.5, 3.0));
      RawRail camera = follow_rail("camera", "c", "runner", smoothing, rate);
      camera.wrap = static_cast<WrapMode>(uniform_int(rng, 0, 2));
      const Result<RailSet> made = build_rail_set({runner_path, camera_path}, {runner, camera});
      INFO(made.status().to_string());
      if (camera_path.closed && camera.wrap == WrapMode::kPingPong) {
        REQUIRE_FALSE(made.ok());
        CHECK(made.status().code() == ErrorCode::kUnsupported);
        CHECK(made.status().location().find("wrap") != std::string::npos);
        continue;
      }
      REQUIRE(made.ok());
      ++built;
      const RailSet& set = made.value();
      const BakedRail& rail = set.rails()[1];
      const FollowTrack& track = rail.follow_track();
      AutoDollyOptions options;
      options.smoothing_time = smoothing;
      const HandTrack hand = step_by_hand(rail.path(), set.rails()[0], options, rate, track.sample_count() - 1);
      const double L = rail.path().length();
      for (std::size_t k = 0; k < track.sample_count(); ++k) {
        if (track.sample_time(k) != hand.times[k]) break;  // a shorter last step
        CHECK(track.sample_distance(k) == hand.distances[k]);
        const RailSample s = set.sample(1, hand.times[k], nullptr, SampleFields::kVelocities);
        CHECK(std::isfinite(s.distance));
        CHECK(s.distance >= 0.0);
        CHECK(s.distance <= L);
        CHECK(std::isfinite(s.velocity.x + s.velocity.y + s.velocity.z));
      }
      // Between samples and outside the motion, still finite and on the path, every wrap mode.
      for (int i = 0; i < 20; ++i) {
        const double t = uniform(rng, -2.0, 2.0 * rail.duration() + 2.0);
        const RailSample s = set.sample(1, t, nullptr, SampleFields::kVelocities);
        CHECK(std::isfinite(s.distance));
        CHECK(s.distance >= 0.0);
        CHECK(s.distance <= L);
        CHECK(std::isfinite(rail.travel(t)));
        if (camera.wrap == WrapMode::kLoop && L > 0.0) {
          // Travel modulo L is where the camera is (what the markers need), in every period.
          const double gap = std::fabs(std::remainder(rail.travel(t) - s.distance, L));
          CHECK(gap <= 1e-9 * (L + std::fabs(rail.travel(t))));
        }
      }
    }
    CHECK(built >= cases / 2);
  }
}
