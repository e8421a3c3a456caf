// Auto-dolly : the spring against the closed-form critically damped solution and an
// independent RK4 integration of its ODE, step-size independence, no overshoot, the short way
// round a closed loop, the speed cap, degenerate steps and targets, and the baked FollowTrack
// against stepping a dolly by hand.
#include <cmath>
#include <limits>
#include <vector>

#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "random_paths.hpp"
#include "motion_helpers.hpp"

using namespace pathrail;
using namespace motion_test;
using pathrail_test::Random;
using pathrail_test::uniform;
using pathrail_test::uniform_int;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLineLength = 100.0;

// A straight rail along +x from 0 to 100: the projection of (g, y, z) is distance g.
BakedPath line() { return build(make_path(PathKind::kLinear, {{0, 0, 0}, {kLineLength, 0, 0}}, false)); }

// Options whose tracker searches the whole path every update, so a fixed target is a fixed goal.
AutoDollyOptions whole_path_options(double smoothing_time, double length) {
  AutoDollyOptions o;
  o.smoothing_time = smoothing_time;
  o.tracker.window = 2.0 * length;
  return o;
}

AutoDolly make(const BakedPath& path, const AutoDollyOptions& options) {
  Result<AutoDolly> made = make_auto_dolly(path, options);
  REQUIRE(made.ok());
  return std::move(made).value();
}

// Signed goal - position along a closed path, wrapped into (-L/2, L/2] (the test's own wrap).
double wrapped_gap(double goal, double position, double length) {
  double e = goal - position;
  e -= length * std::round(e / length);
  if (e <= -0.5 * length) e += length;
  if (e > 0.5 * length) e -= length;
  return e;
}

// The closed-form critically damped state after t from (e0, v0): e = x - goal.
struct SpringState {
  double e, v;
};
SpringState closed_form(double e0, double v0, double w, double t) {
  const double c = v0 + w * e0;
  return {(e0 + c * t) * std::exp(-w * t), (v0 - w * c * t) * std::exp(-w * t)};
}

// Classic RK4 on e'' = -w^2 e - 2 w e' (independent of the closed form).
SpringState rk4(double e0, double v0, double w, double t, int steps) {
  auto acc = [w](double e, double v) { return -w * w * e - 2.0 * w * v; };
  double e = e0, v = v0;
  const double h = t / steps;
  for (int i = 0; i < steps; ++i) {
    const double k1e = v, k1v = acc(e, v);
    const double k2e = v + 0.5 * h * k1v, k2v = acc(e + 0.5 * h * k1e, v + 0.5 * h * k1v);
    const double k3e = v + 0.5 * h * k2v, k3v = acc(e + 0.5 * h * k2e, v + 0.5 * h * k2v);
    const double k4e = v + h * k3v, k4v = acc(e + h * k3e, v + h * k3v);
    e += h / 6.0 * (k1e + 2.0 * k2e + 2.0 * k3e + k4e);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  return {e, v};
}

glm::dvec3 on_line(double g) { return {g, 1.0, -0.5}; }

}  // namespace

TEST_CASE("auto-dolly spring matches the closed-form critically damped response") {
  const BakedPath path = line();
  Random rng(0x646f6c6c);
  const int count = pathrail_test::property_count(200);
  for (int c = 0; c < count; ++c) {
    const double tau = uniform(rng, 0.05, 2.0);
    const double w = 2.0 / tau;
    AutoDolly dolly = make(path, whole_path_options(tau, kLineLength));
    const double a = uniform(rng, 0.0, kLineLength), b = uniform(rng, 0.0, kLineLength);
    const double b2 = uniform(rng, 0.0, kLineLength);
    const double dt1 = uniform(rng, 0.0, 2.0 * tau), dt2 = uniform(rng, 0.0, 2.0 * tau);
    INFO("case ", c, " tau ", tau, " a ", a, " b ", b, " b2 ", b2, " dt ", dt1, " ", dt2);
    dolly.reset(on_line(a));
    REQUIRE(dolly.goal() == doctest::Approx(a).epsilon(1e-12));
    CHECK(dolly.distance() == dolly.goal());
    CHECK(dolly.velocity() == 0.0);
    const double x0 = dolly.unwrapped_distance();
    // Step from rest toward b.
    dolly.update(on_line(b), dt1);
    CHECK(dolly.goal() == doctest::Approx(b).epsilon(1e-12));
    const SpringState s1 = closed_form(x0 - dolly.goal(), 0.0, w, dt1);
    CHECK(dolly.unwrapped_distance() - dolly.goal() == doctest::Approx(s1.e).epsilon(1e-12).scale(kLineLength));
    CHECK(dolly.velocity() == doctest::Approx(s1.v).epsilon(1e-12).scale(w * kLineLength));
    // Then from that moving state toward b2.
    const double x1 = dolly.unwrapped_distance(), v1 = dolly.velocity();
    dolly.update(on_line(b2), dt2);
    const SpringState s2 = closed_form(x1 - dolly.goal(), v1, w, dt2);
    CHECK(dolly.unwrapped_distance() - dolly.goal() == doctest::Approx(s2.e).epsilon(1e-12).scale(kLineLength));
    CHECK(dolly.velocity() == doctest::Approx(s2.v).epsilon(1e-12).scale(w * kLineLength));
    // The closed form itself against RK4 on the ODE, from the same moving state.
    const SpringState r = rk4(x1 - dolly.goal(), v1, w, dt2, 4000);
    CHECK(r.e == doctest::Approx(s2.e).epsilon(1e-9).scale(kLineLength));
    CHECK(r.v == doctest::Approx(s2.v).epsilon(1e-9).scale(w * kLineLength));
  }
}

TEST_CASE("auto-dolly steps are independent of the step size for a fixed goal") {
  const BakedPath path = line();
  Random rng(0x73746570);
  const int count = pathrail_test::property_count(200);
  for (int c = 0; c < count; ++c) {
    const double tau = uniform(rng, 0.05, 2.0);
    const AutoDollyOptions options = whole_path_options(tau, kLineLength);
    AutoDolly one = make(path, options), many = make(path, options), uneven = make(path, options);
    const double a = uniform(rng, 0.0, kLineLength), b = uniform(rng, 0.0, kLineLength);
    const double g = uniform(rng, 0.0, kLineLength);
    // A common moving start state: reset at a, one step toward b.
    const double warm = uniform(rng, 0.0, tau);
    for (AutoDolly* d : {&one, &many, &uneven}) {
      d->reset(on_line(a));
      d->update(on_line(b), warm);
    }
    const double dt = uniform(rng, 0.01, 3.0 * tau);
    const int n = uniform_int(rng, 2, 60);
    INFO("case ", c, " tau ", tau, " dt ", dt, " n ", n);
    one.update(on_line(g), dt);
    for (int i = 0; i < n; ++i) many.update(on_line(g), dt / n);
    double left = dt;  // uneven pieces that add up to dt
    while (left > 0.0) {
      const double piece = std::fmin(left, uniform(rng, 0.0, 2.0 * dt / n));
      uneven.update(on_line(g), piece);
      left -= piece;
    }
    const double w = one.omega();
    CHECK(many.unwrapped_distance() == doctest::Approx(one.unwrapped_distance()).epsilon(1e-12).scale(kLineLength));
    CHECK(many.velocity() == doctest::Approx(one.velocity()).epsilon(1e-12).scale(w * kLineLength));
    CHECK(uneven.unwrapped_distance() == doctest::Approx(one.unwrapped_distance()).epsilon(1e-12).scale(kLineLength));
    CHECK(uneven.velocity() == doctest::Approx(one.velocity()).epsilon(1e-12).scale(w * kLineLength));
  }
}

TEST_CASE("auto-dolly from rest never overshoots and converges to the target's projection") {
  Random rng(0x6f766572);
  const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                            PathKind::kLinear};
  const int count = pathrail_test::property_count(150);
  int closed = 0;
  for (int c = 0; c < count; ++c) {
    const PathKind kind = kinds[c % 5];
    const RawPath raw = pathrail_test::random_raw_path(rng, kind, 2, 7);
    if (!raw.validate().ok()) continue;  // e.g. a closed path of 2 keys
    const BakedPath path = build(raw);
    const double L = path.length();
    if (!(L > 1e-6)) continue;
    closed += path.closed() ? 1 : 0;
    const double tau = uniform(rng, 0.02, 1.0);
    AutoDolly dolly = make(path, whole_path_options(tau, L));
    const glm::dvec3 start = pathrail_test::random_point(rng, 12.0);
    const glm::dvec3 target = pathrail_test::random_point(rng, 12.0);
    dolly.reset(start);
    dolly.update(target, 0.0);  // sets the goal without moving
    const double goal = dolly.goal();
    const Projection expect = project(path, target);
    INFO("case ", c, " closed ", path.closed(), " L ", L, " tau ", tau);
    auto error = [&] {
      return path.closed() ? wrapped_gap(goal, dolly.distance(), L) : goal - dolly.distance();
    };
    const double e0 = error();
    double previous = std::fabs(e0);
    double elapsed = 0.0;
    bool crossed = false, grew = false;
    while (elapsed < 40.0 * tau) {
      const double dt = uniform(rng, 0.0, 0.5 * tau);
      dolly.update(target, dt);
      elapsed += dt;
      CHECK(dolly.goal() == goal);
      const double e = error();
      crossed = crossed || e * e0 < -1e-12 * L * L;
      grew = grew || std::fabs(e) > previous + 1e-12 * L;
      previous = std::fabs(e);
    }
    CHECK_FALSE(crossed);
    CHECK_FALSE(grew);
    CHECK(std::fabs(error()) <= 1e-12 * L);
    const double miss = path.closed() ? wrapped_gap(expect.distance, dolly.distance(), L)
                                      : expect.distance - dolly.distance();
    CHECK(std::fabs(miss) <= 1e-9 * L);
  }
  CHECK(closed > 0);
}

TEST_CASE("auto-dolly takes the short way across a closed loop's seam") {
  const BakedPath path = circle(16, 5.0);
  const double L = path.length();
  const double just = 0.02;  // radians either side of the seam (the first key, at angle 0)
  const glm::dvec3 after{4.0 * std::cos(just), 4.0 * std::sin(just), 0.0};
  const glm::dvec3 before{4.0 * std::cos(-just), 4.0 * std::sin(-just), 0.0};
  const double d_after = project(path, after).distance, d_before = project(path, before).distance;
  REQUIRE(d_after < 0.2);
  REQUIRE(d_before > L - 0.2);
  for (const double tau : {0.0, 0.1, 0.5}) {
    INFO("smoothing ", tau);
    SUBCASE("backward through 0") {
      AutoDolly dolly = make(path, AutoDollyOptions{tau, kInf, {}});
      dolly.reset(after);
      double unwrapped = dolly.unwrapped_distance();
      bool wrapped_round = false;
      for (int f = 0; f < 1200; ++f) {  // 20 s: 40 smoothing times
        const double d = dolly.update(before, 1.0 / 60.0);
        CHECK(dolly.unwrapped_distance() <= unwrapped);  // only backward
        CHECK(unwrapped - dolly.unwrapped_distance() <= d_after + (L - d_before) + 1e-12);
        CHECK((d <= d_after + 1e-12 || d >= d_before - 1e-12));  // never the long way
        wrapped_round = wrapped_round || d > 0.5 * L;
        unwrapped = dolly.unwrapped_distance();
      }
      CHECK(wrapped_round);
      CHECK(dolly.distance() == doctest::Approx(d_before).epsilon(1e-12).scale(L));
      CHECK(dolly.unwrapped_distance() == doctest::Approx(d_before - L).epsilon(1e-12).scale(L));
    }
    SUBCASE("forward through L") {
      AutoDolly dolly = make(path, AutoDollyOptions{tau, kInf, {}});
      dolly.reset(before);
      double unwrapped = dolly.unwrapped_distance();
      for (int f = 0; f < 1200; ++f) {
        const double d = dolly.update(after, 1.0 / 60.0);
        CHECK(dolly.unwrapped_distance() >= unwrapped);
        CHECK((d <= d_after + 1e-12 || d >= d_before - 1e-12));
        unwrapped = dolly.unwrapped_distance();
      }
      CHECK(dolly.distance() == doctest::Approx(d_after).epsilon(1e-12).scale(L));
      CHECK(dolly.unwrapped_distance() == doctest::Approx(d_after + L).epsilon(1e-12).scale(L));
    }
  }
}

TEST_CASE("auto-dolly following a target round a loop counts laps monotonically") {
  const BakedPath path = circle(12, 5.0);
  const double L = path.length();
  const double period = 4.0, laps = 3.5;
  for (const double tau : {0.0, 0.05, 0.3, 1.0}) {
    INFO("smoothing ", tau);
    AutoDolly dolly = make(path, AutoDollyOptions{tau, kInf, {}});
    auto target = [&](double t) {
      const double a = 2.0 * kPi * t / period;
      return glm::dvec3{6.0 * std::cos(a), 6.0 * std::sin(a), 0.3};
    };
    dolly.reset(target(0.0));
    double previous = dolly.unwrapped_distance();
    const int frames = static_cast<int>(laps * period * 60.0);
    for (int f = 1; f <= frames; ++f) {
      dolly.update(target(f / 60.0), 1.0 / 60.0);
      CHECK(dolly.unwrapped_distance() >= previous);
      CHECK(dolly.velocity() >= 0.0);
      CHECK_FALSE(dolly.ambiguous());
      CHECK(dolly.distance() ==
            doctest::Approx(dolly.unwrapped_distance() - L * std::floor(dolly.unwrapped_distance() / L)).scale(L));
      previous = dolly.unwrapped_distance();
    }
    // Behind the target by the lag, but the laps are all there: 3.5 laps end at half the loop.
    CHECK(dolly.unwrapped_distance() > 3.0 * L);
    CHECK(dolly.unwrapped_distance() <= 3.5 * L + 1e-9 * L);
  }
}

TEST_CASE("auto-dolly never exceeds max_speed") {
  Random rng(0x73706564);
  const BakedPath open = line();
  const BakedPath loop = circle(10, 8.0);
  const int count = pathrail_test::property_count(100);
  int capped = 0;
  for (int c = 0; c < count; ++c) {
    const BakedPath& path = c % 2 == 0 ? open : loop;
    const double L = path.length();
    const double tau = c % 5 == 0 ? 0.0 : uniform(rng, 0.01, 1.0);
    AutoDollyOptions options = whole_path_options(tau, L);
    options.max_speed = uniform(rng, 0.5, 20.0);
    AutoDolly dolly = make(path, options);
    INFO("case ", c, " closed ", path.closed(), " tau ", tau, " max speed ", options.max_speed);
    dolly.reset(pathrail_test::random_point(rng, 10.0));
    glm::dvec3 target = pathrail_test::random_point(rng, 10.0);
    for (int f = 0; f < 200; ++f) {
      if (uniform_int(rng, 0, 19) == 0) target = path.closed() ? pathrail_test::random_point(rng, 10.0)
                                                               : on_line(uniform(rng, 0.0, L));
      const double dt = uniform(rng, 0.001, 0.2);
      const double before = dolly.unwrapped_distance();
      dolly.update(target, dt);
      const double moved = std::fabs(dolly.unwrapped_distance() - before);
      CHECK(moved <= options.max_speed * dt * (1.0 + 1e-12) + 1e-13 * L);  // + rounding of the position
      CHECK(std::fabs(dolly.velocity()) <= options.max_speed);
      capped += moved >= options.max_speed * dt * (1.0 - 1e-12) ? 1 : 0;
    }
  }
  CHECK(capped > 0);  // the cap did bind
}

TEST_CASE("auto-dolly without smoothing or at an infinite step lands on the goal") {
  const BakedPath path = line();
  AutoDolly snap = make(path, whole_path_options(0.0, kLineLength));
  CHECK(snap.omega() == kInf);
  snap.reset(on_line(10.0));
  snap.update(on_line(70.0), 0.5);
  CHECK(snap.distance() == doctest::Approx(70.0).epsilon(1e-12));
  CHECK(snap.velocity() == doctest::Approx(120.0).epsilon(1e-12));  // the step's average
  AutoDolly smooth = make(path, whole_path_options(0.25, kLineLength));
  smooth.reset(on_line(10.0));
  smooth.update(on_line(70.0), 0.1);
  smooth.update(on_line(30.0), kInf);
  CHECK(smooth.distance() == doctest::Approx(30.0).epsilon(1e-12));
  CHECK(smooth.velocity() == 0.0);
  // Past an open rail's end: the target beyond the end projects onto it, the dolly stops there.
  smooth.update(on_line(1e6), 100.0);
  CHECK(smooth.distance() == doctest::Approx(kLineLength).epsilon(1e-14));
  CHECK(smooth.velocity() == 0.0);
}

TEST_CASE("auto-dolly with dt = 0 (or negative or NaN) does not move") {
  const BakedPath path = circle(16, 5.0);
  AutoDolly dolly = make(path, AutoDollyOptions{});
  dolly.reset({5.0, 0.0, 0.0});
  for (int f = 1; f <= 20; ++f) dolly.update({5.0 * std::cos(0.05 * f), 5.0 * std::sin(0.05 * f), 0.0}, 1.0 / 60.0);
  REQUIRE(dolly.velocity() > 0.0);
  const double distance = dolly.distance(), unwrapped = dolly.unwrapped_distance(), velocity = dolly.velocity();
  const double goal = dolly.goal();
  for (const double dt : {0.0, -0.0, -1.0, kNaN, -kInf}) {
    INFO("dt ", dt);
    CHECK(dolly.update({5.0 * std::cos(0.05 * 21), 5.0 * std::sin(0.05 * 21), 0.0}, dt) == distance);
    CHECK(dolly.distance() == distance);
    CHECK(dolly.unwrapped_distance() == unwrapped);
    CHECK(dolly.velocity() == velocity);
    CHECK(dolly.goal() > goal);  // the tracker still followed the target
  }
}

TEST_CASE("auto-dolly ignores a non-finite target and stays finite") {
  const BakedPath path = line();
  const AutoDollyOptions options = whole_path_options(0.3, kLineLength);
  const glm::dvec3 bad[] = {{kNaN, 0, 0}, {0, kInf, 0}, {0, 0, -kInf}, {kNaN, kNaN, kNaN}};
  for (const glm::dvec3& b : bad) {
    AutoDolly dolly = make(path, options), twin = make(path, options);
    dolly.reset(on_line(20.0));
    twin.reset(on_line(20.0));
    dolly.update(on_line(60.0), 0.1);
    twin.update(on_line(60.0), 0.1);
    // The bad target is skipped: the dolly keeps moving toward its last goal, like its twin.
    dolly.update(b, 0.1);
    twin.update(on_line(60.0), 0.1);
    CHECK(std::isfinite(dolly.distance()));
    CHECK(std::isfinite(dolly.velocity()));
    CHECK(dolly.goal() == twin.goal());
    CHECK(dolly.unwrapped_distance() == twin.unwrapped_distance());
    CHECK(dolly.velocity() == twin.velocity());
    // reset() to a bad target: still finite, no goal, velocity 0; the next finite target snaps.
    dolly.reset(b);
    CHECK_FALSE(dolly.has_goal());
    CHECK(std::isfinite(dolly.distance()));
    CHECK(dolly.velocity() == 0.0);
    CHECK(dolly.update(b, 0.1) == dolly.distance());
    CHECK(std::isfinite(dolly.distance()));
    dolly.update(on_line(42.0), 0.1);
    CHECK(dolly.has_goal());
    CHECK(dolly.distance() == doctest::Approx(42.0).epsilon(1e-12));
  }
  // A fresh dolly's first finite target snaps too.
  AutoDolly fresh = make(path, options);
  CHECK_FALSE(fresh.has_goal());
  CHECK(fresh.distance() == 0.0);
  CHECK(fresh.update(on_line(33.0), 0.5) == doctest::Approx(33.0).epsilon(1e-12));
  CHECK(fresh.velocity() == 0.0);
}

TEST_CASE("auto-dolly passes on the tracker's ambiguity and holds its place at a circle's center") {
  const BakedPath path = circle(16, 5.0);
  // A window narrower than the spacing of the Catmull-Rom circle's near-minima (about 0.98 here):
  // the tracker merges minima closer together than its window into one, so with the default window
  // (5% of the length, 1.57) it would count one minimum at the center.
  AutoDollyOptions options;
  options.tracker.window = 0.5;
  AutoDolly dolly = make(path, options);
  dolly.reset({4.0, 1.0, 0.0});
  CHECK_FALSE(dolly.ambiguous());
  const double held = dolly.distance();
  for (int f = 0; f < 120; ++f) dolly.update({0.0, 0.0, 0.0}, 1.0 / 60.0);
  CHECK(dolly.ambiguous());
  CHECK_FALSE(dolly.jumped());
  // Every point is about as close: the windowed tracker keeps a nearby answer (within its window
  // of the start), so the dolly does not wander round the loop.
  CHECK(std::fabs(wrapped_gap(held, dolly.distance(), path.length())) <= options.tracker.window + 1e-9);
  dolly.update({-4.0, 1.0, 0.0}, 1.0 / 60.0);
  CHECK_FALSE(dolly.ambiguous());
}

TEST_CASE("auto-dolly on a step path stays at 0") {
  RawPath raw = make_path(PathKind::kStep, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, false);
  raw.times = {0.0, 1.0, 2.0};
  const BakedPath path = build(raw);
  AutoDolly dolly = make(path, AutoDollyOptions{});
  dolly.reset({2.0, 1.0, 0.0});
  CHECK(dolly.update({1.0, 1.0, 0.0}, 0.5) == 0.0);
  CHECK(dolly.velocity() == 0.0);
}

TEST_CASE("auto-dolly options and follow-track arguments are checked, naming the option") {
  const BakedPath path = line();
  auto fails = [&](const AutoDollyOptions& o, ErrorCode code, const char* where) {
    Result<AutoDolly> made = make_auto_dolly(path, o);
    REQUIRE_FALSE(made.ok());
    CHECK(made.status().code() == code);
    CHECK(made.status().location() == where);
    CHECK_FALSE(made.status().message().empty());
  };
  AutoDollyOptions o;
  o.smoothing_time = kNaN;
  fails(o, ErrorCode::kNotFinite, "smoothing_time");
  o.smoothing_time = kInf;
  fails(o, ErrorCode::kNotFinite, "smoothing_time");
  o.smoothing_time = -0.1;
  fails(o, ErrorCode::kOutOfRange, "smoothing_time");
  o = {};
  for (const double bad : {0.0, -1.0, -kInf}) {
    o.max_speed = bad;
    fails(o, ErrorCode::kOutOfRange, "max_speed");
  }
  o.max_speed = kNaN;
  fails(o, ErrorCode::kNotFinite, "max_speed");
  o = {};
  o.tracker.window = -1.0;
  fails(o, ErrorCode::kOutOfRange, "tracker/window");
  o = {};
  o.tracker.jump_margin = kNaN;
  fails(o, ErrorCode::kNotFinite, "tracker/jump_margin");
  o = {};
  o.tracker.ambiguity_tolerance = -1e-3;
  fails(o, ErrorCode::kOutOfRange, "tracker/ambiguity_tolerance");
  o = {};
  o.tracker.jump_frames = 0;
  fails(o, ErrorCode::kOutOfRange, "tracker/jump_frames");
  o = {};
  o.tracker.project.u_tolerance = 0.0;
  fails(o, ErrorCode::kOutOfRange, "tracker/project/u_tolerance");
  o = {};
  o.tracker.project.max_iterations = 0;
  fails(o, ErrorCode::kOutOfRange, "tracker/project/max_iterations");
  // Accepted edges: no smoothing, no speed cap.
  o = {};
  o.smoothing_time = 0.0;
  o.max_speed = kInf;
  CHECK(make_auto_dolly(path, o).ok());
  const BakedPath empty;
  CHECK(make_auto_dolly(empty, {}).status().location() == "path");

  const auto target = [](double t) { return on_line(10.0 + t); };
  auto bake_fails = [&](double start, double duration, double rate, ErrorCode code, const char* where) {
    Result<FollowTrack> baked = bake_follow_track(path, target, start, duration, rate, {});
    REQUIRE_FALSE(baked.ok());
    CHECK(baked.status().code() == code);
    CHECK(baked.status().location() == where);
  };
  bake_fails(kNaN, 1.0, 60.0, ErrorCode::kNotFinite, "start");
  bake_fails(0.0, kInf, 60.0, ErrorCode::kNotFinite, "duration");
  bake_fails(0.0, -1.0, 60.0, ErrorCode::kOutOfRange, "duration");
  bake_fails(0.0, 1.0, 0.0, ErrorCode::kOutOfRange, "rate_hz");
  bake_fails(0.0, 1.0, -60.0, ErrorCode::kOutOfRange, "rate_hz");
  bake_fails(0.0, 1.0, kNaN, ErrorCode::kNotFinite, "rate_hz");
  bake_fails(0.0, 1.0, kInf, ErrorCode::kNotFinite, "rate_hz");
  // One step past the sample limit, and far past it.
  bake_fails(0.0, static_cast<double>(kMaxFollowTrackSamples - 1), 1.0, ErrorCode::kLimitExceeded, "rate_hz");
  bake_fails(0.0, 3600.0, 1e6, ErrorCode::kLimitExceeded, "rate_hz");
  bake_fails(1e17, 1.0, 60.0, ErrorCode::kOutOfRange, "start");
  Result<FollowTrack> no_target = bake_follow_track(path, {}, 0.0, 1.0, 60.0, {});
  CHECK(no_target.status().location() == "target");
  Result<FollowTrack> nan_target = bake_follow_track(
      path, [](double t) { return t > 0.5 ? glm::dvec3(kNaN) : on_line(t); }, 0.0, 1.0, 60.0, {});
  REQUIRE_FALSE(nan_target.ok());
  CHECK(nan_target.status().code() == ErrorCode::kNotFinite);
  CHECK(nan_target.status().location() == "target");
  AutoDollyOptions bad;
  bad.smoothing_time = -1.0;
  CHECK(bake_follow_track(path, target, 0.0, 1.0, 60.0, bad).status().location() == "smoothing_time");
  CHECK(bake_follow_track(empty, target, 0.0, 1.0, 60.0, {}).status().location() == "path");
}

namespace {

// A target rail: a rail along its own path (speed timing; looping when closed), its position.
BakedRail target_rail(std::vector<glm::dvec3> points, bool closed, double speed) {
  RawRail rail;
  rail.name = "target";
  rail.path = "t";
  rail.timing.mode = TimingMode::kSpeed;
  rail.timing.speed = speed;
  rail.wrap = closed ? WrapMode::kLoop : WrapMode::kClamp;
  Result<BakedRail> built = build_rail(rail, make_path(PathKind::kCatmullRom, std::move(points), closed));
  REQUIRE(built.ok());
  return std::move(built).value();
}

// Checks a baked track against an AutoDolly stepped by hand, and its C1 Hermite by finite
// differences.
void check_track(const BakedPath& path, const BakedRail& rail, double start, double duration, double rate,
                 const AutoDollyOptions& options) {
  const auto target = [&rail](double t) { return rail.sample(t).transform.position; };
  Result<FollowTrack> baked = bake_follow_track(path, target, start, duration, rate, options);
  REQUIRE(baked.ok());
  const FollowTrack& track = baked.value();
  CHECK(track.start() == start);
  CHECK(track.duration() == doctest::Approx(duration).epsilon(1e-12));
  CHECK(track.closed() == path.closed());
  // The same simulation by hand: t_k = start + k / rate, dt = 1 / rate, a shorter last step.
  AutoDolly dolly = make(path, options);
  dolly.reset(target(start));
  const std::size_t n = track.sample_count();
  const double q = duration * rate;
  const bool partial = q - std::floor(q) > 1e-9 && q - std::floor(q) < 1.0 - 1e-9;
  CHECK(n == static_cast<std::size_t>(std::llround(partial ? std::floor(q) + 2.0 : q + 1.0)));
  double max_speed = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const bool last_partial = partial && k + 1 == n;
    const double t = last_partial ? start + duration : start + static_cast<double>(k) / rate;
    if (k > 0) dolly.update(target(t), last_partial ? duration - static_cast<double>(k - 1) / rate : 1.0 / rate);
    INFO("sample ", k, " t ", t);
    REQUIRE(track.sample_time(k) == t);
    CHECK(track.sample_distance(k) == dolly.unwrapped_distance());
    CHECK(track.sample_velocity(k) == dolly.velocity());
    CHECK(track.distance(t) == dolly.unwrapped_distance());
    CHECK(track.path_distance(t) == doctest::Approx(dolly.distance()).scale(path.length()).epsilon(1e-12));
    CHECK(track.speed(t) == dolly.velocity());
    max_speed = std::fmax(max_speed, std::fabs(dolly.velocity()));
  }
  // Held outside.
  CHECK(track.distance(start - 1.0) == track.sample_distance(0));
  CHECK(track.distance(start + duration + 1.0) == track.sample_distance(n - 1));
  CHECK(track.distance(kNaN) == track.sample_distance(0));
  CHECK(track.speed(start - 1.0) == 0.0);
  CHECK(track.speed(start + duration + 1.0) == 0.0);
  // C1: a central difference of distance() matches speed() inside intervals and at the samples
  // (where the two Hermite pieces meet), and speed() is continuous across each sample.
  Random rng(0x63317472);
  const double h = 1.0 / rate;
  const double delta = 1e-5 * h;
  for (int i = 0; i < 400; ++i) {
    const std::size_t k = static_cast<std::size_t>(uniform_int(rng, 1, static_cast<int>(n) - 2));
    const double t = i % 2 == 0 ? track.sample_time(k) : uniform(rng, start + delta, start + duration - delta);
    const double fd = (track.distance(t + delta) - track.distance(t - delta)) / (2.0 * delta);
    INFO("t ", t);
    CHECK(fd == doctest::Approx(track.speed(t)).epsilon(1e-5).scale(1.0 + max_speed));
    if (i % 2 == 0) {
      CHECK(track.speed(t - 1e-9 * h) == doctest::Approx(track.speed(t)).epsilon(1e-6).scale(1.0 + max_speed));
      CHECK(track.speed(t + 1e-9 * h) == doctest::Approx(track.speed(t)).epsilon(1e-6).scale(1.0 + max_speed));
    }
  }
}

}  // namespace

TEST_CASE("bake_follow_track equals stepping an AutoDolly and is C1, on an open path") {
  const BakedPath path =
      build(make_path(PathKind::kCatmullRom, {{0, 0, 0}, {6, 0, 2}, {10, 3, 2}, {14, 8, 0}, {20, 8, 1}}, false));
  // The target walks a parallel, wigglier route, past the rail's end, then holds.
  const BakedRail rail = target_rail({{-1, 2, 0}, {5, 3, 3}, {11, 5, 1}, {15, 9, 2}, {23, 10, 1}}, false, 4.0);
  AutoDollyOptions options;
  options.smoothing_time = 0.4;
  options.max_speed = 6.0;
  check_track(path, rail, 0.5, 9.31, 30.0, options);  // a shorter last step
  check_track(path, rail, -1.0, 4.0, 60.0, {});       // a whole number of steps
  Result<FollowTrack> baked =
      bake_follow_track(path, [&rail](double t) { return rail.sample(t).transform.position; }, 0.0, 12.0, 30.0, {});
  REQUIRE(baked.ok());
  CHECK(baked->distance(12.0) == doctest::Approx(path.length()).epsilon(1e-9));  // caught up at the end
  // Duration 0: one sample.
  Result<FollowTrack> still = bake_follow_track(path, [](double) { return glm::dvec3(6, 1, 2); }, 2.0, 0.0, 30.0, {});
  REQUIRE(still.ok());
  CHECK(still->sample_count() == 1);
  CHECK(still->distance(2.0) == project(path, {6, 1, 2}).distance);
  CHECK(still->speed(2.0) == 0.0);
}

TEST_CASE("bake_follow_track equals stepping an AutoDolly and is C1, on a closed path") {
  const BakedPath path = circle(12, 5.0);
  std::vector<glm::dvec3> route;
  for (int i = 0; i < 9; ++i) {
    const double a = 2.0 * kPi * i / 9.0;
    route.push_back({6.5 * std::cos(a), 6.5 * std::sin(a), 0.5 * std::sin(3.0 * a)});
  }
  const BakedRail rail = target_rail(route, true, 9.0);  // about a lap in 4.5 s
  AutoDollyOptions options;
  options.smoothing_time = 0.2;
  check_track(path, rail, 0.0, 16.05, 24.0, options);
  Result<FollowTrack> baked =
      bake_follow_track(path, [&rail](double t) { return rail.sample(t).transform.position; }, 0.0, 16.0, 24.0, options);
  REQUIRE(baked.ok());
  CHECK(baked->distance(16.0) > 3.0 * path.length());  // laps counted
  for (std::size_t k = 1; k < baked->sample_count(); ++k) CHECK(baked->sample_distance(k) >= baked->sample_distance(k - 1));
}

TEST_CASE("bake_follow_track without smoothing interpolates linearly and never overshoots a jump") {
  const BakedPath path = build(make_path(PathKind::kLinear, {{0, 0, 0}, {20, 0, 0}}, false));
  // The target jumps from x = 2 to x = 12 at t = 0.5 and back to 5 at t = 1: snapped samples.
  const auto target = [](double t) { return glm::dvec3(t < 0.5 ? 2.0 : (t < 1.0 ? 12.0 : 5.0), 1.0, 0.0); };
  AutoDollyOptions options;
  options.smoothing_time = 0.0;
  Result<FollowTrack> baked = bake_follow_track(path, target, 0.0, 2.0, 10.0, options);
  REQUIRE(baked.ok());
  const FollowTrack& track = baked.value();
  Random rng(0x6c696e);
  for (int i = 0; i < 500; ++i) {
    const double t = uniform(rng, 0.0, 2.0);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(std::floor(t * 10.0)), track.sample_count() - 2);
    const double d0 = track.sample_distance(k), d1 = track.sample_distance(k + 1);
    const double s = (t - track.sample_time(k)) / (track.sample_time(k + 1) - track.sample_time(k));
    INFO("t ", t);
    CHECK(track.distance(t) >= std::fmin(d0, d1) - 1e-12);
    CHECK(track.distance(t) <= std::fmax(d0, d1) + 1e-12);
    CHECK(track.distance(t) == doctest::Approx(d0 + (d1 - d0) * s).epsilon(1e-12).scale(20.0));
    if (t > track.sample_time(k) && t < track.sample_time(k + 1)) {
      CHECK(track.speed(t) == doctest::Approx((d1 - d0) * 10.0).epsilon(1e-9).scale(1.0));
    }
  }
  CHECK(track.distance(0.75) == doctest::Approx(12.0).epsilon(1e-12));
}
