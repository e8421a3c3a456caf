// pathrail::import, the plumbing both importers share (importers/common): the file reader with its
// size limit, the SAX limit pre-pass with each importer's dialect, ImportReport, and the
// error-location convention (pathrail/import.hpp) as the rail-file reader follows it.
#include <cstddef>
#include <string>

#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "json_test_helpers.hpp"
#include "pathrail/import.hpp"
#include "pathrail/importers/file_read.hpp"
#include "pathrail/importers/sax_prepass.hpp"

using namespace pathrail;
using Kind = importers::FileReadError::Kind;

namespace {

// A temporary folder with one file; both removed at the end.
struct Scratch {
  Scratch() {
    char pattern[] = "/tmp/pathrail-import-XXXXXX";
    REQUIRE(::mkdtemp(pattern) != nullptr);
    dir = pattern;
    file = dir + "/data.txt";
  }
  ~Scratch() {
    ::unlink(file.c_str());
    ::rmdir(dir.c_str());
  }
  void write(const std::string& bytes) const { REQUIRE(write_file_atomic(file, bytes).ok()); }
  std::string dir, file;
};

std::string member(const std::string& parent, const std::string& key) { return parent + "." + key; }
std::string element(const std::string& parent, std::size_t i) { return parent + "[" + std::to_string(i) + "]"; }
std::string deep(int n) { return "deeper than " + std::to_string(n); }
std::string twice(const std::string& key) { return "twice: " + key; }

}  // namespace

TEST_SUITE("ImportPlumbing") {
  TEST_CASE("import: read_regular_file reads at the limit, refuses one byte over before reading") {
    Scratch s;
    s.write("0123456789");
    std::string out;
    CHECK_FALSE(importers::read_regular_file(s.file, 10, &out).failed());
    CHECK(out == "0123456789");
    std::string untouched = "keep";
    const importers::FileReadError over = importers::read_regular_file(s.file, 9, &untouched);
    CHECK(over.kind == Kind::kTooLarge);
    CHECK(over.size == 10);
    CHECK(untouched == "keep");
    s.write("");
    CHECK_FALSE(importers::read_regular_file(s.file, 0, &out).failed());
    CHECK(out.empty());
  }

  TEST_CASE("import: read_regular_file names what failed: a missing file, a folder, a FIFO") {
    Scratch s;
    std::string out;
    const importers::FileReadError missing = importers::read_regular_file(s.file, 100, &out);
    CHECK(missing.kind == Kind::kOpen);
    CHECK(importers::system_reason(missing.system_error) == "No such file or directory");
    CHECK(importers::read_regular_file(s.dir, 100, &out).kind == Kind::kNotRegular);
    REQUIRE(::mkfifo(s.file.c_str(), 0600) == 0);
    CHECK(importers::read_regular_file(s.file, 100, &out).kind == Kind::kNotRegular);  // and no hang
  }

  TEST_CASE("import: file_status locates an error about a file at the file's name") {
    const Status st = importers::file_status(ErrorCode::kIoError, "a/b.json", "cannot open: No such file or directory");
    CHECK(st.location() == "a/b.json");
    CHECK(st.message() == "cannot open: No such file or directory");
    CHECK(st.to_string() == "a/b.json: cannot open: No such file or directory");
  }

  TEST_CASE("import: the SAX pre-pass spells locations and messages in the importer's dialect") {
    importers::SaxDialect dialect{member, element, deep, twice, false};
    importers::SaxLimits limits;
    limits.max_depth = 3;
    CHECK(importers::sax_prepass(R"({"a": [[1]]})", limits, dialect).ok());
    Status st = importers::sax_prepass(R"({"a": [[[1]]]})", limits, dialect);
    CHECK(st.code() == ErrorCode::kLimitExceeded);
    CHECK(st.location() == ".a[0][0]");
    CHECK(st.message() == "deeper than 3");
    st = importers::sax_prepass(R"({"a": 1, "b": {"c": 2, "c": 3}})", limits, dialect);
    CHECK(st.code() == ErrorCode::kDuplicateName);
    CHECK(st.location() == ".b.c");
    CHECK(st.message() == "twice: c");
    // Syntax errors are the DOM parse's unless the dialect reports them.
    CHECK(importers::sax_prepass(R"({"a": )", limits, dialect).ok());
    dialect.report_syntax_errors = true;
    st = importers::sax_prepass(R"({"a": )", limits, dialect);
    CHECK(st.code() == ErrorCode::kParseError);
    CHECK(st.location().empty());
    CHECK(st.message().rfind("syntax error at byte ", 0) == 0);
    st = importers::sax_prepass(R"({"a": [1e400]})", limits, dialect);
    CHECK(st.code() == ErrorCode::kNotFinite);
    CHECK(st.location() == ".a[0]");
    limits.max_string_bytes = 3;
    st = importers::sax_prepass(R"({"a": ["abcd"]})", limits, dialect);
    CHECK(st.code() == ErrorCode::kLimitExceeded);
    CHECK(st.location() == ".a[0]");
    CHECK(st.message() == "string of 4 bytes is longer than the limit of 3");
    st = importers::sax_prepass(R"({"a": {"long": 1}})", limits, dialect);
    CHECK(st.location() == ".a");
    CHECK(st.message() == "key of 4 bytes is longer than the limit of 3");
  }

  TEST_CASE("import: ImportReport::warn writes \"location: message\"") {
    ImportReport report;
    report.warn("/rails/0/x", "unknown field");
    report.warn("", "no location");
    REQUIRE(report.warnings.size() == 2);
    CHECK(report.warnings[0] == "/rails/0/x: unknown field");
    CHECK(report.warnings[1] == "no location");
  }

  TEST_CASE("import: rail-file errors follow the convention: the file as location, or a pointer and no file name") {
    Scratch s;
    const Result<RailFile> missing = read_rail_file(s.file);
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.status().location() == s.file);
    CHECK(missing.status().message() == "cannot open: No such file or directory");
    const Result<RailFile> folder = read_rail_file(s.dir);
    REQUIRE_FALSE(folder.ok());
    CHECK(folder.status().location() == s.dir);
    CHECK(folder.status().message() == "cannot read: not a regular file");
    s.write(R"({"pathrail": 1, "paths": [{"name": "a", "kind": "linear", "points": [[0, 0, 0], [1, 0]]}]})");
    JsonReadOptions small;
    small.max_file_bytes = 10;
    const Result<RailFile> large = read_rail_file(s.file, small);
    REQUIRE_FALSE(large.ok());
    CHECK(large.status().location() == s.file);
    CHECK(large.status().message().find("larger than the limit of 10") != std::string::npos);
    const Result<RailFile> inside = read_rail_file(s.file);
    REQUIRE_FALSE(inside.ok());
    CHECK(inside.status().location() == "/paths/0/points/1");
    CHECK(inside.status().to_string().find(s.file) == std::string::npos);
  }
}
