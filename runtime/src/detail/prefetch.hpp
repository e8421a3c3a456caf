// Cache hints for batches over many rails (private: not installed). They change no result.
#pragma once

#include <cstddef>

namespace pathrail::detail {

/// Asks the processor to load the cache line holding p (nothing for a null p).
inline void prefetch_line(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  if (p) __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// Every line that `size` bytes from p touch (an object that is not aligned to a line straddles
/// one more than its size needs).
inline void prefetch_span(const void* p, std::size_t size) noexcept {
  if (!p || size == 0) return;
  for (std::size_t at = 0; at < size; at += 64) prefetch_line(static_cast<const char*>(p) + at);
  prefetch_line(static_cast<const char*>(p) + size - 1);
}

/// Every line of an object.
template <typename T>
inline void prefetch_object(const T* object) noexcept {
  prefetch_span(object, sizeof(T));
}

}  // namespace pathrail::detail
