// BakedRail sampling: rail time -> motion time (wrap) -> placement on the path -> orientation and
// the key channels, every channel from the same placement.
#include "pathrail/rail/baked_rail.hpp"

#include <algorithm>
#include <cmath>

#include "detail/prefetch.hpp"
#include "detail/quat_math.hpp"
#include "detail/vec_math.hpp"
#include "rail/rail_extras.hpp"

namespace pathrail {

namespace {

using detail::norm;
using detail::normalized;
using detail::quat_log;
using detail::slerp_short;

// Wraps x into [0, period) by floor-modulo.
double floor_mod(double x, double period) {
  double r = x - period * std::floor(x / period);
  if (!(r < period) || r < 0.0) r = 0.0;
  return r;
}

const FollowTrack kNoFollowTrack;  // the track of a rail without follow timing

// A cubic-c1 rotation segment from key a to key b at segment parameter u (for a segment of no
// length) and path distance `distance` (the arc-length fraction f of the others); a at f <= 0, b at
// f >= 1 exactly (rail_extras.hpp, rail_builder.cpp).
glm::dquat c1_rotation(const detail::RotationC1Segment& c, const glm::dquat& a, const glm::dquat& b, double u,
                       double distance) noexcept {
  if (!(c.inv_length > 0.0)) return slerp_short(a, b, u);
  const double f = (distance - c.start) * c.inv_length;
  if (!(f > 0.0)) return a;
  if (f >= 1.0) return b;
  // Cubic Hermite basis (h(0) = 0, so no h00 term).
  const double f2 = f * f, g = 1.0 - f;
  const glm::dvec3 h = (f2 * (3.0 - 2.0 * f)) * c.v + (f * g * g) * c.m0 - (f2 * g) * c.m1;
  const glm::dvec3 half = 0.5 * h;
  return normalized(a * detail::quat_exp(glm::dquat(0.0, half.x, half.y, half.z)));
}

}  // namespace

// The core a rail on a shared path costs (bench/README.md lists its bytes); the rest is extras_.
static_assert(sizeof(void*) != 8 || sizeof(std::string) != 32 || sizeof(BakedRail) <= 128,
              "a baked rail's core grew past 128 bytes");

BakedRail::BakedRail() noexcept
    : has_roll_(false), has_scale_(false), has_yfov_keys_(false), has_camera_(false), has_channels_(false) {}
BakedRail::BakedRail(BakedRail&&) noexcept = default;
BakedRail& BakedRail::operator=(BakedRail&&) noexcept = default;
BakedRail::~BakedRail() = default;

const std::shared_ptr<const BakedPath>& BakedRail::empty_path() noexcept {
  static const std::shared_ptr<const BakedPath> kEmpty = std::make_shared<const BakedPath>();
  return kEmpty;
}

// What a rail without extras (or without one of their parts) reads: the defaults, built on first
// use, so that a rail sampled during another file's static initialization finds them.
const detail::TimingExtras& detail::RailExtras::no_timing() noexcept {
  static const TimingExtras kNone;
  return kNone;
}
const detail::KeyExtras& detail::RailExtras::no_keys() noexcept {
  static const KeyExtras kNone;
  return kNone;
}
namespace {
const detail::RailExtras& no_extras() noexcept {
  static const detail::RailExtras kNone;
  return kNone;
}
}  // namespace

const detail::RailExtras& BakedRail::extras() const noexcept { return extras_ ? *extras_ : no_extras(); }

const MarkerSet& BakedRail::markers() const noexcept { return extras().keys().markers; }

const FollowTrack& BakedRail::follow_track() const noexcept {
  const auto& follow = extras().timing().follow;
  return follow ? *follow : kNoFollowTrack;
}

double BakedRail::wrap_time(double time, double* direction) const noexcept {
  if (direction) *direction = 1.0;
  const double t = time - start_;
  const double T = duration_;
  if (std::isnan(t) || !(T > 0.0)) return 0.0;
  switch (wrap_) {
    case WrapMode::kClamp: return std::clamp(t, 0.0, T);
    case WrapMode::kLoop: return std::isfinite(t) ? floor_mod(t, T) : 0.0;
    case WrapMode::kPingPong: {
      if (!std::isfinite(t)) return 0.0;
      const double m = floor_mod(t, 2.0 * T);
      if (m <= T) return m;
      if (direction) *direction = -1.0;
      return 2.0 * T - m;
    }
  }
  return 0.0;
}

namespace {

// t = lap * T + r with lap an integer and r in [0, T), decomposed here (not by wrap_time) so that
// the lap and the time into it agree even where t / T rounds across an integer. T > 0, t finite.
void split_period(double t, double T, double* lap, double* r) noexcept {
  *lap = std::floor(t / T);
  *r = t - *lap * T;
  if (*r < 0.0) *r = 0.0;
  if (*r >= T) {
    *lap += 1.0;
    *r = 0.0;
  }
}

}  // namespace

double BakedRail::travel(double time) const noexcept {
  if (std::isnan(time)) return time;
  if (timing_mode_ == TimingMode::kFollow) return follow_travel(time);
  const double T = duration_;
  const double L = path().length();
  auto distance_at = [&](double tau) {
    // speed * (L / speed) can round below L; the motion's end is the path's end, so that a marker
    // there fires.
    if (timing_mode_ == TimingMode::kSpeed && tau >= T) return L;
    Motion m;
    m.tau = tau;
    return place(m, nullptr).distance;
  };
  const double t = time - start_;
  if (wrap_ == WrapMode::kClamp || !(T > 0.0)) return distance_at(wrap_time(time));
  if (!std::isfinite(t)) return t;
  // Each lap's travel stays within [lap L, (lap+1) L] computed as MarkerSet computes marker
  // positions, so travel never steps back at a lap change.
  double lap = 0.0, r = 0.0;
  split_period(t, T, &lap, &r);
  const bool back = wrap_ == WrapMode::kPingPong && std::fmod(lap, 2.0) != 0.0;
  const double d = std::clamp(distance_at(back ? T - r : r), 0.0, L);
  const double lo = lap * L, hi = (lap + 1.0) * L;
  return std::clamp(lo + (back ? L - d : d), lo, hi);
}

double BakedRail::follow_travel(double time) const noexcept {
  // The follow track's unwrapped distance (laps of a closed path counted, and the dolly may go
  // backward). Loop: each period adds a whole number of laps P, the one nearest the period's net
  // travel, so travel modulo L stays the sampled distance and the restart at each period counts as
  // the short move it is; ping-pong (open paths only, where the track stays in [0, L]): the way
  // back retraces the way out, as a phase of MarkerSet::crossed_ping_pong (lap L + d out,
  // lap L + L - d back).
  const double T = duration_;
  const double t = time - start_;
  const FollowTrack& track = *extras().timing().follow;
  if (wrap_ == WrapMode::kClamp || !(T > 0.0)) return track.distance(start_ + wrap_time(time));
  if (!std::isfinite(t)) return t;
  double lap = 0.0, r = 0.0;
  split_period(t, T, &lap, &r);
  const double L = path().length();
  if (wrap_ == WrapMode::kLoop) {
    const double net = track.distance(start_ + T) - track.distance(start_);
    const double period = L > 0.0 ? L * std::round(net / L) : 0.0;
    return lap * period + track.distance(start_ + r);
  }
  const bool back = std::fmod(lap, 2.0) != 0.0;
  const double d = std::clamp(track.distance(start_ + (back ? T - r : r)), 0.0, L);
  return lap * L + (back ? L - d : d);
}

CrossingQuery BakedRail::crossed_travel(double from, double to, MarkerCrossing* out,
                                        std::size_t capacity) const noexcept {
  return wrap_ == WrapMode::kPingPong ? markers().crossed_ping_pong(from, to, out, capacity)
                                      : markers().crossed(from, to, out, capacity);
}

CrossingQuery BakedRail::crossed(double t0, double t1, MarkerCrossing* out, std::size_t capacity) const noexcept {
  return crossed_travel(travel(t0), travel(t1), out, capacity);
}

const RailChannels& BakedRail::channels() const noexcept { return extras().keys().channels; }

std::vector<double> BakedRail::key_distances() const {
  const detail::KeyExtras& keys = extras().keys();
  std::vector<double> out;
  if (has_roll_) out.insert(out.end(), keys.roll.key_positions().begin(), keys.roll.key_positions().end());
  if (has_scale_) out.insert(out.end(), keys.scale.key_positions().begin(), keys.scale.key_positions().end());
  if (has_yfov_keys_) out.insert(out.end(), keys.yfov.key_positions().begin(), keys.yfov.key_positions().end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double BakedRail::channel_origin() const noexcept {
  if (has_channels_) return start_ - extras().keys().channel_clock;
  if (timing_mode_ == TimingMode::kKeys) return start_ - path().start_time();
  if (timing_mode_ == TimingMode::kDistanceKeys) return start_ - extras().timing().key_offset;
  return start_;
}

PATHRAIL_HOT_INLINE double BakedRail::path_clock() const noexcept {
  return has_channels_ ? extras().keys().channel_clock : path().start_time();
}

PATHRAIL_HOT_INLINE BakedRail::Motion BakedRail::motion(double time) const noexcept {
  Motion m;
  m.tau = wrap_time(time, &m.direction);
  // Moving only inside the motion's span (a clamped rail before its start or after its end holds),
  // and only at a finite time.
  const double local = time - start_;
  m.moving = duration_ > 0.0 && std::isfinite(local) &&
             (wrap_ != WrapMode::kClamp || (local >= 0.0 && local <= duration_));
  // Channels hold their own end keys on a clamp rail (as glTF's samplers do), so they see the
  // time unclamped; on loop and ping-pong the wrapped time.
  m.channel_time = wrap_ == WrapMode::kClamp ? local : m.tau;
  return m;
}

PATHRAIL_HOT_INLINE BakedRail::Placement BakedRail::place(const Motion& m, RailCursor* cursor) const noexcept {
  const double tau = m.tau;
  Placement p;
  p.frames = cursor ? &cursor->frames : nullptr;
  p.channel_time = m.channel_time;
  const double L = path().length();
  double rate = 0.0;
  switch (timing_mode_) {
    case TimingMode::kKeys: {
      // With time-keyed channels the motion can begin before the path's first key time.
      const double path_time = path_clock() + tau;
      p.at = path().locate_time(path_time);
      // A closed path locates its end time at its start; the distance there is L (the end), as
      // the other timings give.
      const bool at_end = has_channels_ ? path_time >= path().end_time() : tau >= duration_;
      p.distance = path().closed() && duration_ > 0.0 && at_end ? L : path().distance_of(p.at);
      p.speed = 0.0;  // the sampler takes the velocity from the path's time derivative
      p.position = path().position(p.at);
      p.tangent = path().unit_tangent(p.at);
      return p;
    }
    case TimingMode::kSpeed:
      // At the end exactly L: speed * (L / speed) can round to one ulp short of it.
      p.distance = tau >= duration_ ? L : std::min(speed_ * tau, L);
      rate = speed_;
      break;
    case TimingMode::kDuration: {
      const double x = duration_ > 0.0 ? tau / duration_ : 0.0;
      const Ease& ease = extras().timing().ease;
      // An overshooting cubic-bezier ease (y beyond [0, 1]) holds the path's ends, as distance
      // keys do: the distance stays in [0, L] and the rail stands still while held.
      const double d = L * ease_value(ease, x);
      p.distance = std::clamp(d, 0.0, L);
      rate = duration_ > 0.0 && p.distance == d ? L / duration_ * ease_slope(ease, x) : 0.0;
      break;
    }
    case TimingMode::kDistanceKeys: {
      const detail::TimingExtras& keys = extras().timing();
      p.distance = std::clamp(keys.distance_keys.value(keys.key_offset + tau), 0.0, L);
      rate = keys.distance_keys.slope(keys.key_offset + tau);
      break;
    }
    case TimingMode::kProfile: {
      const RailProfile& profile = *extras().timing().profile;
      p.distance = std::min(profile.distance(tau), L);
      rate = profile.speed(tau);
      break;
    }
    case TimingMode::kFollow: {
      // The track is in rail time; motion time 0 is the target's start. On a closed path the
      // distance is folded onto [0, L) (travel() keeps the unwrapped one).
      const FollowTrack& track = *extras().timing().follow;
      p.distance = std::clamp(track.path_distance(start_ + tau), 0.0, L);
      rate = track.speed(start_ + tau);
      break;
    }
  }
  p.at = cursor ? path().locate_distance(p.distance, &cursor->distance) : path().locate_distance(p.distance);
  p.speed = m.moving ? rate * m.direction : 0.0;
  path().position_and_tangent(p.at, cursor ? &cursor->distance : nullptr, &p.position, &p.tangent);
  return p;
}

PATHRAIL_HOT_INLINE glm::dquat BakedRail::orientation(const Placement& p, const glm::dvec3* target) const noexcept {
  const ForwardAxis axis = forward_;
  const detail::RailExtras& x = extras();
  if (has_channels_ && !x.keys().channels.rotation.empty())
    return x.keys().channels.rotation_at(x.keys().channel_clock + p.channel_time);
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  const glm::dvec3& position = p.position;
  const glm::dvec3& tangent = p.tangent;
  const bool has_tangent = tangent != glm::dvec3(0.0);
  auto rmf_normal = [&] { return frames_.normal_at(p.at, p.distance, position, tangent, p.frames); };
  switch (orientation_mode_) {
    case OrientationMode::kRmf:
      if (has_tangent) q = frame_rotation(tangent, rmf_normal(), axis);
      break;
    case OrientationMode::kTangent:
      if (has_tangent) {
        // Where the tangent is parallel to up, the rotation-minimizing frame's up is used (and only
        // there computed).
        glm::dvec3 up;
        if (!perpendicular_up_of(tangent, x.up, &up)) up = perpendicular_up(tangent, x.up, rmf_normal());
        q = frame_rotation(tangent, up, axis);
      }
      break;
    case OrientationMode::kLookAt: {
      const glm::dvec3 aim = (target ? *target : x.target) - position;
      const double length = norm(aim);
      // Looking at a point it stands on (|aim| <= 1e-12 max(1, |position|)), the rail looks along its
      // tangent instead. Where |aim|^2 clears the threshold's square with room for rounding, |position|
      // (a square root) is not needed to know it.
      const double pp = detail::dot(position, position);
      const bool clear = pp <= 1e280 && detail::dot(aim, aim) > 1.000001e-24 * std::max(1.0, pp);
      glm::dvec3 forward = clear || length > 1e-12 * std::max(1.0, norm(position)) ? aim / length : tangent;
      if (forward == glm::dvec3(0.0)) break;
      // The rotation-minimizing frame's up where `up` is parallel to the aim (computed only there).
      glm::dvec3 up;
      if (!perpendicular_up_of(forward, x.up, &up))
        up = perpendicular_up(forward, x.up, has_tangent ? rmf_normal() : glm::dvec3(0, 0, 1));
      q = frame_rotation(forward, up, axis);
      break;
    }
    case OrientationMode::kKeys: {
      const std::size_t i = p.at.segment;
      if (x.keys().rotations.empty()) break;
      if (x.keys().rotations.size() == 1 || path().segment_count() == 0) {
        q = x.keys().rotations[0];
        break;
      }
      const glm::dquat& a = x.keys().rotations[i];
      const glm::dquat& b = x.keys().rotations[i + 1];
      const double u = p.at.u;
      if (u <= 0.0) q = a;
      else if (u >= 1.0) q = b;
      else if (!x.keys().c1.empty()) q = c1_rotation(x.keys().c1[i], a, b, u, p.distance);
      else if (x.keys().squad_inner.empty()) q = slerp_short(a, b, u);
      else q = slerp_short(slerp_short(a, b, u), slerp_short(x.keys().squad_inner[i], x.keys().squad_inner[i + 1], u), 2.0 * u * (1.0 - u));
      break;
    }
  }
  if (has_roll_) {
    const double roll = x.keys().roll.value(p.distance);
    if (roll != 0.0) {
      const glm::dvec3 forward_world = q * forward_axis_vector(axis);
      q = normalized(glm::angleAxis(roll, forward_world) * q);
    }
  }
  return q;
}

glm::dvec3 BakedRail::angular_velocity(double time, const Motion& m, const glm::dvec3* target,
                                       const BakedRail* target_rail) const noexcept {
  // The rotation at motion time m.tau + dtau, with the target (if it moves) at time + dt.
  auto rotation = [&](double dtau, double dt) {
    Motion shifted = m;
    shifted.tau = m.tau + dtau;
    shifted.channel_time = m.channel_time + dtau;
    const Placement p = place(shifted, nullptr);
    if (target_rail) {
      const glm::dvec3 moving_target = target_rail->position_at(time + dt);
      return orientation(p, &moving_target);
    }
    return orientation(p, target);
  };
  // Rotation vector of b a^-1 (world axis times angle).
  auto rotation_vector = [](const glm::dquat& b, const glm::dquat& a) {
    glm::dquat d = normalized(b * glm::conjugate(a));
    if (d.w < 0.0) d = -d;
    const glm::dquat l = quat_log(d);  // half the rotation angle times the axis
    return glm::dvec3(l.x, l.y, l.z) * 2.0;
  };
  double h = 1e-4 * std::max(1.0, duration_);
  if (!m.moving) {
    // The rail holds still; only a target rail's motion can turn it. Central difference in time.
    if (!target_rail) return glm::dvec3(0.0);
    return rotation_vector(rotation(0.0, h), rotation(0.0, -h)) / (2.0 * h);
  }
  // d rotation / d time = d rotation / d tau * direction. A central difference over tau +- h where
  // it fits in [0, T]; at the ends (a wrap seam, a clamp end, ping-pong's turning points) a
  // second-order one-sided difference from the side the sample is on, so a wrap never mixes the
  // frames on either side of a jump.
  h = std::min(h, 0.25 * duration_);
  // A motion too short to difference (a step path over a denormal time step: h rounds to 0 and the
  // quotient was 0/0, found by fuzz_builder_numerics) has no resolvable rate; above 1e-290 s the
  // quotient of angles by h stays finite.
  if (!(h >= 1e-290)) return glm::dvec3(0.0);
  const double d = m.direction;
  if (m.tau - h >= 0.0 && m.tau + h <= duration_) {
    return rotation_vector(rotation(h, h * d), rotation(-h, -h * d)) / (2.0 * h * d);
  }
  const double side = m.tau - h < 0.0 ? 1.0 : -1.0;  // forward from the start, backward from the end
  const glm::dquat r0 = rotation(0.0, 0.0);
  const glm::dvec3 v1 = rotation_vector(rotation(side * h, side * h * d), r0);
  const glm::dvec3 v2 = rotation_vector(rotation(2.0 * side * h, 2.0 * side * h * d), r0);
  return (4.0 * v1 - v2) / (2.0 * side * h * d);
}

PATHRAIL_HOT_INLINE void BakedRail::fill_pose(const Placement& p, const glm::dvec3* target, RailSample* s) const noexcept {
  s->distance = p.distance;
  s->transform.position = p.position;
  s->transform.rotation = orientation(p, target);
  const detail::RailExtras& x = extras();
  if (has_scale_) s->transform.scale = x.keys().scale.value(p.distance);
  s->yfov = has_yfov_keys_ ? x.keys().yfov.value(p.distance) : x.yfov_value;
  s->znear = x.znear;
  s->zfar = x.zfar;
  if (has_channels_) apply_channels(p.channel_time, &s->transform, s);
}

void BakedRail::apply_channels(double channel_time, Transform* transform, RailSample* s) const noexcept {
  const detail::KeyExtras& keys = extras().keys();
  const RailChannels& ch = keys.channels;
  const double t = keys.channel_clock + channel_time;
  if (!ch.scale.empty()) transform->scale = ch.scale_at(t);
  if (!s) return;
  if (!ch.yfov.empty()) s->yfov = ch.yfov_at(t);
  if (!ch.znear.empty()) s->znear = ch.znear_at(t);
  if (!ch.zfar.empty()) s->zfar = ch.zfar_at(t);
}

namespace {

// d/dtime of u = w / |w| with w = up - (up . f) f, f a unit direction turning at fdot: the up frame
// of tangent and look-at rails. Then its turn about f, (du/dtime) . (f x u).
double up_turn_rate(const glm::dvec3& f, const glm::dvec3& fdot, const glm::dvec3& up) noexcept {
  const glm::dvec3 w = up - detail::dot(up, f) * f;
  const double length = norm(w);
  const glm::dvec3 u = w / length;
  const glm::dvec3 wdot = -(detail::dot(up, fdot) * f + detail::dot(up, f) * fdot);
  const glm::dvec3 udot = (wdot - detail::dot(wdot, u) * u) / length;
  return detail::dot(udot, detail::cross(f, u));
}

}  // namespace

bool BakedRail::analytic_angular_velocity(const Motion& m, const Placement& p, const glm::dvec3& rail_velocity,
                                          const glm::dvec3* target, const glm::dvec3& target_velocity,
                                          glm::dvec3* out) const noexcept {
  const detail::RailExtras& x = extras();
  const glm::dvec3& t = p.tangent;
  if (orientation_mode_ == OrientationMode::kKeys || t == glm::dvec3(0.0) || path().kind() == PathKind::kStep)
    return false;
  if (has_channels_ && !x.keys().channels.rotation.empty()) return false;  // a central difference of the channel
  // d distance / d time along the path (signed: ping-pong's way back is negative), and the
  // tangent's turn dt/dtime = curvature vector * that rate.
  const double rate = detail::dot(rail_velocity, t);
  // At a knot the curvature can jump (a path that is only C1 there): the turn is then the one of
  // the segment that starts at the knot, whichever way the rail runs (so it depends on the place).
  const SegmentDerivatives d = path().derivatives(p.at);
  const double speed2 = detail::dot(d.d1, d.d1);
  if (!(speed2 > 0.0)) return false;
  const glm::dvec3 curvature = (d.d2 - detail::dot(d.d2, t) * t) / speed2;
  const glm::dvec3 tdot = curvature * rate;
  if (!detail::finite3(tdot)) return false;
  glm::dvec3 f = t, fdot = tdot;
  double about_forward = 0.0;  // the frame's turn rate about f beyond f x fdot
  switch (orientation_mode_) {
    case OrientationMode::kRmf:
      about_forward = frames_.twist_per_distance() * rate;
      break;
    case OrientationMode::kTangent:
      if (!has_perpendicular_up(t, x.up)) return false;
      about_forward = up_turn_rate(t, tdot, x.up);
      break;
    case OrientationMode::kLookAt: {
      const glm::dvec3 aim = (target ? *target : x.target) - p.position;
      const double length = norm(aim);
      if (!(length > 1e-12 * std::max(1.0, norm(p.position)))) return false;
      f = aim / length;
      if (!has_perpendicular_up(f, x.up)) return false;
      const glm::dvec3 aim_rate = target_velocity - rail_velocity;
      fdot = (aim_rate - detail::dot(aim_rate, f) * f) / length;
      about_forward = up_turn_rate(f, fdot, x.up);
      break;
    }
    case OrientationMode::kKeys: return false;
  }
  if (has_roll_) about_forward += x.keys().roll.slope(p.distance) * rate;
  const glm::dvec3 w = detail::cross(f, fdot) + about_forward * f;
  if (!detail::finite3(w)) return false;
  // A rail held still (whose target does not move) does not turn: exactly zero (the products above
  // would give signed zeros).
  *out = m.moving || target_velocity != glm::dvec3(0.0) ? w : glm::dvec3(0.0);
  return true;
}

glm::dvec3 BakedRail::velocity(const Motion& m, const Placement& p) const noexcept {
  if (timing_mode_ != TimingMode::kKeys) return p.tangent * p.speed;
  const double path_time = path_clock() + m.tau;
  // Before the path's first key or after its last (motion the time-keyed channels extend), still.
  if (has_channels_ && (path_time < path().start_time() || path_time > path().end_time())) return glm::dvec3(0.0);
  return m.moving ? path().evaluate_time(path_time).d1 * m.direction : glm::dvec3(0.0);
}

RailSample BakedRail::sample_impl(double time, RailCursor* cursor, const glm::dvec3* target,
                                  const BakedRail* target_rail, SampleFields fields) const noexcept {
  const Motion m = motion(time);
  const Placement p = place(m, cursor);
  // A target rail is placed once: its position aims the rail, its velocity turns it.
  Motion target_motion;
  Placement target_place;
  if (target_rail) {
    target_motion = target_rail->motion(time);
    target_place = target_rail->place(target_motion, nullptr);
    target = &target_place.position;
  }
  RailSample s;
  s.time = time;
  fill_pose(p, target, &s);
  if (fields == SampleFields::kTransform) return s;
  const glm::dvec3 v = velocity(m, p);
  if (has_fields(fields, SampleFields::kVelocity)) s.velocity = v;
  if (has_fields(fields, SampleFields::kAngularVelocity) && std::isfinite(time)) {
    const glm::dvec3 target_velocity = target_rail ? target_rail->velocity(target_motion, target_place) : glm::dvec3(0.0);
    if (!analytic_angular_velocity(m, p, v, target, target_velocity, &s.angular_velocity))
      s.angular_velocity = angular_velocity(time, m, target_rail ? nullptr : target, target_rail);
  }
  return s;
}

RailSample BakedRail::sample(double time, RailCursor* cursor, const glm::dvec3* target_position,
                             SampleFields fields) const noexcept {
  return sample_impl(time, cursor, target_position, nullptr, fields);
}

Transform BakedRail::transform_at(double time, RailCursor* cursor, const glm::dvec3* target_position) const noexcept {
  const Placement p = place(motion(time), cursor);
  Transform t;
  t.position = p.position;
  t.rotation = orientation(p, target_position);
  if (has_scale_) t.scale = extras().keys().scale.value(p.distance);
  if (has_channels_) apply_channels(p.channel_time, &t, nullptr);
  return t;
}

TransformF BakedRail::transform_at_f(double time, const glm::dvec3& origin, RailCursor* cursor,
                                     const glm::dvec3* target_position) const noexcept {
  return transform_at(time, cursor, target_position).to_float(origin);
}

BakedRail::Placement BakedRail::place_at_distance(double distance, RailCursor* cursor) const noexcept {
  Placement p;
  p.frames = cursor ? &cursor->frames : nullptr;
  const BakedPath& on = path();
  const double L = on.length();
  // A closed path wraps (the location does); the distance reported is the wrapped one, in [0, L].
  if (std::isnan(distance)) distance = 0.0;
  if (on.closed() && L > 0.0 && std::isfinite(distance)) {
    const double r = distance - L * std::floor(distance / L);
    distance = r >= 0.0 && r < L ? r : 0.0;
  }
  p.distance = std::clamp(distance, 0.0, L);
  p.at = cursor ? on.locate_distance(p.distance, &cursor->distance) : on.locate_distance(p.distance);
  on.position_and_tangent(p.at, cursor ? &cursor->distance : nullptr, &p.position, &p.tangent);
  return p;
}

RailSample BakedRail::sample_at_distance(double distance, RailCursor* cursor,
                                         const glm::dvec3* target_position) const noexcept {
  RailSample s;
  s.time = 0.0;
  fill_pose(place_at_distance(distance, cursor), target_position, &s);
  return s;
}

RailSample BakedRail::sample_at_ratio(double ratio, RailCursor* cursor, const glm::dvec3* target_position) const noexcept {
  return sample_at_distance(ratio * path().length(), cursor, target_position);
}

void BakedRail::prefetch(const RailCursor& cursor) const noexcept {
  // The objects the sample reads, then what the cursor kept: a 64-byte sub-interval, a 96-byte
  // curve, a 72-byte frame sample and its mirror parity.
  detail::prefetch_object(path_.get());
  detail::prefetch_object(frames_.table().get());
  detail::prefetch_line(extras_.get());
  detail::prefetch_span(cursor.distance.entry, 64);
  detail::prefetch_span(cursor.distance.curve, sizeof(BezierSegment));
  detail::prefetch_span(cursor.frames.last, 72);
  detail::prefetch_line(cursor.frames.odd);
}

glm::dvec3 BakedRail::position_at(double time) const noexcept { return place(motion(time), nullptr).position; }

}  // namespace pathrail
