#include "pathrail/motion/speed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace pathrail {

Result<TrapezoidProfile> make_trapezoid(double length, double max_speed, double max_acceleration) {
  if (!std::isfinite(length)) return Status(ErrorCode::kNotFinite, "length", "length is not finite");
  if (!std::isfinite(max_speed)) return Status(ErrorCode::kNotFinite, "max_speed", "max speed is not finite");
  if (!std::isfinite(max_acceleration)) {
    return Status(ErrorCode::kNotFinite, "max_acceleration", "max acceleration is not finite");
  }
  if (length < 0.0) return Status(ErrorCode::kOutOfRange, "length", "length must be >= 0");
  if (!(max_speed > 0.0)) return Status(ErrorCode::kOutOfRange, "max_speed", "max speed must be > 0");
  if (!(max_acceleration > 0.0)) {
    return Status(ErrorCode::kOutOfRange, "max_acceleration", "max acceleration must be > 0");
  }
  TrapezoidProfile p;
  p.length_ = length;
  p.accel_ = max_acceleration;
  const double full_ramp = max_speed * max_speed / (2.0 * max_acceleration);
  if (2.0 * full_ramp <= length) {  // trapezoid: ramp, cruise, ramp
    p.peak_ = max_speed;
    p.ramp_ = max_speed / max_acceleration;
    p.duration_ = 2.0 * p.ramp_ + (length - 2.0 * full_ramp) / max_speed;
  } else {  // triangle: never reaches max_speed
    p.peak_ = std::min(std::sqrt(max_acceleration * length), max_speed);
    p.ramp_ = p.peak_ / max_acceleration;
    p.duration_ = 2.0 * p.ramp_;
  }
  return p;
}

double TrapezoidProfile::distance(double t) const noexcept {
  if (!(t > 0.0)) return 0.0;
  if (t >= duration_) return length_;
  const double a = accel_;
  // Each phase is clamped to the range the next one starts from, so rounding never makes the
  // distance go back at a phase boundary.
  const double d1 = std::min(0.5 * a * ramp_ * ramp_, 0.5 * length_);
  const double d3 = std::max(length_ - d1, d1);
  if (t <= ramp_) return std::min(0.5 * a * t * t, d1);
  const double brake_start = duration_ - ramp_;
  if (t < brake_start) return std::min(std::max(d1 + peak_ * (t - ramp_), d1), d3);
  const double tau = std::min(duration_ - t, ramp_);
  return std::min(std::max(length_ - 0.5 * a * tau * tau, d3), length_);
}

double TrapezoidProfile::speed(double t) const noexcept {
  if (!(t > 0.0) || t >= duration_) return 0.0;
  if (t <= ramp_) return std::min(accel_ * t, peak_);
  if (t < duration_ - ramp_) return peak_;
  return std::clamp(accel_ * (duration_ - t), 0.0, peak_);
}

double TrapezoidProfile::acceleration(double t) const noexcept {
  if (!(t > 0.0) || t >= duration_) return 0.0;
  if (t < ramp_) return accel_;
  if (t < duration_ - ramp_) return 0.0;
  return -accel_;
}

}  // namespace pathrail
