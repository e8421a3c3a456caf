// Speed profiles: time -> distance along a rail with limits. A trapezoidal profile starts and ends
// at rest, accelerates at a_max up to v_max, cruises, and brakes at a_max to stop exactly at the end
// (a triangle when the path is too short to reach v_max). Monotone, C1 in time (speed continuous),
// speed in [0, v_max] and |acceleration| <= a_max everywhere; it reports the duration it needs.
// Queries are const, noexcept and allocation-free.
#pragma once

#include "pathrail/status.hpp"

namespace pathrail {

/// A trapezoidal (acceleration-limited) speed profile over a length; build with make_trapezoid().
class TrapezoidProfile {
 public:
  /// A profile of length 0 (duration 0).
  TrapezoidProfile() = default;

  /// Total distance in world units (>= 0).
  double length() const noexcept { return length_; }
  /// Time the profile needs, in seconds, from rest at 0 to rest at length().
  double duration() const noexcept { return duration_; }
  /// The top speed actually reached (world units / s): v_max, or less for a triangle.
  double peak_speed() const noexcept { return peak_; }
  /// Seconds spent accelerating (and, equally, braking).
  double ramp_time() const noexcept { return ramp_; }

  /// Distance at time t (seconds since the start): 0 for t <= 0, length() for t >= duration(),
  /// non-decreasing in t, exactly length() at duration(). NaN gives 0.
  double distance(double t) const noexcept;
  /// Speed (world units / s) at t, in [0, peak_speed()]; 0 outside [0, duration()].
  double speed(double t) const noexcept;
  /// Acceleration (world units / s^2) at t: +a_max, 0 or -a_max (0 outside [0, duration()]).
  double acceleration(double t) const noexcept;

 private:
  friend Result<TrapezoidProfile> make_trapezoid(double length, double max_speed, double max_acceleration);
  double length_ = 0.0;
  double accel_ = 1.0;
  double peak_ = 0.0;
  double ramp_ = 0.0;      // time to reach peak_
  double ramp_len_ = 0.0;  // distance covered while ramping (each end)
  double duration_ = 0.0;
};

/// A trapezoidal profile over `length` (world units, finite, >= 0) with top speed `max_speed`
/// (world units / s, finite, > 0) and acceleration/deceleration limit `max_acceleration` (world
/// units / s^2, finite, > 0). Fails with kNotFinite or kOutOfRange naming the argument.
Result<TrapezoidProfile> make_trapezoid(double length, double max_speed, double max_acceleration);

}  // namespace pathrail
