// Names of the rail enums as the rail file writes them.
#include "pathrail/rail/rail_modes.hpp"

#include <string>

namespace pathrail {

const char* timing_mode_name(TimingMode mode) noexcept {
  switch (mode) {
    case TimingMode::kKeys: return "keys";
    case TimingMode::kSpeed: return "speed";
    case TimingMode::kDuration: return "duration";
    case TimingMode::kDistanceKeys: return "distance-keys";
    case TimingMode::kProfile: return "profile";
    case TimingMode::kFollow: return "follow";
  }
  return "keys";
}

bool parse_timing_mode(const std::string& name, TimingMode* out) noexcept {
  for (TimingMode m : {TimingMode::kKeys, TimingMode::kSpeed, TimingMode::kDuration, TimingMode::kDistanceKeys,
                       TimingMode::kProfile, TimingMode::kFollow}) {
    if (name == timing_mode_name(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

const char* wrap_mode_name(WrapMode mode) noexcept {
  switch (mode) {
    case WrapMode::kClamp: return "clamp";
    case WrapMode::kLoop: return "loop";
    case WrapMode::kPingPong: return "ping-pong";
  }
  return "clamp";
}

bool parse_wrap_mode(const std::string& name, WrapMode* out) noexcept {
  for (WrapMode m : {WrapMode::kClamp, WrapMode::kLoop, WrapMode::kPingPong}) {
    if (name == wrap_mode_name(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

const char* orientation_mode_name(OrientationMode mode) noexcept {
  switch (mode) {
    case OrientationMode::kRmf: return "rmf";
    case OrientationMode::kTangent: return "tangent";
    case OrientationMode::kLookAt: return "look-at";
    case OrientationMode::kKeys: return "keys";
  }
  return "rmf";
}

bool parse_orientation_mode(const std::string& name, OrientationMode* out) noexcept {
  for (OrientationMode m :
       {OrientationMode::kRmf, OrientationMode::kTangent, OrientationMode::kLookAt, OrientationMode::kKeys}) {
    if (name == orientation_mode_name(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

const char* forward_axis_name(ForwardAxis axis) noexcept {
  switch (axis) {
    case ForwardAxis::kNegZ: return "-z";
    case ForwardAxis::kPosZ: return "+z";
    case ForwardAxis::kNegX: return "-x";
    case ForwardAxis::kPosX: return "+x";
    case ForwardAxis::kNegY: return "-y";
    case ForwardAxis::kPosY: return "+y";
  }
  return "-z";
}

bool parse_forward_axis(const std::string& name, ForwardAxis* out) noexcept {
  for (ForwardAxis a : {ForwardAxis::kNegZ, ForwardAxis::kPosZ, ForwardAxis::kNegX, ForwardAxis::kPosX,
                        ForwardAxis::kNegY, ForwardAxis::kPosY}) {
    if (name == forward_axis_name(a)) {
      *out = a;
      return true;
    }
  }
  return false;
}

const char* rotation_interpolation_name(RotationInterpolation interpolation) noexcept {
  switch (interpolation) {
    case RotationInterpolation::kSlerp: return "slerp";
    case RotationInterpolation::kCubic: return "cubic";
    case RotationInterpolation::kCubicC1: return "cubic-c1";
  }
  return "slerp";
}

bool parse_rotation_interpolation(const std::string& name, RotationInterpolation* out) noexcept {
  for (RotationInterpolation r :
       {RotationInterpolation::kSlerp, RotationInterpolation::kCubic, RotationInterpolation::kCubicC1}) {
    if (name == rotation_interpolation_name(r)) {
      *out = r;
      return true;
    }
  }
  return false;
}

}  // namespace pathrail
