// ArcLengthTable: the baked distance -> (segment, u) map that makes motion run at uniform speed.
//
// Each segment is cut into sub-intervals of u, adaptively (many where the speed |p'(u)| varies, as
// near the cusps of uniform Catmull-Rom on scattered points; few on smooth rails). On each
// sub-interval the inverse u(s) is a quintic Hermite interpolant matching u, du/ds = 1/|p'| and
// d2u/ds2 = -(p'.p'')/|p'|^4 at both ends (a monotone cubic where the quintic could turn back), so
// motion never goes backwards. Cumulative distances are in double and exact to quadrature accuracy;
// a bucket index over distance gives O(1) random access, and a caller-held cursor makes sequential
// frames O(1) too. The relative speed error |d(true arc length)/d(requested distance) - 1| is kept
// below the build tolerance where the depth cap allows (reported by max_speed_error()).
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <memory>
#include <vector>

#include "pathrail/path/bezier.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

struct SegmentLocation;

/// Options for building the table.
struct ArcLengthOptions {
  /// Target maximum relative speed error (default 1e-6). Smaller values cost more sub-intervals.
  double tolerance = 1e-6;
  /// Cap on sub-intervals per segment (a power of two; default 1024); where it binds, the achieved
  /// error is reported instead of the tolerance.
  int max_subintervals_per_segment = 1024;
  /// Cap on the whole table: sub-intervals over all segments (each about 70 bytes with its bucket;
  /// default 2^22 = 4,194,304, about 300 MB). Inclusive; a path that needs more is refused with
  /// kLimitExceeded (build()) rather than degraded, since each segment keeps its own cap above.
  std::size_t max_table_entries = std::size_t{1} << 22;
};

/// A caller-held hint for sequential lookups: keeps the last chunk and sub-interval. One per
/// camera/thread; valid for any table (a cursor from another table is simply re-seeded).
struct DistanceCursor {
  std::uint32_t chunk = 0;
  std::uint32_t subinterval = 0;  // within the chunk
  // The sub-interval last found, kept so that frames that stay in it read nothing else of the
  // table: valid while `table` is the identity of the table that filled it (each table has its
  // own, never reused, so a cursor from another table or an earlier edit is simply re-seeded).
  std::uint64_t table = 0;
  const void* entry = nullptr;  // the sub-interval (internal)
  const void* curve = nullptr;  // its segment's curve (what a batch prefetches)
  double lo = 0.0, hi = 0.0;    // the distances it covers, [lo, hi)
  double upper = 1.0;           // u never goes past it there
  std::size_t segment = 0;
};

namespace detail {
struct PathChunk;
/// A fresh identity for a table (never 0, never reused in a process).
std::uint64_t next_table_identity() noexcept;
/// One segment as a table stores it (inside a shared chunk). Internal; SegmentView reads `curve`.
struct SegmentRecord {
  BezierSegment curve;
  double length = 0.0;  // arc length of the segment
  std::uint32_t first_entry = 0, entry_count = 0;  // its sub-intervals, within its chunk
};
}  // namespace detail

/// The segments of a table (or a baked path), by index: a light view, valid while the table is.
class SegmentView {
 public:
  class iterator {
   public:
    using value_type = BezierSegment;
    using difference_type = std::ptrdiff_t;
    using reference = const BezierSegment&;
    using pointer = const BezierSegment*;
    using iterator_category = std::random_access_iterator_tag;
    iterator() = default;
    explicit iterator(const detail::SegmentRecord* const* at) noexcept : at_(at) {}
    reference operator*() const noexcept { return (*at_)->curve; }
    pointer operator->() const noexcept { return &**this; }
    iterator& operator++() noexcept { ++at_; return *this; }
    iterator operator++(int) noexcept { iterator old = *this; ++at_; return old; }
    iterator& operator--() noexcept { --at_; return *this; }
    iterator& operator+=(difference_type k) noexcept { at_ += k; return *this; }
    iterator operator+(difference_type k) const noexcept { return iterator(at_ + k); }
    iterator operator-(difference_type k) const noexcept { return iterator(at_ - k); }
    difference_type operator-(const iterator& o) const noexcept { return at_ - o.at_; }
    reference operator[](difference_type k) const noexcept { return *(*this + k); }
    bool operator==(const iterator& o) const noexcept { return at_ == o.at_; }
    bool operator!=(const iterator& o) const noexcept { return at_ != o.at_; }
    bool operator<(const iterator& o) const noexcept { return at_ < o.at_; }
   private:
    const detail::SegmentRecord* const* at_ = nullptr;
  };
  SegmentView() = default;
  SegmentView(const detail::SegmentRecord* const* records, std::size_t count) noexcept : records_(records), count_(count) {}
  std::size_t size() const noexcept { return count_; }
  bool empty() const noexcept { return count_ == 0; }
  const BezierSegment& operator[](std::size_t i) const noexcept { return records_[i]->curve; }
  const BezierSegment& front() const noexcept { return (*this)[0]; }
  const BezierSegment& back() const noexcept { return (*this)[count_ - 1]; }
  iterator begin() const noexcept { return iterator(records_); }
  iterator end() const noexcept { return iterator(records_ + count_); }
  /// A copy of the segments, for functions that take a vector.
  std::vector<BezierSegment> to_vector() const { return std::vector<BezierSegment>(begin(), end()); }

 private:
  const detail::SegmentRecord* const* records_ = nullptr;
  std::size_t count_ = 0;
};

/// The table also holds the segments it measures. It is laid out for edits: each segment's
/// sub-intervals are relative to the segment's start and depend on that segment alone; segments
/// are stored in immutable chunks that a table and its edited copies share; the distance to each
/// knot is one prefix sum. So replaced() measures only the segments it is given and redoes the
/// prefixes after them, and the result is bit for bit the table a full build of the new segments
/// gives (how segments are grouped into chunks changes no value).
class ArcLengthTable {
 public:
  ArcLengthTable() = default;
  /// Builds the table for these segments (all of them treated as moving curves; constant segments
  /// get zero length). When it would need more than options.max_table_entries sub-intervals it
  /// stops early and is left empty (length() 0, every lookup at segment 0, u = 0) with
  /// limit_exceeded() true; build() turns that into an error. So does a segment whose length is
  /// not finite.
  ArcLengthTable(const std::vector<BezierSegment>& segments, const ArcLengthOptions& options);
  /// The same, but a table over options.max_table_entries is kLimitExceeded (empty location; the
  /// message gives the limit and how far the build got) instead of an empty table, and a segment
  /// whose speed overflows a double (coordinates beyond about 1e150) is kOutOfRange.
  static Result<ArcLengthTable> build(const std::vector<BezierSegment>& segments, const ArcLengthOptions& options);
  /// `old` with its segments [first, first + removed) replaced by `inserted`: only the inserted
  /// segments are measured; the others' chunks are shared with `old`, which is left as it was.
  /// Bit for bit build() of the resulting segments. Errors as build(); first + removed must not
  /// pass old.segment_count() (kOutOfRange otherwise).
  static Result<ArcLengthTable> replaced(const ArcLengthTable& old, std::size_t first, std::size_t removed,
                                         const std::vector<BezierSegment>& inserted, const ArcLengthOptions& options);

  /// True when the constructor stopped at options.max_table_entries (the table is then empty).
  bool limit_exceeded() const noexcept { return limit_exceeded_; }

  /// The segments measured, and one of them (i < segment_count()).
  std::size_t segment_count() const noexcept { return records_.size(); }
  SegmentView segments() const noexcept { return SegmentView(records_.data(), records_.size()); }
  const BezierSegment& segment(std::size_t i) const noexcept { return records_[i]->curve; }
  /// Arc length of segment i alone (the prefix sums of these are knot_distances()).
  double segment_length(std::size_t i) const noexcept { return records_[i]->length; }

  /// Total length in world units.
  double length() const noexcept { return total_; }
  /// Arc length from the start to each knot: n + 1 values, the first 0 and the last length().
  const std::vector<double>& knot_distances() const noexcept { return knot_distances_; }
  /// Number of sub-intervals over all segments.
  std::size_t subinterval_count() const noexcept { return subinterval_count_; }
  /// Largest relative speed error the build measured at its check points (see the header comment).
  double max_speed_error() const noexcept { return max_speed_error_; }
  /// Bytes of table memory: sub-intervals, segment records (curve included), prefixes, indices.
  std::size_t memory_bytes() const noexcept;
  /// Number of storage chunks (for tests and the bench: edits share the untouched ones).
  std::size_t chunk_count() const noexcept { return chunks_.size(); }
  /// Whether chunk c of this table is the same object as chunk d of `other` (shared, not copied).
  bool shares_chunk(std::size_t c, const ArcLengthTable& other, std::size_t d) const noexcept;

  /// Distance in [0, length()] (clamped; NaN gives 0) -> (segment, u). 0 gives u = 0 of segment 0,
  /// length() gives u = 1 of the last segment, and a knot's cumulative distance gives u = 0 of the
  /// segment that starts there. O(1) through the bucket indices.
  void locate(double distance, std::size_t* segment, double* u) const noexcept;
  /// The same, starting from the cursor (O(1) for nearby distances) and updating it.
  void locate(double distance, DistanceCursor* cursor, std::size_t* segment, double* u) const noexcept;
  /// The same, refined by one safeguarded Newton step on the exact arc length (Gauss-Legendre from
  /// the sub-interval start), for about 1e-9 relative speed error at several times the cost.
  void locate_exact(double distance, std::size_t* segment, double* u) const noexcept;
  /// The batch form of locate(distance, cursor) inside the sub-interval the cursor keeps: for
  /// k = begin, begin + 1, ... while first + k * step lies in it (and k < end), u[k - begin] as
  /// locate would give it, bit for bit (the segment is cursor.segment). Returns how many; 0 when the
  /// cursor keeps nothing of this table.
  std::size_t locate_run(const DistanceCursor& cursor, double first, double step, std::size_t begin, std::size_t end,
                         double* u) const noexcept;
  /// Segment i's curve as the cursor kept it, when the cursor last found a sub-interval of segment i
  /// of this table (then it is segment(i) itself); null otherwise.
  const BezierSegment* cursor_segment(const DistanceCursor& cursor, std::size_t i) const noexcept {
    return cursor.table == identity_ && cursor.segment == i ? static_cast<const BezierSegment*>(cursor.curve) : nullptr;
  }

 private:
  struct Where {
    std::size_t chunk, entry;  // entry within the chunk
  };
  Where seed(double distance) const noexcept;
  void evaluate(Where at, double distance, std::size_t* segment, double* u) const noexcept;
  void index_chunks();
  void remember(Where at, DistanceCursor* cursor) const noexcept;

  // Identity for cursors: a copy shares the chunks (so the sub-intervals a cursor points at), and
  // a moved-from table is empty (never read through a cursor), so both may keep it.
  std::uint64_t identity_ = detail::next_table_identity();
  std::vector<std::shared_ptr<const detail::PathChunk>> chunks_;
  std::vector<std::uint32_t> chunk_first_;               // global index of each chunk's first segment
  std::vector<const detail::SegmentRecord*> records_;    // every segment's record, in its chunk
  std::vector<double> knot_distances_{0.0};
  std::vector<std::uint32_t> chunk_buckets_;  // distance bucket -> first chunk overlapping it
  double bucket_scale_ = 0.0;                 // buckets per unit distance
  double total_ = 0.0;
  double max_speed_error_ = 0.0;
  std::size_t subinterval_count_ = 0;
  bool limit_exceeded_ = false;
};

}  // namespace pathrail
