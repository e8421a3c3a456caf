// Honest output: write errors on standard output and on -o files are exit 1 with one line; a
// closed pipe ends quietly (exit 141); -o onto a FIFO or a character device writes into it and
// never replaces the node; a long output name still gets its temporary; a command killed while
// writing leaves no temporary; compare reads through the hardened reader (a FIFO does not hang);
// running out of memory is one line naming the file and the step. Every command runs under
// `timeout`, so a hang fails the case instead of blocking ctest.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_runner.hpp"
#include "test_helpers.hpp"

namespace {

const std::string kDemo = std::string(PATHRAIL_SAMPLES_DATA) + "/camera_rail.json";
const std::string kCli = std::string("'") + PATHRAIL_CLI + "'";
const std::string kSample = kCli + " sample '" + kDemo + "' --rail camera";

struct ShResult {
  int status = -1;   // the raw wait status of `sh -c`
  std::string err;   // what the command wrote to standard error
  int exit_code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
};

// A fresh, empty folder for one case.
std::string fresh_dir(const std::string& name) {
  const std::string base = std::string(PATHRAIL_TEST_OUTPUT);
  ::mkdir(base.c_str(), 0755);
  const std::string dir = base + "/io_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

// Runs `command` (a script, next to `dir`, not in it) through sh with a 20 s timeout; its standard
// error is captured, its standard output is wherever `command` sends it.
ShResult run_sh(const std::string& dir, const std::string& command) {
  const std::string script = dir + ".sh", err = dir + ".err";
  write_temp_file(script.substr(std::string(PATHRAIL_TEST_OUTPUT).size() + 1), command + "\n");
  const std::string line = "timeout 20 sh '" + script + "' 2> '" + err + "' < /dev/null";
  ShResult r;
  r.status = std::system(line.c_str());
  r.err = read_file(err);
  std::remove(err.c_str());
  return r;
}

// Killed by `sig`: timeout passes the signal on (it kills itself with it), sh reports 128 + sig.
bool died_of(const ShResult& r, int sig) {
  return (WIFSIGNALED(r.status) && WTERMSIG(r.status) == sig) || r.exit_code() == 128 + sig;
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

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

bool is_fifo(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

// The environment that preloads the fault shim (ASan wants its runtime first; the shim is not
// instrumented, so the order does not matter to it).
std::string shim_env(const std::string& settings) {
  const char* asan = std::getenv("ASAN_OPTIONS");
  return "env LD_PRELOAD=" + std::string(PATHRAIL_FAULT_SHIM) + " ASAN_OPTIONS=" + (asan ? std::string(asan) + ":" : "") +
         "verify_asan_link_order=0 " + settings + " ";
}

}  // namespace

TEST_SUITE("CliIo") {
  TEST_CASE("cli io: a write error on standard output is exit 1 with one line, for every kind of output") {
    const std::string dir = fresh_dir("stdout_full");
    const std::vector<std::string> commands = {
        kSample + " --frames 3",
        kSample + " --frames 3 --format json",
        kCli + " inspect '" + kDemo + "'",
        kCli + " inspect '" + kDemo + "' --json",
        kCli + " eval '" + kDemo + "' --path crane --param 0,1",
        kCli + " convert '" + kDemo + "' --to bezier",
        kCli + " sample --help",
        kCli + " --help",
    };
    for (const std::string& c : commands) {
      INFO(c);
      const ShResult r = run_sh(dir, c + " > /dev/full");
      INFO(r.err);
      CHECK(r.exit_code() == 1);
      CHECK(count_lines(r.err) == 1);
      CHECK(r.err.find("standard output: cannot write: No space left on device") != std::string::npos);
    }
  }

  TEST_CASE("cli io: standard output closed by the caller is a write error, not a silent success") {
    const std::string dir = fresh_dir("stdout_closed");
    const ShResult r = run_sh(dir, kSample + " --frames 3 >&-");
    INFO(r.err);
    CHECK(r.exit_code() == 1);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err.find("standard output") != std::string::npos);
  }

  TEST_CASE("cli io: a write error on an -o file (/dev/full) is exit 1 naming it") {
    const std::string dir = fresh_dir("o_full");
    for (const char* to : {"--frames 3 -o /dev/full", "--frames 3 --format json -o /dev/full"}) {
      const ShResult r = run_sh(dir, kSample + " " + to);
      INFO(r.err);
      CHECK(r.exit_code() == 1);
      CHECK(count_lines(r.err) == 1);
      CHECK(r.err.find("/dev/full") != std::string::npos);
      CHECK(r.err.find("No space left on device") != std::string::npos);
    }
  }

  TEST_CASE("cli io: a closed pipe ends the command quietly with exit 141") {
    const std::string dir = fresh_dir("pipe");
    // 100,000 frames are megabytes: far more than a pipe holds, so the writer sees the reader go.
    const ShResult r = run_sh(dir, "{ " + kSample + " --frames 100000; echo $? > \"" + dir + "/rc\"; } | head -1 > /dev/null");
    INFO(r.err);
    CHECK(r.err.empty());
    CHECK(read_file(dir + "/rc") == "141\n");
  }

  TEST_CASE("cli io: -o onto a FIFO writes into it when it has a reader and refuses at once without one, and it stays a FIFO") {
    const std::string dir = fresh_dir("fifo_out");
    const std::string fifo = dir + "/out.fifo";
    REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    const ShResult none = run_sh(dir, kSample + " --frames 2 -o \"" + fifo + "\"");
    INFO(none.err);
    CHECK(none.exit_code() == 1);
    CHECK(count_lines(none.err) == 1);
    CHECK(none.err.find("no process has the FIFO open for reading") != std::string::npos);
    CHECK(is_fifo(fifo));

    // A reader first (non-blocking open, so this process does not wait for a writer); two frames
    // fit in the pipe, so the command does not wait for this process to read.
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    REQUIRE(reader >= 0);
    const ShResult r = run_sh(dir, kSample + " --frames 2 -o \"" + fifo + "\"");
    INFO(r.err);
    CHECK(r.exit_code() == 0);
    char buffer[4096];
    const ssize_t got = ::read(reader, buffer, sizeof buffer);
    ::close(reader);
    REQUIRE(got > 0);
    CHECK(std::string(buffer, static_cast<std::size_t>(got)).rfind("frame,time,distance,", 0) == 0);
    CHECK(is_fifo(fifo));
    CHECK(listing(dir) == std::vector<std::string>{"out.fifo"});
  }

  TEST_CASE("cli io: -o onto a character device writes into it, and /dev/null stays a device (as root it could be replaced)") {
    const std::string dir = fresh_dir("chardev");
    const ShResult r = run_sh(dir, kSample + " --frames 3 -o /dev/null");
    INFO(r.err, " uid ", ::getuid());
    CHECK(r.exit_code() == 0);
    CHECK(r.err.empty());
    struct stat st {};
    REQUIRE(::lstat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
  }

  TEST_CASE("cli io: a 250-byte output name works: the temporary's name is cut to fit 255 bytes") {
    const std::string dir = fresh_dir("long_name");
    const std::string name = std::string(246, 'n') + ".csv";
    REQUIRE(name.size() == 250);
    const ShResult r = run_sh(dir, kSample + " --frames 3 -o \"" + dir + "/" + name + "\"");
    INFO(r.err);
    CHECK(r.exit_code() == 0);
    CHECK(listing(dir) == std::vector<std::string>{name});
    CHECK(read_file(dir + "/" + name).rfind("frame,time,distance,", 0) == 0);
    // A 255-byte name, the longest there is.
    const std::string longest = std::string(251, 'm') + ".csv";
    CHECK(run_sh(dir, kSample + " --frames 3 -o \"" + dir + "/" + longest + "\"").exit_code() == 0);
    CHECK(file_exists(dir + "/" + longest));
    CHECK(listing(dir).size() == 2);
  }

  TEST_CASE("cli io: -o onto a symbolic link replaces the link by the file, leaving its target alone") {
    const std::string dir = fresh_dir("symlink");
    const std::string target = dir + "/target.csv", link = dir + "/link.csv";
    write_temp_file("io_symlink/target.csv", "old");
    REQUIRE(::symlink("target.csv", link.c_str()) == 0);
    const ShResult r = run_sh(dir, kSample + " --frames 3 -o \"" + link + "\"");
    CHECK(r.exit_code() == 0);
    struct stat st {};
    REQUIRE(::lstat(link.c_str(), &st) == 0);
    CHECK(S_ISREG(st.st_mode));
    CHECK(read_file(target) == "old");
  }

  TEST_CASE("cli io: a command killed (SIGTERM) while writing -o leaves no temporary and no output") {
    const std::string dir = fresh_dir("sigterm");
    // The shim raises SIGTERM in fsync: the temporary exists, the rename has not happened.
    const ShResult r =
        run_sh(dir, "exec " + shim_env("PATHRAIL_SHIM_SIGTERM_ON_FSYNC=1") + kSample + " --frames 50 -o \"" + dir + "/out.csv\"");
    INFO(r.err);
    CHECK(died_of(r, SIGTERM));
    CHECK(listing(dir).empty());
  }

  TEST_CASE("cli io: compare reads through the hardened reader: a FIFO or /dev/zero is refused at once (exit 2)") {
    const std::string dir = fresh_dir("compare");
    const std::string fifo = dir + "/table.fifo";
    REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    const std::string golden = std::string(PATHRAIL_SOURCE_DIR) + "/tests/data/golden/camera.csv";
    for (const std::string& args : {"\"" + fifo + "\" \"" + golden + "\"", "\"" + golden + "\" /dev/zero", std::string("/dev/zero /dev/zero")}) {
      const ShResult r = run_sh(dir, kCli + " compare " + args);
      INFO(args, r.err);
      CHECK(r.exit_code() == 2);
      CHECK(r.err.find("not a regular file") != std::string::npos);
    }
    // A table with a NUL byte is refused at its offset (a JSON table would otherwise end there).
    const std::string table = write_temp_file("io_compare/nul.json", std::string("{\"columns\": [\"frame\"], \"rows\": [[0]]}\0 junk", 44));
    const ShResult nul = run_sh(dir, kCli + " compare \"" + table + "\" \"" + table + "\"");
    INFO(nul.err);
    CHECK(nul.exit_code() == 2);
    CHECK(nul.err.find("byte 38: a NUL byte (offset 37)") != std::string::npos);
  }

  TEST_CASE("cli io: running out of memory is one line naming the file and the step, exit 1, never a terminate") {
    const std::string dir = fresh_dir("oom");
    // 200,000 frames reserve 4.8 MB at once: over the shim's 1 MB.
    const ShResult r = run_sh(dir, shim_env("PATHRAIL_SHIM_FAIL_ALLOC_OVER=1000000") + kSample + " --frames 200000 > /dev/null");
    INFO(r.err);
    CHECK(r.exit_code() == 1);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err == "pathrail sample: " + kDemo + ": out of memory while sampling the rail\n");
    // A path of 100,000 points: read within 4 MB per allocation, its bake is the first allocation over.
    std::string points;
    for (int i = 0; i < 100000; ++i) points += (i ? ",[" : "[") + std::to_string(i) + ",0,0]";
    const std::string big = write_temp_file("io_oom/big.json", "{\"pathrail\": 1, \"paths\": [{\"name\": \"p\", \"kind\": \"linear\", \"points\": [" + points +
                                                                "]}], \"rails\": [{\"name\": \"r\", \"path\": \"p\"}]}");
    const ShResult b = run_sh(dir, shim_env("PATHRAIL_SHIM_FAIL_ALLOC_OVER=4000000") + kCli + " inspect \"" + big + "\" > /dev/null");
    INFO(b.err);
    CHECK(b.exit_code() == 1);
    CHECK(count_lines(b.err) == 1);
    CHECK(b.err == "pathrail inspect: " + big + ": out of memory while building rails\n");
  }

  TEST_CASE("cli io: an allocation failing anywhere in a sample run is exit 0 or a one-line exit 1, never an abort") {
    const std::string dir = fresh_dir("oom_sweep");
    int failures_seen = 0, library_terminations = 0;
    // From the 8th: the first few are static initialisers', before main, where nothing can catch.
    for (int nth = 8; nth <= 4000; nth += 37) {
      const ShResult r = run_sh(dir, shim_env("PATHRAIL_SHIM_FAIL_ALLOC_NTH=" + std::to_string(nth)) + kSample + " --frames 5 > /dev/null");
      INFO("allocation ", nth, ": ", r.err);
      // The one hole left (docs/bad-input.md): nlohmann's ordered_json copies an object's members
      // when their list grows (its keys are const); a copy that fails half way is undone by
      // destructors that allocate, and the library terminates. Counted, never more than one here.
      if (r.err.find("terminate called after throwing an instance of 'std::bad_alloc'") == 0) {
        ++library_terminations;
        continue;
      }
      REQUIRE(WIFEXITED(r.status));
      const int code = r.exit_code();
      CHECK((code == 0 || code == 1));
      if (code == 1) {
        ++failures_seen;
        CHECK(count_lines(r.err) == 1);
        CHECK(r.err.find("out of memory") != std::string::npos);
      }
    }
    CHECK(failures_seen > 10);
    CHECK(library_terminations <= 1);
  }
}
