// RailProfile: dispatch from the limits of a `profile` rail timing to the trapezoid, S-curve or curvature profile.
#include "pathrail/motion/rail_profile.hpp"

#include <utility>

namespace pathrail {

Result<RailProfile> make_rail_profile(const ProfileLimits& limits, const BakedPath& path) {
  RailProfile p;
  const double length = path.kind() == PathKind::kStep ? 0.0 : path.length();
  if (limits.has_max_jerk && limits.has_max_lateral_acceleration) {
    return Status(ErrorCode::kUnsupported, "max_jerk",
                  "max_jerk cannot be combined with max_lateral_acceleration (the curvature-limited profile is "
                  "acceleration-limited)");
  }
  if (limits.has_max_lateral_acceleration) {
    Result<CurvatureProfile> c =
        make_curvature_profile(path, limits.max_speed, limits.max_acceleration, limits.max_lateral_acceleration);
    if (!c) return c.status();
    p.kind_ = RailProfile::Kind::kCurvature;
    p.curvature_ = std::move(c).value();
  } else if (limits.has_max_jerk) {
    Result<SCurveProfile> s = make_scurve(length, limits.max_speed, limits.max_acceleration, limits.max_jerk);
    if (!s) return s.status();
    p.kind_ = RailProfile::Kind::kSCurve;
    p.scurve_ = s.value();
  } else {
    Result<TrapezoidProfile> t = make_trapezoid(length, limits.max_speed, limits.max_acceleration);
    if (!t) return t.status();
    p.kind_ = RailProfile::Kind::kTrapezoid;
    p.trapezoid_ = t.value();
  }
  return p;
}

double RailProfile::duration() const noexcept {
  switch (kind_) {
    case Kind::kTrapezoid: return trapezoid_.duration();
    case Kind::kSCurve: return scurve_.duration();
    case Kind::kCurvature: return curvature_.duration();
  }
  return 0.0;
}

double RailProfile::distance(double t) const noexcept {
  switch (kind_) {
    case Kind::kTrapezoid: return trapezoid_.distance(t);
    case Kind::kSCurve: return scurve_.distance(t);
    case Kind::kCurvature: return curvature_.distance(t);
  }
  return 0.0;
}

double RailProfile::speed(double t) const noexcept {
  switch (kind_) {
    case Kind::kTrapezoid: return trapezoid_.speed(t);
    case Kind::kSCurve: return scurve_.speed(t);
    case Kind::kCurvature: return curvature_.speed(t);
  }
  return 0.0;
}

}  // namespace pathrail
