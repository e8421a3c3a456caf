// Runs the pathrail binary and captures its exit code, stdout and stderr.
#pragma once

#include <string>

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `pathrail ARGS` (ARGS is passed to the shell as written) from the tests/ folder.
CliResult run_cli(const std::string& args);
/// Writes `text` to a file under the test output folder and returns its path.
std::string write_temp_file(const std::string& name, const std::string& text);
std::string read_file(const std::string& path);
bool file_exists(const std::string& path);
