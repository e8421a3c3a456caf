#include "pathrail/rail/rail_set.hpp"

#include "pathrail/core/assert.hpp"

namespace pathrail {

int RailSet::find(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < rails_.size(); ++i)
    if (rails_[i].name() == name) return static_cast<int>(i);
  return -1;
}

RailSample RailSet::sample(std::size_t index, double time, RailCursor* cursor, SampleFields fields) const noexcept {
  PATHRAIL_ASSERT(index < rails_.size(), "rail index out of range");
  const BakedRail& rail = rails_[index];
  if (rail.target_rail_index() >= 0) {
    return rail.sample_impl(time, cursor, nullptr, &rails_[static_cast<std::size_t>(rail.target_rail_index())],
                            fields);
  }
  return rail.sample(time, cursor, nullptr, fields);
}

Transform RailSet::transform_at(std::size_t index, double time, RailCursor* cursor) const noexcept {
  PATHRAIL_ASSERT(index < rails_.size(), "rail index out of range");
  const BakedRail& rail = rails_[index];
  if (rail.target_rail_index() >= 0) {
    const glm::dvec3 target = rails_[static_cast<std::size_t>(rail.target_rail_index())].position_at(time);
    return rail.transform_at(time, cursor, &target);
  }
  return rail.transform_at(time, cursor);
}

void RailSet::sample_all(double time, RailSample* out, std::size_t out_size, SampleFields fields) const noexcept {
  PATHRAIL_ASSERT(out_size >= rails_.size(), "output span too small");
  for (std::size_t i = 0; i < rails_.size() && i < out_size; ++i) out[i] = sample(i, time, nullptr, fields);
}

}  // namespace pathrail
