// Output written as it is computed, for the verbs whose output grows with the frame or row count
// (`sample`): memory stays bounded (one buffer) whatever the count. Standard output, or -o FILE
// through an AtomicFileWriter: the rows go into a temporary that finish() renames over FILE, so a
// file is still written whole or not at all (an error or exit before finish() removes it).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pathrail/import.hpp"

namespace pathrail::cli {

class OutputStream {
 public:
  /// `output` as emit() takes it: empty or "-" is standard output. Opens FILE's temporary now;
  /// a failure is bad input (exit 1) naming the file.
  explicit OutputStream(const std::optional<std::string>& output);
  OutputStream(const OutputStream&) = delete;
  OutputStream& operator=(const OutputStream&) = delete;

  /// Appends text (buffered; written out once the buffer holds about 1 MiB).
  void write(std::string_view text);
  /// Writes what is buffered and, for a file, renames it into place. Exit 1 on a write error.
  void finish();

 private:
  void flush();
  std::optional<std::string> file_;  // nullopt: standard output
  AtomicFileWriter writer_;
  std::string buffer_;
};

/// A table's rows written as they come, byte for byte Table::to_csv() or Table::to_json().
class TableStream {
 public:
  TableStream(OutputStream* out, bool json, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);
  /// A row already formatted: a CSV line with its '\n', or a JSON array "[...]" (the separator
  /// between rows is added here).
  void text_row(std::string_view text);
  /// Closes the JSON document (nothing for CSV). Call once, after the last row.
  void finish();

 private:
  OutputStream* out_;
  bool json_;
  bool first_row_ = true;
  std::string line_;  // reused for each row
};

}  // namespace pathrail::cli
