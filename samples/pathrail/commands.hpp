// The verbs of the `pathrail` command, one file each. Each takes the arguments after the verb and
// returns the exit code (0 ok, 1 bad input, 2 bad usage); errors may also leave by CliExit.
#pragma once

#include <string>
#include <vector>

namespace pathrail::cli {

using Argv = std::vector<std::string>;

int run_inspect(const Argv& args);
int run_convert(const Argv& args);
int run_eval(const Argv& args);
int run_demo(const Argv& args);
int run_sample(const Argv& args);
int run_compare(const Argv& args);
int run_flatten(const Argv& args);
int run_subdivide(const Argv& args);
int run_edit(const Argv& args);

/// One entry of the verb table: name, one-line summary, usage text (printed by --help), entry.
struct Verb {
  const char* name;
  const char* summary;
  const char* usage;
  int (*run)(const Argv&);
};
const std::vector<Verb>& verbs();
/// Prints a verb's usage and returns 0 (for --help) or prints it to stderr and returns 2.
int print_usage(const char* verb_name, bool to_stderr);

}  // namespace pathrail::cli
