// Follow timing (auto-dolly) on the command line: `pathrail sample` of the shipped example
// samples/data/follow_rail.json against the runtime (the same numbers, exactly) and against an
// AutoDolly stepped here by hand at the bake rate; the camera takes the short way across its
// path's seam; `inspect` describes the timing; a bad follow target fails with its location.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/json.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

const std::string kFollowExample = std::string(PATHRAIL_SAMPLES_DATA) + "/follow_rail.json";

std::string shortest(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

RailFile read_example() {
  Result<RailFile> file = read_rail_file(kFollowExample);
  INFO(file.status().to_string());
  REQUIRE(file.ok());
  return std::move(file).value();
}

}  // namespace

TEST_SUITE("cli follow timing") {
  TEST_CASE("sample of a follow rail gives the runtime's values and the hand-stepped dolly") {
    const RailFile file = read_example();
    Result<RailSet> made = build_rail_set(file.paths, file.rails);
    REQUIRE(made.ok());
    const RailSet& set = made.value();
    const int camera_index = set.find("follow_camera");
    const int runner_index = set.find("runner");
    REQUIRE(camera_index >= 0);
    REQUIRE(runner_index >= 0);
    const BakedRail& camera = set.rails()[static_cast<std::size_t>(camera_index)];
    const BakedRail& runner = set.rails()[static_cast<std::size_t>(runner_index)];
    const RailTiming& timing = file.rails[static_cast<std::size_t>(camera_index)].timing;
    REQUIRE(timing.mode == TimingMode::kFollow);
    const double rate = timing.rate;
    const double L = camera.path().length();

    // The bake rate as the frame rate: the frames are the bake times.
    const CliResult r = run_cli("sample '" + kFollowExample + "' --rail follow_camera --fps " + shortest(rate) +
                                " --format json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const nlohmann::json& rows = j["rows"];
    const std::size_t frames = static_cast<std::size_t>(std::floor(camera.duration() * rate + 1e-9)) + 1;
    REQUIRE(rows.size() == frames);
    CHECK(j["columns"][2] == "distance");

    AutoDollyOptions options;
    options.smoothing_time = timing.smoothing_time;
    if (timing.has_max_speed) options.max_speed = timing.max_speed;
    Result<AutoDolly> dolly_made = make_auto_dolly(camera.path(), options);
    REQUIRE(dolly_made.ok());
    AutoDolly dolly = std::move(dolly_made).value();
    const double start = runner.start_time();
    dolly.reset(runner.position_at(start));
    int seam_crossings = 0;
    double previous = 0.0;
    for (std::size_t k = 0; k < frames; ++k) {
      CAPTURE(k);
      const double t = start + static_cast<double>(k) / rate;
      if (k > 0) dolly.update(runner.position_at(t), 1.0 / rate);
      const nlohmann::json& row = rows[k];
      CHECK(row[1].get<double>() == t);
      const RailSample s = set.sample(static_cast<std::size_t>(camera_index), t, nullptr, SampleFields::kVelocities);
      // The CLI prints the runtime's numbers (shortest round trip, so they parse back exactly).
      CHECK(row[2].get<double>() == s.distance);
      CHECK(row[3].get<double>() == s.transform.position.x);
      CHECK(row[4].get<double>() == s.transform.position.y);
      CHECK(row[5].get<double>() == s.transform.position.z);
      // The hand-stepped dolly, folded onto the closed path (the rail's motion time start + (t -
      // start) may be an ulp off t, hence the tolerance).
      CHECK(s.distance == doctest::Approx(dolly.distance()).epsilon(1e-12));
      if (k > 0) {
        double step = s.distance - previous;
        if (step < -0.5 * L) {  // across the seam, forward
          ++seam_crossings;
          step += L;
        }
        CHECK(step >= -1e-9);  // forward only: never the long way round
        CHECK(step < 0.02 * L);
      }
      previous = s.distance;
    }
    // The runner's lap crosses the camera path's seam once: one wrap of the distance, no jump back.
    CHECK(seam_crossings == 1);
  }

  TEST_CASE("inspect describes a follow timing and bad targets fail with their location") {
    const CliResult inspect = run_cli("inspect '" + kFollowExample + "'");
    REQUIRE(inspect.exit_code == 0);
    CHECK(inspect.out.find("timing follow rail \"runner\", smoothing 0.4 s, max speed 20 units/s, 120 Hz") !=
          std::string::npos);

    const std::string paths = R"({"name": "line", "kind": "linear", "points": [[0, 0, 0], [10, 0, 0]]})";
    auto file_with = [&](const std::string& name, const std::string& rails) {
      return write_temp_file(name, R"({"pathrail": 1, "paths": [)" + paths + R"(], "rails": [)" + rails + "]}");
    };
    const std::string unknown = file_with("follow_unknown.json",
                                          R"({"name": "camera", "path": "line", "timing": {"mode": "follow", "target_rail": "nobody", "smoothing_time": 1}})");
    const CliResult bad = run_cli("sample '" + unknown + "'");
    CHECK(bad.exit_code == 1);
    CHECK(bad.err.find("/rails/0/timing/target_rail") != std::string::npos);
    const std::string cycle = file_with("follow_cycle.json",
                                        R"({"name": "a", "path": "line", "timing": {"mode": "follow", "target_rail": "b", "smoothing_time": 1}},
                                           {"name": "b", "path": "line", "timing": {"mode": "follow", "target_rail": "a", "smoothing_time": 1}})");
    const CliResult cyclic = run_cli("inspect '" + cycle + "'");
    CHECK(cyclic.exit_code == 1);
    CHECK(cyclic.err.find("/rails/1/timing/target_rail") != std::string::npos);
    CHECK(cyclic.err.find("cycle") != std::string::npos);
  }
}
