// A curvature-limited speed profile over a baked path: the rail slows in tight bends so that its
// lateral acceleration v^2 * kappa stays within a limit, and speeds up and brakes within an
// acceleration limit, from rest at distance 0 to rest at the path's length.
//
// The speed limit is v_lim(s) = min(v_max, sqrt(a_lat / kappa(s))). It is sampled at distances s_k
// along the path, taken as linear in v_lim^2 between samples, and the profile is the fastest motion
// under it: a forward pass from rest (v_k^2 <= v_{k-1}^2 + 2 a ds) and a backward pass to rest, and
// inside each interval v^2(s) = min(limit, forward ramp, backward ramp), whose kinks (where the
// ramps meet each other or the limit) are added as samples. So v^2 is linear in s between samples:
// constant acceleration, |a| <= a_max, and interval k takes exactly 2 ds / (v_{k-1} + v_k). distance(t)
// is piecewise quadratic: monotone, C0 in speed (C1 in distance). On a straight path it is the
// trapezoid exactly; its accuracy against a brute-force grid on random paths is in docs/tracking.md.
//
// Sampling: each segment starts with `samples_per_segment` samples uniform in u; every sampled
// local maximum of the curvature (the ends included) is located by golden-section search and added;
// then intervals are bisected (in u) until the limit v_lim^2 at their two ends differs by at most a
// factor 1 + `tolerance`, up to `max_samples_per_segment`. Samples closer than 1e-9 of the length
// are merged (keeping the smaller limit), so every interval's time and length resolve in double.
// At a join whose tangent direction turns by more than 1e-6 rad (a corner of a linear path, broken
// Hermite tangents: infinite curvature) the limit is 0: the rail stops there. At a join where the
// curvature jumps, the smaller side's limit applies at the join.
//
// How well the limit holds between samples: inside an interval v^2 <= max(v^2 at its ends), and if
// the curvature has no maximum inside it (the maxima found on the grid are samples), v_lim^2 >= the
// smaller of its one-sided values at the ends; so v^2 kappa <= a_lat * r_k with
// r_k = max(v^2 at the ends) / min(v_lim^2 at the ends) <= 1 + tolerance. lateral_bound() is max_k r_k
// as built; it can exceed 1 + tolerance only in coarse_intervals() (refinement stopped at the cap, or
// at the minimum length next to a cusp). Intervals touching a cusp inside a segment (p' = 0: v_lim = 0,
// the rail stops) are left out of it. What it assumes: a curvature maximum narrower than the
// initial grid spacing that leaves no trace on the grid is not seen. Measured by dense sampling of
// v(t)^2 kappa(s(t)) on 120 random paths (tests/motion/test_speed_profile_curvature.cpp): at most
// 1.0025 a_lat at the default tolerance 0.01.
//
// The profile is acceleration-limited, not jerk-limited: the acceleration jumps between intervals
// (SCurveProfile in speed_profile.hpp limits jerk, without a curvature limit). a_max limits the
// acceleration along the path; a_lat the acceleration across it. Queries are const, noexcept,
// allocation-free and O(log n) in the number of samples.
#pragma once

#include <cstddef>
#include <vector>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

struct CurvatureProfileOptions {
  /// Allowed ratio minus one of the speed limit's square between neighbouring samples, in
  /// [1e-6, 1]. Default 0.01: the lateral acceleration stays within 1% of a_lat between samples.
  double tolerance = 0.01;
  /// Initial samples per segment, uniform in u, in [2, 4096].
  int samples_per_segment = 32;
  /// Cap on the samples per segment after refinement, >= samples_per_segment, <= 1 << 20.
  int max_samples_per_segment = 4096;
};

class CurvatureProfile {
 public:
  /// A profile of length 0 (duration 0).
  CurvatureProfile() = default;

  double length() const noexcept { return distance_.empty() ? 0.0 : distance_.back(); }
  /// Time the profile needs, in seconds, from rest at 0 to rest at length().
  double duration() const noexcept { return time_.empty() ? 0.0 : time_.back(); }
  /// Number of samples (interval ends), >= 1.
  std::size_t sample_count() const noexcept { return distance_.size(); }
  /// The largest ratio r_k of the header: between samples v^2 kappa <= a_lat * lateral_bound().
  double lateral_bound() const noexcept { return lateral_bound_; }
  /// Intervals whose refinement stopped before the tolerance (at the sample cap, or at the minimum
  /// interval length next to a cusp); with none, lateral_bound() <= 1 + tolerance.
  std::size_t coarse_intervals() const noexcept { return coarse_intervals_; }
  /// The highest speed reached (at a sample).
  double peak_speed() const noexcept { return peak_speed_; }

  /// Distance at t: 0 for t <= 0 (and NaN), length() for t >= duration(), non-decreasing.
  double distance(double t) const noexcept;
  /// Speed at t (piecewise linear in t, continuous); 0 outside [0, duration()].
  double speed(double t) const noexcept;
  /// Acceleration at t: constant per interval, |a| <= a_max (up to rounding); 0 outside [0, duration()].
  double acceleration(double t) const noexcept;
  /// The samples: distance, speed and time at each (for inspection and tests).
  const std::vector<double>& sample_distances() const noexcept { return distance_; }
  const std::vector<double>& sample_speeds() const noexcept { return speed_; }
  const std::vector<double>& sample_times() const noexcept { return time_; }

 private:
  friend class CurvatureProfileBuilder;
  std::size_t interval_at(double t) const noexcept;  // k with time_[k] <= t < time_[k + 1]
  std::vector<double> distance_, speed_, time_;
  double lateral_bound_ = 1.0;
  double peak_speed_ = 0.0;
  std::size_t coarse_intervals_ = 0;
};

/// The curvature-limited profile over `path` with `max_speed`, `max_acceleration` and
/// `max_lateral_acceleration` (each finite and > 0; kNotFinite / kOutOfRange naming the argument;
/// bad options: kOutOfRange at "options/..."). A step path (it jumps, it does not travel) and a
/// zero-length path give a profile of duration 0.
Result<CurvatureProfile> make_curvature_profile(const BakedPath& path, double max_speed, double max_acceleration,
                                                double max_lateral_acceleration,
                                                const CurvatureProfileOptions& options = {});

}  // namespace pathrail
