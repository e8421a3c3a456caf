// PATHRAIL_ASSERT: checks for misuse of the API (a null pointer, an index out of range, a path that
// was never built). Bad *data* is never an assert: it is a Status returned by validate() or a
// builder. Asserts are on in Debug builds or with PATHRAIL_ENABLE_ASSERTS, off otherwise. A few
// misuses are checked in every build type, Release included (Result<T>::value() on an error, see
// core/status.hpp): they call the same handler and then abort, even when a replaced handler returns.
#pragma once

namespace pathrail {

/// Called when an assert fails, with the condition's text, the message and where it failed.
/// The default handler prints one line to stderr and aborts.
using AssertHandler = void (*)(const char* condition, const char* message, const char* file, int line);

/// Replaces the assert handler (pass nullptr to restore the default). Returns the previous one.
/// Not thread-safe: set it once at start-up (tests install one that reports a failed check).
AssertHandler set_assert_handler(AssertHandler handler) noexcept;

namespace detail {
void assert_failed(const char* condition, const char* message, const char* file, int line) noexcept;
}  // namespace detail

}  // namespace pathrail

#if !defined(NDEBUG) || defined(PATHRAIL_ENABLE_ASSERTS)
#define PATHRAIL_ASSERT(condition, message)                                              \
  do {                                                                                   \
    if (!(condition)) ::pathrail::detail::assert_failed(#condition, message, __FILE__, __LINE__); \
  } while (false)
#else
#define PATHRAIL_ASSERT(condition, message) \
  do {                                      \
    (void)sizeof(condition);                \
  } while (false)
#endif
