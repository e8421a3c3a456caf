// An independent reading of glTF animation data for the tests: its own JSON/GLB/buffer decoding
// (nlohmann-json and raw bytes, no tinygltf, no pathrail importer code) and the spec's formulas
// written in another form (Bézier/de Casteljau for CUBICSPLINE, glm::slerp for rotations).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace oracle {

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

inline std::vector<unsigned char> base64_decode(const std::string& in) {
  std::vector<unsigned char> out;
  unsigned val = 0;
  int bits = -8;
  for (unsigned char c : in) {
    int d;
    if (c >= 'A' && c <= 'Z') d = c - 'A';
    else if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
    else if (c >= '0' && c <= '9') d = c - '0' + 52;
    else if (c == '+') d = 62;
    else if (c == '/') d = 63;
    else break;
    val = ((val << 6) | static_cast<unsigned>(d)) & 0xFFFFFFu;
    bits += 6;
    if (bits >= 0) {
      out.push_back(static_cast<unsigned char>((val >> bits) & 0xFF));
      bits -= 8;
    }
  }
  return out;
}

struct File {
  nlohmann::json doc;
  std::vector<std::vector<unsigned char>> buffers;

  explicit File(const std::string& path) {
    const std::string bytes = slurp(path);
    const std::string dir = path.substr(0, path.find_last_of('/') + 1);
    std::vector<unsigned char> bin;
    if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) {
      std::uint32_t json_len;
      std::memcpy(&json_len, bytes.data() + 12, 4);
      doc = nlohmann::json::parse(bytes.substr(20, json_len));
      const std::size_t p = 20 + json_len;
      if (p + 8 <= bytes.size()) {
        std::uint32_t bin_len;
        std::memcpy(&bin_len, bytes.data() + p, 4);
        bin.assign(bytes.begin() + static_cast<long>(p + 8), bytes.begin() + static_cast<long>(p + 8 + bin_len));
      }
    } else {
      doc = nlohmann::json::parse(bytes);
    }
    for (const auto& b : doc["buffers"]) {
      if (!b.contains("uri")) {
        buffers.push_back(bin);
        continue;
      }
      const std::string uri = b["uri"];
      if (uri.rfind("data:", 0) == 0) {
        buffers.push_back(base64_decode(uri.substr(uri.find(',') + 1)));
      } else {
        const std::string data = slurp(dir + uri);
        buffers.emplace_back(data.begin(), data.end());
      }
    }
  }

  /// Accessor `index` decoded to doubles (normalized integers by the spec's formulas).
  std::vector<double> accessor(int index) const {
    const auto& a = doc["accessors"][static_cast<std::size_t>(index)];
    const auto& v = doc["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::string type = a["type"];
    const int n = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    const int ct = a["componentType"];
    const int size = ct == 5126 ? 4 : (ct == 5122 || ct == 5123) ? 2 : 1;
    const std::size_t stride = v.value("byteStride", static_cast<std::size_t>(n * size));
    const auto& buf = buffers[v["buffer"].get<std::size_t>()];
    const std::size_t base = v.value("byteOffset", std::size_t{0}) + a.value("byteOffset", std::size_t{0});
    const bool norm = a.value("normalized", false);
    std::vector<double> out;
    for (std::size_t e = 0; e < a["count"].get<std::size_t>(); ++e)
      for (int c = 0; c < n; ++c) {
        const unsigned char* p = buf.data() + base + e * stride + static_cast<std::size_t>(c * size);
        double x = 0;
        if (ct == 5126) {
          float f;
          std::memcpy(&f, p, 4);
          x = f;
        } else if (ct == 5121) {
          x = norm ? p[0] / 255.0 : p[0];
        } else if (ct == 5120) {
          x = norm ? std::fmax(static_cast<std::int8_t>(p[0]) / 127.0, -1.0) : static_cast<std::int8_t>(p[0]);
        } else if (ct == 5123) {
          std::uint16_t u;
          std::memcpy(&u, p, 2);
          x = norm ? u / 65535.0 : u;
        } else {
          std::int16_t s;
          std::memcpy(&s, p, 2);
          x = norm ? std::fmax(s / 32767.0, -1.0) : s;
        }
        out.push_back(x);
      }
    return out;
  }
};

/// One channel's data as the oracle sees it.
struct Track {
  std::string interpolation;
  std::string path;
  int node = -1;
  std::vector<double> times, values;
  std::size_t width = 0;  // numbers per element
};

inline std::vector<Track> tracks(const File& f, std::size_t animation) {
  std::vector<Track> out;
  const auto& a = f.doc["animations"][animation];
  for (const auto& ch : a["channels"]) {
    const auto& s = a["samplers"][ch["sampler"].get<std::size_t>()];
    Track t;
    t.interpolation = s.value("interpolation", std::string("LINEAR"));
    t.path = ch["target"]["path"];
    t.node = ch["target"].value("node", -1);
    t.times = f.accessor(s["input"]);
    t.values = f.accessor(s["output"]);
    const std::size_t elements_per_key = t.interpolation == "CUBICSPLINE" ? 3 : 1;
    t.width = t.values.size() / (t.times.size() * elements_per_key);
    out.push_back(std::move(t));
  }
  return out;
}

/// The spec's value of a track at time tc: clamp, exact keys, STEP, LINEAR (glm::slerp for
/// rotation), CUBICSPLINE as a Bézier segment (P1 = v0 + td b0 / 3, P2 = v1 - td a1 / 3) by de
/// Casteljau, normalized for rotation.
inline std::vector<double> evaluate(const Track& t, double tc) {
  const std::size_t n = t.times.size(), w = t.width;
  const bool cubic = t.interpolation == "CUBICSPLINE";
  auto val = [&](std::size_t k, std::size_t part) {  // part: 0 in-tangent, 1 value, 2 out-tangent
    const std::size_t element = cubic ? 3 * k + part : k;
    return std::vector<double>(t.values.begin() + static_cast<long>(element * w),
                               t.values.begin() + static_cast<long>((element + 1) * w));
  };
  if (tc <= t.times[0]) return val(0, 1);
  if (tc >= t.times[n - 1]) return val(n - 1, 1);
  std::size_t k = 0;
  while (!(t.times[k] <= tc && tc < t.times[k + 1])) ++k;
  if (tc == t.times[k] || t.interpolation == "STEP") return val(k, 1);
  const double td = t.times[k + 1] - t.times[k], u = (tc - t.times[k]) / td;
  const auto v0 = val(k, 1), v1 = val(k + 1, 1);
  std::vector<double> r(w);
  if (!cubic) {
    if (t.path == "rotation") {
      const glm::dquat q0(v0[3], v0[0], v0[1], v0[2]), q1(v1[3], v1[0], v1[1], v1[2]);
      const glm::dquat q = glm::slerp(q0, q1, u);
      return {q.x, q.y, q.z, q.w};
    }
    for (std::size_t i = 0; i < w; ++i) r[i] = v0[i] + u * (v1[i] - v0[i]);
    return r;
  }
  const auto b0 = val(k, 2), a1 = val(k + 1, 0);
  for (std::size_t i = 0; i < w; ++i) {
    const double p0 = v0[i], p1 = v0[i] + td * b0[i] / 3.0, p2 = v1[i] - td * a1[i] / 3.0, p3 = v1[i];
    const double q0 = p0 + u * (p1 - p0), q1 = p1 + u * (p2 - p1), q2 = p2 + u * (p3 - p2);
    const double s0 = q0 + u * (q1 - q0), s1 = q1 + u * (q2 - q1);
    r[i] = s0 + u * (s1 - s0);
  }
  if (t.path == "rotation") {
    double len = 0;
    for (double x : r) len += x * x;
    for (double& x : r) x /= std::sqrt(len);
  }
  return r;
}

/// Times to test a track at: before, on, between (several fractions) and after every key.
inline std::vector<double> probe_times(const std::vector<double>& keys) {
  std::vector<double> out = {0.0, keys.front() * 0.5, keys.front() - 1e-3, keys.back() + 1e-3, keys.back() + 10.0};
  for (std::size_t k = 0; k < keys.size(); ++k) {
    out.push_back(keys[k]);
    if (k + 1 < keys.size())
      for (double f : {0.001, 0.25, 0.5, 0.7, 0.999}) out.push_back(keys[k] + f * (keys[k + 1] - keys[k]));
  }
  return out;
}

}  // namespace oracle
