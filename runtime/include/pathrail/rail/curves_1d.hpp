// One-dimensional curves used by rails: easing functions, the monotone cubic of distance keys, and
// the C1 key interpolation (Hermite with three-point Bessel slopes) of roll, scale and yfov keys.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "pathrail/rail/raw_rail.hpp"

namespace pathrail {

/// The ease at x: x clamped to [0, 1]; exact 0 at 0 and 1 at 1. linear x; smoothstep 3x^2 - 2x^3;
/// CSS cubic-bezier(x1, y1, x2, y2): solved for the curve parameter by Newton with a bisection
/// safeguard to 1e-14, then y of it.
double ease_value(const Ease& ease, double x) noexcept;
/// The largest slope ease_slope() reports, either sign: where a cubic-bezier ease is vertical
/// (x1 = 0 with y1 != 0: its slope at 0 is infinite) or steeper than this, the slope is this, so
/// velocities stay finite (the rail's speed there is L / duration x 1e6 at most).
inline constexpr double kMaxEaseSlope = 1e6;
/// The largest |y1|, |y2| of a cubic-bezier ease (RawRail::validate): far beyond any overshoot an
/// ease is drawn with, and small enough that the curve's values never overflow.
inline constexpr double kMaxEaseY = 1e6;

/// d ease / dx at x (for velocities), x clamped to [0, 1]; at an end where the cubic-bezier's
/// derivatives both vanish, their limit (so ease-in's slope at 1 is not 0); within
/// [-kMaxEaseSlope, kMaxEaseSlope] (that value where the curve is vertical). Never NaN.
double ease_slope(const Ease& ease, double x) noexcept;

/// Fritsch-Carlson monotone cubic through (x, y) keys with x strictly increasing: never overshoots,
/// so non-decreasing y gives a non-decreasing curve. Outside the keys it holds the end values.
class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  explicit MonotoneCubic(const std::vector<std::pair<double, double>>& keys);
  double value(double x) const noexcept;
  double slope(double x) const noexcept;
  bool empty() const noexcept { return x_.empty(); }

 private:
  std::size_t interval(double x) const noexcept;
  std::vector<double> x_, y_, m_;
};

/// Cubic Hermite through (x, value) keys with three-point (Bessel) slopes at interior keys and zero
/// slope at the first and last keys; with `period` > 0 (a closed path's length) the keys repeat
/// every period and the slopes are periodic too. C1. Outside the keys (open) it holds the end
/// values; one key gives a constant; NaN or infinite x gives the first key's value. Works on any value type with + and scalar * (double, dvec3).
template <typename T>
class KeyCurve {
 public:
  KeyCurve() = default;
  KeyCurve(const std::vector<std::pair<double, T>>& keys, double period);
  T value(double x) const noexcept;
  /// d value / dx (0 where the curve holds an end value or has one key).
  T slope(double x) const noexcept;
  bool empty() const noexcept { return x_.empty(); }
  /// The keys' x values (ascending, within one period on a closed curve).
  const std::vector<double>& key_positions() const noexcept { return x_; }

 private:
  // The interval [x0, x1] of keys i, j that (wrapped) x falls in; false where x is outside the
  // keys of an open curve (value() then holds key i).
  bool interval(double* x, std::size_t* i, std::size_t* j, double* x0, double* x1) const noexcept;
  std::vector<double> x_;
  std::vector<T> y_, m_;
  double period_ = 0.0;
};

extern template class KeyCurve<double>;
extern template class KeyCurve<glm::dvec3>;

}  // namespace pathrail
