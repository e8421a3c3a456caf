// The storage unit of an arc-length table: a run of segments with their sub-intervals and a small
// index. Immutable once built and shared (std::shared_ptr<const PathChunk>) between a table and
// the tables edited from it, so an edit copies only the chunks it touches.
#pragma once

#include <cstdint>
#include <vector>

#include "pathrail/path/arc_length.hpp"

namespace pathrail::detail {

/// One piece of a segment's inverse u(s): sigma = (s - start) * inv_length in [0, 1],
/// u = u0 + sigma (c0 + sigma (c1 + ... c4)). `start` is relative to the segment's start, so the
/// entry depends on its segment alone.
struct Subinterval {
  double start = 0.0;
  double inv_length = 0.0;  // 0 for an empty sub-interval
  double u0 = 0.0;
  double c[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
};

struct PathChunk {
  std::vector<SegmentRecord> segments;
  std::vector<double> segment_errors;       // the build's largest speed error on each segment
  std::vector<Subinterval> entries;         // every segment's, in order
  std::vector<std::uint16_t> entry_segment; // the chunk's segment of each entry
  std::vector<std::uint32_t> buckets;       // distance from the chunk's start -> entry (a hint)
  double bucket_scale = 0.0;
  double max_error = 0.0;

  std::size_t memory_bytes() const noexcept {
    return sizeof(PathChunk) + segments.capacity() * sizeof(SegmentRecord) + segment_errors.capacity() * sizeof(double) +
           entries.capacity() * sizeof(Subinterval) + entry_segment.capacity() * sizeof(std::uint16_t) +
           buckets.capacity() * sizeof(std::uint32_t);
  }
};

}  // namespace pathrail::detail
