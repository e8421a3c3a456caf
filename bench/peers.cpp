#include "peers.hpp"

#include <cmath>

namespace pathrail_bench {

namespace {

pathrail::SegmentLocation from_param(double p, std::size_t segments) {
  if (!(p > 0.0)) return {0, 0.0};
  if (p >= static_cast<double>(segments)) return {segments - 1, 1.0};
  const double whole = std::floor(p);
  return {static_cast<std::size_t>(whole), p - whole};
}

}  // namespace

ThreeJsTable::ThreeJsTable(const pathrail::BakedPath& path, int divisions) : segments_(path.segment_count()) {
  // getLengths(divisions): getPoint(p / divisions) for p = 0 .. divisions, summing chords.
  lengths_.reserve(static_cast<std::size_t>(divisions) + 1);
  lengths_.push_back(0.0);
  glm::dvec3 last = path.position(from_param(0.0, segments_));
  double sum = 0.0;
  for (int p = 1; p <= divisions; ++p) {
    const double t = static_cast<double>(p) / divisions;
    const glm::dvec3 current = path.position(from_param(t * static_cast<double>(segments_), segments_));
    const glm::dvec3 d = current - last;
    sum += std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    lengths_.push_back(sum);
    last = current;
  }
}

pathrail::SegmentLocation ThreeJsTable::locate_ratio(double u) const noexcept {
  // getUtoTmapping(u), as three.js writes it.
  const std::size_t il = lengths_.size();
  const double target = u * lengths_[il - 1];
  std::ptrdiff_t low = 0, high = static_cast<std::ptrdiff_t>(il) - 1, i = 0;
  while (low <= high) {
    i = low + (high - low) / 2;
    const double comparison = lengths_[i] - target;
    if (comparison < 0.0) {
      low = i + 1;
    } else if (comparison > 0.0) {
      high = i - 1;
    } else {
      high = i;
      break;
    }
  }
  i = high < 0 ? 0 : high;
  double t;
  if (lengths_[i] == target) {
    t = static_cast<double>(i) / static_cast<double>(il - 1);
  } else {
    const double before = lengths_[i];
    const double fraction = (target - before) / (lengths_[i + 1] - before);
    t = (static_cast<double>(i) + fraction) / static_cast<double>(il - 1);
  }
  // CatmullRomCurve3.getPoint(t): p = (l - 1) t, intPoint = floor(p), weight = p - intPoint.
  return from_param(t * static_cast<double>(segments_), segments_);
}

namespace {

// 5-point Gauss-Legendre of |p'| over [0, param] (Unreal's GetSegmentLength).
double gl5_length(const pathrail::BezierSegment& s, double param) {
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                              0.2369268850561891};
  const double half = 0.5 * param;
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double u = half * (1.0 + x[i]);
    const glm::dvec3 d = pathrail::evaluate_derivatives(s, u).d1;
    sum += w[i] * std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  }
  return half * sum;
}

}  // namespace

UnrealTable::UnrealTable(const pathrail::BakedPath& path, int steps) : segments_(path.segment_count()) {
  keys_.reserve(segments_ * static_cast<std::size_t>(steps) + 1);
  double accumulated = 0.0;
  for (std::size_t s = 0; s < segments_; ++s) {
    const pathrail::BezierSegment& seg = path.segments()[s];
    for (int step = 0; step < steps; ++step) {
      const double param = static_cast<double>(step) / steps;
      const double length = step == 0 ? 0.0 : gl5_length(seg, param);
      keys_.push_back({accumulated + length, static_cast<double>(s) + param});
    }
    accumulated += gl5_length(seg, 1.0);
  }
  keys_.push_back({accumulated, static_cast<double>(segments_)});
}

pathrail::SegmentLocation UnrealTable::locate_distance(double distance) const noexcept {
  // FInterpCurve::Eval with CIM_Linear keys: GetPointIndexForInputValue, then lerp.
  const std::size_t n = keys_.size();
  if (distance <= keys_[0].in) return from_param(keys_[0].out, segments_);
  if (distance >= keys_[n - 1].in) return from_param(keys_[n - 1].out, segments_);
  std::size_t min = 0, max = n;
  while (max - min > 1) {
    const std::size_t mid = (min + max) / 2;
    if (keys_[mid].in <= distance) {
      min = mid;
    } else {
      max = mid;
    }
  }
  const Key& a = keys_[min];
  const Key& b = keys_[min + 1];
  const double diff = b.in - a.in;
  const double alpha = diff > 0.0 ? (distance - a.in) / diff : 0.0;
  return from_param(a.out + alpha * (b.out - a.out), segments_);
}

}  // namespace pathrail_bench
