// Rails on one path share one baked path and one frame table: by address and by reference count,
// and they sample as rails baked one by one (bit for bit), and within 1e-12 of rails carrying frames
// seeded by their own up (the pre-sharing bake, rebuilt here as the oracle). Building a selection
// builds the rails asked for and what they follow or look at, and samples as the full set does.
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "fixtures/random.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_fixtures::Random;
using pathrail_fixtures::uniform;

namespace {

RawPath random_shared_path(Random& rng, int index) {
  RawPath raw;
  raw.name = "track";
  const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kLinear, PathKind::kBSpline, PathKind::kHermite};
  raw.kind = kinds[index % 4];
  raw.closed = raw.kind != PathKind::kHermite && (index / 4) % 2 == 1;
  const int n = 3 + index % 6;
  for (int i = 0; i < n; ++i) raw.points.push_back({uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10)});
  return raw;
}

// A rail of orientation `mode` with a random up and forward axis; keys orientation gets one
// rotation per knot.
RawRail random_rail_on(Random& rng, const std::string& name, OrientationMode mode, std::size_t knots) {
  RawRail rail;
  rail.name = name;
  rail.path = "track";
  rail.timing.mode = TimingMode::kDuration;
  rail.timing.duration = uniform(rng, 1, 5);
  rail.wrap = static_cast<WrapMode>(static_cast<int>(uniform(rng, 0, 2.999)));
  rail.orientation.mode = mode;
  rail.orientation.up = {uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
  rail.orientation.forward = static_cast<ForwardAxis>(static_cast<int>(uniform(rng, 0, 5.999)));
  if (mode == OrientationMode::kLookAt) {
    rail.orientation.has_target = true;
    rail.orientation.target = {uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -20, 20)};
  }
  if (mode == OrientationMode::kKeys) {
    for (std::size_t k = 0; k < knots; ++k) {
      const glm::dvec3 axis = glm::normalize(glm::dvec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)) + 1e-3);
      rail.orientation.rotations.push_back(glm::angleAxis(uniform(rng, -3, 3), axis));
    }
  }
  return rail;
}

// The path baked once, to be shared.
std::shared_ptr<const BakedPath> shared_bake(const RawPath& raw) {
  Result<BakedPath> built = build_path(raw);
  REQUIRE(built.ok());
  return std::make_shared<const BakedPath>(std::move(built).value());
}

// The distance between two rotations as quaternions, q and -q being one rotation.
double rotation_gap(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat d = a - b, s = a + b;
  return std::sqrt(std::fmin(glm::dot(d, d), glm::dot(s, s)));
}

// The rotation as rails computed it with frames seeded by their own up (no roll keys here): rmf
// the frame itself, tangent and look-at the frame's up as their fallback where `up` is parallel.
glm::dquat pre_sharing_rotation(const RailOrientation& o, const RotationMinimizingFrames& own, SegmentLocation at,
                                double distance, const glm::dvec3& position, const glm::dvec3& tangent) {
  const glm::dvec3 normal = own.normal_at(at, distance, position, tangent);
  switch (o.mode) {
    case OrientationMode::kRmf: return frame_rotation(tangent, normal, o.forward);
    case OrientationMode::kTangent: return frame_rotation(tangent, perpendicular_up(tangent, o.up, normal), o.forward);
    default: {
      const glm::dvec3 aim = o.target - position;
      const double length = glm::length(aim);
      const glm::dvec3 forward = length > 1e-12 * std::fmax(1.0, glm::length(position)) ? aim / length : tangent;
      return frame_rotation(forward, perpendicular_up(forward, o.up, normal), o.forward);
    }
  }
}

const OrientationMode kModes[] = {OrientationMode::kRmf, OrientationMode::kTangent, OrientationMode::kLookAt,
                                  OrientationMode::kKeys};

}  // namespace

TEST_CASE("rails on one path share one baked path and one frame table (by address and reference count)") {
  Random rng(1218);
  const RawPath raw = random_shared_path(rng, 0);
  std::vector<RawRail> rails;
  for (int i = 0; i < 40; ++i) rails.push_back(random_rail_on(rng, "r" + std::to_string(i), kModes[i % 4], raw.knot_count()));
  Result<RailSet> set = build_rail_set({raw}, rails);
  REQUIRE(set.ok());
  REQUIRE(set->paths().size() == 1);
  const std::shared_ptr<const BakedPath>& path = set->paths()[0];
  // One BakedPath object: the set's pointer and the 40 rails' (no rail holds a copy).
  CHECK(path.use_count() == 41);
  const RotationMinimizingFrames* table = nullptr;
  long frame_users = 0;
  for (const BakedRail& rail : set->rails()) {
    CHECK(rail.shared_path().get() == path.get());
    CHECK(&rail.path() == path.get());
    if (rail.orientation_mode() == OrientationMode::kKeys) {
      CHECK(rail.frames().table() == nullptr);  // keys orientation bakes no frames
      continue;
    }
    if (!table) table = rail.frames().table().get();
    CHECK(rail.frames().table().get() == table);
    ++frame_users;
  }
  REQUIRE(table != nullptr);
  CHECK(frame_users == 30);
  CHECK(set->rails()[0].frames().table().use_count() == 30);  // one table, held by its 30 rails only
}

TEST_CASE("a path no built rail uses is not baked; two paths are baked once each") {
  Random rng(7);
  RawPath a = random_shared_path(rng, 1), b = random_shared_path(rng, 2), unused = random_shared_path(rng, 3);
  a.name = "a";
  b.name = "b";
  unused.name = "unused";
  std::vector<RawRail> rails;
  for (int i = 0; i < 6; ++i) {
    rails.push_back(random_rail_on(rng, "r" + std::to_string(i), OrientationMode::kRmf, 0));
    rails.back().path = i % 2 ? "a" : "b";
  }
  Result<RailSet> set = build_rail_set({a, unused, b}, rails);
  REQUIRE(set.ok());
  REQUIRE(set->paths().size() == 2);
  CHECK(set->paths()[0].use_count() == 4);
  CHECK(set->paths()[1].use_count() == 4);
  CHECK(set->rails()[1].shared_path() == set->paths()[0]);  // "a", first in file order
  CHECK(set->rails()[0].shared_path() == set->paths()[1]);
}

TEST_CASE("rails built on a shared path sample as rails baked alone, and within 1e-12 of frames seeded by their own up") {
  Random rng(20261219);
  long compared = 0;
  double worst = 0.0;
  for (int index = 0; index < 120; ++index) {
    const RawPath raw = random_shared_path(rng, index);
    std::vector<RawRail> rails;
    for (int i = 0; i < 8; ++i) {
      rails.push_back(random_rail_on(rng, "r" + std::to_string(i), kModes[i % 4], raw.knot_count()));
      std::vector<glm::dquat>& keys = rails.back().orientation.rotations;
      if (raw.closed && !keys.empty()) keys.back() = keys.front();  // a loop ends in its first pose
    }
    Result<RailSet> set = build_rail_set({raw}, rails);
    INFO("path ", index, ": ", set.status().to_string());
    REQUIRE(set.ok());
    const BakedPath& path = *set->paths()[0];
    for (std::size_t i = 0; i < rails.size(); ++i) {
      Result<BakedRail> alone = build_rail(rails[i], raw);
      REQUIRE(alone.ok());
      const BakedRail& shared = set->rails()[i];
      const RotationMinimizingFrames own(path, rails[i].orientation.up);  // the pre-sharing bake
      for (int q = 0; q <= 40; ++q) {
        const double t = shared.duration() * q / 40.0;
        const RailSample a = shared.sample(t, SampleFields::kVelocities), b = alone->sample(t, SampleFields::kVelocities);
        CHECK(a.transform.rotation == b.transform.rotation);
        CHECK(a.transform.position == b.transform.position);
        if (rails[i].orientation.mode == OrientationMode::kKeys) continue;  // no frames: equal above
        const SegmentLocation at = path.locate_distance(a.distance);
        const glm::dvec3 position = path.position(at), tangent = path.unit_tangent(at);
        if (tangent == glm::dvec3(0.0)) continue;
        const glm::dquat expected = pre_sharing_rotation(rails[i].orientation, own, at, a.distance, position, tangent);
        const double gap = rotation_gap(a.transform.rotation, expected);
        worst = std::fmax(worst, gap);
        CHECK(gap <= 1e-12);
        ++compared;
      }
    }
  }
  CHECK(compared == 120 * 6 * 41);
  MESSAGE("largest rotation difference from frames seeded by the rail's own up: ", worst);
}

TEST_CASE("where up is parallel to the direction, tangent and look-at rails take the shared frames' up as their own frames gave it") {
  // A path that climbs straight along +Y, then turns: with up +Y (and -Y) the tangent is parallel
  // to up on the climb, so the rotation-minimizing frame's up is used there.
  RawPath raw;
  raw.name = "track";
  raw.kind = PathKind::kLinear;
  raw.points = {{0, 0, 0}, {0, 10, 0}, {5, 10, 3}};
  const auto path = shared_bake(raw);
  const auto table = make_frame_table(*path);
  for (const glm::dvec3 up : {glm::dvec3(0, 1, 0), glm::dvec3(0, -2, 0)}) {
    for (const OrientationMode mode : {OrientationMode::kTangent, OrientationMode::kLookAt}) {
      RawRail rail;
      rail.name = "r";
      rail.path = "track";
      rail.timing.mode = TimingMode::kDuration;
      rail.timing.duration = 2.0;
      rail.orientation.mode = mode;
      rail.orientation.up = up;
      rail.orientation.has_target = mode == OrientationMode::kLookAt;
      rail.orientation.target = {0, 20, 0};  // straight above the climb: the aim is parallel to up too
      Result<BakedRail> baked = build_rail(rail, path, table);
      REQUIRE(baked.ok());
      const RotationMinimizingFrames own(*path, up);
      int fallbacks = 0;
      for (int q = 0; q <= 20; ++q) {
        const RailSample s = baked->sample(q * 0.1, SampleFields::kVelocities);
        const SegmentLocation at = path->locate_distance(s.distance);
        const glm::dvec3 position = path->position(at), tangent = path->unit_tangent(at);
        const glm::dquat expected = pre_sharing_rotation(rail.orientation, own, at, s.distance, position, tangent);
        CHECK(rotation_gap(s.transform.rotation, expected) <= 1e-12);
        const glm::dvec3 direction = mode == OrientationMode::kTangent ? tangent : glm::normalize(rail.orientation.target - position);
        fallbacks += !has_perpendicular_up(direction, up);
      }
      CHECK(fallbacks >= 5);  // the climb is sampled
    }
  }
}

TEST_CASE("build_rail on a shared path and frame table: no copy, no second table; a null path is refused") {
  RawPath raw;
  raw.name = "track";
  raw.kind = PathKind::kCatmullRom;
  raw.points = {{0, 0, 0}, {4, 1, 0}, {8, 0, 3}, {12, 2, 1}};
  const auto path = shared_bake(raw);
  const auto table = make_frame_table(*path);
  Random rng(3);
  std::vector<BakedRail> rails;
  for (int i = 0; i < 5; ++i) {
    Result<BakedRail> rail = build_rail(random_rail_on(rng, "r", OrientationMode::kRmf, 0), path, table);
    REQUIRE(rail.ok());
    CHECK(rail->shared_path() == path);
    CHECK(rail->frames().table() == table);
    rails.push_back(std::move(rail).value());
  }
  CHECK(path.use_count() == 6);
  CHECK(table.use_count() == 6);
  // Without a table, the rail bakes its own for the shared path.
  Result<BakedRail> own = build_rail(random_rail_on(rng, "r", OrientationMode::kTangent, 0), path);
  REQUIRE(own.ok());
  CHECK(own->frames().table() != nullptr);
  CHECK(own->frames().table() != table);
  Result<BakedRail> none = build_rail(random_rail_on(rng, "r", OrientationMode::kRmf, 0), nullptr);
  REQUIRE_FALSE(none.ok());
  CHECK(none.status().code() == ErrorCode::kMissingField);
  CHECK(none.status().location() == "path");
  // A frame table of another path does not fit: refused, not read out of its bounds.
  RawPath other = raw;
  other.points.push_back({16, 0, 0});
  const auto other_path = shared_bake(other);
  Result<BakedRail> misfit = build_rail(random_rail_on(rng, "r", OrientationMode::kRmf, 0), path, make_frame_table(*other_path));
  REQUIRE_FALSE(misfit.ok());
  CHECK(misfit.status().code() == ErrorCode::kOutOfRange);
  CHECK(misfit.status().location() == "frames");
  CHECK(table->fits(*path));
  CHECK_FALSE(table->fits(*other_path));
  // The rail is validated against the shared path: a roll key beyond its length.
  RawRail beyond = random_rail_on(rng, "r", OrientationMode::kRmf, 0);
  beyond.roll = {{0.0, 0.0}, {path->length() * 2.0, 1.0}};
  Result<BakedRail> refused = build_rail(beyond, path, table);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.status().location() == "roll/1/0");
}

TEST_CASE("building a selection builds the rails asked for and what they follow or look at, sampling as the full set") {
  RawPath raw;
  raw.name = "track";
  raw.kind = PathKind::kCatmullRom;
  raw.points = {{0, 0, 0}, {10, 2, 0}, {20, 0, 4}, {30, 3, 1}, {40, 0, 0}};
  Random rng(11);
  std::vector<RawRail> rails;
  for (int i = 0; i < 6; ++i) rails.push_back(random_rail_on(rng, "r" + std::to_string(i), OrientationMode::kRmf, 0));
  // r4 looks at r1; r1 follows r3; r5 follows r0.
  rails[4].orientation.mode = OrientationMode::kLookAt;
  rails[4].orientation.target_rail = "r1";
  rails[1].timing.mode = TimingMode::kFollow;
  rails[1].timing.target_rail = "r3";
  rails[1].wrap = WrapMode::kClamp;
  rails[5].timing.mode = TimingMode::kFollow;
  rails[5].timing.target_rail = "r0";
  rails[5].wrap = WrapMode::kClamp;
  Result<RailSet> full = build_rail_set({raw}, rails);
  REQUIRE(full.ok());
  Result<RailSet> some = build_rail_set({raw}, rails, std::vector<std::size_t>{4});
  REQUIRE(some.ok());
  REQUIRE(some->rails().size() == 3);  // r1, r3, r4 in file order
  const std::size_t expected_files[] = {1, 3, 4};
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(some->file_index(k) == expected_files[k]);
    CHECK(some->rails()[k].name() == rails[expected_files[k]].name);
  }
  CHECK(some->rails()[2].target_rail_index() == 0);  // r1 within the selection
  CHECK(some->rails()[0].follow_rail_index() == 1);  // r3 within the selection
  for (int q = -5; q <= 60; ++q) {
    const double t = q * 0.1;
    for (std::size_t k = 0; k < 3; ++k) {
      const RailSample a = some->sample(k, t, nullptr, SampleFields::kVelocities), b = full->sample(expected_files[k], t, nullptr, SampleFields::kVelocities);
      CHECK(a.transform.position == b.transform.position);
      CHECK(a.transform.rotation == b.transform.rotation);
      CHECK(a.angular_velocity == b.angular_velocity);
    }
  }
  const Result<RailSet> out_of_range = build_rail_set({raw}, rails, std::vector<std::size_t>{2, 9});
  REQUIRE_FALSE(out_of_range.ok());
  CHECK(out_of_range.status().code() == ErrorCode::kOutOfRange);
  CHECK(out_of_range.status().location() == "rails/1");
  // An error in a rail that is not built does not stop the selection; building it reports it.
  rails[2].roll = {{0.0, 0.0}, {1e9, 1.0}};
  CHECK(build_rail_set({raw}, rails, std::vector<std::size_t>{0}).ok());
  const Result<RailSet> refused = build_rail_set({raw}, rails);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.status().location() == "/rails/2/roll/1/0");
}

TEST_CASE("Threads building and sampling rails on one shared path and frame table agree bit for bit") {
  // The path and its table are immutable once built: threads share them while they build rails on
  // them (taking references) and sample, with no lock.
  RawPath raw;
  raw.name = "track";
  raw.kind = PathKind::kCatmullRom;
  raw.closed = true;
  raw.points = {{0, 0, 0}, {10, 2, 0}, {20, 0, 4}, {30, 3, 1}, {15, -5, 2}};
  const auto path = shared_bake(raw);
  const auto table = make_frame_table(*path);
  Random rng(99);
  std::vector<RawRail> rails;
  for (int i = 0; i < 32; ++i) rails.push_back(random_rail_on(rng, "r" + std::to_string(i), kModes[i % 3], 0));
  // One thread's answer: every rail built and sampled in turn.
  auto run = [&](std::size_t first, std::size_t step, std::vector<glm::dquat>* out) {
    for (std::size_t i = first; i < rails.size(); i += step) {
      Result<BakedRail> rail = build_rail(rails[i], path, table);
      if (!rail.ok()) return;
      for (int q = 0; q < 50; ++q) (*out)[i * 50 + static_cast<std::size_t>(q)] = rail->sample(q * 0.1, SampleFields::kVelocities).transform.rotation;
    }
  };
  std::vector<glm::dquat> alone(rails.size() * 50), threaded(rails.size() * 50);
  run(0, 1, &alone);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 4; ++t) threads.emplace_back(run, t, 4, &threaded);
  for (std::thread& t : threads) t.join();
  CHECK(alone == threaded);
  CHECK(path.use_count() == 1);  // every rail gone: only this test holds the path
  CHECK(table.use_count() == 1);
}
