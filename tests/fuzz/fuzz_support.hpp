// Shared pieces of the libFuzzer targets: a property check that aborts with a message, a byte
// reader that turns fuzz input into kinds, counts and (often hostile) doubles, and the decoding of
// a RawPath from those bytes. Plain C++17 so the targets also build with g++ for the regression
// replay (tests/regress/replay_main.cpp), without libFuzzer's FuzzedDataProvider.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "pathrail/path/raw_path.hpp"

namespace fuzz {

[[noreturn]] inline void property_failed(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fuzz property violated: %s\n", file, line, what);
  std::abort();
}

/// With PATHRAIL_FUZZ_VERBOSE set, prints how far an input got ("built", "exported", ...), to check
/// that seeds reach the deep checks; silent otherwise (the fuzzing loop must stay fast).
inline void note(const char* stage) {
  static const bool verbose = std::getenv("PATHRAIL_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "  reached: %s\n", stage);
}

}  // namespace fuzz

// A property of the code under test: on violation, print it and abort (libFuzzer and the replay
// driver both report an abort as a failure and keep the input).
#define FUZZ_CHECK(cond)                                               \
  do {                                                                 \
    if (!(cond)) ::fuzz::property_failed(#cond, __FILE__, __LINE__);   \
  } while (0)

namespace fuzz {

/// Reads fuzz bytes front to back; past the end every read gives zeros, so any input decodes.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}

  bool empty() const noexcept { return n_ == 0; }
  std::uint8_t u8() noexcept {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  bool flag() noexcept { return (u8() & 1u) != 0; }
  /// A value in [0, k) for k <= 256 (0 when k == 0).
  unsigned below(unsigned k) noexcept { return k == 0 ? 0u : u8() % k; }
  std::uint16_t u16() noexcept {
    const unsigned lo = u8();  // separate statements: operand order is unspecified (gcc != clang)
    const unsigned hi = u8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  /// Eight raw bytes as a double (any bit pattern: NaN payloads, denormals, huge values).
  double raw_double() noexcept {
    std::uint8_t b[8];
    for (std::uint8_t& x : b) x = u8();
    double d;
    std::memcpy(&d, b, sizeof d);
    return d;
  }
  /// A moderate coordinate: a signed 16-bit value / 256, in [-128, 128).
  double moderate() noexcept { return static_cast<std::int16_t>(u16()) / 256.0; }
  /// A hostile double: one selector byte picks NaN, +-infinity, a denormal, +-1e300, DBL_MAX,
  /// +-0, raw bits, or (most often, so that valid inputs stay common) a moderate value.
  double wild() noexcept {
    switch (u8() % 16) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -std::numeric_limits<double>::infinity();
      case 3: return std::numeric_limits<double>::denorm_min() * (1 + u8());
      case 4: return 1e300;
      case 5: return -1e300;
      case 6: return DBL_MAX;
      case 7: return -0.0;
      case 8: return raw_double();
      case 9: return 1e-300;
      default: return moderate();
    }
  }
  /// A strictly positive time step in (0, 16] (1/16 resolution), or, rarely, a wild value.
  double time_step(bool allow_wild) noexcept {
    const std::uint8_t sel = u8();
    if (allow_wild && sel >= 250) return wild();
    return (sel % 250 + 1) / 16.0;
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

inline bool finite(const glm::dvec3& v) noexcept { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool finite(const glm::dquat& q) noexcept {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
inline double norm(const glm::dquat& q) noexcept { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
inline bool unit(const glm::dquat& q, double tolerance = 1e-9) noexcept {
  return finite(q) && std::fabs(norm(q) - 1.0) <= tolerance;
}

/// Decodes a RawPath: a header byte (kind, closed, end mode), a layout byte (which optional fields
/// follow), a point count (0..21, so at most 63 coordinates), the points, the tangents a hermite
/// layout asks for, times (steps from a wild start) and alpha/tension. `hostile` makes every
/// number wild(); otherwise coordinates are moderate and times valid, so that most inputs build.
inline pathrail::RawPath decode_path(Bytes& in, bool hostile) {
  pathrail::RawPath raw;
  raw.name = "fuzz";
  const std::uint8_t head = in.u8();
  raw.kind = static_cast<pathrail::PathKind>(head % 6);
  raw.closed = (head & 0x08u) != 0;
  raw.ends = (head & 0x10u) != 0 ? pathrail::EndMode::kClamp : pathrail::EndMode::kReflect;
  raw.dimensions = (head & 0x20u) != 0 ? 2 : 3;
  const std::uint8_t layout = in.u8();
  const unsigned count = in.below(22);
  const auto number = [&] { return hostile ? in.wild() : in.moderate(); };
  const auto point = [&] {
    const double x = number(), y = number();
    return glm::dvec3(x, y, raw.dimensions == 2 ? 0.0 : number());
  };
  for (unsigned i = 0; i < count; ++i) raw.points.push_back(point());
  if (raw.kind == pathrail::PathKind::kHermite) {
    if ((layout & 0x01u) != 0) {
      for (unsigned i = 0; i < count; ++i) raw.tangents.push_back(point());
    } else if ((layout & 0x02u) != 0) {
      for (unsigned i = 0; i < count; ++i) raw.in_tangents.push_back(point());
      for (unsigned i = 0; i < count; ++i) raw.out_tangents.push_back(point());
    }
  }
  if ((layout & 0x04u) != 0) {
    // One time per knot (the count validate() wants); an odd layout bit adds or drops one.
    std::size_t knots = raw.knot_count();
    if ((layout & 0x40u) != 0) knots = (layout & 0x80u) != 0 ? knots + 1 : (knots > 0 ? knots - 1 : 0);
    double t = hostile ? in.wild() : in.moderate();
    for (std::size_t k = 0; k < knots; ++k) {
      raw.times.push_back(t);
      t += in.time_step(hostile);
    }
  }
  if ((layout & 0x08u) != 0) {
    raw.alpha = hostile ? in.wild() : in.below(5) / 4.0;
    raw.alpha_given = true;
  }
  if ((layout & 0x10u) != 0) raw.tension = hostile ? in.wild() : in.moderate() / 64.0;
  return raw;
}

}  // namespace fuzz
