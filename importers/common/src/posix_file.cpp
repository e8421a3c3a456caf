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


// The rename itself made durable (best effort: some file systems refuse fsync on a folder).
void sync_folder(const std::string& folder) {
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
}

// A FIFO or a character device cannot be replaced by a rename without destroying the node (as
// root, /dev/null would become a regular file), so the bytes are written into it. A FIFO is opened
// non-blocking, so that no reader is an error at once (ENXIO) instead of a hang; then blocking, so
// that a slow reader is waited for. Returns the descriptor, or -1 with *error set.
int open_special(const std::string& filename, Status* error) {
  const int fd = ::open(filename.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) {
    *error = errno == ENXIO ? Status(ErrorCode::kIoError, "", "cannot write " + filename + ": no process has the FIFO open for reading")
                            : io_error("cannot open", filename, errno);
    return -1;
  }
  struct stat info {};
  int err = 0;
  if (::fstat(fd, &info) != 0) err = errno;
  else if (!S_ISFIFO(info.st_mode) && !S_ISCHR(info.st_mode)) err = EINVAL;
  const int flags = err ? -1 : ::fcntl(fd, F_GETFL);
  if (!err && (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)) err = errno;
  if (err) {
    ::close(fd);
    *error = err == EINVAL ? io_error("cannot write (it stopped being a FIFO or a device while it was opened)", filename, err)
                           : io_error("cannot open", filename, err);
    return -1;
  }
  return fd;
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

// Where the temporary goes: next to the target, so that rename() stays within one file system.
struct TargetName {
  std::string folder;  // for sync_folder
  std::string pattern; // for mkostemp
};
Status target_name(const std::string& filename, TargetName* out) {
  if (filename.empty()) return Status(ErrorCode::kIoError, "", "cannot write a file with an empty name");
  const std::size_t slash = filename.find_last_of('/');
  const std::string base = slash == std::string::npos ? filename : filename.substr(slash + 1);
  if (base.empty()) return Status(ErrorCode::kIoError, "", "cannot write " + filename + ": it names a folder");
  out->folder = slash == std::string::npos ? std::string(".") : filename.substr(0, slash + 1);
  out->pattern = (slash == std::string::npos ? std::string() : out->folder) + temp_base(base);
  return Status();
}

}  // namespace

AtomicFileWriter::~AtomicFileWriter() { abort(); }

void AtomicFileWriter::release_slot() noexcept {
  if (slot_ >= 0) g_pending[slot_].state.store(kSlotFree);
  slot_ = -1;
}

void AtomicFileWriter::abort() noexcept {
  if (fd_ < 0) return;
  ::close(fd_);
  if (!special_) ::unlink(temp_.c_str());
  release_slot();
  fd_ = -1;
}

Status AtomicFileWriter::fail(const char* what, int err) {
  abort();
  return io_error(what, filename_, err);
}

Status AtomicFileWriter::open(const std::string& filename) {
  abort();
  filename_ = filename;
  special_ = false;
  TargetName name;
  if (Status s = target_name(filename, &name); !s.ok()) return s;
  folder_ = name.folder;
  // What is there now, not following a symbolic link (a link is replaced, as documented).
  mode_t mode = 0644;  // a new file's permissions
  struct stat old {};
  if (::lstat(filename.c_str(), &old) == 0) {
    if (S_ISDIR(old.st_mode)) return io_error("cannot replace the folder", filename, EISDIR);
    if (S_ISFIFO(old.st_mode) || S_ISCHR(old.st_mode)) {
      Status error;
      fd_ = open_special(filename, &error);
      special_ = fd_ >= 0;
      return error;
    }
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
  std::vector<char> temp(name.pattern.begin(), name.pattern.end());
  temp.push_back('\0');
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) return io_error("cannot create a temporary file to write", filename, errno);
  fd_ = fd;
  temp_ = temp.data();
  slot_ = register_pending(temp_.c_str());
  if (::fchmod(fd_, mode) != 0) return fail("cannot set permissions to write", errno);
  return Status();
}

Status AtomicFileWriter::write(std::string_view bytes) {
  if (fd_ < 0) return Status(ErrorCode::kIoError, "", "cannot write " + filename_ + ": the file is not open");
  if (const int err = write_all(fd_, bytes); err != 0) return fail("cannot write", err);
  return Status();
}

Status AtomicFileWriter::commit() {
  if (fd_ < 0) return Status(ErrorCode::kIoError, "", "cannot write " + filename_ + ": the file is not open");
  const int fd = fd_;
  fd_ = -1;
  if (special_) {  // written into the FIFO or device: nothing to flush or rename
    if (::close(fd) != 0) return io_error("cannot close", filename_, errno);
    return Status();
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    release_slot();
    return io_error("cannot flush", filename_, err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    release_slot();
    return io_error("cannot close", filename_, err);
  }
  if (::rename(temp_.c_str(), filename_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    release_slot();
    return io_error("cannot rename the temporary file onto", filename_, err);
  }
  release_slot();
  sync_folder(folder_);
  return Status();
}

namespace {

Status write_atomic(const std::string& filename, std::string_view bytes) {
  AtomicFileWriter writer;
  if (Status s = writer.open(filename); !s.ok()) return s;
  if (Status s = writer.write(bytes); !s.ok()) return s;
  return writer.commit();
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
