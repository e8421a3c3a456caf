// Rails out as glTF 2.0 (see gltf.hpp, export_gltf). The JSON is written here with nlohmann-json
// (tinygltf 2.7.0 would write "node": -1 on pointer channels and "zfar": 0 on infinite cameras),
// the binary buffer by hand; .glb or embedded .gltf.
#include <algorithm>
#include <cfloat>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

void put_u32(std::string* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

// The key times of the sampled channels: every 1/fps from the start, then the end; for `keys`
// timing the knot times too (so keyed orientations hit their keys).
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
    for (double k : knots) times.push_back(start + (k - knots.front()));
    std::sort(times.begin(), times.end());
    std::vector<double> merged;
    for (double t : times)
      if (merged.empty() || t - merged.back() > eps) merged.push_back(t);
      else if (t == start + T) merged.back() = t;
    times = std::move(merged);
  }
  return times;
}

Result<std::string> export_impl(const RailSet& set, const GltfExportOptions& options) {
  if (set.rails().empty()) return Status(ErrorCode::kOutOfRange, "rails", "nothing to export (no rails)");
  if (!(options.fps > 0.0) || !std::isfinite(options.fps))
    return Status(ErrorCode::kOutOfRange, "fps", "must be a positive finite number");
  if (Status s = check_gltf_axes(options.up_axis, options.unit_scale); !s) return s;
  // Rail frame -> glTF frame (app_to_gltf): positions and the differences of positions (tangents,
  // velocities) alike, since the map is linear.
  const auto vec_to_gltf = [&](const glm::dvec3& v) {
    Transform t;
    t.position = v;
    return app_to_gltf(t, options.up_axis, options.unit_scale).position;
  };
  json doc = json::object();
  doc["asset"] = {{"version", "2.0"}, {"generator", "pathrail"}};
  doc["bufferViews"] = json::array();
  doc["accessors"] = json::array();
  doc["nodes"] = json::array();
  BufferWriter buffer(&doc);
  json samplers = json::array(), channels = json::array(), cameras = json::array();
  bool uses_pointer = false;

  for (std::size_t r = 0; r < set.rails().size(); ++r) {
    const BakedRail& rail = set.rails()[r];
    const BakedPath& path = rail.path();
    const std::string where = "/rails/" + std::to_string(r);
    const double start = rail.start_time(), end = rail.start_time() + rail.duration();
    const bool clamp = rail.wrap() == WrapMode::kClamp;
    // Samples the rail for a key at motion time t: at t rounded to float32, the time the key is
    // written with, so a player reading the key gets the rail's value at that very time (near a
    // cusp the orientation turns so fast that half a float ulp of time moved it by 0.01 rad: found
    // by fuzz_export_roundtrip); kept inside the motion. The very end of a looping rail is taken
    // just before it wraps round (its motion's last value, as on a clamped rail).
    const auto sample = [&](double t) {
      double at = std::fabs(t) <= FLT_MAX ? static_cast<double>(static_cast<float>(t)) : t;
      at = std::min(std::max(at, start), end);
      if (!clamp && at >= end && rail.duration() > 0.0) at = std::nextafter(end, -INFINITY);
      return set.sample(r, at);
    };
    const int node_index = static_cast<int>(doc["nodes"].size());
    json node = {{"name", rail.name().empty() ? "rail " + std::to_string(r) : rail.name()}};

    // --- translation
    std::vector<double> key_times;
    std::vector<float> values;
    const char* interpolation = "CUBICSPLINE";
    if (rail.timing_mode() == TimingMode::kKeys) {
      const std::vector<double>& knots = path.knots();
      const std::vector<BezierSegment>& seg = path.segments();
      const std::size_t n = seg.size();
      for (double k : knots) key_times.push_back(start + (k - knots.front()));
      if (path.kind() == PathKind::kStep) {
        interpolation = "STEP";
        for (std::size_t k = 0; k < key_times.size(); ++k)
          if (Status s = push_vec(vec_to_gltf(k < n ? seg[k].p[0] : path.end_point()), where, &values); !s) return s;
      } else {
        for (std::size_t k = 0; k <= n; ++k) {
          const glm::dvec3 in = k == 0 ? glm::dvec3(0.0) : 3.0 * (seg[k - 1].p[3] - seg[k - 1].p[2]) / (knots[k] - knots[k - 1]);
          const glm::dvec3 out = k == n ? glm::dvec3(0.0) : 3.0 * (seg[k].p[1] - seg[k].p[0]) / (knots[k + 1] - knots[k]);
          const glm::dvec3 value = k < n ? seg[k].p[0] : seg[n - 1].p[3];
          for (const glm::dvec3& v : {in, value, out})
            if (Status s = push_vec(vec_to_gltf(v), where, &values); !s) return s;
        }
      }
    } else {
      key_times = frame_times(rail, options.fps);
      for (double t : key_times) {
        const RailSample s = sample(t);
        for (const glm::dvec3& v : {s.velocity, s.transform.position, s.velocity})
          if (Status st = push_vec(vec_to_gltf(v), where, &values); !st) return st;
      }
    }
    // CUBICSPLINE needs two keys (found by fuzz_export_roundtrip: a zero-duration rail has one
    // frame): one key is written as LINEAR with its value only.
    if (key_times.size() == 1 && values.size() == 9 && std::string(interpolation) == "CUBICSPLINE") {
      values = {values[3], values[4], values[5]};
      interpolation = "LINEAR";
    }
    std::vector<float> times32;
    if (Status s = times_to_f32(key_times, where + "/translation", &times32); !s) return s;
    {
      const int input = buffer.add(times32, "SCALAR", times32.size(), true);
      const int output = buffer.add(values, "VEC3", values.size() / 3, false);
      samplers.push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
      channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node_index}, {"path", "translation"}}}});
    }

    // --- rotation, scale and yfov at the frame rate (LINEAR)
    const std::vector<double> frames = frame_times(rail, options.fps);
    std::vector<float> f_times, rotations, scales, yfovs;
    if (Status s = times_to_f32(frames, where + "/rotation", &f_times); !s) return s;
    bool scaled = false, yfov_changes = false;
    glm::dquat previous(1.0, 0.0, 0.0, 0.0);
    double first_yfov = 0.0;
    glm::dvec3 first_position(0.0);
    glm::dquat first_rotation(1.0, 0.0, 0.0, 0.0);
    RailSample first;
    for (std::size_t j = 0; j < frames.size(); ++j) {
      const RailSample s = sample(frames[j]);
      Transform app = s.transform;
      app.rotation = glm::normalize(app.rotation);
      const Transform g = app_to_gltf(app, options.up_axis, options.unit_scale);
      glm::dquat q = g.rotation;
      if (j > 0 && glm::dot(q, previous) < 0.0) q = -q;  // one hemisphere: no long-way slerps
      previous = q;
      for (double c : {q.x, q.y, q.z, q.w}) {
        float f = 0.0f;
        if (Status st = to_f32(c, where + "/rotation", &f); !st) return st;
        rotations.push_back(f);
      }
      if (Status st = push_vec(g.scale, where + "/scale", &scales); !st) return st;
      if (g.scale != glm::dvec3(1.0)) scaled = true;
      float fy = 0.0f;
      if (Status st = to_f32(s.yfov, where + "/camera/yfov", &fy); !st) return st;
      yfovs.push_back(fy);
      if (j == 0) {
        first = s;
        first_yfov = s.yfov;
        first_position = g.position;
        first_rotation = q;
      } else if (s.yfov != first_yfov) {
        yfov_changes = true;
      }
    }
    const int frame_input = buffer.add(f_times, "SCALAR", f_times.size(), true);
    {
      const int output = buffer.add(rotations, "VEC4", rotations.size() / 4, false);
      samplers.push_back({{"input", frame_input}, {"output", output}, {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node_index}, {"path", "rotation"}}}});
    }
    if (scaled) {
      const int output = buffer.add(scales, "VEC3", scales.size() / 3, false);
      samplers.push_back({{"input", frame_input}, {"output", output}, {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node_index}, {"path", "scale"}}}});
    }
    // Rest values: the first frame (what a viewer shows without playing the animation).
    node["translation"] = {static_cast<double>(static_cast<float>(first_position.x)),
                           static_cast<double>(static_cast<float>(first_position.y)),
                           static_cast<double>(static_cast<float>(first_position.z))};
    node["rotation"] = {static_cast<double>(static_cast<float>(first_rotation.x)), static_cast<double>(static_cast<float>(first_rotation.y)),
                        static_cast<double>(static_cast<float>(first_rotation.z)), static_cast<double>(static_cast<float>(first_rotation.w))};
    if (rail.has_camera()) {
      const std::size_t camera_index = cameras.size();
      float zn = 0.0f, zf = 0.0f;
      if (Status st = to_f32(first.znear / options.unit_scale, where + "/camera/znear", &zn); !st) return st;
      if (Status st = to_f32(first.zfar / options.unit_scale, where + "/camera/zfar", &zf); !st) return st;
      if (!(zn > 0.0f) || !(zf > zn)) return Status(ErrorCode::kOutOfRange, where + "/camera", "znear/zfar do not fit float32 as 0 < znear < zfar");
      cameras.push_back({{"name", node["name"]},
                         {"type", "perspective"},
                         {"perspective",
                          {{"yfov", static_cast<double>(yfovs.front())}, {"znear", static_cast<double>(zn)}, {"zfar", static_cast<double>(zf)}}}});
      node["camera"] = camera_index;
      if (yfov_changes) {
        const int output = buffer.add(yfovs, "SCALAR", yfovs.size(), false);
        samplers.push_back({{"input", frame_input}, {"output", output}, {"interpolation", "LINEAR"}});
        channels.push_back({{"sampler", samplers.size() - 1},
                            {"target",
                             {{"path", "pointer"},
                              {"extensions",
                               {{"KHR_animation_pointer", {{"pointer", "/cameras/" + std::to_string(camera_index) + "/perspective/yfov"}}}}}}}});
        uses_pointer = true;
      }
    }
    doc["nodes"].push_back(node);
  }

  json scene_nodes = json::array();
  for (std::size_t i = 0; i < doc["nodes"].size(); ++i) scene_nodes.push_back(i);
  doc["scenes"] = json::array({{{"nodes", scene_nodes}}});
  doc["scene"] = 0;
  if (!cameras.empty()) doc["cameras"] = cameras;
  doc["animations"] = json::array({{{"name", options.animation_name}, {"samplers", samplers}, {"channels", channels}}});
  if (uses_pointer) doc["extensionsUsed"] = json::array({"KHR_animation_pointer"});
  const std::string& bin = buffer.bytes();
  json buf = {{"byteLength", bin.size()}};
  if (!options.binary) buf["uri"] = "data:application/octet-stream;base64," + base64(bin);
  doc["buffers"] = json::array({buf});

  std::string text = doc.dump(options.binary ? -1 : 2);
  if (!options.binary) return text + "\n";
  while (text.size() % 4) text.push_back(' ');
  std::string padded = bin;
  while (padded.size() % 4) padded.push_back('\0');
  const std::uint64_t total = 12 + 8 + text.size() + 8 + padded.size();
  if (total > std::numeric_limits<std::uint32_t>::max()) return Status(ErrorCode::kLimitExceeded, "", "GLB larger than 4 GiB");
  std::string out;
  out.reserve(static_cast<std::size_t>(total));
  put_u32(&out, 0x46546C67);
  put_u32(&out, 2);
  put_u32(&out, static_cast<std::uint32_t>(total));
  put_u32(&out, static_cast<std::uint32_t>(text.size()));
  put_u32(&out, 0x4E4F534A);
  out += text;
  put_u32(&out, static_cast<std::uint32_t>(padded.size()));
  put_u32(&out, 0x004E4942);
  out += padded;
  return out;
}

}  // namespace

Result<std::string> export_gltf(const RailSet& set, const GltfExportOptions& options) {
  try {
    return export_impl(set, options);
  } catch (const std::exception& e) {
    return Status(ErrorCode::kIoError, "", std::string("glTF export failed: ") + e.what());
  }
}

Status write_gltf_file(const RailSet& set, const std::string& filename, GltfExportOptions options) {
  std::string lower;
  for (char c : filename) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  const auto ends_with = [&](const char* ext) {
    const std::size_t n = std::strlen(ext);
    return lower.size() >= n && lower.compare(lower.size() - n, n, ext) == 0;
  };
  if (ends_with(".glb")) options.binary = true;
  else if (ends_with(".gltf")) options.binary = false;
  else return Status(ErrorCode::kUnsupported, "", filename + ": the file name must end in .glb or .gltf");
  Result<std::string> bytes = export_gltf(set, options);
  if (!bytes) return bytes.status();
  return write_file_atomic(filename, bytes.value());
}

}  // namespace pathrail
