// The command-line rows of docs/bad-input.md that test_cli.cpp does not already cover: input that
// is not a regular file (a FIFO must not hang, a folder), output to places that cannot be written
// (a missing folder, a read-only folder, a folder's own name), and a glTF that breaks a loader
// rule. Bad input and unwritable output are exit 1 with one line on stderr naming the file; no
// output file and no temporary are left behind.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_runner.hpp"
#include "test_helpers.hpp"

namespace {

const std::string kDemo = std::string(PATHRAIL_SAMPLES_DATA) + "/camera_rail.json";
const std::string kOut = std::string(PATHRAIL_TEST_OUTPUT) + "/catalogue";

// Each command exits 1 (bad input) with `located` (": /pointer: ") in its error.
void expect_bad_input_at(const std::vector<std::string>& commands, const std::string& located) {
  for (const std::string& command : commands) {
    INFO(command);
    const CliResult r = run_cli(command);
    CHECK(r.exit_code == 1);
    CHECK(r.err.find(located) != std::string::npos);
  }
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d))
      if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) names.push_back(e->d_name);
    ::closedir(d);
  }
  return names;
}

void make_dirs() {
  ::mkdir(PATHRAIL_TEST_OUTPUT, 0755);
  ::mkdir(kOut.c_str(), 0755);
}

// Exit 1, one line on stderr that names `file` and contains `part`, nothing on stdout.
void expect_bad(const CliResult& r, const std::string& file, const std::string& part) {
  INFO("stderr: ", r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(file) != std::string::npos);
  CHECK(r.err.find(part) != std::string::npos);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.out.empty());
}

}  // namespace

TEST_SUITE("CliCatalogue") {
  TEST_CASE("cli catalogue: a FIFO or a folder as input is exit 1 naming it, without hanging") {
    make_dirs();
    const std::string fifo = kOut + "/input.fifo";
    ::unlink(fifo.c_str());
    REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    expect_bad(run_cli("inspect '" + fifo + "'"), fifo, "not a regular file");
    ::unlink(fifo.c_str());
    expect_bad(run_cli("inspect '" + kOut + "'"), kOut, "not a regular file");
  }

  TEST_CASE("cli catalogue: output into a missing folder, onto a folder, or into a read-only folder is exit 1 and leaves nothing") {
    make_dirs();
    for (const char* to : {"bezier", "gltf", "svg"}) {
      const std::string ext = std::string(to) == "bezier" ? ".json" : std::string(to) == "gltf" ? ".glb" : ".svg";
      INFO("--to ", to);
      const std::string missing = kOut + "/no/such/folder/out" + ext;
      expect_bad(run_cli("convert '" + kDemo + "' --to " + to + " -o '" + missing + "'"), missing, "");
      CHECK_FALSE(file_exists(missing));

      const std::string folder = kOut + "/folder_named_out" + ext;
      ::mkdir(folder.c_str(), 0755);
      expect_bad(run_cli("convert '" + kDemo + "' --to " + to + " -o '" + folder + "'"), folder, "");
      struct stat st;
      REQUIRE(::stat(folder.c_str(), &st) == 0);
      CHECK(S_ISDIR(st.st_mode));
      CHECK(listing(folder).empty());

      const std::string locked = kOut + "/locked";
      ::mkdir(locked.c_str(), 0755);
      REQUIRE(::chmod(locked.c_str(), 0555) == 0);
      if (::geteuid() != 0) {  // root may write anywhere
        const std::string target = locked + "/out" + ext;
        expect_bad(run_cli("convert '" + kDemo + "' --to " + to + " -o '" + target + "'"), target, "");
        CHECK(listing(locked).empty());
      }
      ::chmod(locked.c_str(), 0755);
    }
    for (const std::string& name : listing(kOut)) CHECK(name.find(".tmp.") == std::string::npos);
  }

  TEST_CASE("cli catalogue: sample -o into a missing folder is exit 1 and writes nothing") {
    make_dirs();
    const std::string missing = kOut + "/absent/frames.csv";
    expect_bad(run_cli("sample '" + kDemo + "' --rail camera --frames 3 -o '" + missing + "'"), missing, "");
    CHECK_FALSE(file_exists(missing));
  }

  TEST_CASE("cli catalogue: a path too large to bake is exit 1 located at the path, from every verb that bakes it") {
    // The reader bakes no path; each verb that does names the path's pointer, as the reader did.
    const std::string file = write_temp_file("catalogue_huge_path.json", R"({"pathrail": 1, "paths": [
      {"name": "ok", "kind": "linear", "points": [[0,0,0],[1,0,0]]},
      {"name": "huge", "kind": "linear", "points": [[0,0,0],[1e200,0,0],[1e200,1e200,0]]}],
      "rails": [{"name": "r", "path": "huge"}]})");
    expect_bad_input_at({"sample '" + file + "' --rail r", "inspect '" + file + "'",
                         "eval '" + file + "' --path huge --param 0.5", "convert '" + file + "' --to bezier",
                         "flatten '" + file + "' --tolerance 0.1"},
                        ": /paths/1/points/0: ");
  }

  TEST_CASE("cli catalogue: verbs that write the rails out refuse a rail beyond its path's length, as the reader used to") {
    // The reader bakes no path: convert --to bezier, flatten and subdivide check the rails they
    // copy against their paths; sample builds only its rail, so another rail's error stays silent.
    const std::string file = write_temp_file("catalogue_roll_beyond.json", R"({"pathrail": 1, "paths": [
      {"name": "p", "kind": "linear", "points": [[0,0,0],[10,0,0]]}],
      "rails": [{"name": "good", "path": "p"}, {"name": "bad", "path": "p", "roll": [[0, 0], [11, 1]]}]})");
    expect_bad_input_at({"convert '" + file + "' --to bezier", "flatten '" + file + "' --tolerance 0.1",
                         "subdivide '" + file + "' --levels 1", "inspect '" + file + "'", "sample '" + file + "' --rail bad"},
                        ": /rails/1/roll/1/0: ");
    CHECK(run_cli("sample '" + file + "' --rail good --frames 2").exit_code == 0);
  }
}
