// The rail enums (timing, wrap, orientation, rotation interpolation, forward axis), shared by the
// raw rail, the baked rail and the readers, with the names the rail file writes them by. One byte
// each, so a baked rail holds its four modes in four bytes.
#pragma once

#include <cstdint>
#include <string>

namespace pathrail {

/// How rail time maps to distance along the path.
enum class TimingMode : std::uint8_t {
  kKeys,          ///< The path's own time (its `times`, or the global parameter without them).
  kSpeed,         ///< distance = speed * (t - start).
  kDuration,      ///< distance = L * ease((t - start) / duration).
  kDistanceKeys,  ///< [[t, d], ...] interpolated by a monotone cubic (Fritsch-Carlson).
  kProfile,       ///< A speed profile with limits, from rest to rest (extension; rail_profile.hpp).
  kFollow,        ///< Auto-dolly: follows another rail's projection (extension; auto_dolly.hpp).
};

enum class WrapMode : std::uint8_t { kClamp, kLoop, kPingPong };

enum class OrientationMode : std::uint8_t { kRmf, kTangent, kLookAt, kKeys };
/// How rotation keys are interpolated: kSlerp by the segment parameter; kCubic, Shoemake's squad
/// (C1 in the global parameter); kCubicC1, a Hermite spline in the rotation's log space over the
/// arc-length fraction of each segment, C1 in distance along the path (so under every timing).
enum class RotationInterpolation : std::uint8_t { kSlerp, kCubic, kCubicC1 };

/// The local axis of the moving object that points along travel.
enum class ForwardAxis : std::uint8_t { kNegZ, kPosZ, kNegX, kPosX, kNegY, kPosY };

// Rail-file names of the enums: "keys" | "speed" | "duration" | "distance-keys" | "profile" | "follow"; "clamp" | "loop" |
// "ping-pong"; "rmf" | "tangent" | "look-at" | "keys"; "-z" | "+z" | "-x" | "+x" | "-y" | "+y";
// "slerp" | "cubic" | "cubic-c1". Each parse_* returns false on an unknown (or differently cased) name and then
// leaves *out unchanged.
const char* timing_mode_name(TimingMode mode) noexcept;
bool parse_timing_mode(const std::string& name, TimingMode* out) noexcept;
const char* wrap_mode_name(WrapMode mode) noexcept;
bool parse_wrap_mode(const std::string& name, WrapMode* out) noexcept;
const char* orientation_mode_name(OrientationMode mode) noexcept;
bool parse_orientation_mode(const std::string& name, OrientationMode* out) noexcept;
const char* forward_axis_name(ForwardAxis axis) noexcept;
bool parse_forward_axis(const std::string& name, ForwardAxis* out) noexcept;
const char* rotation_interpolation_name(RotationInterpolation interpolation) noexcept;
bool parse_rotation_interpolation(const std::string& name, RotationInterpolation* out) noexcept;

}  // namespace pathrail
