// No NaN from accepted input (docs/bad-input.md, "No NaN from accepted input"): finite numbers that
// overflow in a difference, a product or a quotient (t1 - t0, L / T, an ease's cubic) are refused
// where the overflow would start, or give a defined, finite result. Then the property over seeded
// random rails with extreme but accepted numbers: every sampled column finite, every quaternion
// non-zero.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "pathrail/rail/rail_builder.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

RawPath line(double length = 10.0) {
  RawPath p;
  p.name = "p";
  p.kind = PathKind::kLinear;
  p.points = {{0, 0, 0}, {length, 0, 0}};
  return p;
}

RawRail rail_on_p() {
  RawRail r;
  r.name = "r";
  r.path = "p";
  return r;
}

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every column `sample --velocity` prints is finite and the rotation is not the zero quaternion.
bool sample_is_finite(const RailSample& s) {
  const glm::dquat& q = s.transform.rotation;
  const bool quat_ok = std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w) &&
                       (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w) > 0.5;
  return std::isfinite(s.time) && std::isfinite(s.distance) && finite3(s.transform.position) && quat_ok &&
         finite3(s.transform.scale) && std::isfinite(s.yfov) && finite3(s.velocity) && finite3(s.angular_velocity);
}

void check_rail_samples(const BakedRail& rail, const std::vector<double>& times) {
  RailCursor cursor;
  for (double t : times) {
    const RailSample s = rail.sample(t, SampleFields::kVelocities, &cursor);
    INFO("t = " << t << ": distance " << s.distance << ", v " << s.velocity.x << "," << s.velocity.y << ","
                << s.velocity.z << ", w " << s.angular_velocity.x);
    CHECK(sample_is_finite(s));
  }
}

std::vector<double> times_over(const BakedRail& rail) {
  const double t0 = rail.start_time(), d = rail.duration();
  return {t0 - 1.0, t0, t0 + 0.25 * d, t0 + 0.5 * d, t0 + d, t0 + 2.0 * d + 1.0, 0.0, 1e300, -1e300};
}

}  // namespace

TEST_CASE("overflow: a denormal duration is refused at timing/duration, not sampled as inf and NaN") {
  RawRail r = rail_on_p();
  r.timing.mode = TimingMode::kDuration;
  r.timing.duration = 5e-324;
  Result<BakedRail> built = build_rail(r, line());
  REQUIRE_FALSE(built.ok());
  CHECK(built.status().code() == ErrorCode::kOutOfRange);
  CHECK(built.status().location() == "timing/duration");
  CHECK(built.status().message().find("too short for the path's length 10") != std::string::npos);
  // The shortest duration accepted samples finite.
  r.timing.duration = 10.0 * 1e6 / 1.7e308;
  Result<BakedRail> ok = build_rail(r, line());
  INFO(ok.status().to_string());
  REQUIRE(ok.ok());
  check_rail_samples(ok.value(), times_over(ok.value()));
}

TEST_CASE("overflow: a speed whose duration overflows is refused at timing/speed") {
  RawRail r = rail_on_p();
  r.timing.mode = TimingMode::kSpeed;
  r.timing.speed = 1e-320;
  Result<BakedRail> built = build_rail(r, line());
  REQUIRE_FALSE(built.ok());
  CHECK(built.status().location() == "timing/speed");
  r.timing.speed = 1e-300;  // a duration of 1e301 s: a double
  Result<BakedRail> ok = build_rail(r, line());
  REQUIRE(ok.ok());
  check_rail_samples(ok.value(), times_over(ok.value()));
}

TEST_CASE("overflow: ease y values beyond 1e6 are refused; a vertical ease has a finite, capped slope") {
  RawRail r = rail_on_p();
  r.timing.mode = TimingMode::kDuration;
  r.timing.duration = 2.0;
  r.timing.ease.kind = Ease::Kind::kCubicBezier;
  r.timing.ease.bezier = {0.0, 1e308, 1.0, -1e308};
  Result<BakedRail> built = build_rail(r, line());
  REQUIRE_FALSE(built.ok());
  CHECK(built.status().location() == "timing/ease/1");
  r.timing.ease.bezier = {0.0, 1e6, 1.0, -1e6};  // at the limit
  Result<BakedRail> at = build_rail(r, line());
  REQUIRE(at.ok());
  check_rail_samples(at.value(), times_over(at.value()));
  r.timing.ease.bezier = {0.0, 1.0, 1.0, 0.0};  // vertical at both ends: infinite slopes before
  Result<BakedRail> vertical = build_rail(r, line());
  REQUIRE(vertical.ok());
  const RailSample s = vertical->sample(0.0, SampleFields::kVelocities);
  CHECK(sample_is_finite(s));
  CHECK(s.velocity.x == doctest::Approx(10.0 / 2.0 * 1e6));  // L / T x kMaxEaseSlope
  r.timing.ease.bezier = {1.0, 0.0, 0.0, 1.0};  // vertical in the middle
  Result<BakedRail> middle = build_rail(r, line());
  REQUIRE(middle.ok());
  check_rail_samples(middle.value(), {0.0, 0.5, 1.0, 1.5, 2.0});
}

TEST_CASE("overflow: distance keys spanning -1e308..1e308, or rising too fast, are refused at the key") {
  RawRail r = rail_on_p();
  r.timing.mode = TimingMode::kDistanceKeys;
  r.timing.distance_keys = {{-1e308, 0.0}, {1e308, 10.0}};
  Status s = r.validate();
  CHECK(s.code() == ErrorCode::kOutOfRange);
  CHECK(s.location() == "timing/keys/1/0");
  r.timing.distance_keys = {{0.0, 0.0}, {5e-324, 10.0}};
  s = r.validate();
  CHECK(s.location() == "timing/keys/1/0");
  CHECK(s.message().find("rises too fast") != std::string::npos);
  r.timing.distance_keys = {{-1e307, 0.0}, {1e307, 10.0}};  // a span of 2e307 s is a double
  Result<BakedRail> ok = build_rail(r, line());
  REQUIRE(ok.ok());
  check_rail_samples(ok.value(), times_over(ok.value()));
}

TEST_CASE("overflow: path times spanning more than a double are refused at the last time") {
  RawPath p = line();
  p.times = {-1e308, 1e308};
  const Status s = p.validate();
  CHECK(s.code() == ErrorCode::kOutOfRange);
  CHECK(s.location() == "times/1");
}

TEST_CASE("overflow property: seeded random rails with extreme but accepted numbers sample finite") {
  std::mt19937_64 rng(20240611);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto log_uniform = [&](double lo_exp, double hi_exp) { return std::pow(10.0, lo_exp + (hi_exp - lo_exp) * unit()); };
  int built = 0;
  for (int trial = 0; trial < 400; ++trial) {
    RawPath p;
    p.name = "p";
    p.kind = trial % 2 ? PathKind::kCatmullRom : PathKind::kLinear;
    p.alpha = 0.0;
    const double scale = log_uniform(-100, 100);
    const int n = 2 + static_cast<int>(rng() % 5);
    for (int i = 0; i < n; ++i) p.points.push_back({scale * (unit() - 0.5), scale * (unit() - 0.5), scale * (unit() - 0.5)});
    RawRail r = rail_on_p();
    switch (rng() % 3) {
      case 0:
        r.timing.mode = TimingMode::kSpeed;
        r.timing.speed = log_uniform(-300, 300);
        break;
      case 1:
        r.timing.mode = TimingMode::kDuration;
        r.timing.duration = log_uniform(-320, 300);
        if (rng() % 2) {
          r.timing.ease.kind = Ease::Kind::kCubicBezier;
          r.timing.ease.bezier = {unit(), (unit() - 0.5) * log_uniform(0, 7), unit(), (unit() - 0.5) * log_uniform(0, 7)};
        }
        break;
      default: {
        r.timing.mode = TimingMode::kDistanceKeys;
        const double t0 = (unit() - 0.5) * log_uniform(0, 308);
        const double dt = log_uniform(-320, 308);
        r.timing.distance_keys = {{t0, 0.0}, {t0 + dt, 0.0}};
        break;
      }
    }
    r.wrap = static_cast<WrapMode>(rng() % 3);
    Result<BakedRail> rail = build_rail(r, p);
    if (!rail) continue;  // refused: fine, as long as it says where
    ++built;
    INFO("trial " << trial);
    check_rail_samples(rail.value(), times_over(rail.value()));
  }
  CHECK(built > 100);
}
