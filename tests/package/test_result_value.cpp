// Result<T>::value() on an error fails the same way in every build type: the assert handler with a
// message naming the error, then abort (never a null dereference with asserts compiled out).
// Built twice (tests/package/CMakeLists.txt), whatever the build type: PATHRAIL_TEST_ASSERTS=1 with
// PATHRAIL_ASSERT on (as in Debug), 0 with it off (as in Release). Each misuse runs in a forked child
// whose stderr is captured; the child must die of SIGABRT.
#if PATHRAIL_TEST_ASSERTS
#undef NDEBUG
#ifndef PATHRAIL_ENABLE_ASSERTS
#define PATHRAIL_ENABLE_ASSERTS 1
#endif
#else
#ifndef NDEBUG
#define NDEBUG 1
#endif
#undef PATHRAIL_ENABLE_ASSERTS
#endif

#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "pathrail/core/assert.hpp"
#include "pathrail/core/status.hpp"

namespace {

struct Probe {
  int x = 7;
};

using pathrail::ErrorCode;
using pathrail::Result;
using pathrail::Status;

Result<Probe> failed() { return Status(ErrorCode::kTooFewPoints, "/paths/0/points", "expected 2 points, got 1"); }

const char* const kMessage =
    "Result::value() on an error (too-few-points): /paths/0/points: expected 2 points, got 1";

struct ChildOutcome {
  bool exited = false;
  int exit_code = -1;
  int signal = 0;
  std::string output;  // the child's stderr
};

// Runs `body` in a forked child (no core file) and reports how the child ended.
template <typename Body>
ChildOutcome run_in_child(Body body) {
  ChildOutcome outcome;
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    // The child dies by the signal itself: no core file, none of doctest's crash handlers, and
    // its stdout discarded (stderr goes to the parent).
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGILL, SIGFPE}) std::signal(sig, SIG_DFL);
    close(fds[0]);
    dup2(fds[1], 2);
    close(fds[1]);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, 1);
    body();
    _exit(0);  // survived the misuse
  }
  close(fds[1]);
  char buffer[4096];
  ssize_t n = 0;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) outcome.output.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  if (WIFEXITED(status)) {
    outcome.exited = true;
    outcome.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    outcome.signal = WTERMSIG(status);
  }
  return outcome;
}

void check_aborted_with_message(const ChildOutcome& outcome, const std::string& expected) {
  INFO("child output: " << outcome.output);
  INFO("exited " << outcome.exited << " with " << outcome.exit_code << ", signal " << outcome.signal << " ("
                 << (outcome.signal ? strsignal(outcome.signal) : "none") << ")");
  CHECK(outcome.signal == SIGABRT);
  CHECK(outcome.output.find(expected) != std::string::npos);
}

void use(const Probe& p) { std::printf("x = %d\n", p.x); }

void recording_handler(const char* condition, const char* message, const char*, int) {
  std::fprintf(stderr, "recorded [%s] [%s]\n", condition, message);
  std::fflush(stderr);
  // Returns: the caller must not go on without a value.
}

}  // namespace

TEST_CASE("this build has PATHRAIL_ASSERT as configured") {
  const ChildOutcome outcome = run_in_child([] { PATHRAIL_ASSERT(false, "assert probe"); });
#if PATHRAIL_TEST_ASSERTS
  check_aborted_with_message(outcome, "assert probe");
#else
  CHECK(outcome.exited);
  CHECK(outcome.exit_code == 0);
#endif
}

TEST_CASE("value() on a value returns it") {
  Result<Probe> r = Probe{};
  CHECK(r.value().x == 7);
  CHECK((*r).x == 7);
  CHECK(r->x == 7);
  const Result<Probe>& c = r;
  CHECK(c.value().x == 7);
  CHECK(std::move(r).value().x == 7);
}

TEST_CASE("value() on an error: the default handler's message, then abort") {
  const std::string expected = std::string("PATHRAIL_ASSERT(ok()) failed: ") + kMessage;
  SUBCASE("value() &") {
    check_aborted_with_message(run_in_child([] {
                                 Result<Probe> r = failed();
                                 use(r.value());
                               }),
                               expected);
  }
  SUBCASE("value() const&") {
    check_aborted_with_message(run_in_child([] {
                                 const Result<Probe> r = failed();
                                 use(r.value());
                               }),
                               expected);
  }
  SUBCASE("value() &&") {
    check_aborted_with_message(run_in_child([] {
                                 Probe p = failed().value();
                                 use(p);
                               }),
                               expected);
  }
  SUBCASE("operator* and operator->") {
    check_aborted_with_message(run_in_child([] {
                                 Result<Probe> r = failed();
                                 use(*r);
                               }),
                               expected);
    check_aborted_with_message(run_in_child([] {
                                 const Result<Probe> r = failed();
                                 std::printf("x = %d\n", r->x);
                               }),
                               expected);
  }
}

TEST_CASE("value() on an error: a replaced handler gets the message, and a handler that returns still aborts") {
  check_aborted_with_message(run_in_child([] {
                               pathrail::set_assert_handler(&recording_handler);
                               Result<Probe> r = failed();
                               use(r.value());
                             }),
                             std::string("recorded [ok()] [") + kMessage + "]");
}
