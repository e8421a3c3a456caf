// Rail channels and timing (the rail file format): roll, scale and camera keys against an
// independent C1 Hermite, timing modes and eases against an independent cubic-bezier solver, wrap
// modes around their turning points, velocities against finite differences (Transform::to_mat4 is
// tested in tests/core).
#include <cmath>

#include "rail_helpers.hpp"

using namespace pathrail;
using namespace rails_test;

namespace {

// The keyed C1 curve of §6 written independently: slopes from the derivative of the Lagrange
// parabola through three neighbouring keys (zero at the ends of an open curve; periodic keys when
// period > 0), evaluated in Bernstein form. Holds the end values outside the keys (open).
double expected_keyed(const std::vector<std::pair<double, double>>& keys, double x, double period = 0.0) {
  std::vector<double> xs, ys;
  for (const auto& k : keys) {
    xs.push_back(k.first);
    ys.push_back(k.second);
  }
  const std::size_t n = xs.size();
  auto parabola_slope = [](double x0, double y0, double x1, double y1, double x2, double y2) {
    return y0 * (x1 - x2) / ((x0 - x1) * (x0 - x2)) + y1 * (1.0 / (x1 - x0) + 1.0 / (x1 - x2)) +
           y2 * (x1 - x0) / ((x2 - x0) * (x2 - x1));
  };
  std::vector<double> m(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (period > 0.0) {
      const double xp = i == 0 ? xs[n - 1] - period : xs[i - 1], yp = i == 0 ? ys[n - 1] : ys[i - 1];
      const double xn = i + 1 == n ? xs[0] + period : xs[i + 1], yn = i + 1 == n ? ys[0] : ys[i + 1];
      m[i] = parabola_slope(xp, yp, xs[i], ys[i], xn, yn);
    } else if (i > 0 && i + 1 < n) {
      m[i] = parabola_slope(xs[i - 1], ys[i - 1], xs[i], ys[i], xs[i + 1], ys[i + 1]);
    }
  }
  std::size_t i = 0, j = 0;
  double x0 = 0, x1 = 0;
  if (period > 0.0) {
    x = xs[0] + std::fmod(std::fmod(x - xs[0], period) + period, period);
    if (x >= xs[n - 1]) {
      i = n - 1, j = 0, x0 = xs[n - 1], x1 = xs[0] + period;
    } else {
      while (!(x >= xs[i] && x < xs[i + 1])) ++i;
      j = i + 1, x0 = xs[i], x1 = xs[j];
    }
  } else {
    if (x <= xs[0]) return ys[0];
    if (x >= xs[n - 1]) return ys[n - 1];
    while (!(x >= xs[i] && x < xs[i + 1])) ++i;
    j = i + 1, x0 = xs[i], x1 = xs[j];
  }
  const double h = x1 - x0, s = (x - x0) / h;
  const double b0 = ys[i], b1 = ys[i] + h * m[i] / 3.0, b2 = ys[j] - h * m[j] / 3.0, b3 = ys[j];
  const double v = 1.0 - s;
  return v * v * v * b0 + 3 * v * v * s * b1 + 3 * v * s * s * b2 + s * s * s * b3;
}

// CSS cubic-bezier(x1, y1, x2, y2) at x by plain bisection on the curve parameter (independent of
// the library's Newton solver).
double css_bezier_bisection(double x1, double y1, double x2, double y2, double x) {
  auto coord = [](double a, double b, double t) {
    const double v = 1.0 - t;
    return 3 * a * v * v * t + 3 * b * v * t * t + t * t * t;
  };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (coord(x1, x2, mid) < x) lo = mid;
    else hi = mid;
  }
  return coord(y1, y2, 0.5 * (lo + hi));
}

RawPath z_line(double length = 10.0) { return linear_path({{0, 0, 0}, {0, 0, -length}}); }

}  // namespace

TEST_SUITE("RailChannels") {
  TEST_CASE("roll keys: the C1 Hermite of the formula, about the forward axis") {
    RawRail r = speed_rail();
    r.roll = {{0.0, 0.1}, {2.0, 0.5}, {5.0, -0.3}, {9.0, 1.0}};
    const BakedRail rail = make_rail(r, z_line());
    for (double d : {0.0, 0.5, 1.0, 2.0, 3.1, 4.9, 5.0, 6.5, 8.0, 9.0, 9.5, 10.0}) {
      CAPTURE(d);
      const double roll = expected_keyed(r.roll, d);
      const RailSample s = rail.sample(d, SampleFields::kVelocities);
      // Right-handed about the forward direction (0, 0, -1): up (0, 1, 0) goes to (sin r, cos r, 0).
      CHECK_VEC3_NEAR(world_up(s, ForwardAxis::kNegZ), glm::dvec3(std::sin(roll), std::cos(roll), 0.0), 1e-12);
      CHECK_VEC3_NEAR(world_forward(s, ForwardAxis::kNegZ), glm::dvec3(0, 0, -1), 1e-14);
    }
    // Keys are hit exactly, and the slope is continuous at the interior keys.
    for (const auto& k : r.roll) {
      const glm::dvec3 up = world_up(rail.sample(k.first, SampleFields::kVelocities), ForwardAxis::kNegZ);
      CHECK(std::fabs(std::atan2(up.x, up.y) - k.second) <= 1e-14);
    }
    auto roll_at = [&](double d) {
      const glm::dvec3 up = world_up(rail.sample(d, SampleFields::kVelocities), ForwardAxis::kNegZ);
      return std::atan2(up.x, up.y);
    };
    for (double x : {2.0, 5.0}) {
      const double e = 1e-4, h = 1e-6;
      const double left = (roll_at(x - e + h) - roll_at(x - e - h)) / (2 * h);
      const double right = (roll_at(x + e + h) - roll_at(x + e - h)) / (2 * h);
      CHECK(std::fabs(left - right) <= 1e-3);
    }
    // Zero slope at the first and last keys.
    CHECK(std::fabs(roll_at(1e-6) - 0.1) <= 1e-10);
    CHECK(std::fabs(roll_at(9.0 - 1e-6) - 1.0) <= 1e-10);
  }

  TEST_CASE("roll on a closed path is periodic, and applies with every forward axis") {
    const RawPath raw = vertical_loop_path();
    const double L = bake(raw).length();
    RawRail r = speed_rail();
    r.roll = {{0.0, 0.0}, {L / 3, 1.0}, {2 * L / 3, -0.5}};
    for (ForwardAxis axis : kAllAxes) {
      r.orientation.forward = axis;
      const BakedRail rolled = make_rail(r, raw);
      RawRail plain_raw = r;
      plain_raw.roll.clear();
      const BakedRail plain = make_rail(plain_raw, raw);
      for (double d : {0.0, 0.3 * L, L / 3, 0.5 * L, 0.8 * L, 0.95 * L, L - 1e-9, L}) {
        CAPTURE(d);
        const double roll = expected_keyed(r.roll, d, L);
        const RailSample a = plain.sample(d, SampleFields::kVelocities), b = rolled.sample(d, SampleFields::kVelocities);
        const glm::dvec3 f = world_forward(a, axis);
        CHECK_VEC3_NEAR(world_forward(b, axis), f, 1e-12);
        CHECK_VEC3_NEAR(world_up(b, axis), rodrigues(world_up(a, axis), f, roll), 1e-9);
      }
    }
  }

  TEST_CASE("scale and camera yfov keys, and their defaults") {
    RawRail r = speed_rail();
    r.scale = {{0.0, {1, 1, 1}}, {4.0, {2, 1, 0.5}}, {10.0, {1, 3, 1}}};
    r.has_camera = true;
    r.camera.yfov_keys = {{1.0, 0.5}, {6.0, 1.2}, {8.0, 0.9}};
    r.camera.znear = 0.5;
    r.camera.zfar = 50.0;
    const BakedRail rail = make_rail(r, z_line());
    CHECK(rail.has_camera());
    for (double d : {0.0, 0.7, 1.0, 2.5, 4.0, 5.5, 6.0, 7.0, 8.0, 9.9, 10.0}) {
      CAPTURE(d);
      const RailSample s = rail.sample(d, SampleFields::kVelocities);
      for (int c = 0; c < 3; ++c) {
        std::vector<std::pair<double, double>> component;
        for (const auto& k : r.scale) component.push_back({k.first, k.second[c]});
        CHECK(std::fabs(s.transform.scale[c] - expected_keyed(component, d)) <= 1e-12);
      }
      CHECK(std::fabs(s.yfov - expected_keyed(r.camera.yfov_keys, d)) <= 1e-12);
      CHECK(s.znear == 0.5);
      CHECK(s.zfar == 50.0);
    }
    // Defaults: scale 1, yfov 0.8, znear 0.1, zfar 1000.
    RawRail plain = speed_rail();
    plain.has_camera = true;
    const RailSample s = make_rail(plain, z_line()).sample(3.0, SampleFields::kVelocities);
    CHECK(s.transform.scale == glm::dvec3(1.0));
    CHECK(s.yfov == 0.8);
    CHECK(s.znear == 0.1);
    CHECK(s.zfar == 1000.0);
    CHECK_FALSE(make_rail(speed_rail(), z_line()).has_camera());
  }

  TEST_CASE("speed timing, start offset and the wrap modes around their turning points") {
    // Length 10 at speed 2.5: T = 4.
    struct Row {
      double t, clamp, loop, ping, ping_direction;
    };
    const Row rows[] = {
        {-4.25, 0, 3.75, 3.75, 1}, {-1.0, 0, 3.0, 1.0, -1}, {-0.25, 0, 3.75, 0.25, -1}, {0.0, 0, 0, 0, 1},
        {1.0, 1, 1, 1, 1},          {4.0, 4, 0, 4, 1},        {4.25, 4, 0.25, 3.75, -1}, {8.0, 4, 0, 0, 1},
        {9.5, 4, 1.5, 1.5, 1},
    };
    for (double start : {0.0, 2.0}) {
      RawRail r = speed_rail();
      r.timing.speed = 2.5;
      r.timing.start = start;
      const BakedRail clamp = make_rail(r, z_line());
      r.wrap = WrapMode::kLoop;
      const BakedRail loop = make_rail(r, z_line());
      r.wrap = WrapMode::kPingPong;
      const BakedRail ping = make_rail(r, z_line());
      CHECK(clamp.duration() == 4.0);
      CHECK(clamp.start_time() == start);
      for (const Row& row : rows) {
        const double t = row.t + start;
        CAPTURE(t);
        double direction = 0.0;
        CHECK(clamp.wrap_time(t) == doctest::Approx(row.clamp).epsilon(1e-15));
        CHECK(loop.wrap_time(t) == doctest::Approx(row.loop).epsilon(1e-15));
        CHECK(ping.wrap_time(t, &direction) == doctest::Approx(row.ping).epsilon(1e-15));
        CHECK(direction == row.ping_direction);
        const RailSample c = clamp.sample(t, SampleFields::kVelocities), l = loop.sample(t, SampleFields::kVelocities), p = ping.sample(t, SampleFields::kVelocities);
        CHECK(std::fabs(c.distance - 2.5 * row.clamp) <= 1e-12);
        CHECK(std::fabs(l.distance - 2.5 * row.loop) <= 1e-12);
        CHECK(std::fabs(p.distance - 2.5 * row.ping) <= 1e-12);
        CHECK_VEC3_NEAR(c.transform.position, glm::dvec3(0, 0, -2.5 * row.clamp), 1e-9);
        CHECK_VEC3_NEAR(l.transform.position, glm::dvec3(0, 0, -2.5 * row.loop), 1e-9);
        CHECK_VEC3_NEAR(p.transform.position, glm::dvec3(0, 0, -2.5 * row.ping), 1e-9);
        // Velocity: zero while clamped outside the motion, signed by direction on the way back.
        const bool inside = row.t >= 0.0 && row.t <= 4.0;
        CHECK_VEC3_NEAR(c.velocity, inside ? glm::dvec3(0, 0, -2.5) : glm::dvec3(0.0), 1e-12);
        CHECK_VEC3_NEAR(l.velocity, glm::dvec3(0, 0, -2.5), 1e-12);
        CHECK_VEC3_NEAR(p.velocity, glm::dvec3(0, 0, -2.5 * row.ping_direction), 1e-12);
      }
    }
  }

  TEST_CASE("duration timing with every ease against an independent cubic-bezier solver") {
    struct Case {
      const char* name;
      double b[4];
    };
    const Case named[] = {{"ease-in", {0.42, 0, 1, 1}}, {"ease-out", {0, 0, 0.58, 1}}, {"ease-in-out", {0.42, 0, 0.58, 1}}};
    const double T = 3.0;
    const BakedPath line = bake(z_line());
    const double L = line.length();
    auto rail_with = [&](const Ease& ease) {
      RawRail r = speed_rail();
      r.timing.mode = TimingMode::kDuration;
      r.timing.duration = T;
      r.timing.ease = ease;
      return make_rail(r, z_line());
    };
    const double xs[] = {0.0, 1e-9, 0.05, 0.2, 1.0 / 3.0, 0.5, 0.61, 0.9, 0.999, 1.0};
    {
      const BakedRail linear = rail_with(Ease{});
      Ease smooth;
      REQUIRE(parse_ease_name("smoothstep", &smooth));
      const BakedRail smoothstep = rail_with(smooth);
      for (double x : xs) {
        CHECK(std::fabs(linear.sample(x * T, SampleFields::kVelocities).distance - L * x) <= 1e-12);
        CHECK(std::fabs(smoothstep.sample(x * T, SampleFields::kVelocities).distance - L * (3 * x * x - 2 * x * x * x)) <= 1e-12);
      }
    }
    for (const Case& c : named) {
      INFO("ease ", std::string(c.name));
      Ease ease;
      REQUIRE(parse_ease_name(c.name, &ease));
      CHECK(ease.bezier[0] == c.b[0]);
      CHECK(ease.bezier[1] == c.b[1]);
      CHECK(ease.bezier[2] == c.b[2]);
      CHECK(ease.bezier[3] == c.b[3]);
      const BakedRail rail = rail_with(ease);
      for (double x : xs) {
        CAPTURE(x);
        CHECK(std::fabs(rail.sample(x * T, SampleFields::kVelocities).distance - L * css_bezier_bisection(c.b[0], c.b[1], c.b[2], c.b[3], x)) <= 1e-12);
      }
      // Velocity vs a finite difference of distance, including the one-sided ends.
      for (double x : {0.0, 0.3, 0.7, 1.0}) {
        CAPTURE(x);
        // One-sided at the ends, where x(t) is flat and the difference needs a tiny step.
        const double h = (x == 0.0 || x == 1.0) ? 1e-10 : 1e-6;
        const double a = x == 0.0 ? 0.0 : x - h, b = x == 1.0 ? 1.0 : x + h;
        const double expected = L * (css_bezier_bisection(c.b[0], c.b[1], c.b[2], c.b[3], b) -
                                     css_bezier_bisection(c.b[0], c.b[1], c.b[2], c.b[3], a)) /
                                ((b - a) * T);
        CHECK(std::fabs(-rail.sample(x * T, SampleFields::kVelocities).velocity.z - expected) <= 1e-4 * (1.0 + expected));
      }
    }
    // A custom cubic-bezier.
    Ease custom;
    custom.kind = Ease::Kind::kCubicBezier;
    custom.bezier = {0.3, 0.9, 0.2, 0.4};
    custom.name.clear();
    const BakedRail rail = rail_with(custom);
    for (double x : xs) CHECK(std::fabs(rail.sample(x * T, SampleFields::kVelocities).distance - L * css_bezier_bisection(0.3, 0.9, 0.2, 0.4, x)) <= 1e-12);
  }

  TEST_CASE("distance-keys timing: monotone, through its keys, never past its neighbours") {
    RawRail r = speed_rail();
    r.timing.mode = TimingMode::kDistanceKeys;
    r.timing.distance_keys = {{0.5, 0.0}, {1.5, 2.0}, {2.5, 2.0}, {3.5, 8.0}, {4.5, 10.0}};
    const BakedRail rail = make_rail(r, z_line());
    CHECK(rail.duration() == 4.0);
    CHECK(rail.start_time() == 0.5);
    for (const auto& k : r.timing.distance_keys) CHECK(rail.sample(k.first, SampleFields::kVelocities).distance == k.second);
    CHECK(rail.sample(0.0, SampleFields::kVelocities).distance == 0.0);
    CHECK(rail.sample(9.0, SampleFields::kVelocities).distance == 10.0);
    double previous = 0.0;
    const auto& keys = r.timing.distance_keys;
    for (int k = 0; k <= 4000; ++k) {
      const double t = 0.5 + 4.0 * k / 4000;
      const RailSample s = rail.sample(t, SampleFields::kVelocities);
      CHECK(s.distance >= previous);
      previous = s.distance;
      for (std::size_t i = 0; i + 1 < keys.size(); ++i)
        if (t >= keys[i].first && t <= keys[i + 1].first) {
          CHECK(s.distance >= keys[i].second);
          CHECK(s.distance <= keys[i + 1].second);
        }
      // The flat stretch holds still.
      if (t >= 1.5 && t <= 2.5) CHECK(s.distance == 2.0);
      // Velocity vs a finite difference of the distance.
      if (k > 0 && k < 4000) {
        const double h = 1e-6;
        const double fd = (rail.sample(t + h, SampleFields::kVelocities).distance - rail.sample(t - h, SampleFields::kVelocities).distance) / (2 * h);
        CHECK(std::fabs(-s.velocity.z - fd) <= 1e-4 * (1.0 + fd));
      }
    }
  }

  TEST_CASE("keys timing on a timed path: time on a key gives the key's point") {
    RawPath raw;
    raw.name = "path";
    raw.kind = PathKind::kCatmullRom;
    raw.points = {{0, 0, 0}, {4, 0, 1}, {8, 2, 1}, {12, 2, 0}};
    raw.times = {0.0, 1.5, 3.0, 4.0};
    for (double start : {0.0, 1.0}) {
      RawRail r;
      r.name = "rail";
      r.path = "path";
      r.timing.start = start;
      r.has_camera = true;
      const BakedRail rail = make_rail(r, raw);
      CHECK(rail.duration() == 4.0);
      for (std::size_t i = 0; i < raw.points.size(); ++i) {
        const RailSample s = rail.sample(raw.times[i] + start, SampleFields::kVelocities);
        CHECK_VEC3_NEAR(s.transform.position, raw.points[i], 1e-12);
      }
      // Velocity vs a finite difference of positions (C1 in time: the times are the knots).
      for (int k = 0; k < 13; ++k) {
        const double t = 0.1 + 0.3 * k;
        const double h = 1e-6;
        const glm::dvec3 fd = (rail.sample(t + start + h, SampleFields::kVelocities).transform.position - rail.sample(t + start - h, SampleFields::kVelocities).transform.position) / (2 * h);
        CHECK_VEC3_NEAR(rail.sample(t + start, SampleFields::kVelocities).velocity, fd, 1e-5 * (1 + len3(fd)));
      }
    }
  }

  TEST_CASE("orientation depends on position only: ping-pong at t and 2T - t") {
    for (OrientationMode mode : {OrientationMode::kRmf, OrientationMode::kTangent, OrientationMode::kLookAt}) {
      RawRail r = speed_rail(mode);
      r.wrap = WrapMode::kPingPong;
      r.orientation.has_target = true;
      r.orientation.target = {1, 8, 2};
      r.roll = {{0.0, 0.0}, {10.0, 0.7}};
      const BakedRail rail = make_rail(r, helix_path());
      const double T = rail.duration();
      // Not at a knot (0.5 T is one): the helix's curvature jumps there, and so does the angular
      // velocity, and 2T - t can round to the other side of it.
      for (double t : {0.3, 1.7, 10.0, 0.5 * T + 0.013, T - 0.01}) {
        const RailSample a = rail.sample(t, SampleFields::kVelocities), b = rail.sample(2 * T - t, SampleFields::kVelocities);
        CHECK(quat_distance(a.transform.rotation, b.transform.rotation) <= 1e-12);
        CHECK_VEC3_NEAR(a.transform.position, b.transform.position, 1e-12);
        CHECK_VEC3_NEAR(a.velocity, -b.velocity, 1e-9);
        CHECK_VEC3_NEAR(a.angular_velocity, -b.angular_velocity, 1e-6);
      }
    }
  }

  TEST_CASE("velocity and angular velocity against finite differences") {
    const double h = 1e-5;
    auto check_rail = [&](const auto& sample_at, double t0, double t1) {
      double worst_v = 0.0, worst_w = 0.0;
      for (int k = 0; k <= 50; ++k) {
        const double t = t0 + (t1 - t0) * k / 50;
        const RailSample s = sample_at(t), a = sample_at(t - h), b = sample_at(t + h);
        const glm::dvec3 v = (b.transform.position - a.transform.position) / (2 * h);
        const glm::dvec3 w = angular_velocity(a.transform.rotation, b.transform.rotation, 2 * h);
        worst_v = std::fmax(worst_v, len3(s.velocity - v) / (1.0 + len3(v)));
        // Where the rate jumps (a knot of a path that is only C1 there: the helix's curvature
        // jumps by 1e-3) the central difference averages the two sides: not a reference there.
        const glm::dvec3 w_before = angular_velocity(a.transform.rotation, s.transform.rotation, h);
        const glm::dvec3 w_after = angular_velocity(s.transform.rotation, b.transform.rotation, h);
        if (len3(w_after - w_before) > 1e-4 * (1.0 + len3(w))) continue;
        worst_w = std::fmax(worst_w, len3(s.angular_velocity - w) / (1.0 + len3(w)));
      }
      return std::make_pair(worst_v, worst_w);
    };
    for (OrientationMode mode : {OrientationMode::kRmf, OrientationMode::kTangent, OrientationMode::kLookAt}) {
      RawRail r = speed_rail(mode);
      r.timing.speed = 1.7;
      r.wrap = WrapMode::kLoop;
      r.orientation.has_target = true;
      r.orientation.target = {1, 8, 2};
      r.roll = {{0.0, 0.0}, {10.0, 0.7}, {30.0, -0.4}};
      const BakedRail rail = make_rail(r, helix_path());
      const auto worst = check_rail([&](double t) { return rail.sample(t, SampleFields::kVelocities); }, 0.01, rail.duration() - 0.01);
      INFO("mode ", std::string(orientation_mode_name(mode)));
      MESSAGE(std::string(orientation_mode_name(mode)), ": worst relative velocity error ", worst.first, ", angular ", worst.second);
      CHECK(worst.first <= 1e-6);
      CHECK(worst.second <= 1e-4);
    }
    {
      // A look-at rail whose target moves: the angular velocity includes the target's motion.
      std::vector<RawPath> paths = {helix_path(), linear_path({{-5, 2, 0}, {5, 2, -10}})};
      paths[1].name = "line";
      std::vector<RawRail> rails = {speed_rail(OrientationMode::kLookAt), speed_rail()};
      rails[0].orientation.target_rail = "subject";
      rails[1].name = "subject";
      rails[1].path = "line";
      rails[1].timing.speed = 2.0;
      Result<RailSet> set = build_rail_set(paths, rails);
      REQUIRE(set.ok());
      const auto worst = check_rail([&](double t) { return set->sample(0, t, nullptr, SampleFields::kVelocities); }, 0.01, 7.0);
      MESSAGE("look-at target rail: worst relative velocity error ", worst.first, ", angular ", worst.second);
      CHECK(worst.first <= 1e-6);
      CHECK(worst.second <= 1e-4);
    }
    {
      // Keys timing with cubic rotation keys.
      RawRail r;
      r.name = "rail";
      r.path = "path";
      r.orientation.mode = OrientationMode::kKeys;
      r.orientation.interpolation = RotationInterpolation::kCubic;
      r.orientation.rotations = {glm::dquat(1, 0, 0, 0), glm::angleAxis(0.8, unit3({1, 1, 0})),
                                 glm::angleAxis(-1.0, glm::dvec3(1, 0, 0))};
      RawPath smooth = linear_path({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}});
      smooth.kind = PathKind::kCatmullRom;  // uniform: C1 in the global parameter, so the velocity is continuous
      smooth.alpha = 0.0;
      smooth.alpha_given = true;
      const BakedRail rail = make_rail(r, smooth);
      const auto worst = check_rail([&](double t) { return rail.sample(t, SampleFields::kVelocities); }, 0.01, 1.99);
      CHECK(worst.first <= 1e-6);
      CHECK(worst.second <= 1e-4);
    }
    {
      // At a wrap seam the angular velocity is one-sided, from the side the sample is on: a loop on an
      // open path at exactly T (the start again), a clamp rail at its start, ping-pong at T.
      RawRail r = speed_rail();
      r.wrap = WrapMode::kLoop;
      const BakedRail loop = make_rail(r, helix_path());
      const double T = loop.duration();
      const double e = 1e-6;
      const glm::dvec3 after_start = angular_velocity(loop.sample(T, SampleFields::kVelocities).transform.rotation, loop.sample(T + e, SampleFields::kVelocities).transform.rotation, e);
      CHECK(len3(after_start) > 0.05);
      CHECK_VEC3_NEAR(loop.sample(T, SampleFields::kVelocities).angular_velocity, after_start, 1e-4);
      CHECK_VEC3_NEAR(loop.sample(0.0, SampleFields::kVelocities).angular_velocity, after_start, 1e-4);
      r.wrap = WrapMode::kClamp;
      const BakedRail clamp = make_rail(r, helix_path());
      CHECK_VEC3_NEAR(clamp.sample(0.0, SampleFields::kVelocities).angular_velocity, after_start, 1e-4);
      CHECK_VEC3_NEAR(clamp.sample(-1.0, SampleFields::kVelocities).angular_velocity, glm::dvec3(0.0), 0.0);
      CHECK_VEC3_NEAR(clamp.sample(T + 1.0, SampleFields::kVelocities).angular_velocity, glm::dvec3(0.0), 0.0);
      r.wrap = WrapMode::kPingPong;
      const BakedRail ping = make_rail(r, helix_path());
      const glm::dvec3 before_end = angular_velocity(ping.sample(T - e, SampleFields::kVelocities).transform.rotation, ping.sample(T, SampleFields::kVelocities).transform.rotation, e);
      CHECK_VEC3_NEAR(ping.sample(T, SampleFields::kVelocities).angular_velocity, before_end, 1e-4);
      CHECK_VEC3_NEAR(ping.sample(T + 1e-3, SampleFields::kVelocities).angular_velocity, -before_end, 1e-3);
    }
  }
}
