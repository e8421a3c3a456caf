#include "pathrail/baked_path.hpp"

#include <algorithm>
#include <cmath>

namespace pathrail {

namespace {

// Wraps x into [lo, lo + period) by floor-modulo; a rounding result of exactly lo + period maps to lo.
double wrap_into(double x, double lo, double period) noexcept {
  if (x >= lo && x < lo + period) return x;  // untouched, so knot times stay exact
  double r = x - lo;
  r -= period * std::floor(r / period);
  if (!(r < period) || r < 0.0) r = 0.0;
  return lo + r;
}

}  // namespace

glm::dvec3 BakedPath::start_point() const noexcept {
  return segments_.empty() ? final_value_ : segments_.front().p[0];
}

glm::dvec3 BakedPath::end_point() const noexcept { return final_value_; }

SegmentLocation BakedPath::locate_time(double time) const noexcept {
  const std::size_t n = segments_.size();
  if (n == 0) return {};
  const double first = knots_.front();
  const double last = knots_.back();
  if (std::isnan(time)) time = first;
  if (closed_) {
    time = std::isfinite(time) ? wrap_into(time, first, last - first) : first;
  } else {
    if (time <= first) return {0, 0.0};
    if (time >= last) return {n - 1, 1.0};
  }
  // The segment i with knots[i] <= time < knots[i + 1].
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), time);
  std::size_t i = static_cast<std::size_t>(it - knots_.begin());
  i = i == 0 ? 0 : i - 1;
  if (i >= n) return {n - 1, 1.0};
  const double u = (time - knots_[i]) / (knots_[i + 1] - knots_[i]);
  return {i, std::clamp(u, 0.0, 1.0)};
}

SegmentLocation BakedPath::locate_param(double param) const noexcept {
  const std::size_t n = segments_.size();
  if (n == 0) return {};
  const double count = static_cast<double>(n);
  if (std::isnan(param)) param = 0.0;
  if (closed_) {
    param = std::isfinite(param) ? wrap_into(param, 0.0, count) : 0.0;
  } else {
    if (param <= 0.0) return {0, 0.0};
    if (param >= count) return {n - 1, 1.0};
  }
  const double whole = std::floor(param);
  std::size_t i = static_cast<std::size_t>(whole);  // param in [0, n): safe to convert
  if (i >= n) return {n - 1, 1.0};
  return {i, param - whole};
}

double BakedPath::param_of(SegmentLocation at) const noexcept {
  return static_cast<double>(at.segment) + at.u;
}

double BakedPath::time_of(SegmentLocation at) const noexcept {
  if (segments_.empty()) return knots_.front();
  const double a = knots_[at.segment];
  const double b = knots_[at.segment + 1];
  if (at.u >= 1.0) return b;
  return a + at.u * (b - a);
}

glm::dvec3 BakedPath::position(SegmentLocation at) const noexcept {
  const std::size_t n = segments_.size();
  if (n == 0) return final_value_;
  PATHRAIL_ASSERT(at.segment < n, "segment index out of range");
  if (kind_ == PathKind::kStep) {
    if (at.u >= 1.0) return at.segment + 1 < n ? segments_[at.segment + 1].p[0] : final_value_;
    return segments_[at.segment].p[0];
  }
  return evaluate(segments_[at.segment], at.u);
}

SegmentDerivatives BakedPath::derivatives(SegmentLocation at) const noexcept {
  if (segments_.empty() || kind_ == PathKind::kStep) {
    SegmentDerivatives d;
    d.position = position(at);
    return d;
  }
  PATHRAIL_ASSERT(at.segment < segments_.size(), "segment index out of range");
  return evaluate_derivatives(segments_[at.segment], at.u);
}

PathPoint BakedPath::evaluate_param(double param) const noexcept {
  const SegmentDerivatives d = derivatives(locate_param(param));
  return {d.position, d.d1, d.d2, d.d3};
}

PathPoint BakedPath::evaluate_time(double time) const noexcept {
  const SegmentLocation at = locate_time(time);
  const SegmentDerivatives d = derivatives(at);
  if (segments_.empty()) return {d.position, d.d1, d.d2, d.d3};
  const double k = 1.0 / (knots_[at.segment + 1] - knots_[at.segment]);  // du/dt
  return {d.position, d.d1 * k, d.d2 * (k * k), d.d3 * (k * k * k)};
}

}  // namespace pathrail
