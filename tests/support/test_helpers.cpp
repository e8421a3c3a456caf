#include "test_helpers.hpp"

#include <cstdlib>

namespace pathrail_test {

namespace {
int g_asserts_seen = 0;
int g_asserts_expected = 0;
}  // namespace

int property_count(int base) {
  const char* scale = std::getenv("PATHRAIL_PROPERTY_SCALE");
  const long factor = scale ? std::strtol(scale, nullptr, 10) : 1;
  return base * static_cast<int>(factor < 1 ? 1 : factor);
}

void note_assert() { ++g_asserts_seen; }
int asserts_expected() { return g_asserts_expected; }
int asserts_seen() { return g_asserts_seen; }
AssertGuard::AssertGuard() : start_(g_asserts_seen) { ++g_asserts_expected; }
AssertGuard::~AssertGuard() { --g_asserts_expected; }
int AssertGuard::fired() const { return g_asserts_seen - start_; }

}  // namespace pathrail_test
