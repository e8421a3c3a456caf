// The `pathrail` command: exit codes, error lines, output formats (docs/cli.md).
#include <cmath>
#include <string>

#include "cli_runner.hpp"
#include "pathrail/json.hpp"
#include "pathrail/path/path_builder.hpp"
#include "test_helpers.hpp"

namespace {
const std::string kDemo = std::string(PATHRAIL_SAMPLES_DATA) + "/camera_rail.json";

const char* kSimple = R"({"pathrail": 1, "paths": [
  {"name": "track", "kind": "catmull-rom", "alpha": 0.5, "points": [[0, 0, 0], [4, 0, 1], [8, 2, 1], [12, 2, 0]]}]})";

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}
}  // namespace

TEST_SUITE("Cli") {
  TEST_CASE("every verb has --help, and unknown verbs or options are usage errors (exit 2)") {
    for (const char* verb : {"inspect", "convert", "eval", "sample", "compare", "demo", "edit"}) {
      const CliResult r = run_cli(std::string(verb) + " --help");
      CHECK(r.exit_code == 0);
      CHECK(r.out.find("pathrail " + std::string(verb)) != std::string::npos);
    }
    CHECK(run_cli("--help").exit_code == 0);
    CHECK(run_cli("").exit_code == 2);
    CHECK(run_cli("frobnicate").exit_code == 2);
    CHECK(run_cli("inspect --bogus x.json").exit_code == 2);
    CHECK(run_cli("inspect").exit_code == 2);
    CHECK(run_cli("eval " + kDemo + " --path crane").exit_code == 2);  // no query
    CHECK(run_cli("convert " + kDemo + " --to nonsense").exit_code == 2);
  }

  TEST_CASE("bad input exits 1 with one line naming the file and the JSON pointer") {
    const std::string bad = write_temp_file("bad_points.json", R"({"pathrail": 1, "paths": [
      {"name": "a", "kind": "linear", "points": [[0, 0, 0], [1, 0, 0]]},
      {"name": "b", "kind": "linear", "points": [[0, 0, 0], [1, 0, 0]]},
      {"name": "c", "kind": "linear", "points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0], [5, 0, 0], [6, 0, 0], [7, 0]]}]})");
    const CliResult r = run_cli("inspect '" + bad + "'");
    CHECK(r.exit_code == 1);
    CHECK(r.err == bad + ": /paths/2/points/7: expected 3 numbers, got 2\n");
    CHECK(r.out.empty());
    const CliResult missing = run_cli("inspect /nonexistent/rail.json");
    CHECK(missing.exit_code == 1);
    CHECK(missing.err.find("/nonexistent/rail.json") == 0);
    CHECK(count_lines(missing.err) == 1);
  }

  TEST_CASE("inspect reports kinds, segments, lengths and continuity, also as JSON") {
    const CliResult text = run_cli("inspect " + kDemo);
    CHECK(text.exit_code == 0);
    CHECK(text.out.find("path \"flythrough\": catmull-rom") != std::string::npos);
    CHECK(text.out.find("join at knot 0 (seam)") != std::string::npos);
    CHECK(text.out.find("motion from 0 s for 5 s") != std::string::npos);  // crane: keys timing over its times
    CHECK(text.out.find("arc length table:") != std::string::npos);
    const CliResult json = run_cli("inspect --json " + kDemo);
    CHECK(json.exit_code == 0);
    CHECK(json.out.find("\"paths\": [{\"name\": \"flythrough\", \"kind\": \"catmull-rom\", \"closed\": true, \"segments\": 8") != std::string::npos);
    CHECK(json.out.find("\"joins\": [{\"knot\": 1, \"c\": 0, \"g\": 1, \"parameter\": \"global\"") != std::string::npos);
    CHECK(json.out.find("\"knot\": 1, \"c\": 1, \"g\": 1, \"parameter\": \"time\"") != std::string::npos);  // crane
  }

  TEST_CASE("eval --param prints exact key positions and derivatives, CSV and JSON") {
    const std::string file = write_temp_file("simple.json", kSimple);
    const CliResult r = run_cli("eval '" + file + "' --param 0,1,2.5,3 --derivatives");
    REQUIRE(r.exit_code == 0);
    const std::string header = "param,px,py,pz,dx,dy,dz,ddx,ddy,ddz\n";
    REQUIRE(r.out.substr(0, header.size()) == header);
    CHECK(r.out.find("\n0,0,0,0,") != std::string::npos);
    CHECK(r.out.find("\n1,4,0,1,") != std::string::npos);
    CHECK(r.out.find("\n3,12,2,0,") != std::string::npos);
    CHECK(count_lines(r.out) == 5);
    const CliResult j = run_cli("eval '" + file + "' --param 1 --format json");
    CHECK(j.out == "{\"columns\": [\"param\", \"px\", \"py\", \"pz\"], \"rows\": [[1, 4, 0, 1]]}\n");
    // Outside [0, n] on an open path is bad input.
    const CliResult out_of_range = run_cli("eval '" + file + "' --param 3.5");
    CHECK(out_of_range.exit_code == 1);
    CHECK(out_of_range.err.find("--param 3.5") != std::string::npos);
  }

  TEST_CASE("eval numbers read back bit-identical to the library's own evaluation") {
    const std::string file = write_temp_file("simple2.json", kSimple);
    const CliResult r = run_cli("eval '" + file + "' --param 0.1,1.7,2.9");
    REQUIRE(r.exit_code == 0);
    const auto parsed = pathrail::read_rail_json(kSimple);
    REQUIRE(parsed.ok());
    const auto path = pathrail::build_path(parsed->paths[0]);
    REQUIRE(path.ok());
    std::size_t line_start = r.out.find('\n') + 1;
    for (double p : {0.1, 1.7, 2.9}) {
      const std::size_t line_end = r.out.find('\n', line_start);
      const std::string line = r.out.substr(line_start, line_end - line_start);
      line_start = line_end + 1;
      double values[4];
      std::size_t pos = 0;
      for (double& v : values) {
        const std::size_t comma = line.find(',', pos);
        v = std::stod(line.substr(pos, comma - pos));
        pos = comma + 1;
      }
      const glm::dvec3 expected = path->evaluate_param(p).position;
      CHECK(values[0] == p);
      CHECK(values[1] == expected.x);
      CHECK(values[2] == expected.y);
      CHECK(values[3] == expected.z);
    }
  }

  TEST_CASE("eval --time uses the path's own times and derivatives per second") {
    const CliResult r = run_cli("eval " + kDemo + " --path crane --time 0,2,5 --derivatives");
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("\n0,0,1,0,0,4,0,") != std::string::npos);  // tangent (0,4,0) per second
    CHECK(r.out.find("\n2,0,6,-4,0,3,-5,") != std::string::npos);
    CHECK(r.out.find("\n5,3,8,-8,4,0,-2,") != std::string::npos);
    // Two paths and no --path: bad input that says how to choose.
    const CliResult ambiguous = run_cli("eval " + kDemo + " --time 0");
    CHECK(ambiguous.exit_code == 1);
    CHECK(ambiguous.err.find("--path") != std::string::npos);
  }

  TEST_CASE("convert --to bezier writes a rail file that evaluates to the same curve") {
    const std::string out = std::string(PATHRAIL_TEST_OUTPUT) + "/demo.bezier.json";
    std::remove(out.c_str());
    const CliResult r = run_cli("convert " + kDemo + " --to bezier -o '" + out + "'");
    REQUIRE(r.exit_code == 0);
    const auto original = pathrail::read_rail_file(kDemo);
    const auto converted = pathrail::read_rail_file(out);
    REQUIRE(original.ok());
    REQUIRE(converted.ok());
    REQUIRE(converted->paths.size() == original->paths.size());
    CHECK(converted->rails.size() == original->rails.size());
    for (std::size_t i = 0; i < original->paths.size(); ++i) {
      CHECK(converted->paths[i].kind == pathrail::PathKind::kBezier);
      const auto a = pathrail::build_path(original->paths[i]);
      const auto b = pathrail::build_path(converted->paths[i]);
      REQUIRE(a.ok());
      REQUIRE(b.ok());
      REQUIRE(a->segment_count() == b->segment_count());
      CHECK(a->knots() == b->knots());
      for (std::size_t s = 0; s < a->segment_count(); ++s)
        for (int k = 0; k < 4; ++k) CHECK(a->segments()[s].p[k] == b->segments()[s].p[k]);
    }
  }

  TEST_CASE("a failed convert leaves no output file behind") {
    const std::string bad = write_temp_file("bad_kind.json", R"({"pathrail": 1, "paths": [{"name": "a", "kind": "spiral", "points": [[0,0,0],[1,0,0]]}]})");
    const std::string out = std::string(PATHRAIL_TEST_OUTPUT) + "/should_not_exist.json";
    std::remove(out.c_str());
    const CliResult r = run_cli("convert '" + bad + "' --to bezier -o '" + out + "'");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("/paths/0/kind") != std::string::npos);
    CHECK_FALSE(file_exists(out));
  }

  TEST_CASE("demo runs the main job and says where its outputs are") {
    const std::string dir = std::string(PATHRAIL_TEST_OUTPUT) + "/demo";
    const CliResult r = run_cli("demo --out '" + dir + "'");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find(dir + "/camera_rail.bezier.json") != std::string::npos);
    CHECK(file_exists(dir + "/camera_rail.bezier.json"));
  }
}

TEST_SUITE("CliSample") {
  TEST_CASE("sample prints the columns of docs/cli.md, frame k at start + k / fps") {
    const CliResult r = run_cli("sample " + kDemo + " --rail camera --fps 30 --frames 4");
    REQUIRE(r.exit_code == 0);
    const std::string header = "frame,time,distance,px,py,pz,qx,qy,qz,qw,sx,sy,sz,yfov\n";
    REQUIRE(r.out.substr(0, header.size()) == header);
    CHECK(count_lines(r.out) == 5);
    CHECK(r.out.find("\n0,0,0,0,2,10,") != std::string::npos);
    // Speed 4 units/s: distance = 4 t; frame 3 at t = 3/30 = 0.1.
    CHECK(r.out.find("\n3,0.1,0.4,") != std::string::npos);
    const CliResult v = run_cli("sample " + kDemo + " --rail crane_camera --frames 1 --velocity --format json");
    REQUIRE(v.exit_code == 0);
    CHECK(v.out.find("\"columns\": [\"frame\", \"time\", \"distance\", \"px\", \"py\", \"pz\", \"qx\", \"qy\", \"qz\", \"qw\", "
                     "\"sx\", \"sy\", \"sz\", \"yfov\", \"vx\", \"vy\", \"vz\", \"wx\", \"wy\", \"wz\"]") == 1);
  }

  TEST_CASE("sample --duration S gives floor(S fps + 1e-9) + 1 frames, the default the whole rail") {
    const CliResult r = run_cli("sample " + kDemo + " --rail crane_camera --duration 0.1 --fps 30");
    REQUIRE(r.exit_code == 0);
    CHECK(count_lines(r.out) == 1 + 4);  // k = 0 .. 3 (0.1 * 30 = 3 up to rounding)
    const CliResult whole = run_cli("sample " + kDemo + " --rail crane_camera --fps 10");
    REQUIRE(whole.exit_code == 0);
    CHECK(count_lines(whole.out) == 1 + 51);  // 5 s at 10 fps: k = 0 .. 50
    // Past the end of a clamp rail every channel holds its end value: the last point (3, 8, -8).
    CHECK(whole.out.find("\n50,5,") != std::string::npos);
    const CliResult after = run_cli("sample " + kDemo + " --rail crane_camera --start 9 --frames 1");
    CHECK(after.out.find("\n0,9,13.86") != std::string::npos);
    CHECK(after.out.find(",3,8,-8,") != std::string::npos);
  }

  TEST_CASE("sample --at-distance places the rail at distances: the timed frames' rows at their distance") {
    const CliResult timed = run_cli("sample " + kDemo + " --rail camera --fps 30 --frames 4");
    const CliResult placed = run_cli("sample " + kDemo + " --rail camera --at-distance 0,0.4");
    REQUIRE(timed.exit_code == 0);
    REQUIRE(placed.exit_code == 0);
    CHECK(placed.out.substr(0, placed.out.find('\n')) == timed.out.substr(0, timed.out.find('\n')));
    CHECK(count_lines(placed.out) == 3);
    // Speed 4 units/s: the frame at t = 0.1 is at distance 0.4; the row at 0.4 is that frame's pose.
    const std::string prefix = "\n3,0.1,0.4,";
    const std::size_t at = timed.out.find(prefix);
    REQUIRE(at != std::string::npos);
    const std::size_t from = at + prefix.size();
    const std::string pose = timed.out.substr(from, timed.out.find('\n', from) - from);  // px .. yfov
    CHECK(placed.out.find("\n1,0,0.4," + pose + "\n") != std::string::npos);
    CHECK(placed.out.find("\n0,0,0,0,2,10,") != std::string::npos);
    // The camera's path is closed: distances wrap (100 is 100 - L, -5 is L - 5).
    const CliResult wrapped = run_cli("sample " + kDemo + " --rail camera --at-distance -5,100 --format json");
    REQUIRE(wrapped.exit_code == 0);
    CHECK(wrapped.out.find("[0, 0, 53.06315202286238, ") != std::string::npos);
    CHECK(wrapped.out.find("[1, 0, 41.93684797713762, ") != std::string::npos);
    // The crane's is open: clamped to its ends, the last point (3, 8, -8).
    const CliResult clamped = run_cli("sample " + kDemo + " --rail crane_camera --at-distance -5,0,1e9");
    REQUIRE(clamped.exit_code == 0);
    const std::size_t first = clamped.out.find('\n') + 1, second = clamped.out.find('\n', first) + 1;
    const std::size_t third = clamped.out.find('\n', second) + 1;
    CHECK(clamped.out.substr(first + 2, second - first - 2) == clamped.out.substr(second + 2, third - second - 2));
    CHECK(clamped.out.find(",3,8,-8,", third) != std::string::npos);
    // Usage: no time flags with it, numbers only; a rail looking at another rail is refused.
    CHECK(run_cli("sample " + kDemo + " --rail camera --at-distance 1 --fps 30").exit_code == 2);
    CHECK(run_cli("sample " + kDemo + " --rail camera --at-distance 1 --velocity").exit_code == 2);
    CHECK(run_cli("sample " + kDemo + " --rail camera --at-distance 1,x").exit_code == 2);
    CHECK(run_cli("sample " + kDemo + " --rail camera --at-distance inf").exit_code == 2);
    const CliResult watcher =
        run_cli("sample " + std::string(PATHRAIL_TEST_DATA) + "/rails/every_field.json --rail watcher --at-distance 1");
    CHECK(watcher.exit_code == 1);
    CHECK(watcher.err.find("looks at another rail") != std::string::npos);
  }

  TEST_CASE("sample usage errors and choosing a rail") {
    CHECK(run_cli("sample " + kDemo + " --frames 3").exit_code == 1);  // two rails, none chosen
    CHECK(run_cli("sample " + kDemo + " --rail nope --frames 3").exit_code == 1);
    CHECK(run_cli("sample " + kDemo + " --rail camera --fps 0").exit_code == 2);
    CHECK(run_cli("sample " + kDemo + " --rail camera --frames 3 --duration 2").exit_code == 2);
    CHECK(run_cli("sample " + kDemo + " --rail camera --frames -3").exit_code == 2);
  }

  TEST_CASE("compare: equal files, a tolerance, quaternion sign, the first differing frame and column") {
    const std::string a = std::string(PATHRAIL_TEST_OUTPUT) + "/golden_a.csv";
    REQUIRE(run_cli("sample " + kDemo + " --rail camera --frames 20 -o '" + a + "'").exit_code == 0);
    CHECK(run_cli("compare '" + a + "' '" + a + "'").exit_code == 0);
    std::string text = read_file(a);
    // Change frame 7's py slightly, and flip the sign of frame 2's quaternion.
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      lines.push_back(text.substr(start, end - start));
      start = end + 1;
    }
    auto set_cell = [&](std::size_t line, std::size_t column, const std::string& value) {
      std::vector<std::string> cells;
      std::size_t s = 0;
      while (true) {
        const std::size_t c = lines[line].find(',', s);
        cells.push_back(lines[line].substr(s, c == std::string::npos ? std::string::npos : c - s));
        if (c == std::string::npos) break;
        s = c + 1;
      }
      cells[column] = value;
      std::string joined;
      for (std::size_t i = 0; i < cells.size(); ++i) joined += (i ? "," : "") + cells[i];
      lines[line] = joined;
    };
    auto cell = [&](std::size_t line, std::size_t column) {
      std::size_t s = 0;
      for (std::size_t i = 0; i < column; ++i) s = lines[line].find(',', s) + 1;
      return std::stod(lines[line].substr(s, lines[line].find(',', s) - s));
    };
    for (std::size_t c = 6; c <= 9; ++c) set_cell(3, c, std::to_string(-cell(3, c)));  // frame 2, q -> -q (rounded)
    set_cell(8, 4, std::to_string(cell(8, 4) + 1e-3));                                  // frame 7, py
    std::string changed;
    for (const std::string& l : lines) changed += l + "\n";
    const std::string b = write_temp_file("golden_b.csv", changed);
    const CliResult r = run_cli("compare '" + a + "' '" + b + "' --tol 1e-5");
    CHECK(r.exit_code == 1);
    CHECK(r.out.find("frame 7, column py") == 0);
    CHECK(run_cli("compare '" + a + "' '" + b + "' --tol 1e-2").exit_code == 0);
    // JSON against CSV of the same frames compares equal.
    const std::string j = std::string(PATHRAIL_TEST_OUTPUT) + "/golden_a.json";
    REQUIRE(run_cli("sample " + kDemo + " --rail camera --frames 20 --format json -o '" + j + "'").exit_code == 0);
    CHECK(run_cli("compare '" + a + "' '" + j + "'").exit_code == 0);
    // Trouble is exit 2.
    CHECK(run_cli("compare '" + a + "' /nonexistent.csv").exit_code == 2);
    CHECK(run_cli("compare '" + a + "'").exit_code == 2);
  }

  TEST_CASE("eval --distance: equally spaced points along the path, bad input past the end") {
    const std::string file = write_temp_file("line.json", R"({"pathrail": 1, "paths": [
      {"name": "l", "kind": "bezier", "points": [[0, 0, 0], [0.5, 0, 0], [3, 0, 0], [4, 0, 0]]}]})");
    const CliResult r = run_cli("eval '" + file + "' --distance 0,1,2,4 --derivatives");
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("distance,px,py,pz,dx,dy,dz,ddx,ddy,ddz\n0,0,0,0,1,0,0,") == 0);
    CHECK(r.out.find("\n4,4,0,0,1,0,0,") != std::string::npos);
    const CliResult exact = run_cli("eval '" + file + "' --distance 1 --exact");
    CHECK(exact.out.find("\n1,1,0,0\n") != std::string::npos);
    CHECK(run_cli("eval '" + file + "' --distance 4.5").exit_code == 1);
  }
}

TEST_SUITE("Readme") {
  TEST_CASE("the README's C++ example is samples/hello_rail/main.cpp verbatim") {
    const std::string readme = read_file(std::string(PATHRAIL_SOURCE_DIR) + "/README.md");
    const std::string code = read_file(std::string(PATHRAIL_SOURCE_DIR) + "/samples/hello_rail/main.cpp");
    const std::string begin = "<!-- hello_rail:begin -->\n```cpp\n";
    const std::size_t at = readme.find(begin);
    REQUIRE(at != std::string::npos);
    const std::size_t end = readme.find("```\n<!-- hello_rail:end -->", at);
    REQUIRE(end != std::string::npos);
    CHECK(readme.substr(at + begin.size(), end - at - begin.size()) == code);
  }
}

TEST_SUITE("Golden") {
  TEST_CASE("the demo rails sample to their committed golden frames") {
    for (const char* rail : {"camera", "crane_camera"}) {
      CAPTURE(rail);
      const std::string golden = std::string(PATHRAIL_SOURCE_DIR) + "/tests/data/golden/" + rail + ".csv";
      const std::string now = std::string(PATHRAIL_TEST_OUTPUT) + "/golden_now_" + rail + ".csv";
      REQUIRE(run_cli("sample " + kDemo + " --rail " + rail + " --fps 60 -o '" + now + "'").exit_code == 0);
      const CliResult r = run_cli("compare '" + golden + "' '" + now + "' --tol 1e-9");
      INFO(r.out);
      CHECK(r.exit_code == 0);
    }
  }
}

TEST_SUITE("PublicTestHelpers") {
  TEST_CASE("CHECK_FRAMES_MATCH and compare_frame_tables agree with pathrail compare") {
    const std::string golden = read_file(std::string(PATHRAIL_SOURCE_DIR) + "/tests/data/golden/camera.csv");
    const CliResult now = run_cli("sample " + kDemo + " --rail camera --fps 60");
    REQUIRE(now.exit_code == 0);
    CHECK_FRAMES_MATCH(now.out, golden, 1e-9);
    const CliResult json = run_cli("sample " + kDemo + " --rail camera --fps 60 --format json");
    CHECK_FRAMES_MATCH(json.out, golden, 1e-9);
    // A changed value is found at its frame and column.
    std::string changed = golden;
    const std::size_t row5 = [&] {
      std::size_t p = 0;
      for (int i = 0; i < 6; ++i) p = changed.find('\n', p) + 1;
      return p;
    }();
    changed.insert(changed.find(',', changed.find(',', changed.find(',', changed.find(',', row5) + 1) + 1) + 1) + 1, "1");
    const pathrail::testing::FrameTableDifference d = pathrail::testing::compare_frame_tables(changed, golden, 1e-6);
    CHECK_FALSE(d.equal);
    CHECK(d.frame == 5);
    CHECK(d.column == "py");
  }

  TEST_CASE("CHECK_TRANSFORM_NEAR treats q and -q as the same rotation") {
    pathrail::Transform a, b;
    a.position = {1, 2, 3};
    b.position = {1, 2, 3 + 1e-12};
    a.rotation = glm::normalize(glm::dquat(0.5, 0.5, -0.5, 0.5));
    b.rotation = -a.rotation;
    CHECK_TRANSFORM_NEAR(a, b, 1e-9, 1e-12, 0.0);
    CHECK(pathrail::testing::quaternion_difference(a.rotation, glm::dquat(1, 0, 0, 0)) > 0.1);
  }
}
