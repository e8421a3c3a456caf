// Jerk-limited (S-curve) profiles: the duration against the closed forms of each case (written
// from the phase lengths, independently of the library's solution), the limits checked by finite
// differences of distance() alone (speed, acceleration and jerk), monotone, continuous, and the end
// reached exactly at the reported duration.
#include <cmath>

#include "pathrail/motion/speed_profile.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::uniform;

namespace {

// Minimum rest-to-rest time over L with limits v, a, j, case by case.
double expected_duration(double L, double v, double a, double j) {
  if (L == 0.0) return 0.0;
  const bool reaches_a_on_way_to_v = v >= a * a / j;
  // The distance of a full speed-up plus slow-down to and from v.
  const double full = reaches_a_on_way_to_v ? v * (v / a + a / j) : 2.0 * v * std::sqrt(v / j);
  if (L >= full) return reaches_a_on_way_to_v ? L / v + v / a + a / j : L / v + 2.0 * std::sqrt(v / j);
  // No cruise. Pure jerk (never reaching a) covers at most 2 a^3 / j^2: T = (32 L / j)^(1/3).
  if (L <= 2.0 * a * a * a / (j * j)) return std::cbrt(32.0 * L / j);
  // Reaching a: peak v_p with v_p^2 / a + v_p a / j = L, T = 2 v_p / a + 2 a / j.
  return a / j + std::sqrt(a * a / (j * j) + 4.0 * L / a);
}

}  // namespace

TEST_CASE("S-curve profiles respect speed, acceleration and jerk limits and reach the end") {
  Random rng(0x73637276);
  const int count = pathrail_test::property_count(200);
  int cruising = 0, short_of_a = 0, short_of_v = 0;
  double worst_jerk_ratio = 0.0, worst_accel_ratio = 0.0;
  for (int c = 0; c < count; ++c) {
    const double L = c % 10 == 0 ? 0.0 : std::exp(uniform(rng, std::log(1e-3), std::log(1e4)));
    const double v = std::exp(uniform(rng, std::log(0.1), std::log(100.0)));
    const double a = std::exp(uniform(rng, std::log(0.1), std::log(100.0)));
    const double j = std::exp(uniform(rng, std::log(0.1), std::log(1000.0)));
    Result<SCurveProfile> built = make_scurve(L, v, a, j);
    REQUIRE(built.ok());
    const SCurveProfile& p = built.value();
    INFO("case ", c, " L ", L, " v ", v, " a ", a, " j ", j);
    const double T = p.duration();
    REQUIRE(std::isfinite(T));
    CHECK(T == doctest::Approx(expected_duration(L, v, a, j)).epsilon(1e-10));
    // Never faster than the trapezoid, which is the limit j -> infinity.
    CHECK(T >= make_trapezoid(L, v, a).value().duration() * (1.0 - 1e-12));
    CHECK(p.distance(0.0) == 0.0);
    CHECK(p.distance(-1.0) == 0.0);
    CHECK(p.distance(NAN) == 0.0);
    CHECK(p.distance(T) == L);
    CHECK(p.distance(T + 1.0) == L);
    CHECK(p.peak_speed() <= v);
    CHECK(p.peak_acceleration() <= a);
    if (!(T > 0.0)) continue;
    if (p.cruise_time() > 0.0) ++cruising;
    if (p.peak_acceleration() < a * (1.0 - 1e-9)) ++short_of_a;
    if (p.peak_speed() < v * (1.0 - 1e-9)) ++short_of_v;
    const int n = 3000;
    const double h = T / n;
    auto d = [&](int k) { return p.distance(k * h); };
    double prev = 0.0;
    for (int k = 1; k <= n; ++k) {
      const double dk = d(k);
      CHECK(dk >= prev);  // monotone
      CHECK((dk - prev) / h <= v * (1.0 + 1e-9) + 1e-12 * L / h);  // mean speed over the step
      prev = dk;
      const double t = k * h;
      CHECK(p.speed(t) <= v * (1.0 + 1e-12));
      CHECK(std::fabs(p.acceleration(t)) <= a * (1.0 + 1e-12));
      CHECK(std::fabs(p.jerk(t)) <= j);
      // Continuity of speed and acceleration between neighbouring samples.
      CHECK(std::fabs(p.speed(t) - p.speed(t - h)) <= a * h * (1.0 + 1e-9) + 1e-12 * v);
      CHECK(std::fabs(p.acceleration(t) - p.acceleration(t - h)) <= j * h * (1.0 + 1e-9) + 1e-12 * a);
    }
    CHECK(prev == L);
    // Second and third differences of distance: mean acceleration and mean jerk over a few steps
    // (the profile is C2, so they are averages of the true ones); the rounding of distances of
    // size L is allowed for.
    for (int k = 3; k <= n; ++k) {
      const double a2 = (d(k) - 2.0 * d(k - 1) + d(k - 2)) / (h * h);
      const double j3 = (d(k) - 3.0 * d(k - 1) + 3.0 * d(k - 2) - d(k - 3)) / (h * h * h);
      const double round2 = 8.0 * 2.2e-16 * L / (h * h), round3 = 16.0 * 2.2e-16 * L / (h * h * h);
      CHECK(std::fabs(a2) <= a * (1.0 + 1e-6) + round2);
      CHECK(std::fabs(j3) <= j * (1.0 + 1e-6) + round3);
      worst_accel_ratio = std::fmax(worst_accel_ratio, (std::fabs(a2) - round2) / a);
      worst_jerk_ratio = std::fmax(worst_jerk_ratio, (std::fabs(j3) - round3) / j);
    }
    // The phase bookkeeping is consistent: midpoint integration of acceleration() over the whole
    // profile ends at rest.
    double speed = 0.0;
    for (int k = 0; k < n; ++k) speed += p.acceleration((k + 0.5) * h) * h;
    CHECK(std::fabs(speed) <= 1e-6 * p.peak_speed() + 2.0 * a * h);
  }
  MESSAGE("S-curve cases ", count, ": cruising ", cruising, ", a_max not reached ", short_of_a, ", v_max not reached ",
          short_of_v, "; worst sampled |accel| / a_max - 1 ", worst_accel_ratio - 1.0, ", |jerk| / j_max - 1 ",
          worst_jerk_ratio - 1.0);
  CHECK(cruising > 0);
  CHECK(short_of_a > 0);
  CHECK(short_of_v > 0);
}

TEST_CASE("S-curve: a worked example and the limit of large jerk") {
  // v = 2, a = 1, j = 1: jerk phases 1 s, ramp 3 s covering 3 m each; cruise (10 - 6) / 2 = 2 s.
  const SCurveProfile p = make_scurve(10.0, 2.0, 1.0, 1.0).value();
  CHECK(p.jerk_time() == doctest::Approx(1.0));
  CHECK(p.ramp_time() == doctest::Approx(3.0));
  CHECK(p.cruise_time() == doctest::Approx(2.0));
  CHECK(p.duration() == doctest::Approx(8.0));
  CHECK(p.distance(1.0) == doctest::Approx(1.0 / 6.0));  // j t^3 / 6
  CHECK(p.distance(4.0) == doctest::Approx(5.0));         // the middle, by symmetry
  CHECK(p.speed(1.5) == doctest::Approx(1.0));             // 0.5 + 1 * 0.5
  CHECK(p.acceleration(6.5) == -1.0);                      // braking at a_max
  CHECK(p.acceleration(7.5) == doctest::Approx(-0.5));    // half-way up the last jerk phase
  CHECK(p.jerk(0.5) == 1.0);
  CHECK(p.jerk(5.5) == -1.0);
  CHECK(p.jerk(7.5) == 1.0);
  // With a huge jerk limit the S-curve approaches the trapezoid, sample by sample.
  const SCurveProfile fast = make_scurve(10.0, 2.0, 1.0, 1e9).value();
  const TrapezoidProfile trap = make_trapezoid(10.0, 2.0, 1.0).value();
  CHECK(fast.duration() == doctest::Approx(trap.duration() + 1e-9).epsilon(1e-12));
  for (double t = 0.0; t <= 7.0; t += 0.25) CHECK(fast.distance(t) == doctest::Approx(trap.distance(t)).epsilon(1e-8));
}

TEST_CASE("make_scurve rejects bad limits") {
  CHECK(make_scurve(-1.0, 1.0, 1.0, 1.0).status().location() == "length");
  CHECK(make_scurve(1.0, 0.0, 1.0, 1.0).status().location() == "max_speed");
  CHECK(make_scurve(1.0, 1.0, 0.0, 1.0).status().location() == "max_acceleration");
  CHECK(make_scurve(1.0, 1.0, 1.0, 0.0).status().location() == "max_jerk");
  CHECK(make_scurve(1.0, 1.0, 1.0, -3.0).status().code() == ErrorCode::kOutOfRange);
  CHECK(make_scurve(1.0, 1.0, 1.0, NAN).status().code() == ErrorCode::kNotFinite);
  CHECK(make_scurve(1.0, 1.0, 1.0, INFINITY).status().location() == "max_jerk");
  CHECK(make_scurve(1e300, 1e-300, 1.0, 1.0).status().location() == "length");  // duration overflows
  // A denormal acceleration limit underflows the peak speed: an error, not a zero-time profile.
  CHECK(make_scurve(1.0, 1.0, 5e-324, 1.0).status().location() == "max_acceleration");
}
