#include "pathrail/rail/frames.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/matrix_access.hpp>

#include "detail/vec_math.hpp"

namespace pathrail {

namespace {

using detail::cross;
using detail::dot;
using detail::norm;

// Below this squared length, the difference (or sum) of two unit tangents is rounding noise, and a
// mirror plane normal to it would be picked by that noise. In a regular double-reflection step the
// difference has length about 2; it vanishes only where the path reverses (a cusp, or a path that
// goes back along a line), and there the noise made the roll after the reversal jump at random from
// one query to the next (found by fuzz_export_roundtrip). 1e-20 is |v| = 1e-10: far above the
// rounding of unit vectors, far below any turn a path makes between two frame samples.
constexpr double kUnitNoise2 = 1e-20;

constexpr double kPi = 3.14159265358979323846;

// Rotates v about unit axis k by angle (Rodrigues).
glm::dvec3 rotate_about(const glm::dvec3& v, const glm::dvec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1.0 - c));
}

// The normal r0 (perpendicular to unit t0) turned by the minimal rotation taking t0 to unit t1
// (about t0 x t1), as two reflections: in the plane normal to t0 (t0 -> -t0, r0 unchanged), then in
// the plane normal to t0 + t1 (-t0 -> t1). Where t1 = -t0 the axis is undefined and r0 is kept (the
// frame turns half a turn about its normal).
// *mirrored (when given) is set when only one reflection was made: the step is then a mirror, not a
// rotation, and reverses the sense of any turn about the tangent (RailFrames needs to know).
glm::dvec3 minimal_rotation(const glm::dvec3& r0, const glm::dvec3& t0, const glm::dvec3& t1,
                            bool* mirrored = nullptr) {
  const glm::dvec3 r_l = r0 - 2.0 * dot(t0, r0) * t0;
  const glm::dvec3 v2 = t1 + t0;
  const double c2 = dot(v2, v2);
  if (mirrored) *mirrored = !(c2 > kUnitNoise2);
  return c2 > kUnitNoise2 ? r_l - (2.0 / c2) * dot(v2, r_l) * v2 : r_l;
}

// One double-reflection step: the frame (x0, t0, r0) carried to (x1, t1). When the two points
// coincide (a segment boundary, a corner of a polyline, a part that does not move), or are so close
// that the chord's direction is rounding noise (|x1 - x0| below 1e-10 of `scale`, the path's size),
// the chord gives no direction to reflect in: the frame turns by the minimal rotation from t0 to t1
// instead (a single reflection there would mirror the normal's component in the plane of the turn).
// Where the path reverses between the two points (t1 = -t0 along the chord), the first reflection
// already takes t0 to t1 and the second is skipped: as in minimal_rotation, the normal is kept.
// *mirrored as for minimal_rotation.
glm::dvec3 double_reflection(const glm::dvec3& x0, const glm::dvec3& t0, const glm::dvec3& r0, const glm::dvec3& x1,
                             const glm::dvec3& t1, double scale, bool* mirrored = nullptr) {
  const glm::dvec3 v1 = x1 - x0;
  const double c1 = dot(v1, v1);
  const double floor = 1e-20 * std::max({dot(x0, x0), dot(x1, x1), scale * scale});
  if (!(c1 > floor)) return minimal_rotation(r0, t0, t1, mirrored);
  const glm::dvec3 r_l = r0 - (2.0 / c1) * dot(v1, r0) * v1;
  const glm::dvec3 t_l = t0 - (2.0 / c1) * dot(v1, t0) * v1;
  const glm::dvec3 v2 = t1 - t_l;
  const double c2 = dot(v2, v2);
  if (mirrored) *mirrored = !(c2 > kUnitNoise2);
  return c2 > kUnitNoise2 ? r_l - (2.0 / c2) * dot(v2, r_l) * v2 : r_l;
}

}  // namespace

namespace {

// `v` made perpendicular to unit `forward` and normalized, into *out; false when (nearly) parallel.
bool perpendicular_part(const glm::dvec3& forward, const glm::dvec3& v, glm::dvec3* out) noexcept {
  const glm::dvec3 p = v - dot(v, forward) * forward;
  const double length = norm(p);
  if (!(length > 1e-9 * std::max(norm(v), 1e-300))) return false;
  *out = p / length;
  return true;
}

}  // namespace

bool has_perpendicular_up(const glm::dvec3& forward, const glm::dvec3& hint) noexcept {
  glm::dvec3 unused;
  return perpendicular_part(forward, hint, &unused);
}

glm::dvec3 perpendicular_up(const glm::dvec3& forward, const glm::dvec3& hint, const glm::dvec3& fallback) noexcept {
  glm::dvec3 up;
  if (perpendicular_part(forward, hint, &up) || perpendicular_part(forward, fallback, &up)) return up;
  // The world axis least aligned with forward.
  const glm::dvec3 a = glm::abs(forward);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  const glm::dvec3 p = axis - dot(axis, forward) * forward;
  const double length = norm(p);
  return length > 0.0 ? p / length : glm::dvec3(0, 1, 0);
}

RotationMinimizingFrames::RotationMinimizingFrames(const BakedPath& path, const glm::dvec3& up, int samples_per_segment)
    : per_segment_(std::max(1, samples_per_segment)), length_(path.length()) {
  const double up_length = norm(up);
  up_ = up_length > 0.0 ? up / up_length : glm::dvec3(0, 1, 0);
  const std::size_t n = path.segment_count();
  if (n == 0 || !(path.length() > 0.0)) return;
  samples_.reserve(n * (per_segment_ + 1));
  glm::dvec3 normal(0.0);
  bool seeded = false;
  bool odd = false;  // an odd number of mirror steps so far
  Sample previous{};
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k <= per_segment_; ++k) {
      const SegmentLocation at{i, static_cast<double>(k) / per_segment_};
      Sample s;
      s.position = path.position(at);
      s.tangent = path.unit_tangent(at);
      s.distance = path.distance_of(at);
      if (!seeded) {
        normal = perpendicular_up(s.tangent, up_, glm::dvec3(0, 0, 1));  // +Z where up is along the tangent
        seeded = true;
      } else {
        // A segment's first sample is the previous segment's last point: turn by the minimal
        // rotation between their tangents (none where the path is G1 there).
        bool mirrored = false;
        normal = k == 0 ? minimal_rotation(previous.normal, previous.tangent, s.tangent, &mirrored)
                        : double_reflection(previous.position, previous.tangent, previous.normal, s.position,
                                            s.tangent, length_, &mirrored);
        normal = perpendicular_up(s.tangent, normal, previous.normal);  // re-orthonormalize
        odd = odd != mirrored;
      }
      s.normal = normal;
      samples_.push_back(s);
      mirrored_.push_back(odd);
      previous = s;
    }
  }
  // Paths that never reverse (nearly all) keep no parity list.
  if (std::none_of(mirrored_.begin(), mirrored_.end(), [](bool b) { return b; })) mirrored_.clear();
  if (path.closed()) {
    // The frame carried round the loop (and across the seam's corner, if it has one) comes back
    // turned by some angle about the start tangent; spread the opposite turn along the loop by
    // distance.
    const Sample& first = samples_.front();
    const Sample& last = samples_.back();
    bool seam_mirrored = false;
    const glm::dvec3 end_normal = perpendicular_up(
        first.tangent, minimal_rotation(last.normal, last.tangent, first.tangent, &seam_mirrored), first.normal);
    twist_ = std::atan2(dot(cross(end_normal, first.normal), first.tangent), dot(end_normal, first.normal));
    loop_mirrored_ = (!mirrored_.empty() && mirrored_.back()) != seam_mirrored;
  }
}

glm::dvec3 RotationMinimizingFrames::normal_at(const BakedPath& path, SegmentLocation at, double distance) const noexcept {
  if (samples_.empty()) return up_;
  return normal_at(at, distance, path.position(at), path.unit_tangent(at));
}

glm::dvec3 RotationMinimizingFrames::normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                                               const glm::dvec3& tangent) const noexcept {
  return normal_at(at, distance, position, tangent, nullptr);
}

glm::dvec3 RotationMinimizingFrames::normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                                               const glm::dvec3& tangent, bool* mirrored) const noexcept {
  if (mirrored) *mirrored = false;
  if (samples_.empty()) return up_;
  const double scaled = at.u * per_segment_;
  int k = scaled >= per_segment_ ? per_segment_ : static_cast<int>(scaled);
  if (k < 0) k = 0;
  const std::size_t index = at.segment * (per_segment_ + 1) + static_cast<std::size_t>(k);
  const Sample& s = samples_[index];
  glm::dvec3 normal = s.normal;
  bool step_mirrored = false;
  if (static_cast<double>(k) != scaled) {
    normal = double_reflection(s.position, s.tangent, s.normal, position, tangent, length_, &step_mirrored);
  }
  if (mirrored) *mirrored = (!mirrored_.empty() && mirrored_[index]) != step_mirrored;
  normal = perpendicular_up(tangent, normal, s.normal);
  if (twist_ != 0.0 && length_ > 0.0) {
    // The start of the loop takes none of the twist, whatever distance came with it (a closed path
    // locates distance L at the start again, where the frame must equal the frame at 0).
    const double fraction = at.segment == 0 && at.u <= 0.0 ? 0.0 : std::clamp(distance / length_, 0.0, 1.0);
    normal = rotate_about(normal, tangent, twist_ * fraction);
  }
  return normal;
}

bool RotationMinimizingFrames::fits(const BakedPath& path) const noexcept {
  const std::size_t n = path.segment_count();
  if (n == 0 || !(path.length() > 0.0)) return samples_.empty();
  return samples_.size() == n * static_cast<std::size_t>(per_segment_ + 1) && length_ == path.length();
}

std::shared_ptr<const RotationMinimizingFrames> make_frame_table(const BakedPath& path) {
  return std::make_shared<const RotationMinimizingFrames>(path, kFrameTableUp);
}

RailFrames::RailFrames(std::shared_ptr<const RotationMinimizingFrames> table, const BakedPath& path,
                       const glm::dvec3& up)
    : table_(std::move(table)) {
  const double up_length = norm(up);
  Seed seed;
  seed.up = up_length > 0.0 ? up / up_length : glm::dvec3(0, 1, 0);
  if (!table_ || !table_->has_frames()) {
    if (seed.up != kFrameTableUp) seed_ = std::make_shared<const Seed>(seed);
    return;
  }
  // The rail's first normal, seeded as RotationMinimizingFrames seeds its own.
  const SegmentLocation start{0, 0.0};
  const glm::dvec3 tangent = path.unit_tangent(start);
  const glm::dvec3 own = perpendicular_up(tangent, seed.up, glm::dvec3(0, 0, 1));
  const glm::dvec3 shared = table_->first_normal();
  if (own == shared) return;  // the table's normals are the rail's exactly: no seed
  seed.angle = std::atan2(dot(cross(shared, own), tangent), dot(shared, own));
  seed.cos = std::cos(seed.angle);
  seed.sin = std::sin(seed.angle);
  if (table_->loop_mirrored() && path.length() > 0.0) {
    // The rail's own twist, as its own table would measure it: the table's plus twice the turn,
    // wrapped into (-pi, pi] as atan2 gives it.
    const double own_twist = std::remainder(table_->closing_twist() + 2.0 * seed.angle, 2.0 * kPi);
    seed.loop_twist_delta = own_twist - table_->closing_twist();
    seed.length = path.length();
  }
  seed_ = std::make_shared<const Seed>(seed);
}

glm::dvec3 RailFrames::normal_at(SegmentLocation at, double distance, const glm::dvec3& position,
                                 const glm::dvec3& tangent) const noexcept {
  if (!table_ || !table_->has_frames()) return seed_ ? seed_->up : kFrameTableUp;
  // The table's normals are the rail's: no turn, so whether the transport mirrored does not matter.
  if (!seed_) return table_->normal_at(at, distance, position, tangent);
  bool mirrored = false;
  const glm::dvec3 n = table_->normal_at(at, distance, position, tangent, &mirrored);
  const Seed& seed = *seed_;
  // After an odd number of mirror steps (reversals of the path) the turn about the tangent runs the
  // other way. On a loop whose transport is a mirror, the rail's closing twist also differs from
  // the table's (by the turn's double, wrapped as the twist is), spread by distance as the twist is.
  double turn_cos = seed.cos, turn_sin = mirrored ? -seed.sin : seed.sin;
  if (seed.loop_twist_delta != 0.0) {
    const double fraction = at.segment == 0 && at.u <= 0.0 ? 0.0 : std::clamp(distance / seed.length, 0.0, 1.0);
    const double turn = (mirrored ? -seed.angle : seed.angle) + seed.loop_twist_delta * fraction;
    turn_cos = std::cos(turn);
    turn_sin = std::sin(turn);
  }
  // Rodrigues with the turn's cosine and sine (n is perpendicular to the unit tangent).
  return n * turn_cos + cross(tangent, n) * turn_sin + tangent * (dot(tangent, n) * (1.0 - turn_cos));
}

glm::dvec3 forward_axis_vector(ForwardAxis axis) noexcept {
  switch (axis) {
    case ForwardAxis::kNegZ: return {0, 0, -1};
    case ForwardAxis::kPosZ: return {0, 0, 1};
    case ForwardAxis::kNegX: return {-1, 0, 0};
    case ForwardAxis::kPosX: return {1, 0, 0};
    case ForwardAxis::kNegY: return {0, -1, 0};
    case ForwardAxis::kPosY: return {0, 1, 0};
  }
  return {0, 0, -1};
}

glm::dvec3 local_up_vector(ForwardAxis axis) noexcept {
  return axis == ForwardAxis::kNegY || axis == ForwardAxis::kPosY ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

glm::dquat frame_rotation(const glm::dvec3& forward, const glm::dvec3& up, ForwardAxis axis) noexcept {
  const glm::dvec3 lf = forward_axis_vector(axis), lu = local_up_vector(axis), ls = cross(lf, lu);
  const glm::dvec3 wf = forward, wu = up, ws = cross(forward, up);
  // R maps lf -> wf, lu -> wu, ls -> ws: R = W L^T with L, W the matrices of those columns.
  glm::dmat3 world(wf, wu, ws), local(lf, lu, ls);
  const glm::dmat3 r = world * glm::transpose(local);
  glm::dquat q = glm::quat_cast(r);
  const double length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  q = length > 0.0 ? q / length : glm::dquat(1, 0, 0, 0);
  if (q.w < 0.0) q = -q;
  return q;
}

}  // namespace pathrail
