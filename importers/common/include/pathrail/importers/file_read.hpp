// Reading a whole file under a size limit, shared by the importers (internal to them: this folder is
// not installed). The one implementation is in common/src/posix_file.cpp, the only source of the
// importers that calls the operating system.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "pathrail/core/status.hpp"

namespace pathrail::importers {

/// Why read_regular_file failed. Each importer words it in its own messages (json_read_file.cpp,
/// gltf_sandbox.cpp) and locates it at the file with file_status().
struct FileReadError {
  enum class Kind {
    kNone,         ///< The file was read.
    kOpen,         ///< open failed (system_error).
    kStat,         ///< fstat failed (system_error).
    kNotRegular,   ///< A folder, a FIFO, a device...
    kTooLarge,     ///< The size fstat gives (size) is over the limit.
    kGrew,         ///< The file grew past the limit while it was read.
    kRead,         ///< read failed (system_error).
    kOutOfMemory,  ///< The buffer could not be allocated.
  };
  Kind kind = Kind::kNone;
  int system_error = 0;   ///< errno of the call that failed (kOpen, kStat, kRead).
  std::int64_t size = 0;  ///< The file's size as fstat gave it (kTooLarge).

  bool failed() const noexcept { return kind != Kind::kNone; }
};

/// Reads all of `filename` into *out. It must be a regular file of at most `max_bytes` bytes: the
/// size is fstat'ed before anything is read, and a file that grows past the limit while it is read
/// is refused too. The open does not block on a FIFO (non-blocking), is close-on-exec and never
/// makes a terminal the controlling one; symbolic links are followed (the glTF sandbox resolves
/// them itself before asking). Never throws.
FileReadError read_regular_file(const std::string& filename, std::size_t max_bytes, std::string* out);

/// The system's description of an errno value (strerror).
std::string system_reason(int error);

/// The error-location convention (pathrail/import.hpp) in one place: an error about a file as a
/// whole is located at the file's name, and its message does not repeat the name.
inline Status file_status(ErrorCode code, const std::string& filename, std::string message) {
  return Status(code, filename, std::move(message));
}

}  // namespace pathrail::importers
