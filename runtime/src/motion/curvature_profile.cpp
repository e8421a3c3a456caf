// The curvature-limited speed profile: adaptive sampling of the speed limit along each segment,
// forward/backward acceleration passes, exact constant-acceleration time per interval.
#include "pathrail/motion/curvature_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

using detail::cross;
using detail::dot;


// A join whose tangent direction turns by more than this is a corner: infinite curvature, so the
// rail must stop there. Well above the rounding of a G1 join baked to Bézier (about 1e-16).
constexpr double kCornerAngle = 1e-6;

struct Sample {
  double u = 0.0;
  double limit2 = 0.0;  // v_lim^2 from this segment's own curvature (one-sided at the ends)
  glm::dvec3 position{0.0};
  double speed = 0.0;  // |dp/du|
};

// max / min of two squared limits; infinite when only one is 0.
double limit_ratio(double a, double b) {
  const double hi = std::max(a, b), lo = std::min(a, b);
  if (hi == lo) return 1.0;  // also both 0
  return lo > 0.0 ? hi / lo : std::numeric_limits<double>::infinity();
}

}  // namespace

class CurvatureProfileBuilder {
 public:
  CurvatureProfileBuilder(const BakedPath& path, double v_max, double a_max, double a_lat,
                          const CurvatureProfileOptions& options)
      : path_(path), v2_max_(std::min(v_max * v_max, std::numeric_limits<double>::max())), a_max_(a_max), a_lat_(a_lat), options_(options),
        min_ds_(1e-9 * path.length()) {}

  Result<CurvatureProfile> build() {
    CurvatureProfile p;
    const std::size_t n = path_.segment_count();
    p.distance_.push_back(0.0);
    if (n == 0 || path_.kind() == PathKind::kStep || !(path_.length() > 0.0)) {
      p.speed_.push_back(0.0);
      p.time_.push_back(0.0);
      return p;
    }
    // limit2_[k]: the effective v_lim^2 at sample k (the smaller side at a join, 0 at a corner).
    limit2_.push_back(0.0);
    const double min_ds = min_ds_;
    bool have_previous = false;
    std::size_t previous_segment = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double s0 = path_.cumulative_lengths()[i], s1 = path_.cumulative_lengths()[i + 1];
      if (!(s1 > s0)) continue;  // a segment that does not move adds nothing
      std::vector<Sample> samples = segment_samples(i);
      // The join with the previous moving segment: one sample at s0 for both sides.
      double join = samples.front().limit2;
      if (have_previous) {
        join = std::min(join, limit2_.back());
        const glm::dvec3 a = path_.unit_tangent({previous_segment, 1.0});
        const glm::dvec3 b = path_.unit_tangent({i, 0.0});
        const double angle = std::atan2(std::sqrt(dot(cross(a, b), cross(a, b))), dot(a, b));
        if (angle > kCornerAngle) join = 0.0;
      }
      limit2_.back() = have_previous ? join : 0.0;  // the path's start is at rest anyway
      double previous_s = s0;
      double previous_one_sided = samples.front().limit2;  // this segment's own limit at previous_s
      for (std::size_t k = 1; k < samples.size(); ++k) {
        const bool last = k + 1 == samples.size();
        const double s = last ? s1 : std::clamp(path_.distance_of({i, samples[k].u}), previous_s, s1);
        const bool too_close = !(s - previous_s > min_ds);
        // The segment's end too close to the sample before it: that sample moves to the end.
        if (last && too_close && p.distance_.size() > 1) p.distance_.back() = s;
        if (too_close && (!last || p.distance_.size() > 1)) {
          // Closer than min_ds to the previous sample (a golden-section peak next to a grid point,
          // deep bisection at a cusp, a tiny segment): merged into it, keeping the smaller limits,
          // so that no interval is too short for its time and length to be resolved in double.
          limit2_.back() = std::min(limit2_.back(), samples[k].limit2);
          previous_one_sided = std::min(previous_one_sided, samples[k].limit2);
          // The interval before it gets the smaller floor too, unless that interval belongs to the
          // previous segment (this segment's side of the join is then only in limit2_).
          if (previous_s > s0 && !right_.empty()) right_.back() = std::min(right_.back(), samples[k].limit2);
          continue;
        }
        p.distance_.push_back(s);
        limit2_.push_back(samples[k].limit2);
        left_.push_back(previous_one_sided);
        right_.push_back(samples[k].limit2);
        previous_one_sided = samples[k].limit2;
        previous_s = s;
      }
      have_previous = true;
      previous_segment = i;
    }
    limit2_.back() = 0.0;  // rest at the end
    return finish(std::move(p));
  }

 private:
  // v_lim^2 from the curvature |p' x p''| / |p'|^3 at u of segment i; 0 where the path has a cusp
  // (p' = 0: unbounded curvature).
  Sample sample_at(std::size_t i, double u) const {
    const SegmentDerivatives d = path_.derivatives({i, u});
    Sample s;
    s.u = u;
    s.position = d.position;
    const double speed2 = dot(d.d1, d.d1);
    s.speed = std::sqrt(speed2);
    if (!(speed2 > 0.0)) return s;
    const glm::dvec3 c = cross(d.d1, d.d2);
    const double kappa = std::sqrt(dot(c, c)) / (speed2 * s.speed);
    if (!std::isfinite(kappa)) return s;
    s.limit2 = kappa > 0.0 ? std::min(v2_max_, a_lat_ / kappa) : v2_max_;
    return s;
  }
  double limit2_at(std::size_t i, double u) const { return sample_at(i, u).limit2; }

  // The curvature's maximum in [lo, hi] by golden-section search (on the limit: its minimum).
  double peak_in(std::size_t i, double lo, double hi) const {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = lo, b = hi;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = limit2_at(i, x1), f2 = limit2_at(i, x2);
    for (int it = 0; it < 100 && b - a > 1e-13; ++it) {
      if (f1 <= f2) {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - g * (b - a);
        f1 = limit2_at(i, x1);
      } else {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + g * (b - a);
        f2 = limit2_at(i, x2);
      }
    }
    return f1 <= f2 ? x1 : x2;
  }

  std::vector<Sample> segment_samples(std::size_t i) {
    const int n0 = options_.samples_per_segment;
    std::vector<Sample> grid;
    for (int k = 0; k < n0; ++k) {
      const double u = k + 1 == n0 ? 1.0 : static_cast<double>(k) / (n0 - 1);
      grid.push_back(sample_at(i, u));
    }
    // Curvature maxima seen on the grid (limit minima, ends included), located exactly.
    std::vector<Sample> seeds = grid;
    for (int k = 0; k < n0; ++k) {
      const double here = grid[k].limit2;
      const double left = k > 0 ? grid[k - 1].limit2 : std::numeric_limits<double>::infinity();
      const double right = k + 1 < n0 ? grid[k + 1].limit2 : std::numeric_limits<double>::infinity();
      if (!(here < v2_max_) || here > left || here > right) continue;
      if (!(here < left || here < right)) continue;  // flat: nothing to locate
      const double u = peak_in(i, grid[std::max(k - 1, 0)].u, grid[std::min(k + 1, n0 - 1)].u);
      seeds.push_back(sample_at(i, u));
    }
    std::sort(seeds.begin(), seeds.end(), [](const Sample& a, const Sample& b) { return a.u < b.u; });
    seeds.erase(std::unique(seeds.begin(), seeds.end(), [](const Sample& a, const Sample& b) { return a.u == b.u; }),
                seeds.end());
    // Bisect where the limit changes by more than the tolerance, within the cap.
    std::vector<Sample> out{seeds.front()};
    std::size_t budget = static_cast<std::size_t>(options_.max_samples_per_segment);
    budget = budget > seeds.size() ? budget - seeds.size() : 0;
    for (std::size_t k = 1; k < seeds.size(); ++k) refine(i, seeds[k - 1], seeds[k], 0, &budget, &out);
    return out;
  }

  // Appends the samples after `a` up to and including `b`.
  void refine(std::size_t i, const Sample& a, const Sample& b, int depth, std::size_t* budget,
              std::vector<Sample>* out) {
    // Stop at the tolerance, at the cap, or at intervals too short to keep (build() merges samples
    // closer than min_ds_; the chord, and the speed times the parameter step, estimate the length).
    const double du = b.u - a.u;
    const double length_estimate =
        std::max(std::sqrt(dot(b.position - a.position, b.position - a.position)), b.speed * du);
    if (limit_ratio(a.limit2, b.limit2) <= 1.0 + options_.tolerance) {
      out->push_back(b);
      return;
    }
    if (*budget == 0 || depth >= 60 || length_estimate < min_ds_) {
      ++coarse_;  // left wider than the tolerance (reported by coarse_intervals())
      out->push_back(b);
      return;
    }
    --*budget;
    const Sample mid = sample_at(i, 0.5 * (a.u + b.u));
    refine(i, a, mid, depth + 1, budget, out);
    refine(i, mid, b, depth + 1, budget, out);
  }

  Result<CurvatureProfile> finish(CurvatureProfile p) const {
    const std::vector<double> d = std::move(p.distance_);
    const std::size_t m = d.size();
    p.coarse_intervals_ = coarse_;
    std::vector<double> w(limit2_);  // v^2 at the samples: forward pass from rest, backward to rest
    w.front() = 0.0;
    for (std::size_t k = 1; k < m; ++k) w[k] = std::min(w[k], w[k - 1] + 2.0 * a_max_ * (d[k] - d[k - 1]));
    for (std::size_t k = m - 1; k-- > 0;) w[k] = std::min(w[k], w[k + 1] + 2.0 * a_max_ * (d[k + 1] - d[k]));
    // Inside each interval the fastest motion is v^2(x) = min(limit(x), w0 + 2 a ds x, w1 + 2 a ds (1 - x))
    // with the limit linear between the interval's one-sided ends: a concave, piecewise linear
    // function of s (linear v^2 in s is constant acceleration). Its kinks are where two of the three
    // lines cross; adding them as samples makes each piece exact. (The limit's line is active only
    // where its slope is within +-2a: elsewhere a ramp stays below it, so |acceleration| <= a.)
    std::vector<double> out_d{d.front()}, out_w{w.front()}, floor;
    for (std::size_t k = 1; k < m; ++k) {
      const double ds = d[k] - d[k - 1], ramp = 2.0 * a_max_ * ds;
      const double l0 = left_[k - 1], l1 = right_[k - 1];
      auto value = [&](double x) {
        return std::min({l0 + (l1 - l0) * x, w[k - 1] + ramp * x, w[k] + ramp * (1.0 - x)});
      };
      double kinks[3];
      int count = 0;
      auto cross = [&](double a0, double slope_a, double b0, double slope_b) {  // a0 + sa x = b0 + sb x
        const double den = slope_a - slope_b;
        if (den == 0.0) return;
        const double x = (b0 - a0) / den;
        if (x * ds > min_ds_ && (1.0 - x) * ds > min_ds_) kinks[count++] = x;
      };
      cross(l0, l1 - l0, w[k - 1], ramp);
      cross(l0, l1 - l0, w[k] + ramp, -ramp);
      cross(w[k - 1], ramp, w[k] + ramp, -ramp);
      // Ascending order by compare-and-swap (a 3-element sorting network): the same values in the
      // same order as std::sort, whose code for longer ranges made g++ 12 -O2/-O3 report a false
      // -Warray-bounds on this 3-element array. The kinks are finite and positive (no NaN or -0).
      auto order = [&](int i, int j) {
        if (kinks[j] < kinks[i]) std::swap(kinks[i], kinks[j]);
      };
      if (count >= 2) order(0, 1);
      if (count == 3) {
        order(1, 2);
        order(0, 1);
      }
      for (int c = 0; c < count; ++c) {
        if (c > 0 && (kinks[c] - kinks[c - 1]) * ds <= min_ds_) continue;
        out_d.push_back(d[k - 1] + kinks[c] * ds);
        out_w.push_back(std::max(value(kinks[c]), 0.0));
        floor.push_back(std::min(l0, l1));
      }
      out_d.push_back(d[k]);
      out_w.push_back(w[k]);
      floor.push_back(std::min(l0, l1));
    }
    const std::size_t n = out_d.size();
    p.distance_ = std::move(out_d);
    p.speed_.resize(n);
    p.time_.assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) p.speed_[k] = std::sqrt(out_w[k]);
    for (std::size_t k = 1; k < n; ++k) {
      const double sum = p.speed_[k - 1] + p.speed_[k];
      if (!(sum > 0.0)) {
        return Status(ErrorCode::kOutOfRange, "max_lateral_acceleration",
                      "the speed limit is 0 along a stretch of the path near distance " +
                          std::to_string(p.distance_[k - 1]));
      }
      p.time_[k] = p.time_[k - 1] + 2.0 * (p.distance_[k] - p.distance_[k - 1]) / sum;
      // The proven bound between samples (see the header); intervals touching a cusp are left out.
      if (floor[k - 1] > 0.0) {
        p.lateral_bound_ = std::max(p.lateral_bound_, std::max(out_w[k - 1], out_w[k]) / floor[k - 1]);
      }
      p.peak_speed_ = std::max(p.peak_speed_, p.speed_[k]);
    }
    if (!std::isfinite(p.time_.back())) {
      return Status(ErrorCode::kOutOfRange, "max_lateral_acceleration", "the profile's duration overflows");
    }
    return p;
  }

  const BakedPath& path_;
  double v2_max_, a_max_, a_lat_;
  CurvatureProfileOptions options_;
  double min_ds_;  // samples closer than this (1e-9 of the length) are merged
  std::size_t coarse_ = 0;  // intervals whose refinement stopped above the tolerance
  std::vector<double> limit2_;       // per sample
  // Per interval: this segment's own (one-sided) limit at its two ends; between them the limit is
  // taken as linear in s (the refinement makes them within the tolerance of each other).
  std::vector<double> left_, right_;
};

Result<CurvatureProfile> make_curvature_profile(const BakedPath& path, double max_speed, double max_acceleration,
                                                double max_lateral_acceleration,
                                                const CurvatureProfileOptions& options) {
  struct Arg {
    const char* name;
    double value;
  };
  for (const Arg& a : {Arg{"max_speed", max_speed}, Arg{"max_acceleration", max_acceleration},
                       Arg{"max_lateral_acceleration", max_lateral_acceleration}}) {
    if (!std::isfinite(a.value)) return Status(ErrorCode::kNotFinite, a.name, std::string(a.name) + " is not finite");
    if (!(a.value > 0.0)) return Status(ErrorCode::kOutOfRange, a.name, std::string(a.name) + " must be > 0");
  }
  if (!(options.tolerance >= 1e-6 && options.tolerance <= 1.0)) {
    return Status(ErrorCode::kOutOfRange, "options/tolerance", "tolerance must be in [1e-6, 1]");
  }
  if (options.samples_per_segment < 2 || options.samples_per_segment > 4096) {
    return Status(ErrorCode::kOutOfRange, "options/samples_per_segment", "samples per segment must be in [2, 4096]");
  }
  if (options.max_samples_per_segment < options.samples_per_segment || options.max_samples_per_segment > (1 << 20)) {
    return Status(ErrorCode::kOutOfRange, "options/max_samples_per_segment",
                  "max samples per segment must be in [samples_per_segment, 2^20]");
  }
  return CurvatureProfileBuilder(path, max_speed, max_acceleration, max_lateral_acceleration, options).build();
}

std::size_t CurvatureProfile::interval_at(double t) const noexcept {
  const auto it = std::upper_bound(time_.begin(), time_.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - time_.begin());
  return std::min(k == 0 ? 0 : k - 1, time_.size() - 2);
}

double CurvatureProfile::distance(double t) const noexcept {
  if (!(t > 0.0) || time_.size() < 2) return 0.0;
  if (t >= duration()) return length();
  const std::size_t k = interval_at(t);
  const double dt = time_[k + 1] - time_[k], tau = t - time_[k];
  const double v0 = speed_[k], v1 = speed_[k + 1];
  // Constant acceleration (v1 - v0) / dt over the interval, which covers exactly its length.
  const double s = distance_[k] + tau * (v0 + 0.5 * (v1 - v0) * (tau / dt));
  return std::clamp(s, distance_[k], distance_[k + 1]);
}

double CurvatureProfile::speed(double t) const noexcept {
  if (!(t > 0.0) || time_.size() < 2 || t >= duration()) return 0.0;
  const std::size_t k = interval_at(t);
  const double v0 = speed_[k], v1 = speed_[k + 1];
  const double v = v0 + (v1 - v0) * ((t - time_[k]) / (time_[k + 1] - time_[k]));
  return std::clamp(v, std::min(v0, v1), std::max(v0, v1));
}

double CurvatureProfile::acceleration(double t) const noexcept {
  if (!(t > 0.0) || time_.size() < 2 || t >= duration()) return 0.0;
  const std::size_t k = interval_at(t);
  return (speed_[k + 1] - speed_[k]) / (time_[k + 1] - time_[k]);
}

}  // namespace pathrail
