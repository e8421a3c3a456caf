// Forward differencing against direct evaluation: within the documented bound in double and
// float, re-anchoring bounds the drift, and the measured drift over long runs (printed for the
// README).
#include <cmath>
#include <cstdio>
#include <vector>

#include "drawing_helpers.hpp"
#include "pathrail/tools/forward_difference.hpp"

using namespace pathrail;
using pathrail_test::Random;

namespace {
// Max over points and coordinates of |forward - direct|, direct in double.
template <typename Vec>
double drift(const BezierSegment& s, std::size_t steps, const ForwardDifferenceOptions& o) {
  std::vector<glm::dvec3> direct(steps + 1);
  std::vector<Vec> forward(steps + 1);
  evaluate_uniform(s, steps, direct.data());
  forward_difference(s, steps, o, forward.data());
  double worst = 0.0;
  for (std::size_t k = 0; k <= steps; ++k) worst = std::fmax(worst, pathrail_test::max_abs_diff(glm::dvec3(forward[k]), direct[k]));
  return worst;
}

const BezierSegment kUnit = {{glm::dvec3(0, 0, 0), glm::dvec3(0.3, 1.0, 0.2), glm::dvec3(0.9, -0.4, 0.7), glm::dvec3(1, 0.5, 0)}};
}  // namespace

TEST_SUITE("ForwardDifference") {
  TEST_CASE("direct uniform evaluation starts and ends exactly on the segment's end points") {
    std::vector<glm::dvec3> out(11);
    evaluate_uniform(kUnit, 10, out.data());
    CHECK(out[0] == kUnit.p[0]);
    CHECK(out[10] == kUnit.p[3]);
    CHECK_VEC3_NEAR(out[5], evaluate(kUnit, 0.5), 0.0);
    glm::dvec3 one;
    evaluate_uniform(kUnit, 0, &one);
    CHECK(one == kUnit.p[0]);
    std::vector<glm::dvec3> fd(1);
    forward_difference(kUnit, 0, {}, fd.data());
    CHECK(fd[0] == kUnit.p[0]);
  }

  TEST_CASE("forward differencing equals direct evaluation within the documented bound, double and float") {
    Random rng(6001);
    const int count = pathrail_test::property_count(100);
    for (int trial = 0; trial < count; ++trial) {
      const double extent = std::pow(10.0, pathrail_test::uniform(rng, -2.0, 4.0));
      const BezierSegment s = drawing_test::random_segment(rng, extent);
      for (std::size_t steps : {std::size_t{1}, std::size_t{7}, std::size_t{100}, std::size_t{5000}}) {
        for (std::size_t every : {std::size_t{0}, std::size_t{16}}) {
          ForwardDifferenceOptions o;
          o.reanchor_every = every;
          INFO("trial ", trial, " steps ", steps, " every ", every);
          const double d = drift<glm::dvec3>(s, steps, o);
          CHECK(d <= forward_difference_error_bound(s, steps, o, false));
          const double f = drift<glm::vec3>(s, steps, o);
          CHECK(f <= forward_difference_error_bound(s, steps, o, true));
        }
      }
    }
  }

  TEST_CASE("re-anchoring bounds float drift over long runs, and far from the origin") {
    ForwardDifferenceOptions plain, anchored;
    anchored.reanchor_every = 64;
    const std::size_t steps = 200000;
    const double loose = drift<glm::vec3>(kUnit, steps, plain);
    const double tight = drift<glm::vec3>(kUnit, steps, anchored);
    CHECK(tight <= forward_difference_error_bound(kUnit, steps, anchored, true));
    CHECK(tight * 100.0 < loose);  // measured: ~1e-7 vs ~3e-3
    // 1e4 units from the origin the float result keeps float's resolution there (work is relative).
    BezierSegment far = kUnit;
    for (glm::dvec3& p : far.p) p += glm::dvec3(1e4, -1e4, 1e4);
    CHECK(drift<glm::vec3>(far, 1000, anchored) <= forward_difference_error_bound(far, 1000, anchored, true));
  }

  TEST_CASE("measured drift of forward differencing at 10^3 .. 10^6 steps, float and double") {
    ForwardDifferenceOptions plain, anchored;
    anchored.reanchor_every = 64;
    for (std::size_t steps : {std::size_t{1000}, std::size_t{10000}, std::size_t{100000}, std::size_t{1000000}}) {
      const double d = drift<glm::dvec3>(kUnit, steps, plain);
      const double f = drift<glm::vec3>(kUnit, steps, plain);
      const double fa = drift<glm::vec3>(kUnit, steps, anchored);
      MESSAGE("steps ", steps, ": double ", d, " (bound ", forward_difference_error_bound(kUnit, steps, plain, false),
              "), float ", f, " (bound ", forward_difference_error_bound(kUnit, steps, plain, true), "), float re-anchored/64 ", fa);
      CHECK(d <= forward_difference_error_bound(kUnit, steps, plain, false));
      CHECK(f <= forward_difference_error_bound(kUnit, steps, plain, true));
      CHECK(fa <= forward_difference_error_bound(kUnit, steps, anchored, true));
    }
  }
}
