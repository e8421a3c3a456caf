#include "pathrail/rail/rail_batch.hpp"

namespace pathrail {

void sample_frames(const RailSet& set, std::size_t rail, double start, double fps, RailSample* out, std::size_t count,
                   RailCursor* cursor, SampleFields fields) noexcept {
  PATHRAIL_ASSERT(fps > 0.0, "fps must be positive");
  RailCursor local;
  RailCursor* c = cursor ? cursor : &local;
  for (std::size_t k = 0; k < count; ++k) out[k] = set.sample(rail, start + static_cast<double>(k) / fps, c, fields);
}

void sample_frames(const BakedRail& rail, double start, double fps, RailSample* out, std::size_t count,
                   RailCursor* cursor, SampleFields fields) noexcept {
  PATHRAIL_ASSERT(fps > 0.0, "fps must be positive");
  RailCursor local;
  RailCursor* c = cursor ? cursor : &local;
  for (std::size_t k = 0; k < count; ++k) out[k] = rail.sample(start + static_cast<double>(k) / fps, c, nullptr, fields);
}

}  // namespace pathrail
