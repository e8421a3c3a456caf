#include "cli_common.hpp"
#include "cmd_gltf.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

#include "cli_activity.hpp"
#include "cli_output.hpp"
#include "pathrail/core/printable.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_check.hpp"

namespace pathrail::cli {

void usage_error(const std::string& message) { throw CliExit{kExitUsage, message}; }
void input_error(const std::string& message) { throw CliExit{kExitBadInput, message}; }

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& value_flags,
           const std::vector<std::string>& switches) {
  auto is_in = [](const std::vector<std::string>& list, const std::string& s) {
    for (const std::string& x : list)
      if (x == s) return true;
    return false;
  };
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      switches_[a] = true;
      continue;
    }
    if (a.size() > 1 && a[0] == '-' && !parse_number(a)) {
      std::string flag = a, inline_value;
      const std::size_t eq = a.find('=');
      const bool has_inline = eq != std::string::npos;
      if (has_inline) {
        flag = a.substr(0, eq);
        inline_value = a.substr(eq + 1);
      }
      if (is_in(value_flags, flag)) {
        if (has_inline) {
          values_[flag] = inline_value;
        } else {
          if (i + 1 >= argv.size()) usage_error(flag + " needs a value");
          values_[flag] = argv[++i];
        }
      } else if (is_in(switches, flag) && !has_inline) {
        switches_[flag] = true;
      } else {
        usage_error("unknown option " + a);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Args::value(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  double v = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, v);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return v;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::optional<double> v = parse_number(item);
    if (!v) usage_error(flag + ": '" + item + "' is not a number");
    values.push_back(*v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

long long parse_count(const std::string& text, const std::string& flag) {
  long long v = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), v);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || v < 0)
    usage_error(flag + ": '" + text + "' is not a non-negative integer");
  return v;
}

std::string Table::to_csv() const {
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) out += (c ? "," : "") + columns[c];
  out += '\n';
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      out += format_number(row[c]);
    }
    out += '\n';
  }
  return out;
}

std::string Table::to_json() const {
  JsonOut j;
  j.begin_object().key("columns").begin_array();
  for (const std::string& c : columns) j.value(c);
  j.end_array().key("rows").begin_array();
  for (const auto& row : rows) {
    j.begin_array();
    for (double v : row) j.value(v);
    j.end_array();
  }
  j.end_array().end_object();
  return j.str() + "\n";
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

void JsonOut::comma() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) text_ += ", ";
    first_.back() = false;
  }
}
JsonOut& JsonOut::begin_object() {
  comma();
  text_ += "{";
  first_.push_back(true);
  return *this;
}
JsonOut& JsonOut::end_object() {
  text_ += "}";
  first_.pop_back();
  return *this;
}
JsonOut& JsonOut::begin_array() {
  comma();
  text_ += "[";
  first_.push_back(true);
  return *this;
}
JsonOut& JsonOut::end_array() {
  text_ += "]";
  first_.pop_back();
  return *this;
}
JsonOut& JsonOut::key(const std::string& k) {
  comma();
  text_ += json_string(k) + ": ";
  after_key_ = true;
  return *this;
}
JsonOut& JsonOut::value(double v) {
  comma();
  text_ += std::isfinite(v) ? format_number(v) : "null";
  return *this;
}
JsonOut& JsonOut::value(long long v) {
  comma();
  text_ += std::to_string(v);
  return *this;
}
JsonOut& JsonOut::value(bool v) {
  comma();
  text_ += v ? "true" : "false";
  return *this;
}
JsonOut& JsonOut::value(const std::string& v) {
  comma();
  text_ += json_string(v);
  return *this;
}
JsonOut& JsonOut::null() {
  comma();
  text_ += "null";
  return *this;
}

void emit(const std::optional<std::string>& output, const std::string& text) {
  if (!output || *output == "-") {
    doing("standard output", "writing the output");
    write_stdout(text);
    return;
  }
  doing(*output, "writing the output");
  const Status s = write_file_atomic(*output, text);
  if (!s) input_error(*output + ": " + s.message());
}

std::string file_error_line(const std::string& filename, const Status& s) {
  // File-level errors (cannot open, too large) carry the file name as their location already
  // (escaped, as every Status location is).
  return s.location() == printable_text(filename) ? s.to_string() : filename + ": " + s.to_string();
}

RailFile load_rail_file(const std::string& filename) {
  // A glTF file (by its name) is read as one: its animated nodes become paths and rails.
  if (is_gltf_filename(filename)) return load_gltf_rail_file(filename);
  doing(filename, "reading the rail file");
  ImportReport report;
  Result<RailFile> file = read_rail_file(filename, JsonReadOptions{}, &report);
  for (const std::string& w : report.warnings) print_error_line(filename + ": warning: " + w);
  if (!file) input_error(file_error_line(filename, file.status()));
  return std::move(file).value();
}

BakedPath bake_file_path(const std::string& filename, const RailFile& file, std::size_t index) {
  doing(filename, "baking paths");
  Result<BakedPath> built = build_path(file.paths[index]);
  if (!built) {
    const Status& e = built.status();
    const std::string at = "/paths/" + std::to_string(index);
    input_error(filename + ": " + Status(e.code(), e.location().empty() ? at : at + "/" + e.location(), e.message()).to_string());
  }
  return std::move(built).value();
}

void check_rail_lengths(const std::string& filename, const RailFile& file) {
  std::map<std::string, std::size_t> path_index;
  for (std::size_t j = 0; j < file.paths.size(); ++j) path_index[file.paths[j].name] = j;
  std::map<std::size_t, BakedPath> baked;  // each path a rail uses, baked once
  for (std::size_t i = 0; i < file.rails.size(); ++i) {
    const std::size_t j = path_index.at(file.rails[i].path);  // the reader resolved every name
    auto it = baked.find(j);
    if (it == baked.end()) it = baked.emplace(j, bake_file_path(filename, file, j)).first;
    const Status s = validate_rail_against_path(file.rails[i], it->second);
    if (!s) input_error(filename + ": " + s.with_location_prefix("/rails/" + std::to_string(i) + "/").to_string());
  }
}

const RawPath& select_path(const RailFile& file, const std::string& filename, const std::optional<std::string>& name) {
  if (name) {
    const RawPath* p = file.find_path(*name);
    if (!p) input_error(filename + ": /paths: no path named '" + *name + "'");
    return *p;
  }
  if (file.paths.size() != 1)
    input_error(filename + ": /paths: the file has " + std::to_string(file.paths.size()) +
                " paths; choose one with --path NAME");
  return file.paths.front();
}

const RawRail& select_rail(const RailFile& file, const std::string& filename, const std::optional<std::string>& name) {
  if (name) {
    const RawRail* r = file.find_rail(*name);
    if (!r) input_error(filename + ": /rails: no rail named '" + *name + "'");
    return *r;
  }
  if (file.rails.size() != 1)
    input_error(filename + ": /rails: the file has " + std::to_string(file.rails.size()) +
                " rails; choose one with --rail NAME");
  return file.rails.front();
}

}  // namespace pathrail::cli
