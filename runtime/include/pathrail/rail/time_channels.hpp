// Time-keyed channels of a rail (rail file version 2, `channels`): rotation, scale and camera
// yfov/znear/zfar keyed by time, each with its own key times, independent of the path's knots, and
// interpolated as glTF 2.0 animation samplers are (STEP, LINEAR, CUBICSPLINE; Appendix C of the glTF
// specification). A glTF node's channels convert into them without loss, and back.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/core/status.hpp"

namespace pathrail {

/// How a time-keyed channel interpolates between keys: glTF's sampler interpolations.
enum class KeyInterpolation : unsigned char {
  kStep,         ///< holds each key's value until the next key
  kLinear,       ///< linear; for rotations the shortest-arc slerp
  kCubicSpline,  ///< cubic Hermite with in- and out-tangents per key (per second), times the key interval
};

/// "STEP", "LINEAR", "CUBICSPLINE" (the glTF spelling, also the rail file's).
const char* key_interpolation_name(KeyInterpolation interpolation) noexcept;
/// Parses one of those names; false when unknown (then *out is unchanged).
bool parse_key_interpolation(const std::string& name, KeyInterpolation* out) noexcept;

/// One channel: key times (seconds, strictly increasing) and `components` numbers per element in
/// `values`: one element per key for STEP and LINEAR, three (in-tangent, value, out-tangent) for
/// CUBICSPLINE, glTF's layout. An empty channel (no times) is absent.
struct TimeChannel {
  KeyInterpolation interpolation = KeyInterpolation::kLinear;
  std::vector<double> times;
  std::vector<double> values;

  bool empty() const noexcept { return times.empty(); }
  /// Elements per key: 3 for CUBICSPLINE, else 1.
  std::size_t elements_per_key() const noexcept { return interpolation == KeyInterpolation::kCubicSpline ? 3 : 1; }
};

/// Samples keyed data at `time` into out[0 .. components) exactly as a glTF sampler is sampled:
/// clamped before the first key (and at NaN) and after the last; an exact key time gives that key's
/// value as stored; STEP holds; LINEAR interpolates, or for `rotation` (components 4, x y z w) takes
/// the shortest-arc slerp (plain lerp where the keys are within 1e-12 rad); CUBICSPLINE evaluates
/// the Hermite form with tangents times the key interval, normalized for a rotation. A cubic
/// rotation whose interpolant passes through zero (keys q and -q with opposed tangents) has no
/// direction there: it takes the nearer key's value. Needs n >= 1 and values of the layout above;
/// allocation-free.
void sample_keys(const double* times, std::size_t n, const double* values, std::size_t components,
                 KeyInterpolation interpolation, bool rotation, double time, double* out) noexcept;

/// A rail's time-keyed channels; an empty one is absent. Rotation values are x, y, z, w (glTF's
/// order); scale x, y, z; the camera's one number per element (radians, world units).
struct RailChannels {
  TimeChannel rotation, scale, yfov, znear, zfar;

  bool any() const noexcept {
    return !rotation.empty() || !scale.empty() || !yfov.empty() || !znear.empty() || !zfar.empty();
  }
  /// The earliest and latest key time of every present channel (false when none is present).
  bool key_span(double* first, double* last) const noexcept;

  /// Values at channel time `time` (each only meaningful when its channel is present).
  glm::dquat rotation_at(double time) const noexcept;
  glm::dvec3 scale_at(double time) const noexcept;
  double yfov_at(double time) const noexcept;
  double znear_at(double time) const noexcept;
  double zfar_at(double time) const noexcept;

  /// Checks each channel (locations relative to the rail, "channels/rotation/times/3"): times
  /// finite (kNotFinite) and strictly increasing (kNotIncreasing); values one element (three for
  /// CUBICSPLINE) per key (kBadCount at ".../values"), finite; rotation values (not tangents) unit
  /// within 1e-2 (8-bit glTF keys pass) (kOutOfRange); yfov values in (0, pi), znear and zfar values > 0 (kOutOfRange).
  /// Empty channels are not checked.
  Status validate() const;
};

}  // namespace pathrail
