// Time-keyed channels: glTF's sampler interpolation on a rail's rotation, scale and camera values.
#include "pathrail/rail/time_channels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pathrail {

const char* key_interpolation_name(KeyInterpolation interpolation) noexcept {
  switch (interpolation) {
    case KeyInterpolation::kStep: return "STEP";
    case KeyInterpolation::kLinear: return "LINEAR";
    case KeyInterpolation::kCubicSpline: return "CUBICSPLINE";
  }
  return "LINEAR";
}

bool parse_key_interpolation(const std::string& name, KeyInterpolation* out) noexcept {
  for (KeyInterpolation k : {KeyInterpolation::kStep, KeyInterpolation::kLinear, KeyInterpolation::kCubicSpline}) {
    if (name == key_interpolation_name(k)) {
      *out = k;
      return true;
    }
  }
  return false;
}

void sample_keys(const double* times, std::size_t n, const double* values, std::size_t c,
                 KeyInterpolation interpolation, bool rotation, double time, double* out) noexcept {
  const std::size_t per_key = interpolation == KeyInterpolation::kCubicSpline ? 3 : 1;
  // Key k's value: the middle element of a cubic key.
  const auto value = [&](std::size_t k) { return values + (k * per_key + (per_key == 3 ? 1 : 0)) * c; };
  const auto copy = [&](std::size_t k) {
    const double* v = value(k);
    for (std::size_t i = 0; i < c; ++i) out[i] = v[i];
  };
  // Clamped (glTF 3.11): before the first key (and at NaN) the first value; after the last, the last.
  if (!(time > times[0])) return copy(0);
  if (time >= times[n - 1]) return copy(n - 1);
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(times, times + n, time) - times) - 1;
  if (time == times[k] || interpolation == KeyInterpolation::kStep) return copy(k);  // an exact key; STEP
  const double td = times[k + 1] - times[k];
  const double t = (time - times[k]) / td;
  const double* v0 = value(k);
  const double* v1 = value(k + 1);
  if (interpolation == KeyInterpolation::kLinear) {
    if (!rotation) {
      for (std::size_t i = 0; i < c; ++i) out[i] = (1.0 - t) * v0[i] + t * v1[i];
      return;
    }
    // Slerp on the short arc: a = acos(|d|), s = sign(d), sin(a(1-t))/sin(a) v0 + s sin(a t)/sin(a) v1.
    double d = 0.0;
    for (std::size_t i = 0; i < 4; ++i) d += v0[i] * v1[i];
    const double sign = d < 0.0 ? -1.0 : 1.0;
    const double a = std::acos(std::min(std::fabs(d), 1.0));
    const double sa = std::sin(a);
    if (!(sa > 1e-12)) {  // the keys (nearly) coincide: the formula's limit is lerp
      for (std::size_t i = 0; i < 4; ++i) out[i] = (1.0 - t) * v0[i] + sign * t * v1[i];
      return;
    }
    const double w0 = std::sin(a * (1.0 - t)) / sa, w1 = sign * std::sin(a * t) / sa;
    for (std::size_t i = 0; i < 4; ++i) out[i] = w0 * v0[i] + w1 * v1[i];
    return;
  }
  // (2t^3 - 3t^2 + 1) v_k + t_d (t^3 - 2t^2 + t) b_k + (-2t^3 + 3t^2) v_k+1 + t_d (t^3 - t^2) a_k+1.
  const double* b0 = v0 + c;  // out-tangent of key k
  const double* a1 = v1 - c;  // in-tangent of key k + 1
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = td * (t3 - 2 * t2 + t), h01 = -2 * t3 + 3 * t2, h11 = td * (t3 - t2);
  for (std::size_t i = 0; i < c; ++i) out[i] = h00 * v0[i] + h10 * b0[i] + h01 * v1[i] + h11 * a1[i];
  if (!rotation) return;
  double length = 0.0;
  for (std::size_t i = 0; i < 4; ++i) length += out[i] * out[i];
  length = std::sqrt(length);
  if (length > 0.0 && std::isfinite(length)) {
    for (std::size_t i = 0; i < 4; ++i) out[i] /= length;
    return;
  }
  // Through zero (or overflowing): no direction there; the nearer key's value, normalized.
  const double* v = t < 0.5 ? v0 : v1;
  double key_length = 0.0;
  for (std::size_t i = 0; i < 4; ++i) key_length += v[i] * v[i];
  key_length = std::sqrt(key_length);
  for (std::size_t i = 0; i < 4; ++i) out[i] = key_length > 0.0 ? v[i] / key_length : (i == 3 ? 1.0 : 0.0);
}

namespace {

void sample_channel(const TimeChannel& ch, std::size_t c, bool rotation, double time, double* out) noexcept {
  sample_keys(ch.times.data(), ch.times.size(), ch.values.data(), c, ch.interpolation, rotation, time, out);
}

double sample_scalar(const TimeChannel& ch, double time) noexcept {
  double v = 0.0;
  sample_channel(ch, 1, false, time, &v);
  return v;
}

Status validate_channel(const TimeChannel& ch, const std::string& name, std::size_t c, bool rotation, double low,
                        double high) {
  if (ch.empty()) return Status();
  const std::string at = "channels/" + name;
  for (std::size_t k = 0; k < ch.times.size(); ++k) {
    const std::string where = at + "/times/" + std::to_string(k);
    if (!std::isfinite(ch.times[k])) return Status(ErrorCode::kNotFinite, where, "key time is not finite");
    if (k > 0 && !(ch.times[k] > ch.times[k - 1]))
      return Status(ErrorCode::kNotIncreasing, where, "key times must strictly increase");
  }
  const std::size_t per_key = ch.elements_per_key();
  if (ch.values.size() != ch.times.size() * per_key * c) {
    return Status(ErrorCode::kBadCount, at + "/values",
                  std::to_string(ch.times.size()) + " key times need " + std::to_string(ch.times.size() * per_key) +
                      (per_key == 3 ? " elements (in-tangent, value, out-tangent per key)" : " values") + ", not " +
                      std::to_string(ch.values.size() / c));
  }
  for (std::size_t e = 0; e < ch.times.size() * per_key; ++e) {
    const double* v = ch.values.data() + e * c;
    const bool is_value = per_key == 1 || e % 3 == 1;
    const std::size_t key = e / per_key;
    const std::string where = at + (per_key == 1 ? "/values/" : e % 3 == 0 ? "/in_tangents/" : e % 3 == 1 ? "/values/" : "/out_tangents/") +
                              std::to_string(key);
    for (std::size_t i = 0; i < c; ++i)
      if (!std::isfinite(v[i])) return Status(ErrorCode::kNotFinite, c == 1 ? where : where + "/" + std::to_string(i), "value is not finite");
    if (!is_value) continue;
    if (rotation) {
      const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      // 1e-2, not the orientation keys' 1e-3: glTF's 8-bit normalized rotations are that coarse.
      if (!(std::fabs(length - 1.0) <= 1e-2))
        return Status(ErrorCode::kOutOfRange, where, "rotation is not a unit quaternion (length " + std::to_string(length) + ")");
    } else if (c == 1 && !(v[0] > low && v[0] < high)) {
      return Status(ErrorCode::kOutOfRange, where,
                    name + " " + std::to_string(v[0]) + (std::isinf(high) ? " is not > 0" : " is not in (0, pi)"));
    }
  }
  return Status();
}

}  // namespace

bool RailChannels::key_span(double* first, double* last) const noexcept {
  bool found = false;
  for (const TimeChannel* ch : {&rotation, &scale, &yfov, &znear, &zfar}) {
    if (ch->empty()) continue;
    *first = found ? std::min(*first, ch->times.front()) : ch->times.front();
    *last = found ? std::max(*last, ch->times.back()) : ch->times.back();
    found = true;
  }
  return found;
}

glm::dquat RailChannels::rotation_at(double time) const noexcept {
  double q[4];
  sample_channel(rotation, 4, true, time, q);
  // Stored keys are unit within 1e-3 (validate); interpolants are normalized. Normalize the keys too.
  const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return length > 0.0 ? glm::dquat(q[3] / length, q[0] / length, q[1] / length, q[2] / length) : glm::dquat(1, 0, 0, 0);
}

glm::dvec3 RailChannels::scale_at(double time) const noexcept {
  double s[3];
  sample_channel(scale, 3, false, time, s);
  return glm::dvec3(s[0], s[1], s[2]);
}

double RailChannels::yfov_at(double time) const noexcept { return sample_scalar(yfov, time); }
double RailChannels::znear_at(double time) const noexcept { return sample_scalar(znear, time); }
double RailChannels::zfar_at(double time) const noexcept { return sample_scalar(zfar, time); }

Status RailChannels::validate() const {
  const double kPi = 3.14159265358979323846;
  const double kHuge = std::numeric_limits<double>::infinity();
  if (Status s = validate_channel(rotation, "rotation", 4, true, 0, 0); !s.ok()) return s;
  if (Status s = validate_channel(scale, "scale", 3, false, 0, 0); !s.ok()) return s;
  if (Status s = validate_channel(yfov, "yfov", 1, false, 0.0, kPi); !s.ok()) return s;
  if (Status s = validate_channel(znear, "znear", 1, false, 0.0, kHuge); !s.ok()) return s;
  return validate_channel(zfar, "zfar", 1, false, 0.0, kHuge);
}

}  // namespace pathrail
