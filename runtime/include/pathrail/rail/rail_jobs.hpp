// Engine-shaped batches of rail transforms: many rails at one time (a frame of a scene), one rail at
// many times or distances; double or float, arrays of structures (Transform, TransformF) or float
// structures of arrays (TransformArraysF). No allocation; each output item is the rail's
// transform_at (or its to_float) bit for bit, whatever the batch size, range split or thread count.
//
// RailTransformsJob is the unit an engine's scheduler runs (in the style of ozz-animation's jobs):
// it describes one frame's work over a range of rails and samples any sub-range on any thread;
// run_job() spreads it over a WorkerPool.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>

#include "pathrail/core/transform.hpp"
#include "pathrail/core/worker_pool.hpp"
#include "pathrail/rail/rail_set.hpp"

namespace pathrail {

/// Float transforms as ten arrays (structure of arrays), each of at least the batch's count.
struct TransformArraysF {
  float* px = nullptr;
  float* py = nullptr;
  float* pz = nullptr;
  float* qx = nullptr;
  float* qy = nullptr;
  float* qz = nullptr;
  float* qw = nullptr;
  float* sx = nullptr;
  float* sy = nullptr;
  float* sz = nullptr;
  bool complete() const noexcept { return px && py && pz && qx && qy && qz && qw && sx && sy && sz; }
};

/// One frame's transforms of `count` rails at `time`. The rails are those of `set` from `first`
/// on (a look-at rail then looks at its target rail), or, without a set, `rails[0 .. count)` (a rail
/// that looks at another rail looks at its fixed target there: use a set for those). Exactly one
/// output: `out` (double), `out_f` or `out_soa` (float, positions relative to `origin`). `cursors`,
/// when given, holds one cursor per rail (sequential frames then cost O(1) per rail); a range's
/// cursors are only touched by the thread running it.
struct RailTransformsJob {
  const RailSet* set = nullptr;
  std::size_t first = 0;
  const BakedRail* const* rails = nullptr;
  std::size_t count = 0;
  double time = 0.0;
  glm::dvec3 origin{0.0};
  RailCursor* cursors = nullptr;
  Transform* out = nullptr;
  TransformF* out_f = nullptr;
  TransformArraysF out_soa;

  /// Whether the job is complete and consistent: rails from a set (first + count within it) or an
  /// array (no null rail), and exactly one output.
  bool valid() const noexcept;
  /// Samples rails [begin, end) of the job (end <= count) into their output slots. The job must be
  /// valid. Ranges may run at once on different threads.
  void run(std::size_t begin, std::size_t end) const noexcept;
  /// Samples every rail; false (nothing written) when the job is not valid.
  bool run() const noexcept;
};

/// Runs a job over the pool's threads, in ranges of `grain` rails; false (nothing written) when the
/// job is not valid. The output is the same bit for bit as job.run().
bool run_job(const RailTransformsJob& job, WorkerPool& pool, std::size_t grain = 256);

/// One rail at many times: out[k] = rail.transform_at(times[k], cursor) (float: to_float(origin)).
/// With a cursor, times in increasing order cost O(1) each.
void sample_transforms(const BakedRail& rail, const double* times, std::size_t count, Transform* out,
                       RailCursor* cursor = nullptr) noexcept;
void sample_transforms(const BakedRail& rail, const double* times, std::size_t count, TransformF* out,
                       const glm::dvec3& origin = glm::dvec3(0.0), RailCursor* cursor = nullptr) noexcept;
/// One rail at many distances along its path: out[k] = rail.sample_at_distance(distances[k]).transform.
void sample_transforms_at_distances(const BakedRail& rail, const double* distances, std::size_t count, Transform* out,
                                    RailCursor* cursor = nullptr) noexcept;
void sample_transforms_at_distances(const BakedRail& rail, const double* distances, std::size_t count, TransformF* out,
                                    const glm::dvec3& origin = glm::dvec3(0.0), RailCursor* cursor = nullptr) noexcept;

}  // namespace pathrail
