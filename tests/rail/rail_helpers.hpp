// Shared builders and independent oracles for the rail sampling tests : named paths
// (helix, vertical loop, straight line, S-curves, a twisted closed loop), rail construction, rotation
// helpers computed from rotation matrices (not the library's quaternion code), and a reference
// rotation-minimizing frame integrated by RK4 from the path's derivatives.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "fixtures/hash.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/path_builder.hpp"
#include "path_builders.hpp"
#include "rotation_oracle.hpp"
#include "test_helpers.hpp"

namespace rails_test {

using namespace pathrail;

constexpr double kPi = 3.14159265358979323846;

inline double dot3(const glm::dvec3& a, const glm::dvec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline glm::dvec3 cross3(const glm::dvec3& a, const glm::dvec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double len3(const glm::dvec3& v) { return std::sqrt(dot3(v, v)); }
inline glm::dvec3 unit3(const glm::dvec3& v) { return v / len3(v); }
inline bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// Rodrigues rotation of v about unit k by angle (independent of glm's quaternion code).
inline glm::dvec3 rodrigues(const glm::dvec3& v, const glm::dvec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + cross3(k, v) * s + k * (dot3(k, v) * (1.0 - c));
}

/// The rotation matrix of a unit quaternion, written out, and the rotation of a vector by it
/// (tests/support/rotation_oracle.hpp, shared with the transform tests).
using pathrail_test::quat_matrix;
using pathrail_test::rotate;

/// The rotation vector (axis times angle) of the rotation matrix m.
inline glm::dvec3 rotation_vector(const glm::dmat3& m) {
  const glm::dvec3 s(0.5 * (m[1][2] - m[2][1]), 0.5 * (m[2][0] - m[0][2]), 0.5 * (m[0][1] - m[1][0]));
  const double sin_a = len3(s);
  const double cos_a = 0.5 * (m[0][0] + m[1][1] + m[2][2] - 1.0);
  const double angle = std::atan2(sin_a, cos_a);
  if (sin_a < 1e-300) return glm::dvec3(0.0);
  return s * (angle / sin_a);
}

/// Angular velocity (world axis times rate) from rotations a at time ta and b at time tb > ta.
inline glm::dvec3 angular_velocity(const glm::dquat& a, const glm::dquat& b, double dt) {
  return rotation_vector(quat_matrix(b) * glm::transpose(quat_matrix(a))) / dt;
}

inline double quat_norm(const glm::dquat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
/// Largest per-component difference between two quaternions allowing q == -q.
inline double quat_distance(const glm::dquat& a, const glm::dquat& b) {
  double same = 0.0, flip = 0.0;
  const double da[4] = {a.w, a.x, a.y, a.z}, db[4] = {b.w, b.x, b.y, b.z};
  for (int i = 0; i < 4; ++i) {
    same = std::fmax(same, std::fabs(da[i] - db[i]));
    flip = std::fmax(flip, std::fabs(da[i] + db[i]));
  }
  return std::fmin(same, flip);
}
/// Angle (radians) of the rotation between two unit quaternions.
inline double quat_angle(const glm::dquat& a, const glm::dquat& b) {
  return len3(rotation_vector(quat_matrix(b) * glm::transpose(quat_matrix(a))));
}

/// Builds and REQUIREs success (tests/support/path_builders.hpp).
using pathrail_test::bake;

inline BakedRail make_rail(const RawRail& rail, const RawPath& path) {
  Result<BakedRail> built = build_rail(rail, path);
  INFO(built.status().to_string());
  REQUIRE(built.ok());
  return std::move(built).value();
}

/// A rail at speed 1 (time == distance), clamped, with the given orientation mode.
inline RawRail speed_rail(OrientationMode mode = OrientationMode::kRmf, ForwardAxis forward = ForwardAxis::kNegZ,
                          glm::dvec3 up = {0, 1, 0}) {
  RawRail r;
  r.name = "rail";
  r.path = "path";
  r.timing.mode = TimingMode::kSpeed;
  r.timing.speed = 1.0;
  r.orientation.mode = mode;
  r.orientation.forward = forward;
  r.orientation.up = up;
  return r;
}

inline RawPath linear_path(std::vector<glm::dvec3> points, bool closed = false) {
  RawPath raw;
  raw.name = "path";
  raw.kind = PathKind::kLinear;
  raw.points = std::move(points);
  raw.closed = closed;
  return raw;
}

inline RawPath bezier_path(std::vector<glm::dvec3> points, bool closed = false) {
  RawPath raw;
  raw.name = "path";
  raw.kind = PathKind::kBezier;
  raw.points = std::move(points);
  raw.closed = closed;
  return raw;
}

/// A helix of radius r, rise c per radian, as a Hermite path with exact positions and tangents at
/// `keys_per_turn` keys per turn (tangents per unit global parameter).
inline RawPath helix_path(double r = 3.0, double c = 0.5, int keys_per_turn = 8, int turns = 2) {
  RawPath raw;
  raw.name = "path";
  raw.kind = PathKind::kHermite;
  const double da = 2.0 * kPi / keys_per_turn;
  for (int k = 0; k <= keys_per_turn * turns; ++k) {
    const double a = da * k;
    raw.points.push_back({r * std::cos(a), c * a, r * std::sin(a)});
    raw.tangents.push_back(glm::dvec3(-r * std::sin(a), c, r * std::cos(a)) * da);
  }
  return raw;
}

/// A vertical loop: a closed circle of radius r in the x-y plane, bottom at the origin heading +x
/// (the tangent passes through +y and -y, parallel to `up`). Closed Hermite with exact tangents.
inline RawPath vertical_loop_path(double r = 5.0, int keys = 8) {
  RawPath raw;
  raw.name = "path";
  raw.kind = PathKind::kHermite;
  raw.closed = true;
  const double da = 2.0 * kPi / keys;
  for (int k = 0; k < keys; ++k) {
    const double a = da * k;  // angle from the bottom, counter-clockwise seen from +z
    raw.points.push_back({r * std::sin(a), r - r * std::cos(a), 0.0});
    raw.tangents.push_back(glm::dvec3(r * std::cos(a), r * std::sin(a), 0.0) * da);
  }
  return raw;
}

/// A non-planar closed loop (centripetal Catmull-Rom through points of a curve that climbs and dips
/// three times per turn): its rotation-minimizing frame does not close by itself.
inline RawPath twisted_loop_path(int keys = 12) {
  RawPath raw;
  raw.name = "path";
  raw.kind = PathKind::kCatmullRom;
  raw.closed = true;
  for (int k = 0; k < keys; ++k) {
    const double a = 2.0 * kPi * k / keys;
    raw.points.push_back({4.0 * std::cos(a) + 1.5 * std::cos(2 * a), 2.0 * std::sin(3.0 * a), 4.0 * std::sin(a)});
  }
  return raw;
}

/// Reference rotation-minimizing normal transported along the whole path by RK4 on
/// dn/du = -(n . dt/du) t, from n0 at the start, with `steps` steps per segment. Returns the normal
/// at u = k / out_per_segment of every segment (segment-major, out_per_segment + 1 per segment).
/// Segments must join with G1 continuity (tangent continuous).
inline std::vector<glm::dvec3> reference_rmf(const BakedPath& path, glm::dvec3 n, int out_per_segment, int steps_per_out = 64) {
  auto frame = [&](std::size_t seg, double u, glm::dvec3* t, glm::dvec3* dt) {
    const SegmentDerivatives d = path.derivatives({seg, u});
    const double speed = len3(d.d1);
    *t = d.d1 / speed;
    *dt = (d.d2 - dot3(d.d2, *t) * *t) / speed;
  };
  auto rate = [&](std::size_t seg, double u, const glm::dvec3& v) {
    glm::dvec3 t, dt;
    frame(seg, u, &t, &dt);
    return -dot3(v, dt) * t;
  };
  std::vector<glm::dvec3> out;
  for (std::size_t seg = 0; seg < path.segment_count(); ++seg) {
    glm::dvec3 t, dt;
    frame(seg, 0.0, &t, &dt);
    n = unit3(n - dot3(n, t) * t);
    out.push_back(n);
    const double h = 1.0 / (out_per_segment * steps_per_out);
    for (int k = 0; k < out_per_segment; ++k) {
      for (int j = 0; j < steps_per_out; ++j) {
        const double u = (k * steps_per_out + j) * h;
        const glm::dvec3 k1 = rate(seg, u, n);
        const glm::dvec3 k2 = rate(seg, u + 0.5 * h, n + 0.5 * h * k1);
        const glm::dvec3 k3 = rate(seg, u + 0.5 * h, n + 0.5 * h * k2);
        const glm::dvec3 k4 = rate(seg, u + h, n + h * k3);
        n += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
      frame(seg, static_cast<double>(k + 1) / out_per_segment, &t, &dt);
      n = unit3(n - dot3(n, t) * t);
      out.push_back(n);
    }
  }
  return out;
}

/// Signed angle from a to b about unit axis k (a, b perpendicular to k).
inline double signed_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& k) {
  return std::atan2(dot3(cross3(a, b), k), dot3(a, b));
}

/// The local up axis paired with a forward axis (the rail file format: +Y, or +Z when forward is along Y),
/// and the forward axis vector itself, written out independently of frames.hpp.
inline glm::dvec3 forward_vec(ForwardAxis a) {
  switch (a) {
    case ForwardAxis::kNegZ: return {0, 0, -1};
    case ForwardAxis::kPosZ: return {0, 0, 1};
    case ForwardAxis::kNegX: return {-1, 0, 0};
    case ForwardAxis::kPosX: return {1, 0, 0};
    case ForwardAxis::kNegY: return {0, -1, 0};
    case ForwardAxis::kPosY: return {0, 1, 0};
  }
  return {0, 0, -1};
}
inline glm::dvec3 up_vec(ForwardAxis a) {
  return a == ForwardAxis::kNegY || a == ForwardAxis::kPosY ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}
constexpr ForwardAxis kAllAxes[] = {ForwardAxis::kNegZ, ForwardAxis::kPosZ, ForwardAxis::kNegX,
                                    ForwardAxis::kPosX, ForwardAxis::kNegY, ForwardAxis::kPosY};

/// World forward and world up of a sample's rotation for a forward axis.
inline glm::dvec3 world_forward(const RailSample& s, ForwardAxis a) { return rotate(s.transform.rotation, forward_vec(a)); }
inline glm::dvec3 world_up(const RailSample& s, ForwardAxis a) { return rotate(s.transform.rotation, up_vec(a)); }

/// Unit tangent by a central difference of sampled positions (speed-1 rails: time == distance).
inline glm::dvec3 fd_tangent(const BakedRail& rail, double t, double h = 1e-5) {
  return unit3(rail.sample(t + h, SampleFields::kVelocities).transform.position - rail.sample(t - h, SampleFields::kVelocities).transform.position);
}

/// |R^T R - I| for the rotation of q, and |q| - 1.
inline double orthonormality_error(const glm::dquat& q) {
  const glm::dmat3 m = quat_matrix(q);
  const glm::dmat3 e = glm::transpose(m) * m;
  double worst = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::fmax(worst, std::fabs(e[i][j] - (i == j ? 1.0 : 0.0)));
  return std::fmax(worst, std::fabs(quat_norm(q) - 1.0));
}

inline bool sample_finite(const RailSample& s) {
  const glm::dquat& q = s.transform.rotation;
  return std::isfinite(s.distance) && finite3(s.transform.position) && std::isfinite(q.w + q.x + q.y + q.z) &&
         finite3(s.transform.scale) && std::isfinite(s.yfov + s.znear + s.zfar) && finite3(s.velocity) &&
         finite3(s.angular_velocity);
}

/// FNV-1a 64 over raw bytes (tests/fixtures).
using pathrail_fixtures::fnv1a;

}  // namespace rails_test
