// Resource limits (JsonReadOptions), each just below and just above.
#include <string>

#include "json_test_helpers.hpp"
#include "pathrail/rail/rail_builder.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

// A valid document whose deepest container is at `depth` (the top-level object is depth 1),
// nested in the unknown field "x".
std::string nested(int depth) {
  return "{\"pathrail\": 1, \"paths\": [], \"x\": " + std::string(static_cast<std::size_t>(depth - 1), '[') +
         std::string(static_cast<std::size_t>(depth - 1), ']') + "}";
}

std::string repeat_pointer(int n) {
  std::string s = "/x";
  for (int i = 0; i < n; ++i) s += "/0";
  return s;
}

}  // namespace

TEST_SUITE("JsonLimits") {
  TEST_CASE("json: nesting depth: 64 is read, 65 is kLimitExceeded at the container that is too deep") {
    ImportReport report;
    expect_ok(nested(64), &report);
    CHECK(report.warnings == std::vector<std::string>{"/x: unknown field"});
    const Failure s = expect_error(nested(65), ErrorCode::kLimitExceeded, repeat_pointer(63));
    CHECK(s.message().find("64") != std::string::npos);
    JsonReadOptions small;
    small.max_depth = 3;
    expect_ok(nested(3), nullptr, small);
    expect_error(nested(4), ErrorCode::kLimitExceeded, "/x/0/0", small);
  }

  TEST_CASE("json: very deep nesting is refused without exhausting the stack") {
    const std::size_t n = 1000000;
    const std::string text = "{\"pathrail\": 1, \"paths\": [], \"x\": " + std::string(n, '[') + std::string(n, ']') + "}";
    expect_error(text, ErrorCode::kLimitExceeded, repeat_pointer(63));
    std::string pointer;
    for (int i = 0; i < 64; ++i) pointer += "/0";
    expect_error(std::string(n, '['), ErrorCode::kLimitExceeded, pointer);
  }

  TEST_CASE("json: text size: at the limit is read, one byte over is kLimitExceeded") {
    const std::string text = document(line_path());
    JsonReadOptions options;
    options.max_file_bytes = text.size();
    expect_ok(text, nullptr, options);
    options.max_file_bytes = text.size() - 1;
    expect_error(text, ErrorCode::kLimitExceeded, "", options);
  }

  TEST_CASE("json: points per path (and any one list) at and over the limit") {
    JsonReadOptions options;
    options.max_points_per_path = 3;
    expect_ok(document(line_path()), nullptr, options);  // 3 points
    expect_error(document(R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]})"),
                 ErrorCode::kLimitExceeded, "/paths/0/points", options);
    expect_error(document(R"({"name": "a", "kind": "step", "points": [[0,0,0]], "times": [0, 1, 2, 3]})"),
                 ErrorCode::kLimitExceeded, "/paths/0/times", options);
    expect_error(document(line_path(), R"({"name": "r", "path": "line", "roll": [[0,0],[1,0],[2,0],[3,0]]})"),
                 ErrorCode::kLimitExceeded, "/rails/0/roll", options);
  }

  TEST_CASE("json: the reader bakes no path; the arc-length table limit binds the build, located at the path") {
    const std::string path =
        R"({"name": "p", "kind": "catmull-rom", "points": [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 4, 2], [6, 0, 1]]})";
    const std::string text = document(path, R"({"name": "r", "path": "p"})");
    const RailFile file = expect_ok(text);
    const Result<BakedPath> baked = build_path(file.paths[0]);
    REQUIRE(baked.ok());
    const std::size_t entries = baked->arc_length_table().subinterval_count();
    REQUIRE(entries > 4);
    BuildOptions options;
    options.arc_length.max_table_entries = entries;
    CHECK(build_rail_set(file.paths, file.rails, options).ok());
    options.arc_length.max_table_entries = entries - 1;
    const Result<RailSet> refused = build_rail_set(file.paths, file.rails, options);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.status().code() == ErrorCode::kLimitExceeded);
    CHECK(refused.status().location() == "/paths/0");
    CHECK(refused.status().message().find("max_table_entries") != std::string::npos);
  }

  TEST_CASE("json: path and rail count at and over the limit") {
    JsonReadOptions options;
    options.max_paths = 2;
    const std::string two = line_path("a") + ", " + line_path("b");
    expect_ok(document(two), nullptr, options);
    expect_error(document(two + ", " + line_path("c")), ErrorCode::kLimitExceeded, "/paths", options);
    const std::string rails = R"({"name": "r1", "path": "a"}, {"name": "r2", "path": "a"})";
    expect_ok(document(two, rails), nullptr, options);
    expect_error(document(two, std::string(rails) + R"(, {"name": "r3", "path": "a"})"), ErrorCode::kLimitExceeded, "/rails",
                 options);
  }

  TEST_CASE("json: string and key length at and over the limit") {
    JsonReadOptions options;
    options.max_string_bytes = 8;
    expect_ok(document(line_path("12345678")), nullptr, options);
    expect_error(document(line_path("123456789")), ErrorCode::kLimitExceeded, "/paths/0/name", options);
    expect_error(R"({"pathrail": 1, "paths": [{"123456789": 1}]})", ErrorCode::kLimitExceeded, "/paths/0", options);
  }
}
