#include "output_stream.hpp"

#include <cmath>

#include "cli_common.hpp"
#include "cli_output.hpp"

namespace pathrail::cli {

namespace {
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
}  // namespace

OutputStream::OutputStream(const std::optional<std::string>& output) {
  if (output && *output != "-") {
    file_ = *output;
    const Status s = writer_.open(*file_);
    if (!s) input_error(*file_ + ": " + s.message());
  }
  buffer_.reserve(kFlushBytes + 4096);
}

void OutputStream::write(std::string_view text) {
  buffer_.append(text.data(), text.size());
  if (buffer_.size() >= kFlushBytes) flush();
}

void OutputStream::flush() {
  if (buffer_.empty()) return;
  if (file_) {
    const Status s = writer_.write(buffer_);
    if (!s) input_error(*file_ + ": " + s.message());
  } else {
    write_stdout(buffer_);  // write(2), checked: a closed pipe is the quiet exit 141
  }
  buffer_.clear();
}

void OutputStream::finish() {
  flush();
  if (file_) {
    const Status s = writer_.commit();
    if (!s) input_error(*file_ + ": " + s.message());
  }
}

TableStream::TableStream(OutputStream* out, bool json, const std::vector<std::string>& columns)
    : out_(out), json_(json) {
  std::string head = json ? "{\"columns\": [" : "";
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) head += json ? ", " : ",";
    head += json ? json_string(columns[c]) : columns[c];
  }
  head += json ? "], \"rows\": [" : "\n";
  out_->write(head);
}

void TableStream::row(const std::vector<double>& values) {
  line_.clear();
  if (json_) {
    if (!first_row_) line_ += ", ";
    line_ += '[';
    for (std::size_t c = 0; c < values.size(); ++c) {
      if (c) line_ += ", ";
      line_ += std::isfinite(values[c]) ? format_number(values[c]) : "null";  // as JsonOut writes them
    }
    line_ += ']';
  } else {
    for (std::size_t c = 0; c < values.size(); ++c) {
      if (c) line_ += ',';
      line_ += format_number(values[c]);
    }
    line_ += '\n';
  }
  first_row_ = false;
  out_->write(line_);
}

void TableStream::text_row(std::string_view text) {
  if (json_ && !first_row_) out_->write(", ");
  first_row_ = false;
  out_->write(text);
}

void TableStream::finish() {
  if (json_) out_->write("]}\n");
}

}  // namespace pathrail::cli
