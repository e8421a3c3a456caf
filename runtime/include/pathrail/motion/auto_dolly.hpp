// Auto-dolly : a camera whose distance along its rail follows a moving target's
// projection onto the rail, with critically damped smoothing along the rail.
//
// Each update, a PathTracker projects the target onto the path (windowed, with hysteresis), which
// gives the goal distance g. The dolly's distance x then obeys the critically damped spring
//   x'' = -w^2 (x - g) - 2 w x',   w = 2 / smoothing_time,
// advanced by its exact solution for a goal held over the step: with e = x - g and v = x',
//   e(t) = (e0 + (v0 + w e0) t) e^{-w t},   v(t) = (v0 - w (v0 + w e0) t) e^{-w t},
// so an update is stable for any dt >= 0, and one update of dt equals n updates of dt/n (to
// round-off) while the goal stays put. From rest (or whenever |v| <= w |x - g| with v toward the
// goal, which the spring keeps) it never overshoots a fixed goal. On a closed path the error to the
// goal is wrapped into (-L/2, L/2] (goal minus position; exactly half a lap goes forward), so the
// dolly takes the short way round, and the dolly keeps an unwrapped distance that counts laps.
//
// max_speed (world units / s along the rail) caps the step: the displacement of one update is
// clamped to max_speed * dt and the velocity to +-max_speed. This keeps |v| <= w |x - g|, so the
// cap never causes overshoot; while it binds, the motion depends on the step size (it is a rate
// limiter, not part of the exact solution).
//
// Updates are noexcept and allocation-free. One AutoDolly per camera; not thread-safe itself (the
// path is only read). The path must outlive the dolly and must not be moved while it is used.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/motion/nearest_point.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// Options of an auto-dolly (checked by make_auto_dolly() and bake_follow_track()).
struct AutoDollyOptions {
  /// Seconds (finite, >= 0): the spring's time scale, omega = 2 / smoothing_time; after one
  /// smoothing_time a step from rest has covered 1 - 3 e^-2 = 59% of the way, after 3 of them 98%.
  /// 0 = no smoothing: the dolly snaps to the goal (still capped by max_speed).
  double smoothing_time = 0.25;
  /// World units per second along the rail (> 0, may be +infinity: no cap).
  double max_speed = std::numeric_limits<double>::infinity();
  /// Options of the PathTracker that projects the target (window, hysteresis, ambiguity). Checked:
  /// window, jump_margin and ambiguity_tolerance finite and >= 0 (0 picks the tracker's default),
  /// jump_frames >= 1, project.u_tolerance finite and > 0, project.max_iterations >= 1.
  TrackerOptions tracker;
};

/// Checks `options`: the first failure names the option ("smoothing_time", "max_speed",
/// "tracker/window", ...), kNotFinite or kOutOfRange.
Status validate_auto_dolly_options(const AutoDollyOptions& options);

/// A camera distance that follows a target along a path. Build with make_auto_dolly().
class AutoDolly {
 public:
  /// Snaps to the target's projection (a global search; the tracker forgets its past), velocity 0.
  /// A non-finite target keeps the current distance (0 on a new dolly), sets the velocity to 0 and
  /// leaves the dolly without a goal, so the next finite target snaps again.
  void reset(const glm::dvec3& target) noexcept;

  /// Tracks `target` and moves the smoothed distance toward its projection over `dt` seconds (see
  /// the file comment), the short way round a closed loop. Returns distance(): in [0, L] on an
  /// open path (the distance is clamped to the ends, and a velocity pushing past an end is zeroed),
  /// in [0, L) on a closed one. Special cases, none of which produce NaN:
  ///  - the first finite target after make_auto_dolly() or a non-finite reset() snaps, like reset();
  ///  - dt = 0, negative or NaN moves nothing (the tracker still follows a finite target, so the goal
  ///    may change); dt = +infinity (or omega * dt > 700) lands on the goal with velocity 0;
  ///  - a non-finite target is ignored: the tracker is not updated and the dolly keeps moving toward
  ///    its last goal;
  ///  - a path of length 0 (a step path) keeps distance 0.
  double update(const glm::dvec3& target, double dt) noexcept;

  /// Distance along the path: [0, L] on an open path, [0, L) (floor-modulo L) on a closed one.
  double distance() const noexcept;
  /// Continuous across laps of a closed path (starts at the first goal, in [0, L); counts up by L
  /// per forward lap, down going backward): what markers.crossed() wants. Equals distance() on an
  /// open path.
  double unwrapped_distance() const noexcept { return position_; }
  /// d(unwrapped distance)/dt, world units / s (signed: negative toward the start).
  double velocity() const noexcept { return velocity_; }
  /// The tracker's answer: several parts of the path were about equally close to the last target.
  bool ambiguous() const noexcept { return ambiguous_; }
  /// True when the last tracker update jumped to another part of the path (or was the first).
  bool jumped() const noexcept { return jumped_; }
  /// The goal: the last tracked projection's distance along the path, in [0, L].
  double goal() const noexcept { return goal_; }
  /// False until a finite target has been seen (after make_auto_dolly() or a non-finite reset()).
  bool has_goal() const noexcept { return has_goal_; }
  /// The spring's rate, 2 / smoothing_time (+infinity when smoothing_time is 0).
  double omega() const noexcept { return omega_; }
  const AutoDollyOptions& options() const noexcept { return options_; }
  const BakedPath& path() const noexcept { return *path_; }

 private:
  friend Result<AutoDolly> make_auto_dolly(const BakedPath& path, const AutoDollyOptions& options);
  AutoDolly(const BakedPath& path, const AutoDollyOptions& options) noexcept;
  bool track(const glm::dvec3& target) noexcept;  // updates goal_; false for a non-finite target
  void advance(double dt) noexcept;                // moves position_/velocity_ toward goal_

  const BakedPath* path_;
  AutoDollyOptions options_;
  PathTracker tracker_;
  double omega_ = 0.0;
  double position_ = 0.0;  // unwrapped distance
  double velocity_ = 0.0;
  double goal_ = 0.0;
  bool has_goal_ = false;
  bool ambiguous_ = false;
  bool jumped_ = false;
};

/// An auto-dolly on `path` (not empty; it must outlive the dolly) with validated `options`
/// (validate_auto_dolly_options()). The dolly starts at distance 0 without a goal.
Result<AutoDolly> make_auto_dolly(const BakedPath& path, const AutoDollyOptions& options = {});

/// Time -> unwrapped dolly distance, baked by simulating an AutoDolly at a fixed rate: the exact
/// simulated state at each sample, a C1 cubic Hermite (with the simulated velocities) between them.
/// Queries are const, noexcept, allocation-free and thread-safe. Build with bake_follow_track().
class FollowTrack {
 public:
  FollowTrack() = default;

  /// First sample time (seconds) and the time covered after it.
  double start() const noexcept { return start_; }
  double duration() const noexcept { return duration_; }
  /// The simulation rate (samples per second) and the number of samples (>= 1).
  double rate_hz() const noexcept { return rate_hz_; }
  std::size_t sample_count() const noexcept { return times_.size(); }
  /// Sample k's time, unwrapped distance and velocity (k < sample_count()).
  double sample_time(std::size_t k) const noexcept;
  double sample_distance(std::size_t k) const noexcept;
  double sample_velocity(std::size_t k) const noexcept;
  /// The path the track was baked on: its length and whether it is closed.
  double path_length() const noexcept { return length_; }
  bool closed() const noexcept { return closed_; }

  /// Unwrapped distance at time t: the samples exactly at their times, C1 Hermite between (linear
  /// when smoothing_time was 0: the snapped velocities are step averages, and a Hermite through
  /// them would overshoot each jump of the goal), held (clamped) before start() and after
  /// start() + duration(); NaN gives the first sample.
  double distance(double t) const noexcept;
  /// distance(t) folded onto the path: floor-modulo the length when closed (in [0, L)).
  double path_distance(double t) const noexcept;
  /// d distance / dt at t (signed, world units / s): the simulated velocity at the samples, the
  /// Hermite's derivative between (the step's slope when linear), 0 outside
  /// [start(), start() + duration()] and for NaN.
  double speed(double t) const noexcept;

 private:
  friend Result<FollowTrack> bake_follow_track(const BakedPath&, const std::function<glm::dvec3(double)>&, double,
                                               double, double, const AutoDollyOptions&);
  std::size_t interval(double t) const noexcept;  // k with times_[k] <= t <= times_[k + 1]
  double start_ = 0.0;
  double duration_ = 0.0;
  double rate_hz_ = 1.0;
  double length_ = 0.0;
  bool closed_ = false;
  bool linear_ = false;  // smoothing_time 0: interpolate linearly between samples
  std::vector<double> times_{0.0};
  std::vector<double> distances_{0.0};
  std::vector<double> velocities_{0.0};
};

/// The most samples a FollowTrack may hold (24 bytes each, so 24 MiB): 2^20 = 1,048,576, i.e.
/// rate_hz * duration <= 1,048,574 (about 4.8 hours at 60 Hz).
constexpr std::size_t kMaxFollowTrackSamples = std::size_t{1} << 20;

/// Simulates an AutoDolly on `path` following `target(t)` from `start` for `duration` seconds at
/// `rate_hz`: reset(target(start)) at sample 0, then update(target(t_k), t_k - t_{k-1}) with
/// t_k = start + k / rate_hz (dt = 1 / rate_hz), and a last, shorter step to start + duration
/// (dt = duration - n / rate_hz after n whole steps) when the duration is not a whole number of
/// steps (within 1e-9 of a step, it is). So stepping an
/// AutoDolly the same way gives the samples exactly. Fails, naming the argument, when start or
/// duration is not finite or duration < 0 ("start", "duration"), rate_hz is not finite or <= 0
/// ("rate_hz"), the sample count would pass kMaxFollowTrackSamples (kLimitExceeded, "rate_hz"),
/// start is so large that sample times do not increase ("start"), `target` is empty ("target"), returns a non-finite point (kNotFinite, "target", naming the time),
/// the path is empty ("path"), or the options are bad (as validate_auto_dolly_options()).
Result<FollowTrack> bake_follow_track(const BakedPath& path, const std::function<glm::dvec3(double)>& target,
                                      double start, double duration, double rate_hz,
                                      const AutoDollyOptions& options = {});

}  // namespace pathrail
