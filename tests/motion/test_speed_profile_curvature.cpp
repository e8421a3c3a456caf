// Curvature-limited speed profiles over baked paths: dense sampling of the lateral acceleration
// v(t)^2 kappa(s(t)) (kappa from the path's own curvature vector, evaluate_distance), the speed and
// acceleration limits by finite differences of distance(), monotone and continuous, the end reached
// at the reported duration; the duration against a brute-force oracle (a fine uniform grid in
// distance with its own forward/backward passes) and against the trapezoid on straight paths.
#include <algorithm>
#include <cmath>
#include <vector>

#include "pathrail/motion/curvature_profile.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/motion/speed_profile.hpp"
#include "random_paths.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::uniform;

namespace {

double curvature_at(const BakedPath& path, double s) {
  const glm::dvec3 k = path.evaluate_distance(s).d2;
  return std::sqrt(k.x * k.x + k.y * k.y + k.z * k.z);
}

// Minimum time over a fine uniform grid of n intervals in distance, limit min(v, sqrt(a_lat / kappa))
// at each grid point, rest to rest, constant acceleration between grid points.
double brute_force_duration(const BakedPath& path, double v, double a, double a_lat, int n) {
  const double L = path.length();
  std::vector<double> w(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double kappa = curvature_at(path, L * k / n);
    w[static_cast<std::size_t>(k)] = kappa > 0.0 ? std::min(v * v, a_lat / kappa) : v * v;
  }
  const double ds = L / n;
  w.front() = w.back() = 0.0;
  for (int k = 1; k <= n; ++k) w[k] = std::min(w[k], w[k - 1] + 2.0 * a * ds);
  for (int k = n - 1; k >= 0; --k) w[k] = std::min(w[k], w[k + 1] + 2.0 * a * ds);
  double T = 0.0;
  for (int k = 1; k <= n; ++k) T += 2.0 * ds / (std::sqrt(w[k - 1]) + std::sqrt(w[k]));
  return T;
}

struct Measured {
  double worst_lateral = 0.0;  // max of v^2 kappa / a_lat over the dense samples
  double worst_acceleration = 0.0;  // max of |acceleration| / a_max
};

// The checks every profile must pass; returns the worst lateral ratio seen.
Measured check_profile(const CurvatureProfile& p, const BakedPath& path, double v, double a, double a_lat) {
  Measured m;
  const double T = p.duration(), L = path.length();
  REQUIRE(std::isfinite(T));
  CHECK(p.distance(0.0) == 0.0);
  CHECK(p.distance(NAN) == 0.0);
  CHECK(p.distance(T) == L);
  CHECK(p.distance(T + 1.0) == L);
  CHECK(p.speed(T) == 0.0);
  if (!(T > 0.0)) return m;
  // Dense times: a uniform grid plus the middle of every interval (so no interval is skipped).
  std::vector<double> times;
  const int n = 4000;
  for (int k = 1; k <= n; ++k) times.push_back(T * k / n);
  const std::vector<double>& st = p.sample_times();
  for (std::size_t k = 1; k < st.size(); ++k) times.push_back(0.5 * (st[k - 1] + st[k]));
  std::sort(times.begin(), times.end());
  double prev_t = 0.0, prev_d = 0.0, prev_speed = 0.0;
  for (double t : times) {
    const double d = p.distance(t), speed = p.speed(t);
    const double h = t - prev_t;
    CHECK(d >= prev_d);                                   // monotone
    CHECK(speed <= v * (1.0 + 1e-12));                    // never above v_max
    CHECK(std::fabs(p.acceleration(t)) <= a * (1.0 + 1e-6));
    m.worst_acceleration = std::max(m.worst_acceleration, std::fabs(p.acceleration(t)) / a);
    if (h > 1e-9 * T) {
      // Mean speed over the step within v_max; speed changes by at most a h (continuous).
      CHECK((d - prev_d) / h <= v * (1.0 + 1e-9) + 4e-16 * L / h);
      CHECK(std::fabs(speed - prev_speed) <= a * h * (1.0 + 1e-9) + 1e-12 * v);
    }
    const double lateral = speed * speed * curvature_at(path, d) / a_lat;
    m.worst_lateral = std::max(m.worst_lateral, lateral);
    prev_t = t;
    prev_d = d;
    prev_speed = speed;
  }
  CHECK(prev_d == L);
  // Rest at both ends, and every sample's speed within its limit (v_max here).
  CHECK(p.sample_speeds().front() == 0.0);
  CHECK(p.sample_speeds().back() == 0.0);
  return m;
}

}  // namespace

TEST_CASE("curvature profiles keep v^2 kappa within the lateral limit on random paths") {
  Random rng(0x6b617070);
  const int count = pathrail_test::property_count(120);
  const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kBSpline, PathKind::kHermite, PathKind::kBezier};
  double worst = 0.0, worst_bound = 0.0, worst_duration_error = 0.0, worst_accel = 0.0;
  std::size_t most_samples = 0;
  int limited = 0;
  for (int c = 0; c < count; ++c) {
    const PathKind kind = kinds[c % 4];
    RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 7);
    Result<BakedPath> built = build_path(raw);
    REQUIRE(built.ok());
    const BakedPath& path = built.value();
    const double v = std::exp(uniform(rng, std::log(0.5), std::log(50.0)));
    const double a = std::exp(uniform(rng, std::log(0.5), std::log(50.0)));
    const double a_lat = std::exp(uniform(rng, std::log(0.5), std::log(50.0)));
    INFO("case ", c, " kind ", static_cast<int>(kind), " L ", path.length(), " v ", v, " a ", a, " a_lat ", a_lat);
    Result<CurvatureProfile> profile = make_curvature_profile(path, v, a, a_lat);
    REQUIRE(profile.ok());
    const CurvatureProfile& p = profile.value();
    const Measured m = check_profile(p, path, v, a, a_lat);
    // The proven bound between samples holds for what dense sampling sees, and the bound itself is
    // the tolerance (1%) unless the sample cap was hit.
    if (p.coarse_intervals() == 0) {
      CHECK(p.lateral_bound() <= 1.01 * (1.0 + 1e-9));
      CHECK(m.worst_lateral <= std::max(1.0, p.lateral_bound()) * (1.0 + 1e-6));
    }
    worst = std::max(worst, m.worst_lateral);
    worst_accel = std::max(worst_accel, m.worst_acceleration);
    worst_bound = std::max(worst_bound, p.lateral_bound());
    most_samples = std::max(most_samples, p.sample_count());
    if (p.peak_speed() < v * 0.999) ++limited;
    // Duration against the brute-force grid (smooth kinds: no corners at the joins).
    if (kind == PathKind::kCatmullRom || kind == PathKind::kBSpline) {
      const double oracle = brute_force_duration(path, v, a, a_lat, 20000);
      const double error = std::fabs(p.duration() - oracle) / oracle;
      CHECK(error <= 0.005);
      worst_duration_error = std::max(worst_duration_error, error);
    }
  }
  MESSAGE("curvature profiles ", count, " (", limited, " never reach v_max): worst dense v^2 kappa / a_lat ", worst,
          ", worst lateral_bound ", worst_bound, ", most samples ", most_samples,
          ", worst duration vs 20000-interval grid ", worst_duration_error, ", worst |acceleration| / a_max - 1 ", worst_accel - 1.0);
  CHECK(limited > 0);
}

TEST_CASE("curvature profile on a straight line is the trapezoid") {
  RawPath raw;
  raw.kind = PathKind::kLinear;
  raw.points = {{0, 0, 0}, {3, 4, 0}, {6, 8, 0}};  // two collinear segments, length 10
  const BakedPath path = build_path(raw).value();
  for (double v : {0.5, 2.0, 20.0}) {
    const CurvatureProfile p = make_curvature_profile(path, v, 1.0, 1.0).value();
    const double trap = make_trapezoid(10.0, v, 1.0).value().duration();
    INFO("v ", v, " duration ", p.duration(), " trapezoid ", trap);
    // No curvature: the limit is v_max everywhere, and the ramps' kinks are samples, so this is the
    // trapezoid itself (the minimum time), up to rounding.
    CHECK(p.duration() == doctest::Approx(trap).epsilon(1e-12));
    for (double t = 0.0; t <= trap; t += trap / 64) CHECK(p.distance(t) == doctest::Approx(make_trapezoid(10.0, v, 1.0).value().distance(t)).epsilon(1e-12));
    check_profile(p, path, v, 1.0, 1.0);
    CHECK(p.lateral_bound() == 1.0);  // no curvature anywhere
  }
}

TEST_CASE("curvature profile stops at a corner and on a circle runs at sqrt(a_lat R)") {
  // A right-angle corner: each leg is its own rest-to-rest trapezoid.
  RawPath corner;
  corner.kind = PathKind::kLinear;
  corner.points = {{0, 0, 0}, {4, 0, 0}, {4, 6, 0}};
  const BakedPath cp = build_path(corner).value();
  const CurvatureProfile c = make_curvature_profile(cp, 2.0, 1.0, 1.0).value();
  const auto& ds = c.sample_distances();
  // The sample at the corner (the first segment's end, 4 up to the quadrature's rounding).
  const auto at = std::find(ds.begin(), ds.end(), cp.cumulative_lengths()[1]);
  REQUIRE(at != ds.end());
  CHECK(*at == doctest::Approx(4.0).epsilon(1e-12));
  CHECK(c.sample_speeds()[static_cast<std::size_t>(at - ds.begin())] == 0.0);
  const double legs = make_trapezoid(4.0, 2.0, 1.0).value().duration() + make_trapezoid(6.0, 2.0, 1.0).value().duration();
  // Each leg is a minimum-time trapezoid from rest to rest.
  CHECK(c.duration() == doctest::Approx(legs).epsilon(1e-12));
  check_profile(c, cp, 2.0, 1.0, 1.0);

  // A closed circle of radius R (Bezier quarter arcs, curvature within 0.03% of 1/R): after the
  // ramp it cruises at sqrt(a_lat R), below v_max.
  const double R = 5.0, k = 0.5522847498307936 * R;
  RawPath circle;
  circle.kind = PathKind::kBezier;
  circle.closed = true;
  circle.points = {{R, 0, 0}, {R, k, 0}, {k, R, 0}, {0, R, 0}, {-k, R, 0}, {-R, k, 0},
                   {-R, 0, 0}, {-R, -k, 0}, {-k, -R, 0}, {0, -R, 0}, {k, -R, 0}, {R, -k, 0}};
  const BakedPath ring = build_path(circle).value();
  const double a_lat = 2.0;
  const CurvatureProfile p = make_curvature_profile(ring, 100.0, 1.0, a_lat).value();
  const Measured m = check_profile(p, ring, 100.0, 1.0, a_lat);
  CHECK(m.worst_lateral <= 1.01);
  // The cubic circle's curvature is 1/R within about 2%; the top speed is sqrt(a_lat / kappa) at
  // the flattest point, the cruise in between within the limit.
  double kappa_min = 1e300, kappa_max = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double kappa = curvature_at(ring, ring.length() * i / 4000);
    kappa_min = std::min(kappa_min, kappa);
    kappa_max = std::max(kappa_max, kappa);
  }
  CHECK(p.peak_speed() <= std::sqrt(a_lat / kappa_min) * (1.0 + 1e-9));
  CHECK(p.peak_speed() >= std::sqrt(a_lat / kappa_max));
  const double cruise = make_trapezoid(ring.length(), std::sqrt(a_lat * R), 1.0).value().duration();
  CHECK(p.duration() == doctest::Approx(cruise).epsilon(3e-3));
  MESSAGE("circle R 5, a_lat 2: worst v^2 kappa / a_lat ", m.worst_lateral, ", duration ", p.duration(),
          " vs trapezoid at sqrt(a_lat R) ", cruise);
}

TEST_CASE("make_curvature_profile: bad limits, bad options, paths that do not travel") {
  RawPath raw;
  raw.kind = PathKind::kLinear;
  raw.points = {{0, 0, 0}, {1, 0, 0}};
  const BakedPath path = build_path(raw).value();
  CHECK(make_curvature_profile(path, 0.0, 1.0, 1.0).status().location() == "max_speed");
  CHECK(make_curvature_profile(path, 1.0, NAN, 1.0).status().code() == ErrorCode::kNotFinite);
  CHECK(make_curvature_profile(path, 1.0, 1.0, -1.0).status().location() == "max_lateral_acceleration");
  CHECK(make_curvature_profile(path, 1.0, 1.0, INFINITY).status().code() == ErrorCode::kNotFinite);
  {
    // A max speed whose square overflows: the straight line is still the plain triangle profile.
    Result<CurvatureProfile> huge = make_curvature_profile(path, 1e200, 1.0, 1.0);
    REQUIRE(huge.ok());
    CHECK(huge.value().duration() == doctest::Approx(2.0).epsilon(1e-9));  // 2 sqrt(L / a)
    CHECK(huge.value().sample_count() < 1000);
  }
  CurvatureProfileOptions bad;
  bad.tolerance = 0.0;
  CHECK(make_curvature_profile(path, 1.0, 1.0, 1.0, bad).status().location() == "options/tolerance");
  bad = {};
  bad.samples_per_segment = 1;
  CHECK(make_curvature_profile(path, 1.0, 1.0, 1.0, bad).status().location() == "options/samples_per_segment");
  bad = {};
  bad.max_samples_per_segment = 8;
  CHECK(make_curvature_profile(path, 1.0, 1.0, 1.0, bad).status().location() == "options/max_samples_per_segment");
  // A path of zero length and a step path: duration 0, distance 0 everywhere.
  RawPath still;
  still.kind = PathKind::kLinear;
  still.points = {{1, 2, 3}, {1, 2, 3}};
  const BakedPath zero = build_path(still).value();
  const CurvatureProfile z = make_curvature_profile(zero, 1.0, 1.0, 1.0).value();
  CHECK(z.duration() == 0.0);
  CHECK(z.distance(1.0) == 0.0);
  CHECK(z.speed(0.5) == 0.0);
  RawPath step;
  step.kind = PathKind::kStep;
  step.points = {{0, 0, 0}, {5, 0, 0}};
  const BakedPath sp = build_path(step).value();
  CHECK(make_curvature_profile(sp, 1.0, 1.0, 1.0).value().duration() == 0.0);
}
