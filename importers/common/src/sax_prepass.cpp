// The SAX pre-pass of both importers (sax_prepass.hpp): one walk over the text that tracks the
// location of every value without building anything.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pathrail/importers/sax_prepass.hpp"

namespace pathrail::importers {

std::string json_exception_detail(const char* what) {
  const char* close = std::strstr(what, "] ");
  return close ? std::string(close + 2) : std::string(what);
}

namespace {

using Json = nlohmann::json;

class PrePass {
 public:
  PrePass(const SaxLimits& limits, const SaxDialect& dialect) : limits_(limits), dialect_(dialect) {}

  const Status& status() const { return status_; }

  bool null() { return scalar(); }
  bool boolean(bool) { return scalar(); }
  bool number_integer(Json::number_integer_t) { return scalar(); }
  bool number_unsigned(Json::number_unsigned_t) { return scalar(); }
  bool number_float(Json::number_float_t, const Json::string_t&) { return scalar(); }
  bool string(Json::string_t& value) {
    if (value.size() > limits_.max_string_bytes) {
      return fail(ErrorCode::kLimitExceeded, value_location(),
                  "string of " + std::to_string(value.size()) + " bytes is longer than the limit of " +
                      std::to_string(limits_.max_string_bytes));
    }
    return scalar();
  }
  bool binary(Json::binary_t&) { return scalar(); }

  bool start_object(std::size_t) { return open(false); }
  bool key(Json::string_t& key) {
    Frame& top = stack_.back();
    if (key.size() > limits_.max_string_bytes) {
      return fail(ErrorCode::kLimitExceeded, top.location,
                  "key of " + std::to_string(key.size()) + " bytes is longer than the limit of " +
                      std::to_string(limits_.max_string_bytes));
    }
    if (!top.keys.insert(key).second) {
      return fail(ErrorCode::kDuplicateName, dialect_.member(top.location, key), dialect_.duplicate_key(key));
    }
    top.key = key;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(true); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    if (!dialect_.report_syntax_errors) return false;
    if (ex.id == 406) {  // out_of_range.406: a number literal that overflows a double (1e400)
      fail(ErrorCode::kNotFinite, value_location(),
           "number at byte " + std::to_string(position) + " is too large for a double (" +
               json_exception_detail(ex.what()) + ")");
    } else {
      fail(ErrorCode::kParseError, "",
           "syntax error at byte " + std::to_string(position) + ": " + json_exception_detail(ex.what()));
    }
    return false;
  }

 private:
  struct Frame {
    std::string location;  // of this container
    bool array = false;
    std::size_t next_index = 0;  // arrays: index of the next element
    std::string key;             // objects: the key just read
    std::unordered_set<std::string> keys;
  };

  // Location of the value about to be read.
  std::string value_location() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    return top.array ? dialect_.element(top.location, top.next_index) : dialect_.member(top.location, top.key);
  }
  void advance() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().next_index;
  }
  bool scalar() {
    advance();
    return true;
  }
  bool open(bool array) {
    std::string location = value_location();
    if (stack_.size() + 1 > static_cast<std::size_t>(std::max(limits_.max_depth, 0))) {
      return fail(ErrorCode::kLimitExceeded, std::move(location), dialect_.too_deep(limits_.max_depth));
    }
    advance();
    Frame frame;
    frame.location = std::move(location);
    frame.array = array;
    stack_.push_back(std::move(frame));
    return true;
  }
  bool close() {
    if (!stack_.empty()) stack_.pop_back();
    return true;
  }
  bool fail(ErrorCode code, std::string location, std::string message) {
    if (status_.ok()) status_ = Status(code, std::move(location), std::move(message));
    return false;
  }

  const SaxLimits& limits_;
  const SaxDialect& dialect_;
  std::vector<Frame> stack_;
  Status status_;
};

}  // namespace

Status nul_byte_error(std::string_view text, std::size_t offset_base) {
  const std::size_t at = text.find('\0');
  if (at == std::string_view::npos) return Status();
  const std::size_t offset = offset_base + at;
  return Status(ErrorCode::kParseError, "",
                "syntax error at byte " + std::to_string(offset + 1) + ": a NUL byte (offset " + std::to_string(offset) +
                    "), which JSON text may not hold (inside a string, write \\u0000)");
}

Status sax_prepass(std::string_view text, const SaxLimits& limits, const SaxDialect& dialect) {
  // nlohmann's lexer takes a NUL byte for the end of the input: the rest of the text would be
  // ignored without a word (and a NUL inside a value reads as "unexpected end of input").
  if (Status s = nul_byte_error(text, 0); !s) return s;
  PrePass pre(limits, dialect);
  const bool well_formed =
      Json::sax_parse(text.begin(), text.end(), &pre, nlohmann::detail::input_format_t::json, /*strict=*/true);
  if (!pre.status().ok()) return pre.status();
  if (!well_formed && dialect.report_syntax_errors) {
    return Status(ErrorCode::kParseError, "", "the text is not well-formed JSON");
  }
  return Status();
}

}  // namespace pathrail::importers
