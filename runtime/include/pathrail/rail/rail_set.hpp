// RailSet: the rails of one file (all, or those asked for and the rails they depend on), built
// together (build_rail_set(), rail_builder.hpp) so that a look-at rail finds its target rail and a
// follow rail the rail it follows. Each distinct path is baked once and shared by its rails, with
// one rotation-minimizing frame table per path. Immutable; const sampling is thread-safe and
// allocation-free.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "pathrail/rail/baked_rail.hpp"

namespace pathrail {

class RailSet {
 public:
  /// The rails built, in file order.
  const std::vector<BakedRail>& rails() const noexcept { return rails_; }
  /// Index in the file's rails of rails()[i] (i itself when every rail was built).
  std::size_t file_index(std::size_t i) const noexcept { return file_indices_[i]; }
  /// The distinct baked paths the rails use, each once, in file order; every rail's shared_path()
  /// is one of them.
  const std::vector<std::shared_ptr<const BakedPath>>& paths() const noexcept { return paths_; }
  /// Index (in rails()) of the first rail with this name, or -1.
  int find(const std::string& name) const noexcept;
  /// Samples rail `index` at `time`, giving a look-at rail its target rail's position (and, when
  /// the angular velocity is asked for, the target's motion).
  RailSample sample(std::size_t index, double time, RailCursor* cursor = nullptr,
                    SampleFields fields = SampleFields::kTransform) const noexcept;
  /// The transform of rail `index` at `time`, as sample(index, time).transform.
  Transform transform_at(std::size_t index, double time, RailCursor* cursor = nullptr) const noexcept;
  /// Samples every rail at one time into `out` (size() == rails().size()).
  void sample_all(double time, RailSample* out, std::size_t out_size,
                  SampleFields fields = SampleFields::kTransform) const noexcept;

 private:
  friend class RailBuilderAccess;
  std::vector<BakedRail> rails_;
  std::vector<std::size_t> file_indices_;
  std::vector<std::shared_ptr<const BakedPath>> paths_;
};

}  // namespace pathrail
