// One test per bad input: each asserts the error code and the exact JSON pointer. Also unknown
// fields, which are warnings (errors in strict mode), never failures.
#include <string>

#include "json_test_helpers.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

// A document with one path object (given whole) and optional rails.
std::string one_path(const std::string& path, const std::string& rails = "") { return document(path, rails); }

std::string rail_on_line(const std::string& fields) {
  return document(line_path(), "{\"name\": \"r\", \"path\": \"line\", " + fields + "}");
}

}  // namespace

TEST_SUITE("JsonErrors") {
  TEST_CASE("json: syntax error: kParseError naming the byte offset") {
    const Failure s = expect_error("{\"pathrail\": 1, \"paths\": [}", ErrorCode::kParseError, "");
    CHECK(s.message().find("byte 27") != std::string::npos);
    expect_error("", ErrorCode::kParseError, "");
    expect_error("{\"pathrail\": 1, \"paths\": []} trailing", ErrorCode::kParseError, "");
    expect_error("{\"pathrail\": 1, \"paths\": [], }", ErrorCode::kParseError, "");
  }

  TEST_CASE("json: invalid UTF-8 is a parse error") {
    expect_error(document("{\"name\": \"\xff\xfe\", \"kind\": \"linear\", \"points\": [[0,0,0],[1,0,0]]}"),
                 ErrorCode::kParseError, "");
  }

  TEST_CASE("json: the top level must be an object") {
    expect_error("[1, 2]", ErrorCode::kWrongType, "");
    expect_error("{\"pathrail\": 1, \"paths\": {}}", ErrorCode::kWrongType, "/paths");
    expect_error(document("42"), ErrorCode::kWrongType, "/paths/0");
  }

  TEST_CASE("json: format version") {
    expect_error("{\"paths\": []}", ErrorCode::kMissingField, "/pathrail");
    const Failure three = expect_error("{\"pathrail\": 3, \"paths\": []}", ErrorCode::kUnsupported, "/pathrail");
    CHECK(three.message() == "unsupported format version 3 (this reader knows versions 1 and 2)");
    expect_error("{\"pathrail\": 0, \"paths\": []}", ErrorCode::kUnsupported, "/pathrail");
    expect_error("{\"pathrail\": 2.0, \"paths\": []}", ErrorCode::kWrongType, "/pathrail");
    CHECK(expect_ok("{\"pathrail\": 2, \"paths\": []}").paths.empty());
    expect_error("{\"pathrail\": \"1\", \"paths\": []}", ErrorCode::kWrongType, "/pathrail");
    expect_error("{\"pathrail\": 1.0, \"paths\": []}", ErrorCode::kWrongType, "/pathrail");
    expect_error("{\"pathrail\": 1}", ErrorCode::kMissingField, "/paths");
    CHECK(expect_ok("{\"pathrail\": 1, \"paths\": []}").paths.empty());
  }

  TEST_CASE("json: wrong point arity gives the documented message") {
    std::string paths = line_path("a") + ", " + line_path("b") + ", " +
                        R"({"name": "c", "kind": "linear", "points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0],[4,0,0],[5,0,0],[6,0,0],[7,0]]})";
    const Failure s = expect_error(document(paths), ErrorCode::kWrongType, "/paths/2/points/7");
    CHECK(s.to_string() == "/paths/2/points/7: expected 3 numbers, got 2");
    const Failure first = expect_error(one_path(R"({"name": "a", "kind": "linear", "points": [[0,0,0,0],[1,0,0]]})"),
                                      ErrorCode::kWrongType, "/paths/0/points/0");
    CHECK(first.message() == "expected 2 or 3 numbers, got 4");
    expect_error(one_path(R"({"name": "a", "kind": "linear", "points": [[0,0],[1,0,0]]})"), ErrorCode::kWrongType,
                 "/paths/0/points/1");
    expect_error(one_path(R"({"name": "a", "kind": "linear", "points": [[0,0,0], 1]})"), ErrorCode::kWrongType,
                 "/paths/0/points/1");
    expect_error(one_path(R"({"name": "a", "kind": "linear", "points": "none"})"), ErrorCode::kWrongType,
                 "/paths/0/points");
  }

  TEST_CASE("json: a huge number (1e400) is not finite, at its pointer") {
    const Failure s = expect_error(one_path(R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1,0,1e400]]})"),
                                  ErrorCode::kNotFinite, "/paths/0/points/1/2");
    CHECK(s.message().find("byte") != std::string::npos);
    expect_error(R"({"pathrail": 1, "paths": [], "x": -1e400})", ErrorCode::kNotFinite, "/x");
    expect_error(rail_on_line(R"("timing": {"mode": "speed", "speed": 1e999})"), ErrorCode::kNotFinite,
                 "/rails/0/timing/speed");
  }

  TEST_CASE("json: a string or null where a number belongs") {
    const Failure s = expect_error(one_path(R"({"name": "a", "kind": "linear", "points": [[0,0,0],["1",0,0]]})"),
                                  ErrorCode::kWrongType, "/paths/0/points/1/0");
    CHECK(s.message() == "expected a number, got a string");
    expect_error(one_path(R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1,null,0]]})"), ErrorCode::kWrongType,
                 "/paths/0/points/1/1");
    expect_error(one_path(R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1,0,0]], "times": [0, true]})"),
                 ErrorCode::kWrongType, "/paths/0/times/1");
    expect_error(one_path(R"({"name": "a", "kind": "linear", "closed": "yes", "points": [[0,0,0],[1,0,0]]})"),
                 ErrorCode::kWrongType, "/paths/0/closed");
    expect_error(one_path(R"({"name": 7, "kind": "linear", "points": [[0,0,0],[1,0,0]]})"), ErrorCode::kWrongType,
                 "/paths/0/name");
  }

  TEST_CASE("json: missing and empty names, missing kind, unknown kind") {
    expect_error(one_path(R"({"kind": "linear", "points": [[0,0,0],[1,0,0]]})"), ErrorCode::kMissingField,
                 "/paths/0/name");
    expect_error(one_path(R"({"name": "", "kind": "linear", "points": [[0,0,0],[1,0,0]]})"), ErrorCode::kOutOfRange,
                 "/paths/0/name");
    const Failure s = expect_error(one_path(R"({"name": "a", "points": [[0,0,0],[1,0,0]]})"), ErrorCode::kMissingField,
                                  "/paths/0/kind");
    CHECK(s.message() == "missing required field `kind`");
    expect_error(one_path(R"({"name": "a", "kind": "nurbs", "points": [[0,0,0],[1,0,0]]})"), ErrorCode::kUnknownValue,
                 "/paths/0/kind");
    expect_error(one_path(R"({"name": "a", "kind": "linear"})"), ErrorCode::kMissingField, "/paths/0/points");
  }

  TEST_CASE("json: a duplicate key is an error at its pointer") {
    expect_error(one_path(R"({"name": "a", "kind": "linear", "kind": "step", "points": [[0,0,0],[1,0,0]]})"),
                 ErrorCode::kDuplicateName, "/paths/0/kind");
    expect_error(R"({"pathrail": 1, "paths": [], "paths": []})", ErrorCode::kDuplicateName, "/paths");
    expect_error(rail_on_line(R"("timing": {"mode": "speed", "speed": 1, "speed": 2})"), ErrorCode::kDuplicateName,
                 "/rails/0/timing/speed");
    // Keys are escaped as RFC 6901 says.
    expect_error(R"({"pathrail": 1, "paths": [], "a/b~c": 1, "a/b~c": 2})", ErrorCode::kDuplicateName, "/a~1b~0c");
    // The same key in two different objects is fine.
    CHECK(expect_ok(document(line_path("a") + ", " + line_path("b"))).paths.size() == 2);
  }

  TEST_CASE("json: duplicate path and rail names") {
    expect_error(document(line_path("a") + ", " + line_path("a")), ErrorCode::kDuplicateName, "/paths/1/name");
    expect_error(document(line_path(), R"({"name": "r", "path": "line"}, {"name": "r", "path": "line"})"),
                 ErrorCode::kDuplicateName, "/rails/1/name");
  }

  TEST_CASE("json: times: unsorted, duplicate, wrong count, on a bspline") {
    const char* head = R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1,0,0],[2,0,0]], "times": )";
    expect_error(one_path(std::string(head) + "[0, 2, 1]}"), ErrorCode::kNotIncreasing, "/paths/0/times/2");
    expect_error(one_path(std::string(head) + "[0, 0, 1]}"), ErrorCode::kNotIncreasing, "/paths/0/times/1");
    expect_error(one_path(std::string(head) + "[0, 1]}"), ErrorCode::kBadCount, "/paths/0/times");
    expect_error(one_path(R"({"name": "a", "kind": "bspline", "points": [[0,0,0],[1,0,0],[2,0,0]], "times": [0, 1, 2]})"),
                 ErrorCode::kUnsupported, "/paths/0/times");
  }

  TEST_CASE("json: too few points for each kind") {
    auto path = [](const char* kind, const char* points, bool closed = false) {
      return one_path(std::string("{\"name\": \"a\", \"kind\": \"") + kind + "\", \"closed\": " + (closed ? "true" : "false") +
                      ", \"points\": " + points + "}");
    };
    expect_error(path("catmull-rom", "[[0,0,0]]"), ErrorCode::kTooFewPoints, "/paths/0/points");
    expect_error(path("catmull-rom", "[[0,0,0],[1,0,0]]", true), ErrorCode::kTooFewPoints, "/paths/0/points");
    expect_error(path("hermite", "[[0,0,0]]"), ErrorCode::kTooFewPoints, "/paths/0/points");
    expect_error(path("bspline", "[[0,0,0]]"), ErrorCode::kTooFewPoints, "/paths/0/points");
    expect_error(path("linear", "[[0,0,0]]"), ErrorCode::kTooFewPoints, "/paths/0/points");
    expect_error(path("step", "[]"), ErrorCode::kTooFewPoints, "/paths/0/points");
    expect_error(path("bezier", "[[0,0,0],[1,0,0],[2,0,0]]"), ErrorCode::kTooFewPoints, "/paths/0/points");
    CHECK(expect_ok(path("step", "[[0,0,0]]")).paths[0].points.size() == 1);
  }

  TEST_CASE("json: bezier control point count must be 3n+1 (3n closed)") {
    expect_error(one_path(R"({"name": "a", "kind": "bezier", "points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0],[4,0,0]]})"),
                 ErrorCode::kBadCount, "/paths/0/points");
    expect_error(one_path(R"({"name": "a", "kind": "bezier", "closed": true, "points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]})"),
                 ErrorCode::kBadCount, "/paths/0/points");
  }

  TEST_CASE("json: hermite tangents: count, dimension, both forms, half a pair") {
    expect_error(one_path(R"({"name": "a", "kind": "hermite", "points": [[0,0,0],[1,0,0]], "tangents": [[1,0,0]]})"),
                 ErrorCode::kBadCount, "/paths/0/tangents");
    const Failure s = expect_error(one_path(R"({"name": "a", "kind": "hermite", "points": [[0,0],[1,0]], "tangents": [[1,0],[1,0,0]]})"),
                                  ErrorCode::kWrongType, "/paths/0/tangents/1");
    CHECK(s.message() == "expected 2 numbers, got 3");
    expect_error(one_path(R"({"name": "a", "kind": "hermite", "points": [[0,0,0],[1,0,0]], "tangents": [[1,0,0],[1,0,0]],
                               "in_tangents": [[1,0,0],[1,0,0]], "out_tangents": [[1,0,0],[1,0,0]]})"),
                 ErrorCode::kUnsupported, "/paths/0/tangents");
    expect_error(one_path(R"({"name": "a", "kind": "hermite", "points": [[0,0,0],[1,0,0]], "in_tangents": [[1,0,0],[1,0,0]]})"),
                 ErrorCode::kMissingField, "/paths/0/out_tangents");
  }

  TEST_CASE("json: catmull-rom: times with alpha, alpha range, repeated points") {
    expect_error(one_path(R"({"name": "a", "kind": "catmull-rom", "alpha": 0.5, "points": [[0,0,0],[1,0,0]], "times": [0, 1]})"),
                 ErrorCode::kUnsupported, "/paths/0/alpha");
    expect_error(one_path(R"({"name": "a", "kind": "catmull-rom", "alpha": 1.5, "points": [[0,0,0],[1,0,0]]})"),
                 ErrorCode::kOutOfRange, "/paths/0/alpha");
    const char* repeated = R"("points": [[0,0,0],[1,0,0],[1,0,0],[2,0,0]]})";
    expect_error(one_path(std::string(R"({"name": "a", "kind": "catmull-rom", "alpha": 0.5, )") + repeated),
                 ErrorCode::kRepeatedPoint, "/paths/0/points/2");
    expect_error(one_path(std::string(R"({"name": "a", "kind": "catmull-rom", )") + repeated), ErrorCode::kRepeatedPoint,
                 "/paths/0/points/2");  // the default alpha is 0.5
    CHECK(expect_ok(one_path(std::string(R"({"name": "a", "kind": "catmull-rom", "alpha": 0, )") + repeated)).paths[0].alpha == 0.0);
    expect_error(one_path(R"({"name": "a", "kind": "catmull-rom", "closed": true, "points": [[0,0,0],[1,0,0],[1,1,0],[0,0,0]]})"),
                 ErrorCode::kRepeatedPoint, "/paths/0/points/3");
    expect_error(one_path(R"({"name": "a", "kind": "catmull-rom", "ends": "mirror", "points": [[0,0,0],[1,0,0]]})"),
                 ErrorCode::kUnknownValue, "/paths/0/ends");
  }

  TEST_CASE("json: a rail must name an existing path") {
    const Failure s = expect_error(document(line_path(), R"({"name": "r", "path": "missing"})"), ErrorCode::kUnresolvedName,
                                  "/rails/0/path");
    CHECK(s.message().find("missing") != std::string::npos);
    expect_error(document(line_path(), R"({"name": "r"})"), ErrorCode::kMissingField, "/rails/0/path");
    expect_error(document(line_path(), R"({"path": "line"})"), ErrorCode::kMissingField, "/rails/0/name");
    expect_error(document(line_path(), R"(["r"])"), ErrorCode::kWrongType, "/rails/0");
  }

  TEST_CASE("json: timing mode: unknown, missing, not an object") {
    expect_error(rail_on_line(R"("timing": {"mode": "fast"})"), ErrorCode::kUnknownValue, "/rails/0/timing/mode");
    expect_error(rail_on_line(R"("timing": {"speed": 2})"), ErrorCode::kMissingField, "/rails/0/timing/mode");
    expect_error(rail_on_line(R"("timing": "speed")"), ErrorCode::kWrongType, "/rails/0/timing");
  }

  TEST_CASE("json: speed must be given and > 0") {
    expect_error(rail_on_line(R"("timing": {"mode": "speed", "speed": 0})"), ErrorCode::kOutOfRange, "/rails/0/timing/speed");
    expect_error(rail_on_line(R"("timing": {"mode": "speed", "speed": -1})"), ErrorCode::kOutOfRange, "/rails/0/timing/speed");
    expect_error(rail_on_line(R"("timing": {"mode": "speed"})"), ErrorCode::kMissingField, "/rails/0/timing/speed");
  }

  TEST_CASE("json: duration and ease") {
    expect_error(rail_on_line(R"("timing": {"mode": "duration", "duration": 0})"), ErrorCode::kOutOfRange,
                 "/rails/0/timing/duration");
    expect_error(rail_on_line(R"("timing": {"mode": "duration", "duration": 1, "ease": "bounce"})"), ErrorCode::kUnknownValue,
                 "/rails/0/timing/ease");
    expect_error(rail_on_line(R"("timing": {"mode": "duration", "duration": 1, "ease": [0.1, 0, 1]})"), ErrorCode::kWrongType,
                 "/rails/0/timing/ease");
    expect_error(rail_on_line(R"("timing": {"mode": "duration", "duration": 1, "ease": [0.1, 0, 1.5, 1]})"),
                 ErrorCode::kOutOfRange, "/rails/0/timing/ease/2");
    expect_error(rail_on_line(R"("timing": {"mode": "duration", "duration": 1, "ease": 3})"), ErrorCode::kWrongType,
                 "/rails/0/timing/ease");
  }

  TEST_CASE("json: distance keys: decreasing d, non-increasing t, beyond L, too few") {
    expect_error(rail_on_line(R"("timing": {"mode": "distance-keys", "keys": [[0, 0], [1, 5], [2, 4]]})"),
                 ErrorCode::kNotIncreasing, "/rails/0/timing/keys/2/1");
    expect_error(rail_on_line(R"("timing": {"mode": "distance-keys", "keys": [[0, 0], [0, 5]]})"), ErrorCode::kNotIncreasing,
                 "/rails/0/timing/keys/1/0");
    expect_build_error(rail_on_line(R"("timing": {"mode": "distance-keys", "keys": [[0, 0], [1, 5], [2, 10.5]]})"),
                 ErrorCode::kOutOfRange, "/rails/0/timing/keys/2/1");
    expect_error(rail_on_line(R"("timing": {"mode": "distance-keys", "keys": [[0, -1], [1, 5]]})"), ErrorCode::kOutOfRange,
                 "/rails/0/timing/keys/0/1");
    expect_error(rail_on_line(R"("timing": {"mode": "distance-keys", "keys": [[0, 0]]})"), ErrorCode::kTooFewPoints,
                 "/rails/0/timing/keys");
    expect_error(rail_on_line(R"("timing": {"mode": "distance-keys", "keys": [[0, 0, 1], [1, 1]]})"), ErrorCode::kWrongType,
                 "/rails/0/timing/keys/0");
    // Equal distances (a pause) are fine, and so is exactly L.
    CHECK(expect_ok(rail_on_line(R"("timing": {"mode": "distance-keys", "keys": [[0, 0], [1, 5], [2, 5], [3, 10]]})")).rails.size() == 1);
  }

  TEST_CASE("json: roll: unsorted, beyond L (with a tiny tolerance), negative") {
    expect_error(rail_on_line(R"("roll": [[0, 0], [5, 1], [5, 2]])"), ErrorCode::kNotIncreasing, "/rails/0/roll/2/0");
    expect_error(rail_on_line(R"("roll": [[0, 0], [6, 1], [5, 2]])"), ErrorCode::kNotIncreasing, "/rails/0/roll/2/0");
    expect_build_error(rail_on_line(R"("roll": [[0, 0], [5, 1], [10.001, 2]])"), ErrorCode::kOutOfRange, "/rails/0/roll/2/0");
    expect_error(rail_on_line(R"("roll": [[-0.5, 0]])"), ErrorCode::kOutOfRange, "/rails/0/roll/0/0");
    expect_error(rail_on_line(R"("roll": [[0, 0], [1]])"), ErrorCode::kWrongType, "/rails/0/roll/1");
    // The line is 10 long: 10 + 5e-9 is within 1e-9 L.
    CHECK(expect_ok(rail_on_line(R"("roll": [[0, 0], [10.000000005, 1]])")).rails[0].roll.size() == 2);
  }

  TEST_CASE("json: scale and yfov keys are checked like roll") {
    expect_build_error(rail_on_line(R"("scale": [[0, [1, 1, 1]], [11, [1, 1, 1]]])"), ErrorCode::kOutOfRange, "/rails/0/scale/1/0");
    expect_error(rail_on_line(R"("scale": [[0, 1]])"), ErrorCode::kWrongType, "/rails/0/scale/0/1");
    expect_error(rail_on_line(R"("scale": [[0, [1, 1, 1], 2]])"), ErrorCode::kWrongType, "/rails/0/scale/0");
    expect_build_error(rail_on_line(R"("camera": {"yfov_keys": [[0, 0.5], [12, 0.7]]})"), ErrorCode::kOutOfRange,
                 "/rails/0/camera/yfov_keys/1/0");
    expect_error(rail_on_line(R"("camera": {"yfov_keys": [[0, 0.5], [1, 4]]})"), ErrorCode::kOutOfRange,
                 "/rails/0/camera/yfov_keys/1/1");
  }

  TEST_CASE("json: a version-1 file may not hold version-2 syntax: object keys, marker ratios") {
    const Failure roll = expect_error(rail_on_line(R"("roll": [[0, 0.1], {"key": 1, "value": 0.4}])"),
                                      ErrorCode::kUnsupported, "/rails/0/roll/1");
    CHECK(roll.message().find("\"pathrail\": 2") != std::string::npos);
    expect_error(rail_on_line(R"("scale": [{"ratio": 0.5, "value": [1, 1, 1]}])"), ErrorCode::kUnsupported,
                 "/rails/0/scale/0");
    expect_error(rail_on_line(R"("camera": {"yfov_keys": [[0, 0.5], {"ratio": 1, "value": 0.7}]})"),
                 ErrorCode::kUnsupported, "/rails/0/camera/yfov_keys/1");
    const Failure marker = expect_error(rail_on_line(R"("markers": [{"name": "half", "ratio": 0.5}])"),
                                        ErrorCode::kUnsupported, "/rails/0/markers/0/ratio");
    CHECK(marker.message().find("\"pathrail\": 2") != std::string::npos);
    // Even a malformed object key is refused as version-2 syntax first.
    expect_error(rail_on_line(R"("roll": [{"value": 0.4}])"), ErrorCode::kUnsupported, "/rails/0/roll/0");
  }

  TEST_CASE("json: knot and ratio keys (version 2): each bad anchor or value at its pointer") {
    const auto v2 = [](const std::string& fields) {
      return document(line_path(), "{\"name\": \"r\", \"path\": \"line\", " + fields + "}", 2);
    };
    // The line has knots 0, 1, 2 at distances 0, 5, 10.
    const RailFile ok = expect_ok(v2(R"("roll": [[1, 0.1], {"key": 1, "value": 0.4}, {"ratio": 0.75, "value": -0.2}])"));
    REQUIRE(ok.rails[0].roll_anchors.size() == 3);
    CHECK(ok.rails[0].roll_anchors[0].kind == KeyAnchor::Kind::kDistance);
    CHECK(ok.rails[0].roll_anchors[1].knot == 1);
    CHECK(ok.rails[0].roll_anchors[2].ratio == 0.75);
    CHECK(ok.rails[0].roll[2] == std::pair<double, double>(0.0, -0.2));
    CHECK(expect_ok(v2(R"("roll": [[1, 0.1], [2, 0.4]])")).rails[0].roll_anchors.empty());  // pairs only: as version 1

    expect_error(v2(R"("roll": [{"key": -1, "value": 0.4}])"), ErrorCode::kWrongType, "/rails/0/roll/0/key");
    expect_error(v2(R"("roll": [{"key": 1.5, "value": 0.4}])"), ErrorCode::kWrongType, "/rails/0/roll/0/key");
    expect_error(v2(R"("roll": [{"key": "1", "value": 0.4}])"), ErrorCode::kWrongType, "/rails/0/roll/0/key");
    expect_error(v2(R"("roll": [{"key": 3, "value": 0.4}])"), ErrorCode::kOutOfRange, "/rails/0/roll/0/key");
    expect_error(v2(R"("roll": [{"key": 1, "ratio": 0.5, "value": 0.4}])"), ErrorCode::kUnsupported,
                 "/rails/0/roll/0/ratio");
    expect_error(v2(R"("roll": [{"distance": 1, "value": 0.4}])"), ErrorCode::kMissingField, "/rails/0/roll/0/key");
    expect_error(v2(R"("roll": [{"key": 1}])"), ErrorCode::kMissingField, "/rails/0/roll/0/value");
    expect_error(v2(R"("roll": [{"key": 1, "value": [0.4]}])"), ErrorCode::kWrongType, "/rails/0/roll/0/value");
    expect_error(v2(R"("roll": [{"ratio": 1.5, "value": 0.4}])"), ErrorCode::kOutOfRange, "/rails/0/roll/0/ratio");
    expect_error(v2(R"("roll": [{"ratio": -0.5, "value": 0.4}])"), ErrorCode::kOutOfRange, "/rails/0/roll/0/ratio");
    expect_error(v2(R"("roll": [{"ratio": null, "value": 0.4}])"), ErrorCode::kWrongType, "/rails/0/roll/0/ratio");
    expect_error(v2(R"("roll": [{"ratio": 1e999, "value": 0.4}])"), ErrorCode::kNotFinite, "/rails/0/roll/0/ratio");
    expect_error(v2(R"("roll": [[-1, 0.1], {"key": 1, "value": 0.4}])"), ErrorCode::kOutOfRange, "/rails/0/roll/0/0");
    expect_error(v2(R"("roll": [[1], {"key": 1, "value": 0.4}])"), ErrorCode::kWrongType, "/rails/0/roll/0");
    expect_error(v2(R"("roll": ["no"])"), ErrorCode::kWrongType, "/rails/0/roll/0");
    expect_error(v2(R"("scale": [{"key": 0, "value": [1, 1]}])"), ErrorCode::kWrongType, "/rails/0/scale/0/value");
    expect_error(v2(R"("scale": [{"key": 0, "value": [1, 1, "x"]}])"), ErrorCode::kWrongType, "/rails/0/scale/0/value/2");
    expect_error(v2(R"("camera": {"yfov_keys": [{"key": 0, "value": 0.5}, {"key": 2, "value": 4}]})"),
                 ErrorCode::kOutOfRange, "/rails/0/camera/yfov_keys/1/value");
    expect_error(v2(R"("camera": {"yfov_keys": [{"key": 5, "value": 0.5}]})"), ErrorCode::kOutOfRange,
                 "/rails/0/camera/yfov_keys/0/key");

    // The order of placed keys needs the path's length: checked when the rails are built.
    const Failure order = expect_build_error(v2(R"("roll": [{"key": 1, "value": 0.1}, [4, 0.4]])"),
                                             ErrorCode::kNotIncreasing, "/rails/0/roll/1/0");
    CHECK(order.message().find("key 1") != std::string::npos);
    expect_build_error(v2(R"("roll": [[6, 0.1], {"key": 1, "value": 0.4}])"), ErrorCode::kNotIncreasing,
                       "/rails/0/roll/1/key");
    expect_build_error(v2(R"("scale": [{"ratio": 0.6, "value": [1, 1, 1]}, {"key": 1, "value": [2, 2, 2]}])"),
                       ErrorCode::kNotIncreasing, "/rails/0/scale/1/key");
    expect_build_error(v2(R"("camera": {"yfov_keys": [{"key": 2, "value": 0.5}, {"ratio": 1, "value": 0.6}]})"),
                       ErrorCode::kNotIncreasing, "/rails/0/camera/yfov_keys/1/ratio");
    expect_build_error(v2(R"("roll": [{"key": 1, "value": 0.1}, [10.5, 0.4]])"), ErrorCode::kOutOfRange,
                       "/rails/0/roll/1/0");
    // Unknown fields of an object key are warnings like any other.
    ImportReport report;
    expect_ok(v2(R"("roll": [{"key": 1, "value": 0.4, "ease": "in"}])"), &report);
    CHECK(report.warnings == std::vector<std::string>{"/rails/0/roll/0/ease: unknown field"});
  }

  TEST_CASE("json: marker ratio (version 2): one of distance, key and ratio, in [0, 1]") {
    const auto v2 = [](const std::string& markers) {
      return document(line_path(), R"({"name": "r", "path": "line", "markers": [)" + markers + "]}", 2);
    };
    const RailFile ok = expect_ok(v2(R"({"name": "a", "ratio": 0.25}, {"name": "b", "key": 2}, {"name": "c", "distance": 1})"));
    CHECK(ok.rails[0].markers[0].ratio == std::optional<double>(0.25));
    CHECK_FALSE(ok.rails[0].markers[0].key.has_value());
    CHECK(ok.rails[0].markers[1].key == std::optional<std::size_t>(2));
    CHECK_FALSE(ok.rails[0].markers[2].ratio.has_value());
    expect_error(v2(R"({"name": "a", "ratio": 0.25, "key": 1})"), ErrorCode::kUnsupported, "/rails/0/markers/0/ratio");
    expect_error(v2(R"({"name": "a", "ratio": 0.25, "distance": 1})"), ErrorCode::kUnsupported, "/rails/0/markers/0/ratio");
    expect_error(v2(R"({"name": "a", "distance": 1, "key": 1})"), ErrorCode::kUnsupported, "/rails/0/markers/0/key");
    const Failure none = expect_error(v2(R"({"name": "a"})"), ErrorCode::kMissingField, "/rails/0/markers/0/distance");
    CHECK(none.message().find("ratio") != std::string::npos);
    expect_error(v2(R"({"name": "a", "ratio": 2})"), ErrorCode::kOutOfRange, "/rails/0/markers/0/ratio");
    expect_error(v2(R"({"name": "a", "ratio": "half"})"), ErrorCode::kWrongType, "/rails/0/markers/0/ratio");
  }

  TEST_CASE("json: camera ranges") {
    expect_error(rail_on_line(R"("camera": {"yfov": 0})"), ErrorCode::kOutOfRange, "/rails/0/camera/yfov");
    expect_error(rail_on_line(R"("camera": {"yfov": 3.5})"), ErrorCode::kOutOfRange, "/rails/0/camera/yfov");
    expect_error(rail_on_line(R"("camera": {"znear": 0})"), ErrorCode::kOutOfRange, "/rails/0/camera/znear");
    expect_error(rail_on_line(R"("camera": {"znear": 10, "zfar": 10})"), ErrorCode::kOutOfRange, "/rails/0/camera/zfar");
    const RailFile ok = expect_ok(rail_on_line(R"("camera": {})"));
    CHECK(ok.rails[0].has_camera);
    CHECK(ok.rails[0].camera.yfov == 0.8);
    CHECK(ok.rails[0].camera.znear == 0.1);
    CHECK(ok.rails[0].camera.zfar == 1000.0);
  }

  TEST_CASE("json: rotation keys: count, closed seam, unit length, arity") {
    // The line has 3 knots.
    expect_error(rail_on_line(R"("orientation": {"mode": "keys", "rotations": [[0,0,0,1], [0,0,0,1]]})"), ErrorCode::kBadCount,
                 "/rails/0/orientation/rotations");
    expect_error(rail_on_line(R"("orientation": {"mode": "keys", "rotations": [[0,0,0,1], [0,0,0,0.5], [0,0,0,1]]})"),
                 ErrorCode::kOutOfRange, "/rails/0/orientation/rotations/1");
    expect_error(rail_on_line(R"("orientation": {"mode": "keys", "rotations": [[0,0,1], [0,0,0,1], [0,0,0,1]]})"),
                 ErrorCode::kWrongType, "/rails/0/orientation/rotations/0");
    expect_error(rail_on_line(R"("orientation": {"mode": "keys"})"), ErrorCode::kMissingField, "/rails/0/orientation/rotations");
    expect_error(rail_on_line(R"("orientation": {"mode": "keys", "rotations": [[0,0,0,1],[0,0,0,1],[0,0,0,1]], "interpolation": "squad"})"),
                 ErrorCode::kUnknownValue, "/rails/0/orientation/interpolation");
    // A closed linear path of 3 points has 4 knots; the last rotation must be the first (or its negation).
    const std::string loop = R"({"name": "loop", "kind": "linear", "closed": true, "points": [[0,0,0],[1,0,0],[1,1,0]]})";
    expect_error(document(loop, R"({"name": "r", "path": "loop", "orientation": {"mode": "keys",
                                   "rotations": [[0,0,0,1],[0,1,0,0],[1,0,0,0]]}})"),
                 ErrorCode::kBadCount, "/rails/0/orientation/rotations");
    expect_error(document(loop, R"({"name": "r", "path": "loop", "orientation": {"mode": "keys",
                                   "rotations": [[0,0,0,1],[0,1,0,0],[1,0,0,0],[0,1,0,0]]}})"),
                 ErrorCode::kOutOfRange, "/rails/0/orientation/rotations/3");
    CHECK(expect_ok(document(loop, R"({"name": "r", "path": "loop", "orientation": {"mode": "keys",
                                        "rotations": [[0,0,0,1],[0,1,0,0],[1,0,0,0],[0,0,0,-1]]}})")).rails.size() == 1);
  }

  TEST_CASE("json: a step path takes only keys timing") {
    const std::string step = R"({"name": "s", "kind": "step", "points": [[0,0,0],[1,0,0]]})";
    expect_error(document(step, R"({"name": "r", "path": "s", "timing": {"mode": "speed", "speed": 1}})"),
                 ErrorCode::kUnsupported, "/rails/0/timing/mode");
    expect_error(document(step, R"({"name": "r", "path": "s", "timing": {"mode": "duration", "duration": 1}})"),
                 ErrorCode::kUnsupported, "/rails/0/timing/mode");
    CHECK(expect_ok(document(step, R"({"name": "r", "path": "s", "timing": {"mode": "keys"}})")).rails.size() == 1);
  }

  TEST_CASE("json: wrap, forward and orientation mode must be known names") {
    expect_error(rail_on_line(R"("wrap": "bounce")"), ErrorCode::kUnknownValue, "/rails/0/wrap");
    expect_error(rail_on_line(R"("orientation": {"forward": "z"})"), ErrorCode::kUnknownValue, "/rails/0/orientation/forward");
    expect_error(rail_on_line(R"("orientation": {"mode": "frenet"})"), ErrorCode::kUnknownValue, "/rails/0/orientation/mode");
    expect_error(rail_on_line(R"("orientation": {"up": [0, 0, 0]})"), ErrorCode::kOutOfRange, "/rails/0/orientation/up");
    expect_error(rail_on_line(R"("orientation": {"up": [0, 1]})"), ErrorCode::kWrongType, "/rails/0/orientation/up");
  }

  TEST_CASE("json: look-at targets") {
    expect_error(rail_on_line(R"("orientation": {"mode": "look-at"})"), ErrorCode::kMissingField, "/rails/0/orientation/target");
    expect_error(rail_on_line(R"("orientation": {"mode": "look-at", "target": [0,0,0], "target_rail": "r"})"),
                 ErrorCode::kUnsupported, "/rails/0/orientation/target_rail");
    expect_error(rail_on_line(R"("orientation": {"mode": "look-at", "target_rail": "r"})"), ErrorCode::kUnresolvedName,
                 "/rails/0/orientation/target_rail");
    expect_error(rail_on_line(R"("orientation": {"mode": "look-at", "target_rail": "ghost"})"), ErrorCode::kUnresolvedName,
                 "/rails/0/orientation/target_rail");
    // Two rails may look at each other (each samples the other's position only).
    CHECK(expect_ok(document(line_path(), R"({"name": "a", "path": "line", "orientation": {"mode": "look-at", "target_rail": "b"}},
                                             {"name": "b", "path": "line", "orientation": {"mode": "look-at", "target_rail": "a"}})"))
              .rails.size() == 2);
  }

  TEST_CASE("json: unknown fields are warnings with their pointer, not errors") {
    ImportReport report;
    const RailFile file = expect_ok(
        R"({"pathrail": 1, "comment": "hi",
            "paths": [{"name": "line", "kind": "linear", "alpha": 0.5, "colour": "red", "a/b~c": 1,
                       "points": [[0,0,0],[10,0,0]]}],
            "rails": [{"name": "r", "path": "line", "timing": {"mode": "keys", "speed": 2},
                       "orientation": {"mode": "keys", "up": [0, 0, 1], "rotations": [[0,0,0,1],[0,0,0,1]]},
                       "camera": {"fov": 1}, "extra": null}]})",
        &report);
    CHECK(file.paths[0].alpha == kDefaultAlpha);  // alpha does not belong to linear: ignored
    CHECK(file.rails[0].timing.speed == 0.0);
    CHECK(file.rails[0].orientation.up == glm::dvec3(0, 1, 0));
    const std::vector<std::string> expected = {
        "/comment: unknown field",
        "/paths/0/alpha: unknown field",
        "/paths/0/colour: unknown field",
        "/paths/0/a~1b~0c: unknown field",
        "/rails/0/timing/speed: unknown field",
        "/rails/0/orientation/up: unknown field",
        "/rails/0/camera/fov: unknown field",
        "/rails/0/extra: unknown field",
    };
    CHECK(report.warnings == expected);
  }

  TEST_CASE("json: strict mode makes an unknown field an error") {
    JsonReadOptions strict;
    strict.strict = true;
    expect_error(rail_on_line(R"("timing": {"mode": "keys", "speed": 2})"), ErrorCode::kUnsupported, "/rails/0/timing/speed",
                 strict);
    expect_error(R"({"pathrail": 1, "paths": [], "x": 1})", ErrorCode::kUnsupported, "/x", strict);
    CHECK(expect_ok(fixture_text("every_field.json"), nullptr, strict).rails.size() == 9);
  }

  TEST_CASE("json: the first error in file order is the one reported") {
    // Path 0 is fine, path 1 has two problems: its missing kind comes first.
    expect_error(document(line_path("a") + R"(, {"name": "b", "points": [[0,0]]})", R"({"name": "r", "path": "zzz"})"),
                 ErrorCode::kMissingField, "/paths/1/kind");
  }
}
