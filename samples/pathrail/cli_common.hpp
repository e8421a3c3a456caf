// Shared plumbing of the `pathrail` verbs: exit codes, argument parsing, number formatting that
// reads back bit-identical, CSV/JSON tables, atomic output, and loading rail files with the
// one-line error format of docs/cli.md ("FILE: /pointer: message").
#pragma once

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pathrail/json.hpp"
#include "pathrail/path/baked_path.hpp"

namespace pathrail::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;

/// Thrown inside the CLI only (never through the library) to leave a verb with an exit code; the
/// message has been printed already or is printed by main.
struct CliExit {
  int code;
  std::string message;
  /// Printed after "pathrail VERB: " even for exit 1 (a message that names no file of its own).
  bool name_verb = false;
};

[[noreturn]] void usage_error(const std::string& message);
[[noreturn]] void input_error(const std::string& message);

/// Parsed command line of one verb: flags with values, boolean switches, positional arguments.
class Args {
 public:
  /// `value_flags` take a value ("-o FILE", "--fps 60", or "--fps=60"); `switches` take none.
  /// Anything else starting with '-' is a usage error (exit 2).
  Args(const std::vector<std::string>& argv, const std::vector<std::string>& value_flags,
       const std::vector<std::string>& switches);
  bool has(const std::string& flag) const { return values_.count(flag) > 0 || switches_.count(flag) > 0; }
  std::optional<std::string> value(const std::string& flag) const;
  const std::vector<std::string>& positional() const { return positional_; }
  bool help() const { return has("--help") || has("-h"); }

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> switches_;
  std::vector<std::string> positional_;
};

/// Shortest decimal that reads back to the same double (std::to_chars); "-0" keeps its sign.
std::string format_number(double value);
/// Parses a whole string as a finite or infinite double (no trailing junk); nullopt otherwise.
std::optional<double> parse_number(const std::string& text);
/// Parses "a,b,c" into numbers; usage error naming `flag` on a bad entry.
std::vector<double> parse_number_list(const std::string& text, const std::string& flag);
/// Parses a non-negative integer; usage error naming `flag` otherwise.
long long parse_count(const std::string& text, const std::string& flag);

/// A table printed as CSV (one header row, comma-separated, no quoting) or as
/// {"columns": [...], "rows": [[...], ...]}.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::string to_csv() const;
  std::string to_json() const;
};

/// Minimal JSON text builder with numbers in format_number form (non-finite becomes null).
class JsonOut {
 public:
  JsonOut& begin_object();
  JsonOut& end_object();
  JsonOut& begin_array();
  JsonOut& end_array();
  JsonOut& key(const std::string& k);
  JsonOut& value(double v);
  JsonOut& value(long long v);
  JsonOut& value(int v) { return value(static_cast<long long>(v)); }
  JsonOut& value(std::size_t v) { return value(static_cast<long long>(v)); }
  JsonOut& value(bool v);
  JsonOut& value(const std::string& v);
  JsonOut& value(const char* v) { return value(std::string(v)); }
  JsonOut& null();
  const std::string& str() const { return text_; }

 private:
  void comma();
  std::string text_;
  std::vector<bool> first_;  // per open container: no element yet
  bool after_key_ = false;
};
std::string json_string(const std::string& s);

/// Writes `text` to the -o file atomically (write_file_atomic: into a FIFO or a device as it is),
/// or to stdout when `output` is empty or "-" (write_stdout); an I/O failure is exit 1 naming the
/// file (or standard output), a closed pipe a quiet exit (cli_output.hpp).
void emit(const std::optional<std::string>& output, const std::string& text);

/// An importer's error as one line, "FILE: location: message", or the status alone when its
/// location is the file itself (the importers' file-level errors: cannot open, too large).
std::string file_error_line(const std::string& filename, const Status& s);

/// Reads and validates a rail file; any error exits 1 with "FILE: location: message". Warnings go
/// to stderr as "FILE: warning: ...".
RailFile load_rail_file(const std::string& filename);

/// Bakes path `index` of the file (the reader bakes none). A bake error (numbers that overflow, the
/// arc-length table limit) exits 1 located at the path: "FILE: /paths/INDEX/points/3: message".
BakedPath bake_file_path(const std::string& filename, const RailFile& file, std::size_t index);

/// Checks every rail of the file against its baked path (the rules that need a path's length, which
/// the reader, baking no path, leaves to the build), for verbs that write the rails out without
/// building them; bad input (exit 1) at "/rails/I/...", or at "/paths/J" when the path cannot bake.
void check_rail_lengths(const std::string& filename, const RailFile& file);

/// The path named `name` (or the only one when `name` is empty); bad input when missing or ambiguous.
const RawPath& select_path(const RailFile& file, const std::string& filename, const std::optional<std::string>& name);
const RawRail& select_rail(const RailFile& file, const std::string& filename, const std::optional<std::string>& name);

}  // namespace pathrail::cli
