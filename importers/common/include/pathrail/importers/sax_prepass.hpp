// The SAX pre-pass both importers run before any DOM exists (internal to the importers: this folder
// is not installed). nlohmann's SAX parser is iterative, so a hostile nesting depth never reaches a
// recursive parser; the pass stops at the first of: nesting deeper than the limit, a key repeated
// in one object (nlohmann would keep the last one silently), a string or key longer than the limit,
// and, when the dialect asks for it, a syntax error or a number too large for a double.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

#include "pathrail/core/status.hpp"

namespace pathrail::importers {

/// How one importer spells the locations and messages of the pre-pass.
struct SaxDialect {
  /// Location of member `key` of the object located at `parent` (the top-level value is at "").
  std::string (*member)(const std::string& parent, const std::string& key) = nullptr;
  /// Location of element `index` of the array located at `parent`.
  std::string (*element)(const std::string& parent, std::size_t index) = nullptr;
  /// Message of kLimitExceeded at the container that is one level too deep.
  std::string (*too_deep)(int max_depth) = nullptr;
  /// Message of kDuplicateName at the repeated key.
  std::string (*duplicate_key)(const std::string& key) = nullptr;
  /// true: a syntax error is kParseError with an empty location ("syntax error at byte N: ...") and
  /// a number too large for a double is kNotFinite at its location; false: the pass stops with an
  /// ok status and leaves them to the DOM parse that follows.
  bool report_syntax_errors = false;
};

/// Limits of the pre-pass; each is inclusive (a value equal to the limit is accepted).
struct SaxLimits {
  int max_depth = 64;  ///< Nesting of arrays and objects; the top-level value is 1.
  /// Bytes of any one string (kLimitExceeded at the string) or key (at its object).
  std::size_t max_string_bytes = std::numeric_limits<std::size_t>::max();
};

/// kParseError (empty location) at the first NUL byte of `text`, or ok: "syntax error at byte N: a
/// NUL byte (offset N-1), ..." where N counts from 1 as nlohmann's syntax errors do and the offset
/// from 0; `offset_base` is added to both (a GLB's JSON chunk: where the chunk starts in the file).
Status nul_byte_error(std::string_view text, std::size_t offset_base);

/// Runs the pre-pass over `text`: the first problem found, or ok. A NUL byte anywhere is the first
/// check (nul_byte_error), whatever the dialect, since nlohmann would end the text there. Allocation failures (std::bad_alloc)
/// propagate to the importer's own exception boundary.
Status sax_prepass(std::string_view text, const SaxLimits& limits, const SaxDialect& dialect);

/// The text of an nlohmann exception after its "[json.exception.parse_error.101] " tag.
std::string json_exception_detail(const char* what);

}  // namespace pathrail::importers
