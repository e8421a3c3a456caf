#include "hardening_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "pathrail/path/path_builder.hpp"
#include "random_paths.hpp"

namespace hardening {

using namespace pathrail;

const KindCase kKindCases[] = {
    {"catmull-rom uniform", PathKind::kCatmullRom, 0.0, false},
    {"catmull-rom centripetal", PathKind::kCatmullRom, 0.5, false},
    {"catmull-rom chordal", PathKind::kCatmullRom, 1.0, false},
    {"catmull-rom times", PathKind::kCatmullRom, 0.5, true},
    {"hermite", PathKind::kHermite, 0.0, false},
    {"hermite times", PathKind::kHermite, 0.0, true},
    {"bezier", PathKind::kBezier, 0.0, false},
    {"bspline", PathKind::kBSpline, 0.0, false},
    {"linear", PathKind::kLinear, 0.0, false},
    {"step", PathKind::kStep, 0.0, true},
};
const std::size_t kKindCaseCount = sizeof(kKindCases) / sizeof(kKindCases[0]);

const char* const kModeNames[] = {"rmf",  "tangent",    "look-at", "look-at-rail",
                                  "keys", "keys-cubic", "profile", "follow"};

namespace {

RawPath seeded_path(const KindCase& c, bool closed, pathrail_test::Random& rng) {
  RawPath raw;
  raw.name = "path";
  raw.kind = c.kind;
  raw.closed = closed;
  const int keys = 7;
  const int points = c.kind == PathKind::kBezier ? (closed ? 3 * 4 : 3 * 4 + 1) : keys;
  for (int i = 0; i < points; ++i) raw.points.push_back(pathrail_test::random_point(rng, 10.0));
  if (c.kind == PathKind::kCatmullRom) {
    raw.alpha = c.alpha;
    raw.alpha_given = !c.timed;
  }
  if (c.kind == PathKind::kHermite)
    for (int i = 0; i < points; ++i) raw.tangents.push_back(pathrail_test::random_point(rng, 6.0));
  if (c.timed) {
    double t = pathrail_test::uniform(rng, -2.0, 2.0);
    for (std::size_t i = 0; i < raw.knot_count(); ++i) {
      raw.times.push_back(t);
      t += pathrail_test::uniform(rng, 0.2, 2.0);
    }
  }
  return raw;
}

RawRail base_rail(const char* name, OrientationMode mode, double length) {
  RawRail r;
  r.name = name;
  r.path = "path";
  r.orientation.mode = mode;
  r.has_camera = true;
  if (length > 0.0) {
    r.roll = {{0.0, 0.0}, {0.4 * length, 0.5}, {0.9 * length, -0.3}};
    r.scale = {{0.0, {1, 1, 1}}, {0.5 * length, {2, 0.5, 1}}};
    r.camera.yfov_keys = {{0.0, 0.6}, {0.7 * length, 1.0}};
  } else {
    r.roll = {{0.0, 0.2}};
    r.scale = {{0.0, {1, 2, 1}}};
    r.camera.yfov_keys = {{0.0, 0.7}};
  }
  return r;
}

}  // namespace

GoldenSet make_golden_set(std::size_t kind_index, bool closed) {
  const KindCase& c = kKindCases[kind_index];
  pathrail_test::Random rng(9000 + 2 * kind_index + (closed ? 1 : 0));
  std::vector<RawPath> paths = {seeded_path(c, closed, rng)};
  RawPath line;
  line.name = "line";
  line.kind = PathKind::kLinear;
  line.points = {{-5, 2, 0}, {5, 2, -10}, {6, 9, -12}};
  paths.push_back(line);

  Result<BakedPath> baked = build_path(paths[0]);
  INFO(std::string(c.name), closed ? " closed: " : " open: ", baked.status().to_string());
  REQUIRE(baked.ok());
  const double length = baked->length();
  const std::size_t knots = baked->knots().size();
  const bool step = c.kind == PathKind::kStep;

  std::vector<RawRail> rails;
  RawRail rmf = base_rail("rmf", OrientationMode::kRmf, length);
  rmf.timing.mode = TimingMode::kSpeed;
  rmf.timing.speed = 1.7;
  rmf.wrap = WrapMode::kLoop;
  rails.push_back(rmf);

  RawRail tangent = base_rail("tangent", OrientationMode::kTangent, length);
  tangent.timing.mode = TimingMode::kDuration;
  tangent.timing.duration = 6.0;
  REQUIRE(parse_ease_name("ease-in-out", &tangent.timing.ease));
  tangent.orientation.forward = ForwardAxis::kPosX;
  tangent.orientation.up = {0, 0, 1};
  rails.push_back(tangent);

  RawRail look_at = base_rail("look-at", OrientationMode::kLookAt, length);
  look_at.timing.mode = TimingMode::kSpeed;
  look_at.timing.speed = 2.3;
  look_at.timing.start = 0.25;
  look_at.wrap = WrapMode::kPingPong;
  look_at.orientation.has_target = true;
  look_at.orientation.target = {1, 8, 2};
  rails.push_back(look_at);

  RawRail look_at_rail = base_rail("look-at-rail", OrientationMode::kLookAt, length);
  look_at_rail.timing.mode = TimingMode::kDistanceKeys;
  look_at_rail.timing.distance_keys = {{0.0, 0.0}, {2.0, 0.4 * length}, {5.0, length}};
  look_at_rail.orientation.target_rail = "subject";
  look_at_rail.orientation.forward = ForwardAxis::kNegY;
  rails.push_back(look_at_rail);

  RawRail keys = base_rail("keys", OrientationMode::kKeys, length);
  keys.wrap = WrapMode::kLoop;
  for (std::size_t i = 0; i < knots; ++i) {
    const double a = 0.4 * static_cast<double>(i);
    keys.orientation.rotations.push_back(glm::angleAxis(a, glm::normalize(glm::dvec3(1, 2, 0.5 * static_cast<double>(i)))));
  }
  if (closed) keys.orientation.rotations.back() = keys.orientation.rotations.front();
  rails.push_back(keys);
  keys.name = "keys-cubic";
  keys.orientation.interpolation = RotationInterpolation::kCubic;
  keys.wrap = WrapMode::kPingPong;
  rails.push_back(keys);

  // Timings with state baked at build time: a speed profile (curvature-limited when open, S-curve
  // when closed) and an auto-dolly following the subject.
  RawRail profile = base_rail("profile", OrientationMode::kRmf, length);
  profile.timing.mode = TimingMode::kProfile;
  profile.timing.max_speed = 3.0;
  profile.timing.max_acceleration = 2.0;
  if (closed) {
    profile.timing.has_max_jerk = true;
    profile.timing.max_jerk = 5.0;
    profile.wrap = WrapMode::kLoop;
  } else {
    profile.timing.has_max_lateral_acceleration = true;
    profile.timing.max_lateral_acceleration = 4.0;
  }
  rails.push_back(profile);

  RawRail follow = base_rail("follow", OrientationMode::kTangent, length);
  follow.timing.mode = TimingMode::kFollow;
  follow.timing.target_rail = "subject";
  follow.timing.smoothing_time = 0.3;
  follow.timing.has_rate = true;
  follow.timing.rate = 60.0;
  rails.push_back(follow);

  RawRail subject;
  subject.name = "subject";
  subject.path = "line";
  subject.timing.mode = TimingMode::kDuration;
  subject.timing.duration = 4.0;
  subject.wrap = WrapMode::kPingPong;
  rails.push_back(subject);

  if (step)  // a step path takes only keys timing
    for (std::size_t i = 0; i < kModeCount; ++i) rails[i].timing = RailTiming{};

  Result<RailSet> built = build_rail_set(paths, rails);
  INFO(built.status().to_string());
  REQUIRE(built.ok());
  return GoldenSet{std::string(c.name) + (closed ? " closed" : " open"), std::move(built).value()};
}

std::vector<GoldenSet> make_all_golden_sets() {
  std::vector<GoldenSet> sets;
  for (std::size_t i = 0; i < kKindCaseCount; ++i)
    for (bool closed : {false, true}) sets.push_back(make_golden_set(i, closed));
  return sets;
}

double frame_start(const BakedRail& rail) { return rail.start_time() - 0.5; }
double frame_fps(const BakedRail& rail) {
  return static_cast<double>(kFramesPerRail) / (2.2 * std::max(rail.duration(), 0.1) + 1.0);
}

std::vector<RailSample> reference_frames(const RailSet& set, std::size_t mode) {
  std::vector<RailSample> out(kFramesPerRail);
  const BakedRail& rail = set.rails()[mode];
  for (std::size_t k = 0; k < kFramesPerRail; ++k) out[k] = set.sample(mode, frame_time(rail, k), nullptr, SampleFields::kVelocities);
  return out;
}

static_assert(sizeof(RailSample) == 21 * sizeof(double), "RailSample is all doubles, no padding (the hash reads its bytes)");

std::uint64_t hash_frames(const std::vector<RailSample>& frames) {
  return fnv1a(frames.data(), frames.size() * sizeof(RailSample));
}

}  // namespace hardening
