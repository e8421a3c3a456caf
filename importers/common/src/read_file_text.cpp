// read_file_text (import.hpp): the hardened reader of file_read.hpp with the wording of its
// file-level errors, shared by the rail-file reader and the `pathrail compare` tables.
#include <string>
#include <utility>

#include "pathrail/import.hpp"
#include "pathrail/importers/file_read.hpp"

namespace pathrail {

Status read_file_text(const std::string& filename, std::size_t max_bytes, std::string* out) {
  using Kind = importers::FileReadError::Kind;
  const importers::FileReadError e = importers::read_regular_file(filename, max_bytes, out);
  const auto located = [&](ErrorCode code, std::string message) {
    return importers::file_status(code, filename, std::move(message));
  };
  switch (e.kind) {
    case Kind::kNone: break;
    case Kind::kOpen: return located(ErrorCode::kIoError, "cannot open: " + importers::system_reason(e.system_error));
    case Kind::kStat: return located(ErrorCode::kIoError, "cannot stat: " + importers::system_reason(e.system_error));
    case Kind::kNotRegular: return located(ErrorCode::kIoError, "cannot read: not a regular file");
    case Kind::kTooLarge:
      return located(ErrorCode::kLimitExceeded, "the file is " + std::to_string(e.size) +
                                                    " bytes, larger than the limit of " + std::to_string(max_bytes));
    case Kind::kGrew:
      return located(ErrorCode::kLimitExceeded, "the file grew larger than the limit of " + std::to_string(max_bytes) +
                                                    " bytes while being read");
    case Kind::kRead: return located(ErrorCode::kIoError, "cannot read: " + importers::system_reason(e.system_error));
    case Kind::kOutOfMemory: return located(ErrorCode::kLimitExceeded, "out of memory while reading");
  }
  return Status();
}

}  // namespace pathrail
