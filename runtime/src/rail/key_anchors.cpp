// Keys placed by knot or ratio: resolving them on a baked path, and renumbering knot anchors when
// a path's knots are edited (key_anchors.hpp).
#include "pathrail/rail/key_anchors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace pathrail {

namespace {

double clamp_to_length(double d, double length) { return std::fmin(std::fmax(d, 0.0), length); }

double knot_distance(const BakedPath& path, std::size_t knot) {
  const std::vector<double>& knots = path.cumulative_lengths();
  return knots[std::min(knot, knots.size() - 1)];
}

template <typename V>
std::vector<std::pair<double, V>> resolved(const std::vector<std::pair<double, V>>& keys,
                                           const std::vector<KeyAnchor>& anchors, const BakedPath& path) {
  std::vector<std::pair<double, V>> out = keys;
  for (std::size_t i = 0; i < out.size() && i < anchors.size(); ++i) {
    out[i].first = anchor_distance(anchors[i], out[i].first, path);
  }
  return out;
}

// The knot `k` becomes after `edit`, or nothing when the edit removes it.
std::optional<std::size_t> remapped_knot(std::size_t k, const KnotEdit& edit) {
  // (A knot past any path, SIZE_MAX, stays where it is rather than wrap to 0: validation refuses it.)
  if (edit.kind == KnotEdit::Kind::kInserted) return k >= edit.knot && k != SIZE_MAX ? k + 1 : k;
  if (k == edit.knot) return std::nullopt;
  return k > edit.knot ? k - 1 : k;
}

Status on_removed_knot(std::string location, std::size_t knot) {
  return Status(ErrorCode::kUnsupported, std::move(location),
                "sits on knot " + std::to_string(knot) +
                    ", which the edit removes (move it first, or ask for the keys on a removed knot to be dropped)");
}

// One key list: knot keys renumbered, keys on a removed knot dropped (when asked) or refused.
template <typename V>
Status remap_keys(std::vector<std::pair<double, V>>* keys, std::vector<KeyAnchor>* anchors, const char* what,
                  const KnotEdit& edit) {
  if (anchors->empty()) return Status();
  if (anchors->size() != keys->size()) {
    return Status(ErrorCode::kBadCount, what,
                  "expected " + std::to_string(keys->size()) + " anchors (one per key), got " +
                      std::to_string(anchors->size()));
  }
  std::vector<std::pair<double, V>> kept_keys;
  std::vector<KeyAnchor> kept_anchors;
  for (std::size_t i = 0; i < keys->size(); ++i) {
    KeyAnchor a = (*anchors)[i];
    if (a.kind == KeyAnchor::Kind::kKnot) {
      const std::optional<std::size_t> k = remapped_knot(a.knot, edit);
      if (!k && !edit.drop_keys_at_removed) return on_removed_knot(std::string(what) + "/" + std::to_string(i), a.knot);
      if (!k) continue;
      a.knot = *k;
    }
    kept_keys.push_back((*keys)[i]);
    kept_anchors.push_back(a);
  }
  *keys = std::move(kept_keys);
  *anchors = std::move(kept_anchors);
  return Status();
}

Status remap_markers(std::vector<RailMarker>* markers, const KnotEdit& edit) {
  std::vector<RailMarker> kept;
  for (std::size_t i = 0; i < markers->size(); ++i) {
    RailMarker m = (*markers)[i];
    if (m.key) {
      const std::optional<std::size_t> k = remapped_knot(*m.key, edit);
      if (!k && !edit.drop_keys_at_removed) return on_removed_knot("markers/" + std::to_string(i), *m.key);
      if (!k) continue;
      m.key = *k;
    }
    kept.push_back(std::move(m));
  }
  *markers = std::move(kept);
  return Status();
}

}  // namespace

double anchor_distance(const KeyAnchor& anchor, double distance, const BakedPath& path) noexcept {
  switch (anchor.kind) {
    case KeyAnchor::Kind::kDistance: break;
    case KeyAnchor::Kind::kKnot: return clamp_to_length(knot_distance(path, anchor.knot), path.length());
    case KeyAnchor::Kind::kRatio: return clamp_to_length(anchor.ratio * path.length(), path.length());
  }
  return distance;
}

std::vector<std::pair<double, double>> resolve_keys(const std::vector<std::pair<double, double>>& keys,
                                                    const std::vector<KeyAnchor>& anchors, const BakedPath& path) {
  return resolved(keys, anchors, path);
}

std::vector<std::pair<double, glm::dvec3>> resolve_keys(const std::vector<std::pair<double, glm::dvec3>>& keys,
                                                        const std::vector<KeyAnchor>& anchors, const BakedPath& path) {
  return resolved(keys, anchors, path);
}

double resolve_marker_distance(const RailMarker& marker, const BakedPath& path) noexcept {
  const double length = path.length();
  if (marker.key) return knot_distance(path, *marker.key);
  if (marker.ratio) return clamp_to_length(*marker.ratio * length, length);
  return std::min(marker.distance, length);
}

Status remap_knot_anchors(RawRail* rail, const KnotEdit& edit) {
  if (!rail) return Status(ErrorCode::kMissingField, "", "no rail given");
  // Edited on a copy, so that an error leaves the rail as it was.
  RawRail edited = *rail;
  if (Status s = remap_keys(&edited.roll, &edited.roll_anchors, "roll", edit); !s.ok()) return s;
  if (Status s = remap_keys(&edited.scale, &edited.scale_anchors, "scale", edit); !s.ok()) return s;
  RailCamera& camera = edited.camera;
  if (Status s = remap_keys(&camera.yfov_keys, &camera.yfov_anchors, "camera/yfov_keys", edit); !s.ok()) return s;
  if (Status s = remap_markers(&edited.markers, edit); !s.ok()) return s;
  *rail = std::move(edited);
  return Status();
}

}  // namespace pathrail
