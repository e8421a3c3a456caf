// RawRail::validate, validate_rail_against_path and the enum names directly (NaN and other values
// a JSON file cannot hold), and the writer's refusals.
#include <cmath>
#include <cstdint>
#include <limits>

#include "json_test_helpers.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_check.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

RawRail base_rail() {
  RawRail r;
  r.name = "r";
  r.path = "p";
  return r;
}

void check_rail_error(const RawRail& r, ErrorCode code, const std::string& location) {
  const Status s = r.validate();
  INFO(s.to_string());
  REQUIRE_FALSE(s.ok());
  CHECK(error_code_name(s.code()) == std::string(error_code_name(code)));
  CHECK(s.location() == location);
}

BakedPath line_of(double length, bool closed = false) {
  RawPath p;
  p.name = "p";
  p.kind = PathKind::kLinear;
  p.closed = closed;
  p.points = {{0, 0, 0}, {length, 0, 0}};
  if (closed) p.points.push_back({length, length, 0});
  Result<BakedPath> b = build_path(p);
  REQUIRE(b.ok());
  return std::move(b).value();
}

void check_write_error(const RailFile& file, ErrorCode code, const std::string& location) {
  const Result<std::string> w = write_rail_json(file);
  INFO(w.status().to_string());
  REQUIRE_FALSE(w.ok());
  CHECK(error_code_name(w.status().code()) == std::string(error_code_name(code)));
  CHECK(w.status().location() == location);
}

RailFile one_line_file() {
  RailFile f;
  RawPath p;
  p.name = "p";
  p.kind = PathKind::kLinear;
  p.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  f.paths.push_back(p);
  f.rails.push_back(base_rail());
  return f;
}

}  // namespace

TEST_SUITE("RailValidate") {
  TEST_CASE("json: every enum name parses back to its value") {
    for (int i = 0; i < 4; ++i) {
      TimingMode m{};
      REQUIRE(parse_timing_mode(timing_mode_name(static_cast<TimingMode>(i)), &m));
      CHECK(static_cast<int>(m) == i);
      OrientationMode o{};
      REQUIRE(parse_orientation_mode(orientation_mode_name(static_cast<OrientationMode>(i)), &o));
      CHECK(static_cast<int>(o) == i);
    }
    for (int i = 0; i < 3; ++i) {
      WrapMode w{};
      REQUIRE(parse_wrap_mode(wrap_mode_name(static_cast<WrapMode>(i)), &w));
      CHECK(static_cast<int>(w) == i);
    }
    for (int i = 0; i < 6; ++i) {
      ForwardAxis a{};
      REQUIRE(parse_forward_axis(forward_axis_name(static_cast<ForwardAxis>(i)), &a));
      CHECK(static_cast<int>(a) == i);
    }
    for (int i = 0; i < 3; ++i) {
      RotationInterpolation r{};
      REQUIRE(parse_rotation_interpolation(rotation_interpolation_name(static_cast<RotationInterpolation>(i)), &r));
      CHECK(static_cast<int>(r) == i);
    }
    CHECK(std::string(forward_axis_name(ForwardAxis::kPosY)) == "+y");
    CHECK(std::string(rotation_interpolation_name(RotationInterpolation::kCubicC1)) == "cubic-c1");
    CHECK(std::string(timing_mode_name(TimingMode::kDistanceKeys)) == "distance-keys");
    CHECK(std::string(wrap_mode_name(WrapMode::kPingPong)) == "ping-pong");
    CHECK(std::string(orientation_mode_name(OrientationMode::kLookAt)) == "look-at");
    TimingMode m{};
    CHECK_FALSE(parse_timing_mode("Speed", &m));
    ForwardAxis a{};
    CHECK_FALSE(parse_forward_axis("z", &a));
  }

  TEST_CASE("json: named eases are the CSS curves") {
    Ease e;
    REQUIRE(parse_ease_name("ease-in", &e));
    CHECK(e.kind == Ease::Kind::kCubicBezier);
    CHECK(e.bezier == std::array<double, 4>{0.42, 0.0, 1.0, 1.0});
    CHECK(e.name == "ease-in");
    REQUIRE(parse_ease_name("ease-out", &e));
    CHECK(e.bezier == std::array<double, 4>{0.0, 0.0, 0.58, 1.0});
    REQUIRE(parse_ease_name("ease-in-out", &e));
    CHECK(e.bezier == std::array<double, 4>{0.42, 0.0, 0.58, 1.0});
    REQUIRE(parse_ease_name("smoothstep", &e));
    CHECK(e.kind == Ease::Kind::kSmoothstep);
    REQUIRE(parse_ease_name("linear", &e));
    CHECK(e.kind == Ease::Kind::kLinear);
    CHECK_FALSE(parse_ease_name("ease", &e));
  }

  TEST_CASE("json: RawRail::validate rejects NaN and bad ranges with relative locations") {
    CHECK(base_rail().validate().ok());
    RawRail r = base_rail();
    r.name.clear();
    check_rail_error(r, ErrorCode::kMissingField, "name");
    r = base_rail();
    r.timing.mode = TimingMode::kSpeed;
    r.timing.speed = kNaN;
    check_rail_error(r, ErrorCode::kNotFinite, "timing/speed");
    r.timing.speed = 1.0;
    r.timing.start = INFINITY;
    check_rail_error(r, ErrorCode::kNotFinite, "timing/start");
    r = base_rail();
    r.timing.mode = TimingMode::kDuration;
    r.timing.duration = 1.0;
    r.timing.ease.kind = Ease::Kind::kCubicBezier;
    r.timing.ease.bezier = {0.5, kNaN, 0.5, 1.0};
    check_rail_error(r, ErrorCode::kNotFinite, "timing/ease/1");
    r = base_rail();
    r.orientation.up = {0, kNaN, 0};
    check_rail_error(r, ErrorCode::kNotFinite, "orientation/up/1");
    r = base_rail();
    r.orientation.mode = OrientationMode::kKeys;
    r.orientation.rotations = {glm::dquat(1, 0, 0, 0), glm::dquat(kNaN, 0, 0, 0)};
    check_rail_error(r, ErrorCode::kNotFinite, "orientation/rotations/1/3");  // w is index 3 in the file
    r.orientation.rotations = {glm::dquat(1.0005, 0, 0, 0)};
    CHECK(r.validate().ok());  // within 1e-3 of unit length
    r.orientation.rotations = {glm::dquat(0, 0, 0, 0)};
    check_rail_error(r, ErrorCode::kOutOfRange, "orientation/rotations/0");
    r = base_rail();
    r.roll = {{0.0, kNaN}};
    check_rail_error(r, ErrorCode::kNotFinite, "roll/0/1");
    r = base_rail();
    r.scale = {{0.0, glm::dvec3(1, 1, kNaN)}};
    check_rail_error(r, ErrorCode::kNotFinite, "scale/0/1/2");
    r = base_rail();
    r.orientation.mode = OrientationMode::kLookAt;
    r.orientation.target_rail = "r";
    check_rail_error(r, ErrorCode::kUnresolvedName, "orientation/target_rail");
    r = base_rail();
    r.has_camera = true;
    r.camera.zfar = kNaN;
    check_rail_error(r, ErrorCode::kNotFinite, "camera/zfar");
  }

  TEST_CASE("json: validate_rail_against_path: lengths, knots, step timing") {
    const BakedPath line = line_of(10.0);
    RawRail r = base_rail();
    r.roll = {{0.0, 0.0}, {10.0 * (1 + 0.5e-9), 1.0}};
    CHECK(validate_rail_against_path(r, line).ok());
    r.roll.back().first = 10.0 * (1 + 2e-9);
    const Status s = validate_rail_against_path(r, line);
    CHECK(s.code() == ErrorCode::kOutOfRange);
    CHECK(s.location() == "roll/1/0");

    r = base_rail();
    r.orientation.mode = OrientationMode::kKeys;
    r.orientation.rotations = {glm::dquat(1, 0, 0, 0), glm::dquat(1, 0, 0, 0)};
    CHECK(validate_rail_against_path(r, line).ok());  // 2 knots
    const BakedPath loop = line_of(10.0, true);       // 3 points closed: 3 segments, 4 knots
    REQUIRE(loop.knots().size() == 4);
    CHECK(validate_rail_against_path(r, loop).code() == ErrorCode::kBadCount);
    r.orientation.rotations = {glm::dquat(1, 0, 0, 0), glm::dquat(0, 1, 0, 0), glm::dquat(0, 0, 1, 0),
                               glm::dquat(-1, 0, 0, 0)};
    CHECK(validate_rail_against_path(r, loop).ok());  // -q is the same rotation
    r.orientation.rotations.back() = glm::dquat(0, 0, 0, 1);
    CHECK(validate_rail_against_path(r, loop).location() == "orientation/rotations/3");
  }

  TEST_CASE("json: validate_rail_against_path checks in one order (shape and length rules interleaved as always); the raw-path check is its shape part") {
    const BakedPath line = line_of(10.0);  // 2 knots
    RawPath raw;
    raw.name = "p";
    raw.kind = PathKind::kLinear;
    raw.points = {{0, 0, 0}, {10, 0, 0}};
    // A distance key beyond L comes before a wrong rotation count (the length rule is first).
    RawRail r = base_rail();
    r.timing.mode = TimingMode::kDistanceKeys;
    r.timing.distance_keys = {{0.0, 0.0}, {1.0, 11.0}};
    r.orientation.mode = OrientationMode::kKeys;
    r.orientation.rotations = {glm::dquat(1, 0, 0, 0)};
    CHECK(validate_rail_against_path(r, line).location() == "timing/keys/1/1");
    CHECK(validate_rail_against_raw_path(r, raw).location() == "orientation/rotations");
    // Markers one by one: marker 0 beyond L before marker 1 at a knot that does not exist.
    r = base_rail();
    r.markers = {RailMarker{"far", 12.0, std::nullopt}, RailMarker{"k", 0.0, std::size_t{5}}};
    CHECK(validate_rail_against_path(r, line).location() == "markers/0/distance");
    CHECK(validate_rail_against_raw_path(r, raw).location() == "markers/1/key");
    // A knot index at the top of size_t does not wrap round into range.
    r.markers = {RailMarker{"huge", 0.0, SIZE_MAX}};
    CHECK(validate_rail_against_raw_path(r, raw).code() == ErrorCode::kOutOfRange);
    CHECK(validate_rail_against_path(r, line).location() == "markers/0/key");
    r = base_rail();
    r.roll = {{0.0, 0.0}};
    r.roll_anchors = {KeyAnchor::at_knot(SIZE_MAX)};
    CHECK(validate_rail_against_raw_path(r, raw).location() == "roll/0/key");
  }

  TEST_CASE("json: the writer refuses non-finite numbers, odd dimensions and bad UTF-8, with the pointer") {
    RailFile f = one_line_file();
    f.paths[0].points[1].z = kNaN;
    check_write_error(f, ErrorCode::kNotFinite, "/paths/0/points/1/2");
    f = one_line_file();
    f.paths[0].times = {0.0, 1.0, INFINITY};
    check_write_error(f, ErrorCode::kNotFinite, "/paths/0/times/2");
    f = one_line_file();
    f.rails[0].timing.mode = TimingMode::kSpeed;
    f.rails[0].timing.speed = -INFINITY;
    check_write_error(f, ErrorCode::kNotFinite, "/rails/0/timing/speed");
    f = one_line_file();
    f.rails[0].orientation.mode = OrientationMode::kKeys;
    f.rails[0].orientation.rotations = {glm::dquat(1, 0, 0, 0), glm::dquat(1, kNaN, 0, 0)};
    check_write_error(f, ErrorCode::kNotFinite, "/rails/0/orientation/rotations/1/0");
    f = one_line_file();
    f.rails[0].has_camera = true;
    f.rails[0].camera.yfov_keys = {{0.0, 0.5}, {kNaN, 0.5}};
    check_write_error(f, ErrorCode::kNotFinite, "/rails/0/camera/yfov_keys/1/0");
    f = one_line_file();
    f.rails[0].scale = {{0.0, glm::dvec3(1, kNaN, 1)}};
    check_write_error(f, ErrorCode::kNotFinite, "/rails/0/scale/0/1/1");
    f = one_line_file();
    f.paths[0].dimensions = 2;
    f.paths[0].points[2].z = 1.0;
    check_write_error(f, ErrorCode::kOutOfRange, "/paths/0/points/2");
    f.paths[0].dimensions = 4;
    check_write_error(f, ErrorCode::kOutOfRange, "/paths/0");
    f = one_line_file();
    f.paths[0].name = "bad\xff";
    check_write_error(f, ErrorCode::kWrongType, "/paths/0/name");
  }
}
