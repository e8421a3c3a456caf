// Rail markers (rail-file `markers`): the MarkerSet a rail builds (knot markers at their
// knot's distance), the rail's unwrapped travel by wrap mode, and the crossings between two rail
// times. Checked two ways: splitting a time span into frames fires exactly what one step fires (in
// the same order) on random rails of every kind, timing and wrap mode; and, on constant-speed rails,
// against crossing times computed in closed form (t = start + s / v for every occurrence s of a
// marker on the unwrapped travel).
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "pathrail/rail/rail_builder.hpp"
#include "random_paths.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::uniform;
using pathrail_test::uniform_int;

namespace {

using Hit = std::tuple<std::size_t, int, double>;  // marker, direction, position

const PathKind kKinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                           PathKind::kLinear};
const WrapMode kWraps[] = {WrapMode::kClamp, WrapMode::kLoop, WrapMode::kPingPong};

// Every crossing of travel from -> to, resuming until complete, with a buffer of `capacity`.
std::vector<Hit> crossings(const BakedRail& rail, double from, double to, std::size_t capacity) {
  std::vector<MarkerCrossing> buffer(capacity);
  std::vector<Hit> hits;
  for (int calls = 0; calls < 100000; ++calls) {
    const CrossingQuery q = rail.crossed_travel(from, to, buffer.data(), buffer.size());
    for (std::size_t i = 0; i < q.count; ++i) hits.emplace_back(buffer[i].marker, buffer[i].direction, buffer[i].position);
    if (q.complete) return hits;
    REQUIRE(q.count > 0);  // a capacity >= size() always makes progress
    from = q.resume_from;
  }
  FAIL("crossed_travel never completed");
  return hits;
}

// Markers at random distances, at 0 and at L (the seam, on a closed path), and at knots.
std::vector<RailMarker> random_markers(Random& rng, const BakedPath& path) {
  std::vector<RailMarker> markers;
  const double L = path.length();
  const std::size_t knots = path.cumulative_lengths().size();
  markers.push_back({"start", 0.0, std::nullopt});
  markers.push_back({"end", L, std::nullopt});
  markers.push_back({"first-knot", 0.0, std::size_t{0}});
  markers.push_back({"last-knot", 0.0, knots - 1});
  markers.push_back({"a-knot", 0.0, static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(knots - 1)))});
  const int extra = uniform_int(rng, 0, 5);
  for (int i = 0; i < extra; ++i) markers.push_back({"m" + std::to_string(i), uniform(rng, 0.0, L), std::nullopt});
  return markers;
}

RailTiming random_timing(Random& rng, double length) {
  RailTiming t;
  t.start = uniform(rng, -2.0, 2.0);
  switch (uniform_int(rng, 0, 3)) {
    case 0:
      t.mode = TimingMode::kSpeed;
      t.speed = uniform(rng, 0.5, 20.0);
      break;
    case 1: {
      t.mode = TimingMode::kDuration;
      t.duration = uniform(rng, 0.3, 4.0);
      const char* eases[] = {"linear", "smoothstep", "ease-in", "ease-out", "ease-in-out"};
      REQUIRE(parse_ease_name(eases[uniform_int(rng, 0, 4)], &t.ease));
      break;
    }
    case 2: {
      t.mode = TimingMode::kDistanceKeys;
      const int n = uniform_int(rng, 2, 5);
      double time = uniform(rng, -1.0, 1.0), d = 0.0;
      for (int i = 0; i < n; ++i) {
        t.distance_keys.emplace_back(time, i + 1 == n ? length : d);
        time += uniform(rng, 0.2, 1.5);
        d = std::min(length, d + uniform(rng, 0.0, 0.6) * length);
      }
      break;
    }
    default: t.mode = TimingMode::kKeys; break;
  }
  return t;
}

}  // namespace

TEST_SUITE("RailMarkers") {
  TEST_CASE("a rail builds its markers: knot markers at the knot's distance, distances as given") {
    RawPath path;
    path.name = "p";
    path.kind = PathKind::kLinear;
    path.points = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}, {3, 4, 12}};  // knots at 0, 3, 7, 19
    RawRail rail;
    rail.name = "r";
    rail.path = "p";
    rail.timing.mode = TimingMode::kSpeed;
    rail.timing.speed = 2.0;
    rail.markers = {{"gate", 5.5, std::nullopt}, {"k2", 0.0, std::size_t{2}}, {"end", 19.0, std::nullopt}};
    Result<BakedRail> built = build_rail(rail, path);
    REQUIRE(built.ok());
    const MarkerSet& m = built->markers();
    REQUIRE(m.size() == 3);
    CHECK(m.marker(0).distance == 5.5);
    CHECK(m.marker(1).distance == built->path().cumulative_lengths()[2]);
    CHECK(m.marker(1).distance == doctest::Approx(7.0).epsilon(1e-12));
    CHECK(m.marker(2).distance == built->path().length());
    CHECK(m.marker(1).name == "k2");
    CHECK_FALSE(m.closed());

    // Clamp, speed 2: gate at t = 2.75, k2 at 3.5, the end at 9.5; arriving fires, leaving does not.
    MarkerCrossing out[4];
    CrossingQuery q = built->crossed(0.0, 3.5, out, 4);
    REQUIRE(q.count == 2);
    CHECK(out[0].marker == 0);
    CHECK(out[1].marker == 1);
    CHECK(built->crossed(3.5, 9.0, out, 4).count == 0);
    q = built->crossed(9.0, 100.0, out, 4);
    REQUIRE(q.count == 1);
    CHECK(out[0].marker == 2);
    CHECK(built->crossed(100.0, 200.0, out, 4).count == 0);  // held at the end
    q = built->crossed(100.0, 0.0, out, 4);                   // time running backwards
    REQUIRE(q.count == 2);
    CHECK(out[0].marker == 1);
    CHECK(out[0].direction == -1);
    CHECK(out[1].marker == 0);
    CHECK(built->crossed(std::nan(""), 5.0, out, 4).count == 0);
  }

  TEST_CASE("marker rules name the marker and field, with and without the path") {
    RawPath path;
    path.name = "p";
    path.kind = PathKind::kLinear;
    path.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    RawRail rail;
    rail.name = "r";
    rail.path = "p";
    rail.markers = {{"ok", 1.0, std::nullopt}, {"", 1.0, std::nullopt}};
    Status s = rail.validate();
    CHECK(s.code() == ErrorCode::kMissingField);
    CHECK(s.location() == "markers/1/name");
    rail.markers[1] = {"neg", -0.5, std::nullopt};
    s = rail.validate();
    CHECK(s.code() == ErrorCode::kOutOfRange);
    CHECK(s.location() == "markers/1/distance");
    rail.markers[1] = {"nan", std::nan(""), std::nullopt};
    CHECK(rail.validate().code() == ErrorCode::kNotFinite);
    rail.markers[1] = {"far", 2.5, std::nullopt};
    CHECK(rail.validate().ok());  // the length needs the path
    Result<BakedRail> built = build_rail(rail, path);
    CHECK(built.status().code() == ErrorCode::kOutOfRange);
    CHECK(built.status().location() == "markers/1/distance");
    rail.markers[1] = {"end", 2.0 * (1.0 + 1e-10), std::nullopt};  // within the file's 1e-9 tolerance
    built = build_rail(rail, path);
    REQUIRE(built.ok());
    CHECK(built->markers().marker(1).distance == built->path().length());
    rail.markers[1] = {"k3", 0.0, std::size_t{3}};  // knots 0 .. 2
    built = build_rail(rail, path);
    CHECK(built.status().code() == ErrorCode::kOutOfRange);
    CHECK(built.status().location() == "markers/1/key");
    Result<RailSet> set = build_rail_set({path}, {rail});
    CHECK(set.status().location() == "/rails/0/markers/1/key");

    // A loop over a zero-length path would meet a marker everywhere at once.
    RawPath point;
    point.name = "p";
    point.kind = PathKind::kStep;
    point.points = {{1, 2, 3}};
    RawRail held;
    held.name = "r";
    held.path = "p";
    held.wrap = WrapMode::kLoop;
    held.markers = {{"here", 0.0, std::nullopt}};
    CHECK(build_rail(held, point).status().code() == ErrorCode::kUnsupported);
    held.wrap = WrapMode::kClamp;
    REQUIRE(build_rail(held, point).ok());
  }

  TEST_CASE("travel follows the sampled distance: clamp as is, loop by laps, ping-pong by its phase") {
    Random rng(71);
    const int cases = pathrail_test::property_count(100);
    for (int c = 0; c < cases; ++c) {
      RawPath path = pathrail_test::random_raw_path(rng, kKinds[uniform_int(rng, 0, 4)], 3, 6);
      path.name = "p";
      Result<BakedPath> baked = build_path(path);
      REQUIRE(baked.ok());
      const double L = baked->length();
      RawRail rail;
      rail.name = "r";
      rail.path = "p";
      rail.timing = random_timing(rng, L);
      rail.wrap = kWraps[uniform_int(rng, 0, 2)];
      Result<BakedRail> built = build_rail(rail, path);
      REQUIRE(built.ok());
      const BakedRail& r = built.value();
      const double T = r.duration();
      INFO("case ", c, " wrap ", std::string(wrap_mode_name(rail.wrap)), " timing ", std::string(timing_mode_name(rail.timing.mode)));
      double previous = -INFINITY;
      for (int k = 0; k <= 400; ++k) {
        const double t = r.start_time() - T + k * (4.0 * T / 400.0) + 1e-7;
        const double s = r.travel(t);
        CHECK(s >= previous);  // every timing here is non-decreasing
        previous = s;
        double position = s;
        if (rail.wrap == WrapMode::kLoop) position = s - std::floor((t - r.start_time()) / T) * L;
        if (rail.wrap == WrapMode::kPingPong) {
          const double m = s - 2.0 * L * std::floor(s / (2.0 * L));
          position = L - std::fabs(L - m);
        }
        const double sampled = r.sample(t, SampleFields::kVelocities).distance;
        // On a closed path the lap's end and the next lap's start are the same place.
        const double gap = std::fabs(position - sampled);
        CHECK((gap <= 1e-9 * (1.0 + L) || (baked->closed() && std::fabs(gap - L) <= 1e-9 * (1.0 + L))));
      }
    }
  }

  TEST_CASE("splitting a span into frames fires the same markers in the same order, on random rails") {
    Random rng(7007);
    const int cases = pathrail_test::property_count(300);
    std::size_t total_hits = 0;
    for (int c = 0; c < cases; ++c) {
      RawPath path = pathrail_test::random_raw_path(rng, kKinds[uniform_int(rng, 0, 4)], 3, 6);
      path.name = "p";
      Result<BakedPath> baked = build_path(path);
      REQUIRE(baked.ok());
      RawRail rail;
      rail.name = "r";
      rail.path = "p";
      rail.timing = random_timing(rng, baked->length());
      rail.wrap = kWraps[uniform_int(rng, 0, 2)];
      rail.markers = random_markers(rng, baked.value());
      Result<BakedRail> built = build_rail(rail, path);
      REQUIRE(built.ok());
      const BakedRail& r = built.value();
      const double fps = uniform_int(rng, 0, 1) ? static_cast<double>(uniform_int(rng, 1, 240)) : uniform(rng, 0.2, 240.0);
      const double t0 = r.start_time() + uniform(rng, -1.0, 1.0) * r.duration();
      const int frames = uniform_int(rng, 1, 600);
      INFO("case ", c, " closed ", baked->closed(), " wrap ", std::string(wrap_mode_name(rail.wrap)), " timing ",
           std::string(timing_mode_name(rail.timing.mode)), " fps ", fps, " frames ", frames);

      std::vector<Hit> stepped;
      double previous = r.travel(t0);
      for (int k = 1; k <= frames; ++k) {
        const double travel = r.travel(t0 + k / fps);
        for (const Hit& h : crossings(r, previous, travel, 64)) stepped.push_back(h);
        previous = travel;
      }
      const double t1 = t0 + frames / fps;
      const std::vector<Hit> one = crossings(r, r.travel(t0), r.travel(t1), 100000);
      CHECK(stepped == one);
      // A buffer as small as the marker count gives the same list through resume_from.
      CHECK(crossings(r, r.travel(t0), r.travel(t1), r.markers().size()) == one);
      // BakedRail::crossed(t0, t1) is the same query by time.
      std::vector<MarkerCrossing> buffer(one.size() + 1);
      const CrossingQuery q = r.crossed(t0, t1, buffer.data(), buffer.size());
      CHECK(q.complete);
      CHECK(q.count == one.size());
      total_hits += one.size();
    }
    CHECK(total_hits > static_cast<std::size_t>(cases));  // the spans do cross markers
  }

  TEST_CASE("constant-speed rails fire each marker at its closed-form crossing time, in every wrap mode") {
    Random rng(4242);
    const int cases = pathrail_test::property_count(200);
    for (int c = 0; c < cases; ++c) {
      RawPath path = pathrail_test::random_raw_path(rng, kKinds[uniform_int(rng, 0, 4)], 3, 6);
      path.name = "p";
      Result<BakedPath> baked = build_path(path);
      REQUIRE(baked.ok());
      const double L = baked->length();
      RawRail rail;
      rail.name = "r";
      rail.path = "p";
      rail.timing.mode = TimingMode::kSpeed;
      rail.timing.speed = uniform(rng, 0.5, 20.0);
      rail.timing.start = uniform(rng, -1.0, 1.0);
      rail.wrap = kWraps[uniform_int(rng, 0, 2)];
      rail.markers = random_markers(rng, baked.value());
      Result<BakedRail> built = build_rail(rail, path);
      REQUIRE(built.ok());
      const BakedRail& r = built.value();
      const double v = rail.timing.speed, start = rail.timing.start;
      const double fps = uniform(rng, 0.5, 120.0);
      const double t0 = start + uniform(rng, -0.5, 0.5) * r.duration();
      const int frames = uniform_int(rng, 1, 400);
      const double t1 = t0 + frames / fps;
      const bool closed = rail.wrap == WrapMode::kLoop || (rail.wrap == WrapMode::kClamp && baked->closed());

      // Oracle: every occurrence of every marker on the unwrapped travel s = v (t - start), as the
      // offset o in (0, L] within lap k where the rail arrives at it, and its time start + (kL + o) / v.
      struct Event {
        double time;
        std::size_t marker;
        int direction;
      };
      std::vector<Event> events;
      for (std::size_t i = 0; i < rail.markers.size(); ++i) {
        const double m = r.markers().marker(i).distance;  // knot markers: their knot's distance
        const double lo = std::floor(v * (t0 - start) / L) - 1.0, hi = std::floor(v * (t1 - start) / L) + 1.0;
        for (double k = lo; k <= hi; k += 1.0) {
          double o = m;
          int direction = 1;
          if (rail.wrap == WrapMode::kClamp) {
            if (k != 0.0) continue;
            if (closed && m == 0.0) o = L;  // the seam is arrived at when the rail reaches its end
            if (o == 0.0) continue;           // an open path's start is never arrived at going forward
          } else if (rail.wrap == WrapMode::kLoop) {
            if (m == 0.0) o = L;  // stored as the seam, 0: arrived at when a lap ends
          } else if (std::fmod(k, 2.0) == 0.0) {
            if (o == 0.0) continue;  // leaving the start
          } else {
            o = L - m;
            direction = -1;
            if (o == 0.0) continue;  // leaving the far turn
          }
          events.push_back({start + (k * L + o) / v, i, direction});
        }
      }
      std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
        if (a.time != b.time) return a.time < b.time;
        return a.direction > 0 ? a.marker < b.marker : a.marker > b.marker;  // ties in travel order
      });
      // Events too close to a frame time (rounding decides the frame) are left out of both lists.
      const double eps = 1e-9 * (1.0 + std::fabs(t0) + std::fabs(t1));
      auto near_frame = [&](double time) {
        const double k = std::round((time - t0) * fps);
        return std::fabs(time - (t0 + k / fps)) <= eps;
      };
      INFO("case ", c, " closed ", baked->closed(), " wrap ", std::string(wrap_mode_name(rail.wrap)), " L ", L, " fps ", fps);
      for (int f = 1; f <= frames; ++f) {
        const double ta = t0 + (f - 1) / fps, tb = t0 + f / fps;
        std::vector<std::pair<std::size_t, int>> expected, got;
        for (const Event& e : events)
          if (e.time > ta && e.time <= tb && !near_frame(e.time)) expected.emplace_back(e.marker, e.direction);
        for (const Hit& h : crossings(r, r.travel(ta), r.travel(tb), 64)) {
          // The library reports travel positions; map back to a time to apply the same exclusion.
          const std::size_t i = std::get<0>(h);
          bool excluded = false;
          for (const Event& e : events)
            if (e.marker == i && e.time > ta - 2.0 * eps && e.time <= tb + 2.0 * eps && near_frame(e.time)) excluded = true;
          if (!excluded) got.emplace_back(i, std::get<1>(h));
        }
        std::string detail;
        for (const auto& e : expected) detail += " e" + std::to_string(e.first) + "/" + std::to_string(e.second);
        for (const auto& g : got) detail += " g" + std::to_string(g.first) + "/" + std::to_string(g.second);
        INFO("frame ", f, ":", detail);
        CHECK(got == expected);
      }
    }
  }
}
