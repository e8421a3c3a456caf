// The CLI's budgets (docs/cli.md): each at the limit (runs) and one over (exit 1 naming the file
// and place, with the option that raises it), the hostile cases that motivated them, and a
// malformed budget as a usage error (exit 2). Then streaming: `sample` writes its rows as it
// computes them, so 10^7 frames into a pipe stay within a few tens of megabytes.
#include <cmath>
#include <cstdio>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_runner.hpp"
#include "test_helpers.hpp"

namespace {

const std::string kFollow = std::string(PATHRAIL_SAMPLES_DATA) + "/follow_rail.json";

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A clamp rail on an open 10-unit line with two markers: one stretch of travel over the whole
// length, so the crossing bound is 2 x (1 lap + 2) = 6.
const char* kMarkers = R"({"pathrail": 1, "paths": [{"name": "p", "kind": "linear", "points": [[0, 0, 0], [10, 0, 0]]}],
  "rails": [{"name": "r", "path": "p", "timing": {"mode": "speed", "speed": 1},
             "markers": [{"name": "a", "distance": 2}, {"name": "b", "distance": 7}]}]})";

// A fast loop (speed 1e6 on a 9.4-unit circle) with 100 markers.
std::string fast_loop() {
  std::string points, markers;
  for (int i = 0; i < 100; ++i) {
    const double a = 6.283185307179586 * i / 100.0;
    points += (i ? ", [" : "[") + std::to_string(1.5 * std::cos(a)) + ", " + std::to_string(1.5 * std::sin(a)) + ", 0]";
    markers += std::string(i ? ", " : "") + "{\"name\": \"m" + std::to_string(i) + "\", \"distance\": " + std::to_string(0.09 * i) + "}";
  }
  return "{\"pathrail\": 1, \"paths\": [{\"name\": \"p\", \"kind\": \"catmull-rom\", \"closed\": true, \"points\": [" + points +
         "]}], \"rails\": [{\"name\": \"r\", \"path\": \"p\", \"wrap\": \"loop\", \"timing\": {\"mode\": \"speed\", \"speed\": 1e6}, "
         "\"markers\": [" + markers + "]}]}";
}

std::string rails_on_one_path(int rails, int points) {
  std::string text = "{\"pathrail\": 1, \"paths\": [{\"name\": \"p\", \"kind\": \"linear\", \"points\": [";
  for (int i = 0; i < points; ++i) text += (i ? ", [" : "[") + std::to_string(i) + ", 0, 0]";
  text += "]}], \"rails\": [";
  for (int i = 0; i < rails; ++i)
    text += std::string(i ? ", " : "") + "{\"name\": \"r" + std::to_string(i) + "\", \"path\": \"p\", \"timing\": {\"mode\": \"speed\", \"speed\": 1}}";
  return text + "]}";
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("cli budget: sample --max-crossings at the bound runs, one under it is exit 1 at the markers") {
  const std::string file = write_temp_file("budget_markers.json", kMarkers);
  const CliResult at = run_cli("sample " + file + " --crossings --fps 10 --max-crossings 6");
  INFO(at.err);
  CHECK(at.exit_code == 0);
  CHECK(count_lines(at.out) == 3);  // the header and both markers
  const CliResult over = run_cli("sample " + file + " --crossings --fps 10 --max-crossings 5");
  CHECK(over.exit_code == 1);
  CHECK(has(over.err, "budget_markers.json: /rails/0/markers: 2 markers over 101 frames may give up to 6 crossings, "
                      "more than the budget of 5 (--max-crossings)"));
  CHECK(run_cli("sample " + file + " --crossings --max-crossings lots").exit_code == 2);
  CHECK(run_cli("sample " + file + " --max-crossings 5").exit_code == 2);  // without --crossings
}

TEST_CASE("cli budget: a fast loop's laps x markers is refused before enumerating (it took 2.3 GB)") {
  const std::string file = write_temp_file("budget_fast_loop.json", fast_loop());
  const CliResult r = run_cli("sample " + file + " --crossings --duration 10");
  CHECK(r.exit_code == 1);
  CHECK(has(r.err, "budget_fast_loop.json: /rails/0/markers: 100 markers over 601 frames may give up to "));
  CHECK(r.out.empty());
}

TEST_CASE("cli budget: --max-rail-segments at rails x segments builds, one under is exit 1 at /rails") {
  const std::string file = write_temp_file("budget_rails.json", rails_on_one_path(4, 4));
  for (const char* verb : {"sample", "inspect"}) {
    const std::string extra = std::string(verb) == "sample" ? " --rail r0 --frames 2" : "";
    INFO(verb);
    // sample builds only the chosen rail: 3 rail segments.
    const long long need = std::string(verb) == "sample" ? 3 : 12;
    const CliResult at = run_cli(std::string(verb) + " " + file + extra + " --max-rail-segments " + std::to_string(need));
    INFO(at.err);
    CHECK(at.exit_code == 0);
    const CliResult over = run_cli(std::string(verb) + " " + file + extra + " --max-rail-segments " + std::to_string(need - 1));
    CHECK(over.exit_code == 1);
    CHECK(has(over.err, "budget_rails.json: /rails: "));
    CHECK(has(over.err, "rail segments, more than the budget of " + std::to_string(need - 1)));
  }
  CHECK(run_cli("inspect " + file + " --max-rail-segments -3").exit_code == 2);
}

TEST_CASE("cli budget: 65,536 rails on a 2,000-point path are exit 1 by the default budget") {
  const std::string file = write_temp_file("budget_many_rails.json", rails_on_one_path(65536, 2000));
  const CliResult r = run_cli("convert " + file + " --to gltf -o " + file + ".glb");
  CHECK(r.exit_code == 1);
  CHECK(has(r.err, "budget_many_rails.json: /rails: 65536 rails x 1999 segments = 131006464 rail segments, more than the budget of 4194304"));
  CHECK_FALSE(file_exists(file + ".glb"));
}

TEST_CASE("cli budget: --max-follow-work at the follow rail's work builds, one under is exit 1 at its timing") {
  // The budget's message gives the work; the same number is then the limit that passes.
  const CliResult probe = run_cli("sample " + kFollow + " --rail follow_camera --frames 2 --max-follow-work 1");
  REQUIRE(probe.exit_code == 1);
  CHECK(has(probe.err, "follow_rail.json: /rails/1/timing/rate: a follow rail bakes "));
  const std::size_t end = probe.err.find(" tracker steps");
  REQUIRE(end != std::string::npos);
  const std::size_t begin = probe.err.rfind(' ', end - 1) + 1;
  const long long work = std::stoll(probe.err.substr(begin, end - begin));
  CHECK(run_cli("sample " + kFollow + " --rail follow_camera --frames 2 --max-follow-work " + std::to_string(work)).exit_code == 0);
  CHECK(run_cli("sample " + kFollow + " --rail follow_camera --frames 2 --max-follow-work " + std::to_string(work - 1)).exit_code == 1);
}

TEST_CASE("cli budget: flatten and subdivide --max-points, at the output's points and one under") {
  const std::string file = write_temp_file(
      "budget_curve.json",
      R"({"pathrail": 1, "paths": [{"name": "c", "kind": "bezier", "points": [[0, 0, 0], [1, 2, 0], [2, -2, 0], [3, 0, 0]]}]})");
  // flatten: count the vertices at a free budget, then that many is the limit that passes.
  const CliResult free = run_cli("flatten " + file + " --tolerance 1e-4 --stats");
  REQUIRE(free.exit_code == 0);
  const std::size_t arrow = free.err.find("-> ");
  REQUIRE(arrow != std::string::npos);
  const long long n = std::stoll(free.err.substr(arrow + 3));
  const CliResult at = run_cli("flatten " + file + " --tolerance 1e-4 --max-points " + std::to_string(n));
  CHECK(at.exit_code == 0);
  CHECK(at.out == free.out);
  const CliResult over = run_cli("flatten " + file + " --tolerance 1e-4 --max-points " + std::to_string(n - 1));
  CHECK(over.exit_code == 1);
  CHECK(has(over.err, "budget_curve.json: /paths/0: flattening 'c' (1 segments, tolerance 1e-04) gives more than"));
  // The hostile tolerance stops at the default budget (it took gigabytes).
  const CliResult tiny = run_cli("flatten " + file + " --tolerance 1e-300 --max-depth 40");
  CHECK(tiny.exit_code == 1);
  CHECK(has(tiny.err, "the budget of 4000000 (--max-points)"));
  // subdivide: 4 points, open bspline, 3 levels: 4 -> 7 -> 13 -> 25.
  CHECK(run_cli("subdivide " + file + " --levels 3 --max-points 25").exit_code == 0);
  const CliResult sub = run_cli("subdivide " + file + " --levels 3 --max-points 24");
  CHECK(sub.exit_code == 1);
  CHECK(has(sub.err, "budget_curve.json: /paths/0: 3 levels of subdivision take the points to more than 24"));
  CHECK(run_cli("subdivide " + file + " --levels 3 --max-points x").exit_code == 2);
}

TEST_CASE("cli budget: eval --nearest and edit --max-work, at points x segments (edits x points) and one under") {
  const std::string file = write_temp_file(
      "budget_line4.json", R"({"pathrail": 1, "paths": [{"name": "l", "kind": "linear", "points": [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 0, 0]]}]})");
  // 2 query points x 3 segments = 6.
  CHECK(run_cli("eval " + file + " --nearest 0,1,0,2,2,0 --max-work 6").exit_code == 0);
  const CliResult near = run_cli("eval " + file + " --nearest 0,1,0,2,2,0 --max-work 5");
  CHECK(near.exit_code == 1);
  CHECK(has(near.err, "budget_line4.json: --nearest: 2 points x 3 segments of 'l' = 6, more than the budget of 5 (--max-work)"));
  CHECK(run_cli("eval " + file + " --param 1 --max-work 5").exit_code == 2);
  // 2 edits x (4 points + 1) = 10.
  const std::string out = file + ".edited.json";
  CHECK(run_cli("edit " + file + " --move 1 1,1,0 --remove 3 --max-work 10 -o " + out).exit_code == 0);
  const CliResult over = run_cli("edit " + file + " --move 1 1,1,0 --remove 3 --max-work 9 -o " + out + ".2");
  CHECK(over.exit_code == 1);
  CHECK(has(over.err, "budget_line4.json: /paths/0: 2 edits x 5 (the path's points + 1) = 10, more than the budget of 9 (--max-work)"));
  CHECK_FALSE(file_exists(out + ".2"));
}

// Peak resident memory of `command` (run by sh) and its output size, measured in a forked child so
// that earlier children of this test process do not count (ru_maxrss of RUSAGE_CHILDREN is a max
// over every child waited for).
struct Measured {
  long long bytes = -1;
  long max_rss_kb = -1;
  int status = -1;
};

Measured measure(const std::string& command) {
  int channel[2];
  REQUIRE(::pipe(channel) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(channel[0]);
    Measured m;
    if (FILE* p = ::popen(command.c_str(), "r")) {
      char buffer[1 << 16];
      m.bytes = 0;
      for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, p)) > 0;) m.bytes += static_cast<long long>(got);
      m.status = ::pclose(p);
    }
    struct rusage usage {};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    m.max_rss_kb = usage.ru_maxrss;
    (void)!::write(channel[1], &m, sizeof m);
    ::_exit(0);
  }
  ::close(channel[1]);
  Measured m;
  CHECK(::read(channel[0], &m, sizeof m) == static_cast<ssize_t>(sizeof m));
  ::close(channel[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return m;
}

#if defined(__SANITIZE_ADDRESS__)
#define PATHRAIL_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define PATHRAIL_TEST_SANITIZED 1
#endif
#endif

TEST_CASE("cli streaming: sample of 10^7 frames into a pipe keeps its peak memory in tens of megabytes") {
  // A line along -z, forward -z: identity rotations and whole numbers, so rows are short and the
  // run is about formatting and writing. Held in memory, 10^7 rows took over 6 GB.
#ifdef PATHRAIL_TEST_SANITIZED
  const long long frames = 1000000;  // ASan is ~10x slower; 10^6 rows held would still be ~600 MB
  const long max_kb = 200 * 1024;    // the sanitizer's own shadow memory and quarantine
#else
  const long long frames = 10000000;
  const long max_kb = 64 * 1024;
#endif
  const std::string file = write_temp_file(
      "stream_line.json", "{\"pathrail\": 1, \"paths\": [{\"name\": \"p\", \"kind\": \"linear\", \"points\": [[0, 0, 0], [0, 0, -" +
                              std::to_string(frames) + "]]}], \"rails\": [{\"name\": \"r\", \"path\": \"p\", \"timing\": {\"mode\": \"speed\", \"speed\": 1}}]}");
#ifdef PATHRAIL_TEST_SANITIZED
  // AddressSanitizer keeps freed memory in a quarantine of 256 MB by default: bounded, but it is
  // the sanitizer's memory, not the command's. A small one measures the command.
  const std::string env = "ASAN_OPTIONS=\"${ASAN_OPTIONS}:quarantine_size_mb=8\" ";
#else
  const std::string env;
#endif
  const Measured m = measure(env + std::string(PATHRAIL_CLI) + " sample " + file + " --fps 1 --frames " + std::to_string(frames));
  CHECK(m.status == 0);
  INFO("peak RSS " << m.max_rss_kb << " KiB for " << m.bytes << " bytes");
  CHECK(m.bytes > frames * 25);
  CHECK(m.max_rss_kb > 0);
  CHECK(m.max_rss_kb < max_kb);
  // -o streams into the temporary and renames it: the file holds every row.
  const std::string out = file + ".csv";
  const CliResult small = run_cli("sample " + file + " --fps 1 --frames 1000 -o " + out);
  CHECK(small.exit_code == 0);
  CHECK(count_lines(read_file(out)) == 1001);
}
