// Fuzz target 1: rail-file bytes -> parse -> validate -> build every rail -> sample at
// 0, the end, -0.0, NaN, infinities and a value from the input -> convert to Bézier -> write ->
// read back, which must give the same file. Any crash, sanitizer report or mismatch is a bug.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/bezier_export.hpp"
#include "pathrail/json.hpp"

namespace {
void check(bool ok) {
  if (!ok) std::abort();
}
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  pathrail::Result<pathrail::RailFile> file = pathrail::read_rail_json(text);
  if (!file) return 0;  // a clean error is the expected outcome for most inputs

  // Reading back what we write gives the same document.
  pathrail::Result<std::string> written = pathrail::write_rail_json(file.value());
  check(written.ok());
  pathrail::Result<pathrail::RailFile> again = pathrail::read_rail_json(written.value());
  check(again.ok());
  pathrail::Result<std::string> rewritten = pathrail::write_rail_json(again.value());
  check(rewritten.ok() && rewritten.value() == written.value());

  // Every path converts to Bézier, and that converts back to the same segments. A valid file may
  // still be refused while baking, only as build_path documents it: kOutOfRange where finite
  // numbers overflow (coordinates near 1e150 and beyond), kLimitExceeded for the table's size.
  bool every_path_builds = true;
  for (const pathrail::RawPath& raw : file->paths) {
    pathrail::Result<pathrail::BakedPath> path = pathrail::build_path(raw);
    if (!path) {
      check(path.status().code() == pathrail::ErrorCode::kOutOfRange ||
            path.status().code() == pathrail::ErrorCode::kLimitExceeded);
      every_path_builds = false;
      continue;
    }
    pathrail::Result<pathrail::BakedPath> bezier = pathrail::build_path(pathrail::to_bezier_path(path.value()));
    check(bezier.ok() && bezier->segment_count() == path->segment_count());
  }

  pathrail::Result<pathrail::RailSet> set = pathrail::build_rail_set(file->paths, file->rails);
  if (!every_path_builds) return 0;
  // Timings baked at build time may refuse a valid file the same documented ways: a curvature
  // profile whose speed limit is 0 somewhere (kOutOfRange), a follow track over its sample limit.
  // The reader bakes no path, so the rules that need the length are the build's: distances beyond
  // L (kOutOfRange), keys placed by knot or ratio put in order (kNotIncreasing), and markers where
  // the motion repeats with period 0, a closed path or loop rail of zero length (kUnsupported at
  // the marker).
  if (!set) {
    const pathrail::ErrorCode code = set.status().code();
    const bool zero_period_marker = code == pathrail::ErrorCode::kUnsupported &&
                                    set.status().location().find("/markers/") != std::string::npos;
    check(code == pathrail::ErrorCode::kOutOfRange || code == pathrail::ErrorCode::kLimitExceeded ||
          code == pathrail::ErrorCode::kNotIncreasing || zero_period_marker);
    return 0;
  }
  double extra = 0.0;
  if (size >= sizeof(double)) std::memcpy(&extra, data + size - sizeof(double), sizeof(double));
  for (std::size_t i = 0; i < set->rails().size(); ++i) {
    const pathrail::BakedRail& rail = set->rails()[i];
    const double times[] = {0.0, -0.0, rail.start_time(), rail.start_time() + rail.duration(),
                            std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY, extra};
    for (double t : times) {
      const pathrail::RailSample s = set->sample(i, t, nullptr, pathrail::SampleFields::kVelocities);
      // Every output column of an accepted input is finite and the rotation is never zero.
      check(finite(s.transform.position) && std::isfinite(s.distance));
      check(finite(s.transform.scale) && finite(s.velocity) && finite(s.angular_velocity));
      check(std::isfinite(s.yfov) && std::isfinite(s.znear) && std::isfinite(s.zfar));
      check(std::isfinite(s.time) || !std::isfinite(t));
      const glm::dquat& q = s.transform.rotation;
      check(std::fabs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1.0) < 1e-9);
    }
  }
  return 0;
}
