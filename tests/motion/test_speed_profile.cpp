// Trapezoidal speed profiles: never exceed their limits (checked by sampling, with finite
// differences independent of speed()/acceleration()), are monotone and continuous, and reach the
// end exactly at the duration they report.
#include <cmath>

#include "pathrail/motion/speed_profile.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::uniform;

TEST_CASE("trapezoid profiles respect their limits and reach the end") {
  Random rng(0x73706565);
  const int count = pathrail_test::property_count(200);
  int triangles = 0;
  for (int c = 0; c < count; ++c) {
    const double L = c % 10 == 0 ? 0.0 : std::exp(uniform(rng, std::log(1e-3), std::log(1e4)));
    const double v = std::exp(uniform(rng, std::log(0.1), std::log(100.0)));
    const double a = std::exp(uniform(rng, std::log(0.1), std::log(100.0)));
    Result<TrapezoidProfile> built = make_trapezoid(L, v, a);
    REQUIRE(built.ok());
    const TrapezoidProfile& p = built.value();
    INFO("case ", c, " L ", L, " v ", v, " a ", a);
    const double T = p.duration();
    REQUIRE(std::isfinite(T));
    CHECK(p.distance(0.0) == 0.0);
    CHECK(p.distance(-1.0) == 0.0);
    CHECK(p.distance(T) == L);
    CHECK(p.distance(T + 1.0) == L);
    CHECK(p.peak_speed() <= v);
    if (p.peak_speed() < v) ++triangles;
    // Minimum-time check: the duration is the known closed form.
    const double expect = L >= v * v / a ? L / v + v / a : 2.0 * std::sqrt(L / a);
    CHECK(T == doctest::Approx(expect).epsilon(1e-12));
    if (!(T > 0.0)) continue;
    const int n = 2000;
    const double h = T / n;
    double prev = 0.0, prev_speed = 0.0;
    for (int k = 1; k <= n; ++k) {
      const double t = k * h;
      const double d = p.distance(t);
      CHECK(d >= prev);                                  // monotone
      CHECK((d - prev) / h <= v * (1.0 + 1e-9));          // mean speed over the step within v_max
      CHECK(p.speed(t) <= v * (1.0 + 1e-12));
      CHECK(std::fabs(p.acceleration(t)) <= a);
      const double mean_speed = (d - prev) / h;
      CHECK(std::fabs(mean_speed - prev_speed) <= a * h * (1.0 + 1e-6) + 1e-9 * v);  // |dv| <= a dt
      prev_speed = mean_speed;
      prev = d;
    }
    CHECK(prev == L);
    // Continuity: tiny time steps give tiny distance steps everywhere, phase boundaries included.
    for (double t : {p.ramp_time(), T - p.ramp_time(), 0.5 * T}) {
      CHECK(std::fabs(p.distance(t + 1e-9 * T) - p.distance(t - 1e-9 * T)) <= 2e-9 * T * v * (1.0 + 1e-6) + 1e-12 * L);
    }
  }
  MESSAGE("trapezoid cases ", count, ", of which triangles (v_max not reached) ", triangles);
  CHECK(triangles > 0);
}

TEST_CASE("make_trapezoid rejects bad limits") {
  CHECK(make_trapezoid(-1.0, 1.0, 1.0).status().code() == ErrorCode::kOutOfRange);
  CHECK(make_trapezoid(1.0, 0.0, 1.0).status().location() == "max_speed");
  CHECK(make_trapezoid(1.0, 1.0, -2.0).status().location() == "max_acceleration");
  CHECK(make_trapezoid(NAN, 1.0, 1.0).status().code() == ErrorCode::kNotFinite);
  CHECK(make_trapezoid(1.0, INFINITY, 1.0).status().code() == ErrorCode::kNotFinite);
  const TrapezoidProfile p = make_trapezoid(10.0, 2.0, 1.0).value();  // ramps 2 s / 2 m, cruise 3 s
  CHECK(p.duration() == doctest::Approx(7.0));
  CHECK(p.distance(1.0) == doctest::Approx(0.5));
  CHECK(p.distance(3.5) == doctest::Approx(5.0));
  CHECK(p.distance(6.0) == doctest::Approx(9.5));
  CHECK(p.speed(3.0) == 2.0);
  CHECK(p.acceleration(6.5) == -1.0);
}
