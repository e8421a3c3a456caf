#include "cli_output.hpp"

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include <unistd.h>

#include "cli_common.hpp"
#include "pathrail/core/printable.hpp"

namespace pathrail::cli {

namespace {

bool g_stdout_closed = false;

[[noreturn]] void stdout_failed(int err) {
  // The reader went away (`pathrail sample ... | head -1`): no message, as Unix tools end.
  if (err == EPIPE) throw CliExit{kExitBrokenPipe, "", false};
  throw CliExit{kExitBadInput, std::string("standard output: cannot write: ") + std::strerror(err), true};
}

}  // namespace

void write_stdout(std::string_view text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(STDOUT_FILENO, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      stdout_failed(errno);
    }
    if (n == 0) stdout_failed(EIO);
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

void finish_stdout() {
  if (g_stdout_closed) return;
  g_stdout_closed = true;
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) stdout_failed(errno != 0 ? errno : EIO);
  // EBADF: the caller gave no standard output (`>&-`) and nothing was written to it.
  if (::close(STDOUT_FILENO) != 0 && errno != EBADF && errno != EINTR) stdout_failed(errno);
}

void print_error_line(const std::string& line) { write_stderr(printable_text(line) + "\n"); }

void write_stderr(std::string_view text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

std::string strprintf(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(&out[0], out.size() + 1, format, args);
  va_end(args);
  return out;
}

}  // namespace pathrail::cli
