#include "pathrail/rail/markers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pathrail {

namespace {

// Appends one crossing; false (and the query marked incomplete) when the array is full.
bool emit(MarkerCrossing* out, std::size_t capacity, CrossingQuery* q, std::size_t marker, double position,
          int direction) noexcept {
  if (q->count == capacity) {
    q->complete = false;
    q->resume_from = position;  // the first crossing that did not fit (see MarkerSet::crossed)
    return false;
  }
  out[q->count++] = MarkerCrossing{marker, position, direction};
  return true;
}

// True when every lap number up to |from| / L and |to| / L is an exact double with an exact
// successor (below 2^52): beyond that k + 1 == k, the lap loops below would never end, and one lap
// cannot be told from the next, so such travel crosses nothing.
bool laps_exact(double from, double to, double length) noexcept {
  constexpr double kMaxLaps = 0x1p52;
  return std::fabs(from) / length < kMaxLaps && std::fabs(to) / length < kMaxLaps;
}

}  // namespace

const Marker& MarkerSet::marker(std::size_t index) const noexcept {
  PATHRAIL_ASSERT(index < markers_.size(), "marker index out of range");
  return markers_[index];
}

Result<MarkerSet> build_markers(double length, bool closed, std::vector<Marker> markers) {
  if (!std::isfinite(length) || length < 0.0) {
    return Status(ErrorCode::kOutOfRange, "length", "path length must be finite and >= 0");
  }
  if (closed && length == 0.0 && !markers.empty()) {
    return Status(ErrorCode::kUnsupported, "markers", "markers on a closed path of zero length");
  }
  MarkerSet set;
  set.length_ = length;
  set.closed_ = closed;
  set.sorted_.reserve(markers.size());
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const double d = markers[i].distance;
    const std::string where = "markers/" + std::to_string(i);
    if (!std::isfinite(d)) return Status(ErrorCode::kNotFinite, where, "marker distance is not finite");
    if (d < 0.0 || d > length) {
      return Status(ErrorCode::kOutOfRange, where,
                    "marker distance " + std::to_string(d) + " outside [0, " + std::to_string(length) + "]");
    }
    set.sorted_.push_back({closed && d >= length ? 0.0 : d, i});
  }
  std::stable_sort(set.sorted_.begin(), set.sorted_.end(),
                   [](const MarkerSet::Sorted& a, const MarkerSet::Sorted& b) { return a.distance < b.distance; });
  set.markers_ = std::move(markers);
  for (const MarkerSet::Sorted& s : set.sorted_) set.markers_[s.index].distance = s.distance;
  return set;
}

Result<MarkerSet> build_markers(const BakedPath& path, std::vector<Marker> markers) {
  return build_markers(path.length(), path.closed(), std::move(markers));
}

Marker marker_at_key(const BakedPath& path, std::size_t key, std::string name) {
  PATHRAIL_ASSERT(key < path.cumulative_lengths().size(), "marker key out of range");
  const std::size_t k = std::min(key, path.cumulative_lengths().size() - 1);
  return Marker{std::move(name), path.cumulative_lengths()[k]};
}

CrossingQuery MarkerSet::crossed(double from, double to, MarkerCrossing* out, std::size_t capacity) const noexcept {
  CrossingQuery q;
  q.resume_from = from;
  if (!std::isfinite(from) || !std::isfinite(to) || from == to || sorted_.empty()) return q;
  const std::size_t n = sorted_.size();
  if (!closed_) {
    if (to > from) {
      for (std::size_t i = 0; i < n; ++i) {
        const double m = sorted_[i].distance;
        if (m > from && m <= to && !emit(out, capacity, &q, sorted_[i].index, m, 1)) break;
      }
    } else {
      for (std::size_t i = n; i-- > 0;) {
        const double m = sorted_[i].distance;
        if (m >= to && m < from && !emit(out, capacity, &q, sorted_[i].index, m, -1)) break;
      }
    }
  } else {
    // Occurrence k of marker m is at the fixed double m + k * L; laps one beyond each end are
    // visited so that rounding of from / L never loses one.
    const double L = length_;
    if (!laps_exact(from, to, L)) return q;
    if (to > from) {
      const double k_end = std::floor(to / L) + 1.0;
      for (double k = std::floor(from / L) - 1.0; k <= k_end && q.complete; k += 1.0) {
        const double base = k * L;
        for (std::size_t i = 0; i < n; ++i) {
          const double pos = sorted_[i].distance + base;
          if (pos > from && pos <= to && !emit(out, capacity, &q, sorted_[i].index, pos, 1)) break;
        }
      }
    } else {
      const double k_end = std::floor(to / L) - 1.0;
      for (double k = std::floor(from / L) + 1.0; k >= k_end && q.complete; k -= 1.0) {
        const double base = k * L;
        for (std::size_t i = n; i-- > 0;) {
          const double pos = sorted_[i].distance + base;
          if (pos >= to && pos < from && !emit(out, capacity, &q, sorted_[i].index, pos, -1)) break;
        }
      }
    }
  }
  if (!q.complete) {
    // Never cut between crossings at the same position (duplicate markers): resuming from a
    // position excludes it, so crossings there are either all written or all left for later.
    while (q.count > 0 && out[q.count - 1].position == q.resume_from) --q.count;
    q.resume_from = q.count > 0 ? out[q.count - 1].position : from;
  }
  return q;
}

CrossingQuery MarkerSet::crossed_ping_pong(double from, double to, MarkerCrossing* out,
                                           std::size_t capacity) const noexcept {
  CrossingQuery q;
  q.resume_from = from;
  if (!std::isfinite(from) || !std::isfinite(to) || from == to || sorted_.empty() || !(length_ > 0.0)) return q;
  const double L = length_;
  if (!laps_exact(from, to, L)) return q;
  const std::size_t n = sorted_.size();
  // Position on lap k (phase in [k L, (k+1) L]); the turns themselves are exactly 0 or L.
  auto position = [&](double s, double k) {
    const bool even = std::fmod(k, 2.0) == 0.0;
    const double lo = k * L, hi = (k + 1.0) * L;
    if (s <= lo) return even ? 0.0 : L;
    if (s >= hi) return even ? L : 0.0;
    return std::clamp(even ? s - lo : hi - s, 0.0, L);
  };
  // One piece: positions a -> b on one lap, every marker at most once (open-path semantics).
  auto piece = [&](double a, double b) {
    CrossingQuery p;
    if (b > a) {
      for (std::size_t i = 0; i < n; ++i) {
        const double m = sorted_[i].distance;
        if (m > a && m <= b && !emit(out + q.count, capacity - q.count, &p, sorted_[i].index, m, 1)) break;
      }
    } else if (b < a) {
      for (std::size_t i = n; i-- > 0;) {
        const double m = sorted_[i].distance;
        if (m >= b && m < a && !emit(out + q.count, capacity - q.count, &p, sorted_[i].index, m, -1)) break;
      }
    }
    return p;
  };
  double k = std::floor(from / L);
  if (to > from) {
    while (k * L > from) k -= 1.0;
    while ((k + 1.0) * L <= from) k += 1.0;
    double s = from;
    while (s < to) {
      const double e = std::min(to, (k + 1.0) * L);
      const CrossingQuery p = piece(position(s, k), position(e, k));
      if (!p.complete) {
        q.complete = false;
        q.resume_from = s;
        return q;
      }
      q.count += p.count;
      s = e;
      k += 1.0;
    }
  } else {
    while (k * L >= from) k -= 1.0;
    while ((k + 1.0) * L < from) k += 1.0;
    double s = from;
    while (s > to) {
      const double e = std::max(to, k * L);
      const CrossingQuery p = piece(position(s, k), position(e, k));
      if (!p.complete) {
        q.complete = false;
        q.resume_from = s;
        return q;
      }
      q.count += p.count;
      s = e;
      k -= 1.0;
    }
  }
  return q;
}

}  // namespace pathrail
