// Flush-to-zero : engines often run with the SSE control flags FTZ (results that would be
// denormal become 0) and DAZ (denormal inputs read as 0). For inputs in the normal range, baking
// and sampling give the same bits with them on as off, for every path kind and orientation mode,
// and so do the float batch evaluator and forward differencing. Skipped where there is no MXCSR.
#include <cstring>
#include <vector>

#include "hardening_fixture.hpp"
#include "pathrail/path/batch_eval.hpp"
#include "pathrail/tools/forward_difference.hpp"
#include "pathrail/path/path_builder.hpp"
#include "random_paths.hpp"

#if defined(__SSE2__) && (defined(__x86_64__) || defined(__i386__))
#include <xmmintrin.h>
#define HARDENING_HAVE_MXCSR 1
#else
#define HARDENING_HAVE_MXCSR 0
#endif

using namespace pathrail;
using namespace hardening;

namespace {

#if HARDENING_HAVE_MXCSR
constexpr unsigned kFlushToZero = 0x8000u;     // MXCSR.FTZ
constexpr unsigned kDenormalsAreZero = 0x0040u;  // MXCSR.DAZ

/// Sets FTZ and DAZ on or off for this thread for its lifetime; restores the previous MXCSR.
class ScopedFlushToZero {
 public:
  explicit ScopedFlushToZero(bool on) : saved_(_mm_getcsr()) {
    const unsigned cleared = saved_ & ~(kFlushToZero | kDenormalsAreZero);
    _mm_setcsr(on ? cleared | kFlushToZero | kDenormalsAreZero : cleared);
  }
  ~ScopedFlushToZero() { _mm_setcsr(saved_); }
  ScopedFlushToZero(const ScopedFlushToZero&) = delete;
  ScopedFlushToZero& operator=(const ScopedFlushToZero&) = delete;

 private:
  unsigned saved_;
};

// A product that underflows to a denormal: 0 when FTZ is on (proves the flag took effect).
double denormal_product() {
  volatile double tiny = 1e-300, scale = 1e-10;
  return tiny * scale;
}

struct Frames {
  std::vector<std::vector<RailSample>> rails;  // set-major, kModeCount per set
};

// Bakes and samples the whole golden table with the flags as given (baking included: an engine
// may build rails on a thread that runs with FTZ on).
Frames golden_frames(bool flush) {
  ScopedFlushToZero mode(flush);
  Frames f;
  for (const GoldenSet& g : make_all_golden_sets())
    for (std::size_t m = 0; m < kModeCount; ++m) f.rails.push_back(reference_frames(g.set, m));
  return f;
}
#endif

}  // namespace

TEST_SUITE("Determinism") {
  TEST_CASE("flush-to-zero and denormals-are-zero on or off give the same bits") {
#if !HARDENING_HAVE_MXCSR
    MESSAGE("no SSE MXCSR on this platform: skipped");
#else
    const unsigned before = _mm_getcsr();
    {
      ScopedFlushToZero on(true);
      CHECK(denormal_product() == 0.0);
      CHECK((_mm_getcsr() & (kFlushToZero | kDenormalsAreZero)) == (kFlushToZero | kDenormalsAreZero));
    }
    CHECK(_mm_getcsr() == before);  // restored
    {
      ScopedFlushToZero off(false);
      CHECK(denormal_product() > 0.0);
    }

    const Frames off = golden_frames(false);
    const Frames on = golden_frames(true);
    REQUIRE(off.rails.size() == on.rails.size());
    REQUIRE(off.rails.size() == 2 * kKindCaseCount * kModeCount);
    for (std::size_t i = 0; i < off.rails.size(); ++i) {
      CAPTURE(i / kModeCount);  // the set: kind-major, open before closed (hardening_fixture.hpp)
      CAPTURE(kModeNames[i % kModeCount]);
      CHECK(std::memcmp(off.rails[i].data(), on.rails[i].data(), off.rails[i].size() * sizeof(RailSample)) == 0);
    }
    CHECK(_mm_getcsr() == before);
#endif
  }

  TEST_CASE("flush-to-zero on or off: the float batch evaluator and forward differencing give the same bits") {
#if !HARDENING_HAVE_MXCSR
    MESSAGE("no SSE MXCSR on this platform: skipped");
#else
    pathrail_test::Random rng(77);
    for (int trial = 0; trial < pathrail_test::property_count(20); ++trial) {
      const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                                PathKind::kLinear};
      const RawPath raw = pathrail_test::random_raw_path(rng, kinds[trial % 5], 3, 8);
      Result<BakedPath> baked = build_path(raw);
      REQUIRE(baked.ok());
      std::vector<float> u(64);
      for (std::size_t k = 0; k < u.size(); ++k) u[k] = static_cast<float>(k) / 63.0f;
      auto evaluate = [&](bool flush) {
        ScopedFlushToZero mode(flush);
        const PowerBasisPath<float> pf(*baked);
        const PowerBasisPath<double> pd(*baked);
        std::vector<float> out;
        std::vector<float> x(u.size()), y(u.size()), z(u.size());
        std::vector<double> du(u.begin(), u.end()), xd(u.size()), yd(u.size()), zd(u.size());
        for (std::size_t s = 0; s < pf.segment_count(); ++s) {
          pf.evaluate(s, u.data(), u.size(), x.data(), y.data(), z.data());
          out.insert(out.end(), x.begin(), x.end());
          out.insert(out.end(), y.begin(), y.end());
          out.insert(out.end(), z.begin(), z.end());
          pd.evaluate(s, du.data(), du.size(), xd.data(), yd.data(), zd.data());
          for (std::size_t k = 0; k < u.size(); ++k) {
            double v[3] = {xd[k], yd[k], zd[k]};
            float bits[6];
            std::memcpy(bits, v, sizeof(bits));
            out.insert(out.end(), bits, bits + 6);
          }
          std::vector<glm::vec3> fd(200);
          forward_difference(baked->segments()[s], 199, ForwardDifferenceOptions{}, fd.data());
          for (const glm::vec3& p : fd) out.insert(out.end(), {p.x, p.y, p.z});
        }
        return out;
      };
      const std::vector<float> off = evaluate(false), on = evaluate(true);
      REQUIRE(off.size() == on.size());
      CHECK(std::memcmp(off.data(), on.data(), off.size() * sizeof(float)) == 0);
    }
#endif
  }
}
