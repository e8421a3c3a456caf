// The doctest main shared by every suite. It routes PATHRAIL_ASSERT failures into a failed check
// (instead of abort) so a misuse test reports which assert fired.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "test_helpers.hpp"

namespace {
void test_assert_handler(const char* condition, const char* message, const char* file, int line) {
  pathrail_test::note_assert();
  if (pathrail_test::asserts_expected() == 0) {
    ADD_FAIL_CHECK_AT(file, line, "PATHRAIL_ASSERT(" << condition << ") failed: " << message);
  }
}
}  // namespace

int main(int argc, char** argv) {
  pathrail::set_assert_handler(&test_assert_handler);
  doctest::Context context(argc, argv);
  return context.run();
}
