// Rail-file reader, part 3: the top level of the document, the rails checked against their raw
// paths, and the entry points read_rail_json / read_rail_file (json.hpp). The SAX pre-pass (depth,
// duplicate keys, string sizes, syntax) and the file reader are the importers' shared ones; no
// exception escapes: nlohmann's are caught at the boundary.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "json_reader.hpp"
#include "pathrail/import.hpp"
#include "pathrail/importers/json_dismantle.hpp"
#include "pathrail/importers/sax_prepass.hpp"
#include "pathrail/rail/rail_check.hpp"

namespace pathrail {

const RawPath* RailFile::find_path(std::string_view name) const noexcept {
  for (const RawPath& p : paths) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const RawRail* RailFile::find_rail(std::string_view name) const noexcept {
  for (const RawRail& r : rails) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

namespace json_reader {

using NameIndex = std::unordered_map<std::string, std::size_t>;

Status Reader::read_file(const Json& root, RailFile* out) {
  if (!root.is_object()) return wrong_type("", "an object at the top level", root);

  const Json* version = find_field(root, "pathrail");
  if (!version) return missing("", "pathrail");
  if (!version->is_number_integer()) return wrong_type("/pathrail", "the integer format version 1 or 2", *version);
  // Compared as the JSON integer it is: a cast could wrap 2^32 + 1 to 1.
  const auto is = [version](std::uint64_t v) {
    return version->is_number_unsigned() ? version->get<std::uint64_t>() == v
                                         : version->get<std::int64_t>() == static_cast<std::int64_t>(v);
  };
  if (!is(1) && !is(2)) {
    return Status(ErrorCode::kUnsupported, "/pathrail",
                  "unsupported format version " + version->dump() + " (this reader knows versions 1 and 2)");
  }
  version_ = is(2) ? 2 : 1;

  const Json* paths = find_field(root, "paths");
  if (!paths) return missing("", "paths");
  if (Status s = check_array(*paths, "/paths", options_.max_paths, "paths"); !s.ok()) return s;
  const Json* rails = find_field(root, "rails");
  if (rails) {
    if (Status s = check_array(*rails, "/rails", options_.max_paths, "rails"); !s.ok()) return s;
  }
  if (Status s = unknown_fields(root, "", {"pathrail", "paths", "rails"}); !s.ok()) return s;

  NameIndex path_index, rail_index;
  if (Status s = read_paths(*paths, out, &path_index); !s.ok()) return s;
  if (rails) {
    if (Status s = read_rails(*rails, out, &rail_index); !s.ok()) return s;
  }
  if (Status s = check_rails(*out, path_index, rail_index); !s.ok()) return s;
  // Follow timing (extension): each target rail exists and follow rails form no cycle.
  std::vector<std::size_t> follow_order;
  return order_follow_rails(out->rails, &follow_order);
}

// Paths: map, validate, unique names.
Status Reader::read_paths(const Json& paths, RailFile* out, NameIndex* index) {
  out->paths.reserve(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string pointer = child("/paths", i);
    RawPath path;
    if (Status s = read_path(paths[i], pointer, &path); !s.ok()) return s;
    if (Status s = path.validate(); !s.ok()) return nest(s, pointer);
    const auto inserted = index->emplace(path.name, i);
    if (!inserted.second) {
      return Status(ErrorCode::kDuplicateName, child(pointer, "name"),
                    "path name \"" + path.name + "\" is already used by /paths/" + std::to_string(inserted.first->second));
    }
    out->paths.push_back(std::move(path));
  }
  return Status();
}

// Rails: map, validate, unique names.
Status Reader::read_rails(const Json& rails, RailFile* out, NameIndex* index) {
  out->rails.reserve(rails.size());
  for (std::size_t i = 0; i < rails.size(); ++i) {
    const std::string pointer = child("/rails", i);
    RawRail rail;
    if (Status s = read_rail(rails[i], pointer, &rail); !s.ok()) return s;
    if (Status s = rail.validate(); !s.ok()) return nest(s, pointer);
    const auto inserted = index->emplace(rail.name, i);
    if (!inserted.second) {
      return Status(ErrorCode::kDuplicateName, child(pointer, "name"),
                    "rail name \"" + rail.name + "\" is already used by /rails/" + std::to_string(inserted.first->second));
    }
    out->rails.push_back(std::move(rail));
  }
  return Status();
}

// References, then each rail against its raw path's shape (kind, closed, knot count): no path is
// baked here. The rules that need a path's length are checked when the rails are built
// (build_rail_set), at the same /rails/I/... locations.
Status Reader::check_rails(const RailFile& file, const NameIndex& path_index, const NameIndex& rail_index) {
  for (std::size_t i = 0; i < file.rails.size(); ++i) {
    const RawRail& rail = file.rails[i];
    const std::string pointer = child("/rails", i);
    const auto found = path_index.find(rail.path);
    if (found == path_index.end()) {
      return Status(ErrorCode::kUnresolvedName, child(pointer, "path"), "no path named \"" + rail.path + "\"");
    }
    const std::string& target = rail.orientation.target_rail;
    if (rail.orientation.mode == OrientationMode::kLookAt && !target.empty() && rail_index.find(target) == rail_index.end()) {
      return Status(ErrorCode::kUnresolvedName, pointer + "/orientation/target_rail", "no rail named \"" + target + "\"");
    }
    if (Status s = validate_rail_against_raw_path(rail, file.paths[found->second]); !s.ok()) return nest(s, pointer);
  }
  return Status();
}

namespace {

const importers::SaxDialect kDialect = {pointer_member, pointer_element, too_deep_message, duplicate_key_message,
                                        /*report_syntax_errors=*/true};

Result<RailFile> read_text(std::string_view text, const JsonReadOptions& options, ImportReport* report) {
  if (text.size() > options.max_file_bytes) {
    return Status(ErrorCode::kLimitExceeded, "",
                  "input of " + std::to_string(text.size()) + " bytes is larger than the limit of " +
                      std::to_string(options.max_file_bytes));
  }
  importers::SaxLimits limits;
  limits.max_depth = options.max_depth;
  limits.max_string_bytes = options.max_string_bytes;
  if (Status s = importers::sax_prepass(text, limits, kDialect); !s.ok()) return s;
  // The pre-pass bounded the depth, so the DOM (and its recursive destructor) is safe. Parsed into
  // a value of this frame, taken apart without allocating whatever happens (out of memory
  // included, also half way through the parse: Json::parse would unwind through its half-built
  // value, whose destructor allocates, and terminate).
  Json root;
  const importers::DismantleOnExit<Json> dismantle{root};
  nlohmann::detail::json_sax_dom_parser<Json> dom(root, /*allow_exceptions=*/true);
  Json::sax_parse(text.begin(), text.end(), &dom);
  Reader reader(options);
  RailFile file;
  if (Status s = reader.read_file(root, &file); !s.ok()) return s;
  if (report) {
    report->warnings.insert(report->warnings.end(), reader.report.warnings.begin(), reader.report.warnings.end());
  }
  return file;
}

}  // namespace

}  // namespace json_reader

Result<RailFile> read_rail_json(std::string_view text, const JsonReadOptions& options, ImportReport* report) {
  try {
    return json_reader::read_text(text, options, report);
  } catch (const nlohmann::json::parse_error& e) {
    return Status(ErrorCode::kParseError, "",
                  "syntax error at byte " + std::to_string(e.byte) + ": " + importers::json_exception_detail(e.what()));
  } catch (const std::bad_alloc&) {
    return Status(ErrorCode::kLimitExceeded, "", "out of memory while reading the rail file");
  } catch (const std::exception& e) {
    return Status(ErrorCode::kParseError, "", std::string("cannot read the rail file: ") + e.what());
  } catch (...) {
    return Status(ErrorCode::kParseError, "", "cannot read the rail file: unknown exception");
  }
}

Result<RailFile> read_rail_file(const std::string& filename, const JsonReadOptions& options, ImportReport* report) {
  std::string text;
  if (Status s = read_file_text(filename, options.max_file_bytes, &text); !s) return s;
  return read_rail_json(text, options, report);
}

}  // namespace pathrail
