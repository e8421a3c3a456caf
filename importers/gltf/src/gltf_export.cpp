// Rails out as glTF 2.0 (see gltf.hpp, export_gltf). The JSON is written here with nlohmann-json
// (tinygltf 2.7.0 would write "node": -1 on pointer channels and "zfar": 0 on infinite cameras),
// the binary buffer by hand; .glb or embedded .gltf. Per rail: its node, a translation channel
// (keyed or sampled), CUBICSPLINE rotation / scale / yfov channels on the sampled keys (or the
// rail's time-keyed channels as they are), and its camera.
#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf_glb.hpp"
#include "pathrail/gltf.hpp"
#include "pathrail/import.hpp"

namespace pathrail {

namespace {

using nlohmann::json;

constexpr int kFloat = 5126;

// Accumulates the binary buffer and one bufferView + accessor per array of floats.
class BufferWriter {
 public:
  explicit BufferWriter(json* doc) : doc_(doc) {}

  /// Appends `values` (already float-checked) as an accessor of `type` with `count` elements.
  int add(const std::vector<float>& values, const char* type, std::size_t count, bool min_max) {
    const std::size_t offset = bin_.size();
    bin_.resize(offset + values.size() * 4);
    if (!values.empty()) std::memcpy(&bin_[offset], values.data(), values.size() * 4);
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * 4}};
    (*doc_)["bufferViews"].push_back(view);
    json acc = {{"bufferView", (*doc_)["bufferViews"].size() - 1},
                {"componentType", kFloat},
                {"count", count},
                {"type", type}};
    if (min_max) {
      // SCALAR inputs: min and max are float32 values (written as the doubles they are exactly).
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      acc["min"] = json::array({static_cast<double>(*lo)});
      acc["max"] = json::array({static_cast<double>(*hi)});
    }
    (*doc_)["accessors"].push_back(acc);
    return static_cast<int>((*doc_)["accessors"].size() - 1);
  }
  const std::string& bytes() const { return bin_; }

 private:
  json* doc_;
  std::string bin_;
};

// The asset being written: the JSON, its buffer, and the one animation's samplers and channels.
class ExportDoc {
 public:
  ExportDoc() : buffer(&doc) {
    doc["asset"] = {{"version", "2.0"}, {"generator", "pathrail"}};
    doc["bufferViews"] = json::array();
    doc["accessors"] = json::array();
    doc["nodes"] = json::array();
  }
  ExportDoc(const ExportDoc&) = delete;
  ExportDoc& operator=(const ExportDoc&) = delete;

  /// A sampler (input and output accessors) and the channel that drives `target` with it.
  void add_channel(int input, int output, const char* interpolation, json target) {
    samplers.push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
    channels.push_back({{"sampler", samplers.size() - 1}, {"target", std::move(target)}});
  }

  json doc = json::object();
  BufferWriter buffer;
  json samplers = json::array(), channels = json::array(), cameras = json::array();
  bool uses_pointer = false;
};

json node_target(int node, const char* path) { return {{"node", node}, {"path", path}}; }

Status to_f32(double v, const std::string& where, float* out) {
  if (!std::isfinite(v)) return Status(ErrorCode::kNotFinite, where, "value is not finite");
  if (std::fabs(v) > static_cast<double>(FLT_MAX)) return Status(ErrorCode::kOutOfRange, where, "value does not fit float32");
  *out = static_cast<float>(v);
  return Status();
}

// Rail times -> float32 input array: non-negative, and still strictly increasing after rounding.
Status times_to_f32(const std::vector<double>& times, const std::string& where, std::vector<float>* out) {
  out->clear();
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!(times[k] >= 0.0))
      return Status(ErrorCode::kOutOfRange, where, "negative time " + std::to_string(times[k]) + " at key " + std::to_string(k) +
                                                       " (glTF times start at 0)");
    float f = 0.0f;
    if (Status s = to_f32(times[k], where, &f); !s) return s;
    if (k > 0 && !(f > out->back()))
      return Status(ErrorCode::kBadCount, where, "times collapse in float32 at key " + std::to_string(k));
    out->push_back(f);
  }
  return Status();
}

Status push_vec(const glm::dvec3& v, const std::string& where, std::vector<float>* out) {
  for (int i = 0; i < 3; ++i) {
    float f = 0.0f;
    if (Status s = to_f32(v[i], where, &f); !s) return s;
    out->push_back(f);
  }
  return Status();
}

std::string base64(const std::string& bytes) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16) |
                            (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                            static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += kTable[(v >> 6) & 63];
    out += kTable[v & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Every 1/fps s from the start, then the end; for `keys` timing the knot times too (so keyed
// orientations hit their keys). Times closer than 1e-9 T merge.
std::vector<double> frame_times(const BakedRail& rail, double fps) {
  const double start = rail.start_time(), T = rail.duration();
  std::vector<double> times;
  const double eps = 1e-9 * std::max(1.0, T);
  for (long long j = 0;; ++j) {
    const double local = static_cast<double>(j) / fps;
    if (!(local < T - eps)) break;
    times.push_back(start + local);
  }
  times.push_back(start + T);
  if (rail.timing_mode() == TimingMode::kKeys) {
    const std::vector<double>& knots = rail.path().knots();
    const bool channels = rail.channels().any();
    for (double k : knots) times.push_back(channels ? rail.channel_origin() + k : start + (k - knots.front()));
  }
  std::sort(times.begin(), times.end());
  std::vector<double> merged;
  for (double t : times) {
    if (t < start || t > start + T) continue;
    if (merged.empty() || t - merged.back() > eps) merged.push_back(t);
    else if (t == start + T) merged.back() = t;
  }
  return merged;
}

// Where the rail's channels can bend sharply: the path's interior knots (C1 paths: the curvature,
// so the frame's turn, jumps there) and the roll, scale and yfov keys (their curves are C1).
std::vector<double> event_distances(const BakedRail& rail) {
  const std::vector<double>& knots = rail.path().cumulative_lengths();
  std::vector<double> out = rail.key_distances();
  if (knots.size() > 2) out.insert(out.end(), knots.begin() + 1, knots.end() - 1);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The times between consecutive `times` at which the rail passes an event distance (bisection on
// its distance, which moves one way within a frame), added to them; the events themselves are
// returned in *events (a key there gets one-sided tangents).
std::vector<double> with_event_times(const BakedRail& rail, std::vector<double> times, std::vector<double>* events) {
  const std::vector<double> distances = event_distances(rail);
  if (distances.empty() || times.size() < 2) return times;
  auto distance_at = [&](double t) { return rail.sample(t).distance; };
  std::vector<double> found;
  double d0 = distance_at(times[0]);
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const double d1 = distance_at(times[k + 1]);
    const double lo = std::min(d0, d1), hi = std::max(d0, d1);
    // A wrap (a loop's seam) makes the distance jump back: no event is crossed in between then.
    const bool wrapped = rail.wrap() == WrapMode::kLoop && d1 < d0;
    if (!wrapped) {
      auto first = std::upper_bound(distances.begin(), distances.end(), lo);
      for (auto e = first; e != distances.end() && *e < hi; ++e) {
        double a = times[k], b = times[k + 1];
        const bool up = d1 > d0;
        for (int it = 0; it < 64 && b - a > 0.0; ++it) {
          const double m = 0.5 * (a + b);
          if (m <= a || m >= b) break;
          ((distance_at(m) < *e) == up ? a : b) = m;
        }
        found.push_back(0.5 * (a + b));
      }
    }
    d0 = d1;
  }
  // Merged with the frame times: an event within 1e-9 T of a frame time (a knot time under `keys`
  // timing) takes its place, so that its key gets one-sided tangents; the ends stay as they are.
  std::sort(found.begin(), found.end());
  const double eps = 1e-9 * std::max(1.0, rail.duration());
  std::vector<double> merged;
  std::size_t e = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    while (e < found.size() && found[e] < times[k] - eps) {
      if (merged.empty() || found[e] - merged.back() > eps) {
        merged.push_back(found[e]);
        events->push_back(found[e]);
      }
      ++e;
    }
    const bool end = k == 0 || k + 1 == times.size();
    if (e < found.size() && std::fabs(found[e] - times[k]) <= eps && !end) {
      merged.push_back(found[e]);
      events->push_back(found[e]);
      ++e;
    } else if (merged.empty() || times[k] - merged.back() > eps) {
      merged.push_back(times[k]);
    }
  }
  return merged;
}

// A rail to export: alone (set null), or rails()[index] of a set, which gives a look-at rail its
// target rail. `number` locates its errors ("/rails/N") and names an unnamed node.
struct ExportSource {
  const BakedRail* rail = nullptr;
  const RailSet* set = nullptr;
  std::size_t index = 0;
  std::size_t number = 0;
};

// One rail being exported: where its errors are located, its motion's span, and the conversions.
class RailExport {
 public:
  RailExport(const ExportSource& source, const GltfExportOptions& export_options)
      : rail(*source.rail),
        options(export_options),
        where("/rails/" + std::to_string(source.number)),
        source_(source),
        start_(rail.start_time()),
        end_(rail.start_time() + rail.duration()),
        clamp_(rail.wrap() == WrapMode::kClamp) {}

  /// Samples the rail for a key at motion time t: at t rounded to float32, the time the key is
  /// written with, so a player reading the key gets the rail's value at that very time (near a
  /// cusp the orientation turns so fast that half a float ulp of time moved it by 0.01 rad: found
  /// by fuzz_export_roundtrip); kept inside the motion. The very end of a looping rail is taken
  /// just before it wraps round (its motion's last value, as on a clamped rail).
  RailSample sample(double t) const { return sample_exact(key_time(t)); }

  /// The time a key at t is sampled at: t rounded to float32, kept inside the motion (the very end
  /// of a looping rail just before it wraps).
  double key_time(double t) const {
    double at = std::fabs(t) <= FLT_MAX ? static_cast<double>(static_cast<float>(t)) : t;
    at = std::min(std::max(at, start_), end_);
    if (!clamp_ && at >= end_ && rail.duration() > 0.0) at = std::nextafter(end_, -INFINITY);
    return at;
  }

  /// The rail at exactly `at`, with its velocities (the keys' tangents).
  RailSample sample_exact(double at) const {
    return source_.set ? source_.set->sample(source_.index, at, nullptr, SampleFields::kVelocities)
                       : rail.sample(at, SampleFields::kVelocities);
  }

  /// Rail frame -> glTF frame (app_to_gltf): positions and the differences of positions (tangents,
  /// velocities) alike, since the map is linear.
  glm::dvec3 vec_to_gltf(const glm::dvec3& v) const {
    Transform t;
    t.position = v;
    return app_to_gltf(t, options.up_axis, options.unit_scale).position;
  }

  double start() const { return start_; }

  const BakedRail& rail;
  const GltfExportOptions& options;
  const std::string where;  ///< "/rails/N", where its errors are located

 private:
  const ExportSource& source_;
  const double start_, end_;
  const bool clamp_;
};

// Translation keys: times, values (CUBICSPLINE: in-tangent, value, out-tangent per key) and their
// interpolation.
struct TranslationKeys {
  std::vector<double> times;
  std::vector<float> values;
  const char* interpolation = "CUBICSPLINE";
};

// `keys` timing: one key per knot with the Bézier form's tangents (out 3(P1 - P0) / dt, in
// 3(P3 - P2) / dt); a step path: STEP keys at the knots.
Status keyed_translation(const RailExport& rx, TranslationKeys* keys) {
  const BakedPath& path = rx.rail.path();
  const std::vector<double>& knots = path.knots();
  const SegmentView seg = path.segments();
  const std::size_t n = seg.size();
  // With time-keyed channels the motion may begin before the path's first key: the path's key
  // times are then placed on the channels' clock.
  const bool channels = rx.rail.channels().any();
  for (double k : knots)
    keys->times.push_back(channels ? rx.rail.channel_origin() + k : rx.start() + (k - knots.front()));
  if (path.kind() == PathKind::kStep) {
    keys->interpolation = "STEP";
    for (std::size_t k = 0; k < keys->times.size(); ++k)
      if (Status s = push_vec(rx.vec_to_gltf(k < n ? seg[k].p[0] : path.end_point()), rx.where, &keys->values); !s) return s;
    return Status();
  }
  for (std::size_t k = 0; k <= n; ++k) {
    const glm::dvec3 in = k == 0 ? glm::dvec3(0.0) : 3.0 * (seg[k - 1].p[3] - seg[k - 1].p[2]) / (knots[k] - knots[k - 1]);
    const glm::dvec3 out = k == n ? glm::dvec3(0.0) : 3.0 * (seg[k].p[1] - seg[k].p[0]) / (knots[k + 1] - knots[k]);
    const glm::dvec3 value = k < n ? seg[k].p[0] : seg[n - 1].p[3];
    for (const glm::dvec3& v : {in, value, out})
      if (Status s = push_vec(rx.vec_to_gltf(v), rx.where, &keys->values); !s) return s;
  }
  return Status();
}

// One key of the sampled channels: the rail at the key time and its time derivatives on either
// side (the same inside a smooth stretch; one-sided where the rail passes a knot or a key, where
// the derivatives jump), for CUBICSPLINE keys whose tangents are the rail's own.
struct KeySample {
  double time = 0.0;  // the rail time the key is written at (float32-exact)
  RailSample at;
  glm::dvec3 velocity_in{0.0}, velocity_out{0.0};
  glm::dvec3 spin_in{0.0}, spin_out{0.0};    // angular velocity (world axis times rad/s)
  glm::dvec3 scale_in{0.0}, scale_out{0.0};  // d scale / dt
  double yfov_in = 0.0, yfov_out = 0.0;      // d yfov / dt
};

// d value / dt from one side (side = -1: before t, +1: after), second order, over steps of h.
template <typename F>
auto one_sided(const F& value, double t, double side, double h) {
  const auto v0 = value(t), v1 = value(t + side * h), v2 = value(t + 2.0 * side * h);
  return (-3.0 * v0 + 4.0 * v1 - v2) * (side / (2.0 * h));
}

// The rail's key at `time`; at an `event` (where it passes a knot or a key) the derivatives on each
// side, taken just off it (a double-precision time found by bisection; the key is written at its
// float32 rounding). Scale and yfov rates by one-sided differences within the neighbouring gaps.
KeySample sample_key(const RailExport& rx, double time, bool event, double gap_before, double gap_after) {
  KeySample key;
  key.time = rx.key_time(time);
  key.at = rx.sample_exact(key.time);
  const double off = 1e-9 * std::max(1.0, std::fabs(time));
  const RailSample before = event ? rx.sample_exact(time - off) : key.at;
  const RailSample after = event ? rx.sample_exact(time + off) : key.at;
  key.velocity_in = before.velocity, key.velocity_out = after.velocity;
  key.spin_in = before.angular_velocity, key.spin_out = after.angular_velocity;
  auto scale_at = [&](double t) { return rx.sample_exact(t).transform.scale; };
  auto yfov_at = [&](double t) { return rx.sample_exact(t).yfov; };
  const double t = event ? time : key.time;
  if (gap_before > 0.0) {
    key.scale_in = one_sided(scale_at, t, -1.0, 1e-3 * gap_before);
    if (rx.rail.has_camera()) key.yfov_in = one_sided(yfov_at, t, -1.0, 1e-3 * gap_before);
  }
  if (gap_after > 0.0) {
    key.scale_out = one_sided(scale_at, t, 1.0, 1e-3 * gap_after);
    if (rx.rail.has_camera()) key.yfov_out = one_sided(yfov_at, t, 1.0, 1e-3 * gap_after);
  }
  if (gap_before == 0.0) key.scale_in = key.scale_out, key.yfov_in = key.yfov_out;
  if (gap_after == 0.0) key.scale_out = key.scale_in, key.yfov_out = key.yfov_in;
  return key;
}

// The rail's keys at `times` (merged, ascending); `events` are the times among them where it
// passes a knot or a key.
std::vector<KeySample> sample_rail_keys(const RailExport& rx, const std::vector<double>& times, const std::vector<double>& events) {
  std::vector<KeySample> keys;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double gap_before = k > 0 ? times[k] - times[k - 1] : 0.0;
    const double gap_after = k + 1 < times.size() ? times[k + 1] - times[k] : 0.0;
    const bool event = std::binary_search(events.begin(), events.end(), times[k]);
    keys.push_back(sample_key(rx, times[k], event, gap_before, gap_after));
  }
  return keys;
}

// The cubic Hermite of glTF's CUBICSPLINE between values a, b with out-tangent ta of a and
// in-tangent tb of b (per second) over td seconds, at fraction u.
template <typename T>
T hermite(const T& a, const T& ta, const T& b, const T& tb, double td, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a + td * (u3 - 2 * u2 + u) * ta + (-2 * u3 + 3 * u2) * b + td * (u3 - u2) * tb;
}

// The largest error at the middle of the keys' interval [a, b] of what a player draws from them,
// against the rail there: position (relative to `size`), rotation (radians), yfov (radians),
// each divided by its target (1e-6 of the size, 1e-5 rad, 1e-6 rad); > 1 means too coarse.
double interval_error(const RailExport& rx, const KeySample& a, const KeySample& b, double size, bool positions) {
  const double td = b.time - a.time;
  if (!(td > 0.0)) return 0.0;
  const RailSample want = rx.sample_exact(a.time + 0.5 * td);
  double worst = 0.0;
  if (positions) {
    const glm::dvec3 p = hermite(a.at.transform.position, a.velocity_out, b.at.transform.position, b.velocity_in, td, 0.5);
    worst = std::max(worst, glm::length(p - want.transform.position) / (1e-6 * size));
  }
  auto rate = [](const glm::dvec3& w, const glm::dquat& q) { return 0.5 * (glm::dquat(0.0, w.x, w.y, w.z) * q); };
  const glm::dquat qa = glm::normalize(a.at.transform.rotation);
  const double sign = glm::dot(qa, b.at.transform.rotation) < 0.0 ? -1.0 : 1.0;
  const glm::dquat qb = sign * glm::normalize(b.at.transform.rotation);
  const glm::dquat q = glm::normalize(hermite(qa, rate(a.spin_out, qa), qb, rate(b.spin_in, qb), td, 0.5));
  const glm::dquat d = glm::conjugate(q) * glm::normalize(want.transform.rotation);
  const double angle = 2.0 * std::asin(std::min(1.0, glm::length(glm::dvec3(d.x, d.y, d.z))));
  worst = std::max(worst, angle / 1e-5);
  if (rx.rail.has_camera()) {
    const double yfov = hermite(a.at.yfov, a.yfov_out, b.at.yfov, b.yfov_in, td, 0.5);
    worst = std::max(worst, std::fabs(yfov - want.yfov) / 1e-6);
  }
  return worst;
}

// Adds a key in the middle of every interval whose middle misses the rail by more than a quarter
// of a target, until none does, an interval is down to 1e-6 s or to neighbouring float32 times,
// or the keys reach 8 times the frame keys plus 1,000 (or max_keys): where the rail turns without
// bound (a cusp) it is followed as far as that allows.
void refine_keys(const RailExport& rx, std::vector<KeySample>* keys) {
  const std::size_t cap = std::min(rx.options.max_keys, 8 * keys->size() + 1000);
  glm::dvec3 lo(0.0), hi(0.0);
  for (std::size_t k = 0; k < keys->size(); ++k) {
    const glm::dvec3& p = (*keys)[k].at.transform.position;
    lo = k ? glm::min(lo, p) : p;
    hi = k ? glm::max(hi, p) : p;
  }
  const double size = std::max(glm::length(hi - lo), 1e-9);
  // Keys timing writes exact Bézier keys for the translation (unless DCC-safe keys are asked for).
  const bool positions = rx.rail.timing_mode() != TimingMode::kKeys || rx.options.dcc_safe;
  for (int pass = 0; pass < 24; ++pass) {
    std::vector<KeySample> refined;
    bool added = false;
    for (std::size_t k = 0; k < keys->size(); ++k) {
      refined.push_back((*keys)[k]);
      if (k + 1 == keys->size()) break;
      const KeySample& a = (*keys)[k];
      const KeySample& b = (*keys)[k + 1];
      const double td = b.time - a.time;
      const double middle = rx.key_time(a.time + 0.5 * td);
      if (td > 1e-6 && middle > a.time && middle < b.time && refined.size() + (keys->size() - k) < cap &&
          interval_error(rx, a, b, size, positions) > 0.25) {
        refined.push_back(sample_key(rx, a.time + 0.5 * td, false, 0.5 * td, 0.5 * td));
        added = true;
      }
    }
    *keys = std::move(refined);
    if (!added) break;
  }
}

// Other timings: the keys' exact positions with the velocity on either side as tangents.
Status sampled_translation(const RailExport& rx, const std::vector<KeySample>& samples, TranslationKeys* keys) {
  for (const KeySample& key : samples) {
    keys->times.push_back(key.time);
    for (const glm::dvec3& v : {key.velocity_in, key.at.transform.position, key.velocity_out})
      if (Status st = push_vec(rx.vec_to_gltf(v), rx.where, &keys->values); !st) return st;
  }
  return Status();
}

Status write_translation(const RailExport& rx, const std::vector<KeySample>& samples, int node_index, ExportDoc* out) {
  TranslationKeys keys;
  // Keyed (exact Bézier tangents) under `keys` timing, unless DCC-safe keys are asked for (a step
  // path stays keyed: STEP needs no tangents).
  const bool keyed = rx.rail.timing_mode() == TimingMode::kKeys &&
                     (!rx.options.dcc_safe || rx.rail.path().kind() == PathKind::kStep);
  if (Status s = keyed ? keyed_translation(rx, &keys) : sampled_translation(rx, samples, &keys);
      !s)
    return s;
  // CUBICSPLINE needs two keys (found by fuzz_export_roundtrip: a zero-duration rail has one
  // frame): one key is written as LINEAR with its value only.
  if (keys.times.size() == 1 && keys.values.size() == 9 && std::string(keys.interpolation) == "CUBICSPLINE") {
    keys.values = {keys.values[3], keys.values[4], keys.values[5]};
    keys.interpolation = "LINEAR";
  }
  std::vector<float> times32;
  if (Status s = times_to_f32(keys.times, rx.where + "/translation", &times32); !s) return s;
  const int input = out->buffer.add(times32, "SCALAR", times32.size(), true);
  const int output = out->buffer.add(keys.values, "VEC3", keys.values.size() / 3, false);
  out->add_channel(input, output, keys.interpolation, node_target(node_index, "translation"));
  return Status();
}

// The sampled keys in glTF's frame as CUBICSPLINE data (in-tangent, value, out-tangent per key):
// rotations (kept in one hemisphere; tangents dq/dt = (0, w) q / 2 from the angular velocity),
// scales and yfov; and the first key (the node's rest values and the camera's).
struct FrameKeys {
  std::vector<float> times, rotations, scales, yfovs;
  bool scaled = false, yfov_changes = false;
  RailSample first;
  glm::dvec3 first_position{0.0};
  glm::dquat first_rotation{1.0, 0.0, 0.0, 0.0};
};

Status push_quat(const glm::dquat& q, const std::string& where, std::vector<float>* out) {
  for (double c : {q.x, q.y, q.z, q.w}) {
    float value = 0.0f;
    if (Status st = to_f32(c, where, &value); !st) return st;
    out->push_back(value);
  }
  return Status();
}

Status sample_frames(const RailExport& rx, const std::vector<KeySample>& samples, FrameKeys* f) {
  std::vector<double> times;
  for (const KeySample& key : samples) times.push_back(key.time);
  if (Status s = times_to_f32(times, rx.where + "/rotation", &f->times); !s) return s;
  glm::dquat previous(1.0, 0.0, 0.0, 0.0);
  const double first_yfov = samples.front().at.yfov;
  const std::size_t n = samples.size();
  for (std::size_t j = 0; j < n; ++j) {
    const KeySample& key = samples[j];
    Transform app = key.at.transform;
    app.rotation = glm::normalize(app.rotation);
    // Tangents in the rail's frame, converted like values (the map is linear); none outside the keys.
    auto tangent = [&](const glm::dvec3& w) {
      Transform t;
      t.rotation = 0.5 * (glm::dquat(0.0, w.x, w.y, w.z) * app.rotation);
      return app_to_gltf(t, rx.options.up_axis, rx.options.unit_scale).rotation;
    };
    auto scale_rate = [&](const glm::dvec3& v) {
      Transform t;
      t.scale = v;
      return app_to_gltf(t, rx.options.up_axis, rx.options.unit_scale).scale;
    };
    const Transform g = app_to_gltf(app, rx.options.up_axis, rx.options.unit_scale);
    const double sign = j > 0 && glm::dot(g.rotation, previous) < 0.0 ? -1.0 : 1.0;  // one hemisphere
    const glm::dquat q = sign * g.rotation;
    previous = q;
    const glm::dquat zero(0.0, 0.0, 0.0, 0.0);
    const glm::dquat in = j > 0 ? sign * tangent(key.spin_in) : zero, out = j + 1 < n ? sign * tangent(key.spin_out) : zero;
    for (const glm::dquat& e : {in, q, out})
      if (Status st = push_quat(e, rx.where + "/rotation", &f->rotations); !st) return st;
    const glm::dvec3 s_in = j > 0 ? scale_rate(key.scale_in) : glm::dvec3(0.0);
    const glm::dvec3 s_out = j + 1 < n ? scale_rate(key.scale_out) : glm::dvec3(0.0);
    for (const glm::dvec3& e : {s_in, g.scale, s_out})
      if (Status st = push_vec(e, rx.where + "/scale", &f->scales); !st) return st;
    if (g.scale != glm::dvec3(1.0)) f->scaled = true;
    for (double e : {j > 0 ? key.yfov_in : 0.0, key.at.yfov, j + 1 < n ? key.yfov_out : 0.0}) {
      float fy = 0.0f;
      if (Status st = to_f32(e, rx.where + "/camera/yfov", &fy); !st) return st;
      f->yfovs.push_back(fy);
    }
    if (j == 0) {
      f->first = key.at;
      f->first_position = g.position;
      f->first_rotation = q;
    } else if (key.at.yfov != first_yfov) {
      f->yfov_changes = true;
    }
  }
  return Status();
}

double f32(double v) { return static_cast<double>(static_cast<float>(v)); }

// What a time-keyed channel holds, for its conversion to glTF's frame.
enum class ChannelKind { kRotation, kScale, kCameraAngle, kCameraDistance };

// One element (value or tangent) of a time-keyed channel in glTF's frame: app_to_gltf is linear in
// a rotation's components and in a scale's, so tangents convert as values do; camera distances are
// divided by the unit scale, angles kept.
void element_to_gltf(const RailExport& rx, ChannelKind kind, const double* in, double* out) {
  Transform t;
  switch (kind) {
    case ChannelKind::kRotation: {
      t.rotation = glm::dquat(in[3], in[0], in[1], in[2]);
      const glm::dquat q = app_to_gltf(t, rx.options.up_axis, rx.options.unit_scale).rotation;
      out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
      return;
    }
    case ChannelKind::kScale: {
      t.scale = glm::dvec3(in[0], in[1], in[2]);
      const glm::dvec3 v = app_to_gltf(t, rx.options.up_axis, rx.options.unit_scale).scale;
      out[0] = v.x, out[1] = v.y, out[2] = v.z;
      return;
    }
    case ChannelKind::kCameraAngle: out[0] = in[0]; return;
    case ChannelKind::kCameraDistance: out[0] = in[0] / rx.options.unit_scale; return;
  }
}

// A time-keyed channel written as it is: its key times (on the rail's clock), its interpolation,
// its values and tangents; the sampler glTF players run is then the rail's own.
Status write_time_channel(const RailExport& rx, const TimeChannel& ch, ChannelKind kind, const char* name, json target,
                          ExportDoc* out) {
  const std::size_t components = kind == ChannelKind::kRotation ? 4 : kind == ChannelKind::kScale ? 3 : 1;
  const std::string where = rx.where + "/channels/" + name;
  std::vector<double> times;
  for (double t : ch.times) times.push_back(rx.rail.channel_origin() + t);
  std::vector<float> times32, values;
  if (Status s = times_to_f32(times, where + "/times", &times32); !s) return s;
  for (std::size_t e = 0; e * components < ch.values.size(); ++e) {
    double converted[4];
    element_to_gltf(rx, kind, ch.values.data() + e * components, converted);
    for (std::size_t i = 0; i < components; ++i) {
      float f = 0.0f;
      if (Status s = to_f32(converted[i], where + "/values", &f); !s) return s;
      values.push_back(f);
    }
  }
  const char* type = components == 4 ? "VEC4" : components == 3 ? "VEC3" : "SCALAR";
  const int input = out->buffer.add(times32, "SCALAR", times32.size(), true);
  const int output = out->buffer.add(values, type, values.size() / components, false);
  out->add_channel(input, output, key_interpolation_name(ch.interpolation), std::move(target));
  return Status();
}

json camera_pointer(std::size_t camera, const char* property) {
  const std::string pointer = "/cameras/" + std::to_string(camera) + "/perspective/" + property;
  return {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", pointer}}}}}};
}

// The camera's time-keyed channels (yfov, znear, zfar) through KHR_animation_pointer.
Status write_camera_channels(const RailExport& rx, std::size_t camera, ExportDoc* out) {
  const RailChannels& c = rx.rail.channels();
  const std::tuple<const TimeChannel*, ChannelKind, const char*> list[] = {
      {&c.yfov, ChannelKind::kCameraAngle, "yfov"},
      {&c.znear, ChannelKind::kCameraDistance, "znear"},
      {&c.zfar, ChannelKind::kCameraDistance, "zfar"}};
  for (const auto& [ch, kind, name] : list) {
    if (ch->empty()) continue;
    if (Status s = write_time_channel(rx, *ch, kind, name, camera_pointer(camera, name), out); !s) return s;
    out->uses_pointer = true;
  }
  return Status();
}

// A perspective camera with the first frame's values (a finite zfar), and its yfov channel through
// KHR_animation_pointer when the yfov changes.
Status write_camera(const RailExport& rx, const FrameKeys& f, int frame_input, const char* interpolation, json* node,
                    ExportDoc* out) {
  const std::size_t camera_index = out->cameras.size();
  float zn = 0.0f, zf = 0.0f;
  if (Status st = to_f32(f.first.znear / rx.options.unit_scale, rx.where + "/camera/znear", &zn); !st) return st;
  if (Status st = to_f32(f.first.zfar / rx.options.unit_scale, rx.where + "/camera/zfar", &zf); !st) return st;
  if (!(zn > 0.0f) || !(zf > zn))
    return Status(ErrorCode::kOutOfRange, rx.where + "/camera", "znear/zfar do not fit float32 as 0 < znear < zfar");
  out->cameras.push_back({{"name", (*node)["name"]},
                          {"type", "perspective"},
                          {"perspective",
                           {{"yfov", f32(f.first.yfov)},
                            {"znear", static_cast<double>(zn)},
                            {"zfar", static_cast<double>(zf)}}}});
  (*node)["camera"] = camera_index;
  if (Status st = write_camera_channels(rx, camera_index, out); !st) return st;
  if (f.yfov_changes && rx.rail.channels().yfov.empty()) {
    const int output = out->buffer.add(f.yfovs, "SCALAR", f.yfovs.size(), false);
    out->add_channel(frame_input, output, interpolation, camera_pointer(camera_index, "yfov"));
    out->uses_pointer = true;
  }
  return Status();
}

// CUBICSPLINE data of `components` numbers per element, or, with a single key (CUBICSPLINE needs
// two), its value alone as LINEAR.
const char* cubic_or_single(std::vector<float>* data, std::size_t components) {
  if (data->size() != 3 * components) return "CUBICSPLINE";
  *data = std::vector<float>(data->begin() + static_cast<long>(components), data->begin() + static_cast<long>(2 * components));
  return "LINEAR";
}

// Rotation, scale (when some key is not (1, 1, 1)) and yfov as CUBICSPLINE keys with the rail's
// rates as tangents, or the rail's time-keyed channels as they are; the node's rest values and
// its camera.
Status write_frame_channels(const RailExport& rx, const std::vector<KeySample>& samples, int node_index, json* node,
                            ExportDoc* out) {
  FrameKeys f;
  if (Status s = sample_frames(rx, samples, &f); !s) return s;
  const char* interpolation = cubic_or_single(&f.rotations, 4);
  cubic_or_single(&f.scales, 3);
  cubic_or_single(&f.yfovs, 1);
  const RailChannels& channels = rx.rail.channels();
  const int frame_input = out->buffer.add(f.times, "SCALAR", f.times.size(), true);
  if (!channels.rotation.empty()) {
    json target = node_target(node_index, "rotation");
    if (Status s = write_time_channel(rx, channels.rotation, ChannelKind::kRotation, "rotation", target, out); !s) return s;
  } else {
    const int rotation_output = out->buffer.add(f.rotations, "VEC4", f.rotations.size() / 4, false);
    out->add_channel(frame_input, rotation_output, interpolation, node_target(node_index, "rotation"));
  }
  if (!channels.scale.empty()) {
    json target = node_target(node_index, "scale");
    if (Status s = write_time_channel(rx, channels.scale, ChannelKind::kScale, "scale", target, out); !s) return s;
  } else if (f.scaled) {
    const int output = out->buffer.add(f.scales, "VEC3", f.scales.size() / 3, false);
    out->add_channel(frame_input, output, interpolation, node_target(node_index, "scale"));
  }
  // Rest values: the first frame (what a viewer shows without playing the animation).
  (*node)["translation"] = {f32(f.first_position.x), f32(f.first_position.y), f32(f.first_position.z)};
  (*node)["rotation"] = {f32(f.first_rotation.x), f32(f.first_rotation.y), f32(f.first_rotation.z), f32(f.first_rotation.w)};
  if (rx.rail.has_camera()) return write_camera(rx, f, frame_input, interpolation, node, out);
  return Status();
}

// A curve through keys as an importer that drops the tangents draws it: Blender's auto-clamped
// handles on each component (the slope at a key the mean of the neighbouring secant slopes, its
// handles 1/2.5614 of the interval long in time, flat at a local extremum and at the first and
// last keys, a handle that would pass a neighbour's value clamped to it and the other realigned).
struct AutoHandles {
  double left_dt = 0.0, left_dv = 0.0, right_dt = 0.0, right_dv = 0.0;
};

AutoHandles auto_clamped(const std::vector<double>& t, const std::vector<double>& v, std::size_t k) {
  constexpr double kHandle = 2.5614;
  AutoHandles h;
  const std::size_t n = t.size();
  if (k > 0) h.left_dt = (t[k] - t[k - 1]) / kHandle;
  if (k + 1 < n) h.right_dt = (t[k + 1] - t[k]) / kHandle;
  if (k == 0 || k + 1 == n) return h;  // the ends: flat
  const double slope = 0.5 * ((v[k] - v[k - 1]) / (t[k] - t[k - 1]) + (v[k + 1] - v[k]) / (t[k + 1] - t[k]));
  h.left_dv = -slope * h.left_dt;
  h.right_dv = slope * h.right_dt;
  const double before = v[k - 1] - v[k], after = v[k + 1] - v[k];
  if ((before <= 0.0 && after <= 0.0) || (before >= 0.0 && after >= 0.0)) {
    h.left_dv = h.right_dv = 0.0;  // an extremum
    return h;
  }
  // Clamped: a handle may not go beyond its neighbour's value; the other follows its slope.
  if ((before < 0.0 && h.left_dv < before) || (before > 0.0 && h.left_dv > before)) {
    h.left_dv = before;
    h.right_dv = -h.left_dv / h.left_dt * h.right_dt;
  }
  if ((after < 0.0 && h.right_dv < after) || (after > 0.0 && h.right_dv > after)) {
    h.right_dv = after;
    h.left_dv = -h.right_dv / h.right_dt * h.left_dt;
  }
  return h;
}

// The 2D Bézier (t0, v0), (t0 + a.right_dt, v0 + a.right_dv), (t1 - b.left_dt, v1 + b.left_dv),
// (t1, v1) at time `time` (its time coordinate is monotone: solved by bisection).
double bezier_at_time(double t0, double v0, const AutoHandles& a, double t1, double v1, const AutoHandles& b, double time) {
  const double x1 = t0 + a.right_dt, x2 = t1 - b.left_dt, y1 = v0 + a.right_dv, y2 = v1 + b.left_dv;
  auto at = [](double p0, double p1, double p2, double p3, double s) {
    const double r = 1.0 - s;
    return r * r * r * p0 + 3.0 * r * r * s * p1 + 3.0 * r * s * s * p2 + s * s * s * p3;
  };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (at(t0, x1, x2, t1, mid) < time ? lo : hi) = mid;
  }
  return at(v0, y1, y2, v1, 0.5 * (lo + hi));
}

// DCC-safe keys: adds a key in the middle of every interval where the auto-clamped curve through
// the keys' positions misses the rail by more than half of options.dcc_tolerance of the size (at
// a quarter, the middle and three quarters), until none does or the keys reach the cap.
void refine_for_auto_handles(const RailExport& rx, std::vector<KeySample>* keys) {
  glm::dvec3 lo(0.0), hi(0.0);
  for (std::size_t k = 0; k < keys->size(); ++k) {
    const glm::dvec3& p = (*keys)[k].at.transform.position;
    lo = k ? glm::min(lo, p) : p;
    hi = k ? glm::max(hi, p) : p;
  }
  const double tolerance = 0.5 * rx.options.dcc_tolerance * std::max(glm::length(hi - lo), 1e-9);
  const std::size_t cap = std::min(rx.options.max_keys, 16 * keys->size() + 1000);
  for (int pass = 0; pass < 32; ++pass) {
    const std::size_t n = keys->size();
    std::vector<double> t(n), v[3];
    for (int c = 0; c < 3; ++c) v[c].resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      t[k] = (*keys)[k].time;
      for (int c = 0; c < 3; ++c) v[c][k] = (*keys)[k].at.transform.position[c];
    }
    std::vector<KeySample> refined;
    bool added = false;
    for (std::size_t k = 0; k < n; ++k) {
      refined.push_back((*keys)[k]);
      if (k + 1 == n) break;
      const double td = t[k + 1] - t[k];
      const double middle = rx.key_time(t[k] + 0.5 * td);
      if (!(td > 1e-6 && middle > t[k] && middle < t[k + 1] && refined.size() + (n - k) < cap)) continue;
      double worst = 0.0;
      for (double f : {0.25, 0.5, 0.75}) {
        const double time = t[k] + f * td;
        glm::dvec3 drawn;
        for (int c = 0; c < 3; ++c)
          drawn[c] = bezier_at_time(t[k], v[c][k], auto_clamped(t, v[c], k), t[k + 1], v[c][k + 1], auto_clamped(t, v[c], k + 1), time);
        worst = std::max(worst, glm::length(drawn - rx.sample_exact(time).transform.position));
      }
      if (worst > tolerance) {
        refined.push_back(sample_key(rx, t[k] + 0.5 * td, false, 0.5 * td, 0.5 * td));
        added = true;
      }
    }
    *keys = std::move(refined);
    if (!added) break;
  }
}

// The keys of a rail's sampled channels: every 1/fps s, the knot times, and where it passes a
// knot or a roll/scale/yfov key; refused beyond options.max_keys before any is made.
Result<std::vector<KeySample>> rail_keys(const RailExport& rx) {
  const double T = rx.rail.duration();
  const double estimate = T * rx.options.fps + 2.0 + static_cast<double>(rx.rail.path().knots().size()) +
                          static_cast<double>(rx.rail.key_distances().size());
  if (!(estimate <= static_cast<double>(rx.options.max_keys))) {
    return Status(ErrorCode::kLimitExceeded, rx.where,
                  "a motion of " + std::to_string(T) + " s at " + std::to_string(rx.options.fps) + " fps needs about " +
                      std::to_string(estimate) + " keys, more than the limit of " + std::to_string(rx.options.max_keys) +
                      " (GltfExportOptions::max_keys; lower the fps)");
  }
  std::vector<double> events;
  const std::vector<double> times = with_event_times(rx.rail, frame_times(rx.rail, rx.options.fps), &events);
  std::vector<KeySample> keys = sample_rail_keys(rx, times, events);
  refine_keys(rx, &keys);
  if (rx.options.dcc_safe) refine_for_auto_handles(rx, &keys);
  return keys;
}

// Rail r: its node, named after the rail, with every channel.
Status export_rail(const ExportSource& source, const GltfExportOptions& options, ExportDoc* out) {
  const RailExport rx(source, options);
  const std::size_t r = source.number;
  const int node_index = static_cast<int>(out->doc["nodes"].size());
  json node = {{"name", rx.rail.name().empty() ? "rail " + std::to_string(r) : rx.rail.name()}};
  Result<std::vector<KeySample>> keys = rail_keys(rx);
  if (!keys) return keys.status();
  if (Status s = write_translation(rx, keys.value(), node_index, out); !s) return s;
  if (Status s = write_frame_channels(rx, keys.value(), node_index, &node, out); !s) return s;
  out->doc["nodes"].push_back(node);
  return Status();
}

// Scene, cameras, the animation and the buffer (embedded as base64 for .gltf).
void finish_document(const GltfExportOptions& options, ExportDoc* out) {
  json& doc = out->doc;
  json scene_nodes = json::array();
  for (std::size_t i = 0; i < doc["nodes"].size(); ++i) scene_nodes.push_back(i);
  doc["scenes"] = json::array({{{"nodes", scene_nodes}}});
  doc["scene"] = 0;
  if (!out->cameras.empty()) doc["cameras"] = out->cameras;
  doc["animations"] =
      json::array({{{"name", options.animation_name}, {"samplers", out->samplers}, {"channels", out->channels}}});
  if (out->uses_pointer) doc["extensionsUsed"] = json::array({"KHR_animation_pointer"});
  const std::string& bin = out->buffer.bytes();
  json buf = {{"byteLength", bin.size()}};
  if (!options.binary) buf["uri"] = "data:application/octet-stream;base64," + base64(bin);
  doc["buffers"] = json::array({buf});
}

// .gltf text (2-space indent, a final newline) or a GLB with the buffer as its BIN chunk.
Result<std::string> encode(const ExportDoc& out, bool binary) {
  std::string text = out.doc.dump(binary ? -1 : 2);
  if (!binary) return text + "\n";
  const std::string& bin = out.buffer.bytes();
  if (gltf_glb::glb_size(text.size(), bin.size(), true) > std::numeric_limits<std::uint32_t>::max())
    return Status(ErrorCode::kLimitExceeded, "", "GLB larger than 4 GiB");
  return gltf_glb::make_glb(text, bin, true);
}

Result<std::string> export_impl(const std::vector<ExportSource>& rails, const GltfExportOptions& options) {
  if (rails.empty()) return Status(ErrorCode::kOutOfRange, "rails", "nothing to export (no rails)");
  if (!(options.fps > 0.0) || !std::isfinite(options.fps))
    return Status(ErrorCode::kOutOfRange, "fps", "must be a positive finite number");
  if (Status s = check_gltf_axes(options.up_axis, options.unit_scale); !s) return s;
  ExportDoc out;
  for (const ExportSource& rail : rails) {
    if (!rail.set && rail.rail->looks_at_rail())
      return Status(ErrorCode::kUnsupported, "/rails/" + std::to_string(rail.number) + "/orientation/target_rail",
                    "a rail that looks at another rail is exported with its set (export_gltf(const RailSet&))");
    if (Status s = export_rail(rail, options, &out); !s) return s;
  }
  finish_document(options, &out);
  return encode(out, options.binary);
}

// Exports, turning exceptions (out of memory in the JSON library) into an error.
Result<std::string> export_sources(const std::vector<ExportSource>& rails, const GltfExportOptions& options) {
  try {
    return export_impl(rails, options);
  } catch (const std::exception& e) {
    return Status(ErrorCode::kIoError, "", std::string("glTF export failed: ") + e.what());
  }
}

std::vector<ExportSource> sources_of(const RailSet& set) {
  std::vector<ExportSource> rails;
  for (std::size_t r = 0; r < set.rails().size(); ++r) rails.push_back({&set.rails()[r], &set, r, set.file_index(r)});
  return rails;
}

std::vector<ExportSource> sources_of(const std::vector<const BakedRail*>& list) {
  std::vector<ExportSource> rails;
  for (std::size_t r = 0; r < list.size(); ++r) rails.push_back({list[r], nullptr, 0, r});
  return rails;
}

// The extension's format, kUnsupported for any other.
Status format_of(const std::string& filename, GltfExportOptions* options) {
  std::string lower;
  for (char c : filename) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  const auto ends_with = [&](const char* ext) {
    const std::size_t n = std::strlen(ext);
    return lower.size() >= n && lower.compare(lower.size() - n, n, ext) == 0;
  };
  if (ends_with(".glb")) options->binary = true;
  else if (ends_with(".gltf")) options->binary = false;
  else return Status(ErrorCode::kUnsupported, "", filename + ": the file name must end in .glb or .gltf");
  return Status();
}

Status write_sources(const std::vector<ExportSource>& rails, const std::string& filename, GltfExportOptions options) {
  if (Status s = format_of(filename, &options); !s) return s;
  Result<std::string> bytes = export_sources(rails, options);
  if (!bytes) return bytes.status();
  return write_file_atomic(filename, bytes.value());
}

}  // namespace

Result<std::string> export_gltf(const RailSet& set, const GltfExportOptions& options) {
  return export_sources(sources_of(set), options);
}

Result<std::string> export_gltf(const std::vector<const BakedRail*>& rails, const GltfExportOptions& options) {
  for (std::size_t r = 0; r < rails.size(); ++r)
    if (!rails[r]) return Status(ErrorCode::kMissingField, "/rails/" + std::to_string(r), "null rail");
  return export_sources(sources_of(rails), options);
}

Status write_gltf_file(const RailSet& set, const std::string& filename, GltfExportOptions options) {
  return write_sources(sources_of(set), filename, options);
}

Status write_gltf_file(const std::vector<const BakedRail*>& rails, const std::string& filename, GltfExportOptions options) {
  for (std::size_t r = 0; r < rails.size(); ++r)
    if (!rails[r]) return Status(ErrorCode::kMissingField, "/rails/" + std::to_string(r), "null rail");
  return write_sources(sources_of(rails), filename, options);
}

}  // namespace pathrail
