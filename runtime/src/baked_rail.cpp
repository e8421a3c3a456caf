#include "pathrail/baked_rail.hpp"

#include <algorithm>
#include <cmath>

#include "pathrail/rail_check.hpp"

namespace pathrail {

namespace {

double dot(const glm::dvec3& a, const glm::dvec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(const glm::dvec3& v) { return std::sqrt(dot(v, v)); }

glm::dquat normalized(const glm::dquat& q) {
  const double l = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return l > 0.0 ? q / l : glm::dquat(1, 0, 0, 0);
}

double qdot(const glm::dquat& a, const glm::dquat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

// Shortest-arc slerp of unit quaternions, exact at both ends, normalized.
glm::dquat slerp_short(const glm::dquat& a, glm::dquat b, double t) {
  if (t <= 0.0) return a;
  if (t >= 1.0) return b;
  double c = qdot(a, b);
  if (c < 0.0) {
    b = -b;
    c = -c;
  }
  if (c > 1.0 - 1e-12) return normalized(a + t * (b - a));  // nearly equal: lerp is exact enough
  const double theta = std::acos(std::min(c, 1.0));
  const double s = std::sin(theta);
  return normalized(a * (std::sin((1.0 - t) * theta) / s) + b * (std::sin(t * theta) / s));
}

glm::dquat quat_log(const glm::dquat& q) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = norm(v);
  if (s < 1e-15) return glm::dquat(0.0, v.x, v.y, v.z);
  const double angle = std::atan2(s, q.w);
  const glm::dvec3 r = v * (angle / s);
  return glm::dquat(0.0, r.x, r.y, r.z);
}

glm::dquat quat_exp(const glm::dquat& q) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double a = norm(v);
  if (a < 1e-15) return normalized(glm::dquat(1.0, v.x, v.y, v.z));
  const glm::dvec3 r = v * (std::sin(a) / a);
  return glm::dquat(std::cos(a), r.x, r.y, r.z);
}

// Wraps x into [0, period) by floor-modulo.
double floor_mod(double x, double period) {
  double r = x - period * std::floor(x / period);
  if (!(r < period) || r < 0.0) r = 0.0;
  return r;
}

}  // namespace

class RailBuilderAccess {
 public:
  // `follow_target`: the rail a `follow` timing follows, already built (null for other timings).
  static Result<BakedRail> build(const RawRail& raw, const RawPath& raw_path, const BuildOptions& options,
                                 const BakedRail* follow_target = nullptr) {
    Status s = raw.validate();
    if (!s) return s;
    Result<BakedPath> built = build_path(raw_path, options);
    if (!built) return built.status();
    BakedRail rail;
    rail.path_ = std::move(built).value();
    if (!(s = validate_rail_against_path(raw, rail.path_))) return s;
    const BakedPath& path = rail.path_;
    const double length = path.length();
    rail.name_ = raw.name;
    rail.timing_mode_ = raw.timing.mode;
    rail.wrap_ = raw.wrap;
    rail.orientation_ = raw.orientation;
    switch (raw.timing.mode) {
      case TimingMode::kKeys:
        rail.start_ = path.start_time() + raw.timing.start;
        rail.duration_ = path.end_time() - path.start_time();
        break;
      case TimingMode::kSpeed:
        rail.start_ = raw.timing.start;
        rail.speed_ = raw.timing.speed;
        rail.duration_ = length / raw.timing.speed;
        break;
      case TimingMode::kDuration:
        rail.start_ = raw.timing.start;
        rail.duration_ = raw.timing.duration;
        rail.ease_ = raw.timing.ease;
        break;
      case TimingMode::kDistanceKeys:
        rail.key_offset_ = raw.timing.distance_keys.front().first;
        rail.start_ = rail.key_offset_ + raw.timing.start;
        rail.duration_ = raw.timing.distance_keys.back().first - rail.key_offset_;
        rail.distance_keys_ = MonotoneCubic(raw.timing.distance_keys);
        break;
      case TimingMode::kProfile: {
        // The profile needs the baked path (its length; its curvature for a lateral limit).
        Result<RailProfile> profile = make_rail_profile(raw.timing, path);
        if (!profile) return profile.status().with_location_prefix("timing/");
        rail.profile_ = std::move(profile).value();
        rail.start_ = raw.timing.start;
        rail.duration_ = rail.profile_.duration();
        break;
      }
      case TimingMode::kFollow: {
        // Extension (issue 7): an auto-dolly simulated over the target's motion, at the target's
        // times, so the rail moves exactly while its target does.
        if (!follow_target) {
          return Status(ErrorCode::kUnsupported, "timing/target_rail",
                        "follow timing needs the rail it follows: build the rails together (build_rail_set)");
        }
        AutoDollyOptions dolly;
        dolly.smoothing_time = raw.timing.smoothing_time;
        if (raw.timing.has_max_speed) dolly.max_speed = raw.timing.max_speed;
        if (raw.timing.has_window) dolly.tracker.window = raw.timing.window;
        const BakedRail* target = follow_target;
        Result<FollowTrack> track = bake_follow_track(
            path, [target](double t) { return target->position_at(t); }, target->start_time(), target->duration(),
            raw.timing.rate, dolly);
        if (!track) return follow_bake_error(track.status());
        rail.follow_ = std::move(track).value();
        rail.start_ = target->start_time();
        rail.duration_ = target->duration();
        break;
      }
    }
    rail.rmf_ = RotationMinimizingFrames(path, raw.orientation.up);
    if (raw.orientation.mode == OrientationMode::kKeys) bake_rotation_keys(raw.orientation, path.closed(), &rail);
    const double period = path.closed() ? length : 0.0;
    if (!raw.roll.empty()) {
      rail.roll_ = KeyCurve<double>(raw.roll, period);
      rail.has_roll_ = true;
    }
    if (!raw.scale.empty()) {
      rail.scale_ = KeyCurve<glm::dvec3>(raw.scale, period);
      rail.has_scale_ = true;
    }
    rail.has_camera_ = raw.has_camera;
    rail.camera_ = raw.camera;
    if (raw.has_camera && !raw.camera.yfov_keys.empty()) {
      rail.yfov_ = KeyCurve<double>(raw.camera.yfov_keys, period);
      rail.has_yfov_keys_ = true;
    }
    if (Status m = bake_markers(raw, &rail); !m.ok()) return m;
    return rail;
  }

  static void set_target(BakedRail* rail, int index) { rail->target_rail_ = index; }
  static void set_follow_rail(BakedRail* rail, int index) { rail->follow_rail_ = index; }

 private:
  // bake_follow_track() names its arguments; the rail file names the timing fields.
  static Status follow_bake_error(const Status& s) {
    const std::string& at = s.location();
    const char* field = at == "rate_hz"          ? "timing/rate"
                        : at == "smoothing_time" ? "timing/smoothing_time"
                        : at == "max_speed"      ? "timing/max_speed"
                        : at == "tracker/window" ? "timing/window"
                                                 : "timing/target_rail";  // start, duration, target
    return Status(s.code(), field, s.message());
  }

  // Markers by the wrap mode: a loop rail repeats every L (closed semantics even on an open path:
  // its end and start are one instant); ping-pong runs over [0, L] and back (open semantics, so a
  // marker at L fires at the far turn); clamp follows the path.
  static Status bake_markers(const RawRail& raw, BakedRail* rail) {
    const BakedPath& path = rail->path_;
    const double length = path.length();
    std::vector<Marker> list;
    list.reserve(raw.markers.size());
    for (const RailMarker& m : raw.markers) {
      // Distances may exceed L by the rail-file tolerance (rail_check.cpp); they are at the end.
      list.push_back(m.key ? marker_at_key(path, *m.key, m.name) : Marker{m.name, std::min(m.distance, length)});
    }
    const bool closed = raw.wrap == WrapMode::kLoop || (raw.wrap == WrapMode::kClamp && path.closed());
    Result<MarkerSet> set = build_markers(length, closed, std::move(list));
    if (!set) return set.status();
    rail->markers_ = std::move(set).value();
    return Status();
  }

  static void bake_rotation_keys(const RailOrientation& o, bool closed, BakedRail* rail) {
    std::vector<glm::dquat>& q = rail->rotations_;
    for (const glm::dquat& r : o.rotations) q.push_back(normalized(r));
    for (std::size_t i = 1; i < q.size(); ++i)
      if (qdot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];  // neighbours in one hemisphere
    if (o.interpolation != RotationInterpolation::kCubic) return;
    // Shoemake's squad inner points s_i = q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4);
    // the ends of an open path use s = q (so the end segments start and finish with the slerp's
    // rate towards their neighbour), a closed path wraps. C1 in u, i.e. in the global parameter.
    const std::size_t n = q.size();
    std::vector<glm::dquat>& s = rail->squad_inner_;
    s.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool end = i == 0 || i + 1 == n;
      if (end && !closed) {
        s[i] = q[i];
        continue;
      }
      // On a closed path the last key equals the first; their neighbours are q[n-2] and q[1].
      const glm::dquat prev = i == 0 ? q[n - 2] : q[i - 1];
      const glm::dquat next = i + 1 == n ? q[1] : q[i + 1];
      const glm::dquat inv = glm::conjugate(q[i]);
      glm::dquat a = inv * next, b = inv * prev;
      if (a.w < 0.0) a = -a;
      if (b.w < 0.0) b = -b;
      const glm::dquat l = quat_log(a) + quat_log(b);
      s[i] = normalized(q[i] * quat_exp(l * -0.25));
    }
  }
};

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
  const double L = path_.length();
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
  if (wrap_ == WrapMode::kClamp || !(T > 0.0)) return follow_.distance(start_ + wrap_time(time));
  if (!std::isfinite(t)) return t;
  double lap = 0.0, r = 0.0;
  split_period(t, T, &lap, &r);
  const double L = path_.length();
  if (wrap_ == WrapMode::kLoop) {
    const double net = follow_.distance(start_ + T) - follow_.distance(start_);
    const double period = L > 0.0 ? L * std::round(net / L) : 0.0;
    return lap * period + follow_.distance(start_ + r);
  }
  const bool back = std::fmod(lap, 2.0) != 0.0;
  const double d = std::clamp(follow_.distance(start_ + (back ? T - r : r)), 0.0, L);
  return lap * L + (back ? L - d : d);
}

CrossingQuery BakedRail::crossed_travel(double from, double to, MarkerCrossing* out,
                                        std::size_t capacity) const noexcept {
  return wrap_ == WrapMode::kPingPong ? markers_.crossed_ping_pong(from, to, out, capacity)
                                      : markers_.crossed(from, to, out, capacity);
}

CrossingQuery BakedRail::crossed(double t0, double t1, MarkerCrossing* out, std::size_t capacity) const noexcept {
  return crossed_travel(travel(t0), travel(t1), out, capacity);
}

BakedRail::Motion BakedRail::motion(double time) const noexcept {
  Motion m;
  m.tau = wrap_time(time, &m.direction);
  // Moving only inside the motion's span (a clamped rail before its start or after its end holds),
  // and only at a finite time.
  const double local = time - start_;
  m.moving = duration_ > 0.0 && std::isfinite(local) &&
             (wrap_ != WrapMode::kClamp || (local >= 0.0 && local <= duration_));
  return m;
}

BakedRail::Placement BakedRail::place(const Motion& m, RailCursor* cursor) const noexcept {
  const double tau = m.tau;
  Placement p;
  const double L = path_.length();
  double rate = 0.0;
  switch (timing_mode_) {
    case TimingMode::kKeys: {
      p.at = path_.locate_time(path_.start_time() + tau);
      // A closed path locates its end time at its start; the distance there is L (the end), as
      // the other timings give.
      p.distance = path_.closed() && duration_ > 0.0 && tau >= duration_ ? L : path_.distance_of(p.at);
      p.speed = 0.0;  // the sampler takes the velocity from the path's time derivative
      p.position = path_.position(p.at);
      p.tangent = path_.unit_tangent(p.at);
      return p;
    }
    case TimingMode::kSpeed:
      // At the end exactly L: speed * (L / speed) can round to one ulp short of it.
      p.distance = tau >= duration_ ? L : std::min(speed_ * tau, L);
      rate = speed_;
      break;
    case TimingMode::kDuration: {
      const double x = duration_ > 0.0 ? tau / duration_ : 0.0;
      p.distance = L * ease_value(ease_, x);
      rate = duration_ > 0.0 ? L / duration_ * ease_slope(ease_, x) : 0.0;
      break;
    }
    case TimingMode::kDistanceKeys:
      p.distance = std::clamp(distance_keys_.value(key_offset_ + tau), 0.0, L);
      rate = distance_keys_.slope(key_offset_ + tau);
      break;
    case TimingMode::kProfile:
      p.distance = std::min(profile_.distance(tau), L);
      rate = profile_.speed(tau);
      break;
    case TimingMode::kFollow:
      // The track is in rail time; motion time 0 is the target's start. On a closed path the
      // distance is folded onto [0, L) (travel() keeps the unwrapped one).
      p.distance = std::clamp(follow_.path_distance(start_ + tau), 0.0, L);
      rate = follow_.speed(start_ + tau);
      break;
  }
  p.at = cursor ? path_.locate_distance(p.distance, &cursor->distance) : path_.locate_distance(p.distance);
  p.speed = m.moving ? rate * m.direction : 0.0;
  p.position = path_.position(p.at);
  p.tangent = path_.unit_tangent(p.at);
  return p;
}

glm::dquat BakedRail::orientation(const Placement& p, const glm::dvec3* target) const noexcept {
  const ForwardAxis axis = orientation_.forward;
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  const glm::dvec3& position = p.position;
  const glm::dvec3& tangent = p.tangent;
  const bool has_tangent = tangent != glm::dvec3(0.0);
  auto rmf_normal = [&] { return rmf_.normal_at(p.at, p.distance, position, tangent); };
  switch (orientation_.mode) {
    case OrientationMode::kRmf:
      if (has_tangent) q = frame_rotation(tangent, rmf_normal(), axis);
      break;
    case OrientationMode::kTangent:
      if (has_tangent) {
        // Where the tangent is parallel to up, the rotation-minimizing frame's up is used.
        const glm::dvec3 up = perpendicular_up(tangent, orientation_.up, rmf_normal());
        q = frame_rotation(tangent, up, axis);
      }
      break;
    case OrientationMode::kLookAt: {
      const glm::dvec3 aim = (target ? *target : orientation_.target) - position;
      const double length = norm(aim);
      // Looking at a point it stands on, the rail looks along its tangent instead.
      glm::dvec3 forward = length > 1e-12 * std::max(1.0, norm(position)) ? aim / length : tangent;
      if (forward == glm::dvec3(0.0)) break;
      const glm::dvec3 fallback = has_tangent ? rmf_normal() : glm::dvec3(0, 0, 1);
      q = frame_rotation(forward, perpendicular_up(forward, orientation_.up, fallback), axis);
      break;
    }
    case OrientationMode::kKeys: {
      const std::size_t i = p.at.segment;
      if (rotations_.empty()) break;
      if (rotations_.size() == 1 || path_.segment_count() == 0) {
        q = rotations_[0];
        break;
      }
      const glm::dquat& a = rotations_[i];
      const glm::dquat& b = rotations_[i + 1];
      const double u = p.at.u;
      if (u <= 0.0) q = a;
      else if (u >= 1.0) q = b;
      else if (squad_inner_.empty()) q = slerp_short(a, b, u);
      else q = slerp_short(slerp_short(a, b, u), slerp_short(squad_inner_[i], squad_inner_[i + 1], u), 2.0 * u * (1.0 - u));
      break;
    }
  }
  if (has_roll_) {
    const double roll = roll_.value(p.distance);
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

RailSample BakedRail::sample_impl(double time, RailCursor* cursor, const glm::dvec3* target,
                                  const BakedRail* target_rail) const noexcept {
  const Motion m = motion(time);
  const Placement p = place(m, cursor);
  glm::dvec3 rail_target(0.0);
  if (target_rail) {
    rail_target = target_rail->position_at(time);
    target = &rail_target;
  }
  RailSample s;
  s.time = time;
  s.distance = p.distance;
  s.transform.position = p.position;
  s.transform.rotation = orientation(p, target);
  if (has_scale_) s.transform.scale = scale_.value(p.distance);
  s.yfov = has_yfov_keys_ ? yfov_.value(p.distance) : camera_.yfov;
  s.znear = camera_.znear;
  s.zfar = camera_.zfar;
  if (timing_mode_ == TimingMode::kKeys) {
    if (m.moving) s.velocity = path_.evaluate_time(path_.start_time() + m.tau).d1 * m.direction;
  } else {
    s.velocity = p.tangent * p.speed;
  }
  if (std::isfinite(time)) s.angular_velocity = angular_velocity(time, m, target_rail ? nullptr : target, target_rail);
  return s;
}

RailSample BakedRail::sample(double time, RailCursor* cursor, const glm::dvec3* target_position) const noexcept {
  return sample_impl(time, cursor, target_position, nullptr);
}

glm::dvec3 BakedRail::position_at(double time) const noexcept { return place(motion(time), nullptr).position; }

Result<BakedRail> build_rail(const RawRail& rail, const RawPath& path, const BuildOptions& options) {
  return RailBuilderAccess::build(rail, path, options);
}

int RailSet::find(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < rails_.size(); ++i)
    if (rails_[i].name() == name) return static_cast<int>(i);
  return -1;
}

RailSample RailSet::sample(std::size_t index, double time, RailCursor* cursor) const noexcept {
  PATHRAIL_ASSERT(index < rails_.size(), "rail index out of range");
  const BakedRail& rail = rails_[index];
  if (rail.target_rail_index() >= 0) {
    return rail.sample_impl(time, cursor, nullptr, &rails_[static_cast<std::size_t>(rail.target_rail_index())]);
  }
  return rail.sample(time, cursor);
}

void RailSet::sample_all(double time, RailSample* out, std::size_t out_size) const noexcept {
  PATHRAIL_ASSERT(out_size >= rails_.size(), "output span too small");
  for (std::size_t i = 0; i < rails_.size() && i < out_size; ++i) out[i] = sample(i, time);
}

Result<RailSet> build_rail_set(const std::vector<RawPath>& paths, const std::vector<RawRail>& rails,
                               const BuildOptions& options) {
  RailSet set;
  // Follow rails after the rails they follow; built into file order.
  std::vector<std::size_t> order;
  if (Status s = order_follow_rails(rails, &order); !s.ok()) return s;
  std::vector<BakedRail> built(rails.size());
  for (const std::size_t i : order) {
    const std::string prefix = "/rails/" + std::to_string(i) + "/";
    const RawPath* path = nullptr;
    std::size_t path_index = 0;
    for (std::size_t j = 0; j < paths.size(); ++j)
      if (paths[j].name == rails[i].path) {
        path = &paths[j];
        path_index = j;
      }
    if (!path) return Status(ErrorCode::kUnresolvedName, prefix + "path", "no path named '" + rails[i].path + "'");
    Status path_status = path->validate();
    if (!path_status) return path_status.with_location_prefix("/paths/" + std::to_string(path_index) + "/");
    int follow = -1;
    if (rails[i].timing.mode == TimingMode::kFollow) {
      for (std::size_t j = 0; j < rails.size() && follow < 0; ++j)
        if (rails[j].name == rails[i].timing.target_rail) follow = static_cast<int>(j);
    }
    Result<BakedRail> rail = RailBuilderAccess::build(rails[i], *path, options,
                                                      follow >= 0 ? &built[static_cast<std::size_t>(follow)] : nullptr);
    if (!rail) return rail.status().with_location_prefix(prefix);
    built[i] = std::move(rail).value();
    RailBuilderAccess::set_follow_rail(&built[i], follow);
  }
  set.rails_ = std::move(built);
  for (std::size_t i = 0; i < rails.size(); ++i) {
    const std::string& target = rails[i].orientation.target_rail;
    if (rails[i].orientation.mode != OrientationMode::kLookAt || target.empty()) continue;
    const int index = set.find(target);
    if (index < 0 || static_cast<std::size_t>(index) == i)
      return Status(ErrorCode::kUnresolvedName, "/rails/" + std::to_string(i) + "/orientation/target_rail",
                    "no other rail named '" + target + "'");
    RailBuilderAccess::set_target(&set.rails_[i], index);
  }
  return set;
}

}  // namespace pathrail
