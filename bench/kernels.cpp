// Compiled twice (see kernels.hpp); PATHRAIL_BENCH_NS names the copy.
#include "kernels.hpp"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>

#ifndef PATHRAIL_BENCH_NS
#error "define PATHRAIL_BENCH_NS (contract_fast or contract_off)"
#endif

#define PATHRAIL_KERNEL __attribute__((noinline, flatten))

namespace pathrail_bench {
namespace PATHRAIL_BENCH_NS {

namespace {

template <typename T>
inline void locate(std::size_t k, T scale, std::size_t segments, std::size_t* i, T* u) {
  const T t = static_cast<T>(k) * scale;
  std::size_t s = static_cast<std::size_t>(t);
  s = s < segments ? s : segments - 1;
  *i = s;
  *u = t - static_cast<T>(s);
}

template <typename T>
inline void glm_seq_impl(const glm::vec<3, T>* e, std::size_t segments, std::size_t count, glm::vec<3, T>* ring) {
  const T scale = static_cast<T>(segments) / static_cast<T>(count);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t i;
    T u;
    locate(k, scale, segments, &i, &u);
    ring[k & (kRing - 1)] = glm::catmullRom(e[i], e[i + 1], e[i + 2], e[i + 3], u);
  }
}

template <typename T>
inline void horner_seq_impl(const pathrail::PowerBasisPath<T>& path, std::size_t count, glm::vec<3, T>* ring) {
  const std::size_t segments = path.segment_count();
  const T scale = static_cast<T>(segments) / static_cast<T>(count);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t i;
    T u;
    locate(k, scale, segments, &i, &u);
    ring[k & (kRing - 1)] = path.position(i, u);
  }
}

template <typename T>
inline void batch_soa_impl(const pathrail::PowerBasisPath<T>& path, const T* u, std::size_t per_segment, T* ring) {
  const std::size_t segments = path.segment_count();
  for (std::size_t s = 0; s < segments; ++s) {
    T* slot = ring + 3 * kBatchSlotSize * (s & (kBatchSlots - 1));
    path.evaluate(s, u, per_segment, slot, slot + kBatchSlotSize, slot + 2 * kBatchSlotSize);
  }
}

template <typename T>
inline void batch_aos_impl(const pathrail::PowerBasisPath<T>& path, const T* u, std::size_t per_segment,
                           glm::vec<3, T>* ring) {
  const std::size_t segments = path.segment_count();
  for (std::size_t s = 0; s < segments; ++s) path.evaluate(s, u, per_segment, ring + kBatchSlotSize * (s & (kBatchSlots - 1)));
}

}  // namespace

PATHRAIL_KERNEL void glm_seq(const glm::vec3* e, std::size_t segments, std::size_t count, glm::vec3* ring) {
  glm_seq_impl(e, segments, count, ring);
}
PATHRAIL_KERNEL void glm_seq(const glm::dvec3* e, std::size_t segments, std::size_t count, glm::dvec3* ring) {
  glm_seq_impl(e, segments, count, ring);
}
PATHRAIL_KERNEL void horner_seq(const pathrail::PowerBasisPath<float>& path, std::size_t count, glm::vec3* ring) {
  horner_seq_impl(path, count, ring);
}
PATHRAIL_KERNEL void horner_seq(const pathrail::PowerBasisPath<double>& path, std::size_t count, glm::dvec3* ring) {
  horner_seq_impl(path, count, ring);
}
PATHRAIL_KERNEL void batch_soa(const pathrail::PowerBasisPath<float>& path, const float* u, std::size_t per_segment,
                               float* ring) {
  batch_soa_impl(path, u, per_segment, ring);
}
PATHRAIL_KERNEL void batch_soa(const pathrail::PowerBasisPath<double>& path, const double* u, std::size_t per_segment,
                               double* ring) {
  batch_soa_impl(path, u, per_segment, ring);
}
PATHRAIL_KERNEL void batch_aos(const pathrail::PowerBasisPath<float>& path, const float* u, std::size_t per_segment,
                               glm::vec3* ring) {
  batch_aos_impl(path, u, per_segment, ring);
}
PATHRAIL_KERNEL void batch_aos(const pathrail::PowerBasisPath<double>& path, const double* u, std::size_t per_segment,
                               glm::dvec3* ring) {
  batch_aos_impl(path, u, per_segment, ring);
}

}  // namespace PATHRAIL_BENCH_NS
}  // namespace pathrail_bench
