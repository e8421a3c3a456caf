// A test-only shared library, preloaded (LD_PRELOAD) into the `pathrail` binary by test_cli_io.cpp
// to make failures happen where no input can make them happen deterministically:
//   PATHRAIL_SHIM_FAIL_ALLOC_OVER=N   every operator new of more than N bytes throws std::bad_alloc
//   PATHRAIL_SHIM_FAIL_ALLOC_NTH=N    the N-th operator new of the process (from 1) throws
//   PATHRAIL_SHIM_SIGTERM_ON_FSYNC=1  fsync raises SIGTERM first: the program is killed while its
//                                     -o temporary exists, before the rename
// Address-space limits would do for the first, but not under the sanitizers (their shadow memory).
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <new>

#include <sys/syscall.h>
#include <unistd.h>

namespace {

long env_number(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atol(v) : -1;
}

std::atomic<long> g_count{0};

bool should_fail(std::size_t size) {
  static const long over = env_number("PATHRAIL_SHIM_FAIL_ALLOC_OVER");
  static const long nth = env_number("PATHRAIL_SHIM_FAIL_ALLOC_NTH");
  const long n = ++g_count;
  return (over >= 0 && size > static_cast<std::size_t>(over)) || n == nth;
}

void* allocate(std::size_t size) {
  if (should_fail(size)) throw std::bad_alloc();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

extern "C" int fsync(int fd) {
  static const bool kill_first = std::getenv("PATHRAIL_SHIM_SIGTERM_ON_FSYNC") != nullptr;
  if (kill_first) std::raise(SIGTERM);
  return static_cast<int>(::syscall(SYS_fsync, fd));
}
