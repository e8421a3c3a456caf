// The flatten, subdivide and convert --to svg verbs: output files, exit codes, warnings.
#include <string>

#include "cli_runner.hpp"
#include "pathrail/json.hpp"
#include "pathrail/path/path_builder.hpp"
#include "test_helpers.hpp"
#include "xml_check.hpp"

using namespace pathrail;

namespace {
const std::string kDemo = std::string(PATHRAIL_SAMPLES_DATA) + "/camera_rail.json";

RailFile read_back(const std::string& text) {
  Result<RailFile> file = read_rail_json(text);
  INFO(file.status().to_string());
  REQUIRE(file.ok());
  return std::move(file).value();
}
}  // namespace

TEST_SUITE("DrawingCli") {
  TEST_CASE("flatten and subdivide have --help and reject bad command-line values with exit 2") {
    for (const char* verb : {"flatten", "subdivide"}) {
      const CliResult r = run_cli(std::string(verb) + " --help");
      CHECK(r.exit_code == 0);
      CHECK(r.out.find("pathrail " + std::string(verb)) != std::string::npos);
    }
    CHECK(run_cli("flatten " + kDemo).exit_code == 2);
    CHECK(run_cli("flatten " + kDemo + " --tolerance -1").exit_code == 2);
    CHECK(run_cli("flatten " + kDemo + " --tolerance abc").exit_code == 2);
    CHECK(run_cli("subdivide " + kDemo).exit_code == 2);
    CHECK(run_cli("subdivide " + kDemo + " --levels 2 --scheme loop").exit_code == 2);
    CHECK(run_cli("subdivide " + kDemo + " --levels 2 --scheme custom").exit_code == 2);
    CHECK(run_cli("subdivide " + kDemo + " --levels 2 --weights 0.25,0.5,0.25").exit_code == 2);
    const CliResult bad = run_cli("subdivide " + kDemo + " --levels 2 --scheme custom --weights 0.3,0.3,0.3");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("must sum to 1 within 1e-12") != std::string::npos);
    CHECK(run_cli("convert " + kDemo + " --to svg --plane zx").exit_code == 2);
    CHECK(run_cli("convert " + kDemo + " --to svg --layers sparkles").exit_code == 2);
  }

  TEST_CASE("flatten writes linear paths with the same names, closure and times; rails kept when valid") {
    const std::string out = write_temp_file("flat.json", "");
    const CliResult r = run_cli("flatten " + kDemo + " --tolerance 0.01 --stats -o '" + out + "'");
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("polyline vertices") != std::string::npos);
    const RailFile file = read_back(read_file(out));
    REQUIRE(file.paths.size() == 2);
    CHECK(file.paths[0].name == "flythrough");
    CHECK(file.paths[0].kind == PathKind::kLinear);
    CHECK(file.paths[0].closed);
    CHECK(file.paths[1].name == "crane");
    CHECK(file.paths[1].kind == PathKind::kLinear);
    CHECK(file.paths[1].times.size() == file.paths[1].points.size());
    CHECK(file.paths[1].times.front() == 0.0);
    CHECK(file.paths[1].times.back() == 5.0);
    CHECK(file.rails.size() == 2);
    CHECK(file.paths[0].points.size() > 20);
  }

  TEST_CASE("rails that become invalid are dropped with a warning, step paths are bad input") {
    const std::string keyed = write_temp_file("keyed.json", R"({"pathrail": 1, "paths": [
      {"name": "p", "kind": "catmull-rom", "points": [[0, 0, 0], [4, 0, 1], [8, 2, 1]]}],
      "rails": [{"name": "r", "path": "p", "orientation": {"mode": "keys",
        "rotations": [[0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 1]]}}]})");
    const CliResult r = run_cli("flatten '" + keyed + "' --tolerance 0.001");
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("warning: /rails/0: rail 'r' dropped") != std::string::npos);
    CHECK(read_back(r.out).rails.empty());
    const CliResult s = run_cli("subdivide '" + keyed + "' --levels 1");
    REQUIRE(s.exit_code == 0);
    CHECK(s.err.find("rail 'r' dropped") != std::string::npos);
    // A rail that follows (or looks at) a dropped rail goes too, with the reason.
    const std::string follower = write_temp_file("follower.json", R"({"pathrail": 1, "paths": [
      {"name": "p", "kind": "catmull-rom", "points": [[0, 0, 0], [4, 0, 1], [8, 2, 1]]},
      {"name": "q", "kind": "linear", "points": [[0, 1, 0], [8, 1, 0]]}],
      "rails": [{"name": "r", "path": "p", "orientation": {"mode": "keys",
        "rotations": [[0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 1]]}},
       {"name": "cam", "path": "q", "timing": {"mode": "follow", "target_rail": "r", "smoothing_time": 0.2}},
       {"name": "eye", "path": "q", "orientation": {"mode": "look-at", "target_rail": "cam"}}]})");
    const CliResult f = run_cli("flatten '" + follower + "' --tolerance 0.001");
    REQUIRE(f.exit_code == 0);
    CHECK(f.err.find("rail 'cam' dropped: its target rail 'r' was dropped") != std::string::npos);
    CHECK(f.err.find("rail 'eye' dropped: its target rail 'cam' was dropped") != std::string::npos);
    CHECK(read_back(f.out).rails.empty());
    const std::string step = write_temp_file("step.json", R"({"pathrail": 1, "paths": [
      {"name": "s", "kind": "step", "points": [[0, 0, 0], [1, 0, 0]]}]})");
    for (const std::string& cmd : {std::string("flatten '") + step + "' --tolerance 0.1",
                                   std::string("subdivide '") + step + "' --levels 1"}) {
      const CliResult e = run_cli(cmd);
      CHECK(e.exit_code == 1);
      CHECK(e.err.find(step + ": /paths/0/kind: path 's' is a step path") == 0);
    }
  }

  TEST_CASE("flatten moves keys and markers placed at knots to the knots' vertices; subdivide, which keeps no knot, drops them") {
    for (const bool closed : {false, true}) {
      INFO("closed: ", closed);
      const std::string text = std::string(R"({"pathrail": 2, "paths": [
        {"name": "p", "kind": "catmull-rom", "closed": )") + (closed ? "true" : "false") + R"(,
         "points": [[0, 0, 0], [4, 0, 1], [8, 2, 1], [9, 6, 0]]}],
        "rails": [{"name": "r", "path": "p", "timing": {"mode": "speed", "speed": 1},
          "roll": [{"key": 1, "value": 0.5}, {"key": 2, "value": -0.5}],
          "markers": [{"name": "k2", "key": 2}, {"name": "end", "key": )" + (closed ? "4" : "3") + R"(}]}]})";
      const std::string file = write_temp_file(closed ? "knots_closed.json" : "knots_open.json", text);
      const RailFile input = read_back(text);
      Result<BakedPath> before = build_path(input.paths[0]);
      REQUIRE(before.ok());
      const CliResult r = run_cli("flatten '" + file + "' --tolerance 0.001");
      REQUIRE(r.exit_code == 0);
      const RailFile flat = read_back(r.out);
      REQUIRE(flat.rails.size() == 1);
      Result<BakedPath> after = build_path(flat.paths[0]);
      REQUIRE(after.ok());
      CHECK(after->knots().size() > before->knots().size());
      // Each moved knot index is a vertex at the old knot's point.
      const RawRail& rail = flat.rails[0];
      REQUIRE(rail.roll_anchors.size() == 2);
      const std::size_t old_knots[] = {1, 2};
      for (std::size_t i = 0; i < 2; ++i) {
        const std::size_t k = rail.roll_anchors[i].knot;
        CHECK(rail.roll_anchors[i].kind == KeyAnchor::Kind::kKnot);
        CHECK(k > old_knots[i]);
        const glm::dvec3 was = before->position({old_knots[i], 0.0});
        const glm::dvec3 is = k < after->segment_count() ? after->position({k, 0.0}) : after->position({k - 1, 1.0});
        CHECK(glm::length(was - is) <= 1e-12);
      }
      REQUIRE(rail.markers.size() == 2);
      CHECK(*rail.markers[1].key == after->knots().size() - 1);  // the last knot stays the last
      const CliResult s = run_cli("subdivide '" + file + "' --levels 1");
      REQUIRE(s.exit_code == 0);
      CHECK(s.err.find("rail 'r' dropped: its keys or markers are placed at knots") != std::string::npos);
      CHECK(read_back(s.out).rails.empty());
    }
  }

  TEST_CASE("subdivide bspline with --limit puts the points on the runtime bspline curve") {
    const std::string file = write_temp_file("bs.json", R"({"pathrail": 1, "paths": [
      {"name": "loop", "kind": "bspline", "closed": true, "points": [[0, 0], [4, 0], [5, 3], [1, 4]]}]})");
    const CliResult r = run_cli("subdivide '" + file + "' --levels 3 --limit");
    REQUIRE(r.exit_code == 0);
    const RailFile out = read_back(r.out);
    REQUIRE(out.paths.size() == 1);
    CHECK(out.paths[0].dimensions == 2);
    CHECK(out.paths[0].closed);
    REQUIRE(out.paths[0].points.size() == 32);
    RawPath raw;
    raw.kind = PathKind::kBSpline;
    raw.closed = true;
    raw.points = {{0, 0, 0}, {4, 0, 0}, {5, 3, 0}, {1, 4, 0}};
    const BakedPath curve = std::move(build_path(raw)).value();
    for (std::size_t j = 0; j < 32; ++j)
      CHECK_VEC3_NEAR(out.paths[0].points[j], curve.evaluate_param(static_cast<double>(j) / 8.0).position, 1e-12);
    const CliResult chaikin = run_cli("subdivide '" + file + "' --levels 2 --scheme chaikin");
    CHECK(chaikin.exit_code == 0);
    CHECK(read_back(chaikin.out).paths[0].points.size() == 16);
  }

  TEST_CASE("convert --to svg writes a well-formed picture, and demo writes one too") {
    const std::string out = write_temp_file("demo.svg", "");
    const CliResult r = run_cli("convert " + kDemo + " --to svg --plane xz --layers all -o '" + out + "'");
    REQUIRE(r.exit_code == 0);
    const XmlCheck xml = check_xml(read_file(out));
    INFO(xml.error);
    CHECK(xml.ok);
    const CliResult one = run_cli("convert " + kDemo + " --to svg --path crane");
    REQUIRE(one.exit_code == 0);
    CHECK(one.out.find("crane (hermite)") != std::string::npos);
    CHECK(one.out.find("flythrough") == std::string::npos);
    CHECK(run_cli("convert " + kDemo + " --to svg --path nothing").exit_code == 1);
    const std::string dir = std::string(PATHRAIL_TEST_OUTPUT) + "/demo_out";
    const CliResult demo = run_cli("demo --out '" + dir + "'");
    REQUIRE(demo.exit_code == 0);
    CHECK(demo.out.find("camera_rail.svg") != std::string::npos);
    CHECK(check_xml(read_file(dir + "/camera_rail.svg")).ok);
  }
}
