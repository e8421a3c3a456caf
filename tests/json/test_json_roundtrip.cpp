// Reading the documented examples field by field, and write -> read round trips that must give
// back every double bit for bit: the documented example, a file with every field, awkward doubles,
// and seeded random paths of every kind with random rails.
#include <cfloat>
#include <cmath>
#include <limits>

#include "json_test_helpers.hpp"
#include "path_builders.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_check.hpp"
#include "random_paths.hpp"

using namespace pathrail;
using namespace pathrail_test;

TEST_SUITE("JsonRoundTrip") {
  TEST_CASE("json: the documented example reads as documented") {
    ImportReport report;
    const RailFile file = expect_ok(fixture_text("design_example.json"), &report);
    CHECK(report.warnings.empty());
    REQUIRE(file.paths.size() == 4);
    REQUIRE(file.rails.size() == 1);
    const RawPath& track = file.paths[0];
    CHECK(track.name == "track");
    CHECK(track.kind == PathKind::kCatmullRom);
    CHECK(track.alpha == 0.5);
    CHECK(track.alpha_given);
    CHECK_FALSE(track.closed);
    CHECK(track.dimensions == 3);
    REQUIRE(track.points.size() == 4);
    CHECK(track.points[1] == glm::dvec3(4, 0, 1));
    const RawPath& timed = file.paths[1];
    CHECK_FALSE(timed.alpha_given);
    CHECK(timed.times == std::vector<double>{0, 1.5, 3});
    CHECK(file.paths[2].kind == PathKind::kHermite);
    CHECK(file.paths[2].tangents[1] == glm::dvec3(1, -1, 0));
    CHECK(file.paths[3].kind == PathKind::kBezier);
    const RawRail& camera = file.rails[0];
    CHECK(camera.name == "camera");
    CHECK(camera.path == "track");
    CHECK(camera.timing.mode == TimingMode::kSpeed);
    CHECK(camera.timing.speed == 2.0);
    CHECK(camera.wrap == WrapMode::kClamp);
    CHECK(camera.orientation.mode == OrientationMode::kRmf);
    CHECK(camera.orientation.up == glm::dvec3(0, 1, 0));
    CHECK(camera.orientation.forward == ForwardAxis::kNegZ);
    REQUIRE(camera.roll.size() == 2);
    CHECK(camera.roll[1] == std::pair<double, double>(6.0, 0.3));
    CHECK(camera.has_camera);
    CHECK(camera.camera.yfov == 0.8);
    CHECK(camera.camera.znear == 0.1);
    CHECK(camera.camera.zfar == 1000.0);
    CHECK(file.find_path("timed") == &file.paths[1]);
    CHECK(file.find_path("nope") == nullptr);
    CHECK(file.find_rail("camera") == &file.rails[0]);
    CHECK(file.find_rail("track") == nullptr);
    check_round_trip(file);
  }

  TEST_CASE("json: a file with every field reads and round-trips") {
    ImportReport report;
    const RailFile file = expect_ok(fixture_text("every_field.json"), &report);
    CHECK(report.warnings.empty());
    REQUIRE(file.paths.size() == 8);
    REQUIRE(file.rails.size() == 9);
    const RawRail& runner = *file.find_rail("runner");
    REQUIRE(runner.markers.size() == 2);
    CHECK(runner.markers[0].name == "gate");
    CHECK(runner.markers[0].distance == 1.5);
    CHECK_FALSE(runner.markers[0].key.has_value());
    CHECK(runner.markers[1].key == std::optional<std::size_t>(0));
    const RawPath& cr = *file.find_path("cr");
    CHECK(cr.alpha == 1.0);
    CHECK(cr.tension == 0.25);
    CHECK(cr.ends == EndMode::kClamp);
    const RawPath& pairs = *file.find_path("h-pairs");
    CHECK(pairs.dimensions == 2);
    CHECK(pairs.points[2] == glm::dvec3(2, 1, 0));
    CHECK(pairs.in_tangents.size() == 3);
    CHECK(pairs.out_tangents[0] == glm::dvec3(1, 0, 0));
    const RawPath& rule = *file.find_path("h-rule");
    CHECK(rule.tension == 0.75);
    CHECK(rule.ends == EndMode::kClamp);
    CHECK(file.find_path("bez-loop")->closed);

    const RawRail& flyby = *file.find_rail("flyby");
    CHECK(flyby.timing.mode == TimingMode::kDuration);
    CHECK(flyby.timing.duration == 12.5);
    CHECK(flyby.timing.ease.kind == Ease::Kind::kCubicBezier);
    CHECK(flyby.timing.ease.name == "ease-in-out");
    CHECK(flyby.timing.ease.bezier == std::array<double, 4>{0.42, 0.0, 0.58, 1.0});
    CHECK(flyby.timing.start == 1.0);
    CHECK(flyby.timing.start_given);
    CHECK(flyby.wrap == WrapMode::kPingPong);
    CHECK(flyby.orientation.mode == OrientationMode::kTangent);
    CHECK(flyby.orientation.up == glm::dvec3(0, 0, 1));
    CHECK(flyby.orientation.forward == ForwardAxis::kPosZ);
    CHECK(flyby.scale[1].second == glm::dvec3(2, 2, 2));
    CHECK(flyby.camera.yfov_keys[1] == std::pair<double, double>(4, 1.1));
    const RawRail& custom = *file.find_rail("custom-ease");
    CHECK(custom.timing.ease.kind == Ease::Kind::kCubicBezier);
    CHECK(custom.timing.ease.name.empty());
    CHECK(custom.timing.ease.bezier == std::array<double, 4>{0.25, 0.1, 0.25, 1.0});
    CHECK(file.find_rail("smooth")->timing.ease.kind == Ease::Kind::kSmoothstep);
    CHECK(file.find_rail("runner")->wrap == WrapMode::kLoop);
    const RawRail& watcher = *file.find_rail("watcher");
    CHECK(watcher.timing.distance_keys.size() == 4);
    CHECK(watcher.orientation.target_rail == "runner");
    CHECK_FALSE(watcher.orientation.has_target);
    const RawRail& gazer = *file.find_rail("gazer");
    CHECK(gazer.orientation.has_target);
    CHECK(gazer.orientation.target == glm::dvec3(0, 10, 0));
    CHECK(gazer.orientation.forward == ForwardAxis::kNegX);
    const RawRail& spinner = *file.find_rail("spinner");
    CHECK(spinner.orientation.interpolation == RotationInterpolation::kCubic);
    REQUIRE(spinner.orientation.rotations.size() == 3);
    CHECK(file.find_rail("stepper")->timing.start == -2.0);
    const RawRail& def = *file.find_rail("default");
    CHECK(def.timing.mode == TimingMode::kKeys);
    CHECK_FALSE(def.timing.start_given);
    CHECK_FALSE(def.has_camera);
    check_round_trip(file);
  }

  TEST_CASE("json: quaternions are [x, y, z, w] in the file, whatever glm's storage order") {
    const std::string text = document(line_path(),
                                      R"({"name": "r", "path": "line", "orientation": {"mode": "keys",
                                          "rotations": [[0.1, 0.2, 0.3, 0.9273618495495703], [0, 0, 0, 1], [0, 0, 1, 0]]}})");
    const RailFile file = expect_ok(text);
    const glm::dquat& q = file.rails[0].orientation.rotations[0];
    CHECK(q.x == 0.1);
    CHECK(q.y == 0.2);
    CHECK(q.z == 0.3);
    CHECK(q.w == 0.9273618495495703);
    const std::string written = check_round_trip(file);
    CHECK(written.find("[0.1, 0.2, 0.3, 0.9273618495495703]") != std::string::npos);
  }

  TEST_CASE("json: output format: 2-space indent, number arrays on one line, floats always look like floats") {
    RailFile file;
    RawPath p;
    p.name = "flat";
    p.kind = PathKind::kLinear;
    p.dimensions = 2;
    p.points = {{0, 0, 0}, {1, 0.5, 0}, {-0.0, 1e21, 0}};
    file.paths.push_back(p);
    const std::string text = check_round_trip(file);
    const std::string expected =
        "{\n"
        "  \"pathrail\": 1,\n"
        "  \"paths\": [\n"
        "    {\n"
        "      \"name\": \"flat\",\n"
        "      \"kind\": \"linear\",\n"
        "      \"points\": [\n"
        "        [0.0, 0.0],\n"
        "        [1.0, 0.5],\n"
        "        [-0.0, 1e+21]\n"
        "      ]\n"
        "    }\n"
        "  ],\n"
        "  \"rails\": []\n"
        "}\n";
    CHECK(text == expected);
    const RailFile back = expect_ok(text);
    CHECK(std::signbit(back.paths[0].points[2].x));
  }

  TEST_CASE("json: awkward doubles come back bit for bit") {
    const double values[] = {0.1,
                             0.1 + 0.2,
                             1.0 / 3.0,
                             -0.0,
                             5e-324,
                             DBL_MIN,
                             std::nextafter(DBL_MIN, 0.0),
                             DBL_MAX,
                             -DBL_MAX,
                             std::nextafter(1.0, 2.0),
                             std::nextafter(1.0, 0.0),
                             9007199254740993.0,
                             1e15,
                             123456789012345678.0,
                             1e-7,
                             -2.5e-300};
    RailFile file;
    RawPath p;
    p.name = "odd";
    p.kind = PathKind::kLinear;
    for (double v : values) p.points.push_back({v, -v, v * 0.5});
    file.paths.push_back(p);
    check_round_trip(file);
  }

  TEST_CASE("json: knot and ratio keys and ratio markers are written as version 2, as objects") {
    RailFile file;
    RawPath p;
    p.name = "p";
    p.kind = PathKind::kLinear;
    p.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    file.paths.push_back(p);
    RawRail r;
    r.name = "r";
    r.path = "p";
    r.roll = {{0.5, 0.25}, {0.0, -0.5}};
    r.roll_anchors = {KeyAnchor::at_distance(), KeyAnchor::at_knot(2)};
    r.markers = {{"half", 0.0, std::nullopt, 0.5}};
    file.rails.push_back(r);
    const std::string text = check_round_trip(file);
    CHECK(text.rfind("{\n  \"pathrail\": 2,\n", 0) == 0);
    const std::string expected_roll =
        "      \"roll\": [\n"
        "        [0.5, 0.25],\n"
        "        {\n"
        "          \"key\": 2,\n"
        "          \"value\": -0.5\n"
        "        }\n"
        "      ],\n";
    CHECK(text.find(expected_roll) != std::string::npos);
    CHECK(text.find("\"ratio\": 0.5") != std::string::npos);

    // A ratio key, and the version falls back to 1 once nothing needs version 2.
    file.rails[0].roll_anchors[1] = KeyAnchor::at_ratio(0.1 + 0.2);
    CHECK(check_round_trip(file).find("\"ratio\": 0.30000000000000004") != std::string::npos);
    file.rails[0].markers.clear();
    file.rails[0].roll_anchors = {KeyAnchor::at_distance(), KeyAnchor::at_distance()};
    file.rails[0].roll[1].first = 1.5;
    const std::string v1 = check_round_trip(file);
    CHECK(v1.rfind("{\n  \"pathrail\": 1,\n", 0) == 0);
    file.rails[0].roll_anchors.clear();  // all distances, spelled either way: the same bytes
    CHECK(check_round_trip(file) == v1);
    // Keys of a camera that is not written do not make the file version 2.
    file.rails[0].camera.yfov_keys = {{0.0, 1.0}};
    file.rails[0].camera.yfov_anchors = {KeyAnchor::at_knot(1)};
    const Result<std::string> no_camera = write_rail_json(file);
    REQUIRE(no_camera.ok());
    CHECK(no_camera.value() == v1);
  }

  TEST_CASE("json: the writer refuses an anchor list that is not one per key, with the pointer") {
    RailFile file;
    RawPath p;
    p.name = "p";
    p.kind = PathKind::kLinear;
    p.points = {{0, 0, 0}, {1, 0, 0}};
    file.paths.push_back(p);
    RawRail r;
    r.name = "r";
    r.path = "p";
    r.has_camera = true;
    r.camera.yfov_keys = {{0.0, 1.0}, {1.0, 1.1}};
    r.camera.yfov_anchors = {KeyAnchor::at_knot(0)};
    file.rails.push_back(r);
    const Result<std::string> w = write_rail_json(file);
    REQUIRE_FALSE(w.ok());
    CHECK(w.status().code() == ErrorCode::kBadCount);
    CHECK(w.status().location() == "/rails/0/camera/yfov_keys");
    file.rails[0].camera.yfov_anchors = {KeyAnchor::at_knot(0), KeyAnchor::at_ratio(std::nan(""))};
    const Result<std::string> nan = write_rail_json(file);
    REQUIRE_FALSE(nan.ok());
    CHECK(nan.status().code() == ErrorCode::kNotFinite);
    CHECK(nan.status().location() == "/rails/0/camera/yfov_keys/1/ratio");
  }

  TEST_CASE("json: version-1 files stay version 1: the fixtures and random version-1 rails") {
    for (const char* name : {"design_example.json", "every_field.json"}) {
      CAPTURE(name);
      const std::string text = check_round_trip(expect_ok(fixture_text(name)));
      CHECK(text.rfind("{\n  \"pathrail\": 1,\n", 0) == 0);
    }
    Random rng(0x5EED0003);
    for (int c = 0; c < property_count(100); ++c) {
      RawPath path = random_raw_path(rng, PathKind::kCatmullRom, 1, 8);
      path.name = "p";
      if (!path.validate().ok()) continue;
      const BakedPath baked = bake(path);
      RailFile file;
      file.paths.push_back(path);
      file.rails.push_back(random_rail(rng, "a", "p", baked, ""));  // alone: no follow or look-at target
      CAPTURE(c);
      CHECK(check_round_trip(file).rfind("{\n  \"pathrail\": 1,\n", 0) == 0);
    }
  }

  TEST_CASE("json: random rails with knot and ratio keys and markers (version 2) round-trip bit for bit") {
    Random rng(0x5EED0002);
    const int per_kind = property_count(40);
    const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier,
                              PathKind::kBSpline,    PathKind::kLinear,  PathKind::kStep};
    int version_2 = 0, valid = 0;
    for (PathKind kind : kinds) {
      for (int c = 0; c < per_kind; ++c) {
        RawPath path = random_raw_path(rng, kind, 1, 8);
        path.name = "p";
        if (!path.validate().ok()) continue;
        const BakedPath baked = bake(path);
        RailFile file;
        file.paths.push_back(path);
        file.rails.push_back(random_rail(rng, "a", "p", baked, "b", /*anchors=*/true));
        file.rails.push_back(random_rail(rng, "b", "p", baked, "a", /*anchors=*/true));
        CAPTURE(c);
        CAPTURE(path_kind_name(kind));
        const std::string text = check_round_trip(file);
        if (text.rfind("{\n  \"pathrail\": 2,\n", 0) == 0) ++version_2;
        // The generator keeps the rails valid for their path: placed keys strictly increasing.
        for (const RawRail& r : file.rails) {
          const Status s = validate_rail_against_path(r, baked);
          INFO(s.to_string());
          CHECK((r.validate().ok() && s.ok()));
          valid += s.ok() ? 1 : 0;
        }
      }
    }
    CHECK(version_2 >= 3 * per_kind);
    CHECK(valid >= 10 * per_kind);
  }

  TEST_CASE("json: random paths of every kind, with random rails, round-trip bit for bit") {
    Random rng(0x5EED0001);
    const int per_kind = property_count(60);
    const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier,
                              PathKind::kBSpline,    PathKind::kLinear,  PathKind::kStep};
    int cases = 0;
    for (PathKind kind : kinds) {
      for (int c = 0; c < per_kind; ++c) {
        RailFile file;
        RawPath path = random_raw_path(rng, kind, 1, 8);
        path.name = "p";
        if (kind != PathKind::kBSpline && uniform_int(rng, 0, 4) == 0) {
          // Some 2D paths (z = 0 in points and tangents).
          path.dimensions = 2;
          for (auto* list : {&path.points, &path.tangents, &path.in_tangents, &path.out_tangents})
            for (glm::dvec3& v : *list) v.z = 0.0;
        }
        if (!path.validate().ok()) continue;  // e.g. a closed path made too short by the generator
        Result<BakedPath> baked = build_path(path);
        REQUIRE(baked.ok());
        file.paths.push_back(path);
        file.rails.push_back(random_rail(rng, "a", "p", baked.value(), "b"));
        file.rails.push_back(random_rail(rng, "b", "p", baked.value(), "a"));
        CAPTURE(c);
        CAPTURE(path_kind_name(kind));
        check_round_trip(file);
        ++cases;
      }
    }
    CHECK(cases >= 5 * per_kind);
  }
}
