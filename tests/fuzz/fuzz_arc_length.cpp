// Fuzz target 4: the distance -> parameter map. Bytes -> a RawPath (moderate numbers,
// any kind, repeated points and cusps allowed; fuzz_support.hpp decode_path) -> build_path, then
// over sorted distances (a grid, the knots' distances, values from the input):
//  - the global parameter segment + u is monotone non-decreasing in distance and within [0, n],
//    u in [0, 1], through the bucket index, through a cursor, and through the Newton-refined
//    locate_distance_exact;
//  - both ends are exact: distance 0 is (0, 0) and a non-zero length is (n - 1, 1) (the table;
//    the path's locate_distance too when open), and knot distances strictly inside the length are u = 0 of
//    the segment starting there;
//  - the location's true arc length matches the asked distance to within the table's speed
//    tolerance times the length.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "pathrail/path/path_builder.hpp"

namespace {

double param(const pathrail::SegmentLocation& at) { return static_cast<double>(at.segment) + at.u; }

void check_range(const pathrail::SegmentLocation& at, std::size_t n) {
  FUZZ_CHECK(at.segment < n);
  FUZZ_CHECK(at.u >= 0.0 && at.u <= 1.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  pathrail::RawPath raw = fuzz::decode_path(in, /*hostile=*/false);
  if (raw.kind == pathrail::PathKind::kStep) raw.kind = pathrail::PathKind::kLinear;  // step paths have length 0
  pathrail::Result<pathrail::BakedPath> built = pathrail::build_path(raw);
  if (!built) return 0;
  const pathrail::BakedPath& path = built.value();
  fuzz::note("path built");
  const std::size_t n = path.segment_count();
  if (n == 0) return 0;
  const double L = path.length();
  FUZZ_CHECK(std::isfinite(L) && L >= 0.0);
  const std::vector<double>& knots = path.cumulative_lengths();
  FUZZ_CHECK(knots.size() == n + 1 && knots.front() == 0.0 && knots.back() == L);
  for (std::size_t k = 1; k <= n; ++k) FUZZ_CHECK(knots[k] >= knots[k - 1]);

  // Exact ends.
  const pathrail::ArcLengthTable& table = path.arc_length_table();
  std::size_t segment = 7;
  double u = 0.5;
  table.locate(0.0, &segment, &u);
  FUZZ_CHECK(segment == 0 && u == 0.0);
  const pathrail::SegmentLocation start = path.locate_distance(0.0);
  FUZZ_CHECK(start.segment == 0 && start.u == 0.0);
  // (A path of length 0 has one distance, 0, and it names the start.)
  if (L > 0.0) {
    table.locate(L, &segment, &u);
    FUZZ_CHECK(segment == n - 1 && u == 1.0);
  }
  if (!path.closed() && L > 0.0) {
    const pathrail::SegmentLocation end = path.locate_distance(L);
    FUZZ_CHECK(end.segment == n - 1 && end.u == 1.0);
    const pathrail::SegmentLocation end_exact = path.locate_distance_exact(L);
    FUZZ_CHECK(end_exact.segment == n - 1 && end_exact.u == 1.0);
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (!(knots[k] > knots[k - 1] && knots[k] < knots[k + 1])) continue;  // zero-length neighbours: ambiguous
    table.locate(knots[k], &segment, &u);
    FUZZ_CHECK(segment == k && u == 0.0);
  }

  // Sorted distances over [0, L], and a little outside it (clamped by the table).
  std::vector<double> distances = {-1.0, 0.0, L, L * 1.5 + 1.0};
  for (int i = 0; i <= 256; ++i) distances.push_back(L * i / 256.0);
  for (double k : knots) distances.push_back(k);
  while (!in.empty()) distances.push_back(L * (in.u16() / 65535.0));
  std::sort(distances.begin(), distances.end());

  // The table's quintic inverse keeps the speed error below its tolerance (or reports what the
  // depth cap allowed), so the distance error is at most that times the distance; allow 10x for
  // the check points it does not see, plus rounding.
  const double speed_error = std::max(table.max_speed_error(), 1e-6);
  const double distance_tolerance = 10.0 * speed_error * L + 1e-12 * (L + 1.0);
  pathrail::DistanceCursor cursor;
  double last = -1.0, last_cursor = -1.0;
  for (double d : distances) {
    const pathrail::SegmentLocation plain = path.locate_distance(d);
    const pathrail::SegmentLocation with_cursor = path.locate_distance(d, &cursor);
    const pathrail::SegmentLocation exact = path.locate_distance_exact(d);
    check_range(plain, n);
    check_range(with_cursor, n);
    check_range(exact, n);
    if (path.closed()) continue;  // a closed path wraps L back to the start: monotone on [0, L) only below
    FUZZ_CHECK(param(plain) >= last);
    FUZZ_CHECK(param(with_cursor) >= last_cursor);
    last = param(plain);
    last_cursor = param(with_cursor);
    const double clamped = std::clamp(d, 0.0, L);
    FUZZ_CHECK(std::fabs(path.distance_of(plain) - clamped) <= distance_tolerance);
    FUZZ_CHECK(std::fabs(path.distance_of(with_cursor) - clamped) <= distance_tolerance);
    FUZZ_CHECK(std::fabs(path.distance_of(exact) - clamped) <= distance_tolerance);
  }
  if (path.closed()) {
    // On [0, L) a closed path does not wrap: the same monotone order through the table.
    double previous = -1.0;
    for (double d : distances) {
      if (!(d >= 0.0 && d < L)) continue;
      const pathrail::SegmentLocation at = path.locate_distance(d);
      FUZZ_CHECK(param(at) >= previous);
      previous = param(at);
      FUZZ_CHECK(std::fabs(path.distance_of(at) - d) <= distance_tolerance);
    }
  }
  return 0;
}
