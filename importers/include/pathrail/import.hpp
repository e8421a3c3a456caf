// pathrail::import: what the importers (pathrail::json, pathrail::gltf) share and callers see:
// ImportReport, the atomic file writer, and one convention for error locations (docs/importers.md).
//
// Error locations. A Status from an importer says where in two fields, and the file name is in at
// most one of them:
//  - An error about the file a reader was asked to read, as a whole (it cannot be opened or read,
//    is not a regular file, is larger than the size limit), has that file's name as its location()
//    and a message() that does not repeat it: location "rail.json", message "cannot open: No such
//    file or directory"; to_string() is "rail.json: cannot open: No such file or directory".
//  - Every other error is located inside the document (a JSON pointer "/paths/2/points/7" for rail
//    files, a glTF object "animations[0].samplers[2].input" for glTF) or has an empty location
//    (syntax errors, in-memory size limits), and never names the file: callers print
//    "FILE: " + to_string(), or to_string() alone when location() is the file name.
//  - A file the document refers to (a glTF buffer's external uri) is named in the message of an
//    error located at the referring object: "buffers[0].uri: /assets/limit.bin: 208 bytes, more
//    than the limit of 207".
// The writers (write_file_atomic, write_gltf_file) have an empty location and name the file they
// write in the message ("cannot write out.json: Permission denied"), as before.
// Warnings follow the same rule: "location: message", the location inside the document.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pathrail/core/status.hpp"

namespace pathrail {

/// Warnings collected while importing, each "location: message" (the location inside the document,
/// as for errors). Rail files warn about fields the format does not know, or that do not belong to
/// the kind or mode in use ("/rails/0/timing/speed: unknown field"); glTF about extensions accepted
/// without support, channels ignored, unused samplers and what tinygltf says ("tinygltf: ...").
/// A reader appends to the report only when the read succeeds.
struct ImportReport {
  std::vector<std::string> warnings;

  /// Appends "location: message", or the message alone when the location is empty.
  void warn(const std::string& location, const std::string& message);
};

/// Reads all of `filename`, which must be a regular file of at most `max_bytes` bytes, with the
/// importers' hardened reader: the size is checked (fstat) before anything is read and again while
/// reading, a FIFO does not hang the open, a folder or device is refused. Errors are about the file
/// as a whole, so they are located at `filename` (kIoError: "cannot open: ...", "cannot read: not a
/// regular file"; kLimitExceeded: "the file is N bytes, larger than the limit of M"). Never throws.
Status read_file_text(const std::string& filename, std::size_t max_bytes, std::string* out);

/// Writes bytes to `filename` atomically: a temporary file in the same folder, written whole,
/// flushed to disk (fsync), given the old target's permissions (0644 for a new file), then renamed
/// over the target. On any failure the old target is untouched, the temporary is removed, and the
/// result is kIoError whose message names the file and the system's reason (the location is
/// empty). Never throws. A symbolic link at `filename` is replaced by the file, not followed.
///
/// The temporary is named ".NAME.tmp.XXXXXX" (NAME: the target's file name, cut to its first 243
/// bytes so that the temporary fits the 255-byte limit of a file name; XXXXXX: random), and is
/// registered while it exists so that remove_pending_temporaries() can unlink it from a signal
/// handler.
///
/// A FIFO or a character device at `filename` (not through a symbolic link: a link is replaced,
/// as above) cannot be replaced by a rename without destroying the node (as root, writing to
/// /dev/null that way would make it a regular file), so it is written into directly, not
/// atomically: a FIFO only when a process has it open for reading (otherwise kIoError at once,
/// never a hang), a device such as /dev/null or a terminal as it is. A block device or a socket
/// is refused (kIoError).
/// The operating-system calls are in one file (importers/common/src/posix_file.cpp).
Status write_file_atomic(const std::string& filename, std::string_view bytes);

/// write_file_atomic for output produced piece by piece (too large to hold whole): open() creates
/// the temporary next to `filename` (and refuses a folder there), write() appends, commit() flushes
/// it to disk and renames it over the target. A FIFO or character device at `filename` is written
/// into directly, as write_file_atomic does. Until commit() succeeds the old target is untouched;
/// an uncommitted writer removes its temporary when destroyed (or on abort()). Errors are kIoError
/// with write_file_atomic's messages; after one, the writer is closed. Never throws from its calls
/// but open (which may allocate names). Not copyable.
class AtomicFileWriter {
 public:
  AtomicFileWriter() = default;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  Status open(const std::string& filename);
  Status write(std::string_view bytes);
  Status commit();
  /// Closes and removes the temporary (nothing when not open).
  void abort() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }

 private:
  Status fail(const char* what, int err);
  void release_slot() noexcept;  // the temporary's entry for remove_pending_temporaries()
  int fd_ = -1;
  int slot_ = -1;
  bool special_ = false;  // writing into a FIFO or a character device (no temporary, no rename)
  std::string filename_, temp_, folder_;
};

/// Unlinks the temporary files that write_file_atomic calls are writing at this moment and returns
/// how many it removed. Async-signal-safe: for a handler of SIGINT or SIGTERM that then ends the
/// program (the interrupted write never renames). What it cannot cover: SIGKILL, and the moment
/// between creating a temporary and registering it.
int remove_pending_temporaries() noexcept;

}  // namespace pathrail
