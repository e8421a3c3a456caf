// pathrail::json: the rail file format, versions 1 and 2 (docs/rail-file.md), read and
// written with nlohmann-json. Reading validates everything but what needs a path baked (each path
// with RawPath::validate, each rail with RawRail::validate and validate_rail_against_raw_path; the
// distances within a path's length are checked when the rails are built, build_rail_set, with the
// same locations); no path is baked while reading. Errors carry the JSON pointer, e.g.
// "/paths/2/points/7: expected 3 numbers, got 2", and follow the importers' error-location
// convention (pathrail/import.hpp, docs/importers.md). No exception escapes. This header also
// gives ImportReport and write_file_atomic (from pathrail/import.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pathrail/import.hpp"
#include "pathrail/path/raw_path.hpp"
#include "pathrail/rail/raw_rail.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// The contents of one rail file: named paths and named rails, in file order.
struct RailFile {
  std::vector<RawPath> paths;
  std::vector<RawRail> rails;

  /// The path with this name, or nullptr.
  const RawPath* find_path(std::string_view name) const noexcept;
  /// The rail with this name, or nullptr.
  const RawRail* find_rail(std::string_view name) const noexcept;
};

/// Limits that keep a hostile file from exhausting memory or the stack, and how strict to be. Each
/// has a safe default; every limit is inclusive (a value equal to the limit is accepted) and
/// exceeding one is kLimitExceeded with the location that exceeded it.
struct JsonReadOptions {
  std::size_t max_file_bytes = std::size_t{16} << 20;  ///< Bytes of text (or of the file: fstat'ed first).
  int max_depth = 64;                      ///< Nesting of arrays and objects; the top-level object is 1.
  std::size_t max_points_per_path = 1000000;  ///< Elements of any one list: points, tangents, times, keys.
  std::size_t max_paths = 65536;           ///< Also the limit on rails.
  std::size_t max_string_bytes = 65536;    ///< Bytes of any one string or object key.
  /// When true, an unknown field is an error (kUnsupported, "unknown field") instead of a warning.
  bool strict = false;
};

/// Parses rail-file text. Locations are JSON pointers ("/rails/0/timing/speed"); syntax errors have
/// an empty location and name the byte offset in the message. Only the first error is reported; on
/// any error nothing is returned but the error (import is all-or-nothing). Warnings (unknown
/// fields) are appended to `report` when the read succeeds. Never throws.
Result<RailFile> read_rail_json(std::string_view text, const JsonReadOptions& options = {},
                                ImportReport* report = nullptr);

/// Reads and parses a file. An error about the file itself has the file name as its location and
/// the reason as its message (pathrail/import.hpp): kIoError if it cannot be opened or read or is
/// not a regular file ("rail.json: cannot open: No such file or directory"), kLimitExceeded if
/// fstat says it is larger than max_file_bytes (checked before reading) or it grows past it while
/// being read. Errors inside the text are as read_rail_json's (JSON pointers, never the file
/// name): callers print "FILE: location: message", or to_string() alone when location() is the
/// file name.
Result<RailFile> read_rail_file(const std::string& filename, const JsonReadOptions& options = {},
                                ImportReport* report = nullptr);

/// Serializes to rail-file text: 2-space indent, arrays of numbers on one line, doubles in shortest
/// round-trip form (an integral double prints as "1.0", -0.0 as "-0.0") so they read back
/// bit-identical. Optional fields are written only when they differ from their defaults, and only
/// the fields that belong to each path's kind and each rail's modes. The version is 1 unless a
/// rail uses a version-2 feature (keys placed by knot or ratio, written as objects; a marker's
/// ratio), then 2. Fails with kNotFinite (with the JSON pointer) on a NaN or infinity instead of
/// writing `null`; with kOutOfRange when a path's dimensions is not 2 or 3 or a 2D path has a
/// non-zero z; with kWrongType on a name that is not valid UTF-8; with kBadCount at the list when a
/// key anchor list is not empty and not one per key. Never throws.
Result<std::string> write_rail_json(const RailFile& file);

}  // namespace pathrail
