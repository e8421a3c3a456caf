// Names from input echoed in errors and warnings (path, rail and marker names, unknown keys, file
// names, option values) have their control characters escaped: every message stays one line, ESC
// shows as \x1b, and no raw control byte reaches the terminal; valid UTF-8 stays as it is. A NUL
// byte in a rail file is a syntax error at its offset, never the end of the text.
#include <string>

#include "cli_runner.hpp"
#include "test_helpers.hpp"

namespace {

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// No byte below 0x20 but the final newline, no DEL.
bool no_raw_controls(const std::string& s) {
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7F) return false;
  }
  return true;
}

// Bad input (exit 1) is one line; a usage error (exit 2) one line and the "see --help" line.
void expect_one_escaped_line(const CliResult& r, int exit_code, const std::string& part) {
  INFO("stderr: ", r.err);
  CHECK(r.exit_code == exit_code);
  const std::string first = r.err.substr(0, r.err.find('\n') + 1);
  CHECK(count_lines(r.err) == (exit_code == 2 ? 2 : 1));
  CHECK(no_raw_controls(first));
  CHECK(first.find(part) != std::string::npos);
}

// A rail file whose rail names a path that does not exist, the name given as JSON text.
std::string rail_on_missing_path(const std::string& json_name) {
  return R"({"pathrail": 1, "paths": [{"name": "p", "kind": "linear", "points": [[0,0,0],[1,0,0]]}],
             "rails": [{"name": "r", "path": ")" + json_name + R"("}]})";
}

}  // namespace

TEST_SUITE("CliNames") {
  TEST_CASE("cli names: a name with ESC, newline and CR from the file is escaped in the error") {
    const std::string file = write_temp_file("names_esc.json", rail_on_missing_path(R"(evil\u001b[2J\nline2\r)"));
    expect_one_escaped_line(run_cli("inspect '" + file + "'"), 1, R"(no path named "evil\x1b[2J\nline2\r")");
  }

  TEST_CASE("cli names: C1 controls and DEL are escaped, other UTF-8 stays as it is") {
    const std::string file = write_temp_file("names_c1.json", rail_on_missing_path(R"(caf\u00e9\u009b31m\u007f)"));
    expect_one_escaped_line(run_cli("inspect '" + file + "'"), 1, "no path named \"caf\xc3\xa9\\u009b31m\\x7f\"");
  }

  TEST_CASE("cli names: a duplicate path name with controls, and an unknown key in a warning, are escaped") {
    const std::string dup = write_temp_file("names_dup.json", R"({"pathrail": 1, "paths": [
      {"name": "a\u001bb", "kind": "linear", "points": [[0,0,0],[1,0,0]]},
      {"name": "a\u001bb", "kind": "linear", "points": [[0,0,0],[1,0,0]]}]})");
    expect_one_escaped_line(run_cli("inspect '" + dup + "'"), 1, R"(path name "a\x1bb" is already used)");

    const std::string warn = write_temp_file("names_warn.json", R"({"pathrail": 1, "paths": [
      {"name": "a", "kind": "linear", "points": [[0,0,0],[1,0,0]], "x\u001b]0;title\u0007": 1}]})");
    const CliResult r = run_cli("eval '" + warn + "' --param 0");
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK(count_lines(r.err) == 1);
    CHECK(no_raw_controls(r.err));
    CHECK(r.err.find(R"(x\x1b]0;title\x07)") != std::string::npos);
  }

  TEST_CASE("cli names: option values and file names with controls are escaped") {
    const std::string demo = std::string(PATHRAIL_SAMPLES_DATA) + "/camera_rail.json";
    expect_one_escaped_line(run_cli("sample '" + demo + "' --rail \"$(printf 'cam\\033[31m\\nx')\""), 1,
                            R"(no rail named 'cam\x1b[31m\nx')");
    expect_one_escaped_line(run_cli("inspect \"$(printf 'no\\nsuch\\033.json')\""), 1, R"(no\nsuch\x1b.json: cannot open)");
    expect_one_escaped_line(run_cli("sample '" + demo + "' --format \"$(printf 'x\\033y')\""), 2, "--format");
    expect_one_escaped_line(run_cli("sample '" + demo + "' \"$(printf -- '--bo\\033gus')\""), 2, R"(unknown option --bo\x1bgus)");
  }

  TEST_CASE("cli names: inspect's text report escapes the names it prints") {
    const std::string file = write_temp_file("names_report.json", R"({"pathrail": 1, "paths": [
      {"name": "t\u001b[1m", "kind": "linear", "points": [[0,0,0],[1,0,0]]}]})");
    const CliResult r = run_cli("inspect '" + file + "'");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("path \"t\\x1b[1m\"") != std::string::npos);
    CHECK(r.out.find('\x1b') == std::string::npos);
  }

  TEST_CASE("cli names: a NUL byte in a rail file is a syntax error at its offset, not the end of the text") {
    // After a complete document: nlohmann would stop at the NUL and accept the file.
    std::string text = R"({"pathrail": 1, "paths": [{"name": "a", "kind": "linear", "points": [[0,0,0],[1,0,0]]}]})";
    const std::size_t offset = text.size();
    text += std::string(1, '\0') + "{\"more\": 1}";
    const std::string after = write_temp_file("names_nul_after.json", text);
    expect_one_escaped_line(run_cli("inspect '" + after + "'"), 1,
                            "syntax error at byte " + std::to_string(offset + 1) + ": a NUL byte (offset " + std::to_string(offset) + ")");
    // Inside the document.
    std::string inside = R"({"pathrail": 1, "paths": [)";
    const std::size_t at = inside.size();
    inside += std::string(1, '\0') + "]}";
    const std::string in = write_temp_file("names_nul_inside.json", inside);
    expect_one_escaped_line(run_cli("inspect '" + in + "'"), 1, "(offset " + std::to_string(at) + ")");
  }
}
