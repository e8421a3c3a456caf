// Helpers for the JSON suites: bit-exact comparison of rail files, reading text that must fail
// with a given code and location, and seeded random rails that are valid for their path.
#pragma once

#include <string>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/json.hpp"
#include "test_helpers.hpp"

namespace pathrail_test {

/// Reads a fixture under tests/data/rails/ into a string (REQUIREs that it exists).
std::string fixture_text(const std::string& name);
/// The full path of a fixture under tests/data/rails/.
std::string fixture_path(const std::string& name);

/// Empty when a and b are equal field by field with bit-identical doubles, else the first
/// difference ("paths[0].points[3].y: 0.1 vs 0.10000000000000002"). Key anchors compare per key
/// (an empty list is all distances), a knot or ratio key's unused pair distance does not count,
/// and markers compare by name and by what places them.
std::string difference(const pathrail::RailFile& a, const pathrail::RailFile& b);

/// What expect_error() saw (a plain struct, so callers may ignore it, unlike the [[nodiscard]] Status).
struct Failure {
  pathrail::Status status;
  const std::string& message() const { return status.message(); }
  std::string to_string() const { return status.to_string(); }
};

/// Reads `text`, REQUIREs failure, and CHECKs the code and the exact location.
Failure expect_error(const std::string& text, pathrail::ErrorCode code, const std::string& location,
                              const pathrail::JsonReadOptions& options = {});
/// Reads `text` (REQUIREs success: the reader bakes no path), builds its rails and REQUIREs that to
/// fail with the code and the exact location: the rules that need a path's length.
Failure expect_build_error(const std::string& text, pathrail::ErrorCode code, const std::string& location);
/// Reads `text` and REQUIREs success.
pathrail::RailFile expect_ok(const std::string& text, pathrail::ImportReport* report = nullptr,
                             const pathrail::JsonReadOptions& options = {});

/// A whole document: {"pathrail": VERSION, "paths": [PATHS], "rails": [RAILS]}.
std::string document(const std::string& paths, const std::string& rails = "", int version = 1);
/// A valid linear path named `name`, 3 points along x from 0 to 10 (length 10).
std::string line_path(const std::string& name = "line");

/// Write -> read, REQUIRE both succeed and the result equals `file` bit for bit; also
/// write(read(write(file))) == write(file). Returns the written text.
std::string check_round_trip(const pathrail::RailFile& file);

/// A random rail valid for `path` (name `name`, following `path_name`), every field exercised and
/// every timing mode; `follow` timing (targeting other_rail) only when name < other_rail, so two
/// random rails never follow each other. With `anchors` (version 2), some roll, scale and yfov keys
/// are placed by knot or ratio (still strictly increasing where they land) and some markers are
/// added, at a distance, a knot or a ratio; without, the rail is the one it always was for the
/// same generator state (version 1).
pathrail::RawRail random_rail(Random& rng, const std::string& name, const std::string& path_name,
                              const pathrail::BakedPath& path, const std::string& other_rail, bool anchors = false);

}  // namespace pathrail_test
