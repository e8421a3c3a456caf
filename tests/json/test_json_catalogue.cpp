// The rail-file rows of docs/bad-input.md that test_json_errors.cpp and test_json_limits.cpp do
// not already cover: integers outside their range, paths too large to bake, the zero quaternion
// and the zero up vector. Each case checks the code and the exact JSON pointer.
#include <string>

#include "json_test_helpers.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

std::string rail_on_line(const std::string& fields) {
  return document(line_path(), "{\"name\": \"r\", \"path\": \"line\", " + fields + "}");
}

}  // namespace

TEST_SUITE("JsonCatalogue") {
  TEST_CASE("json catalogue: the format version as an integer out of range, negative, or too large for a double") {
    expect_error(R"({"pathrail": 18446744073709551615, "paths": []})", ErrorCode::kUnsupported, "/pathrail");
    expect_error(R"({"pathrail": 18446744073709551617, "paths": []})", ErrorCode::kWrongType, "/pathrail");
    expect_error(R"({"pathrail": -1, "paths": []})", ErrorCode::kUnsupported, "/pathrail");
    expect_error(R"({"pathrail": 1e20, "paths": []})", ErrorCode::kWrongType, "/pathrail");
    const Failure s = expect_error(R"({"pathrail": 4294967297, "paths": []})", ErrorCode::kUnsupported, "/pathrail");
    CHECK(s.message().find("4294967297") != std::string::npos);  // not wrapped to 1 by a 32-bit cast
  }

  TEST_CASE("json catalogue: a path too large to bake is kOutOfRange at its segment when a rail on it is built") {
    const std::string huge = R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1e200,0,0],[1e200,1e200,0]]})";
    CHECK(expect_ok(document(huge)).paths.size() == 1);  // read as data, bit for bit
    const Failure s = expect_build_error(document(huge, R"({"name": "r", "path": "a"})"), ErrorCode::kOutOfRange, "/paths/0/points/0");
    CHECK(s.message().find("overflows a double") != std::string::npos);
  }

  TEST_CASE("json catalogue: a zero quaternion is kOutOfRange at its index, a negated one is fine") {
    expect_error(rail_on_line(R"("orientation": {"mode": "keys", "rotations": [[0,0,0,1], [0,0,0,0], [0,0,0,1]]})"),
                 ErrorCode::kOutOfRange, "/rails/0/orientation/rotations/1");
    CHECK(expect_ok(rail_on_line(R"("orientation": {"mode": "keys", "rotations": [[0,0,0,1], [0,0,0,-1], [0,0,0,1]]})"))
              .rails.size() == 1);
  }

  TEST_CASE("json catalogue: a zero up vector is refused, not turned into NaN frames") {
    expect_error(rail_on_line(R"("orientation": {"mode": "rmf", "up": [0, 0, 0]})"), ErrorCode::kOutOfRange,
                 "/rails/0/orientation/up");
  }
}
