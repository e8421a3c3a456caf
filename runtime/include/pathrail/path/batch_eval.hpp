// Batch evaluation: a path's segments as power-basis coefficients, p(u) = c0 + u (c1 + u (c2 + u c3)),
// in float or double, for evaluating many parameters per segment at a time (debug lines, trails,
// particle emitters, sampling a path into a vertex buffer).
//
// Horner is 9 multiply-adds per 3D point. The evaluation members are inline on purpose: they are
// compiled with the caller's flags, so a build with -mavx2 -mfma (or -march=native) vectorizes
// evaluate()'s loop over u, segment-major, at a fraction of a nanosecond per point. Only building the
// coefficients is out of line.
//
// Accuracy: the same cubic as BakedPath::position (de Casteljau in double), within a few ulps of the
// coordinates' magnitude in double and about 1e-7 relative in float; unlike BakedPath::position it is
// not bit-exact at u = 0 and u = 1 (c0 + c1 + c2 + c3 rounds), and a step path's segment holds its
// key at u = 1 instead of jumping to the next one. Results depend on the caller's contraction flags
// (-ffp-contract), not only on the inputs.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/bezier.hpp"

#if defined(__GNUC__) || defined(__clang__)
#define PATHRAIL_RESTRICT __restrict__
#else
#define PATHRAIL_RESTRICT
#endif

namespace pathrail {

/// One segment in power basis: c[k][axis] is the coefficient of u^k of that coordinate.
template <typename T>
struct PowerSegment {
  T c[4][3];
};

/// The power-basis form of a path's segments (float or double). Immutable after construction;
/// const access is thread-safe and never allocates.
template <typename T>
class PowerBasisPath {
 public:
  using vec3 = glm::vec<3, T, glm::defaultp>;

  PowerBasisPath() = default;
  /// Coefficients of every segment of `path` (computed in double, then rounded to T).
  explicit PowerBasisPath(const BakedPath& path);
  explicit PowerBasisPath(const std::vector<BezierSegment>& segments);

  std::size_t segment_count() const noexcept { return segments_.size(); }
  const std::vector<PowerSegment<T>>& segments() const noexcept { return segments_; }
  /// Bytes of coefficient storage (48 per segment in float, 96 in double).
  std::size_t memory_bytes() const noexcept { return segments_.size() * sizeof(PowerSegment<T>); }

  /// Position at u of one segment (segment < segment_count(); any u, [0, 1] is the segment).
  vec3 position(std::size_t segment, T u) const noexcept {
    const PowerSegment<T>& s = segments_[segment];
    return vec3(s.c[0][0] + u * (s.c[1][0] + u * (s.c[2][0] + u * s.c[3][0])),
                s.c[0][1] + u * (s.c[1][1] + u * (s.c[2][1] + u * s.c[3][1])),
                s.c[0][2] + u * (s.c[1][2] + u * (s.c[2][2] + u * s.c[3][2])));
  }
  vec3 position(SegmentLocation at) const noexcept { return position(at.segment, static_cast<T>(at.u)); }

  /// Segment-major batch: positions at u[0 .. count) of one segment, written as separate x, y, z
  /// arrays (the layout that vectorizes best). The outputs must not overlap `u` or each other.
  void evaluate(std::size_t segment, const T* PATHRAIL_RESTRICT u, std::size_t count, T* PATHRAIL_RESTRICT x,
                T* PATHRAIL_RESTRICT y, T* PATHRAIL_RESTRICT z) const noexcept {
    const PowerSegment<T>& s = segments_[segment];
    const T x0 = s.c[0][0], x1 = s.c[1][0], x2 = s.c[2][0], x3 = s.c[3][0];
    const T y0 = s.c[0][1], y1 = s.c[1][1], y2 = s.c[2][1], y3 = s.c[3][1];
    const T z0 = s.c[0][2], z1 = s.c[1][2], z2 = s.c[2][2], z3 = s.c[3][2];
    for (std::size_t i = 0; i < count; ++i) {
      const T t = u[i];
      x[i] = x0 + t * (x1 + t * (x2 + t * x3));
      y[i] = y0 + t * (y1 + t * (y2 + t * y3));
      z[i] = z0 + t * (z1 + t * (z2 + t * z3));
    }
  }

  /// The same at evenly spaced parameters u_i = u0 + i du, i in [0, count).
  void evaluate_uniform(std::size_t segment, T u0, T du, std::size_t count, T* PATHRAIL_RESTRICT x,
                        T* PATHRAIL_RESTRICT y, T* PATHRAIL_RESTRICT z) const noexcept {
    const PowerSegment<T>& s = segments_[segment];
    const T x0 = s.c[0][0], x1 = s.c[1][0], x2 = s.c[2][0], x3 = s.c[3][0];
    const T y0 = s.c[0][1], y1 = s.c[1][1], y2 = s.c[2][1], y3 = s.c[3][1];
    const T z0 = s.c[0][2], z1 = s.c[1][2], z2 = s.c[2][2], z3 = s.c[3][2];
    for (std::size_t i = 0; i < count; ++i) {
      const T t = u0 + static_cast<T>(i) * du;
      x[i] = x0 + t * (x1 + t * (x2 + t * x3));
      y[i] = y0 + t * (y1 + t * (y2 + t * y3));
      z[i] = z0 + t * (z1 + t * (z2 + t * z3));
    }
  }

  /// The same with interleaved output (glm vectors); usually slower than the x/y/z form.
  void evaluate(std::size_t segment, const T* PATHRAIL_RESTRICT u, std::size_t count,
                vec3* PATHRAIL_RESTRICT out) const noexcept {
    const PowerSegment<T>& s = segments_[segment];
    const T x0 = s.c[0][0], x1 = s.c[1][0], x2 = s.c[2][0], x3 = s.c[3][0];
    const T y0 = s.c[0][1], y1 = s.c[1][1], y2 = s.c[2][1], y3 = s.c[3][1];
    const T z0 = s.c[0][2], z1 = s.c[1][2], z2 = s.c[2][2], z3 = s.c[3][2];
    for (std::size_t i = 0; i < count; ++i) {
      const T t = u[i];
      out[i].x = x0 + t * (x1 + t * (x2 + t * x3));
      out[i].y = y0 + t * (y1 + t * (y2 + t * y3));
      out[i].z = z0 + t * (z1 + t * (z2 + t * z3));
    }
  }

 private:
  std::vector<PowerSegment<T>> segments_;
};

}  // namespace pathrail
