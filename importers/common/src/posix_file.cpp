// Every operating-system call of the importers, POSIX: reading a regular file under a size limit
// (file_read.hpp) and writing a file atomically (write_file_atomic, import.hpp). A port to another
// system replaces this file only.
#include <algorithm>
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

// The rename itself made durable (best effort: some file systems refuse fsync on a folder).
void sync_folder(const std::string& folder) {
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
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
  out->pattern = (slash == std::string::npos ? std::string() : out->folder) + "." + base + ".tmp.XXXXXX";
  return Status();
}

}  // namespace

AtomicFileWriter::~AtomicFileWriter() { abort(); }

void AtomicFileWriter::abort() noexcept {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temp_.c_str());
  fd_ = -1;
}

Status AtomicFileWriter::fail(const char* what, int err) {
  abort();
  return io_error(what, filename_, err);
}

Status AtomicFileWriter::open(const std::string& filename) {
  abort();
  filename_ = filename;
  TargetName name;
  if (Status s = target_name(filename, &name); !s.ok()) return s;
  folder_ = name.folder;
  std::vector<char> temp(name.pattern.begin(), name.pattern.end());
  temp.push_back('\0');
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) return io_error("cannot create a temporary file to write", filename, errno);
  fd_ = fd;
  temp_ = temp.data();
  // Keep the permissions of the file being replaced; a new file gets rw-r--r--. A folder in the
  // way is found now, before anything is written.
  mode_t mode = 0644;
  struct stat old {};
  if (::stat(filename.c_str(), &old) == 0) {
    if (S_ISDIR(old.st_mode)) return fail("cannot replace the folder", EISDIR);
    mode = old.st_mode & 07777;
  }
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
  if (::fsync(fd_) != 0) return fail("cannot flush", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    return io_error("cannot close", filename_, err);
  }
  if (::rename(temp_.c_str(), filename_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    return io_error("cannot rename the temporary file onto", filename_, err);
  }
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

}  // namespace pathrail
