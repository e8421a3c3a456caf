#include "drawing_support.hpp"

#include <cstdio>
#include <map>
#include <optional>
#include <unordered_map>
#include <vector>

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_check.hpp"

namespace pathrail::cli {

void reject_step_paths(const RailFile& file, const std::string& filename, const char* verb) {
  for (std::size_t i = 0; i < file.paths.size(); ++i)
    if (file.paths[i].kind == PathKind::kStep)
      input_error(filename + ": /paths/" + std::to_string(i) + "/kind: path '" + file.paths[i].name +
                  "' is a step path: it jumps from key to key, so " + verb + " has no curve to work on");
}

namespace {

bool has_knot_places(const RawRail& rail) {
  for (const RailMarker& m : rail.markers)
    if (m.key) return true;
  for (const std::vector<KeyAnchor>* list : {&rail.roll_anchors, &rail.scale_anchors, &rail.camera.yfov_anchors})
    for (const KeyAnchor& a : *list)
      if (a.kind == KeyAnchor::Kind::kKnot) return true;
  return false;
}

// The rail with its knot markers and knot keys moved to the new knots (`knots`: old -> new).
RawRail with_knots_moved(RawRail rail, const std::vector<std::size_t>& knots) {
  const auto moved = [&](std::size_t k) { return k < knots.size() ? knots[k] : k; };
  for (RailMarker& m : rail.markers)
    if (m.key) m.key = moved(*m.key);
  for (std::vector<KeyAnchor>* list : {&rail.roll_anchors, &rail.scale_anchors, &rail.camera.yfov_anchors})
    for (KeyAnchor& a : *list)
      if (a.kind == KeyAnchor::Kind::kKnot) a.knot = moved(a.knot);
  return rail;
}

// Whether a knot place was mapped to kRemovedKnot.
bool places_removed_knot(const RawRail& rail) {
  for (const RailMarker& m : rail.markers)
    if (m.key && *m.key == kRemovedKnot) return true;
  for (const std::vector<KeyAnchor>* list : {&rail.roll_anchors, &rail.scale_anchors, &rail.camera.yfov_anchors})
    for (const KeyAnchor& a : *list)
      if (a.kind == KeyAnchor::Kind::kKnot && a.knot == kRemovedKnot) return true;
  return false;
}

}  // namespace

RailFile with_surviving_rails(const RailFile& input, std::vector<RawPath> paths, const std::string& filename,
                              const char* verb, const KnotMaps* knot_maps, const BakedPaths* already_baked) {
  RailFile out;
  out.paths = std::move(paths);
  std::map<std::string, std::shared_ptr<const BakedPath>> baked;
  for (const RawPath& raw : out.paths) {
    if (already_baked) {
      const auto found = already_baked->find(raw.name);
      if (found != already_baked->end()) {
        baked[raw.name] = found->second;
        continue;
      }
    }
    Result<BakedPath> built = build_path(raw);
    if (!built) input_error(filename + ": " + verb + " made an invalid path '" + raw.name + "': " + built.status().to_string());
    baked[raw.name] = std::make_shared<const BakedPath>(std::move(built).value());
  }
  std::vector<bool> keep(input.rails.size(), true);
  std::vector<std::string> reason(input.rails.size());
  std::vector<RawRail> rails = input.rails;
  for (std::size_t i = 0; i < rails.size(); ++i) {
    RawRail& rail = rails[i];
    if (has_knot_places(rail)) {
      const auto map = knot_maps ? knot_maps->find(rail.path) : KnotMaps::const_iterator{};
      if (!knot_maps || map == knot_maps->end()) {
        keep[i] = false;
        reason[i] = "its keys or markers are placed at knots, which the " + std::string(verb) + " output does not keep";
        continue;
      }
      rail = with_knots_moved(rail, map->second);
      if (places_removed_knot(rail)) {
        keep[i] = false;
        reason[i] = "its keys or markers are placed at a knot the " + std::string(verb) + " removed";
        continue;
      }
    }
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
  // A rail that follows (or looks at) a dropped rail goes too, and so on along the chains: a
  // worklist over the rails that name each dropped rail, linear in the rails.
  std::unordered_map<std::string, std::vector<std::size_t>> dependents;
  for (std::size_t i = 0; i < input.rails.size(); ++i) {
    const RawRail& rail = input.rails[i];
    if (rail.timing.mode == TimingMode::kFollow) dependents[rail.timing.target_rail].push_back(i);
    if (rail.orientation.mode == OrientationMode::kLookAt && !rail.orientation.target_rail.empty())
      dependents[rail.orientation.target_rail].push_back(i);
  }
  std::vector<std::size_t> pending;  // dropped rails whose dependents are not yet dropped
  for (std::size_t i = 0; i < input.rails.size(); ++i)
    if (!keep[i]) pending.push_back(i);
  while (!pending.empty()) {
    const std::string& name = input.rails[pending.back()].name;
    pending.pop_back();
    const auto found = dependents.find(name);
    if (found == dependents.end()) continue;
    for (const std::size_t i : found->second) {
      if (!keep[i]) continue;
      keep[i] = false;
      reason[i] = "its target rail '" + name + "' was dropped";
      pending.push_back(i);
    }
  }
  for (std::size_t i = 0; i < input.rails.size(); ++i) {
    if (keep[i]) out.rails.push_back(rails[i]);
    else
      print_error_line(filename + ": warning: /rails/" + std::to_string(i) + ": rail '" + input.rails[i].name +
                       "' dropped: " + reason[i]);
  }
  return out;
}

}  // namespace pathrail::cli
