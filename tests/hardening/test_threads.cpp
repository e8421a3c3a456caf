// Thread counts : the golden table's frames computed with 1, 2, 3 and 8 threads sharing
// the same const RailSets, split three ways (by rail with sample_frames, by frame ranges with
// per-thread cursors, by time with RailSet::sample_all), equal bit for bit to one thread's
// reference. `make test-tsan` runs this case under ThreadSanitizer (its name contains "Thread").
#include <cstring>
#include <thread>

#include "hardening_fixture.hpp"
#include "pathrail/rail/rail_batch.hpp"

using namespace pathrail;
using namespace hardening;

namespace {

struct Item {
  std::size_t set;
  std::size_t mode;
};

template <typename Work>
void run_threads(int count, Work work) {
  std::vector<std::thread> threads;
  for (int j = 0; j < count; ++j) threads.emplace_back([&work, j, count] { work(j, count); });
  for (std::thread& t : threads) t.join();
}

bool same_bits(const std::vector<RailSample>& a, const std::vector<RailSample>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(RailSample)) == 0;
}

// Times every rail of a set is sampled at together by sample_all.
constexpr std::size_t kCommonTimes = 48;
double common_time(std::size_t k) { return -0.5 + 0.137 * static_cast<double>(k); }

}  // namespace

TEST_SUITE("Determinism") {
  TEST_CASE("Thread counts 1, 2, 3 and 8 give bit-identical frames for every path kind and mode") {
    const std::vector<GoldenSet> sets = make_all_golden_sets();
    std::vector<Item> items;
    std::vector<std::vector<RailSample>> reference;
    for (std::size_t s = 0; s < sets.size(); ++s)
      for (std::size_t m = 0; m < kModeCount; ++m) {
        items.push_back({s, m});
        reference.push_back(reference_frames(sets[s].set, m));
      }
    // sample_all's reference: one sample per rail and time, single-threaded.
    std::vector<std::vector<RailSample>> all_reference(sets.size());
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const RailSet& set = sets[s].set;
      for (std::size_t k = 0; k < kCommonTimes; ++k)
        for (std::size_t r = 0; r < set.rails().size(); ++r) all_reference[s].push_back(set.sample(r, common_time(k), nullptr, SampleFields::kVelocities));
    }

    for (int threads : {1, 2, 3, 8}) {
      CAPTURE(threads);
      // 1. By rail: thread j takes items j, j + n, ... and samples each whole with sample_frames.
      std::vector<std::vector<RailSample>> by_rail(items.size(), std::vector<RailSample>(kFramesPerRail));
      run_threads(threads, [&](int j, int n) {
        for (std::size_t i = static_cast<std::size_t>(j); i < items.size(); i += static_cast<std::size_t>(n)) {
          const RailSet& set = sets[items[i].set].set;
          const BakedRail& rail = set.rails()[items[i].mode];
          RailCursor cursor;
          sample_frames(set, items[i].mode, frame_start(rail), frame_fps(rail), by_rail[i].data(), kFramesPerRail, &cursor, SampleFields::kVelocities);
        }
      });
      // 2. By frame range: thread j samples frames [j F / n, (j + 1) F / n) of every rail, with its
      // own cursor per rail (a cursor is per camera and thread).
      std::vector<std::vector<RailSample>> by_frames(items.size(), std::vector<RailSample>(kFramesPerRail));
      run_threads(threads, [&](int j, int n) {
        const std::size_t begin = kFramesPerRail * static_cast<std::size_t>(j) / static_cast<std::size_t>(n);
        const std::size_t end = kFramesPerRail * static_cast<std::size_t>(j + 1) / static_cast<std::size_t>(n);
        for (std::size_t i = 0; i < items.size(); ++i) {
          const RailSet& set = sets[items[i].set].set;
          const BakedRail& rail = set.rails()[items[i].mode];
          RailCursor cursor;
          for (std::size_t k = begin; k < end; ++k) by_frames[i][k] = set.sample(items[i].mode, frame_time(rail, k), &cursor, SampleFields::kVelocities);
        }
      });
      // 3. By time: thread j calls sample_all at times j, j + n, ... of every set.
      std::vector<std::vector<RailSample>> by_time(sets.size());
      for (std::size_t s = 0; s < sets.size(); ++s) by_time[s].resize(all_reference[s].size());
      run_threads(threads, [&](int j, int n) {
        for (std::size_t s = 0; s < sets.size(); ++s) {
          const std::size_t rails = sets[s].set.rails().size();
          for (std::size_t k = static_cast<std::size_t>(j); k < kCommonTimes; k += static_cast<std::size_t>(n))
            sets[s].set.sample_all(common_time(k), &by_time[s][k * rails], rails, SampleFields::kVelocities);
        }
      });

      for (std::size_t i = 0; i < items.size(); ++i) {
        CAPTURE(sets[items[i].set].label);
        CAPTURE(kModeNames[items[i].mode]);
        CHECK(same_bits(by_rail[i], reference[i]));
        CHECK(same_bits(by_frames[i], reference[i]));
        CHECK(hash_frames(by_rail[i]) == hash_frames(reference[i]));
      }
      for (std::size_t s = 0; s < sets.size(); ++s) {
        CAPTURE(sets[s].label);
        CHECK(same_bits(by_time[s], all_reference[s]));
      }
    }
  }
}
