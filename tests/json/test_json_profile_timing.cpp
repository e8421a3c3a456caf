// The `profile` rail timing in the rail file : reading every field, write -> read round
// trips bit for bit (with and without the optional limits, random limits), and one test per bad
// input with its exact JSON pointer.
#include <cmath>
#include <cstring>
#include <string>

#include "json_test_helpers.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string profile_rail(const std::string& timing_fields) {
  return document(line_path(), R"({"name": "r", "path": "line", "timing": {"mode": "profile", )" + timing_fields + "}}");
}

// The profile fields compared bit for bit (the shared difference() predates them).
void check_same_timing(const RailTiming& a, const RailTiming& b) {
  CHECK(a.mode == b.mode);
  CHECK(same_bits(a.max_speed, b.max_speed));
  CHECK(same_bits(a.max_acceleration, b.max_acceleration));
  CHECK(a.has_max_jerk == b.has_max_jerk);
  CHECK(a.has_max_lateral_acceleration == b.has_max_lateral_acceleration);
  if (a.has_max_jerk) CHECK(same_bits(a.max_jerk, b.max_jerk));
  if (a.has_max_lateral_acceleration) CHECK(same_bits(a.max_lateral_acceleration, b.max_lateral_acceleration));
  CHECK(same_bits(a.start, b.start));
  CHECK(a.start_given == b.start_given);
}

}  // namespace

TEST_SUITE("JsonProfileTiming") {
  TEST_CASE("json: profile timing reads every field") {
    ImportReport report;
    const RailFile file = expect_ok(
        profile_rail(R"("max_speed": 2.5, "max_acceleration": 1.25, "max_jerk": 4, "start": 1.5)"), &report);
    CHECK(report.warnings.empty());
    const RailTiming& t = file.rails.at(0).timing;
    CHECK(t.mode == TimingMode::kProfile);
    CHECK(t.max_speed == 2.5);
    CHECK(t.max_acceleration == 1.25);
    CHECK(t.has_max_jerk);
    CHECK(t.max_jerk == 4.0);
    CHECK_FALSE(t.has_max_lateral_acceleration);
    CHECK(t.start == 1.5);
    const RailFile lateral =
        expect_ok(profile_rail(R"("max_speed": 3, "max_acceleration": 1, "max_lateral_acceleration": 0.5)"));
    CHECK(lateral.rails.at(0).timing.has_max_lateral_acceleration);
    CHECK(lateral.rails.at(0).timing.max_lateral_acceleration == 0.5);
    CHECK_FALSE(lateral.rails.at(0).timing.has_max_jerk);
    CHECK(std::string(timing_mode_name(TimingMode::kProfile)) == "profile");
    TimingMode m = TimingMode::kKeys;
    CHECK(parse_timing_mode("profile", &m));
    CHECK(m == TimingMode::kProfile);
    CHECK_FALSE(parse_timing_mode("Profile", &m));
  }

  TEST_CASE("json: profile timing round trips bit for bit") {
    Random rng(0x70726f66);
    const int count = property_count(200);
    for (int c = 0; c < count; ++c) {
      RailFile file = expect_ok(document(line_path()));
      RawRail r;
      r.name = "r";
      r.path = "line";
      r.timing.mode = TimingMode::kProfile;
      r.timing.max_speed = std::exp(uniform(rng, -20.0, 20.0));
      r.timing.max_acceleration = std::exp(uniform(rng, -20.0, 20.0));
      const int optional = uniform_int(rng, 0, 2);  // none, jerk, lateral
      r.timing.has_max_jerk = optional == 1;
      r.timing.max_jerk = optional == 1 ? std::exp(uniform(rng, -20.0, 20.0)) : 0.0;
      r.timing.has_max_lateral_acceleration = optional == 2;
      r.timing.max_lateral_acceleration = optional == 2 ? std::exp(uniform(rng, -20.0, 20.0)) : 0.0;
      if (uniform_int(rng, 0, 1)) {
        r.timing.start = uniform(rng, -10.0, 10.0);
        r.timing.start_given = true;
      }
      file.rails.push_back(r);
      INFO("case ", c);
      const std::string text = check_round_trip(file);
      const RailFile back = expect_ok(text);
      check_same_timing(back.rails.at(0).timing, r.timing);
      // Optional limits are written only when given.
      CHECK((text.find("max_jerk") != std::string::npos) == r.timing.has_max_jerk);
      CHECK((text.find("max_lateral_acceleration") != std::string::npos) == r.timing.has_max_lateral_acceleration);
    }
  }

  TEST_CASE("json: profile timing errors name the field") {
    expect_error(profile_rail(R"("max_acceleration": 1)"), ErrorCode::kMissingField, "/rails/0/timing/max_speed");
    expect_error(profile_rail(R"("max_speed": 1)"), ErrorCode::kMissingField, "/rails/0/timing/max_acceleration");
    expect_error(profile_rail(R"("max_speed": "fast", "max_acceleration": 1)"), ErrorCode::kWrongType,
                 "/rails/0/timing/max_speed");
    expect_error(profile_rail(R"("max_speed": 0, "max_acceleration": 1)"), ErrorCode::kOutOfRange,
                 "/rails/0/timing/max_speed");
    expect_error(profile_rail(R"("max_speed": 1, "max_acceleration": -1)"), ErrorCode::kOutOfRange,
                 "/rails/0/timing/max_acceleration");
    expect_error(profile_rail(R"("max_speed": 1, "max_acceleration": 1, "max_jerk": 0)"), ErrorCode::kOutOfRange,
                 "/rails/0/timing/max_jerk");
    expect_error(profile_rail(R"("max_speed": 1, "max_acceleration": 1, "max_jerk": [1])"), ErrorCode::kWrongType,
                 "/rails/0/timing/max_jerk");
    expect_error(profile_rail(R"("max_speed": 1, "max_acceleration": 1, "max_lateral_acceleration": -0.5)"),
                 ErrorCode::kOutOfRange, "/rails/0/timing/max_lateral_acceleration");
    expect_error(profile_rail(R"("max_speed": 1, "max_acceleration": 1, "max_jerk": 1, "max_lateral_acceleration": 1)"),
                 ErrorCode::kUnsupported, "/rails/0/timing/max_jerk");
    expect_error(profile_rail(R"("max_speed": 1, "max_acceleration": 1, "start": null)"), ErrorCode::kWrongType,
                 "/rails/0/timing/start");
    // A step path takes only keys timing.
    expect_error(document(R"({"name": "s", "kind": "step", "points": [[0,0,0],[1,0,0]]})",
                          R"({"name": "r", "path": "s", "timing": {"mode": "profile", "max_speed": 1, "max_acceleration": 1}})"),
                 ErrorCode::kUnsupported, "/rails/0/timing/mode");
    // An unknown mode lists profile among the known ones.
    const Failure f = expect_error(document(line_path(), R"({"name": "r", "path": "line", "timing": {"mode": "profil"}})"),
                                   ErrorCode::kUnknownValue, "/rails/0/timing/mode");
    CHECK(f.message().find("profile") != std::string::npos);
  }

  TEST_CASE("json: fields of other modes in profile timing are warnings") {
    ImportReport report;
    expect_ok(profile_rail(R"("max_speed": 1, "max_acceleration": 1, "speed": 3)"), &report);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] == "/rails/0/timing/speed: unknown field");
    // And profile limits in another mode are warnings there.
    ImportReport other;
    expect_ok(document(line_path(), R"({"name": "r", "path": "line", "timing": {"mode": "speed", "speed": 1, "max_speed": 2}})"),
              &other);
    REQUIRE(other.warnings.size() == 1);
    CHECK(other.warnings[0] == "/rails/0/timing/max_speed: unknown field");
  }
}
