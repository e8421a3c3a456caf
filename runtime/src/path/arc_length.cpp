#include "pathrail/path/arc_length.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/arc_length_quadrature.hpp"
#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

using detail::norm;

using detail::adaptive_length;
using detail::gauss_length;
using detail::Hodograph;

// Accuracy of each sub-interval's length relative to its segment's; far below any speed
// tolerance, so cumulative distances are exact for practical purposes.
constexpr double kLengthTolerance = 1e-13;
// Check points (in sigma) where the build measures the speed error of an interpolant.
constexpr double kChecks[] = {0.0625, 0.1875, 0.3125, 0.4375, 0.5625, 0.6875, 0.8125, 0.9375};

struct Fit {
  double a[5];  // h(sigma) = a0 sigma + a1 sigma^2 + ... + a4 sigma^5, h(0) = 0, h(1) = 1
};

double h_value(const Fit& f, double s) {
  return s * (f.a[0] + s * (f.a[1] + s * (f.a[2] + s * (f.a[3] + s * f.a[4]))));
}
double h_slope(const Fit& f, double s) {
  return f.a[0] + s * (2.0 * f.a[1] + s * (3.0 * f.a[2] + s * (4.0 * f.a[3] + s * 5.0 * f.a[4])));
}

// Monotone cubic: end slopes clamped to [0, 3] (Fritsch-Carlson), so h' >= 0 on [0, 1].
Fit cubic_fit(double m0, double m1) {
  m0 = std::clamp(std::isfinite(m0) ? m0 : 3.0, 0.0, 3.0);
  m1 = std::clamp(std::isfinite(m1) ? m1 : 3.0, 0.0, 3.0);
  return {{m0, 3.0 - 2.0 * m0 - m1, m0 + m1 - 2.0, 0.0, 0.0}};
}

// Quintic Hermite with h(0) = 0, h(1) = 1, slopes m0, m1 and second derivatives k0, k1.
Fit quintic_fit(double m0, double m1, double k0, double k1) {
  const double a = 1.0 - m0 - 0.5 * k0;
  const double b = m1 - m0 - k0;
  const double c = k1 - k0;
  return {{m0, 0.5 * k0, 10.0 * a - 4.0 * b + 0.5 * c, -15.0 * a + 7.0 * b - c, 6.0 * a - 3.0 * b + 0.5 * c}};
}

struct Builder {
  Hodograph hodograph;
  double tolerance;
  double length_tolerance;  // absolute, for sub-interval lengths
  int max_depth;
  std::vector<double>& starts;
  std::vector<double>& lengths;  // per emitted sub-interval
  std::vector<double>& u0s;
  std::vector<Fit>& fits;
  double max_error = 0.0;
  double emitted_length = 0.0;  // sum of the emitted sub-intervals: the segment's length

  double length(double ua, double ub) const {
    return adaptive_length(hodograph, ua, ub, gauss_length(hodograph, ua, ub), length_tolerance, 0);
  }

  // Largest |speed error| of `fit` over the check points; infinity if it turns back.
  double error_of(const Fit& fit, double ua, double du, double ds) const {
    double worst = 0.0;
    for (double sigma : kChecks) {
      const double slope = h_slope(fit, sigma);
      if (!(slope >= 0.0)) return INFINITY;
      worst = std::max(worst, std::fabs(hodograph.speed(ua + du * h_value(fit, sigma)) * slope * du / ds - 1.0));
    }
    return worst;
  }

  // The better of the quintic and the monotone cubic on [ua, ub]; sets *error and *order.
  Fit fit(double ua, double ub, double length, double* error, int* order) const {
    const double du = ub - ua;
    double va, dva, vb, dvb;
    hodograph.speed_and_slope(ua, &va, &dva);
    hodograph.speed_and_slope(ub, &vb, &dvb);
    const double m0 = length / (du * va), m1 = length / (du * vb);
    const double ratio = va / vb;
    if (va > 0.0 && vb > 0.0 && ratio >= 1.0 / 3.0 && ratio <= 3.0) {
      const double k0 = -(length * length / du) * dva / (va * va * va);
      const double k1 = -(length * length / du) * dvb / (vb * vb * vb);
      const Fit quintic = quintic_fit(m0, m1, k0, k1);
      *error = error_of(quintic, ua, du, length);
      *order = 6;
      // Good enough: skip the cubic (it is only a fallback where the quintic could turn back).
      if (*error <= 0.5 * tolerance) return quintic;
      const Fit cubic = cubic_fit(m0, m1);
      const double cubic_error = error_of(cubic, ua, du, length);
      if (cubic_error < *error) {
        *error = cubic_error;
        *order = 4;
        return cubic;
      }
      return quintic;
    }
    const Fit cubic = cubic_fit(m0, m1);
    *error = error_of(cubic, ua, du, length);
    *order = 4;
    return cubic;
  }

  void emit(double ua, double length, const Fit& f, double error) {
    starts.push_back(0.0);  // filled in by the table once the segment's start is known
    lengths.push_back(length);
    u0s.push_back(ua);
    fits.push_back(f);
    max_error = std::max(max_error, error);
    emitted_length += length;
  }

  // Bisects until the fit meets half the tolerance at the check points (room for the error between
  // them) or the depth cap is reached.
  void build(double ua, double ub, double length, int depth) {
    double error;
    int order;
    const Fit f = fit(ua, ub, length, &error, &order);
    if (error <= 0.5 * tolerance || depth >= max_depth) {
      emit(ua, length, f, error);
      return;
    }
    const double um = 0.5 * (ua + ub);
    build(ua, um, this->length(ua, um), depth + 1);
    build(um, ub, this->length(um, ub), depth + 1);
  }

  // The whole segment: a fit's error shrinks like h^order, so one estimate on the whole segment
  // gives the number of equal pieces that should pass; pieces that still fail are bisected.
  void build_segment(double segment_length) {
    double error;
    int order;
    const Fit f = fit(0.0, 1.0, segment_length, &error, &order);
    if (error <= 0.5 * tolerance) {
      emit(0.0, segment_length, f, error);
      return;
    }
    double pieces = std::isfinite(error) ? std::ceil(1.15 * std::pow(error / (0.5 * tolerance), 1.0 / order)) : 4.0;
    pieces = std::clamp(pieces, 2.0, 64.0);
    const int n = static_cast<int>(pieces);
    int depth = 0;
    while ((1 << depth) < n) ++depth;
    for (int i = 0; i < n; ++i) {
      const double ua = static_cast<double>(i) / n, ub = i + 1 == n ? 1.0 : static_cast<double>(i + 1) / n;
      build(ua, ub, length(ua, ub), depth);
    }
  }
};

}  // namespace

ArcLengthTable::ArcLengthTable(const std::vector<BezierSegment>& segments, const ArcLengthOptions& options) {
  segment_count_ = segments.size();
  int max_depth = 0;
  while ((1 << (max_depth + 1)) <= std::max(1, options.max_subintervals_per_segment) && max_depth < 30) ++max_depth;
  std::vector<double> lengths, u0s;
  std::vector<Fit> fits;
  std::vector<std::uint32_t> owners;
  double cumulative = 0.0;
  // Every segment takes at least one entry, and one segment at most max_subintervals_per_segment,
  // so checking after each segment keeps the overshoot (and the memory used before refusing) small.
  const auto refuse = [&](std::size_t entries, std::size_t segments_done) {
    limit_exceeded_ = true;
    exceeded_entries_ = entries;
    exceeded_segments_ = segments_done;
    starts_.clear();
    starts_.shrink_to_fit();
    knot_distances_.assign(1, 0.0);
    segment_count_ = 0;
  };
  if (segments.size() > options.max_table_entries) {
    refuse(segments.size(), 0);
    return;
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::size_t before = starts_.size();
    const Hodograph hodograph(segments[i]);
    const double estimate = gauss_length(hodograph, 0.0, 1.0);
    const glm::dvec3 chord = segments[i].p[3] - segments[i].p[0];
    // The chord is a lower bound of the length that a near-cusp cannot hide from the estimate.
    const double scale = std::max(estimate, norm(chord));
    if (!std::isfinite(scale) || !std::isfinite(estimate)) {
      // Speeds overflow (coordinates beyond about 1e150): no length to integrate, and the adaptive
      // quadrature would bisect to its depth cap everywhere. Refused like an oversized table.
      refuse(0, i + 1);
      non_finite_ = true;
      return;
    }
    if (!(scale > 0.0) || !hodograph.resolved()) {
      // A segment that does not move (or too small for its speed to be resolved in double): one
      // empty sub-interval, so lookups land on u = 0.
      starts_.push_back(cumulative);
      lengths.push_back(0.0);
      u0s.push_back(0.0);
      fits.push_back({{0.0, 0.0, 0.0, 0.0, 0.0}});
    } else {
      Builder b{hodograph, options.tolerance, kLengthTolerance * scale, max_depth, starts_, lengths, u0s, fits};
      // The segment's length is integrated on its own, so it does not depend on the tolerance; the
      // sub-intervals' own lengths agree with it to about 1e-13.
      const double length = adaptive_length(hodograph, 0.0, 1.0, estimate, kLengthTolerance * scale, 0);
      b.build_segment(length);
      double s = cumulative;
      for (std::size_t k = before; k < starts_.size(); ++k) {
        // The sub-intervals' lengths may sum past `length` (near a zero-speed end, by more than
        // rounding): clamp, so starts never pass the next knot and lookups stay monotone there.
        starts_[k] = std::min(s, cumulative + length);
        s += lengths[k];
      }
      max_speed_error_ = std::max(max_speed_error_, b.max_error);
      cumulative += length;
    }
    if (starts_.size() > options.max_table_entries) {
      refuse(starts_.size(), i + 1);
      return;
    }
    owners.resize(starts_.size(), static_cast<std::uint32_t>(i));
    (void)before;
    knot_distances_.push_back(cumulative);
  }
  total_ = cumulative;

  entries_.resize(starts_.size());
  for (std::size_t k = 0; k < starts_.size(); ++k) {
    Subinterval& e = entries_[k];
    e.segment = owners[k];
    e.u0 = u0s[k];
    const bool last_of_segment = k + 1 == starts_.size() || owners[k + 1] != owners[k];
    const double u1 = last_of_segment ? 1.0 : u0s[k + 1];
    const double du = lengths[k] > 0.0 ? u1 - e.u0 : 0.0;
    e.inv_length = lengths[k] > 0.0 ? 1.0 / lengths[k] : 0.0;
    for (int j = 0; j < 5; ++j) e.c[j] = du * fits[k].a[j];
  }

  // Bucket b covers distances [b / scale, (b + 1) / scale); it stores the sub-interval holding its start.
  const std::size_t bucket_count = std::max<std::size_t>(1, starts_.size());
  buckets_.assign(bucket_count, 0);
  bucket_scale_ = total_ > 0.0 ? static_cast<double>(bucket_count) / total_ : 0.0;
  std::size_t k = 0;
  for (std::size_t b = 0; b < bucket_count; ++b) {
    const double at = static_cast<double>(b) / std::max(bucket_scale_, 1e-300);
    while (k + 1 < starts_.size() && starts_[k + 1] <= at) ++k;
    buckets_[b] = static_cast<std::uint32_t>(k);
  }
}

Result<ArcLengthTable> ArcLengthTable::build(const std::vector<BezierSegment>& segments, const ArcLengthOptions& options) {
  ArcLengthTable table(segments, options);
  if (table.non_finite_)
    return Status(ErrorCode::kOutOfRange, "",
                  "the length of segment " + std::to_string(table.exceeded_segments_ - 1) + " overflows a double");
  if (table.limit_exceeded_)
    return Status(ErrorCode::kLimitExceeded, "",
                  "the arc-length table needs more than " + std::to_string(options.max_table_entries) +
                      " entries (ArcLengthOptions::max_table_entries): " +
                      (table.exceeded_segments_ == 0
                           ? "at least " + std::to_string(segments.size()) + ", one per segment"
                           : std::to_string(table.exceeded_entries_) + " after " +
                                 std::to_string(table.exceeded_segments_) + " of " + std::to_string(segments.size()) +
                                 " segments"));
  return table;
}

std::size_t ArcLengthTable::memory_bytes() const noexcept {
  return starts_.size() * sizeof(double) + entries_.size() * sizeof(Subinterval) + buckets_.size() * sizeof(std::uint32_t);
}

std::size_t ArcLengthTable::find(double distance, std::size_t hint) const noexcept {
  std::size_t i = hint;
  const std::size_t n = starts_.size();
  while (i + 1 < n && starts_[i + 1] <= distance) ++i;
  return i;
}

void ArcLengthTable::evaluate(std::size_t index, double distance, std::size_t* segment, double* u) const noexcept {
  const Subinterval& e = entries_[index];
  *segment = e.segment;
  double sigma = (distance - starts_[index]) * e.inv_length;
  sigma = std::clamp(sigma, 0.0, 1.0);
  const double* c = e.c;
  double value = e.u0 + sigma * (c[0] + sigma * (c[1] + sigma * (c[2] + sigma * (c[3] + sigma * c[4]))));
  // Never past the next sub-interval's start (rounding), so u is monotone in distance.
  const bool last_of_segment = index + 1 == entries_.size() || entries_[index + 1].segment != e.segment;
  const double upper = last_of_segment ? 1.0 : entries_[index + 1].u0;
  *u = std::clamp(value, e.u0, upper);
}

void ArcLengthTable::locate(double distance, std::size_t* segment, double* u) const noexcept {
  if (starts_.empty()) {
    *segment = 0;
    *u = 0.0;
    return;
  }
  if (!(distance > 0.0)) {  // also NaN
    *segment = 0;
    *u = 0.0;
    return;
  }
  if (distance >= total_) {
    *segment = segment_count_ - 1;
    *u = 1.0;
    return;
  }
  const double scaled = distance * bucket_scale_;
  std::size_t b = scaled < static_cast<double>(buckets_.size()) ? static_cast<std::size_t>(scaled) : buckets_.size() - 1;
  evaluate(find(distance, buckets_[b]), distance, segment, u);
}

void ArcLengthTable::locate(double distance, DistanceCursor* cursor, std::size_t* segment, double* u) const noexcept {
  const std::size_t n = starts_.size();
  if (n == 0 || !(distance > 0.0) || distance >= total_) {
    locate(distance, segment, u);
    return;
  }
  std::size_t i = cursor->subinterval;
  if (i >= n || starts_[i] > distance) {
    const double scaled = distance * bucket_scale_;
    i = buckets_[scaled < static_cast<double>(buckets_.size()) ? static_cast<std::size_t>(scaled) : buckets_.size() - 1];
  }
  i = find(distance, i);
  cursor->subinterval = static_cast<std::uint32_t>(i);
  evaluate(i, distance, segment, u);
}

void ArcLengthTable::locate_exact(double distance, const std::vector<BezierSegment>& segments, std::size_t* segment,
                                  double* u) const noexcept {
  if (starts_.empty() || !(distance > 0.0) || distance >= total_) {
    locate(distance, segment, u);
    return;
  }
  const double scaled = distance * bucket_scale_;
  const std::size_t b = scaled < static_cast<double>(buckets_.size()) ? static_cast<std::size_t>(scaled) : buckets_.size() - 1;
  const std::size_t index = find(distance, buckets_[b]);
  evaluate(index, distance, segment, u);
  const Subinterval& e = entries_[index];
  if (e.inv_length == 0.0) return;
  const Hodograph h(segments[e.segment]);
  const bool last_of_segment = index + 1 == entries_.size() || entries_[index + 1].segment != e.segment;
  const double upper = last_of_segment ? 1.0 : entries_[index + 1].u0;
  // One Newton step on f(u) = length(u0, u) - (distance - start), kept inside [u0, upper]. The
  // span is one short sub-interval where the speed is smooth, so 10-point Gauss-Legendre is exact
  // to rounding there.
  const double f = gauss_length(h, e.u0, *u) - (distance - starts_[index]);
  const double v = h.speed(*u);
  if (v > 0.0) *u = std::clamp(*u - f / v, e.u0, upper);
}

}  // namespace pathrail
