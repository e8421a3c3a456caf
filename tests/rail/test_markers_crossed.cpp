// Markers crossed between frames, against a brute-force per-step check over random step sizes
// (tiny to several laps), directions, turns, and markers exactly at the seam and at step ends.
#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "path_builders.hpp"
#include "pathrail/rail/markers.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::Random;
using pathrail_test::uniform;
using pathrail_test::uniform_int;

namespace {

using Hit = std::tuple<std::size_t, double, int>;  // marker, position, direction

// Independent oracle: every occurrence of every marker, filtered by the half-open rule, sorted in
// travel order (ties in position: by marker distance then input index, reversed going backward).
std::vector<Hit> brute(const std::vector<Marker>& markers, double L, bool closed, double from, double to) {
  struct Occ {
    double pos, m;
    std::size_t index;
  };
  std::vector<Occ> occ;
  if (from == to) return {};
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const double m = closed && markers[i].distance >= L ? 0.0 : markers[i].distance;
    if (!closed) {
      occ.push_back({m, m, i});
      continue;
    }
    const double lo = std::fmin(from, to), hi = std::fmax(from, to);
    for (double k = std::floor(lo / L) - 2.0; k <= std::floor(hi / L) + 2.0; k += 1.0) occ.push_back({m + k * L, m, i});
  }
  std::vector<Occ> kept;
  for (const Occ& o : occ) {
    if (to > from ? (o.pos > from && o.pos <= to) : (o.pos >= to && o.pos < from)) kept.push_back(o);
  }
  const bool fwd = to > from;
  std::stable_sort(kept.begin(), kept.end(), [&](const Occ& a, const Occ& b) {
    if (a.pos != b.pos) return fwd ? a.pos < b.pos : a.pos > b.pos;
    if (a.m != b.m) return fwd ? a.m < b.m : a.m > b.m;
    return fwd ? a.index < b.index : a.index > b.index;
  });
  std::vector<Hit> out;
  for (const Occ& o : kept) out.emplace_back(o.index, o.pos, fwd ? 1 : -1);
  return out;
}

std::vector<Hit> query(const MarkerSet& set, double from, double to, std::size_t capacity) {
  std::vector<Hit> out;
  std::vector<MarkerCrossing> buf(capacity);
  double at = from;
  for (int guard = 0; guard < 100000; ++guard) {
    const CrossingQuery q = set.crossed(at, to, buf.data(), buf.size());
    for (std::size_t i = 0; i < q.count; ++i) out.emplace_back(buf[i].marker, buf[i].position, buf[i].direction);
    if (q.complete) break;
    REQUIRE(q.count > 0);
    at = q.resume_from;
  }
  return out;
}

}  // namespace

TEST_CASE("markers crossed match a brute-force per-step check") {
  Random rng(0x6d61726b);
  const int count = pathrail_test::property_count(150);
  long steps_checked = 0, crossings = 0;
  for (int c = 0; c < count; ++c) {
    const bool closed = c % 3 != 0;
    const double L = uniform(rng, 0.5, 50.0);
    std::vector<Marker> markers;
    const int n = uniform_int(rng, 1, 6);
    for (int i = 0; i < n; ++i) {
      const int pick = uniform_int(rng, 0, 5);
      double d = uniform(rng, 0.0, L);
      if (pick == 0) d = 0.0;  // the seam / the start
      if (pick == 1) d = L;    // the seam again / the end
      if (pick == 2 && i > 0) d = markers[0].distance;  // a duplicate
      markers.push_back({"m" + std::to_string(i), d});
    }
    Result<MarkerSet> built = build_markers(L, closed, markers);
    REQUIRE(built.ok());
    const MarkerSet& set = built.value();
    // A random walk in unwrapped distance: tiny and multi-lap steps, turns, stops, and steps that
    // end exactly on a marker occurrence.
    std::vector<double> s{uniform(rng, -3.0 * L, 3.0 * L)};
    int dir = 1;
    for (int k = 0; k < 40; ++k) {
      if (uniform_int(rng, 0, 4) == 0) dir = -dir;
      const int kind = uniform_int(rng, 0, 5);
      double next = s.back();
      if (kind == 0) next += dir * uniform(rng, 0.0, 1e-6 * L);
      else if (kind == 1) next += dir * uniform(rng, 0.0, 0.3 * L);
      else if (kind == 2) next += dir * uniform(rng, 0.0, 4.0 * L);
      else if (kind == 3) next = s.back();  // no travel
      else {
        const double m = set.marker(static_cast<std::size_t>(uniform_int(rng, 0, n - 1))).distance;
        next = closed ? m + std::floor(s.back() / L + dir) * L : m;  // exactly on an occurrence
      }
      if (!closed && uniform_int(rng, 0, 3) == 0) next = std::clamp(next, 0.0, L);
      s.push_back(next);
    }
    std::vector<Hit> all;
    for (std::size_t k = 1; k < s.size(); ++k) {
      const std::size_t cap = static_cast<std::size_t>(uniform_int(rng, n, n + 4));
      const std::vector<Hit> got = query(set, s[k - 1], s[k], cap);
      const std::vector<Hit> want = brute(markers, L, closed, s[k - 1], s[k]);
      INFO("case ", c, " step ", k, " from ", s[k - 1], " to ", s[k], " L ", L, " closed ", closed);
      REQUIRE(got.size() == want.size());
      CHECK(got == want);
      ++steps_checked;
      crossings += static_cast<long>(got.size());
      all.insert(all.end(), got.begin(), got.end());
    }
    // Within each monotone run, one query over the whole run equals the steps' concatenation.
    std::size_t start = 0, hit = 0;
    double run_dir = 0.0;
    for (std::size_t k = 1; k <= s.size(); ++k) {
      const double d = k < s.size() ? s[k] - s[k - 1] : 0.0;
      const bool turn = k < s.size() && d != 0.0 && run_dir != 0.0 && (d > 0.0) != (run_dir > 0.0);
      if (k < s.size() && !turn) {
        if (d != 0.0) run_dir = d;
        continue;
      }
      std::vector<Hit> pieces;
      for (std::size_t j = start + 1; j < k; ++j) {
        const std::vector<Hit> step = brute(markers, L, closed, s[j - 1], s[j]);
        pieces.insert(pieces.end(), step.begin(), step.end());
      }
      CHECK(query(set, s[start], s[k - 1], 64) == pieces);
      hit += pieces.size();
      start = k - 1;
      run_dir = d;
    }
    CHECK(hit == all.size());
  }
  MESSAGE("marker steps checked ", steps_checked, ", crossings ", crossings);
}

TEST_CASE("a marker at the seam fires once per pass in both directions") {
  Result<MarkerSet> built = build_markers(10.0, true, {{"seam", 0.0}, {"end", 10.0}, {"mid", 5.0}});
  REQUIRE(built.ok());
  const MarkerSet& set = built.value();
  MarkerCrossing out[32];
  CrossingQuery q = set.crossed(0.0, 30.0, out, 32);  // three laps from the seam: (0, 30]
  REQUIRE(q.complete);
  CHECK(q.count == 9);
  CHECK(out[0].marker == 2);
  CHECK(out[0].position == 5.0);
  CHECK(out[1].position == 10.0);
  CHECK(out[q.count - 1].position == 30.0);
  q = set.crossed(30.0, 0.0, out, 32);  // back: [0, 30)
  CHECK(q.count == 9);
  CHECK(out[0].position == 25.0);
  CHECK(out[0].direction == -1);
  CHECK(out[q.count - 1].position == 0.0);
  // Stepping exactly onto the seam and back (a ping-pong turn there) fires it once.
  q = set.crossed(9.0, 10.0, out, 32);
  CHECK(q.count == 2);
  q = set.crossed(10.0, 9.0, out, 32);
  CHECK(q.count == 0);
  CHECK(set.crossed(4.0, 4.0, out, 32).count == 0);
  // Capacity 1: resumes without loss or repetition.
  q = set.crossed(0.0, 30.0, out, 1);
  CHECK_FALSE(q.complete);
  CHECK(q.resume_from == 5.0);
}

TEST_CASE("ping-pong travel reports turns and matches its steps") {
  Result<MarkerSet> built = build_markers(8.0, false, {{"start", 0.0}, {"a", 3.0}, {"end", 8.0}});
  REQUIRE(built.ok());
  const MarkerSet& set = built.value();
  MarkerCrossing out[64];
  // Phase 0 -> 32 is two round trips: a, end (turn), a, start (turn), a, end, a, start.
  const CrossingQuery q = set.crossed_ping_pong(0.0, 32.0, out, 64);
  REQUIRE(q.complete);
  REQUIRE(q.count == 8);
  const std::size_t expect[] = {1, 2, 1, 0, 1, 2, 1, 0};
  const int dirs[] = {1, 1, -1, -1, 1, 1, -1, -1};
  for (std::size_t i = 0; i < 8; ++i) {
    CHECK(out[i].marker == expect[i]);
    CHECK(out[i].direction == dirs[i]);
  }
  // Any split into steps gives the same crossings.
  Random rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    double a = uniform(rng, -20.0, 20.0);
    const double b = a + uniform(rng, -40.0, 40.0);
    const CrossingQuery whole = set.crossed_ping_pong(a, b, out, 64);
    REQUIRE(whole.complete);
    std::vector<std::pair<std::size_t, int>> w, parts;
    for (std::size_t i = 0; i < whole.count; ++i) w.emplace_back(out[i].marker, out[i].direction);
    while (a != b) {
      double next = b > a ? std::fmin(b, a + uniform(rng, 0.0, 9.0)) : std::fmax(b, a - uniform(rng, 0.0, 9.0));
      if (uniform_int(rng, 0, 3) == 0) next = b > a ? std::fmin(b, 8.0 * std::floor(a / 8.0 + 1.0))
                                                    : std::fmax(b, 8.0 * std::ceil(a / 8.0 - 1.0));  // exactly a turn
      const CrossingQuery p = set.crossed_ping_pong(a, next, out, 64);
      REQUIRE(p.complete);
      for (std::size_t i = 0; i < p.count; ++i) parts.emplace_back(out[i].marker, out[i].direction);
      a = next;
    }
    CHECK(parts == w);
  }
  // Too small an array: whole pieces only, then resume.
  MarkerCrossing small[3];
  const CrossingQuery part = set.crossed_ping_pong(0.0, 32.0, small, 3);
  CHECK_FALSE(part.complete);
  CHECK(part.count == 2);
  CHECK(part.resume_from == 8.0);
}

TEST_CASE("build_markers rejects bad distances") {
  CHECK(build_markers(10.0, false, {{"x", 11.0}}).status().code() == ErrorCode::kOutOfRange);
  CHECK(build_markers(10.0, false, {{"x", -1.0}}).status().code() == ErrorCode::kOutOfRange);
  CHECK(build_markers(10.0, false, {{"x", 0.0}, {"y", NAN}}).status().location() == "markers/1");
  CHECK(build_markers(0.0, true, {{"x", 0.0}}).status().code() == ErrorCode::kUnsupported);
  const BakedPath path =
      pathrail_test::bake(pathrail_test::make_path(PathKind::kLinear, {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}}, false));
  const Marker m = marker_at_key(path, 1, "corner");
  CHECK(m.distance == doctest::Approx(3.0));
  CHECK(build_markers(path, {m}).ok());
}
