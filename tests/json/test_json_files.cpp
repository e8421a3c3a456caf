// read_rail_file and write_file_atomic: unreadable, oversized and special files, and writes that
// fail leaving the old target byte-identical and no temporary behind.
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "json_test_helpers.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

// A fresh temporary folder, removed (with its files) at the end of the test.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/pathrail-json-XXXXXX";
    REQUIRE(::mkdtemp(pattern) != nullptr);
    path_ = pattern;
  }
  ~TempDir() {
    for (const std::string& name : entries()) {
      const std::string full = path_ + "/" + name;
      struct stat st {};
      if (::lstat(full.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
        ::rmdir(full.c_str());
      } else {
        ::unlink(full.c_str());
      }
    }
    ::rmdir(path_.c_str());
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    if (DIR* d = ::opendir(path_.c_str())) {
      while (dirent* e = ::readdir(d)) {
        const std::string n = e->d_name;
        if (n != "." && n != "..") names.push_back(n);
      }
      ::closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::string path_;
};

std::string slurp(const std::string& name) {
  std::ifstream in(name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& name, const std::string& bytes) {
  std::ofstream out(name, std::ios::binary);
  out << bytes;
}

}  // namespace

TEST_SUITE("JsonFiles") {
  TEST_CASE("json: read_rail_file reads a fixture") {
    ImportReport report;
    const Result<RailFile> r = read_rail_file(fixture_path("design_example.json"), {}, &report);
    INFO(r.status().to_string());
    REQUIRE(r.ok());
    CHECK(r.value().paths.size() == 4);
  }

  TEST_CASE("json: a missing file or a folder is kIoError naming the file") {
    TempDir dir;
    const std::string missing = dir.file("missing.json");
    const Result<RailFile> r = read_rail_file(missing);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == ErrorCode::kIoError);
    CHECK(r.status().location() == missing);
    CHECK(r.status().message().find("No such file") != std::string::npos);
    const Result<RailFile> folder = read_rail_file(dir.path());
    REQUIRE_FALSE(folder.ok());
    CHECK(folder.status().code() == ErrorCode::kIoError);
  }

  TEST_CASE("json: a FIFO is refused without hanging") {
    TempDir dir;
    const std::string fifo = dir.file("pipe.json");
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const Result<RailFile> r = read_rail_file(fifo);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == ErrorCode::kIoError);
  }

  TEST_CASE("json: file size is checked before reading: at the limit and one byte over") {
    TempDir dir;
    const std::string name = dir.file("rail.json");
    const std::string text = document(line_path());
    spit(name, text);
    JsonReadOptions options;
    options.max_file_bytes = text.size();
    CHECK(read_rail_file(name, options).ok());
    options.max_file_bytes = text.size() - 1;
    const Result<RailFile> r = read_rail_file(name, options);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == ErrorCode::kLimitExceeded);
  }

  TEST_CASE("json: parse errors from a file keep their JSON pointer") {
    TempDir dir;
    const std::string name = dir.file("bad.json");
    spit(name, document(R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1,0]]})"));
    const Result<RailFile> r = read_rail_file(name);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().to_string() == "/paths/0/points/1: expected 3 numbers, got 2");
  }

  TEST_CASE("json: write_file_atomic writes, replaces, keeps permissions and leaves no temporary") {
    TempDir dir;
    const std::string name = dir.file("out.json");
    REQUIRE(write_file_atomic(name, "first").ok());
    CHECK(slurp(name) == "first");
    REQUIRE(::chmod(name.c_str(), 0640) == 0);
    REQUIRE(write_file_atomic(name, "second, longer").ok());
    CHECK(slurp(name) == "second, longer");
    struct stat st {};
    REQUIRE(::stat(name.c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0640);
    REQUIRE(write_file_atomic(name, "").ok());
    CHECK(slurp(name).empty());
    CHECK(dir.entries() == std::vector<std::string>{"out.json"});
  }

  TEST_CASE("json: a write into a missing folder, or under a regular file, fails with kIoError") {
    TempDir dir;
    const std::string in_missing = dir.file("no-such-folder/out.json");
    const Status a = write_file_atomic(in_missing, "x");
    CHECK(a.code() == ErrorCode::kIoError);
    CHECK(a.message().find(in_missing) != std::string::npos);
    spit(dir.file("plain"), "old");
    const Status b = write_file_atomic(dir.file("plain/out.json"), "x");
    CHECK(b.code() == ErrorCode::kIoError);
    CHECK(slurp(dir.file("plain")) == "old");
    CHECK(dir.entries() == std::vector<std::string>{"plain"});
  }

  TEST_CASE("json: a write that cannot replace a folder leaves it and no temporary") {
    TempDir dir;
    REQUIRE(::mkdir(dir.file("target").c_str(), 0755) == 0);
    spit(dir.file("keep"), "old");
    const Status s = write_file_atomic(dir.file("target"), "x");
    CHECK(s.code() == ErrorCode::kIoError);
    struct stat st {};
    REQUIRE(::stat(dir.file("target").c_str(), &st) == 0);
    CHECK(S_ISDIR(st.st_mode));
    CHECK(dir.entries() == std::vector<std::string>{"keep", "target"});
  }

  TEST_CASE("json: a write that fails halfway (file size limit, as on a full disk) leaves the old file byte-identical") {
    TempDir dir;
    const std::string name = dir.file("rail.json");
    const std::string old = fixture_text("every_field.json");
    spit(name, old);
    rlimit saved {};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
    void (*previous)(int) = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = 64;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    const Status s = write_file_atomic(name, std::string(4096, 'x'));
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    INFO(s.to_string());
    CHECK(s.code() == ErrorCode::kIoError);
    CHECK(s.message().find(name) != std::string::npos);
    CHECK(slurp(name) == old);
    CHECK(dir.entries() == std::vector<std::string>{"rail.json"});
  }

  TEST_CASE("json: a NUL byte is a syntax error at its offset, after the document or inside it") {
    const std::string doc = document(R"({"name": "a", "kind": "linear", "points": [[0,0,0],[1,0,0]]})");
    REQUIRE(read_rail_json(doc).ok());
    const Result<RailFile> after = read_rail_json(doc + std::string(1, '\0') + "ignored?");
    REQUIRE_FALSE(after.ok());
    CHECK(after.status().code() == ErrorCode::kParseError);
    CHECK(after.status().to_string().rfind("syntax error at byte " + std::to_string(doc.size() + 1) + ": a NUL byte (offset " +
                                               std::to_string(doc.size()) + ")",
                                           0) == 0);
    std::string inside = doc;
    const std::size_t at = inside.find("linear");
    inside[at] = '\0';  // in a string: nlohmann would call it an unexpected end of input
    const Result<RailFile> in = read_rail_json(inside);
    REQUIRE_FALSE(in.ok());
    CHECK(in.status().message().find("(offset " + std::to_string(at) + ")") != std::string::npos);
    // Escaped as \u0000 inside a string it is text like any other (the name then has a NUL).
    const Result<RailFile> escaped = read_rail_json(document(R"({"name": "a\u0000b", "kind": "linear", "points": [[0,0,0],[1,0,0]]})"));
    REQUIRE(escaped.ok());
    CHECK(escaped.value().paths[0].name == std::string("a\0b", 3));
  }

  TEST_CASE("json: write_file_atomic writes into a FIFO with a reader, refuses one without, and never replaces it") {
    TempDir dir;
    const std::string fifo = dir.file("out.fifo");
    REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    const Status none = write_file_atomic(fifo, "x");
    CHECK(none.code() == ErrorCode::kIoError);
    CHECK(none.message().find("no process has the FIFO open for reading") != std::string::npos);
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    REQUIRE(reader >= 0);
    REQUIRE(write_file_atomic(fifo, "through the pipe").ok());
    char buffer[64] = {};
    CHECK(::read(reader, buffer, sizeof buffer) == 16);
    ::close(reader);
    CHECK(std::string(buffer) == "through the pipe");
    struct stat st {};
    REQUIRE(::lstat(fifo.c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
    CHECK(dir.entries() == std::vector<std::string>{"out.fifo"});
  }

  TEST_CASE("json: write_file_atomic writes into a character device and reports its write errors") {
    REQUIRE(write_file_atomic("/dev/null", "gone").ok());
    struct stat st {};
    REQUIRE(::lstat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    const Status full = write_file_atomic("/dev/full", "x");
    CHECK(full.code() == ErrorCode::kIoError);
    CHECK(full.message() == "cannot write /dev/full: No space left on device");
  }

  TEST_CASE("json: write_file_atomic takes names up to 255 bytes: the temporary's name is cut to fit") {
    TempDir dir;
    for (std::size_t length : {240u, 243u, 250u, 255u}) {
      const std::string name = std::string(length - 5, 'x') + ".json";
      INFO(length);
      REQUIRE(write_file_atomic(dir.file(name), "long").ok());
      CHECK(slurp(dir.file(name)) == "long");
      ::unlink(dir.file(name).c_str());
    }
    // Cut at a character boundary: 2-byte characters never leave half of one in the temporary.
    std::string wide;
    while (wide.size() < 250) wide += "\xc3\xa9";
    REQUIRE(write_file_atomic(dir.file(wide), "wide").ok());
    CHECK(dir.entries() == std::vector<std::string>{wide});
  }

  TEST_CASE("json: remove_pending_temporaries unlinks the temporary of a write in progress (as a signal handler would)") {
    TempDir dir;
    const std::string name = dir.file("rail.json");
    spit(name, "old");
    CHECK(remove_pending_temporaries() == 0);
    // SIGXFSZ arrives inside the write, while the temporary exists: the handler removes it.
    static volatile std::sig_atomic_t removed = -1;
    removed = -1;
    rlimit saved {};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
    void (*previous)(int) = std::signal(SIGXFSZ, [](int) { removed = remove_pending_temporaries(); });
    rlimit small = saved;
    small.rlim_cur = 64;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    const Status s = write_file_atomic(name, std::string(4096, 'x'));
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    CHECK(s.code() == ErrorCode::kIoError);
    CHECK(removed == 1);
    CHECK(slurp(name) == "old");
    CHECK(dir.entries() == std::vector<std::string>{"rail.json"});
    CHECK(remove_pending_temporaries() == 0);
  }

  TEST_CASE("json: written files read back equal") {
    TempDir dir;
    const Result<RailFile> file = read_rail_json(fixture_text("every_field.json"));
    REQUIRE(file.ok());
    const Result<std::string> text = write_rail_json(file.value());
    REQUIRE(text.ok());
    const std::string name = dir.file("copy.json");
    REQUIRE(write_file_atomic(name, text.value()).ok());
    const Result<RailFile> back = read_rail_file(name);
    REQUIRE(back.ok());
    CHECK(difference(file.value(), back.value()).empty());
  }
}
