#include "pathrail/rail/rail_jobs.hpp"

#include "detail/prefetch.hpp"

namespace pathrail {

namespace {

void store(const TransformArraysF& soa, std::size_t k, const TransformF& t) noexcept {
  soa.px[k] = t.position.x;
  soa.py[k] = t.position.y;
  soa.pz[k] = t.position.z;
  soa.qx[k] = t.rotation.x;
  soa.qy[k] = t.rotation.y;
  soa.qz[k] = t.rotation.z;
  soa.qw[k] = t.rotation.w;
  soa.sx[k] = t.scale.x;
  soa.sy[k] = t.scale.y;
  soa.sz[k] = t.scale.z;
}

}  // namespace

bool RailTransformsJob::valid() const noexcept {
  const int outputs = (out ? 1 : 0) + (out_f ? 1 : 0) + (out_soa.complete() ? 1 : 0);
  if (outputs != 1) return false;
  if (set) return !rails && first <= set->rails().size() && count <= set->rails().size() - first;
  if (!rails && count > 0) return false;
  for (std::size_t k = 0; k < count; ++k)
    if (!rails[k]) return false;
  return true;
}

void RailTransformsJob::run(std::size_t begin, std::size_t end) const noexcept {
  // Rails far apart in memory each miss the cache several times over: ask for a rail's data a few
  // rails ahead, so that those loads overlap the samples in between.
  constexpr std::size_t kAhead = 8;
  auto rail_at = [this](std::size_t k) -> const BakedRail& { return set ? set->rails()[first + k] : *rails[k]; };
  for (std::size_t k = begin; k < end; ++k) {
    // The rail's own core a step before BakedRail::prefetch reads it.
    if (k + 2 * kAhead < end) detail::prefetch_object(&rail_at(k + 2 * kAhead));
    if (cursors && k + kAhead < end) rail_at(k + kAhead).prefetch(cursors[k + kAhead]);
    RailCursor* cursor = cursors ? &cursors[k] : nullptr;
    const Transform t = set ? set->transform_at(first + k, time, cursor) : rails[k]->transform_at(time, cursor);
    if (out) out[k] = t;
    else if (out_f) out_f[k] = t.to_float(origin);
    else store(out_soa, k, t.to_float(origin));
  }
}

bool RailTransformsJob::run() const noexcept {
  if (!valid()) return false;
  run(0, count);
  return true;
}

bool run_job(const RailTransformsJob& job, WorkerPool& pool, std::size_t grain) {
  if (!job.valid()) return false;
  pool.for_ranges(job.count, grain, [&job](std::size_t begin, std::size_t end) { job.run(begin, end); });
  return true;
}

void sample_transforms(const BakedRail& rail, const double* times, std::size_t count, Transform* out,
                       RailCursor* cursor) noexcept {
  for (std::size_t k = 0; k < count; ++k) out[k] = rail.transform_at(times[k], cursor);
}

void sample_transforms(const BakedRail& rail, const double* times, std::size_t count, TransformF* out,
                       const glm::dvec3& origin, RailCursor* cursor) noexcept {
  for (std::size_t k = 0; k < count; ++k) out[k] = rail.transform_at(times[k], cursor).to_float(origin);
}

void sample_transforms_at_distances(const BakedRail& rail, const double* distances, std::size_t count, Transform* out,
                                    RailCursor* cursor) noexcept {
  for (std::size_t k = 0; k < count; ++k) out[k] = rail.sample_at_distance(distances[k], cursor).transform;
}

void sample_transforms_at_distances(const BakedRail& rail, const double* distances, std::size_t count, TransformF* out,
                                    const glm::dvec3& origin, RailCursor* cursor) noexcept {
  for (std::size_t k = 0; k < count; ++k)
    out[k] = rail.sample_at_distance(distances[k], cursor).transform.to_float(origin);
}

}  // namespace pathrail
