#include "drawing_support.hpp"

#include <cstdio>
#include <map>
#include <optional>

#include "cli_common.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_check.hpp"

namespace pathrail::cli {

void reject_step_paths(const RailFile& file, const std::string& filename, const char* verb) {
  for (std::size_t i = 0; i < file.paths.size(); ++i)
    if (file.paths[i].kind == PathKind::kStep)
      input_error(filename + ": /paths/" + std::to_string(i) + "/kind: path '" + file.paths[i].name +
                  "' is a step path: it jumps from key to key, so " + verb + " has no curve to work on");
}

RailFile with_surviving_rails(const RailFile& input, std::vector<RawPath> paths, const std::string& filename,
                              const char* verb) {
  RailFile out;
  out.paths = std::move(paths);
  std::map<std::string, std::optional<BakedPath>> baked;
  for (const RawPath& raw : out.paths) {
    Result<BakedPath> built = build_path(raw);
    if (!built) input_error(filename + ": " + verb + " made an invalid path '" + raw.name + "': " + built.status().to_string());
    baked[raw.name].emplace(std::move(built).value());
  }
  std::vector<bool> keep(input.rails.size(), true);
  std::vector<std::string> reason(input.rails.size());
  for (std::size_t i = 0; i < input.rails.size(); ++i) {
    const RawRail& rail = input.rails[i];
    const auto found = baked.find(rail.path);
    if (found == baked.end()) {
      keep[i] = false;
      reason[i] = "its path '" + rail.path + "' is gone";
      continue;
    }
    const Status st = validate_rail_against_path(rail, *found->second);
    if (!st) {
      keep[i] = false;
      reason[i] = st.to_string() + " (on the new " + std::string(verb) + " output)";
    }
  }
  // A rail that looks at or follows a dropped rail goes too (repeat until nothing changes).
  auto dropped = [&](const std::string& name) {
    for (std::size_t j = 0; j < input.rails.size(); ++j)
      if (input.rails[j].name == name && !keep[j]) return true;
    return false;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < input.rails.size(); ++i) {
      if (!keep[i]) continue;
      const RawRail& rail = input.rails[i];
      std::string target;
      if (rail.timing.mode == TimingMode::kFollow && dropped(rail.timing.target_rail)) {
        target = rail.timing.target_rail;
      } else if (rail.orientation.mode == OrientationMode::kLookAt && dropped(rail.orientation.target_rail)) {
        target = rail.orientation.target_rail;
      }
      if (!target.empty()) {
        keep[i] = false;
        reason[i] = "its target rail '" + target + "' was dropped";
        changed = true;
      }
    }
  }
  for (std::size_t i = 0; i < input.rails.size(); ++i) {
    if (keep[i]) out.rails.push_back(input.rails[i]);
    else
      std::fprintf(stderr, "%s: warning: /rails/%zu: rail '%s' dropped: %s\n", filename.c_str(), i,
                   input.rails[i].name.c_str(), reason[i].c_str());
  }
  return out;
}

}  // namespace pathrail::cli
