// The jerk-limited (S-curve) speed profile: closed-form phase times, and evaluation of the speed-up
// ramp whose time mirror is the braking ramp.
#include <algorithm>
#include <cmath>

#include "pathrail/motion/speed_profile.hpp"

namespace pathrail {

namespace {

// Ramp from rest to speed v with jerk j and acceleration limit a: the jerk phase time and the whole
// ramp time. Below v = a^2 / j the acceleration never reaches a (two jerk phases only).
void ramp_times(double v, double a, double j, double* jerk_time, double* ramp_time) {
  if (v * j <= a * a) {
    *jerk_time = std::sqrt(v / j);
    *ramp_time = 2.0 * *jerk_time;
  } else {
    *jerk_time = a / j;
    *ramp_time = *jerk_time + v / a;
  }
}

}  // namespace

Result<SCurveProfile> make_scurve(double length, double max_speed, double max_acceleration, double max_jerk) {
  // The same argument checks as the trapezoid, then the jerk.
  if (Result<TrapezoidProfile> t = make_trapezoid(length, max_speed, max_acceleration); !t) return t.status();
  if (!std::isfinite(max_jerk)) return Status(ErrorCode::kNotFinite, "max_jerk", "max jerk is not finite");
  if (!(max_jerk > 0.0)) return Status(ErrorCode::kOutOfRange, "max_jerk", "max jerk must be > 0");
  SCurveProfile p;
  p.length_ = length;
  p.jerk_ = max_jerk;
  if (length == 0.0) return p;
  const double a = max_acceleration, j = max_jerk;
  // A symmetric ramp from rest to v covers v * ramp_time / 2 (its mean speed is v / 2).
  double tj = 0.0, ta = 0.0;
  ramp_times(max_speed, a, j, &tj, &ta);
  double v = max_speed;
  if (v * ta <= length) {
    p.cruise_time_ = (length - v * ta) / v;
    p.ramp_length_ = 0.5 * v * ta;
  } else {
    // No cruise: the peak speed v solves v * ramp_time(v) = length. Without reaching a:
    // 2 v^(3/2) / sqrt(j) = L, so v = (L^2 j / 4)^(1/3); reaching a: v^2 / a + v a / j = L, whose
    // positive root is written without cancellation.
    v = std::cbrt(0.25 * j * length * length);
    if (v * j > a * a) {
      const double r = a / j;
      v = 2.0 * length / (r + std::sqrt(r * r + 4.0 * length / a));
    }
    v = std::min(v, max_speed);
    ramp_times(v, a, j, &tj, &ta);
    p.ramp_length_ = 0.5 * length;
  }
  p.peak_speed_ = v;
  p.jerk_time_ = tj;
  p.ramp_time_ = ta;
  p.peak_accel_ = std::min(j * tj, a);
  p.ramp_length_ = std::min(p.ramp_length_, 0.5 * length);
  p.duration_ = 2.0 * ta + p.cruise_time_;
  // A length > 0 must be travelled at some speed: a zero peak means the limits underflowed.
  if (length > 0.0 && !(p.peak_speed_ > 0.0)) {
    return Status(ErrorCode::kOutOfRange, "max_acceleration", "the limits are too small to travel the length");
  }
  if (!std::isfinite(p.duration_) || !std::isfinite(p.peak_speed_)) {
    return Status(ErrorCode::kOutOfRange, "length", "the profile's duration overflows");
  }
  return p;
}

double SCurveProfile::ramp_distance(double t) const noexcept {
  const double j = jerk_, tj = jerk_time_, ta = ramp_time_, ap = peak_accel_, v = peak_speed_;
  const double end = ramp_length_;
  // The phase boundaries, clamped in order so that rounding never makes the distance go back.
  const double b1 = std::min(j * tj * tj * tj / 6.0, end);
  const double b2 = std::clamp(end - v * tj + j * tj * tj * tj / 6.0, b1, end);
  if (t <= tj) return std::clamp(j * t * t * t / 6.0, 0.0, b1);
  if (t <= ta - tj) {
    const double tau = t - tj;
    return std::clamp(b1 + 0.5 * j * tj * tj * tau + 0.5 * ap * tau * tau, b1, b2);
  }
  const double r = std::max(ta - t, 0.0);  // time left to the peak speed
  return std::clamp(end - v * r + j * r * r * r / 6.0, b2, end);
}

double SCurveProfile::ramp_speed(double t) const noexcept {
  const double j = jerk_, tj = jerk_time_, ta = ramp_time_, v = peak_speed_;
  if (t <= tj) return std::min(0.5 * j * t * t, v);
  if (t <= ta - tj) return std::min(0.5 * j * tj * tj + peak_accel_ * (t - tj), v);
  const double r = std::max(ta - t, 0.0);
  return std::clamp(v - 0.5 * j * r * r, 0.0, v);
}

double SCurveProfile::ramp_acceleration(double t) const noexcept {
  if (t <= jerk_time_) return std::min(jerk_ * t, peak_accel_);
  if (t <= ramp_time_ - jerk_time_) return peak_accel_;
  return std::clamp(jerk_ * (ramp_time_ - t), 0.0, peak_accel_);
}

double SCurveProfile::distance(double t) const noexcept {
  if (!(t > 0.0)) return 0.0;
  if (t >= duration_) return length_;
  const double end_ramp = ramp_length_, brake_from = length_ - ramp_length_;
  if (t <= ramp_time_) return ramp_distance(t);
  if (t < ramp_time_ + cruise_time_) return std::clamp(end_ramp + peak_speed_ * (t - ramp_time_), end_ramp, brake_from);
  return std::clamp(length_ - ramp_distance(duration_ - t), brake_from, length_);
}

double SCurveProfile::speed(double t) const noexcept {
  if (!(t > 0.0) || t >= duration_) return 0.0;
  if (t <= ramp_time_) return ramp_speed(t);
  if (t < ramp_time_ + cruise_time_) return peak_speed_;
  return ramp_speed(duration_ - t);
}

double SCurveProfile::acceleration(double t) const noexcept {
  if (!(t > 0.0) || t >= duration_) return 0.0;
  if (t <= ramp_time_) return ramp_acceleration(t);
  if (t < ramp_time_ + cruise_time_) return 0.0;
  return -ramp_acceleration(duration_ - t);
}

double SCurveProfile::jerk(double t) const noexcept {
  if (!(t > 0.0) || t >= duration_) return 0.0;
  const double tj = jerk_time_, ta = ramp_time_;
  // Speed-up: +j, 0, -j. Braking is s(t) = L - r(T - t), so its jerk is r'''(T - t): the same
  // sequence read backwards in time (-j, 0, +j).
  const double local = t <= ta ? t : (t >= ta + cruise_time_ ? duration_ - t : -1.0);
  if (local < 0.0) return 0.0;
  if (local < tj) return jerk_;
  if (local < ta - tj) return 0.0;
  return -jerk_;
}

}  // namespace pathrail
