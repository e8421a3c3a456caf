// The `follow` rail timing (auto-dolly) in the rail file: reading every field, write ->
// read round trips bit for bit with and without the optional fields, one test per bad input with its
// exact JSON pointer (missing, unknown and self targets, follow cycles, bad numbers), and unknown
// fields (including `start`, which a follow timing takes from its target) as warnings.
#include <cmath>
#include <string>

#include "json_test_helpers.hpp"
#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/rail/rail_builder.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

const char* kRunner = R"({"name": "runner", "path": "line", "timing": {"mode": "speed", "speed": 2}})";

// A runner and a camera following it with the given timing fields (after mode and target_rail).
std::string follow_file(const std::string& fields, const std::string& target = "runner") {
  return document(line_path(), std::string(kRunner) + R"(, {"name": "camera", "path": "line", "timing": {"mode": "follow", )" +
                                   R"("target_rail": ")" + target + "\"" + (fields.empty() ? "" : ", " + fields) + "}}");
}

}  // namespace

TEST_SUITE("JsonFollowTiming") {
  TEST_CASE("json: follow timing reads every field") {
    ImportReport report;
    const RailFile file =
        expect_ok(follow_file(R"("smoothing_time": 0.25, "max_speed": 3.5, "rate": 90, "window": 4)"), &report);
    CHECK(report.warnings.empty());
    const RailTiming& t = file.rails.at(1).timing;
    CHECK(t.mode == TimingMode::kFollow);
    CHECK(t.target_rail == "runner");
    CHECK(t.smoothing_time == 0.25);
    CHECK(t.has_max_speed);
    CHECK(t.max_speed == 3.5);
    CHECK(t.has_rate);
    CHECK(t.rate == 90.0);
    CHECK(t.has_window);
    CHECK(t.window == 4.0);
    CHECK_FALSE(t.start_given);
    // Only the required fields: the defaults (no cap, 120 Hz, the tracker's window).
    const RailFile defaults = expect_ok(follow_file(R"("smoothing_time": 0)"));
    const RailTiming& d = defaults.rails.at(1).timing;
    CHECK(d.smoothing_time == 0.0);
    CHECK_FALSE(d.has_max_speed);
    CHECK_FALSE(d.has_rate);
    CHECK(d.rate == 120.0);
    CHECK_FALSE(d.has_window);
    CHECK(std::string(timing_mode_name(TimingMode::kFollow)) == "follow");
    TimingMode m = TimingMode::kKeys;
    CHECK(parse_timing_mode("follow", &m));
    CHECK(m == TimingMode::kFollow);
    CHECK_FALSE(parse_timing_mode("Follow", &m));
    // The file builds: the camera's track covers the runner's motion.
    const Result<RailSet> set = build_rail_set(file.paths, file.rails);
    REQUIRE(set.ok());
    CHECK(set.value().rails()[1].duration() == set.value().rails()[0].duration());
    CHECK(set.value().rails()[1].follow_track().rate_hz() == 90.0);
  }

  TEST_CASE("json: follow timing round trips bit for bit") {
    Random rng(0x666f6c6c);
    const int count = property_count(200);
    for (int c = 0; c < count; ++c) {
      RailFile file = expect_ok(document(line_path(), kRunner));
      RawRail r;
      r.name = "camera";
      r.path = "line";
      r.timing.mode = TimingMode::kFollow;
      r.timing.target_rail = "runner";
      r.timing.smoothing_time = uniform_int(rng, 0, 3) == 0 ? 0.0 : std::exp(uniform(rng, -20.0, 5.0));
      r.timing.has_max_speed = uniform_int(rng, 0, 1) == 1;
      if (r.timing.has_max_speed) r.timing.max_speed = std::exp(uniform(rng, -20.0, 20.0));
      r.timing.has_rate = uniform_int(rng, 0, 1) == 1;
      if (r.timing.has_rate) r.timing.rate = std::exp(uniform(rng, -5.0, 10.0));
      r.timing.has_window = uniform_int(rng, 0, 1) == 1;
      if (r.timing.has_window) r.timing.window = uniform_int(rng, 0, 3) == 0 ? 0.0 : std::exp(uniform(rng, -10.0, 10.0));
      file.rails.push_back(r);
      INFO("case ", c);
      const std::string text = check_round_trip(file);  // difference() compares the follow fields
      // Optional fields are written only when given; a follow timing never writes `start`.
      CHECK((text.find("\"max_speed\"") != std::string::npos) == r.timing.has_max_speed);
      CHECK((text.find("\"rate\"") != std::string::npos) == r.timing.has_rate);
      CHECK((text.find("\"window\"") != std::string::npos) == r.timing.has_window);
      CHECK(text.find("\"start\"") == std::string::npos);
    }
  }

  TEST_CASE("json: follow timing errors name the field") {
    const std::string at = "/rails/1/timing/";
    expect_error(document(line_path(), std::string(kRunner) +
                                           R"(, {"name": "camera", "path": "line", "timing": {"mode": "follow", "smoothing_time": 1}})"),
                 ErrorCode::kMissingField, at + "target_rail");
    expect_error(follow_file(""), ErrorCode::kMissingField, at + "smoothing_time");
    expect_error(follow_file(R"("smoothing_time": 1)", "nobody"), ErrorCode::kUnresolvedName, at + "target_rail");
    expect_error(follow_file(R"("smoothing_time": 1)", "camera"), ErrorCode::kUnresolvedName, at + "target_rail");
    // An empty name is the reader's general rule for names (as for a look-at target_rail).
    expect_error(follow_file(R"("smoothing_time": 1)", ""), ErrorCode::kOutOfRange, at + "target_rail");
    expect_error(follow_file(R"("smoothing_time": -1)"), ErrorCode::kOutOfRange, at + "smoothing_time");
    expect_error(follow_file(R"("smoothing_time": "slow")"), ErrorCode::kWrongType, at + "smoothing_time");
    expect_error(follow_file(R"("smoothing_time": 1, "max_speed": 0)"), ErrorCode::kOutOfRange, at + "max_speed");
    expect_error(follow_file(R"("smoothing_time": 1, "max_speed": null)"), ErrorCode::kWrongType, at + "max_speed");
    expect_error(follow_file(R"("smoothing_time": 1, "rate": -60)"), ErrorCode::kOutOfRange, at + "rate");
    expect_error(follow_file(R"("smoothing_time": 1, "rate": 0)"), ErrorCode::kOutOfRange, at + "rate");
    expect_error(follow_file(R"("smoothing_time": 1, "window": -0.5)"), ErrorCode::kOutOfRange, at + "window");
    expect_error(follow_file(R"("smoothing_time": 1, "window": [2])"), ErrorCode::kWrongType, at + "window");
    // A step path takes only keys timing.
    expect_error(document(line_path() + R"(, {"name": "s", "kind": "step", "points": [[0,0,0],[1,0,0]]})",
                          std::string(kRunner) +
                              R"(, {"name": "camera", "path": "s", "timing": {"mode": "follow", "target_rail": "runner", "smoothing_time": 1}})"),
                 ErrorCode::kUnsupported, at + "mode");
    // Follow cycles: two rails following each other.
    expect_error(document(line_path(),
                          R"({"name": "a", "path": "line", "timing": {"mode": "follow", "target_rail": "b", "smoothing_time": 1}},
                             {"name": "b", "path": "line", "timing": {"mode": "follow", "target_rail": "a", "smoothing_time": 1}})"),
                 ErrorCode::kUnsupported, "/rails/1/timing/target_rail");
    // A camera following the runner and looking at it (and the runner looking back) is fine.
    expect_ok(document(line_path(),
                       R"({"name": "runner", "path": "line", "timing": {"mode": "speed", "speed": 2},
                           "orientation": {"mode": "look-at", "target_rail": "camera"}},
                          {"name": "camera", "path": "line", "timing": {"mode": "follow", "target_rail": "runner", "smoothing_time": 1},
                           "orientation": {"mode": "look-at", "target_rail": "runner"}})"));
    // An unknown mode lists follow among the known ones.
    const Failure f = expect_error(document(line_path(), R"({"name": "r", "path": "line", "timing": {"mode": "folow"}})"),
                                   ErrorCode::kUnknownValue, "/rails/0/timing/mode");
    CHECK(f.message().find("follow") != std::string::npos);
  }

  TEST_CASE("json: unknown fields in follow timing are warnings, start included") {
    ImportReport report;
    const RailFile file = expect_ok(follow_file(R"("smoothing_time": 1, "speed": 3, "start": 2)"), &report);
    REQUIRE(report.warnings.size() == 2);
    CHECK(report.warnings[0] == "/rails/1/timing/speed: unknown field");
    CHECK(report.warnings[1] == "/rails/1/timing/start: unknown field");
    CHECK(file.rails.at(1).timing.start == 0.0);
    CHECK_FALSE(file.rails.at(1).timing.start_given);
    // Strict reading makes them errors.
    JsonReadOptions strict;
    strict.strict = true;
    expect_error(follow_file(R"("smoothing_time": 1, "start": 2)"), ErrorCode::kUnsupported, "/rails/1/timing/start", strict);
    // And follow fields in another mode are warnings there.
    ImportReport other;
    expect_ok(document(line_path(), R"({"name": "r", "path": "line", "timing": {"mode": "speed", "speed": 1, "target_rail": "x", "smoothing_time": 2}})"),
              &other);
    REQUIRE(other.warnings.size() == 2);
  }
}
