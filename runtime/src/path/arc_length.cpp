#include "pathrail/path/arc_length.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <utility>

#include "detail/arc_length_quadrature.hpp"
#include "detail/vec_math.hpp"
#include "path/path_chunk.hpp"

namespace pathrail {

namespace {

using detail::dot;
using detail::norm;

using detail::kronrod_adaptive_length;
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
  std::vector<double>& lengths;  // per emitted sub-interval
  std::vector<double>& u0s;
  std::vector<Fit>& fits;
  double max_error = 0.0;

  double length(double ua, double ub) const { return kronrod_adaptive_length(hodograph, ua, ub, length_tolerance); }

  // Largest |speed error| of `fit` over the check points; infinity if it turns back. Stops at the
  // first check point past `stop_above` (a fit that only has to pass or fail needs no more).
  double error_of(const Fit& fit, double ua, double du, double ds, double stop_above) const {
    double worst = 0.0;
    for (double sigma : kChecks) {
      const double slope = h_slope(fit, sigma);
      if (!(slope >= 0.0)) return INFINITY;
      worst = std::max(worst, std::fabs(hodograph.speed(ua + du * h_value(fit, sigma)) * slope * du / ds - 1.0));
      if (worst > stop_above) return worst;
    }
    return worst;
  }

  // The better of the quintic and the monotone cubic on [ua, ub]; sets *error and *order. With
  // `exact` false the errors of fits that fail half the tolerance are only known to fail (a fit is
  // chosen the same way: one that passes is exact, and beats one that fails).
  Fit fit(double ua, double ub, double length, double* error, int* order, bool exact = true) const {
    const double stop_above = exact ? INFINITY : 0.5 * tolerance;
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
      *error = error_of(quintic, ua, du, length, stop_above);
      *order = 6;
      // Good enough: skip the cubic (it is only a fallback where the quintic could turn back).
      if (*error <= 0.5 * tolerance) return quintic;
      const Fit cubic = cubic_fit(m0, m1);
      const double cubic_error = error_of(cubic, ua, du, length, stop_above);
      if (cubic_error < *error) {
        *error = cubic_error;
        *order = 4;
        return cubic;
      }
      return quintic;
    }
    const Fit cubic = cubic_fit(m0, m1);
    *error = error_of(cubic, ua, du, length, stop_above);
    *order = 4;
    return cubic;
  }

  void emit(double ua, double length, const Fit& f, double error) {
    lengths.push_back(length);
    u0s.push_back(ua);
    fits.push_back(f);
    max_error = std::max(max_error, error);
  }

  // Bisects until the fit meets half the tolerance at the check points (room for the error between
  // them) or the depth cap is reached.
  void build(double ua, double ub, double length, int depth) {
    double error;
    int order;
    // Below the depth cap a fit only has to pass or fail; at the cap it is kept, error and all.
    const Fit f = fit(ua, ub, length, &error, &order, depth >= max_depth);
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


int max_depth_of(const ArcLengthOptions& options) {
  int max_depth = 0;
  while ((1 << (max_depth + 1)) <= std::max(1, options.max_subintervals_per_segment) && max_depth < 30) ++max_depth;
  return max_depth;
}

// Measures one segment on its own: appends its sub-intervals (starts relative to the segment's
// start) to `entries` and fills the record's length and entry range. False when the speeds
// overflow (coordinates beyond about 1e150): no length to integrate.
bool measure_segment(const BezierSegment& segment, const ArcLengthOptions& options, int max_depth,
                     detail::SegmentRecord* record, std::vector<detail::Subinterval>* entries, double* max_error) {
  record->curve = segment;
  record->first_entry = static_cast<std::uint32_t>(entries->size());
  const Hodograph hodograph(segment);
  const double estimate = gauss_length(hodograph, 0.0, 1.0);
  const double chord = norm(segment.p[3] - segment.p[0]);
  // The chord is a lower bound of the length that a near-cusp cannot hide from the estimate.
  const double scale = std::max(estimate, chord);
  if (!std::isfinite(scale) || !std::isfinite(estimate)) return false;
  if (!(scale > 0.0) || !hodograph.resolved()) {
    // A segment that does not move (or too small for its speed to be resolved in double): one
    // empty sub-interval, so lookups land on u = 0.
    entries->push_back(detail::Subinterval{});
    record->length = 0.0;
    record->entry_count = 1;
    return true;
  }
  // Scratch for the segment's pieces, kept per thread so that measuring allocates nothing once warm.
  thread_local std::vector<double> lengths, u0s;
  thread_local std::vector<Fit> fits;
  lengths.clear();
  u0s.clear();
  fits.clear();
  Builder b{hodograph, options.tolerance, kLengthTolerance * scale, max_depth, lengths, u0s, fits};
  // The segment's length is integrated on its own, so it does not depend on the tolerance; the
  // sub-intervals' own lengths agree with it to about 1e-13. No curve is shorter than its chord,
  // and a straight one (a linear path's segment: its hodograph's b and c are rounding noise, which
  // changes the length only at second order, 1e-24) measures its chord exactly; quadrature alone
  // came an ulp short or long of it, so a rail never arrived exactly at the end knot.
  const double a2 = dot(hodograph.a, hodograph.a);
  const bool straight = dot(hodograph.b, hodograph.b) <= 1e-24 * a2 && dot(hodograph.c, hodograph.c) <= 1e-24 * a2;
  const double length =
      straight ? chord : std::max(kronrod_adaptive_length(hodograph, 0.0, 1.0, kLengthTolerance * scale), chord);
  b.build_segment(length);
  double s = 0.0;
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    detail::Subinterval e;
    // The sub-intervals' lengths may sum past `length` (near a zero-speed end, by more than
    // rounding): clamp, so starts never pass the next knot and lookups stay monotone there.
    e.start = std::min(s, length);
    e.u0 = u0s[k];
    const double u1 = k + 1 == lengths.size() ? 1.0 : u0s[k + 1];
    const double du = lengths[k] > 0.0 ? u1 - e.u0 : 0.0;
    e.inv_length = lengths[k] > 0.0 ? 1.0 / lengths[k] : 0.0;
    for (int j = 0; j < 5; ++j) e.c[j] = du * fits[k].a[j];
    entries->push_back(e);
    s += lengths[k];
  }
  record->length = length;
  record->entry_count = static_cast<std::uint32_t>(lengths.size());
  *max_error = std::max(*max_error, b.max_error);
  return true;
}

// Segments per chunk in a full build, and the size past which an edited chunk is split.
constexpr std::size_t kChunkSegments = 16;
constexpr std::size_t kChunkSplit = 2 * kChunkSegments;

// The chunk's own index: its relative distances (a sum over its segments alone) -> entry. Only a
// starting point for the scan, which compares absolute starts, so it changes no result.
void index_chunk(detail::PathChunk* chunk) {
  double rel = 0.0;
  std::vector<double> starts;
  starts.reserve(chunk->entries.size());
  chunk->entry_segment.resize(chunk->entries.size());
  for (std::size_t j = 0; j < chunk->segments.size(); ++j) {
    const detail::SegmentRecord& r = chunk->segments[j];
    for (std::uint32_t k = 0; k < r.entry_count; ++k) {
      starts.push_back(rel + chunk->entries[r.first_entry + k].start);
      chunk->entry_segment[r.first_entry + k] = static_cast<std::uint16_t>(j);
    }
    rel += r.length;
  }
  for (double e : chunk->segment_errors) chunk->max_error = std::max(chunk->max_error, e);
  const std::size_t count = std::max<std::size_t>(1, starts.size());
  chunk->buckets.assign(count, 0);
  chunk->bucket_scale = rel > 0.0 ? static_cast<double>(count) / rel : 0.0;
  std::size_t k = 0;
  for (std::size_t b = 0; b < count; ++b) {
    const double at = static_cast<double>(b) / std::max(chunk->bucket_scale, 1e-300);
    while (k + 1 < starts.size() && starts[k + 1] <= at) ++k;
    chunk->buckets[b] = static_cast<std::uint32_t>(k);
  }
}

// Builds the chunk from records copied from elsewhere (with their entries) and segments to measure.
struct ChunkMaker {
  const ArcLengthOptions& options;
  int max_depth;
  std::size_t* entries_total;
  std::shared_ptr<detail::PathChunk> chunk = std::make_shared<detail::PathChunk>();

  void copy_record(const detail::PathChunk& from, std::size_t j) {
    detail::SegmentRecord r = from.segments[j];
    const std::uint32_t first = r.first_entry;
    r.first_entry = static_cast<std::uint32_t>(chunk->entries.size());
    chunk->entries.insert(chunk->entries.end(), from.entries.begin() + first, from.entries.begin() + first + r.entry_count);
    chunk->segments.push_back(r);
    chunk->segment_errors.push_back(from.segment_errors[j]);
    *entries_total += r.entry_count;
  }
  bool measure(const BezierSegment& s) {
    detail::SegmentRecord r;
    double error = 0.0;
    if (!measure_segment(s, options, max_depth, &r, &chunk->entries, &error)) return false;
    chunk->segments.push_back(r);
    chunk->segment_errors.push_back(error);
    *entries_total += r.entry_count;
    return true;
  }
  std::shared_ptr<const detail::PathChunk> finish() {
    chunk->segments.shrink_to_fit();
    chunk->segment_errors.shrink_to_fit();
    chunk->entries.shrink_to_fit();
    index_chunk(chunk.get());
    std::shared_ptr<const detail::PathChunk> done = std::move(chunk);
    chunk = std::make_shared<detail::PathChunk>();
    return done;
  }
};

}  // namespace

ArcLengthTable::ArcLengthTable(const std::vector<BezierSegment>& segments, const ArcLengthOptions& options) {
  ArcLengthTable empty;
  Result<ArcLengthTable> built = replaced(empty, 0, 0, segments, options);
  if (built) {
    *this = std::move(built).value();
  } else {
    *this = ArcLengthTable();
    limit_exceeded_ = true;
  }
}

namespace {
Status refusal(const ArcLengthOptions& options, std::size_t segments, std::size_t entries, std::size_t segments_done,
               bool non_finite) {
  if (non_finite)
    return Status(ErrorCode::kOutOfRange, "",
                  "the length of segment " + std::to_string(segments_done - 1) + " overflows a double");
  return Status(ErrorCode::kLimitExceeded, "",
                "the arc-length table needs more than " + std::to_string(options.max_table_entries) +
                    " entries (ArcLengthOptions::max_table_entries): " +
                    (segments_done == 0 ? "at least " + std::to_string(segments) + ", one per segment"
                                        : std::to_string(entries) + " after " + std::to_string(segments_done) +
                                              " of " + std::to_string(segments) + " segments"));
}
}  // namespace

Result<ArcLengthTable> ArcLengthTable::build(const std::vector<BezierSegment>& segments, const ArcLengthOptions& options) {
  return replaced(ArcLengthTable(), 0, 0, segments, options);
}

Result<ArcLengthTable> ArcLengthTable::replaced(const ArcLengthTable& old, std::size_t first, std::size_t removed,
                                                const std::vector<BezierSegment>& inserted,
                                                const ArcLengthOptions& options) {
  const std::size_t old_count = old.segment_count();
  if (first > old_count || removed > old_count - first)
    return Status(ErrorCode::kOutOfRange, "",
                  "segments " + std::to_string(first) + " + " + std::to_string(removed) + " are past the table's " +
                      std::to_string(old_count));
  const std::size_t count = old_count - removed + inserted.size();
  if (count > options.max_table_entries) return refusal(options, count, count, 0, false);
  const int max_depth = max_depth_of(options);

  // The old chunks that hold [first, first + removed), or that `first` falls at the end of.
  std::size_t c_lo = 0, c_hi = 0;  // old chunks [c_lo, c_hi) are rebuilt
  if (!old.chunks_.empty()) {
    c_lo = static_cast<std::size_t>(std::upper_bound(old.chunk_first_.begin(), old.chunk_first_.end(), first) -
                                    old.chunk_first_.begin());
    c_lo = c_lo == 0 ? 0 : c_lo - 1;
    const std::size_t last = first + removed;  // the first kept segment after the range
    c_hi = static_cast<std::size_t>(std::upper_bound(old.chunk_first_.begin(), old.chunk_first_.end(),
                                                     removed == 0 ? first : last - 1) -
                                    old.chunk_first_.begin());
    c_hi = std::max(c_hi, c_lo + 1);
  }
  const std::size_t seg_lo = old.chunks_.empty() ? 0 : old.chunk_first_[c_lo];
  const std::size_t seg_hi = old.chunks_.empty() ? 0 : (c_hi < old.chunks_.size() ? old.chunk_first_[c_hi] : old_count);

  ArcLengthTable t;
  t.chunks_.reserve(old.chunks_.size() + 2 + inserted.size() / kChunkSegments);
  t.chunks_.assign(old.chunks_.begin(), old.chunks_.begin() + static_cast<std::ptrdiff_t>(c_lo));

  // The rebuilt run: old segments [seg_lo, first), the inserted ones, old [first + removed, seg_hi).
  const std::size_t run = (first - seg_lo) + inserted.size() + (seg_hi - first - removed);
  const std::size_t pieces = std::max<std::size_t>(1, (run + kChunkSegments - 1) / kChunkSegments);
  const std::size_t per_piece = run <= kChunkSplit ? run : (run + pieces - 1) / pieces;
  std::size_t entries_total = 0;
  for (std::size_t c = 0; c < c_lo; ++c) entries_total += old.chunks_[c]->entries.size();
  ChunkMaker maker{options, max_depth, &entries_total};
  std::size_t in_piece = 0;
  const auto flush_if_full = [&] {
    if (++in_piece == per_piece) {
      t.chunks_.push_back(maker.finish());
      in_piece = 0;
    }
  };
  const auto copy_old = [&](std::size_t segment) {
    const std::size_t c = static_cast<std::size_t>(
        std::upper_bound(old.chunk_first_.begin(), old.chunk_first_.end(), segment) - old.chunk_first_.begin() - 1);
    maker.copy_record(*old.chunks_[c], segment - old.chunk_first_[c]);
    flush_if_full();
  };
  for (std::size_t i = seg_lo; i < first; ++i) copy_old(i);
  for (std::size_t i = 0; i < inserted.size(); ++i) {
    if (!maker.measure(inserted[i])) return refusal(options, count, 0, first + i + 1, true);
    if (entries_total > options.max_table_entries) return refusal(options, count, entries_total, first + i + 1, false);
    flush_if_full();
  }
  for (std::size_t i = first + removed; i < seg_hi; ++i) copy_old(i);
  if (in_piece > 0) t.chunks_.push_back(maker.finish());
  t.chunks_.insert(t.chunks_.end(), old.chunks_.begin() + static_cast<std::ptrdiff_t>(c_hi), old.chunks_.end());
  if (count == 0) t.chunks_.clear();

  // Indices and prefixes: what does not depend on the changed segments is copied.
  t.chunk_first_.resize(t.chunks_.size());
  t.records_.reserve(count);
  t.records_.assign(old.records_.begin(), old.records_.begin() + static_cast<std::ptrdiff_t>(seg_lo));
  std::size_t next = 0;
  for (std::size_t c = 0; c < t.chunks_.size(); ++c) {
    t.chunk_first_[c] = static_cast<std::uint32_t>(next);
    next += t.chunks_[c]->segments.size();
  }
  for (std::size_t c = c_lo; c < t.chunks_.size(); ++c)
    for (const detail::SegmentRecord& r : t.chunks_[c]->segments) t.records_.push_back(&r);
  t.knot_distances_.reserve(count + 1);
  t.knot_distances_.assign(old.knot_distances_.begin(), old.knot_distances_.begin() + static_cast<std::ptrdiff_t>(first + 1));
  // One prefix sum in segment order, from the first changed segment: the same additions as a full build.
  double cumulative = t.knot_distances_[first];
  for (std::size_t i = first; i < count; ++i) {
    cumulative += t.records_[i]->length;
    t.knot_distances_.push_back(cumulative);
  }
  t.total_ = cumulative;
  if (!std::isfinite(t.total_)) return refusal(options, count, 0, count, true);
  for (const auto& chunk : t.chunks_) {
    t.subinterval_count_ += chunk->entries.size();
    t.max_speed_error_ = std::max(t.max_speed_error_, chunk->max_error);
  }
  if (t.subinterval_count_ > options.max_table_entries)
    return refusal(options, count, t.subinterval_count_, count, false);
  t.index_chunks();
  return t;
}

void ArcLengthTable::index_chunks() {
  // Bucket b covers distances [b / scale, (b + 1) / scale); it stores the chunk holding its start.
  const std::size_t count = std::max<std::size_t>(1, 2 * chunks_.size());
  chunk_buckets_.assign(count, 0);
  bucket_scale_ = total_ > 0.0 ? static_cast<double>(count) / total_ : 0.0;
  std::size_t c = 0;
  for (std::size_t b = 0; b < count; ++b) {
    const double at = static_cast<double>(b) / std::max(bucket_scale_, 1e-300);
    while (c + 1 < chunks_.size() && knot_distances_[chunk_first_[c + 1]] <= at) ++c;
    chunk_buckets_[b] = static_cast<std::uint32_t>(c);
  }
}

bool ArcLengthTable::shares_chunk(std::size_t c, const ArcLengthTable& other, std::size_t d) const noexcept {
  return c < chunks_.size() && d < other.chunks_.size() && chunks_[c] == other.chunks_[d];
}

std::size_t ArcLengthTable::memory_bytes() const noexcept {
  std::size_t bytes = records_.capacity() * sizeof(void*) + knot_distances_.capacity() * sizeof(double) +
                      chunks_.capacity() * (sizeof(chunks_[0]) + sizeof(std::uint32_t)) +
                      chunk_buckets_.capacity() * sizeof(std::uint32_t);
  for (const auto& chunk : chunks_) bytes += chunk->memory_bytes();
  return bytes;
}

namespace {

// u at `distance` on sub-interval `entry`, which starts at absolute distance `start` and whose u
// never passes `upper` (the next sub-interval's u0, or 1): its inverse map, clamped so u stays
// monotone in distance. The one evaluation every lookup (with or without a cursor) makes.
inline double subinterval_u(const detail::Subinterval& entry, double start, double upper, double distance) noexcept {
  const double sigma = std::clamp((distance - start) * entry.inv_length, 0.0, 1.0);
  const double* c = entry.c;
  const double value = entry.u0 + sigma * (c[0] + sigma * (c[1] + sigma * (c[2] + sigma * (c[3] + sigma * c[4]))));
  return std::clamp(value, entry.u0, upper);
}

// What a lookup reads of one chunk: its entries, and the knot distances from its first segment on
// (an entry's absolute start is its segment's knot distance plus its own relative start).
struct ChunkView {
  const detail::PathChunk* chunk;
  const double* knots;
  std::size_t first_segment;
  double start(std::size_t e) const noexcept { return knots[chunk->entry_segment[e]] + chunk->entries[e].start; }
  // The last entry whose start is <= distance, from one at or before it, or from a nearby one.
  std::size_t forward(double distance, std::size_t e) const noexcept {
    const std::size_t n = chunk->entries.size();
    while (e + 1 < n && start(e + 1) <= distance) ++e;
    return e;
  }
  std::size_t scan(double distance, std::size_t e) const noexcept {
    while (e > 0 && start(e) > distance) --e;
    return forward(distance, e);
  }
  void evaluate(std::size_t e, double distance, std::size_t* segment, double* u) const noexcept {
    const std::uint16_t local = chunk->entry_segment[e];
    *segment = first_segment + local;
    // Never past the next sub-interval's start (rounding), so u is monotone in distance.
    const bool last_of_segment = e + 1 == chunk->entries.size() || chunk->entry_segment[e + 1] != local;
    const double upper = last_of_segment ? 1.0 : chunk->entries[e + 1].u0;
    *u = subinterval_u(chunk->entries[e], start(e), upper, distance);
  }
};

}  // namespace

ArcLengthTable::Where ArcLengthTable::seed(double distance) const noexcept {
  const double scaled = distance * bucket_scale_;
  std::size_t c = chunk_buckets_[scaled < static_cast<double>(chunk_buckets_.size())
                                     ? static_cast<std::size_t>(scaled)
                                     : chunk_buckets_.size() - 1];
  while (c + 1 < chunks_.size() && knot_distances_[chunk_first_[c + 1]] <= distance) ++c;
  const detail::PathChunk& chunk = *chunks_[c];
  const ChunkView view{&chunk, knot_distances_.data() + chunk_first_[c], chunk_first_[c]};
  const double local = (distance - view.knots[0]) * chunk.bucket_scale;
  const std::size_t b = local < static_cast<double>(chunk.buckets.size()) ? static_cast<std::size_t>(std::max(local, 0.0))
                                                                         : chunk.buckets.size() - 1;
  return {c, view.scan(distance, chunk.buckets[b])};
}

void ArcLengthTable::evaluate(Where at, double distance, std::size_t* segment, double* u) const noexcept {
  const ChunkView view{chunks_[at.chunk].get(), knot_distances_.data() + chunk_first_[at.chunk], chunk_first_[at.chunk]};
  view.evaluate(at.entry, distance, segment, u);
}

void ArcLengthTable::locate(double distance, std::size_t* segment, double* u) const noexcept {
  if (chunks_.empty() || !(distance > 0.0)) {  // also NaN
    *segment = 0;
    *u = 0.0;
    return;
  }
  if (distance >= total_) {
    *segment = records_.size() - 1;
    *u = 1.0;
    return;
  }
  evaluate(seed(distance), distance, segment, u);
}

std::uint64_t detail::next_table_identity() noexcept {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

// Keeps entry `at` in the cursor with the distances it covers: from its start to the next entry's
// start in its chunk, or to the next chunk's first knot (the range the chunk search gives it).
void ArcLengthTable::remember(Where at, DistanceCursor* cursor) const noexcept {
  const detail::PathChunk& chunk = *chunks_[at.chunk];
  const ChunkView view{&chunk, knot_distances_.data() + chunk_first_[at.chunk], chunk_first_[at.chunk]};
  const std::size_t e = at.entry;
  const std::uint16_t local = chunk.entry_segment[e];
  const bool last_of_chunk = e + 1 == chunk.entries.size();
  const bool last_of_segment = last_of_chunk || chunk.entry_segment[e + 1] != local;
  cursor->table = identity_;
  cursor->entry = &chunk.entries[e];
  cursor->lo = view.start(e);
  cursor->hi = !last_of_chunk ? view.start(e + 1)
                              : (at.chunk + 1 < chunks_.size() ? knot_distances_[chunk_first_[at.chunk + 1]] : total_);
  cursor->upper = last_of_segment ? 1.0 : chunk.entries[e + 1].u0;
  cursor->segment = view.first_segment + local;
  cursor->curve = &chunk.segments[local].curve;
}

void ArcLengthTable::locate(double distance, DistanceCursor* cursor, std::size_t* segment, double* u) const noexcept {
  if (chunks_.empty() || !(distance > 0.0) || distance >= total_) {
    locate(distance, segment, u);
    return;
  }
  // Still in the sub-interval the cursor keeps: ChunkView::evaluate on it, from the kept values.
  if (cursor->table == identity_ && distance >= cursor->lo && distance < cursor->hi) {
    *segment = cursor->segment;
    *u = subinterval_u(*static_cast<const detail::Subinterval*>(cursor->entry), cursor->lo, cursor->upper, distance);
    return;
  }
  // The cursor's chunk still holds the distance when its entry starts at or before it and the next
  // chunk starts after it: scan from the entry. Otherwise (another table's cursor too) re-seed.
  const std::size_t c = cursor->chunk;
  if (c < chunks_.size()) {
    const ChunkView view{chunks_[c].get(), knot_distances_.data() + chunk_first_[c], chunk_first_[c]};
    const std::size_t e = cursor->subinterval;
    if (e < view.chunk->entries.size() && view.start(e) <= distance &&
        (c + 1 == chunks_.size() || distance < knot_distances_[chunk_first_[c + 1]])) {
      const std::size_t at = view.forward(distance, e);
      cursor->subinterval = static_cast<std::uint32_t>(at);
      remember({c, at}, cursor);
      view.evaluate(at, distance, segment, u);
      return;
    }
  }
  const Where at = seed(distance);
  cursor->chunk = static_cast<std::uint32_t>(at.chunk);
  cursor->subinterval = static_cast<std::uint32_t>(at.entry);
  remember(at, cursor);
  evaluate(at, distance, segment, u);
}

std::size_t ArcLengthTable::locate_run(const DistanceCursor& cursor, double first, double step, std::size_t begin,
                                       std::size_t end, double* u) const noexcept {
  if (cursor.table != identity_ || chunks_.empty()) return 0;
  const detail::Subinterval& entry = *static_cast<const detail::Subinterval*>(cursor.entry);
  // locate's cursor path takes the kept sub-interval only inside (0, L) and inside its range.
  const double lo = std::max(cursor.lo, 0.0), hi = std::min(cursor.hi, total_);
  std::size_t k = begin;
  for (; k < end; ++k) {
    const double distance = first + static_cast<double>(k) * step;
    if (!(distance > 0.0 && distance >= lo && distance < hi)) break;
    u[k - begin] = subinterval_u(entry, cursor.lo, cursor.upper, distance);
  }
  return k - begin;
}

void ArcLengthTable::locate_exact(double distance, std::size_t* segment, double* u) const noexcept {
  if (chunks_.empty() || !(distance > 0.0) || distance >= total_) {
    locate(distance, segment, u);
    return;
  }
  const Where at = seed(distance);
  evaluate(at, distance, segment, u);
  const detail::PathChunk& chunk = *chunks_[at.chunk];
  const detail::Subinterval& e = chunk.entries[at.entry];
  if (e.inv_length == 0.0) return;
  const detail::SegmentRecord& r = chunk.segments[chunk.entry_segment[at.entry]];
  const Hodograph h(r.curve);
  const bool last_of_segment = at.entry + 1 == r.first_entry + r.entry_count;
  const double upper = last_of_segment ? 1.0 : chunk.entries[at.entry + 1].u0;
  // One Newton step on f(u) = length(u0, u) - (distance - start), kept inside [u0, upper]. The
  // span is one short sub-interval where the speed is smooth, so 10-point Gauss-Legendre is exact
  // to rounding there.
  const double f = gauss_length(h, e.u0, *u) - (distance - (knot_distances_[*segment] + e.start));
  const double v = h.speed(*u);
  if (v > 0.0) *u = std::clamp(*u - f / v, e.u0, upper);
}

}  // namespace pathrail
