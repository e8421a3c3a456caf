// The lean sampling API over the golden table (every path kind, open and closed, every orientation
// mode, roll/scale/yfov keys, a look-at target rail): the default sample computes no velocities and
// gives the same transform as a full one bit for bit; transform_at, the float forms, sampling by
// distance and ratio, the batch functions and the frame job (on worker pools of 1, 2 and 3
// threads) all give what a single sample gives, bit for bit. The pool's cases run under
// ThreadSanitizer (their names contain "Thread").
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>

#include "hardening_fixture.hpp"
#include "pathrail/rail/rail_jobs.hpp"

using namespace pathrail;
using namespace hardening;

namespace {

template <typename T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool same_transform(const Transform& a, const Transform& b) {
  return same_bits(a.position, b.position) && same_bits(a.rotation, b.rotation) && same_bits(a.scale, b.scale);
}

bool same_transform(const TransformF& a, const TransformF& b) {
  return same_bits(a.position, b.position) && same_bits(a.rotation, b.rotation) && same_bits(a.scale, b.scale);
}

// The rotation vector of b a^-1 over dt (world axis times rate).
glm::dvec3 rotation_rate(const glm::dquat& a, const glm::dquat& b, double dt) {
  glm::dquat d = glm::normalize(b * glm::conjugate(a));
  if (d.w < 0.0) d = -d;
  const double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  const double angle = 2.0 * std::atan2(s, d.w);
  return s > 0.0 ? glm::dvec3(d.x, d.y, d.z) * (angle / s / dt) : glm::dvec3(0.0);
}

constexpr std::size_t kFrames = 40;  // frames per rail (of the golden table's 160)

const std::vector<GoldenSet>& sets() {
  static const std::vector<GoldenSet> all = make_all_golden_sets();
  return all;
}

}  // namespace

TEST_SUITE("SamplingApi") {
  TEST_CASE("the default sample computes no velocity; fields add exactly the ones asked for") {
    for (const GoldenSet& g : sets()) {
      for (std::size_t r = 0; r < g.set.rails().size(); ++r) {
        const BakedRail& rail = g.set.rails()[r];
        RailCursor cursor;
        for (std::size_t k = 0; k < kFrames; ++k) {
          const double t = frame_time(rail, k * 4);
          const RailSample lean = g.set.sample(r, t, &cursor);
          const RailSample full = g.set.sample(r, t, nullptr, SampleFields::kVelocities);
          const RailSample linear = g.set.sample(r, t, nullptr, SampleFields::kVelocity);
          const RailSample angular = g.set.sample(r, t, nullptr, SampleFields::kAngularVelocity);
          INFO(g.label, " rail ", r, " t = ", t);
          CHECK(same_transform(lean.transform, full.transform));
          CHECK(same_bits(lean.distance, full.distance));
          CHECK((same_bits(lean.yfov, full.yfov) && lean.znear == full.znear && lean.zfar == full.zfar));
          CHECK(lean.velocity == glm::dvec3(0.0));
          CHECK(lean.angular_velocity == glm::dvec3(0.0));
          CHECK(same_bits(linear.velocity, full.velocity));
          CHECK(linear.angular_velocity == glm::dvec3(0.0));
          CHECK(same_bits(angular.angular_velocity, full.angular_velocity));
          CHECK(angular.velocity == glm::dvec3(0.0));
        }
      }
    }
  }

  TEST_CASE("the closed-form angular velocity matches a finite difference of the rotations") {
    // Every rmf, tangent and look-at rail of the table (roll keys, loops with a closing twist, a
    // look-at target rail), at times inside the motion; skipped where the rate jumps (a knot of a
    // path that is only C1 there, a wrap, the ends), which the two one-sided differences reveal.
    double worst = 0.0;
    std::size_t compared = 0, skipped = 0;
    for (const GoldenSet& g : sets()) {
      for (std::size_t r = 0; r < g.set.rails().size(); ++r) {
        const BakedRail& rail = g.set.rails()[r];
        const OrientationMode mode = rail.orientation_mode();
        if (mode == OrientationMode::kKeys || !(rail.duration() > 0.0)) continue;
        const double h = 1e-6 * std::max(1.0, rail.duration());
        for (std::size_t k = 1; k < 60; ++k) {
          const double t = rail.start_time() + rail.duration() * static_cast<double>(k) / 60.0;
          const RailSample s = g.set.sample(r, t, nullptr, SampleFields::kAngularVelocity);
          const glm::dquat a = g.set.sample(r, t - h).transform.rotation, b = g.set.sample(r, t + h).transform.rotation;
          const glm::dvec3 central = rotation_rate(a, b, 2 * h);
          const glm::dvec3 before = rotation_rate(a, s.transform.rotation, h);
          const glm::dvec3 after = rotation_rate(s.transform.rotation, b, h);
          const double scale = 1.0 + glm::length(central);
          if (glm::length(after - before) > 1e-4 * scale) {
            ++skipped;
            continue;
          }
          ++compared;
          const double error = glm::length(s.angular_velocity - central) / scale;
          worst = std::max(worst, error);
          INFO(g.label, " rail ", r, " t = ", t);
          CHECK(error <= 2e-4);  // worst 1.1e-4: a profile timing's speed kinks blur the difference
        }
      }
    }
    MESSAGE("closed-form angular velocity vs central difference: ", compared, " samples, worst relative ", worst,
            " (", skipped, " at jumps skipped)");
    CHECK(compared > 10 * skipped);
  }

  TEST_CASE("transform_at and transform_at_f are the sample's transform, bit for bit") {
    const glm::dvec3 origin(1e5, -3.0, 2.5e4);
    for (const GoldenSet& g : sets()) {
      for (std::size_t r = 0; r < g.set.rails().size(); ++r) {
        const BakedRail& rail = g.set.rails()[r];
        RailCursor a, b;
        for (std::size_t k = 0; k < kFrames; ++k) {
          const double t = frame_time(rail, k * 4);
          const Transform want = g.set.sample(r, t).transform;
          INFO(g.label, " rail ", r, " t = ", t);
          CHECK(same_transform(g.set.transform_at(r, t, &a), want));
          if (!rail.looks_at_rail()) {
            CHECK(same_transform(rail.transform_at(t, &b), want));
            CHECK(same_transform(rail.transform_at_f(t, origin), want.to_float(origin)));
          }
        }
      }
    }
  }

  TEST_CASE("to_float rounds each value once, the position after subtracting the origin in double") {
    Transform t;
    t.position = {1e7 + 0.125, -2.0, 3.0};
    t.rotation = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2));
    t.scale = {2.0, 1.0 / 3.0, 1.0};
    const TransformF f = t.to_float(glm::dvec3(1e7, 0.0, 0.0));
    CHECK(f.position.x == 0.125f);  // 1e7 + 0.125 in float would round to 1e7
    CHECK(f.position.y == -2.0f);
    CHECK(f.rotation.w == static_cast<float>(t.rotation.w));
    CHECK(f.rotation.x == static_cast<float>(t.rotation.x));
    CHECK(f.scale.y == static_cast<float>(1.0 / 3.0));
    const glm::mat4 m = f.to_mat4();
    const glm::mat4 want = t.to_mat4f(glm::dvec3(1e7, 0.0, 0.0));
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 4; ++row) CHECK(m[c][row] == doctest::Approx(want[c][row]).epsilon(1e-6));
  }

  TEST_CASE("sample_at_distance gives the transform a timed sample has at the same distance") {
    for (const GoldenSet& g : sets()) {
      for (std::size_t r = 0; r < g.set.rails().size(); ++r) {
        const BakedRail& rail = g.set.rails()[r];
        const double L = rail.path().length();
        if (rail.looks_at_rail() || rail.timing_mode() == TimingMode::kKeys) continue;  // keys: located by time
        for (std::size_t k = 0; k < kFrames; ++k) {
          const RailSample timed = g.set.sample(r, frame_time(rail, k * 4));
          if (!(timed.distance < L)) continue;  // a closed path's L is its start again
          const RailSample s = rail.sample_at_distance(timed.distance);
          INFO(g.label, " rail ", r, " d = ", timed.distance);
          CHECK(same_transform(s.transform, timed.transform));
          CHECK(same_bits(s.distance, timed.distance));
          CHECK(same_bits(s.yfov, timed.yfov));
          CHECK(s.time == 0.0);
          CHECK(s.velocity == glm::dvec3(0.0));
          if (L > 0.0) CHECK(same_transform(rail.sample_at_ratio(timed.distance / L).transform,
                                            rail.sample_at_distance(timed.distance / L * L).transform));
        }
        // Outside the path: open paths clamp, closed paths wrap; NaN is the start.
        const BakedPath& path = rail.path();
        CHECK(rail.sample_at_distance(std::nan("")).distance == 0.0);
        if (path.closed() && L > 0.0) {
          CHECK(rail.sample_at_distance(L + 0.25 * L).distance == doctest::Approx(0.25 * L).epsilon(1e-12));
          CHECK(rail.sample_at_distance(-0.25 * L).distance == doctest::Approx(0.75 * L).epsilon(1e-12));
        } else {
          CHECK(rail.sample_at_distance(L + 5.0).distance == L);
          CHECK(same_transform(rail.sample_at_distance(L + 5.0).transform, rail.sample_at_distance(L).transform));
          CHECK(rail.sample_at_distance(-5.0).distance == 0.0);
        }
        const RailSample far = rail.sample_at_distance(1e300);
        CHECK((std::isfinite(far.distance) && std::isfinite(far.transform.position.x) &&
               std::isfinite(far.transform.rotation.w)));
      }
    }
  }

  TEST_CASE("batches of one rail at many times or distances equal single samples") {
    const glm::dvec3 origin(-4.0, 1e4, 0.5);
    for (const GoldenSet& g : sets()) {
      const BakedRail& rail = g.set.rails()[0];
      std::vector<double> times, distances;
      for (std::size_t k = 0; k < kFrames; ++k) {
        times.push_back(frame_time(rail, k * 4));
        distances.push_back(rail.path().length() * (static_cast<double>(k) / (kFrames - 1)));
      }
      std::vector<Transform> out(kFrames), at_d(kFrames);
      std::vector<TransformF> out_f(kFrames), at_d_f(kFrames);
      RailCursor c1, c2, c3, c4;
      sample_transforms(rail, times.data(), kFrames, out.data(), &c1);
      sample_transforms(rail, times.data(), kFrames, out_f.data(), origin, &c2);
      sample_transforms_at_distances(rail, distances.data(), kFrames, at_d.data(), &c3);
      sample_transforms_at_distances(rail, distances.data(), kFrames, at_d_f.data(), origin, &c4);
      for (std::size_t k = 0; k < kFrames; ++k) {
        INFO(g.label, " k = ", k);
        CHECK(same_transform(out[k], rail.transform_at(times[k])));
        CHECK(same_transform(out_f[k], rail.transform_at(times[k]).to_float(origin)));
        CHECK(same_transform(at_d[k], rail.sample_at_distance(distances[k]).transform));
        CHECK(same_transform(at_d_f[k], rail.sample_at_distance(distances[k]).transform.to_float(origin)));
      }
    }
  }

  TEST_CASE("one cursor passed between rails and paths gives each rail's own samples bit for bit") {
    // The cursor keeps a sub-interval, a curve and a frame segment of the table it last read; a
    // table of another rail, path or set (or a path built again, perhaps at the same address)
    // must refill it, never read what it kept.
    RailCursor shared;
    for (int round = 0; round < 2; ++round) {
      for (const GoldenSet& g : sets()) {
        for (std::size_t r = 0; r < g.set.rails().size(); ++r) {
          const BakedRail& rail = g.set.rails()[r];
          for (std::size_t k = 0; k < 6; ++k) {
            const double t = frame_time(rail, k * 25);
            RailCursor fresh;
            INFO(g.label, " rail ", r, " t = ", t);
            CHECK(same_transform(g.set.transform_at(r, t, &shared), g.set.transform_at(r, t, &fresh)));
            CHECK(same_transform(g.set.transform_at(r, t, &shared), g.set.transform_at(r, t)));
          }
        }
      }
    }
    // Paths built again and again (each new table may reuse a freed one's memory).
    RailCursor cursor;
    for (int k = 0; k < 20; ++k) {
      const GoldenSet g = make_golden_set(static_cast<std::size_t>(k) % 4, k % 2 == 1);
      const double t = frame_time(g.set.rails()[0], 40);
      CHECK(same_transform(g.set.transform_at(0, t, &cursor), g.set.transform_at(0, t)));
    }
  }

  TEST_CASE("positions at evenly spaced distances equal single cursor lookups within rounding") {
    for (const GoldenSet& g : sets()) {
      for (const auto& shared : g.set.paths()) {
        const BakedPath& path = *shared;
        const double L = path.length();
        // Within the path, across a closed path's seam and past an open path's ends, backwards, still.
        const double firsts[] = {0.0, -0.3 * L - 1.0, 0.25 * L};
        const double steps[] = {L / 997.0 + 1e-3, -L / 311.0 - 1e-3, 0.0, L / 20000.0};
        for (double first : firsts) {
          for (double step : steps) {
            const std::size_t n = 3000;
            std::vector<glm::dvec3> batch(n), single(n);
            path.positions_at_distances(first, step, n, batch.data());
            DistanceCursor cursor;
            for (std::size_t k = 0; k < n; ++k)
              single[k] = path.position(path.locate_distance(first + static_cast<double>(k) * step, &cursor));
            INFO(g.label, " first ", first, " step ", step);
            // The same locations; positions by Horner instead of de Casteljau: within 1e-12 of the
            // path's scale, and exact where a single call returns a segment's end point.
            double scale = 1.0, worst = 0.0;
            for (const glm::dvec3& p : single) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
            for (std::size_t k = 0; k < n; ++k) {
              const glm::dvec3 d = batch[k] - single[k];
              worst = std::max({worst, std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
            }
            CHECK(worst <= 1e-12 * scale);
            for (std::size_t s = 0; s < path.segment_count(); ++s) {
              const glm::dvec3 end = path.segment(s).p[3];
              for (std::size_t k = 0; k < n; ++k)
                if (single[k] == end) CHECK(batch[k] == end);
            }
          }
        }
      }
    }
  }

  TEST_CASE("invalid frame jobs are refused and write nothing") {
    const RailSet& set = sets()[0].set;
    std::vector<Transform> out(set.rails().size(), Transform{});
    std::vector<TransformF> out_f(set.rails().size());
    RailTransformsJob job;
    CHECK(!job.valid());  // no output
    job.set = &set;
    job.count = set.rails().size();
    CHECK(!job.run());
    job.out = out.data();
    job.out_f = out_f.data();
    CHECK(!job.run());  // two outputs
    job.out_f = nullptr;
    job.count = set.rails().size() + 1;
    CHECK(!job.run());  // beyond the set
    job.first = 2;
    job.count = set.rails().size() - 1;
    CHECK(!job.run());
    job.first = set.rails().size();
    job.count = 0;
    CHECK(job.run());  // empty is fine
    const BakedRail* rails[2] = {&set.rails()[0], nullptr};
    job = RailTransformsJob{};
    job.rails = rails;
    job.count = 2;
    job.out = out.data();
    CHECK(!job.run());  // a null rail
    job.set = &set;
    CHECK(!job.valid());  // both a set and an array
    std::vector<float> half(set.rails().size());
    job = RailTransformsJob{};
    job.set = &set;
    job.count = 1;
    job.out_soa.px = half.data();
    CHECK(!job.valid());  // an incomplete set of arrays is no output
    WorkerPool pool(2);
    CHECK(!run_job(job, pool));
    for (const Transform& t : out) CHECK(same_transform(t, Transform{}));
  }

  TEST_CASE("Thread pools of 1, 2 and 3 run frame jobs bit for bit like one call per rail") {
    const glm::dvec3 origin(250.0, -1e3, 7.0);
    WorkerPool pools[] = {WorkerPool(1), WorkerPool(2), WorkerPool(3)};
    for (const GoldenSet& g : sets()) {
      const std::size_t n = g.set.rails().size();
      std::vector<const BakedRail*> plain;  // the rails that need no set
      for (const BakedRail& rail : g.set.rails())
        if (!rail.looks_at_rail()) plain.push_back(&rail);
      for (std::size_t k = 0; k < 8; ++k) {
        const double t = frame_time(g.set.rails()[0], k * 20);
        std::vector<Transform> want(n);
        for (std::size_t r = 0; r < n; ++r) want[r] = g.set.sample(r, t).transform;
        for (WorkerPool& pool : pools) {
          for (std::size_t grain : {std::size_t{1}, std::size_t{3}, std::size_t{256}}) {
            INFO(g.label, " t = ", t, " threads ", pool.thread_count(), " grain ", grain);
            std::vector<Transform> out(n);
            std::vector<TransformF> out_f(n);
            std::vector<float> soa(10 * n);
            std::vector<RailCursor> cursors(n);
            RailTransformsJob job;
            job.set = &g.set;
            job.count = n;
            job.time = t;
            job.origin = origin;
            job.cursors = cursors.data();
            job.out = out.data();
            REQUIRE(run_job(job, pool, grain));
            job.out = nullptr;
            job.out_f = out_f.data();
            REQUIRE(run_job(job, pool, grain));
            job.out_f = nullptr;
            float* p = soa.data();
            job.out_soa = {p, p + n, p + 2 * n, p + 3 * n, p + 4 * n, p + 5 * n, p + 6 * n, p + 7 * n, p + 8 * n, p + 9 * n};
            REQUIRE(run_job(job, pool, grain));
            for (std::size_t r = 0; r < n; ++r) {
              const TransformF f = want[r].to_float(origin);
              CHECK(same_transform(out[r], want[r]));
              CHECK(same_transform(out_f[r], f));
              CHECK((soa[r] == f.position.x && soa[n + r] == f.position.y && soa[2 * n + r] == f.position.z &&
                     soa[3 * n + r] == f.rotation.x && soa[4 * n + r] == f.rotation.y &&
                     soa[5 * n + r] == f.rotation.z && soa[6 * n + r] == f.rotation.w && soa[7 * n + r] == f.scale.x &&
                     soa[8 * n + r] == f.scale.y && soa[9 * n + r] == f.scale.z));
            }
            // Rails by pointer (those that look at no rail).
            std::vector<Transform> by_pointer(plain.size());
            RailTransformsJob array_job;
            array_job.rails = plain.data();
            array_job.count = plain.size();
            array_job.time = t;
            array_job.out = by_pointer.data();
            REQUIRE(run_job(array_job, pool, grain));
            for (std::size_t j = 0; j < plain.size(); ++j) CHECK(same_transform(by_pointer[j], plain[j]->transform_at(t)));
          }
        }
      }
    }
  }

  TEST_CASE("Thread pool ranges cover every item once, for any count and grain, runs from two threads taking turns") {
    WorkerPool pool(3);
    CHECK(pool.thread_count() == 3);
    for (std::size_t count : {0, 1, 2, 7, 64, 1000}) {
      for (std::size_t grain : {0, 1, 5, 64, 5000}) {
        std::vector<std::atomic<int>> hits(count);
        pool.for_ranges(count, grain, [&](std::size_t b, std::size_t e) {
          CHECK(b < e);
          CHECK(e - b <= std::max<std::size_t>(grain, 1));
          for (std::size_t i = b; i < e; ++i) hits[i].fetch_add(1);
        });
        for (std::size_t i = 0; i < count; ++i) CHECK(hits[i].load() == 1);
      }
    }
    std::atomic<long> total{0};
    auto client = [&] {
      for (int round = 0; round < 50; ++round)
        pool.for_ranges(100, 7, [&](std::size_t b, std::size_t e) { total.fetch_add(static_cast<long>(e - b)); });
    };
    std::thread a(client), b(client);
    a.join();
    b.join();
    CHECK(total.load() == 2 * 50 * 100);
    CHECK(WorkerPool(0).thread_count() >= 1);
  }
}
