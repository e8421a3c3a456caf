// One thread edits a path and publishes each new path and frame table; others sample whatever was
// published last. The old paths stay valid while held (under ThreadSanitizer: make test-tsan).
#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "pathrail/tools/path_editor.hpp"

using namespace pathrail;

namespace {

struct Published {
  std::mutex mutex;
  std::shared_ptr<const BakedPath> path;
  std::shared_ptr<const RotationMinimizingFrames> frames;
  void set(std::shared_ptr<const BakedPath> p, std::shared_ptr<const RotationMinimizingFrames> f) {
    std::lock_guard<std::mutex> lock(mutex);
    path = std::move(p);
    frames = std::move(f);
  }
  void get(std::shared_ptr<const BakedPath>* p, std::shared_ptr<const RotationMinimizingFrames>* f) {
    std::lock_guard<std::mutex> lock(mutex);
    *p = path;
    *f = frames;
  }
};

}  // namespace

TEST_CASE("threads sample the published path while another thread edits it") {
  RawPath raw;
  raw.name = "live";
  for (int i = 0; i < 300; ++i) raw.points.push_back(glm::dvec3(i, std::sin(0.1 * i), std::cos(0.07 * i)));
  Result<PathEditor> editor = PathEditor::create(raw);
  REQUIRE(editor);
  Published published;
  published.set(editor->path(), editor->frames());
  std::atomic<bool> done{false};
  std::atomic<int> bad{0};
  std::vector<std::thread> samplers;
  for (int t = 0; t < 2; ++t) {
    samplers.emplace_back([&] {
      DistanceCursor cursor;
      while (!done.load()) {
        std::shared_ptr<const BakedPath> path;
        std::shared_ptr<const RotationMinimizingFrames> frames;
        published.get(&path, &frames);
        for (int k = 0; k <= 64; ++k) {
          const double d = path->length() * k / 64.0;
          const SegmentLocation at = path->locate_distance(d, &cursor);
          const glm::dvec3 x = path->position(at), tangent = path->unit_tangent(at);
          const glm::dvec3 n = frames->normal_at(at, d, x, tangent);
          if (!std::isfinite(x.x + x.y + x.z + n.x + n.y + n.z) || std::fabs(glm::dot(n, tangent)) > 1e-9) ++bad;
        }
      }
    });
  }
  for (int e = 0; e < 150; ++e) {
    const std::size_t i = static_cast<std::size_t>(3 + (e * 37) % 290);
    Status s = e % 3 == 0 ? editor->insert_point(i, editor->raw().points[i] + glm::dvec3(0.5, 0.2, 0.1))
               : e % 3 == 1 ? editor->remove_point(i)
                            : editor->move_point(i, editor->raw().points[i] + glm::dvec3(0, 0.3, 0));
    REQUIRE(s);
    published.set(editor->path(), editor->frames());
  }
  done = true;
  for (std::thread& t : samplers) t.join();
  CHECK(bad.load() == 0);
}
