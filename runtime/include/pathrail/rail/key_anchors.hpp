// Keys placed by knot or by ratio (KeyAnchor, raw_rail.hpp): where they land on a baked path, and
// how knot-anchored keys and knot markers follow an edit of the path's knots.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/core/status.hpp"
#include "pathrail/path/baked_path.hpp"
#include "pathrail/rail/raw_rail.hpp"

namespace pathrail {

/// The distance along `path` of a key placed by `anchor`: `distance` itself (kDistance, as given),
/// the knot's cumulative distance (kKnot; past the last knot, the last) or ratio * L (kRatio), the
/// last two clamped to [0, L].
double anchor_distance(const KeyAnchor& anchor, double distance, const BakedPath& path) noexcept;

/// The keys with each one's distance resolved by its anchor (`anchors` empty: the keys as they
/// are). A knot or ratio key gives the same pair as a distance key written at the resolved
/// distance, so it samples bit for bit like one.
std::vector<std::pair<double, double>> resolve_keys(const std::vector<std::pair<double, double>>& keys,
                                                    const std::vector<KeyAnchor>& anchors, const BakedPath& path);
std::vector<std::pair<double, glm::dvec3>> resolve_keys(const std::vector<std::pair<double, glm::dvec3>>& keys,
                                                        const std::vector<KeyAnchor>& anchors, const BakedPath& path);

/// Where a marker sits on `path`: its knot's cumulative distance, ratio * L (clamped to [0, L]), or
/// its distance (at most L: the file's tolerance lets it exceed L by 1e-9 L).
double resolve_marker_distance(const RailMarker& marker, const BakedPath& path) noexcept;

/// A change to a path's knots (a point inserted or removed) that knot-anchored keys should follow.
struct KnotEdit {
  enum class Kind { kInserted, kRemoved };
  Kind kind = Kind::kInserted;
  /// kInserted: the new knot's index in the edited path (the knots from it on move up by one).
  /// kRemoved: the removed knot's index in the path before the edit (the knots after it move down).
  std::size_t knot = 0;
  /// kRemoved: remove the keys and markers at the removed knot instead of failing.
  bool drop_keys_at_removed = false;

  static KnotEdit inserted(std::size_t k) noexcept { return KnotEdit{Kind::kInserted, k, false}; }
  static KnotEdit removed(std::size_t k, bool drop = false) noexcept { return KnotEdit{Kind::kRemoved, k, drop}; }
};

/// Renumbers the rail's knot-anchored roll, scale and yfov keys and its knot markers so that each
/// stays on the same knot after `edit`: at or after an inserted knot they move up by one, after a
/// removed knot down by one. A key or marker on a removed knot is an error (kUnsupported at
/// "roll/I", "scale/I", "camera/yfov_keys/I" or "markers/I", the first in that order) unless
/// edit.drop_keys_at_removed, which removes it (its pair, its anchor, or the marker). An anchor
/// list whose size is not its keys' is kBadCount at the list ("roll"). Distance and ratio keys,
/// distance and ratio markers and the rotation keys of `keys` orientation (one per knot: the
/// caller's to edit) are left as they are. On error *rail is unchanged. kMissingField when `rail`
/// is null.
Status remap_knot_anchors(RawRail* rail, const KnotEdit& edit);

}  // namespace pathrail
