#include "cli_activity.hpp"

namespace pathrail::cli {

namespace {
// The file name is copied when a step starts, not when memory has run out.
std::string g_file;
const char* g_what = nullptr;
}  // namespace

void doing(const std::string& file, const char* what) {
  g_file = file;
  g_what = what;
}

std::string out_of_memory_message(const std::string& verb) {
  std::string message = verb.empty() ? "pathrail: " : "pathrail " + verb + ": ";
  if (g_what == nullptr) return message + "out of memory";
  if (!g_file.empty()) message += g_file + ": ";
  return message + "out of memory while " + g_what;
}

}  // namespace pathrail::cli
