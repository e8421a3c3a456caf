// RailSet: the rails of one file, built together (build_rail_set(), rail_builder.hpp) so that a
// look-at rail finds its target rail and a follow rail the rail it follows. Immutable; const
// sampling is thread-safe and allocation-free.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pathrail/rail/baked_rail.hpp"

namespace pathrail {

class RailSet {
 public:
  const std::vector<BakedRail>& rails() const noexcept { return rails_; }
  /// Index of the rail with this name, or -1.
  int find(const std::string& name) const noexcept;
  /// Samples rail `index` at `time`, giving a look-at rail its target rail's position.
  RailSample sample(std::size_t index, double time, RailCursor* cursor = nullptr) const noexcept;
  /// Samples every rail at one time into `out` (size() == rails().size()).
  void sample_all(double time, RailSample* out, std::size_t out_size) const noexcept;

 private:
  friend class RailBuilderAccess;
  std::vector<BakedRail> rails_;
};

}  // namespace pathrail
