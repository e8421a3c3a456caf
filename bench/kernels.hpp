// Raw-evaluation kernels, compiled twice from kernels.cpp with -O3 -mavx2 -mfma: once with
// -ffp-contract=fast (namespace contract_fast) and once with -ffp-contract=off (contract_off).
// Every kernel is noinline and flatten, so glm's and PowerBasisPath's inline code is inlined into
// it with that object's own flags (no ODR merging of the two builds).
//
// Each kernel evaluates `count` samples over the whole path and writes them to a ring buffer that
// stays in L1, so stores count and nothing can be optimized away.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>

#include "pathrail/path/batch_eval.hpp"

namespace pathrail_bench {

inline constexpr std::size_t kRing = 4096;        // entries of a per-call ring buffer (power of two)
inline constexpr std::size_t kBatchSlots = 8;     // segment slots of a batch ring buffer
inline constexpr std::size_t kBatchSlotSize = 128;  // entries per slot (>= samples per segment)

#define PATHRAIL_BENCH_KERNELS(ns)                                                                                   \
  namespace ns {                                                                                                     \
  /* Per call, parameter t = k n / count swept over the path: segment floor(t), u = t - segment. */                 \
  void glm_seq(const glm::vec3* extended, std::size_t segments, std::size_t count, glm::vec3* ring);                \
  void glm_seq(const glm::dvec3* extended, std::size_t segments, std::size_t count, glm::dvec3* ring);              \
  void horner_seq(const pathrail::PowerBasisPath<float>& path, std::size_t count, glm::vec3* ring);                 \
  void horner_seq(const pathrail::PowerBasisPath<double>& path, std::size_t count, glm::dvec3* ring);               \
  /* Segment-major batch: u[0 .. per_segment) on every segment, x/y/z arrays (SoA) or glm vectors (AoS). */         \
  void batch_soa(const pathrail::PowerBasisPath<float>& path, const float* u, std::size_t per_segment, float* ring); \
  void batch_soa(const pathrail::PowerBasisPath<double>& path, const double* u, std::size_t per_segment,            \
                 double* ring);                                                                                      \
  void batch_aos(const pathrail::PowerBasisPath<float>& path, const float* u, std::size_t per_segment,              \
                 glm::vec3* ring);                                                                                   \
  void batch_aos(const pathrail::PowerBasisPath<double>& path, const double* u, std::size_t per_segment,            \
                 glm::dvec3* ring);                                                                                  \
  }

PATHRAIL_BENCH_KERNELS(contract_fast)
PATHRAIL_BENCH_KERNELS(contract_off)

}  // namespace pathrail_bench
