// The `pathrail` command's standard streams: every byte of a verb's standard output goes through
// write_stdout (write(2), so that each failure is seen with its errno), and every line on
// standard error through print_error_line (escaped: names from input never reach the terminal raw).
#pragma once

#include <string>
#include <string_view>

namespace pathrail::cli {

/// Exit status when the reader of standard output went away (EPIPE, SIGPIPE being ignored): the
/// status a shell reports for a process killed by SIGPIPE, as `seq 1e9 | head -1` gives, quietly.
inline constexpr int kExitBrokenPipe = 141;

/// Writes all of `text` to standard output. A failure leaves the verb: EPIPE quietly with
/// kExitBrokenPipe, any other error (ENOSPC, EIO, EBADF...) as exit 1 with
/// "pathrail VERB: standard output: cannot write: REASON".
void write_stdout(std::string_view text);

/// At the end of a verb: flushes stdio's stdout (in case anything used it) and closes file
/// descriptor 1, where a file system may report a write error late (NFS); failures as for
/// write_stdout. Idempotent.
void finish_stdout();

/// `line` with its control characters and non-UTF-8 bytes escaped (printable_text) and a newline,
/// to standard error, in one write. Errors writing standard error are ignored: there is nowhere
/// left to report them.
void print_error_line(const std::string& line);

/// Writes text the program itself wrote (usage, overview: several lines, nothing from input) to
/// standard error as it is; errors ignored, as for print_error_line.
void write_stderr(std::string_view text);

/// printf into a std::string (for text that is then written in one piece).
std::string strprintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace pathrail::cli
