#include "pathrail/core/assert.hpp"

#include <cstdio>
#include <cstdlib>

namespace pathrail {

namespace {
void default_assert_handler(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: PATHRAIL_ASSERT(%s) failed: %s\n", file, line, condition, message);
  std::abort();
}
AssertHandler g_handler = &default_assert_handler;
}  // namespace

AssertHandler set_assert_handler(AssertHandler handler) noexcept {
  const AssertHandler previous = g_handler;
  g_handler = handler ? handler : &default_assert_handler;
  return previous;
}

namespace detail {
void assert_failed(const char* condition, const char* message, const char* file, int line) noexcept {
  g_handler(condition, message, file, line);
}
}  // namespace detail

}  // namespace pathrail
