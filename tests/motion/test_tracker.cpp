// PathTracker: temporal coherence on the two classic failure cases of stateless nearest-point
// searches: the target at the center of a circle (every point about as close) and a hairpin whose
// other leg becomes about as close.
#include <cmath>

#include "pathrail/motion/nearest_point.hpp"
#include "random_paths.hpp"
#include "motion_helpers.hpp"

using namespace pathrail;
using namespace motion_test;
using pathrail_test::Random;
using pathrail_test::uniform;

namespace {

double along_gap(const BakedPath& path, double a, double b) {
  double g = std::fabs(a - b);
  if (path.closed()) g = std::fmin(g, path.length() - g);
  return g;
}

BakedPath hairpin() {
  std::vector<glm::dvec3> pts;
  for (int i = 0; i <= 10; i += 2) pts.push_back({i, 0, 0});
  pts.push_back({11, 1, 0});
  for (int i = 10; i >= 0; i -= 2) pts.push_back({i, 2, 0});
  return build(make_path(PathKind::kCatmullRom, pts, false));
}

}  // namespace

TEST_CASE("tracker at the center of a circle reports ambiguity and never jumps") {
  const BakedPath path = circle(16, 5.0);
  TrackerOptions options;
  options.window = 0.5;
  PathTracker tracker(options);
  Random rng(11);
  int ambiguous = 0;
  double previous = 0.0;
  const int frames = 200;
  for (int f = 0; f < frames; ++f) {
    const glm::dvec3 target = pathrail_test::random_point(rng, 1e-4);
    const TrackResult r = tracker.update(path, target);
    REQUIRE(finite3(r.projection.point));
    if (f == 0) {
      CHECK(r.jumped);
    } else {
      CHECK_FALSE(r.jumped);
      CHECK(along_gap(path, r.projection.distance, previous) <= options.window + 1e-9);
    }
    CHECK(r.near_minima >= 2);
    ambiguous += r.ambiguous ? 1 : 0;
    previous = r.projection.distance;
  }
  CHECK(ambiguous == frames);
  // Off center, the answer is clear again.
  PathTracker clear(options);
  const TrackResult r = clear.update(path, {3.0, 0.0, 0.0});
  CHECK_FALSE(r.ambiguous);
  CHECK(r.near_minima == 1);
  CHECK(r.projection.point.x == doctest::Approx(5.0).epsilon(1e-9));
}

TEST_CASE("tracker with default options at the center of a circle counts the minima all round") {
  // The minima round the center are evenly spaced, closer together than the default window: they
  // must not chain into one group.
  for (int keys : {16, 64}) {
    const BakedPath path = circle(keys, 5.0);
    PathTracker tracker;
    const TrackResult r = tracker.update(path, {0.0, 0.0, 0.0});
    CHECK(r.ambiguous);
    // Groups span at most the window (5% of the length), so there are at least 1 / 0.05 / 2 of them.
    CHECK(r.near_minima >= 10);
    CHECK(r.near_minima <= 2 * static_cast<std::size_t>(keys));
  }
}

TEST_CASE("tracker on a hairpin follows one leg and does not jump to the other") {
  const BakedPath path = hairpin();
  TrackerOptions options;
  options.window = 1.0;
  options.jump_margin = 0.5;
  options.jump_frames = 3;
  PathTracker tracker(options);
  Random rng(5);
  int global_on_other_leg = 0;
  double previous = 0.0;
  const int frames = 400;
  for (int f = 0; f < frames; ++f) {
    // Along leg A (y = 0), offset toward leg B (y = 2) and noisy: sometimes B is closer.
    const double x = 0.5 + 8.5 * f / (frames - 1);
    const glm::dvec3 target{x, 0.9 + uniform(rng, -0.2, 0.2), 0.0};
    const TrackResult r = tracker.update(path, target);
    INFO("frame ", f, " target ", pathrail_test::to_string(target));
    if (f > 0) {
      CHECK_FALSE(r.jumped);
      CHECK(along_gap(path, r.projection.distance, previous) <= options.window + 1e-9);
    }
    CHECK(r.projection.point.y < 0.5);  // stays on leg A
    if (r.global.point.y > 1.5) ++global_on_other_leg;
    previous = r.projection.distance;
  }
  MESSAGE("stateless projection switched to the other leg on ", global_on_other_leg, " of ", frames, " frames");
  CHECK(global_on_other_leg > 0);  // the case is a real trap for a stateless search

  // Midway between the legs: ambiguous.
  PathTracker mid(options);
  CHECK(mid.update(path, {5.0, 1.0, 0.0}).ambiguous);

  // When the target really moves to the other leg, far outside the window, the tracker jumps after
  // jump_frames updates (hysteresis), not before.
  PathTracker t2(options);
  (void)t2.update(path, {2.0, 0.1, 0.0});
  for (int f = 1; f <= 3; ++f) {
    const TrackResult r = t2.update(path, {2.0, 1.9, 0.0});
    CHECK(r.jumped == (f == 3));
    if (f < 3) {
      CHECK(r.projection.point.y < 0.5);
    } else {
      CHECK(r.projection.point.y == doctest::Approx(2.0).epsilon(1e-9));
    }
  }
  // reset() forgets: the next update is global again.
  t2.reset();
  CHECK_FALSE(t2.has_last());
  CHECK(t2.update(path, {2.0, 0.1, 0.0}).jumped);
}

TEST_CASE("tracker follows a target moving around a closed loop through the seam") {
  const BakedPath path = circle(8, 3.0);
  TrackerOptions options;
  options.window = 0.6;
  PathTracker tracker(options);
  double previous = 0.0;
  for (int f = 0; f <= 300; ++f) {
    const double a = 2.0 * 2.0 * kPi * f / 300;  // two laps
    const TrackResult r = tracker.update(path, {4.0 * std::cos(a), 4.0 * std::sin(a), 0.5});
    if (f > 0) {
      CHECK_FALSE(r.jumped);
      CHECK(along_gap(path, r.projection.distance, previous) <= options.window + 1e-9);
    }
    CHECK(along_gap(path, r.projection.distance, r.global.distance) <= 1e-6);
    previous = r.projection.distance;
  }
}
