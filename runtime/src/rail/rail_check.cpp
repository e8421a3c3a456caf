// validate_rail_against_path(): the rail rules that need the baked path (rail_check.hpp).
#include "pathrail/rail/rail_check.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pathrail/rail/curves_1d.hpp"
#include "pathrail/rail/key_anchors.hpp"

namespace pathrail {

namespace {

std::string number_text(double value) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

// Distances may exceed the length by this fraction of it (rounding in the author's tool).
constexpr double kLengthTolerance = 1e-9;
// Largest per-component difference between a closed path's first and last rotation (after
// normalizing both, and allowing q == -q).
constexpr double kSeamRotationTolerance = 1e-6;

bool within_length(double d, double length) { return d >= 0.0 && d <= length + kLengthTolerance * length; }

Status distance_out_of_range(std::string location, double d, double length) {
  return Status(ErrorCode::kOutOfRange, std::move(location),
                "distance " + number_text(d) + " is outside the path's length [0, " + number_text(length) + "]");
}

// The distance keys of a list within [0, L] (a knot or ratio key's pair distance is not used).
template <typename V>
Status check_key_distances(const std::vector<std::pair<double, V>>& keys, const std::vector<KeyAnchor>& anchors,
                           const std::string& what, double length) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (anchor_of(anchors, i).kind != KeyAnchor::Kind::kDistance) continue;
    if (!within_length(keys[i].first, length)) {
      return distance_out_of_range(what + "/" + std::to_string(i) + "/0", keys[i].first, length);
    }
  }
  return Status();
}

// The field that places key i: "roll/I/0" (a pair's distance), "roll/I/key" or "roll/I/ratio".
std::string anchor_location(const std::string& what, std::size_t i, const KeyAnchor& anchor) {
  const std::string at = what + "/" + std::to_string(i);
  switch (anchor.kind) {
    case KeyAnchor::Kind::kDistance: break;
    case KeyAnchor::Kind::kKnot: return at + "/key";
    case KeyAnchor::Kind::kRatio: return at + "/ratio";
  }
  return at + "/0";
}

// A list with knot or ratio keys: the distances they resolve to must strictly increase, as a list
// of distance keys must (RawRail::validate checks those without the path).
template <typename V>
Status check_resolved_order(const std::vector<std::pair<double, V>>& keys, const std::vector<KeyAnchor>& anchors,
                            const std::string& what, const BakedPath& path) {
  if (!uses_path_anchors(anchors)) return Status();
  double previous = 0.0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double d = anchor_distance(anchor_of(anchors, i), keys[i].first, path);
    if (i > 0 && !(d > previous)) {
      return Status(ErrorCode::kNotIncreasing, anchor_location(what, i, anchor_of(anchors, i)),
                    "key " + std::to_string(i) + " is placed at distance " + number_text(d) +
                        ", which does not come after key " + std::to_string(i - 1) + " (at " + number_text(previous) +
                        ")");
    }
    previous = d;
  }
  return Status();
}

template <typename V>
Status check_key_list(const std::vector<std::pair<double, V>>& keys, const std::vector<KeyAnchor>& anchors,
                      const std::string& what, const BakedPath& path) {
  if (Status s = check_key_distances(keys, anchors, what, path.length()); !s.ok()) return s;
  return check_resolved_order(keys, anchors, what, path);
}

Status knot_out_of_range(std::string location, std::size_t knot, std::size_t knots) {
  return Status(ErrorCode::kOutOfRange, std::move(location),
                "knot " + std::to_string(knot) + " does not exist (the path's knots are 0 .. " +
                    std::to_string(knots - 1) + ")");
}

// Knot keys of a list at knots that exist.
Status check_key_knots(const std::vector<KeyAnchor>& anchors, const std::string& what, std::size_t knots) {
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    const KeyAnchor& a = anchors[i];
    if (a.kind == KeyAnchor::Kind::kKnot && a.knot >= knots) {
      return knot_out_of_range(what + "/" + std::to_string(i) + "/key", a.knot, knots);
    }
  }
  return Status();
}

glm::dquat normalized(const glm::dquat& q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return glm::dquat(q.w / n, q.x / n, q.y / n, q.z / n);
}

double max_component_difference(const glm::dquat& a, const glm::dquat& b, double sign) {
  return std::fmax(std::fmax(std::fabs(a.x - sign * b.x), std::fabs(a.y - sign * b.y)),
                   std::fmax(std::fabs(a.z - sign * b.z), std::fabs(a.w - sign * b.w)));
}

// A closed path is back at point 0 at its last knot: the pose there must be the first one.
Status check_seam_rotation(const std::vector<glm::dquat>& rotations, std::size_t knots) {
  const glm::dquat first = normalized(rotations.front());
  const glm::dquat last = normalized(rotations.back());
  const double diff =
      std::fmin(max_component_difference(first, last, 1.0), max_component_difference(first, last, -1.0));
  if (diff <= kSeamRotationTolerance) return Status();
  return Status(ErrorCode::kOutOfRange, "orientation/rotations/" + std::to_string(knots - 1),
                "on a closed path the last rotation must equal the first (q or -q; differs by " + number_text(diff) +
                    ")");
}

// Every rule, in one order whichever are checked: the shape rules need only the path's kind,
// closure and knot count; the length rules (skipped when `baked` is null: the reader's check)
// need the baked path.
Status validate_rail_rules(const RawRail& rail, PathKind kind, bool closed, std::size_t knots, const BakedPath* baked) {
  const double length = baked ? baked->length() : 0.0;

  if (kind == PathKind::kStep && rail.timing.mode != TimingMode::kKeys) {
    return Status(ErrorCode::kUnsupported, "timing/mode",
                  std::string("a step path takes only `keys` timing, not `") + timing_mode_name(rail.timing.mode) +
                      "`");
  }

  if (rail.timing.mode == TimingMode::kFollow && closed && rail.wrap == WrapMode::kPingPong) {
    // Ping-pong retraces a phase in [0, L]; a dolly on a loop may go round it any number of times.
    return Status(ErrorCode::kUnsupported, "wrap",
                  "a follow rail on a closed path cannot ping-pong (use loop or clamp)");
  }

  // The speeds that follow from the length must be doubles: a duration of 5e-324 s (or a speed of
  // 1e-320 over the path) would give infinite velocities and NaN angular ones.
  if (baked && rail.timing.mode == TimingMode::kDuration && length > 0.0 &&
      !std::isfinite(length / rail.timing.duration * kMaxEaseSlope)) {
    return Status(ErrorCode::kOutOfRange, "timing/duration",
                  "duration " + number_text(rail.timing.duration) + " s is too short for the path's length " +
                      number_text(length) + ": the speed (length / duration, times the ease's slope) overflows a double");
  }
  if (baked && rail.timing.mode == TimingMode::kSpeed && !std::isfinite(length / rail.timing.speed)) {
    return Status(ErrorCode::kOutOfRange, "timing/speed",
                  "speed " + number_text(rail.timing.speed) + " is too small for the path's length " +
                      number_text(length) + ": the duration (length / speed) overflows a double");
  }

  if (baked && rail.timing.mode == TimingMode::kDistanceKeys) {
    const auto& keys = rail.timing.distance_keys;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (!within_length(keys[i].second, length)) {
        return distance_out_of_range("timing/keys/" + std::to_string(i) + "/1", keys[i].second, length);
      }
    }
  }

  if (rail.orientation.mode == OrientationMode::kKeys) {
    const auto& rotations = rail.orientation.rotations;
    if (rotations.size() != knots) {
      return Status(ErrorCode::kBadCount, "orientation/rotations",
                    "expected " + std::to_string(knots) + " rotations (one per knot" +
                        (closed ? std::string(", the last repeating the first") : std::string()) + "), got " +
                        std::to_string(rotations.size()));
    }
    if (closed && knots >= 2) {
      if (Status s = check_seam_rotation(rotations, knots); !s.ok()) return s;
    }
  }

  // Roll, scale and yfov keys: knot keys at knots that exist, then (with the length) the placed
  // keys within [0, L] and in order.
  if (Status s = check_key_knots(rail.roll_anchors, "roll", knots); !s.ok()) return s;
  if (baked) {
    if (Status s = check_key_list(rail.roll, rail.roll_anchors, "roll", *baked); !s.ok()) return s;
  }
  if (Status s = check_key_knots(rail.scale_anchors, "scale", knots); !s.ok()) return s;
  if (baked) {
    if (Status s = check_key_list(rail.scale, rail.scale_anchors, "scale", *baked); !s.ok()) return s;
  }
  if (rail.has_camera) {
    const RailCamera& camera = rail.camera;
    if (Status s = check_key_knots(camera.yfov_anchors, "camera/yfov_keys", knots); !s.ok()) return s;
    if (baked) {
      if (Status s = check_key_list(camera.yfov_keys, camera.yfov_anchors, "camera/yfov_keys", *baked); !s.ok())
        return s;
    }
  }

  // Markers (extension): none where the motion repeats with period 0 (a closed path, or a loop
  // rail, of zero length); at a knot that exists, or at a distance within [0, L].
  for (std::size_t i = 0; i < rail.markers.size(); ++i) {
    const RailMarker& m = rail.markers[i];
    const std::string where = "markers/" + std::to_string(i);
    if (baked && (closed || rail.wrap == WrapMode::kLoop) && !(length > 0.0)) {
      return Status(ErrorCode::kUnsupported, where, "markers on a closed path or loop rail of zero length");
    }
    if (m.key && *m.key >= knots) return knot_out_of_range(where + "/key", *m.key, knots);
    const bool at_distance = !m.key && !m.ratio;
    if (baked && at_distance && !within_length(m.distance, length))
      return distance_out_of_range(where + "/distance", m.distance, length);
  }
  return Status();
}

}  // namespace

Status validate_rail_against_raw_path(const RawRail& rail, const RawPath& path) {
  return validate_rail_rules(rail, path.kind, path.closed, path.knot_count(), nullptr);
}

Status validate_rail_against_path(const RawRail& rail, const BakedPath& path) {
  return validate_rail_rules(rail, path.kind(), path.closed(), path.knots().size(), &path);
}

Status order_follow_rails(const std::vector<RawRail>& rails, std::vector<std::size_t>* order) {
  // Each rail has at most one follow edge, so a depth-first walk along the chain places the
  // targets first; a rail met again while its chain is being walked closes a cycle.
  const std::size_t n = rails.size();
  enum class Mark { kNew, kWalking, kPlaced };
  std::vector<Mark> mark(n, Mark::kNew);
  auto location = [](std::size_t i) { return "/rails/" + std::to_string(i) + "/timing/target_rail"; };
  // The first rail of each name (a linear pass, not a search per follow rail).
  std::unordered_map<std::string, std::size_t> first_named;
  first_named.reserve(n);
  for (std::size_t j = 0; j < n; ++j) first_named.emplace(rails[j].name, j);
  auto target_of = [&](std::size_t i, std::size_t* target) -> Status {
    const std::string& name = rails[i].timing.target_rail;
    if (name.empty()) return Status(ErrorCode::kMissingField, location(i), "follow timing needs `target_rail`");
    const auto found = first_named.find(name);
    if (found == first_named.end())
      return Status(ErrorCode::kUnresolvedName, location(i), "no rail named \"" + name + "\" to follow");
    if (found->second == i)
      return Status(ErrorCode::kUnresolvedName, location(i), "rail \"" + name + "\" cannot follow itself");
    *target = found->second;
    return Status();
  };
  order->clear();
  order->reserve(n);
  std::vector<std::size_t> chain;
  for (std::size_t first = 0; first < n; ++first) {
    chain.clear();
    std::size_t i = first;
    while (mark[i] == Mark::kNew) {
      mark[i] = Mark::kWalking;
      chain.push_back(i);
      if (rails[i].timing.mode != TimingMode::kFollow) break;
      std::size_t target = 0;
      if (Status s = target_of(i, &target); !s.ok()) return s;
      if (mark[target] == Mark::kWalking) {
        return Status(ErrorCode::kUnsupported, location(i),
                      "follow rails form a cycle: \"" + rails[i].name + "\" follows \"" + rails[target].name +
                          "\", which (through its target rails) follows \"" + rails[i].name + "\"");
      }
      i = target;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      mark[*it] = Mark::kPlaced;
      order->push_back(*it);
    }
  }
  return Status();
}

}  // namespace pathrail
