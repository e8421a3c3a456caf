// Batch sampling: many frames of one rail into a caller-provided span (fixed fps, start, count),
// or every rail of a set at one time (RailSet::sample_all). No allocation; const and thread-safe.
#pragma once

#include <cstddef>

#include "pathrail/rail/rail_set.hpp"

namespace pathrail {

/// Fills out[k] with the sample at time start + k / fps for k = 0 .. count-1 (fps > 0), using and
/// updating `cursor` when given. The samples equal RailSet::sample at the same times bit for bit.
void sample_frames(const RailSet& set, std::size_t rail, double start, double fps, RailSample* out, std::size_t count,
                   RailCursor* cursor = nullptr, SampleFields fields = SampleFields::kTransform) noexcept;

/// The same for a rail built on its own (a look-at target_rail needs a RailSet).
void sample_frames(const BakedRail& rail, double start, double fps, RailSample* out, std::size_t count,
                   RailCursor* cursor = nullptr, SampleFields fields = SampleFields::kTransform) noexcept;

}  // namespace pathrail
