// What only some rails have, which a BakedRail holds behind one pointer (baked_rail.hpp) so that a
// plain rail (rmf orientation, speed or keys timing, no keys, no camera, no markers) is its 128-B
// core and nothing else: the orientation's up and target, the camera, the timing's ease, distance
// keys and whole-path curves (a `profile`
// timing's speed profile, a `follow` timing's auto-dolly track, built through the motion area),
// the rotation keys, the key curves, the markers and the time-keyed channels.
// Built by the rail builder, read by the rail's sampling. Private to the runtime.
#pragma once

#include <memory>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/motion/auto_dolly.hpp"
#include "pathrail/motion/rail_profile.hpp"
#include "pathrail/rail/curves_1d.hpp"
#include "pathrail/rail/markers.hpp"
#include "pathrail/rail/raw_rail.hpp"
#include "pathrail/rail/time_channels.hpp"

namespace pathrail::detail {

// The timing's data: an ease (kDuration), distance keys (kDistanceKeys), the whole-path curves
// (kProfile, kFollow; null for the others).
struct TimingExtras {
  Ease ease;
  MonotoneCubic distance_keys;
  double key_offset = 0.0;  // kDistanceKeys: the first key's time (motion time 0)
  std::unique_ptr<const RailProfile> profile;  // kProfile: motion time -> distance, rest to rest
  std::unique_ptr<const FollowTrack> follow;   // kFollow: rail time -> unwrapped distance along the path
};

// One segment of a cubic-c1 rotation spline: q(f) = q_i exp(h(f) / 2) with h the cubic Hermite
// from 0 to v (the rotation vector of q_i^-1 q_i+1) with end derivatives m0 and m1 (per unit f),
// f = (distance - start) * inv_length the arc-length fraction. inv_length 0: a segment of no
// length, interpolated by slerp in u.
struct RotationC1Segment {
  glm::dvec3 v{0.0}, m0{0.0}, m1{0.0};
  double start = 0.0, inv_length = 0.0;
};

// The rail's own keys: rotation keys, roll, scale and yfov curves, markers.
struct KeyExtras {
  std::vector<glm::dquat> rotations;    // keys orientation: normalized, one hemisphere
  std::vector<glm::dquat> squad_inner;  // keys orientation, cubic: Shoemake's inner quadrangle points
  std::vector<RotationC1Segment> c1;    // keys orientation, cubic-c1: one per segment
  KeyCurve<double> roll;
  KeyCurve<glm::dvec3> scale;
  KeyCurve<double> yfov;
  MarkerSet markers;
  RailChannels channels;        // time-keyed rotation, scale and camera channels
  double channel_clock = 0.0;   // channel time at motion time 0 (the timing's key clock)
};

// The small values (up, target, camera) inline, the timing's data and the keys each behind a
// pointer that is null when the rail has none: a tangent or look-at rail adds about 100 B.
struct RailExtras {
  glm::dvec3 up{0.0, 1.0, 0.0};  // tangent and look-at: the up hint
  glm::dvec3 target{0.0};        // look-at a fixed point
  double yfov_value = 0.8, znear = 0.1, zfar = 1000.0;  // the camera (RailSample's defaults without one)
  std::unique_ptr<TimingExtras> timing_part;
  std::unique_ptr<KeyExtras> key_part;

  // The parts, or empty ones when null (function-local statics, safe whenever they are first read;
  // only a rail without the part pays their guard).
  const TimingExtras& timing() const noexcept { return timing_part ? *timing_part : no_timing(); }
  const KeyExtras& keys() const noexcept { return key_part ? *key_part : no_keys(); }
  static const TimingExtras& no_timing() noexcept;
  static const KeyExtras& no_keys() noexcept;
  // The builder's: the part, made on first use.
  TimingExtras& timing_to_fill() {
    if (!timing_part) timing_part = std::make_unique<TimingExtras>();
    return *timing_part;
  }
  KeyExtras& keys_to_fill() {
    if (!key_part) key_part = std::make_unique<KeyExtras>();
    return *key_part;
  }
};

}  // namespace pathrail::detail
