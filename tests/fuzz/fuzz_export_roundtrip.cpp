// Fuzz target 5: export round trip. Bytes -> a path (moderate numbers, any kind) and a
// rail on it (keys / speed / duration timing, any wrap, rmf or tangent orientation, maybe a
// camera) -> export_gltf in memory (GLB or embedded .gltf, Y-up or Z-up, unit scale 1, 0.01 or 100)
// (default or DCC-safe keys) -> read_gltf_memory with the same axes and the file system off. An export error is allowed only
// for what the exporter documents (float32 range, keys collapsing in float32); then:
//  - the file has one node with a translation and a rotation channel, and a camera when the rail
//    has one (same yfov to float32);
//  - at every translation key time (and, for keys timing, half way between keys) the imported
//    translation matches the rail's position to float32 tolerance: 1e-6 of the positions' size
//    plus the velocity times the float32 rounding of the time (the rail is also sampled one time
//    ulp either side, as a STEP path or a rounding across a knot may take the neighbouring value);
//  - at every rotation key time the imported rotation is the rail's at that (float32) time, up to
//    sign, within 1e-6 rad: the exporter samples at the rounded time it writes, so no allowance for
//    time rounding is needed (near a cusp the angular velocity is unbounded and half a float ulp
//    of time turned the frame by 0.01 rad).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/gltf.hpp"

namespace {

using pathrail::GltfSampler;

// The time ulp of a float32 time near t, a little widened (times are stored as float32).
double time_slack(double t) { return 4.0 * std::ldexp(1.0, -23) * (std::fabs(t) + 1e-3); }

const GltfSampler* channel(const pathrail::GltfAnimation& anim, int node, pathrail::GltfTargetPath path) {
  for (const pathrail::GltfChannel& ch : anim.channels)
    if (ch.node == node && ch.path == path) return &anim.samplers[ch.sampler];
  return nullptr;
}

double angle_between(const glm::dquat& a, const glm::dquat& b) {
  const double d = std::fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) / (fuzz::norm(a) * fuzz::norm(b));
  return 2.0 * std::acos(std::min(d, 1.0));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  pathrail::RawPath path = fuzz::decode_path(in, /*hostile=*/false);
  pathrail::RawRail rail;
  rail.name = "rail";
  rail.path = path.name;
  const std::uint8_t mode = in.u8();
  rail.timing.mode = static_cast<pathrail::TimingMode>(mode % 3);  // keys, speed, duration
  rail.timing.start = in.below(16) / 4.0;
  rail.timing.speed = 1.0 + in.below(64) / 8.0;
  rail.timing.duration = 1.0 + in.below(32) / 4.0;
  if ((mode & 0x04u) != 0) rail.timing.ease.kind = pathrail::Ease::Kind::kSmoothstep;
  rail.wrap = static_cast<pathrail::WrapMode>((mode >> 3) % 3);
  rail.orientation.mode = (mode & 0x20u) != 0 ? pathrail::OrientationMode::kTangent : pathrail::OrientationMode::kRmf;
  if ((mode & 0x40u) != 0) {
    rail.has_camera = true;
    rail.camera.yfov = 0.2 + in.below(100) / 40.0;
  }
  pathrail::Result<pathrail::RailSet> set = pathrail::build_rail_set({path}, {rail});
  if (!set) {
    fuzz::note(set.status().to_string().c_str());
    return 0;
  }
  const pathrail::BakedRail& baked = set->rails()[0];
  fuzz::note("rail built");
  const double start = baked.start_time(), end = baked.start_time() + baked.duration();

  pathrail::GltfExportOptions options;
  const std::uint8_t out = in.u8();
  options.binary = (out & 1u) != 0;
  options.up_axis = (out & 2u) != 0 ? pathrail::GltfUpAxis::kZUp : pathrail::GltfUpAxis::kYUp;
  options.unit_scale = (out & 4u) != 0 ? 0.01 : (out & 8u) != 0 ? 100.0 : 1.0;
  // DCC-safe keys (more sampled keys; the same properties hold at every key), where the
  // translation is sampled anyway: under keys timing it would trade the exact Bézier keys.
  options.dcc_safe = (out & 16u) != 0 && baked.timing_mode() != pathrail::TimingMode::kKeys;
  options.fps = 4.0 + in.below(57);
  // Keep the frame count small: the target is about correctness, not long files.
  if (baked.duration() * options.fps > 2000.0) options.fps = 2000.0 / baked.duration();
  pathrail::Result<std::string> bytes = pathrail::export_gltf(set.value(), options);
  if (!bytes) {
    fuzz::note(bytes.status().to_string().c_str());
    const pathrail::ErrorCode code = bytes.status().code();
    FUZZ_CHECK(code == pathrail::ErrorCode::kBadCount || code == pathrail::ErrorCode::kOutOfRange ||
               code == pathrail::ErrorCode::kLimitExceeded);
    return 0;
  }

  pathrail::GltfReadOptions read_options;
  read_options.allow_external_files = false;
  read_options.up_axis = options.up_axis;
  read_options.unit_scale = options.unit_scale;
  pathrail::Result<pathrail::GltfDocument> doc = pathrail::read_gltf_memory(bytes.value(), "", read_options);
  FUZZ_CHECK(doc.ok());
  fuzz::note("exported and imported");
  FUZZ_CHECK(doc->nodes.size() == 1 && doc->animations.size() == 1);
  const pathrail::GltfAnimation& anim = doc->animations[0];
  const GltfSampler* translation = channel(anim, 0, pathrail::GltfTargetPath::kTranslation);
  const GltfSampler* rotation = channel(anim, 0, pathrail::GltfTargetPath::kRotation);
  FUZZ_CHECK(translation != nullptr && rotation != nullptr);
  FUZZ_CHECK((doc->nodes[0].camera >= 0) == baked.has_camera());
  if (baked.has_camera())
    FUZZ_CHECK(std::fabs(doc->cameras[0].yfov - baked.sample(start, pathrail::SampleFields::kVelocities).yfov) <= 1e-6 * baked.sample(start, pathrail::SampleFields::kVelocities).yfov);

  // Sizes for the tolerances: positions and velocities over the keys.
  const bool clamp = baked.wrap() == pathrail::WrapMode::kClamp;
  const bool keys_timing = baked.timing_mode() == pathrail::TimingMode::kKeys;
  const auto comparable = [&](double t) {  // a looping rail's very end is its start again
    return t >= start && (clamp ? t <= end : t < end - time_slack(end) * 4.0);
  };
  double size_p = 1.0, size_v = 0.0;
  for (const pathrail::BezierSegment& s : baked.path().segments())
    for (const glm::dvec3& p : s.p) size_p = std::max({size_p, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  // A step path's final key is in no segment (each segment holds the key it starts at).
  const glm::dvec3 last = baked.path().end_point();
  size_p = std::max({size_p, std::fabs(last.x), std::fabs(last.y), std::fabs(last.z)});
  const std::vector<double>& knots = baked.path().knots();
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const pathrail::BezierSegment& s = baked.path().segments()[k];
    const double dt = knots[k + 1] - knots[k];
    // The Bézier hull of p'(u) bounds the speed; over time as keys timing runs it.
    for (int i = 0; i < 3; ++i) size_v = std::max(size_v, 3.0 * glm::length(s.p[i + 1] - s.p[i]) / dt);
  }
  if (!keys_timing) size_v = 0.0;
  std::vector<double> times;
  for (double t : translation->times) times.push_back(t);
  for (double t : times) size_v = std::max(size_v, glm::length(baked.sample(t, pathrail::SampleFields::kVelocities).velocity));

  double value[4];
  const auto translation_error = [&](double t) {
    sample_gltf_sampler(*translation, false, t, value);
    const glm::dvec3 imported(value[0], value[1], value[2]);
    double best = INFINITY;
    for (double at : {t, t - time_slack(t), t + time_slack(t)})
      best = std::min(best, glm::length(baked.sample(at, pathrail::SampleFields::kVelocities).transform.position - imported));
    return best;
  };
  const double position_tolerance = 1e-6 * size_p + size_v * time_slack(end) * 2.0;
  for (std::size_t k = 0; k < translation->times.size(); ++k) {
    const double t = translation->times[k];
    if (comparable(t)) FUZZ_CHECK(translation_error(t) <= position_tolerance);
    if (keys_timing && k + 1 < translation->times.size()) {
      const double mid = t + 0.5 * (translation->times[k + 1] - t);
      if (comparable(mid)) FUZZ_CHECK(translation_error(mid) <= position_tolerance);
    }
  }
  for (std::size_t k = 0; k < rotation->times.size(); ++k) {
    const double t = rotation->times[k];
    if (!comparable(t)) continue;
    sample_gltf_sampler(*rotation, true, t, value);
    const glm::dquat imported(value[3], value[0], value[1], value[2]);
    FUZZ_CHECK(angle_between(baked.sample(t, pathrail::SampleFields::kVelocities).transform.rotation, imported) <= 1e-6);
  }
  return 0;
}
