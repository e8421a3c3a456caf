// pathrail compare A B [--tol T]: golden-frame files (the CSV or JSON of `sample`).
// Exit 0 when equal within the tolerance, 1 when they differ (naming the first frame and column),
// 2 on trouble (bad usage, unreadable or malformed input), like diff.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_activity.hpp"
#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "pathrail/core/printable.hpp"
#include "pathrail/import.hpp"

namespace pathrail::cli {

namespace {

[[noreturn]] void trouble(const std::string& message) { throw CliExit{kExitUsage, message}; }

// Golden-frame tables are read like every other input: regular files only (a FIFO does not hang,
// /dev/zero is refused), at most this many bytes, fstat'ed first.
constexpr std::size_t kMaxTableBytes = std::size_t{64} << 20;

Table read_table(const std::string& filename) {
  doing(filename, "reading the table");
  std::string text;
  if (const Status s = read_file_text(filename, kMaxTableBytes, &text); !s) trouble(file_error_line(filename, s));
  // A NUL byte would silently end a JSON table (nlohmann stops there) and has no place in a CSV one.
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    trouble(filename + ": byte " + std::to_string(nul + 1) + ": a NUL byte (offset " + std::to_string(nul) +
            "): not a text table");
  Table table;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("columns") || !j.contains("rows"))
      trouble(filename + ": not a {\"columns\", \"rows\"} table");
    for (const auto& c : j["columns"]) {
      if (!c.is_string()) trouble(filename + ": /columns: expected strings");
      table.columns.push_back(c.get<std::string>());
    }
    std::size_t r = 0;
    for (const auto& row : j["rows"]) {
      std::vector<double> values;
      for (const auto& v : row) {
        if (!v.is_number()) trouble(filename + ": /rows/" + std::to_string(r) + ": expected numbers");
        values.push_back(v.get<double>());
      }
      table.rows.push_back(std::move(values));
      ++r;
    }
    return table;
  }
  std::istringstream lines(text);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (table.columns.empty()) {
      table.columns = cells;
      continue;
    }
    std::vector<double> values;
    for (const std::string& c : cells) {
      const auto v = parse_number(c);
      if (!v && c != "nan") trouble(filename + ":" + std::to_string(line_number) + ": '" + c + "' is not a number");
      values.push_back(v ? *v : NAN);
    }
    table.rows.push_back(std::move(values));
  }
  if (table.columns.empty()) trouble(filename + ": empty file");
  return table;
}

int column_index(const Table& t, const char* name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return static_cast<int>(i);
  return -1;
}

bool differs(double a, double b, double tol) {
  if (std::isnan(a) || std::isnan(b)) return !(std::isnan(a) && std::isnan(b));
  return !(std::fabs(a - b) <= tol) && a != b;
}

}  // namespace

int run_compare(const Argv& argv) {
  const Args args(argv, {"--tol"}, {});
  if (args.positional().size() != 2) usage_error("expected two files A B");
  double tol = 0.0;
  if (auto v = args.value("--tol")) {
    const auto t = parse_number(*v);
    if (!t || !(*t >= 0.0)) usage_error("--tol must be a non-negative number");
    tol = *t;
  }
  const std::string& fa = args.positional()[0];
  const std::string& fb = args.positional()[1];
  const Table a = read_table(fa), b = read_table(fb);
  if (a.columns != b.columns) {
    std::string ca, cb;
    for (const auto& c : a.columns) ca += (ca.empty() ? "" : ",") + c;
    for (const auto& c : b.columns) cb += (cb.empty() ? "" : ",") + c;
    write_stdout("columns differ: " + printable_text(ca) + " vs " + printable_text(cb) + "\n");
    return kExitBadInput;
  }
  const int qx = column_index(a, "qx");
  const bool has_quat = qx >= 0 && column_index(a, "qy") == qx + 1 && column_index(a, "qz") == qx + 2 &&
                        column_index(a, "qw") == qx + 3;
  const std::size_t rows = std::min(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < rows; ++r) {
    const auto& ra = a.rows[r];
    const auto& rb = b.rows[r];
    if (ra.size() != a.columns.size() || rb.size() != b.columns.size()) {
      write_stdout(strprintf("frame %zu: row has the wrong number of values\n", r));
      return kExitBadInput;
    }
    // A quaternion equals its negation: compare q and -q, keep the closer.
    bool flip = false;
    if (has_quat) {
      double same = 0.0, negated = 0.0;
      for (int k = 0; k < 4; ++k) {
        same = std::fmax(same, std::fabs(ra[qx + k] - rb[qx + k]));
        negated = std::fmax(negated, std::fabs(ra[qx + k] + rb[qx + k]));
      }
      flip = negated < same;
    }
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
      const bool quat = has_quat && static_cast<int>(c) >= qx && static_cast<int>(c) < qx + 4;
      const double vb = quat && flip ? -rb[c] : rb[c];
      if (differs(ra[c], vb, tol)) {
        const double frame = column_index(a, "frame") == 0 ? ra[0] : static_cast<double>(r);
        write_stdout(strprintf("frame %s, column %s: %s vs %s (difference %s, tolerance %s)\n", format_number(frame).c_str(),
                    printable_text(a.columns[c]).c_str(), format_number(ra[c]).c_str(), format_number(rb[c]).c_str(),
                    format_number(std::fabs(ra[c] - vb)).c_str(), format_number(tol).c_str()));
        return kExitBadInput;
      }
    }
  }
  if (a.rows.size() != b.rows.size()) {
    write_stdout(strprintf("frame %zu: %s has %zu frames, %s has %zu\n", rows, printable_text(fa).c_str(), a.rows.size(),
                           printable_text(fb).c_str(), b.rows.size()));
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace pathrail::cli
