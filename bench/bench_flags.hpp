// The benchmark programs' command line: a default Google Benchmark flag is added only when the
// caller did not give that flag.
#pragma once

#include <cstring>

namespace pathrail_bench {

/// True when some argument (after the program name) starts with `flag`.
inline bool has_flag(int argc, char** argv, const char* flag) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], flag, std::strlen(flag)) == 0) return true;
  return false;
}

}  // namespace pathrail_bench
