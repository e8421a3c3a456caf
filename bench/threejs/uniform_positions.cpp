// bench_threejs_driver: the C++ side of the whole-process comparison with three.js's
// CatmullRomCurve3.getPointAt (get_point_at.mjs beside this file). N uniform-speed positions on the
// walk-centripetal fixture (1,000 points, centripetal Catmull-Rom, open, reflected ends, baked with
// the default tolerance 1e-6), summed as x + y + z into a checksum.
//
//   bench_threejs_driver --write-points FILE     the fixture's points as JSON [[x, y, z], ...]
//   bench_threejs_driver --per-call N            locate_distance(d, &cursor) + position(), one call each
//   bench_threejs_driver --per-call-random N     the same N distances in a shuffled order, no cursor
//   bench_threejs_driver --batch N               positions_at_distances() in blocks of 4,096
//
// Distances: step = length / (N - 1); block b (of kBlock) starts at first = (b * kBlock) * step and
// its j-th distance is first + j * step, exactly as positions_at_distances computes them, so the
// per-call and batch checksums agree bit for bit. Prints "N <n>", "checksum <sum>", "length <L>".
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "fixtures/point_sets.hpp"
#include "fixtures/random.hpp"
#include "pathrail/path/arc_length.hpp"
#include "pathrail/path/baked_path.hpp"

namespace {

constexpr std::size_t kBlock = 4096;

struct Spacing {
  double step = 0.0;
  double distance(std::size_t k) const noexcept {
    const std::size_t block_start = k - k % kBlock;
    return static_cast<double>(block_start) * step + static_cast<double>(k - block_start) * step;
  }
};

Spacing spacing(const pathrail::BakedPath& path, std::size_t n) {
  Spacing s;
  if (n > 1) s.step = path.length() / static_cast<double>(n - 1);
  return s;
}

int write_points(const char* file) {
  const pathrail_fixtures::Fixture& f = pathrail_fixtures::fixture("walk-centripetal");
  std::FILE* out = std::fopen(file, "w");
  if (out == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", file);
    return 1;
  }
  std::fputc('[', out);
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    const glm::dvec3& p = f.points[i];
    std::fprintf(out, "%s[%.17g,%.17g,%.17g]", i == 0 ? "" : ",\n", p.x, p.y, p.z);
  }
  std::fputs("]\n", out);
  const bool ok = std::fclose(out) == 0;
  if (ok) std::printf("points %zu\n", f.points.size());
  return ok ? 0 : 1;
}

double per_call(const pathrail::BakedPath& path, std::size_t n) {
  const Spacing s = spacing(path, n);
  pathrail::DistanceCursor cursor;
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3 p = path.position(path.locate_distance(s.distance(k), &cursor));
    sum += p.x + p.y + p.z;
  }
  return sum;
}

double per_call_random(const pathrail::BakedPath& path, std::size_t n) {
  const Spacing s = spacing(path, n);
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<std::uint32_t>(k);
  pathrail_fixtures::SplitMix64 rng{pathrail_fixtures::kSeed};
  for (std::size_t k = n; k > 1; --k) std::swap(order[k - 1], order[rng.next() % k]);  // Fisher-Yates
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3 p = path.position(path.locate_distance(s.distance(order[k])));
    sum += p.x + p.y + p.z;
  }
  return sum;
}

double batch(const pathrail::BakedPath& path, std::size_t n) {
  const Spacing s = spacing(path, n);
  std::vector<glm::dvec3> buffer(kBlock);
  double sum = 0.0;
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t count = n - start < kBlock ? n - start : kBlock;
    path.positions_at_distances(static_cast<double>(start) * s.step, s.step, count, buffer.data());
    for (std::size_t j = 0; j < count; ++j) sum += buffer[j].x + buffer[j].y + buffer[j].z;
  }
  return sum;
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_threejs_driver --write-points FILE | --per-call N | --per-call-random N | --batch N\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return usage();
  const std::string mode = argv[1];
  if (mode == "--write-points") return write_points(argv[2]);

  char* end = nullptr;
  const unsigned long long parsed = std::strtoull(argv[2], &end, 10);
  if (end == argv[2] || *end != '\0' || parsed == 0 || parsed > 0xFFFFFFFFull) return usage();
  const std::size_t n = static_cast<std::size_t>(parsed);

  const pathrail::BakedPath& path = pathrail_fixtures::fixture("walk-centripetal").path;
  double sum = 0.0;
  if (mode == "--per-call") sum = per_call(path, n);
  else if (mode == "--per-call-random") sum = per_call_random(path, n);
  else if (mode == "--batch") sum = batch(path, n);
  else return usage();
  std::printf("N %zu\nchecksum %.17g\nlength %.17g\n", n, sum, path.length());
  return 0;
}
