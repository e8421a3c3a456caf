// Status and Result<T>: how bad data is reported, without exceptions. A Status is ok, or carries an
// error code, a message and a location (a JSON pointer such as "/paths/2/points/7", a key index, or
// a glTF object such as "animations[0].samplers[2].input").
//
// Result<T>::value() (and *, ->) on a Result that holds an error is a misuse that is checked in every
// build type, Release included, unlike PATHRAIL_ASSERT: it calls the assert handler (core/assert.hpp)
// with the condition "ok()" and a message naming the error, e.g. "Result::value() on an error
// (too-few-points): /paths/0/points: ...", then aborts. A replaced handler that returns does not
// resume the caller: the program still aborts. Check ok() (or operator bool) first.
#pragma once

#include <string>
#include <utility>
#include <variant>

#include "pathrail/core/assert.hpp"

namespace pathrail {

/// What kind of failure a Status reports. Stable: tools may switch on it.
enum class ErrorCode {
  kOk = 0,
  kParseError,      ///< The text is not well-formed (JSON syntax, GLB container).
  kMissingField,    ///< A required field is absent.
  kWrongType,       ///< A field has the wrong JSON type or shape (e.g. 2 numbers where 3 are needed).
  kOutOfRange,      ///< A number is outside its allowed range, or an index past the end.
  kNotFinite,       ///< NaN or infinity where a finite number is required.
  kTooFewPoints,    ///< Not enough points or keys for the path kind.
  kBadCount,        ///< A count does not match another (tangents per point, 3n+1 Bézier points, times per knot).
  kNotIncreasing,   ///< Times or distances that must strictly increase do not.
  kRepeatedPoint,   ///< Consecutive points coincide where the kind cannot take it (centripetal knots).
  kUnknownValue,    ///< A string that is not one of the allowed names (kind, mode, wrap...).
  kDuplicateName,   ///< Two paths or rails share a name, or an object has a key twice.
  kUnresolvedName,  ///< A rail names a path or rail that does not exist.
  kUnsupported,     ///< Well-formed but not supported (an extension, a combination of options).
  kIoError,         ///< A file could not be read or written.
  kLimitExceeded,   ///< A configured resource limit was exceeded (file size, depth, key count).
};

/// Short stable name of an error code, e.g. "not-increasing".
const char* error_code_name(ErrorCode code) noexcept;

/// The outcome of a validation, build or import step.
class [[nodiscard]] Status {
 public:
  /// A successful status.
  Status() = default;
  /// A failure: `code` must not be kOk. `location` names where (JSON pointer, key index...).
  /// Control characters and bytes that are not UTF-8 in either (a name taken from a file, a
  /// newline in a library's message) are escaped as printable_text (core/printable.hpp) does, so
  /// to_string() is always one printable line.
  Status(ErrorCode code, std::string location, std::string message);

  bool ok() const noexcept { return code_ == ErrorCode::kOk; }
  explicit operator bool() const noexcept { return ok(); }
  ErrorCode code() const noexcept { return code_; }
  /// Where the failure is, e.g. "/paths/2/points/7" or "keys[4]"; empty when ok.
  const std::string& location() const noexcept { return location_; }
  /// What is wrong, one sentence without the location, e.g. "expected 3 numbers, got 2".
  const std::string& message() const noexcept { return message_; }
  /// "location: message" (or just the message without a location): the one-line form tools print.
  std::string to_string() const;

  /// Returns a copy whose location is `prefix` followed by this one's (to nest locations).
  Status with_location_prefix(const std::string& prefix) const;

 private:
  ErrorCode code_ = ErrorCode::kOk;
  std::string location_;
  std::string message_;
};

namespace detail {
/// Result<T>::value() on an error (or on a valueless Result, `error` null): reports it through the
/// assert handler and aborts if the handler returns. Out of line, so the check costs value() one
/// comparison.
[[noreturn]] void result_value_failed(const Status* error, const char* file, int line) noexcept;
}  // namespace detail

/// A value or a failed Status, shaped like std::expected so it can be swapped for it later.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : storage_(std::move(value)) {}  // NOLINT: implicit, like std::expected
  Result(Status error) : storage_(std::move(error)) {  // NOLINT
    PATHRAIL_ASSERT(!std::get<Status>(storage_).ok(), "a Result error must not be ok");
  }

  bool ok() const noexcept { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const noexcept { return ok(); }

  /// The value. On an error: the assert handler, then abort, in every build type (see the top).
  T& value() & { return *checked_value(); }
  const T& value() const& { return *checked_value(); }
  T&& value() && { return std::move(*checked_value()); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  /// The error; an ok Status when the result holds a value.
  Status status() const {
    if (const Status* s = std::get_if<Status>(&storage_)) return *s;
    return Status();
  }

 private:
  T* checked_value() {
    T* v = std::get_if<T>(&storage_);
    if (v == nullptr) detail::result_value_failed(std::get_if<Status>(&storage_), __FILE__, __LINE__);
    return v;
  }
  const T* checked_value() const {
    const T* v = std::get_if<T>(&storage_);
    if (v == nullptr) detail::result_value_failed(std::get_if<Status>(&storage_), __FILE__, __LINE__);
    return v;
  }

  std::variant<T, Status> storage_;
};

}  // namespace pathrail
