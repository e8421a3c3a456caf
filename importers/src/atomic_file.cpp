// write_file_atomic() (json.hpp): temporary file in the target's folder, write, fsync, rename.
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "pathrail/json.hpp"

namespace pathrail {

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

Status write_atomic(const std::string& filename, std::string_view bytes) {
  if (filename.empty()) return Status(ErrorCode::kIoError, "", "cannot write a file with an empty name");
  const std::size_t slash = filename.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string(".") : filename.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? filename : filename.substr(slash + 1);
  if (base.empty()) return Status(ErrorCode::kIoError, "", "cannot write " + filename + ": it names a folder");

  // The temporary sits next to the target so that rename() stays within one file system.
  std::string pattern = (slash == std::string::npos ? std::string() : folder) + "." + base + ".tmp.XXXXXX";
  std::vector<char> temp(pattern.begin(), pattern.end());
  temp.push_back('\0');
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) return io_error("cannot create a temporary file to write", filename, errno);
  const std::string temp_name(temp.data());

  auto fail = [&](const char* what, int err) {
    ::close(fd);
    ::unlink(temp_name.c_str());
    return io_error(what, filename, err);
  };

  // Keep the permissions of the file being replaced; a new file gets rw-r--r--.
  mode_t mode = 0644;
  struct stat old {};
  if (::stat(filename.c_str(), &old) == 0) {
    if (S_ISDIR(old.st_mode)) return fail("cannot replace the folder", EISDIR);
    mode = old.st_mode & 07777;
  }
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
  // Make the rename itself durable (best effort: some file systems refuse fsync on a folder).
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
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

}  // namespace pathrail
