// Helpers of the degenerate-geometry tests : the special query values, finiteness and
// range checks of everything a baked path answers, and rails in every orientation mode on a path.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/path_builder.hpp"
#include "test_helpers.hpp"

/// CHECK that reaches doctest only when it fails: the degenerate tests make millions of checks,
/// and doctest's per-assertion bookkeeping would dominate their run time.
#define HARDENING_CHECK(cond)  \
  do {                         \
    if (!(cond)) CHECK(cond);  \
  } while (false)

namespace hardening {

inline bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool finite_quat(const glm::dquat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
inline double quat_norm(const glm::dquat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }

/// Query values around a span [lo, hi]: the ends, the ends' neighbours inside and outside, the
/// smallest denormal, -0.0, huge values and (when `with_nonfinite`) NaN and the infinities.
inline std::vector<double> special_values(double lo, double hi, bool with_nonfinite = true) {
  const double inf = std::numeric_limits<double>::infinity();
  const double den = std::numeric_limits<double>::denorm_min();
  std::vector<double> v = {lo,
                           hi,
                           0.0,
                           -0.0,
                           den,
                           -den,
                           std::numeric_limits<double>::min(),
                           std::nextafter(lo, -inf),
                           std::nextafter(lo, inf),
                           std::nextafter(hi, inf),
                           std::nextafter(hi, 0.0),
                           std::nextafter(hi, -inf),
                           lo + den,
                           hi - den,
                           0.5 * (lo + hi),
                           1e300,
                           -1e300,
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           1e17,
                           -1e17};
  if (with_nonfinite) {
    v.push_back(std::numeric_limits<double>::quiet_NaN());
    v.push_back(inf);
    v.push_back(-inf);
  }
  return v;
}

inline pathrail::BakedPath bake_ok(const pathrail::RawPath& raw) {
  pathrail::Result<pathrail::BakedPath> built = pathrail::build_path(raw);
  INFO(std::string(pathrail::path_kind_name(raw.kind)), raw.closed ? " closed: " : " open: ", built.status().to_string());
  REQUIRE(built.ok());
  return std::move(built).value();
}

/// The axis-aligned box of a path's control points (a cubic Bézier lies in their convex hull),
/// grown by `slack` on every side.
struct Box {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
  bool contains(const glm::dvec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};
inline Box control_box(const pathrail::BakedPath& path, double slack) {
  Box b;
  auto add = [&](const glm::dvec3& p) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  };
  for (const pathrail::BezierSegment& s : path.segments())
    for (const glm::dvec3& p : s.p) add(p);
  add(path.start_point());
  add(path.end_point());
  b.lo -= glm::dvec3(slack);
  b.hi += glm::dvec3(slack);
  return b;
}

/// Every path query at every special parameter, time and distance: no NaN, locations in range,
/// distances in [0, length], positions inside the control box (grown by `slack`).
inline void check_path_queries(const pathrail::BakedPath& path, double slack) {
  using namespace pathrail;
  const Box box = control_box(path, slack);
  const std::size_t n = path.segment_count();
  const double L = path.length();
  REQUIRE(std::isfinite(L));
  REQUIRE(L >= 0.0);
  auto check_location = [&](const SegmentLocation& at) {
    if (n > 0) HARDENING_CHECK(at.segment < n);
    HARDENING_CHECK(at.u >= 0.0);
    HARDENING_CHECK(at.u <= 1.0);
    const glm::dvec3 p = path.position(at);
    HARDENING_CHECK(finite3(p));
    HARDENING_CHECK(box.contains(p));
    const SegmentDerivatives d = path.derivatives(at);
    HARDENING_CHECK(finite3(d.d1));
    HARDENING_CHECK(finite3(d.d2));
    HARDENING_CHECK(finite3(d.d3));
    const glm::dvec3 t = path.unit_tangent(at);
    HARDENING_CHECK(finite3(t));
    const double tl = glm::length(t);
    HARDENING_CHECK((tl == 0.0 || std::fabs(tl - 1.0) <= 1e-12));
    const double s = path.distance_of(at);
    HARDENING_CHECK(std::isfinite(s));
    HARDENING_CHECK(s >= 0.0);
    HARDENING_CHECK(s <= L * (1.0 + 1e-12));
    HARDENING_CHECK(std::isfinite(path.param_of(at)));
    HARDENING_CHECK(std::isfinite(path.time_of(at)));
  };
  auto check_point = [&](const PathPoint& p) {
    HARDENING_CHECK(finite3(p.position));
    HARDENING_CHECK(box.contains(p.position));
    HARDENING_CHECK(finite3(p.d1));
    HARDENING_CHECK(finite3(p.d2));
    HARDENING_CHECK(finite3(p.d3));
  };
  for (double x : special_values(0.0, static_cast<double>(n))) {
    CAPTURE(x);
    check_location(path.locate_param(x));
    check_point(path.evaluate_param(x));
  }
  for (double x : special_values(path.start_time(), path.end_time())) {
    CAPTURE(x);
    check_location(path.locate_time(x));
    check_point(path.evaluate_time(x));
  }
  DistanceCursor cursor;
  for (double x : special_values(0.0, L)) {
    CAPTURE(x);
    check_location(path.locate_distance(x));
    check_location(path.locate_distance(x, &cursor));
    check_location(path.locate_distance_exact(x));
    check_location(path.locate_ratio(x));
    const PathPoint p = path.evaluate_distance(x);
    check_point(p);
    const double tl = glm::length(p.d1);
    HARDENING_CHECK((tl == 0.0 || std::fabs(tl - 1.0) <= 1e-12));
  }
}

/// Rails in every orientation mode (rmf, tangent, look-at a point, look-at the path's own start
/// point, keys slerp and cubic) on `path`, with roll, scale and camera keys, timed by `timing`
/// (kKeys is used for step paths whatever is asked), up = `up`.
inline std::vector<pathrail::RawRail> rails_every_mode(const pathrail::RawPath& path, const pathrail::BakedPath& baked,
                                                       pathrail::TimingMode timing, glm::dvec3 up) {
  using namespace pathrail;
  const double L = baked.length();
  std::vector<RawRail> rails;
  auto make = [&](const char* name, OrientationMode mode) {
    RawRail r;
    r.name = name;
    r.path = path.name;
    r.orientation.mode = mode;
    r.orientation.up = up;
    r.wrap = WrapMode::kLoop;
    r.timing.mode = path.kind == PathKind::kStep ? TimingMode::kKeys : timing;
    r.timing.speed = 1.5;
    r.timing.duration = 3.0;
    r.timing.distance_keys = {{0.0, 0.0}, {2.0, L}};
    r.roll = {{0.0, 0.1}};
    if (L > 0.0) r.roll.push_back({L, 0.4});
    r.scale = {{0.0, {1, 2, 3}}};
    r.has_camera = true;
    r.camera.yfov_keys = {{0.0, 0.9}};
    return r;
  };
  rails.push_back(make("rmf", OrientationMode::kRmf));
  rails.push_back(make("tangent", OrientationMode::kTangent));
  rails.push_back(make("look-at", OrientationMode::kLookAt));
  rails.back().orientation.has_target = true;
  rails.back().orientation.target = path.points.front() + glm::dvec3(0, 3, 1);
  rails.push_back(make("look-at-own-point", OrientationMode::kLookAt));
  rails.back().orientation.has_target = true;
  rails.back().orientation.target = path.points.front();
  rails.back().wrap = WrapMode::kPingPong;
  RawRail keys = make("keys", OrientationMode::kKeys);
  for (std::size_t i = 0; i < baked.knots().size(); ++i)
    keys.orientation.rotations.push_back(glm::angleAxis(0.3 * static_cast<double>(i), glm::dvec3(0, 1, 0)));
  if (path.closed) keys.orientation.rotations.back() = keys.orientation.rotations.front();
  rails.push_back(keys);
  keys.name = "keys-cubic";
  keys.orientation.interpolation = RotationInterpolation::kCubic;
  keys.wrap = WrapMode::kClamp;
  rails.push_back(keys);
  return rails;
}

/// A sample with nothing NaN or infinite, a unit rotation, scale and camera values as keyed.
inline void check_sample(const pathrail::RailSample& s) {
  HARDENING_CHECK(std::isfinite(s.distance));
  HARDENING_CHECK(finite3(s.transform.position));
  HARDENING_CHECK(finite_quat(s.transform.rotation));
  HARDENING_CHECK(std::fabs(quat_norm(s.transform.rotation) - 1.0) <= 1e-12);
  HARDENING_CHECK(finite3(s.transform.scale));
  HARDENING_CHECK(std::isfinite(s.yfov));
  HARDENING_CHECK(finite3(s.velocity));
  HARDENING_CHECK(finite3(s.angular_velocity));
}

}  // namespace hardening
