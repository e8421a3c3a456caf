// RailProfile: the one way a rail uses a speed profile (rail timing mode `profile`, an extension of
// the rail file, docs/rail-file.md). It picks the profile from the limits the timing gives:
//   max_speed + max_acceleration                       -> trapezoid (speed_profile.hpp)
//   ... + max_jerk                                     -> S-curve, jerk-limited
//   ... + max_lateral_acceleration                     -> curvature-limited over the path
//                                                         (curvature_profile.hpp; acceleration-limited)
// max_jerk together with max_lateral_acceleration is rejected (kUnsupported at "max_jerk"): the
// curvature-limited profile is not jerk-limited. Queries are const, noexcept, allocation-free.
#pragma once

#include "pathrail/path/baked_path.hpp"
#include "pathrail/motion/curvature_profile.hpp"
#include "pathrail/motion/speed_profile.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// The limits of a `profile` timing (the rail builder copies them from RailTiming): speed and
/// acceleration always, and at most one of jerk and lateral acceleration.
struct ProfileLimits {
  double max_speed = 0.0;         ///< World units / s, > 0.
  double max_acceleration = 0.0;  ///< World units / s^2 along the path, > 0.
  bool has_max_jerk = false;
  double max_jerk = 0.0;          ///< World units / s^3, > 0, when has_max_jerk (S-curve).
  bool has_max_lateral_acceleration = false;
  double max_lateral_acceleration = 0.0;  ///< v^2 kappa limit, world units / s^2, when has_... .
};

class RailProfile {
 public:
  enum class Kind { kTrapezoid, kSCurve, kCurvature };

  RailProfile() = default;
  Kind kind() const noexcept { return kind_; }
  /// Seconds from rest at distance 0 to rest at the path's length.
  double duration() const noexcept;
  /// Distance at time t since the motion's start (0 before, the length after; non-decreasing).
  double distance(double t) const noexcept;
  /// d distance / dt at t (>= 0; 0 outside [0, duration()]).
  double speed(double t) const noexcept;

  const TrapezoidProfile& trapezoid() const noexcept { return trapezoid_; }
  const SCurveProfile& scurve() const noexcept { return scurve_; }
  const CurvatureProfile& curvature() const noexcept { return curvature_; }

 private:
  friend Result<RailProfile> make_rail_profile(const ProfileLimits& limits, const BakedPath& path);
  Kind kind_ = Kind::kTrapezoid;
  TrapezoidProfile trapezoid_;
  SCurveProfile scurve_;
  CurvatureProfile curvature_;
};

/// The profile of a `profile` timing over the whole path (length path.length()). Errors name the
/// field relative to the timing ("max_speed", "max_jerk", ...).
Result<RailProfile> make_rail_profile(const ProfileLimits& limits, const BakedPath& path);

}  // namespace pathrail
