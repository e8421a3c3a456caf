#include "pathrail/rail/curves_1d.hpp"

#include <algorithm>
#include <cmath>

namespace pathrail {

namespace {

// One coordinate of a CSS cubic Bézier with end points 0 and 1: 3 a (1-t)^2 t + 3 b (1-t) t^2 + t^3.
double css_coordinate(double a, double b, double t) {
  const double v = 1.0 - t;
  return 3.0 * a * v * v * t + 3.0 * b * v * t * t + t * t * t;
}
double css_derivative(double a, double b, double t) {
  const double v = 1.0 - t;
  return 3.0 * a * v * v + 6.0 * (b - a) * v * t + 3.0 * (1.0 - b) * t * t;
}

double css_second_derivative(double a, double b, double t) {
  const double v = 1.0 - t;
  return -6.0 * a * v + 6.0 * (b - a) * (v - t) + 6.0 * (1.0 - b) * t;
}

// The curve parameter whose x is `x` (x1, x2 in [0, 1] make x(t) monotone).
double css_solve(double x1, double x2, double x) {
  double lo = 0.0, hi = 1.0, t = x;
  for (int i = 0; i < 100; ++i) {
    const double f = css_coordinate(x1, x2, t) - x;
    if (std::fabs(f) <= 1e-15) break;
    if (f > 0.0) hi = t;
    else lo = t;
    const double d = css_derivative(x1, x2, t);
    double next = d > 0.0 ? t - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: stay in the bracket
    if (hi - lo <= 1e-16) break;
    t = next;
  }
  return t;
}

double hermite(double y0, double y1, double m0, double m1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * h * m1;
}

}  // namespace

double ease_value(const Ease& ease, double x) noexcept {
  if (!(x > 0.0)) return 0.0;
  if (x >= 1.0) return 1.0;
  switch (ease.kind) {
    case Ease::Kind::kLinear: return x;
    case Ease::Kind::kSmoothstep: return x * x * (3.0 - 2.0 * x);
    case Ease::Kind::kCubicBezier: {
      const auto& b = ease.bezier;
      return css_coordinate(b[1], b[3], css_solve(b[0], b[2], x));
    }
  }
  return x;
}

double ease_slope(const Ease& ease, double x) noexcept {
  x = std::clamp(std::isnan(x) ? 0.0 : x, 0.0, 1.0);
  switch (ease.kind) {
    case Ease::Kind::kLinear: return 1.0;
    case Ease::Kind::kSmoothstep: return 6.0 * x * (1.0 - x);
    case Ease::Kind::kCubicBezier: {
      const auto& b = ease.bezier;
      const double t = css_solve(b[0], b[2], x);
      const double dx = css_derivative(b[0], b[2], t);
      const double dy = css_derivative(b[1], b[3], t);
      if (dx > 0.0) return std::clamp(dy / dx, -kMaxEaseSlope, kMaxEaseSlope);
      if (dy != 0.0) return dy > 0.0 ? kMaxEaseSlope : -kMaxEaseSlope;  // vertical
      // Both derivatives vanish (at an end with x1 = y1 = 0 or x2 = y2 = 1, as CSS's named eases
      // have): the slope is the limit, the ratio of the second derivatives (l'Hopital).
      const double ddx = css_second_derivative(b[0], b[2], t);
      const double ddy = css_second_derivative(b[1], b[3], t);
      return ddx != 0.0 ? std::clamp(ddy / ddx, -kMaxEaseSlope, kMaxEaseSlope) : 0.0;
    }
  }
  return 1.0;
}

MonotoneCubic::MonotoneCubic(const std::vector<std::pair<double, double>>& keys) {
  for (const auto& k : keys) {
    x_.push_back(k.first);
    y_.push_back(k.second);
  }
  const std::size_t n = x_.size();
  m_.assign(n, 0.0);
  if (n < 2) return;
  std::vector<double> delta(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) delta[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  m_[0] = delta[0];
  m_[n - 1] = delta[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) m_[i] = delta[i - 1] * delta[i] <= 0.0 ? 0.0 : 0.5 * (delta[i - 1] + delta[i]);
  // Fritsch-Carlson: limit the slopes so each piece stays monotone (alpha^2 + beta^2 <= 9).
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (delta[i] == 0.0) {
      m_[i] = m_[i + 1] = 0.0;
      continue;
    }
    const double a = m_[i] / delta[i], b = m_[i + 1] / delta[i];
    const double r = a * a + b * b;
    if (r > 9.0) {
      const double t = 3.0 / std::sqrt(r);
      m_[i] = t * a * delta[i];
      m_[i + 1] = t * b * delta[i];
    }
  }
}

std::size_t MonotoneCubic::interval(double x) const noexcept {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = static_cast<std::size_t>(it - x_.begin());
  i = i == 0 ? 0 : i - 1;
  return std::min(i, x_.size() - 2);
}

double MonotoneCubic::value(double x) const noexcept {
  if (x_.empty()) return 0.0;
  if (!(x > x_.front())) return y_.front();
  if (x >= x_.back()) return y_.back();
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double v = hermite(y_[i], y_[i + 1], m_[i], m_[i + 1], h, (x - x_[i]) / h);
  return std::clamp(v, std::min(y_[i], y_[i + 1]), std::max(y_[i], y_[i + 1]));
}

double MonotoneCubic::slope(double x) const noexcept {
  if (x_.size() < 2 || !(x > x_.front()) || x >= x_.back()) return 0.0;
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double s = (x - x_[i]) / h, s2 = s * s;
  return ((6 * s2 - 6 * s) * y_[i] + (3 * s2 - 4 * s + 1) * h * m_[i] + (-6 * s2 + 6 * s) * y_[i + 1] +
          (3 * s2 - 2 * s) * h * m_[i + 1]) / h;
}

template <typename T>
KeyCurve<T>::KeyCurve(const std::vector<std::pair<double, T>>& keys, double period) : period_(period) {
  for (const auto& k : keys) {
    x_.push_back(k.first);
    y_.push_back(k.second);
  }
  // On a loop, a key at first + period is the first key again: keep one of them.
  if (period > 0.0 && x_.size() > 1 && x_.back() >= x_.front() + period) {
    x_.pop_back();
    y_.pop_back();
  }
  const std::size_t n = x_.size();
  m_.assign(n, T(0.0));
  if (n < 2) return;
  const bool periodic = period > 0.0;
  auto slope_between = [&](std::size_t i, double xi, std::size_t j, double xj) { return (y_[j] - y_[i]) / (xj - xi); };
  for (std::size_t i = 0; i < n; ++i) {
    double x_prev, x_next;
    std::size_t prev, next;
    if (i == 0 || i + 1 == n) {
      if (!periodic) continue;  // zero slope at the first and last keys of an open path
    }
    prev = i == 0 ? n - 1 : i - 1;
    next = i + 1 == n ? 0 : i + 1;
    x_prev = i == 0 ? x_[n - 1] - period : x_[prev];
    x_next = i + 1 == n ? x_[0] + period : x_[next];
    const double h0 = x_[i] - x_prev, h1 = x_next - x_[i];
    if (!(h0 > 0.0) || !(h1 > 0.0)) continue;  // keys at 0 and L coincide on the loop: flat there
    const T d0 = slope_between(prev, x_prev, i, x_[i]);
    const T d1 = slope_between(i, x_[i], next, x_next);
    m_[i] = (h1 * d0 + h0 * d1) / (h0 + h1);  // slope of the parabola through the three keys
  }
}

template <typename T>
bool KeyCurve<T>::interval(double* x, std::size_t* i, std::size_t* j, double* x0, double* x1) const noexcept {
  const std::size_t n = x_.size();
  if (!std::isfinite(*x)) *x = x_.front();  // NaN, and infinities (which cannot be wrapped)
  if (period_ > 0.0) {
    // Wrap into [x_first, x_first + period) and use the interval that crosses the seam if needed.
    *x = x_.front() + (*x - x_.front()) - period_ * std::floor((*x - x_.front()) / period_);
    if (*x >= x_.back()) {
      *i = n - 1;
      *j = 0;
      *x0 = x_.back();
      *x1 = x_.front() + period_;
      return true;
    }
  } else {
    if (!(*x > x_.front())) {
      *i = 0;
      return false;
    }
    if (*x >= x_.back()) {
      *i = n - 1;
      return false;
    }
  }
  const auto it = std::upper_bound(x_.begin(), x_.end(), *x);
  *i = static_cast<std::size_t>(it - x_.begin()) - 1;
  *j = *i + 1;
  *x0 = x_[*i];
  *x1 = x_[*j];
  return true;
}

template <typename T>
T KeyCurve<T>::value(double x) const noexcept {
  const std::size_t n = x_.size();
  if (n == 0) return T(0.0);
  if (n == 1) return y_[0];
  std::size_t i = 0, j = 0;
  double x0 = 0.0, x1 = 0.0;
  if (!interval(&x, &i, &j, &x0, &x1)) return y_[i];  // held at an end key
  const double h = x1 - x0;
  if (!(h > 0.0)) return y_[i];
  const double s = (x - x0) / h, s2 = s * s, s3 = s2 * s;
  if (s <= 0.0) return y_[i];
  return (2 * s3 - 3 * s2 + 1) * y_[i] + ((s3 - 2 * s2 + s) * h) * m_[i] + (-2 * s3 + 3 * s2) * y_[j] + ((s3 - s2) * h) * m_[j];
}

template <typename T>
T KeyCurve<T>::slope(double x) const noexcept {
  if (x_.size() < 2) return T(0.0);
  std::size_t i = 0, j = 0;
  double x0 = 0.0, x1 = 0.0;
  if (!interval(&x, &i, &j, &x0, &x1)) return T(0.0);  // held at an end key
  const double h = x1 - x0;
  if (!(h > 0.0)) return T(0.0);
  const double s = (x - x0) / h, s2 = s * s;
  // d/dx of value(): the Hermite basis differentiated in s, divided by h.
  return ((6 * s2 - 6 * s) / h) * y_[i] + (3 * s2 - 4 * s + 1) * m_[i] + ((-6 * s2 + 6 * s) / h) * y_[j] +
         (3 * s2 - 2 * s) * m_[j];
}

template class KeyCurve<double>;
template class KeyCurve<glm::dvec3>;

}  // namespace pathrail
