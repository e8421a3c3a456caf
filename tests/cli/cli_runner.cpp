#include "cli_runner.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {
std::string output_dir() {
  const std::string dir = PATHRAIL_TEST_OUTPUT;
  mkdir(dir.c_str(), 0755);
  return dir;
}
}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool file_exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = output_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

CliResult run_cli(const std::string& args) {
  static int counter = 0;
  const std::string dir = output_dir();
  // The process id keeps test cases that ctest runs in parallel from sharing capture files.
  const std::string id = std::to_string(getpid()) + "_" + std::to_string(counter);
  const std::string out = dir + "/stdout" + id + ".txt";
  const std::string err = dir + "/stderr" + id + ".txt";
  ++counter;
  const std::string command = std::string("'") + PATHRAIL_CLI + "' " + args + " > '" + out + "' 2> '" + err + "' < /dev/null";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}
