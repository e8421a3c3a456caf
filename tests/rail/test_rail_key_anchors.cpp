// Roll, scale and yfov keys and markers anchored at a knot or at a fraction of the length: they
// sample bit for bit like distance keys at the distances they resolve to, their rules name the
// key and field, and remap_knot_anchors() keeps knot keys on their knots when a path is edited.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>

#include "pathrail/rail/key_anchors.hpp"
#include "pathrail/rail/rail_check.hpp"
#include "random_paths.hpp"
#include "rail_helpers.hpp"

using namespace pathrail;
using namespace rails_test;
using pathrail_test::property_count;
using pathrail_test::Random;
using pathrail_test::uniform;
using pathrail_test::uniform_int;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const glm::dvec3& a, const glm::dvec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
bool same_bits(const glm::dquat& a, const glm::dquat& b) {
  return same_bits(a.w, b.w) && same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// One key's anchor and, written out here, the distance it should land at.
struct Placed {
  KeyAnchor anchor;
  double at = 0.0;
};

Placed random_placement(Random& rng, const BakedPath& path) {
  const std::vector<double>& knots = path.cumulative_lengths();
  const double length = path.length();
  switch (uniform_int(rng, 0, 2)) {
    case 0: {
      const std::size_t k = static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(knots.size()) - 1));
      return {KeyAnchor::at_knot(k), knots[k]};
    }
    case 1: {
      const int end = uniform_int(rng, 0, 5);  // sometimes exactly at an end
      const double r = end == 0 ? 0.0 : end == 1 ? 1.0 : uniform(rng, 0.0, 1.0);
      return {KeyAnchor::at_ratio(r), r * length};
    }
    default: return {KeyAnchor::at_distance(), uniform(rng, 0.0, length)};
  }
}

// Up to `count` keys placed at random, strictly increasing where they land.
std::vector<Placed> random_placements(Random& rng, const BakedPath& path, int count) {
  std::vector<Placed> all;
  for (int i = 0; i < count; ++i) all.push_back(random_placement(rng, path));
  std::sort(all.begin(), all.end(), [](const Placed& a, const Placed& b) { return a.at < b.at; });
  std::vector<Placed> kept;
  for (const Placed& p : all)
    if (kept.empty() || p.at > kept.back().at) kept.push_back(p);
  return kept;
}

// The anchored rail and its twin with every key written at the distance it lands at.
struct Twins {
  RawRail anchored, distances;
};

template <typename Value, typename Make>
void add_keys(const std::vector<Placed>& placed, Make make, std::vector<std::pair<double, Value>>* anchored_keys,
              std::vector<KeyAnchor>* anchors, std::vector<std::pair<double, Value>>* distance_keys) {
  for (const Placed& p : placed) {
    const Value v = make();
    anchored_keys->emplace_back(p.anchor.kind == KeyAnchor::Kind::kDistance ? p.at : 0.0, v);
    anchors->push_back(p.anchor);
    distance_keys->emplace_back(p.at, v);
  }
}

Twins random_twins(Random& rng, const BakedPath& path) {
  Twins t;
  RawRail& a = t.anchored;
  a = speed_rail();
  a.timing.mode = TimingMode::kDuration;
  a.timing.duration = 1.0;
  a.wrap = static_cast<WrapMode>(uniform_int(rng, 0, 2));
  a.has_camera = true;
  t.distances = a;
  RawRail& d = t.distances;
  add_keys(random_placements(rng, path, uniform_int(rng, 1, 6)), [&] { return uniform(rng, -3.0, 3.0); }, &a.roll,
           &a.roll_anchors, &d.roll);
  add_keys(random_placements(rng, path, uniform_int(rng, 1, 5)),
           [&] { return glm::dvec3(uniform(rng, 0.1, 3.0), uniform(rng, 0.1, 3.0), uniform(rng, 0.1, 3.0)); }, &a.scale,
           &a.scale_anchors, &d.scale);
  add_keys(random_placements(rng, path, uniform_int(rng, 1, 5)), [&] { return uniform(rng, 0.2, 2.5); },
           &a.camera.yfov_keys, &a.camera.yfov_anchors, &d.camera.yfov_keys);
  for (const Placed& p : random_placements(rng, path, uniform_int(rng, 0, 4))) {
    RailMarker m{"m", p.at, std::nullopt};
    d.markers.push_back(m);
    if (p.anchor.kind == KeyAnchor::Kind::kKnot) m.key = p.anchor.knot;
    if (p.anchor.kind == KeyAnchor::Kind::kRatio) m.ratio = p.anchor.ratio;
    if (p.anchor.kind != KeyAnchor::Kind::kDistance) m.distance = 0.0;
    a.markers.push_back(m);
  }
  return t;
}

BakedRail built_on(const RawRail& raw, const std::shared_ptr<const BakedPath>& path) {
  Result<BakedRail> built = build_rail(raw, path);
  INFO(built.status().to_string());
  REQUIRE(built.ok());
  return std::move(built).value();
}

// Every sample of both rails equal bit for bit (rotation carries the roll), and their markers.
void check_same_samples(const BakedRail& a, const BakedRail& b) {
  for (int k = -2; k <= 202; ++k) {
    const double t = k / 200.0;
    const RailSample sa = a.sample(t, SampleFields::kVelocities), sb = b.sample(t, SampleFields::kVelocities);
    CAPTURE(t);
    CHECK(same_bits(sa.transform.rotation, sb.transform.rotation));
    CHECK(same_bits(sa.transform.scale, sb.transform.scale));
    CHECK(same_bits(sa.yfov, sb.yfov));
  }
  REQUIRE(a.markers().size() == b.markers().size());
  for (std::size_t i = 0; i < a.markers().size(); ++i) {
    CHECK(same_bits(a.markers().marker(i).distance, b.markers().marker(i).distance));
  }
}

RawRail scale_rail() {
  RawRail r = speed_rail();
  r.has_camera = true;
  return r;
}

// Scale keys at knots 1 and 3 (values 2 and 4) and a distance key, yfov keys at knots 1 and 3, a
// knot marker at 3 and a ratio marker.
RawRail knot_keyed_rail() {
  RawRail r = scale_rail();
  r.scale = {{0.0, glm::dvec3(1.0)}, {0.0, glm::dvec3(2.0)}, {0.0, glm::dvec3(4.0)}};
  r.scale_anchors = {KeyAnchor::at_distance(), KeyAnchor::at_knot(1), KeyAnchor::at_knot(3)};
  r.camera.yfov_keys = {{0.0, 0.5}, {0.0, 1.5}};
  r.camera.yfov_anchors = {KeyAnchor::at_knot(1), KeyAnchor::at_knot(3)};
  r.markers = {{"k3", 0.0, std::size_t{3}}, {"half", 0.0, std::nullopt, 0.5}};
  return r;
}

// x = 0, 1, 2, ... along a line: knot k at distance k.
RawPath line_through(std::vector<double> xs) {
  std::vector<glm::dvec3> points;
  for (const double x : xs) points.push_back({x, 0.0, 0.0});
  return linear_path(points);
}

void check_error(const Status& s, ErrorCode code, const std::string& location) {
  INFO(s.to_string());
  REQUIRE_FALSE(s.ok());
  CHECK(error_code_name(s.code()) == std::string(error_code_name(code)));
  CHECK(s.location() == location);
}

}  // namespace

TEST_SUITE("RailKeyAnchors") {
  TEST_CASE("knot and ratio keys sample bit for bit like distance keys at the distances they resolve to") {
    Random rng(0xA2C40001);
    const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                              PathKind::kLinear};
    const int per_kind = property_count(40);
    int closed = 0, rails = 0;
    for (const PathKind kind : kinds) {
      for (int c = 0; c < per_kind; ++c) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 1, 8);
        if (!raw.validate().ok()) continue;
        const auto path = std::make_shared<const BakedPath>(bake(raw));
        if (!(path->length() > 0.0)) continue;
        closed += path->closed() ? 1 : 0;
        for (int r = 0; r < 3; ++r) {
          const Twins twins = random_twins(rng, *path);
          CAPTURE(c);
          CAPTURE(path_kind_name(kind));
          check_same_samples(built_on(twins.anchored, path), built_on(twins.distances, path));
          ++rails;
        }
      }
    }
    CHECK(rails >= 4 * 3 * per_kind);
    CHECK(closed >= per_kind / 2);  // closed paths (keys periodic over L) are exercised
  }

  TEST_CASE("resolve_keys and resolve_marker_distance place keys at the knot's distance or ratio * L") {
    const BakedPath path = bake(line_through({0, 1, 3, 6}));
    const std::vector<std::pair<double, double>> keys = {{0.5, 1.0}, {0.0, 2.0}, {0.0, 3.0}};
    const std::vector<KeyAnchor> anchors = {KeyAnchor::at_distance(), KeyAnchor::at_knot(2), KeyAnchor::at_ratio(0.75)};
    const auto placed = resolve_keys(keys, anchors, path);
    REQUIRE(placed.size() == 3);
    CHECK(placed[0] == std::pair<double, double>(0.5, 1.0));
    CHECK(placed[1].first == path.cumulative_lengths()[2]);
    CHECK(placed[2].first == 0.75 * path.length());
    CHECK(resolve_keys(keys, {}, path) == keys);
    CHECK(anchor_distance(KeyAnchor::at_knot(99), 0.0, path) == path.length());  // past the end: the last knot
    CHECK(resolve_marker_distance({"m", 0.0, std::nullopt, 1.0}, path) == path.length());
    CHECK(resolve_marker_distance({"m", 0.0, std::size_t{1}}, path) == path.cumulative_lengths()[1]);
    CHECK(resolve_marker_distance({"m", 2.5, std::nullopt}, path) == 2.5);
  }

  TEST_CASE("anchor rules without the path name the key and field") {
    RawRail r = scale_rail();
    r.roll = {{0.0, 0.1}, {0.0, 0.2}};
    r.roll_anchors = {KeyAnchor::at_knot(0)};
    check_error(r.validate(), ErrorCode::kBadCount, "roll");
    r.roll_anchors = {KeyAnchor::at_knot(0), KeyAnchor::at_ratio(1.5)};
    check_error(r.validate(), ErrorCode::kOutOfRange, "roll/1/ratio");
    r.roll_anchors[1] = KeyAnchor::at_ratio(-0.25);
    check_error(r.validate(), ErrorCode::kOutOfRange, "roll/1/ratio");
    r.roll_anchors[1] = KeyAnchor::at_ratio(std::nan(""));
    check_error(r.validate(), ErrorCode::kNotFinite, "roll/1/ratio");
    r.roll_anchors[1] = KeyAnchor::at_ratio(1.0);
    r.roll[0].second = std::nan("");
    check_error(r.validate(), ErrorCode::kNotFinite, "roll/0/value");
    r.roll = {{-1.0, 0.1}, {0.0, 0.2}};  // a distance key among knot and ratio keys keeps its rules
    r.roll_anchors = {KeyAnchor::at_distance(), KeyAnchor::at_ratio(1.0)};
    check_error(r.validate(), ErrorCode::kOutOfRange, "roll/0/0");
    r.roll = {{5.0, 0.1}, {0.0, 0.2}};  // order is checked once placed on the path
    CHECK(r.validate().ok());
    r.roll.clear();
    r.roll_anchors.clear();

    r.scale = {{0.0, glm::dvec3(1.0, 1.0, std::nan(""))}};
    r.scale_anchors = {KeyAnchor::at_knot(1)};
    check_error(r.validate(), ErrorCode::kNotFinite, "scale/0/value/2");
    r.scale.clear();
    r.scale_anchors.clear();

    r.camera.yfov_keys = {{0.0, 0.5}, {0.0, 3.5}};
    r.camera.yfov_anchors = {KeyAnchor::at_knot(0), KeyAnchor::at_knot(1)};
    check_error(r.validate(), ErrorCode::kOutOfRange, "camera/yfov_keys/1/value");
    r.camera.yfov_anchors.clear();  // all distances: today's checks and locations
    r.camera.yfov_keys = {{0.0, 0.5}, {0.0, 0.6}};
    check_error(r.validate(), ErrorCode::kNotIncreasing, "camera/yfov_keys/1/0");
    r.camera.yfov_anchors = {KeyAnchor::at_distance(), KeyAnchor::at_distance()};
    check_error(r.validate(), ErrorCode::kNotIncreasing, "camera/yfov_keys/1/0");
    r.camera.yfov_keys.clear();
    r.camera.yfov_anchors.clear();

    r.markers = {{"both", 0.0, std::size_t{1}, 0.5}};
    check_error(r.validate(), ErrorCode::kUnsupported, "markers/0/ratio");
    r.markers = {{"far", 0.0, std::nullopt, 1.25}};
    check_error(r.validate(), ErrorCode::kOutOfRange, "markers/0/ratio");
    r.markers = {{"nan", 0.0, std::nullopt, std::nan("")}};
    check_error(r.validate(), ErrorCode::kNotFinite, "markers/0/ratio");
    r.markers = {{"ok", -5.0, std::nullopt, 0.0}};  // the distance is not used
    CHECK(r.validate().ok());
  }

  TEST_CASE("anchor rules with the path: knots that exist, placed keys strictly increasing") {
    const RawPath raw = line_through({0, 1, 2, 3});  // knots 0 .. 3
    const BakedPath path = bake(raw);
    RawRail r = scale_rail();
    r.roll = {{0.0, 0.1}, {0.0, 0.2}, {0.0, 0.3}};
    r.roll_anchors = {KeyAnchor::at_knot(0), KeyAnchor::at_ratio(0.5), KeyAnchor::at_knot(4)};
    REQUIRE(r.validate().ok());
    check_error(validate_rail_against_raw_path(r, raw), ErrorCode::kOutOfRange, "roll/2/key");
    check_error(validate_rail_against_path(r, path), ErrorCode::kOutOfRange, "roll/2/key");
    check_error(build_rail_set({raw}, {r}).status(), ErrorCode::kOutOfRange, "/rails/0/roll/2/key");

    r.roll_anchors[2] = KeyAnchor::at_knot(1);  // distance 1 before ratio 0.5 (distance 1.5)
    check_error(validate_rail_against_path(r, path), ErrorCode::kNotIncreasing, "roll/2/key");
    r.roll_anchors[2] = KeyAnchor::at_ratio(0.5);  // the same place twice
    check_error(validate_rail_against_path(r, path), ErrorCode::kNotIncreasing, "roll/2/ratio");
    r.roll = {{0.0, 0.1}, {0.0, 0.2}, {1.0, 0.3}};
    r.roll_anchors[2] = KeyAnchor::at_distance();  // a distance key before the ratio key
    check_error(validate_rail_against_path(r, path), ErrorCode::kNotIncreasing, "roll/2/0");
    r.roll[2].first = 3.5;
    check_error(validate_rail_against_path(r, path), ErrorCode::kOutOfRange, "roll/2/0");
    r.roll[2].first = 3.0;
    CHECK(validate_rail_against_path(r, path).ok());
    CHECK(build_rail(r, line_through({0, 1, 2, 3, 4})).ok());  // on a longer path: 0, 2 and 3

    r.scale = {{0.0, glm::dvec3(1.0)}};
    r.scale_anchors = {KeyAnchor::at_knot(7)};
    check_error(validate_rail_against_raw_path(r, raw), ErrorCode::kOutOfRange, "scale/0/key");
    r.scale_anchors.clear();
    r.camera.yfov_keys = {{0.0, 1.0}};
    r.camera.yfov_anchors = {KeyAnchor::at_knot(9)};
    check_error(validate_rail_against_raw_path(r, raw), ErrorCode::kOutOfRange, "camera/yfov_keys/0/key");
    r.has_camera = false;  // without the camera its keys are not used
    CHECK(validate_rail_against_raw_path(r, raw).ok());
  }

  TEST_CASE("remap_knot_anchors: an inserted knot moves the keys at and after it up by one") {
    RawRail r = knot_keyed_rail();
    r.roll = {{0.0, 0.3}, {2.5, 0.1}};
    r.roll_anchors = {KeyAnchor::at_knot(2), KeyAnchor::at_distance()};
    REQUIRE(remap_knot_anchors(&r, KnotEdit::inserted(2)).ok());
    CHECK(r.scale_anchors[0].kind == KeyAnchor::Kind::kDistance);
    CHECK(r.scale_anchors[1].knot == 1);  // before the inserted knot
    CHECK(r.scale_anchors[2].knot == 4);
    CHECK(r.camera.yfov_anchors[0].knot == 1);
    CHECK(r.camera.yfov_anchors[1].knot == 4);
    CHECK(r.roll_anchors[0].knot == 3);  // at the inserted knot
    CHECK(r.roll[1].first == 2.5);       // distance keys stay
    CHECK(r.markers[0].key == std::optional<std::size_t>(4));
    CHECK(r.markers[1].ratio == std::optional<double>(0.5));

    // Sampled on the edited path (a point inserted between x = 1 and x = 2), the keys sit on the
    // knots they were on: x = 1 and x = 3.
    const RawPath edited = line_through({0, 1, 1.5, 2, 3});
    const BakedRail rail = make_rail(r, edited);
    const std::vector<double>& knots = rail.path().cumulative_lengths();
    CHECK(rail.sample(knots[1], SampleFields::kVelocities).transform.scale == glm::dvec3(2.0));
    CHECK(rail.sample(knots[4], SampleFields::kVelocities).transform.scale == glm::dvec3(4.0));
    CHECK(rail.sample(knots[1], SampleFields::kVelocities).yfov == 0.5);
    CHECK(rail.sample(knots[4], SampleFields::kVelocities).yfov == 1.5);
    CHECK(std::fabs(knots[4] - 3.0) < 1e-12);  // x = 3, the old knot 3
    CHECK(rail.markers().marker(0).distance == knots[4]);
    CHECK(rail.markers().marker(1).distance == 0.5 * rail.path().length());
  }

  TEST_CASE("remap_knot_anchors: a removed knot moves the keys after it down, refuses or drops the keys on it") {
    RawRail r = knot_keyed_rail();
    REQUIRE(remap_knot_anchors(&r, KnotEdit::removed(2)).ok());  // nothing on knot 2
    CHECK(r.scale_anchors[1].knot == 1);
    CHECK(r.scale_anchors[2].knot == 2);
    CHECK(r.camera.yfov_anchors[1].knot == 2);
    CHECK(r.markers[0].key == std::optional<std::size_t>(2));
    const BakedRail rail = make_rail(r, line_through({0, 1, 3}));  // x = 2 removed
    const std::vector<double>& knots = rail.path().cumulative_lengths();
    CHECK(rail.sample(knots[1], SampleFields::kVelocities).transform.scale == glm::dvec3(2.0));
    CHECK(rail.sample(knots[2], SampleFields::kVelocities).transform.scale == glm::dvec3(4.0));
    CHECK(rail.sample(knots[2], SampleFields::kVelocities).yfov == 1.5);

    // Knot 2 now carries scale key 2, yfov key 1 and marker 0: refused at the first, untouched.
    const RawRail before = r;
    check_error(remap_knot_anchors(&r, KnotEdit::removed(2)), ErrorCode::kUnsupported, "scale/2");
    CHECK(r.scale.size() == before.scale.size());
    CHECK(r.scale_anchors[2].knot == 2);
    CHECK(r.camera.yfov_anchors[1].knot == 2);
    r.scale.pop_back();
    r.scale_anchors.pop_back();
    check_error(remap_knot_anchors(&r, KnotEdit::removed(2)), ErrorCode::kUnsupported, "camera/yfov_keys/1");
    r.camera.yfov_keys.pop_back();
    r.camera.yfov_anchors.pop_back();
    check_error(remap_knot_anchors(&r, KnotEdit::removed(2)), ErrorCode::kUnsupported, "markers/0");
    r.roll = {{0.0, 0.1}};
    r.roll_anchors = {KeyAnchor::at_knot(2)};
    check_error(remap_knot_anchors(&r, KnotEdit::removed(2)), ErrorCode::kUnsupported, "roll/0");

    // Asked to, the keys and markers on the removed knot go; the others stay (ratio markers too).
    r = before;
    REQUIRE(remap_knot_anchors(&r, KnotEdit::removed(2, /*drop=*/true)).ok());
    REQUIRE(r.scale.size() == 2);
    CHECK(r.scale_anchors.size() == 2);
    CHECK(r.scale[1].second == glm::dvec3(2.0));
    REQUIRE(r.camera.yfov_keys.size() == 1);
    CHECK(r.camera.yfov_keys[0].second == 0.5);
    REQUIRE(r.markers.size() == 1);
    CHECK(r.markers[0].name == "half");
    CHECK(make_rail(r, line_through({0, 1})).sample(1.0, SampleFields::kVelocities).transform.scale == glm::dvec3(2.0));
  }

  TEST_CASE("remap_knot_anchors leaves distance-only rails alone and refuses what it cannot remap") {
    RawRail r = speed_rail();
    r.roll = {{0.0, 0.1}, {1.0, 0.2}};
    r.markers = {{"d", 1.0, std::nullopt}};
    REQUIRE(remap_knot_anchors(&r, KnotEdit::removed(0)).ok());
    CHECK(r.roll == std::vector<std::pair<double, double>>{{0.0, 0.1}, {1.0, 0.2}});
    CHECK(r.roll_anchors.empty());
    CHECK(r.markers.size() == 1);
    r.roll_anchors = {KeyAnchor::at_knot(0)};
    check_error(remap_knot_anchors(&r, KnotEdit::inserted(0)), ErrorCode::kBadCount, "roll");
    CHECK(r.roll_anchors[0].knot == 0);
    check_error(remap_knot_anchors(nullptr, KnotEdit::inserted(0)), ErrorCode::kMissingField, "");
  }
}
