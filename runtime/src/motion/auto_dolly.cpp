#include "pathrail/motion/auto_dolly.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "detail/vec_math.hpp"

namespace pathrail {
namespace {

using detail::finite3;

// Floor-modulo into [0, length): rounding can make x - L floor(x / L) equal L, which is the start.
double wrap_distance(double x, double length) noexcept {
  double r = x - length * std::floor(x / length);
  if (!(r < length) || !(r >= 0.0)) r = 0.0;
  return r;
}

// A signed error along a closed path of this length, wrapped into (-L/2, L/2]: the short way round
// (exactly half a lap goes forward).
double wrap_error(double e, double length) noexcept {
  double r = std::fmod(e, length);  // (-L, L), sign of e
  if (r > 0.5 * length) r -= length;
  if (r <= -0.5 * length) r += length;
  return r;
}

Status check_non_negative(double value, const char* where, const char* what) {
  if (!std::isfinite(value)) return Status(ErrorCode::kNotFinite, where, std::string(what) + " is not finite");
  if (value < 0.0) return Status(ErrorCode::kOutOfRange, where, std::string(what) + " must be >= 0");
  return Status();
}

// Beyond this omega * dt the exact solution's e^{-w t} (1 + w t) is below 1e-300: the dolly is on
// the goal, and evaluating it would risk inf * 0.
constexpr double kSettledRate = 700.0;

}  // namespace

Status validate_auto_dolly_options(const AutoDollyOptions& options) {
  if (Status s = check_non_negative(options.smoothing_time, "smoothing_time", "smoothing time (s)"); !s) return s;
  if (std::isnan(options.max_speed)) return Status(ErrorCode::kNotFinite, "max_speed", "max speed is NaN");
  if (!(options.max_speed > 0.0)) {
    return Status(ErrorCode::kOutOfRange, "max_speed", "max speed must be > 0 (+infinity for no cap)");
  }
  const TrackerOptions& t = options.tracker;
  if (Status s = check_non_negative(t.window, "tracker/window", "tracker window"); !s) return s;
  if (Status s = check_non_negative(t.jump_margin, "tracker/jump_margin", "tracker jump margin"); !s) return s;
  if (Status s = check_non_negative(t.ambiguity_tolerance, "tracker/ambiguity_tolerance",
                                    "tracker ambiguity tolerance");
      !s) {
    return s;
  }
  if (t.jump_frames < 1) return Status(ErrorCode::kOutOfRange, "tracker/jump_frames", "jump frames must be >= 1");
  if (!std::isfinite(t.project.u_tolerance)) {
    return Status(ErrorCode::kNotFinite, "tracker/project/u_tolerance", "projection tolerance is not finite");
  }
  if (!(t.project.u_tolerance > 0.0)) {
    return Status(ErrorCode::kOutOfRange, "tracker/project/u_tolerance", "projection tolerance must be > 0");
  }
  if (t.project.max_iterations < 1) {
    return Status(ErrorCode::kOutOfRange, "tracker/project/max_iterations", "projection iterations must be >= 1");
  }
  return Status();
}

AutoDolly::AutoDolly(const BakedPath& path, const AutoDollyOptions& options) noexcept
    : path_(&path),
      options_(options),
      tracker_(options.tracker),
      omega_(options.smoothing_time > 0.0 ? 2.0 / options.smoothing_time
                                          : std::numeric_limits<double>::infinity()) {}

Result<AutoDolly> make_auto_dolly(const BakedPath& path, const AutoDollyOptions& options) {
  if (path.segment_count() == 0) return Status(ErrorCode::kTooFewPoints, "path", "the path has no segments");
  if (Status s = validate_auto_dolly_options(options); !s) return s;
  return AutoDolly(path, options);
}

bool AutoDolly::track(const glm::dvec3& target) noexcept {
  if (!finite3(target)) return false;
  const TrackResult r = tracker_.update(*path_, target);
  const double length = path_->length();
  goal_ = length > 0.0 ? std::clamp(r.projection.distance, 0.0, length) : 0.0;
  ambiguous_ = r.ambiguous;
  jumped_ = r.jumped;
  has_goal_ = true;
  return true;
}

void AutoDolly::reset(const glm::dvec3& target) noexcept {
  tracker_.reset();
  velocity_ = 0.0;
  ambiguous_ = false;
  jumped_ = false;
  if (!track(target)) {
    has_goal_ = false;
    return;
  }
  position_ = goal_;
}

void AutoDolly::advance(double dt) noexcept {
  if (!(dt > 0.0) || !has_goal_) return;  // dt = 0, negative or NaN: no time passes
  const double length = path_->length();
  if (!(length > 0.0)) {
    position_ = 0.0;
    velocity_ = 0.0;
    return;
  }
  // How far to go (goal minus position), the short way round a loop.
  const double to_go =
      path_->closed() ? wrap_error(goal_ - wrap_distance(position_, length), length) : goal_ - position_;
  double move = 0.0;
  double velocity = 0.0;
  const double wt = omega_ * dt;
  if (std::isinf(omega_)) {  // no smoothing: snap; the velocity is the step's average
    move = to_go;
    velocity = std::isinf(dt) ? 0.0 : to_go / dt;
  } else if (!(wt <= kSettledRate)) {  // settled within the step (also dt = +inf)
    move = to_go;
    velocity = 0.0;
  } else {
    // Exact critically damped solution for the goal held over the step, in e = x - goal.
    const double e0 = -to_go;
    const double v0 = velocity_;
    const double c = v0 + omega_ * e0;
    const double decay = std::exp(-wt);
    const double e1 = (e0 + c * dt) * decay;
    velocity = (v0 - omega_ * c * dt) * decay;
    move = e1 - e0;
  }
  // The speed cap: clamping keeps |v| <= omega |x - goal| with v toward the goal, so no overshoot.
  const double cap = options_.max_speed * dt;  // +inf when uncapped
  if (std::fabs(move) > cap) move = std::copysign(cap, move);
  velocity = std::clamp(velocity, -options_.max_speed, options_.max_speed);
  position_ += move;
  velocity_ = velocity;
  if (!path_->closed()) {  // an open rail ends: stop there
    if (position_ <= 0.0) {
      position_ = 0.0;
      velocity_ = std::max(velocity_, 0.0);
    } else if (position_ >= length) {
      position_ = length;
      velocity_ = std::min(velocity_, 0.0);
    }
  }
}

double AutoDolly::update(const glm::dvec3& target, double dt) noexcept {
  if (!has_goal_) {
    reset(target);
    return distance();
  }
  track(target);  // a non-finite target keeps the last goal
  advance(dt);
  return distance();
}

double AutoDolly::distance() const noexcept {
  const double length = path_->length();
  if (!(length > 0.0)) return 0.0;
  return path_->closed() ? wrap_distance(position_, length) : position_;
}

// ---------------------------------------------------------------------------------------------
// FollowTrack

double FollowTrack::sample_time(std::size_t k) const noexcept {
  PATHRAIL_ASSERT(k < times_.size(), "FollowTrack sample index out of range");
  return times_[std::min(k, times_.size() - 1)];
}
double FollowTrack::sample_distance(std::size_t k) const noexcept {
  PATHRAIL_ASSERT(k < distances_.size(), "FollowTrack sample index out of range");
  return distances_[std::min(k, distances_.size() - 1)];
}
double FollowTrack::sample_velocity(std::size_t k) const noexcept {
  PATHRAIL_ASSERT(k < velocities_.size(), "FollowTrack sample index out of range");
  return velocities_[std::min(k, velocities_.size() - 1)];
}

std::size_t FollowTrack::interval(double t) const noexcept {
  // Uniform samples but the last interval, which may be shorter: guess, then correct by one.
  const std::size_t last = times_.size() - 2;
  const double guess = std::floor((t - start_) * rate_hz_);
  std::size_t k = guess <= 0.0 ? 0 : guess >= static_cast<double>(last) ? last : static_cast<std::size_t>(guess);
  while (k > 0 && t < times_[k]) --k;
  while (k < last && t >= times_[k + 1]) ++k;
  return k;
}

double FollowTrack::distance(double t) const noexcept {
  if (times_.size() < 2 || std::isnan(t) || t <= times_.front()) return distances_.front();
  if (t >= times_.back()) return distances_.back();
  const std::size_t k = interval(t);
  const double h = times_[k + 1] - times_[k];
  const double s = (t - times_[k]) / h;
  if (linear_) return distances_[k] + (distances_[k + 1] - distances_[k]) * s;
  // Cubic Hermite written as x0 + (x1 - x0) h01 + h (v0 h10 + v1 h11), since h00 + h01 = 1: exact
  // at s = 0.
  const double s2 = s * s, s3 = s2 * s;
  const double h10 = s3 - 2.0 * s2 + s;
  const double h01 = -2.0 * s3 + 3.0 * s2;
  const double h11 = s3 - s2;
  return distances_[k] + (distances_[k + 1] - distances_[k]) * h01 + h * (velocities_[k] * h10 + velocities_[k + 1] * h11);
}

double FollowTrack::path_distance(double t) const noexcept {
  const double d = distance(t);
  return closed_ && length_ > 0.0 ? wrap_distance(d, length_) : d;
}

double FollowTrack::speed(double t) const noexcept {
  if (std::isnan(t) || t < times_.front() || t > times_.back()) return 0.0;
  if (times_.size() < 2) return velocities_.front();
  if (t == times_.back()) return velocities_.back();
  const std::size_t k = interval(t);
  if (t == times_[k]) return velocities_[k];
  const double h = times_[k + 1] - times_[k];
  if (linear_) return (distances_[k + 1] - distances_[k]) / h;
  const double s = (t - times_[k]) / h;
  const double d10 = (3.0 * s - 4.0) * s + 1.0;
  const double d01 = 6.0 * s * (1.0 - s);
  const double d11 = (3.0 * s - 2.0) * s;
  return (distances_[k + 1] - distances_[k]) * d01 / h + velocities_[k] * d10 + velocities_[k + 1] * d11;
}

Result<FollowTrack> bake_follow_track(const BakedPath& path, const std::function<glm::dvec3(double)>& target,
                                      double start, double duration, double rate_hz,
                                      const AutoDollyOptions& options) {
  if (!std::isfinite(start)) return Status(ErrorCode::kNotFinite, "start", "start time is not finite");
  if (Status s = check_non_negative(duration, "duration", "duration (s)"); !s) return s;
  if (!std::isfinite(rate_hz)) return Status(ErrorCode::kNotFinite, "rate_hz", "rate is not finite");
  if (!(rate_hz > 0.0)) return Status(ErrorCode::kOutOfRange, "rate_hz", "rate must be > 0");
  if (!target) return Status(ErrorCode::kMissingField, "target", "no target function");
  const double steps_real = duration * rate_hz;
  if (!(steps_real <= static_cast<double>(kMaxFollowTrackSamples - 2))) {
    return Status(ErrorCode::kLimitExceeded, "rate_hz",
                  "rate_hz * duration = " + std::to_string(steps_real) + " steps; at most " +
                      std::to_string(kMaxFollowTrackSamples - 2) + " allowed");
  }
  Result<AutoDolly> made = make_auto_dolly(path, options);
  if (!made) return made.status();
  AutoDolly& dolly = made.value();

  // Whole steps, and whether a shorter last one is needed (a remainder within 1e-9 of a step is
  // rounding, not a step).
  const double whole = std::floor(steps_real);
  const double remainder = steps_real - whole;
  std::size_t steps = static_cast<std::size_t>(whole);
  bool partial = false;
  if (remainder >= 1.0 - 1e-9) {
    ++steps;
  } else if (remainder > 1e-9) {
    partial = true;
  }

  FollowTrack track;
  track.start_ = start;
  track.rate_hz_ = rate_hz;
  track.length_ = path.length();
  track.closed_ = path.closed();
  track.linear_ = options.smoothing_time == 0.0;
  const std::size_t count = steps + 1 + (partial ? 1 : 0);
  track.times_.clear();
  track.distances_.clear();
  track.velocities_.clear();
  track.times_.reserve(count);
  track.distances_.reserve(count);
  track.velocities_.reserve(count);

  auto target_at = [&](double t, glm::dvec3* out) -> Status {
    *out = target(t);
    if (finite3(*out)) return Status();
    char when[64];
    std::snprintf(when, sizeof when, "%.17g", t);
    return Status(ErrorCode::kNotFinite, "target", std::string("target(") + when + ") is not finite");
  };
  glm::dvec3 p{0.0};
  if (Status s = target_at(start, &p); !s) return s;
  dolly.reset(p);
  auto record = [&](double t) {
    if (!track.times_.empty() && !(t > track.times_.back())) return false;  // start too large for the rate
    track.times_.push_back(t);
    track.distances_.push_back(dolly.unwrapped_distance());
    track.velocities_.push_back(dolly.velocity());
    return true;
  };
  const Status coarse(ErrorCode::kOutOfRange, "start",
                      "start time too large in magnitude for rate_hz: sample times do not increase");
  record(start);
  const double dt = 1.0 / rate_hz;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double t = start + static_cast<double>(k) / rate_hz;
    if (Status s = target_at(t, &p); !s) return s;
    dolly.update(p, dt);
    if (!record(t)) return coarse;
  }
  if (partial) {
    const double t = start + duration;
    if (Status s = target_at(t, &p); !s) return s;
    dolly.update(p, duration - static_cast<double>(steps) / rate_hz);
    if (!record(t)) return coarse;
  }
  track.duration_ = track.times_.back() - start;
  return track;
}

}  // namespace pathrail
