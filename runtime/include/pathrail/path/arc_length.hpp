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
  /// Cap on the whole table: sub-intervals over all segments (each about 76 bytes with its bucket;
  /// default 2^22 = 4,194,304, about 320 MB). Inclusive; a path that needs more is refused with
  /// kLimitExceeded (build()) rather than degraded, since each segment keeps its own cap above.
  std::size_t max_table_entries = std::size_t{1} << 22;
};

/// A caller-held hint for sequential lookups: keeps the last sub-interval. One per camera/thread;
/// valid for any table (a cursor from another table is simply re-seeded).
struct DistanceCursor {
  std::uint32_t subinterval = 0;
};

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

  /// True when the constructor stopped at options.max_table_entries (the table is then empty).
  bool limit_exceeded() const noexcept { return limit_exceeded_; }

  /// Total length in world units.
  double length() const noexcept { return total_; }
  /// Arc length from the start to each knot: n + 1 values, the first 0 and the last length().
  const std::vector<double>& knot_distances() const noexcept { return knot_distances_; }
  /// Number of sub-intervals over all segments.
  std::size_t subinterval_count() const noexcept { return starts_.size(); }
  /// Largest relative speed error the build measured at its check points (see the header comment).
  double max_speed_error() const noexcept { return max_speed_error_; }
  /// Bytes of table memory (sub-intervals and the bucket index).
  std::size_t memory_bytes() const noexcept;

  /// Distance in [0, length()] (clamped; NaN gives 0) -> (segment, u). 0 gives u = 0 of segment 0,
  /// length() gives u = 1 of the last segment, and a knot's cumulative distance gives u = 0 of the
  /// segment that starts there. O(1) through the bucket index.
  void locate(double distance, std::size_t* segment, double* u) const noexcept;
  /// The same, starting from the cursor (O(1) for nearby distances) and updating it.
  void locate(double distance, DistanceCursor* cursor, std::size_t* segment, double* u) const noexcept;
  /// The same, refined by one safeguarded Newton step on the exact arc length (Gauss-Legendre from
  /// the sub-interval start), for about 1e-9 relative speed error at several times the cost.
  void locate_exact(double distance, const std::vector<BezierSegment>& segments, std::size_t* segment,
                    double* u) const noexcept;

 private:
  struct Subinterval {
    double inv_length;     // 1 / (s1 - s0), 0 for an empty sub-interval
    double u0;             // segment parameter at the start
    double c[5];           // u(sigma) = u0 + sigma (c0 + sigma (c1 + ... c4)), sigma in [0, 1]
    std::uint32_t segment;
  };
  std::size_t find(double distance, std::size_t hint) const noexcept;
  void evaluate(std::size_t index, double distance, std::size_t* segment, double* u) const noexcept;

  std::vector<double> knot_distances_{0.0};
  std::vector<double> starts_;       // cumulative distance at each sub-interval start
  std::vector<Subinterval> entries_;
  std::vector<std::uint32_t> buckets_;  // first sub-interval overlapping each distance bucket
  double bucket_scale_ = 0.0;           // buckets per unit distance
  double total_ = 0.0;
  double max_speed_error_ = 0.0;
  std::size_t segment_count_ = 0;
  bool limit_exceeded_ = false;
  bool non_finite_ = false;  // a segment's speed overflows (then limit_exceeded_ too: the table is empty)
  std::size_t exceeded_entries_ = 0, exceeded_segments_ = 0;  // how far a refused build got, for build()'s message
};

}  // namespace pathrail
