// `pathrail edit`: the edits go through PathEditor, the written file's path is the editor's path
// (a fresh build of it is bit for bit the incrementally re-baked one), knot markers follow their
// knots, and bad edits exit 1 naming the edit without writing anything.
#include <cstdio>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

#include "../editing/edit_checks.hpp"
#include "cli_runner.hpp"
#include "pathrail/json.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/tools/path_editor.hpp"

using namespace pathrail;

namespace {

std::string walk_file(int count) {
  std::ostringstream s;
  s.precision(17);
  s << R"({"pathrail": 1, "paths": [{"name": "walk", "kind": "catmull-rom", "points": [)";
  double x = 0, y = 0;
  for (int i = 0; i < count; ++i) {
    x += 1.0 + 0.37 * ((i * 7) % 5);
    y += 0.5 * (((i * 13) % 7) - 3);
    s << (i ? ", " : "") << "[" << x << ", " << y << ", " << 0.1 * (i % 3) << "]";
  }
  s << R"(]}], "rails": [{"name": "cam", "path": "walk", "markers": [{"name": "half", "key": )" << count / 2
    << R"(}, {"name": "at5", "key": 5}]}]})";
  return s.str();
}

RailFile read(const std::string& path) {
  Result<RailFile> f = read_rail_file(path);
  REQUIRE(f);
  return std::move(f).value();
}

}  // namespace

TEST_SUITE("Cli") {
  TEST_CASE("edit writes the path the editing API made, and a fresh build of it is the same bits") {
    const std::string in = write_temp_file("edit_walk.json", walk_file(40));
    const std::string out = write_temp_file("edit_walk.out.json", "");
    const CliResult r = run_cli("edit " + in + " --move 10 12,3,1 --insert 20 30,1,0 --remove 3 --insert-at 17.5 --stats -o " + out);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("--move 10 12,3,1: re-baked 4 of 39 segments") != std::string::npos);
    // The same edits in process.
    const RailFile input = read(in);
    Result<PathEditor> editor = PathEditor::create(input.paths[0]);
    REQUIRE(editor);
    REQUIRE(editor->move_point(10, {12, 3, 1}));
    REQUIRE(editor->insert_point(20, {30, 1, 0}));
    REQUIRE(editor->remove_point(3));
    REQUIRE(editor->insert_at_distance(17.5));
    const RailFile written = read(out);
    REQUIRE(written.paths.size() == 1);
    CHECK(written.paths[0].points == editor->raw().points);
    Result<BakedPath> fresh = build_path(written.paths[0]);
    REQUIRE(fresh);
    pathrail_fixtures::Random rng(3);
    editing::check_same_path(*editor->path(), *fresh, rng);
    // Knot markers follow their knots: 20 -> 21 (insert at 20) -> 20 (remove 3) -> 20 (the insert at
    // distance 17.5 lands in an earlier segment, so -> 21); 5 -> 5 -> 4 -> 4 or 5 likewise.
    REQUIRE(written.rails.size() == 1);
    const SegmentLocation at = [&] {
      Result<PathEditor> e = PathEditor::create(input.paths[0]);
      REQUIRE(e);
      REQUIRE(e->move_point(10, {12, 3, 1}));
      REQUIRE(e->insert_point(20, {30, 1, 0}));
      REQUIRE(e->remove_point(3));
      return e->path()->locate_distance_exact(17.5);
    }();
    const std::size_t inserted = at.segment + 1;
    CHECK(*written.rails[0].markers[0].key == (20 >= inserted ? 21u : 20u));
    CHECK(*written.rails[0].markers[1].key == (4 >= inserted ? 5u : 4u));
  }

  TEST_CASE("edit: bad edits exit 1 naming the edit and write nothing; bad usage exits 2") {
    const std::string in = write_temp_file("edit_bad.json", walk_file(12));
    const std::string out = std::string(PATHRAIL_TEST_OUTPUT) + "/edit_bad.out.json";
    std::remove(out.c_str());
    struct Case {
      const char* args;
      const char* names;
    };
    const Case bad[] = {
        {"--remove 12", "--remove 12: edit: remove point 12: the path has 12 points"},
        {"--move 40 1,2,3", "--move 40 1,2,3: edit: move point 40"},
        {"--move 2 1,2,inf", "--move 2 1,2,inf: edit: move point 2: coordinates must be finite"},
        {"--insert-at -4", "--insert-at -4: edit: insert at distance"},
        {"--move 1 1,-1.5,0", "--move 1 1,-1.5,0: edit: move point 1: repeats a neighbouring point"},
    };
    for (const Case& c : bad) {
      const CliResult r = run_cli("edit " + in + " " + c.args + " -o " + out);
      INFO(std::string(c.args), " -> ", r.err);
      CHECK(r.exit_code == 1);
      CHECK(r.err.find(c.names) != std::string::npos);
      CHECK(r.err.find("/paths/0") != std::string::npos);
      CHECK_FALSE(file_exists(out));
    }
    CHECK(run_cli("edit " + in + " -o " + out).exit_code == 2);                // no edit
    CHECK(run_cli("edit " + in + " --move 1 -o " + out).exit_code == 2);       // no point
    CHECK(run_cli("edit " + in + " --move 1 2,3").exit_code == 2);            // no -o
    CHECK(run_cli("edit " + in + " --path nope --remove 1 -o " + out).exit_code != 0);
    CHECK(run_cli("edit --help").exit_code == 0);
  }

  TEST_CASE("a key marker at the end of a ping-pong leg fires on the frame the rail arrives there") {
    // A 4-unit line at speed 1: the rail is at the end at t = 4 and 12, back at the start at t = 8;
    // at 7 fps those are frames 28, 84 and 56 exactly, and the marker's distance is exactly 4.
    const std::string in = write_temp_file("ping_pong_line.json", R"({"pathrail": 1,
      "paths": [{"name": "line", "kind": "linear", "points": [[0, 0, 0], [4, 0, 0]]}],
      "rails": [{"name": "pp", "path": "line", "timing": {"mode": "speed", "speed": 1}, "wrap": "ping-pong",
                 "markers": [{"name": "end", "key": 1}, {"name": "start", "key": 0}]}]})");
    const CliResult r = run_cli("sample " + in + " --rail pp --fps 7 --duration 12 --crossings");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out ==
          "frame,time,marker,name,direction,distance\n"
          "28,4,0,end,1,4\n"
          "56,8,1,start,-1,0\n"
          "84,12,0,end,1,4\n");
  }
}
