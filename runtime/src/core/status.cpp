#include "pathrail/core/status.hpp"

#include <cstdlib>

#include "pathrail/core/printable.hpp"

namespace pathrail {

const char* error_code_name(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::kOk: return "ok";
    case ErrorCode::kParseError: return "parse-error";
    case ErrorCode::kMissingField: return "missing-field";
    case ErrorCode::kWrongType: return "wrong-type";
    case ErrorCode::kOutOfRange: return "out-of-range";
    case ErrorCode::kNotFinite: return "not-finite";
    case ErrorCode::kTooFewPoints: return "too-few-points";
    case ErrorCode::kBadCount: return "bad-count";
    case ErrorCode::kNotIncreasing: return "not-increasing";
    case ErrorCode::kRepeatedPoint: return "repeated-point";
    case ErrorCode::kUnknownValue: return "unknown-value";
    case ErrorCode::kDuplicateName: return "duplicate-name";
    case ErrorCode::kUnresolvedName: return "unresolved-name";
    case ErrorCode::kUnsupported: return "unsupported";
    case ErrorCode::kIoError: return "io-error";
    case ErrorCode::kLimitExceeded: return "limit-exceeded";
  }
  return "unknown";
}

namespace {
// Most messages need no escaping: keep their buffer.
std::string printable(std::string text) { return is_printable_text(text) ? std::move(text) : printable_text(text); }
}  // namespace

Status::Status(ErrorCode code, std::string location, std::string message)
    : code_(code), location_(printable(std::move(location))), message_(printable(std::move(message))) {}

std::string Status::to_string() const {
  if (ok()) return "ok";
  if (location_.empty()) return message_;
  return location_ + ": " + message_;
}

Status Status::with_location_prefix(const std::string& prefix) const {
  if (ok()) return *this;
  return Status(code_, prefix + location_, message_);
}

namespace detail {
void result_value_failed(const Status* error, const char* file, int line) noexcept {
  std::string message = "Result::value() on an error";
  if (error == nullptr) {
    message += " (valueless)";
  } else {
    message += " (";
    message += error_code_name(error->code());
    message += "): ";
    message += error->to_string();
  }
  assert_failed("ok()", message.c_str(), file, line);
  std::abort();  // a replaced handler returned: never resume with no value
}
}  // namespace detail

}  // namespace pathrail
