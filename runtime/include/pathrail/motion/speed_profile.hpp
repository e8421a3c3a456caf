// Speed profiles: time -> distance along a rail with limits. A trapezoidal profile starts and ends
// at rest, accelerates at a_max up to v_max, cruises, and brakes at a_max to stop exactly at the end
// (a triangle when the path is too short to reach v_max). Monotone, C1 in time (speed continuous),
// speed in [0, v_max] and |acceleration| <= a_max everywhere; it reports the duration it needs.
// Queries are const, noexcept and allocation-free. SCurveProfile adds a jerk limit (below);
// curvature_profile.hpp limits the speed in bends; rail_profile.hpp is how rails use them.
#pragma once

#include "pathrail/core/status.hpp"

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
  double duration_ = 0.0;
};

/// A trapezoidal profile over `length` (world units, finite, >= 0) with top speed `max_speed`
/// (world units / s, finite, > 0) and acceleration/deceleration limit `max_acceleration` (world
/// units / s^2, finite, > 0). Fails with kNotFinite or kOutOfRange naming the argument.
Result<TrapezoidProfile> make_trapezoid(double length, double max_speed, double max_acceleration);

/// A jerk-limited ("S-curve") profile over a length, rest to rest, in seven phases: jerk +j, constant
/// acceleration, jerk -j (reaching the peak speed), cruise, then the same mirrored in time. Build
/// with make_scurve(). Where the length is too short the cruise vanishes and the peak speed drops
/// below v_max, and where v_max (or that peak) is below a_max^2 / j_max the constant-acceleration
/// phases vanish and the peak acceleration drops below a_max; every case is solved in closed form
/// (no iteration). Distance is C2 in time (acceleration continuous), the speed is in
/// [0, peak_speed()], |acceleration| <= peak_acceleration() <= a_max and |jerk| <= j_max.
/// Queries are const, noexcept and allocation-free.
class SCurveProfile {
 public:
  /// A profile of length 0 (duration 0).
  SCurveProfile() = default;

  double length() const noexcept { return length_; }
  /// Time the profile needs, in seconds, from rest at 0 to rest at length().
  double duration() const noexcept { return duration_; }
  /// The top speed reached: v_max, or less when the length is too short.
  double peak_speed() const noexcept { return peak_speed_; }
  /// The largest |acceleration| reached: a_max, or less when the ramps are too short to reach it.
  double peak_acceleration() const noexcept { return peak_accel_; }
  /// Seconds of each jerk phase (four of them), of each whole speed ramp (two), and of the cruise.
  double jerk_time() const noexcept { return jerk_time_; }
  double ramp_time() const noexcept { return ramp_time_; }
  double cruise_time() const noexcept { return cruise_time_; }

  /// Distance at t: 0 for t <= 0 (and NaN), length() for t >= duration(), non-decreasing, exactly
  /// length() at duration().
  double distance(double t) const noexcept;
  /// Speed at t in [0, peak_speed()]; 0 outside [0, duration()].
  double speed(double t) const noexcept;
  /// Acceleration at t, continuous, |a| <= peak_acceleration(); 0 outside [0, duration()].
  double acceleration(double t) const noexcept;
  /// Jerk at t: +j_max, 0 or -j_max (0 outside [0, duration()]).
  double jerk(double t) const noexcept;

 private:
  friend Result<SCurveProfile> make_scurve(double, double, double, double);
  // The speed-up ramp from rest, at time t in [0, ramp_time_]; the braking ramp is its mirror in
  // time (distance L - ramp_distance(T - t)), which makes the profile symmetric and exact at T.
  double ramp_distance(double t) const noexcept;
  double ramp_speed(double t) const noexcept;
  double ramp_acceleration(double t) const noexcept;
  double length_ = 0.0;
  double jerk_ = 1.0;
  double peak_speed_ = 0.0;
  double peak_accel_ = 0.0;
  double jerk_time_ = 0.0;    // each jerk phase
  double ramp_time_ = 0.0;    // each whole ramp (two jerk phases plus the constant-acceleration one)
  double ramp_length_ = 0.0;  // distance covered by each ramp (<= length / 2)
  double cruise_time_ = 0.0;
  double duration_ = 0.0;
};

/// A jerk-limited profile over `length` (finite, >= 0) with `max_speed`, `max_acceleration` and
/// `max_jerk` (world units / s^3), each finite and > 0; errors as make_trapezoid ("max_jerk" too),
/// and kOutOfRange at "length" when the duration would overflow.
Result<SCurveProfile> make_scurve(double length, double max_speed, double max_acceleration, double max_jerk);

}  // namespace pathrail
