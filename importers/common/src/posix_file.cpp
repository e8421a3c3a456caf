// Every operating-system call of the importers, POSIX: reading a regular file under a size limit
// (file_read.hpp) and writing a file atomically (write_file_atomic, import.hpp), with the registry
// of its temporaries that a signal handler may unlink (remove_pending_temporaries). A port to another
// system replaces this file only.
#include <algorithm>
#include <atomic>
#include <iterator>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "pathrail/import.hpp"
#include "pathrail/importers/file_read.hpp"

namespace pathrail {

namespace importers {

std::string system_reason(int error) { return std::strerror(error); }

namespace {

using Kind = FileReadError::Kind;

FileReadError failure(Kind kind, int system_error = 0, std::int64_t size = 0) {
  FileReadError e;
  e.kind = kind;
  e.system_error = system_error;
  e.size = size;
  return e;
}

struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

// Reads from fd until end of file into *text, which starts with room for the size fstat gave plus
// one byte (to see a file that grew), growing it up to max_bytes + 1.
FileReadError read_to_end(int fd, std::size_t max_bytes, std::string* text) {
  const std::size_t room_limit =
      max_bytes == std::numeric_limits<std::size_t>::max() ? max_bytes : max_bytes + 1;
  std::size_t total = 0;
  for (;;) {
    if (total == text->size()) {
      if (text->size() > max_bytes) return failure(Kind::kGrew);
      text->resize(std::min(text->size() * 2, room_limit));
    }
    const ssize_t got = ::read(fd, &(*text)[total], text->size() - total);
    if (got < 0) {
      if (errno == EINTR) continue;
      return failure(Kind::kRead, errno);
    }
    if (got == 0) break;
    total += static_cast<std::size_t>(got);
  }
  text->resize(total);
  return {};
}

}  // namespace

FileReadError read_regular_file(const std::string& filename, std::size_t max_bytes, std::string* out) {
  // O_NONBLOCK so that a FIFO does not hang the open; only regular files are read.
  const int fd = ::open(filename.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) return failure(Kind::kOpen, errno);
  const FdCloser closer{fd};

  struct stat info {};
  if (::fstat(fd, &info) != 0) return failure(Kind::kStat, errno);
  if (!S_ISREG(info.st_mode)) return failure(Kind::kNotRegular);
  if (info.st_size < 0 || static_cast<std::uint64_t>(info.st_size) > max_bytes) {
    return failure(Kind::kTooLarge, 0, static_cast<std::int64_t>(info.st_size));
  }
  try {
    std::string text;
    text.resize(static_cast<std::size_t>(info.st_size) + 1);
    if (const FileReadError e = read_to_end(fd, max_bytes, &text); e.failed()) return e;
    *out = std::move(text);
  } catch (const std::bad_alloc&) {
    return failure(Kind::kOutOfMemory);
  }
  return {};
}

}  // namespace importers

namespace {

Status io_error(const std::string& what, const std::string& filename, int err) {
  return Status(ErrorCode::kIoError, "", what + " " + filename + ": " + std::strerror(err));
}

// Writes everything, retrying short writes and EINTR. Returns 0 or an errno value.
int write_all(int fd, std::string_view bytes) {
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

// The temporaries being written, for remove_pending_temporaries() in a signal handler: fixed
// slots (a handler may not allocate or lock), each free (0), being filled (1) or holding the
// name of a temporary that exists (2). Several threads may write files at once.
constexpr int kSlotFree = 0, kSlotFilling = 1, kSlotPending = 2;
constexpr std::size_t kSlotPathBytes = 4096;
struct PendingSlot {
  std::atomic<int> state{kSlotFree};
  char path[kSlotPathBytes];
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the slots without locks");
PendingSlot g_pending[8];

// Registers `path`; the slot to release, or -1 when every slot is taken or the name is too long
// (that temporary is then only cleaned up by the ordinary failure paths).
int register_pending(const char* path) {
  const std::size_t n = std::strlen(path);
  if (n >= kSlotPathBytes) return -1;
  for (int i = 0; i < static_cast<int>(std::size(g_pending)); ++i) {
    int expected = kSlotFree;
    if (g_pending[i].state.compare_exchange_strong(expected, kSlotFilling)) {
      std::memcpy(g_pending[i].path, path, n + 1);
      g_pending[i].state.store(kSlotPending);
      return i;
    }
  }
  return -1;
}

struct PendingRegistration {
  int slot;
  ~PendingRegistration() {
    if (slot >= 0) g_pending[slot].state.store(kSlotFree);
  }
};

// The rename itself made durable (best effort: some file systems refuse fsync on a folder).
void sync_folder(const std::string& folder) {
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
}

// Fills the temporary `fd` (named temp_name) and renames it onto filename; on failure the
// temporary is closed and unlinked. `mode`: the permissions to give it.
Status fill_and_rename(int fd, const std::string& temp_name, const std::string& filename, std::string_view bytes,
                       mode_t mode) {
  auto fail = [&](const char* what, int err) {
    ::close(fd);
    ::unlink(temp_name.c_str());
    return io_error(what, filename, err);
  };
  if (::fchmod(fd, mode) != 0) return fail("cannot set permissions to write", errno);
  if (const int err = write_all(fd, bytes); err != 0) return fail("cannot write", err);
  if (::fsync(fd) != 0) return fail("cannot flush", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp_name.c_str());
    return io_error("cannot close", filename, err);
  }
  if (::rename(temp_name.c_str(), filename.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_name.c_str());
    return io_error("cannot rename the temporary file onto", filename, err);
  }
  return Status();
}

// A FIFO or a character device cannot be replaced by a rename without destroying the node (as
// root, /dev/null would become a regular file), so the bytes are written into it. A FIFO is opened
// non-blocking, so that no reader is an error at once (ENXIO) instead of a hang; then blocking, so
// that a slow reader is waited for.
Status write_into_special(const std::string& filename, std::string_view bytes) {
  const int fd = ::open(filename.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) {
    if (errno == ENXIO) {
      return Status(ErrorCode::kIoError, "", "cannot write " + filename + ": no process has the FIFO open for reading");
    }
    return io_error("cannot open", filename, errno);
  }
  auto fail = [&](const char* what, int err) {
    ::close(fd);
    return io_error(what, filename, err);
  };
  struct stat info {};
  if (::fstat(fd, &info) != 0) return fail("cannot stat", errno);
  if (!S_ISFIFO(info.st_mode) && !S_ISCHR(info.st_mode)) {
    return fail("cannot write (it stopped being a FIFO or a device while it was opened)", EINVAL);
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) return fail("cannot write", errno);
  if (const int err = write_all(fd, bytes); err != 0) return fail("cannot write", err);
  if (::close(fd) != 0) return io_error("cannot close", filename, errno);
  return Status();
}

// The temporary's file name: ".NAME.tmp.XXXXXX", NAME cut (at a UTF-8 character boundary) so that
// the whole fits NAME_MAX (255 bytes): a valid 250-byte target name still gets a temporary.
std::string temp_base(const std::string& base) {
  constexpr std::size_t kNameMax = 255;
  const std::string suffix = ".tmp.XXXXXX";
  std::size_t keep = std::min(base.size(), kNameMax - 1 - suffix.size());
  while (keep > 0 && keep < base.size() && (static_cast<unsigned char>(base[keep]) & 0xC0) == 0x80) --keep;
  return "." + base.substr(0, keep) + suffix;
}

Status write_atomic(const std::string& filename, std::string_view bytes) {
  if (filename.empty()) return Status(ErrorCode::kIoError, "", "cannot write a file with an empty name");
  const std::size_t slash = filename.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string(".") : filename.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? filename : filename.substr(slash + 1);
  if (base.empty()) return Status(ErrorCode::kIoError, "", "cannot write " + filename + ": it names a folder");

  // What is there now, not following a symbolic link (a link is replaced, as documented).
  mode_t mode = 0644;  // a new file's permissions
  struct stat old {};
  if (::lstat(filename.c_str(), &old) == 0) {
    if (S_ISDIR(old.st_mode)) return io_error("cannot replace the folder", filename, EISDIR);
    if (S_ISFIFO(old.st_mode) || S_ISCHR(old.st_mode)) return write_into_special(filename, bytes);
    if (S_ISBLK(old.st_mode) || S_ISSOCK(old.st_mode)) {
      return Status(ErrorCode::kIoError, "",
                    "cannot write " + filename + ": it is a " + (S_ISBLK(old.st_mode) ? "block device" : "socket") +
                        " (only regular files, FIFOs and character devices are written)");
    }
    // Keep the permissions of the regular file being replaced (or of a link's regular target).
    struct stat target {};
    if (S_ISREG(old.st_mode)) mode = old.st_mode & 07777;
    else if (::stat(filename.c_str(), &target) == 0 && S_ISREG(target.st_mode)) mode = target.st_mode & 07777;
  }

  // The temporary sits next to the target so that rename() stays within one file system.
  std::string pattern = (slash == std::string::npos ? std::string() : folder) + temp_base(base);
  std::vector<char> temp(pattern.begin(), pattern.end());
  temp.push_back('\0');
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) return io_error("cannot create a temporary file to write", filename, errno);
  const PendingRegistration registration{register_pending(temp.data())};
  if (Status s = fill_and_rename(fd, std::string(temp.data()), filename, bytes, mode); !s.ok()) return s;
  sync_folder(folder);
  return Status();
}

}  // namespace

Status write_file_atomic(const std::string& filename, std::string_view bytes) {
  try {
    return write_atomic(filename, bytes);
  } catch (const std::exception& e) {
    return Status(ErrorCode::kIoError, "", "cannot write " + filename + ": " + e.what());
  }
}

int remove_pending_temporaries() noexcept {
  // Only async-signal-safe calls: atomic loads and unlink.
  int removed = 0;
  for (PendingSlot& slot : g_pending) {
    if (slot.state.load() == kSlotPending && ::unlink(slot.path) == 0) ++removed;
  }
  return removed;
}

}  // namespace pathrail
