// Orientation modes of rails (the rail file format): rotation-minimizing frames on named cases
// against an RK4 reference, tangent, look-at (fixed and target rail) and rotation keys.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "rail_helpers.hpp"
#include "random_paths.hpp"

using namespace pathrail;
using namespace rails_test;

namespace {

// Checks the RMF contract of a speed-1 rail at `count` dense samples: forward along the tangent
// (finite difference of positions), unit and orthonormal, no flips, and the angular velocity about
// the tangent equal to `twist_rate` (radians per unit distance). Returns the worst twist-rate error.
double check_rmf_rail(const BakedRail& rail, int count, double twist_rate, ForwardAxis axis = ForwardAxis::kNegZ) {
  const double L = rail.path().length();
  const double h = 1e-5;
  glm::dvec3 previous_up(0.0);
  double worst_rate = 0.0, worst_tangent = 0.0, worst_ortho = 0.0, worst_dot = 1.0;
  for (int k = 0; k <= count; ++k) {
    const double d = L * k / count;
    const RailSample s = rail.sample(d, SampleFields::kVelocities);
    REQUIRE(sample_finite(s));
    worst_ortho = std::fmax(worst_ortho, orthonormality_error(s.transform.rotation));
    const glm::dvec3 forward = world_forward(s, axis), up = world_up(s, axis);
    if (d > 2 * h && d < L - 2 * h) {
      worst_tangent = std::fmax(worst_tangent, len3(forward - fd_tangent(rail, d)));
      // The frame's angular velocity per unit distance, projected on the tangent.
      const glm::dquat a = rail.sample(d - h, SampleFields::kVelocities).transform.rotation, b = rail.sample(d + h, SampleFields::kVelocities).transform.rotation;
      const glm::dvec3 w = angular_velocity(a, b, 2 * h);
      worst_rate = std::fmax(worst_rate, std::fabs(dot3(w, forward) - twist_rate));
    }
    if (k > 0) worst_dot = std::fmin(worst_dot, dot3(up, previous_up));
    previous_up = up;
  }
  INFO("worst |forward - tangent| ", worst_tangent, ", orthonormality ", worst_ortho, ", twist-rate error ", worst_rate,
       ", min consecutive up dot ", worst_dot);
  CHECK(worst_tangent <= 1e-5);  // the central difference's error where the curvature jumps (C1 joins)
  CHECK(worst_ortho <= 1e-12);
  CHECK(worst_dot > 0.9);
  CHECK(worst_rate <= 1e-5);
  return worst_rate;
}

// The implementation's normal vs the RK4 reference at 8 points per segment; returns the worst angle.
double rmf_reference_error(const BakedPath& path, const glm::dvec3& up, double twist = 0.0) {
  const RotationMinimizingFrames rmf(path, up);
  const SegmentDerivatives d0 = path.derivatives({0, 0.0});
  const glm::dvec3 t0 = unit3(d0.d1);
  const glm::dvec3 n0 = unit3(up - dot3(up, t0) * t0);
  const int per = 8;
  const std::vector<glm::dvec3> ref = reference_rmf(path, n0, per);
  double worst = 0.0;
  const double L = path.length();
  for (std::size_t seg = 0; seg < path.segment_count(); ++seg) {
    for (int k = 0; k <= per; ++k) {
      const SegmentLocation at{seg, static_cast<double>(k) / per};
      const double dist = path.distance_of(at);
      const glm::dvec3 t = unit3(path.derivatives(at).d1);
      const glm::dvec3 expected = rodrigues(ref[seg * (per + 1) + k], t, twist * dist / L);
      const glm::dvec3 got = rmf.normal_at(path, at, dist);
      worst = std::fmax(worst, std::acos(std::fmin(1.0, dot3(got, expected))));
    }
  }
  return worst;
}

}  // namespace

TEST_SUITE("RailOrientation") {
  TEST_CASE("rmf on a helix: tangent, orthonormal, no twist, matches the RK4 reference, every forward axis") {
    const RawPath raw = helix_path();
    const BakedPath path = bake(raw);
    const double err = rmf_reference_error(path, {0, 1, 0});
    MESSAGE("helix: worst RMF normal angle vs RK4 reference ", err);
    CHECK(err <= 1e-6);
    for (ForwardAxis axis : kAllAxes) {
      INFO("forward ", std::string(forward_axis_name(axis)));
      const BakedRail rail = make_rail(speed_rail(OrientationMode::kRmf, axis), raw);
      const double rate = check_rmf_rail(rail, 400, 0.0, axis);
      if (axis == ForwardAxis::kNegZ) MESSAGE("helix: worst |angular velocity . tangent| per unit distance ", rate);
      // Up seeding: the start's local up is `up` made perpendicular to the start tangent.
      const RailSample s0 = rail.sample(0.0, SampleFields::kVelocities);
      const glm::dvec3 t0 = unit3(path.derivatives({0, 0.0}).d1);
      const glm::dvec3 n0 = unit3(glm::dvec3(0, 1, 0) - t0.y * t0);
      CHECK_VEC3_NEAR(world_forward(s0, axis), t0, 1e-14);
      CHECK_VEC3_NEAR(world_up(s0, axis), n0, 1e-14);
    }
    // Every axis gives the same world frame: forward along the tangent, up the same normal.
    const BakedRail a = make_rail(speed_rail(OrientationMode::kRmf, ForwardAxis::kNegZ), raw);
    const BakedRail b = make_rail(speed_rail(OrientationMode::kRmf, ForwardAxis::kPosY), raw);
    for (double d = 0.0; d < path.length(); d += 0.77) {
      CHECK_VEC3_NEAR(world_up(a.sample(d, SampleFields::kVelocities), ForwardAxis::kNegZ), world_up(b.sample(d, SampleFields::kVelocities), ForwardAxis::kPosY), 1e-12);
    }
  }

  TEST_CASE("rmf on a vertical loop: stays in the plane through the vertical tangents, closes") {
    const RawPath raw = vertical_loop_path();
    const BakedPath path = bake(raw);
    const BakedRail rail = make_rail(speed_rail(), raw);
    const RotationMinimizingFrames rmf(path, {0, 1, 0});
    MESSAGE("vertical loop: closing twist ", rmf.closing_twist());
    CHECK(std::fabs(rmf.closing_twist()) <= 1e-9);  // a planar loop has no holonomy
    check_rmf_rail(rail, 800, 0.0);
    const double L = path.length();
    for (int k = 0; k <= 1000; ++k) {
      const RailSample s = rail.sample(L * k / 1000, SampleFields::kVelocities);
      const glm::dvec3 forward = world_forward(s, ForwardAxis::kNegZ), up = world_up(s, ForwardAxis::kNegZ);
      // The local up stays in the loop's plane, turned +90 degrees from the tangent (towards the centre).
      CHECK_VEC3_NEAR(up, cross3({0, 0, 1}, forward), 1e-9);
    }
    // Loop closes: the frame just before L equals the frame at 0 and at L.
    CHECK(quat_distance(rail.sample(L - 1e-7, SampleFields::kVelocities).transform.rotation, rail.sample(0.0, SampleFields::kVelocities).transform.rotation) <= 1e-6);
    CHECK(quat_distance(rail.sample(L, SampleFields::kVelocities).transform.rotation, rail.sample(0.0, SampleFields::kVelocities).transform.rotation) <= 1e-12);
  }

  TEST_CASE("rmf on a twisted closed loop: the twist is spread by distance and the loop closes") {
    const RawPath raw = twisted_loop_path();
    const BakedPath path = bake(raw);
    const RotationMinimizingFrames rmf(path, {0, 1, 0});
    const double L = path.length();
    // The reference holonomy: transport the start normal round the loop by RK4.
    const SegmentDerivatives d0 = path.derivatives({0, 0.0});
    const glm::dvec3 t0 = unit3(d0.d1);
    const glm::dvec3 n0 = unit3(glm::dvec3(0, 1, 0) - t0.y * t0);
    const std::vector<glm::dvec3> ref = reference_rmf(path, n0, 8);
    const double reference_twist = signed_angle(ref.back(), n0, t0);
    MESSAGE("twisted loop: closing twist ", rmf.closing_twist(), " (RK4 reference ", reference_twist, ")");
    CHECK(std::fabs(reference_twist) > 0.05);  // the case is meaningful
    CHECK(std::fabs(rmf.closing_twist() - reference_twist) <= 1e-6);
    const double err = rmf_reference_error(path, {0, 1, 0}, rmf.closing_twist());
    MESSAGE("twisted loop: worst normal angle vs RK4 reference with the twist spread ", err);
    CHECK(err <= 1e-6);
    const BakedRail rail = make_rail(speed_rail(), raw);
    const double rate = check_rmf_rail(rail, 800, rmf.closing_twist() / L);
    MESSAGE("twisted loop: worst twist-rate error ", rate, " (expected rate ", rmf.closing_twist() / L, " rad per unit)");
    // Loop closes, including at exactly L (clamp end on a closed path) and just before it.
    const glm::dquat start = rail.sample(0.0, SampleFields::kVelocities).transform.rotation;
    CHECK(quat_distance(rail.sample(L, SampleFields::kVelocities).transform.rotation, start) <= 1e-12);
    CHECK(quat_distance(rail.sample(L - 1e-7, SampleFields::kVelocities).transform.rotation, start) <= 1e-6);
    // A loop rail wraps into the same frames.
    RawRail looped = speed_rail();
    looped.wrap = WrapMode::kLoop;
    const BakedRail loop = make_rail(looped, raw);
    CHECK(quat_distance(loop.sample(L + 1.25, SampleFields::kVelocities).transform.rotation, rail.sample(1.25, SampleFields::kVelocities).transform.rotation) <= 1e-9);
  }

  TEST_CASE("rmf on a straight line is constant, also vertical and through a vertical corner") {
    {
      const RawPath raw = linear_path({{1, 2, 3}, {4, 2, -1}});
      const BakedRail rail = make_rail(speed_rail(OrientationMode::kRmf, ForwardAxis::kNegZ, {0.2, 1, 0.1}), raw);
      const glm::dvec3 t = unit3({3, 0, -4});
      const glm::dvec3 up = glm::dvec3(0.2, 1, 0.1);
      const glm::dvec3 n = unit3(up - dot3(up, t) * t);
      for (double d = 0.0; d <= 5.0; d += 0.25) {
        const RailSample s = rail.sample(d, SampleFields::kVelocities);
        CHECK_VEC3_NEAR(world_forward(s, ForwardAxis::kNegZ), t, 1e-14);
        CHECK_VEC3_NEAR(world_up(s, ForwardAxis::kNegZ), n, 1e-14);
      }
    }
    {
      // Vertical: the tangent is parallel to up, so the start normal falls back (documented: +Z
      // made perpendicular); no NaN, still a frame along the tangent.
      const RawPath raw = linear_path({{0, 0, 0}, {0, 10, 0}});
      const BakedRail rail = make_rail(speed_rail(), raw);
      for (double d = 0.0; d <= 10.0; d += 0.5) {
        const RailSample s = rail.sample(d, SampleFields::kVelocities);
        REQUIRE(sample_finite(s));
        CHECK_VEC3_NEAR(world_forward(s, ForwardAxis::kNegZ), glm::dvec3(0, 1, 0), 1e-14);
        CHECK_VEC3_NEAR(world_up(s, ForwardAxis::kNegZ), glm::dvec3(0, 0, 1), 1e-14);
      }
    }
    {
      // A polyline along -z that turns 45 degrees upwards: at the corner the frame turns by the
      // minimal rotation (about +x), so the up, which lies in the plane of the turn, tilts back
      // (towards +z) and is not flipped.
      const RawPath raw = linear_path({{0, 0, 0}, {0, 0, -5}, {0, 5, -10}});
      const BakedRail rail = make_rail(speed_rail(), raw);
      const double c = std::sqrt(0.5);
      const RailSample before = rail.sample(2.0, SampleFields::kVelocities), after = rail.sample(5.0 + 3.0, SampleFields::kVelocities);
      CHECK_VEC3_NEAR(world_up(before, ForwardAxis::kNegZ), glm::dvec3(0, 1, 0), 1e-12);
      CHECK_VEC3_NEAR(world_forward(after, ForwardAxis::kNegZ), glm::dvec3(0, c, -c), 1e-12);
      CHECK_VEC3_NEAR(world_up(after, ForwardAxis::kNegZ), glm::dvec3(0, c, c), 1e-12);
      // Straight up after a corner: the up then points backwards (+z).
      const RawPath raw2 = linear_path({{0, 0, 0}, {0, 0, -5}, {0, 5, -5}});
      const BakedRail rail2 = make_rail(speed_rail(), raw2);
      CHECK_VEC3_NEAR(world_up(rail2.sample(7.0, SampleFields::kVelocities), ForwardAxis::kNegZ), glm::dvec3(0, 0, 1), 1e-12);
    }
  }

  TEST_CASE("rmf through a reversal: the path goes back along its line, the normal is kept") {
    // One Bézier segment with collinear control points at 0, 3, 1, -2 along e: it runs out along e
    // and back through a cusp at u = (30 - sqrt(468)) / 24 ~ 0.3486, between two frame samples
    // (5/16, 6/16). Tangents before and after are exactly opposite, so the minimal rotation is
    // undefined; the documented choice keeps the normal (half a turn about it). Before the fix the
    // roll just past the cusp came from rounding noise and jumped from one query to the next (the
    // tests/regress/export_roundtrip input).
    const glm::dvec3 e = unit3({3, 1, -2}), o(1, 2, 3);
    const RawPath raw = bezier_path({o, o + 3.0 * e, o + 1.0 * e, o - 2.0 * e});
    const BakedRail rail = make_rail(speed_rail(OrientationMode::kRmf, ForwardAxis::kNegZ, {0, 1, 0}), raw);
    const double u_cusp = (30.0 - std::sqrt(468.0)) / 24.0;
    const double f = 9 * u_cusp * (1 - u_cusp) * (1 - u_cusp) + 3 * u_cusp * u_cusp * (1 - u_cusp) - 2 * u_cusp * u_cusp * u_cusp;
    REQUIRE(rail.path().length() == doctest::Approx(2.0 * f + 2.0).epsilon(1e-9));
    const RailSample before = rail.sample(0.5 * f, SampleFields::kVelocities);
    const glm::dvec3 up_before = world_up(before, ForwardAxis::kNegZ);
    CHECK_VEC3_NEAR(world_forward(before, ForwardAxis::kNegZ), e, 1e-12);
    CHECK(std::fabs(dot3(up_before, e)) < 1e-12);
    // Many queries just past the cusp (inside the frame interval that holds it) and further on.
    int checked = 0;
    for (double d = f + 1e-9; d < 2.0 * f + 2.0; d += (d < f + 0.1 ? 7.3e-4 : 0.05)) {
      const RailSample s = rail.sample(d, SampleFields::kVelocities);
      REQUIRE(sample_finite(s));
      CHECK_VEC3_NEAR(world_forward(s, ForwardAxis::kNegZ), -e, 1e-9);
      CHECK_VEC3_NEAR(world_up(s, ForwardAxis::kNegZ), up_before, 1e-9);
      ++checked;
    }
    CHECK(checked > 100);
  }

  TEST_CASE("rmf on a closed square in a vertical plane: corners turn minimally, no twist") {
    const RawPath raw = linear_path({{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}, true);
    const BakedPath path = bake(raw);
    const RotationMinimizingFrames rmf(path, {0, 1, 0});
    CHECK(std::fabs(rmf.closing_twist()) <= 1e-12);
    for (OrientationMode mode : {OrientationMode::kRmf}) {
      RawRail r = speed_rail(mode);
      const BakedRail rail = make_rail(r, raw);
      for (double d = 0.0; d <= 16.0; d += 0.5) {
        const RailSample s = rail.sample(d, SampleFields::kVelocities);
        // The up stays in the square's plane, +90 degrees from the tangent (towards the inside).
        CHECK_VEC3_NEAR(world_up(s, ForwardAxis::kNegZ), cross3({0, 0, 1}, world_forward(s, ForwardAxis::kNegZ)), 1e-12);
      }
      CHECK(quat_distance(rail.sample(16.0, SampleFields::kVelocities).transform.rotation, rail.sample(0.0, SampleFields::kVelocities).transform.rotation) <= 1e-12);
    }
    // Keys timing on the closed square, clamped: at T it is back at the start with distance L.
    RawRail keys;
    keys.name = "rail";
    keys.path = "path";
    const BakedRail rail = make_rail(keys, raw);
    const RailSample end = rail.sample(4.0, SampleFields::kVelocities);
    CHECK(end.distance == path.length());
    CHECK_VEC3_NEAR(end.transform.position, glm::dvec3(0.0), 1e-15);
    CHECK(quat_distance(end.transform.rotation, rail.sample(0.0, SampleFields::kVelocities).transform.rotation) <= 1e-12);
  }

  TEST_CASE("rmf on S-curves with an inflection: no flip") {
    {
      // In the horizontal plane with up normal to it: the local up stays exactly +y.
      const RawPath raw = bezier_path({{0, 0, 0}, {4, 0, -2}, {-4, 0, -4}, {0, 0, -6}});
      const BakedRail rail = make_rail(speed_rail(), raw);
      check_rmf_rail(rail, 400, 0.0);
      const double L = rail.path().length();
      for (int k = 0; k <= 200; ++k) CHECK_VEC3_NEAR(world_up(rail.sample(L * k / 200, SampleFields::kVelocities), ForwardAxis::kNegZ), glm::dvec3(0, 1, 0), 1e-12);
    }
    {
      // In a vertical plane with up in it: the local up stays in the plane, +90 degrees from the
      // tangent all the way (the Frenet normal would flip at the inflection).
      const RawPath raw = bezier_path({{0, 0, 0}, {3, 4, 0}, {6, -4, 0}, {9, 0, 0}});
      const BakedRail rail = make_rail(speed_rail(), raw);
      check_rmf_rail(rail, 400, 0.0);
      const double L = rail.path().length();
      for (int k = 0; k <= 200; ++k) {
        const RailSample s = rail.sample(L * k / 200, SampleFields::kVelocities);
        CHECK_VEC3_NEAR(world_up(s, ForwardAxis::kNegZ), cross3({0, 0, 1}, world_forward(s, ForwardAxis::kNegZ)), 1e-9);
      }
    }
  }

  TEST_CASE("tangent mode keeps the local up closest to up, with the documented fallback") {
    const glm::dvec3 up = glm::dvec3(0.3, 1.0, 0.2);
    for (ForwardAxis axis : {ForwardAxis::kNegZ, ForwardAxis::kPosZ, ForwardAxis::kPosY}) {
      const BakedRail rail = make_rail(speed_rail(OrientationMode::kTangent, axis, up), helix_path());
      const double L = rail.path().length();
      for (int k = 1; k < 300; ++k) {
        const double d = L * k / 300;
        const RailSample s = rail.sample(d, SampleFields::kVelocities);
        const glm::dvec3 t = fd_tangent(rail, d);
        CHECK(orthonormality_error(s.transform.rotation) <= 1e-12);
        CHECK_VEC3_NEAR(world_forward(s, axis), t, 1e-7);
        CHECK_VEC3_NEAR(world_up(s, axis), unit3(up - dot3(up, t) * t), 1e-7);
      }
    }
    // Vertical tangent: falls back to the rotation-minimizing frame's up (README), no NaN.
    const RawPath vertical = linear_path({{0, 0, 0}, {0, 4, 0}, {3, 8, 0}});
    const BakedRail tangent = make_rail(speed_rail(OrientationMode::kTangent), vertical);
    const BakedRail rmf = make_rail(speed_rail(OrientationMode::kRmf), vertical);
    for (double d = 0.0; d < 4.0; d += 0.5) {  // the vertical first segment (d = 4 starts the next)
      const RailSample s = tangent.sample(d, SampleFields::kVelocities);
      REQUIRE(sample_finite(s));
      CHECK_VEC3_NEAR(world_forward(s, ForwardAxis::kNegZ), glm::dvec3(0, 1, 0), 1e-14);
      CHECK(quat_distance(s.transform.rotation, rmf.sample(d, SampleFields::kVelocities).transform.rotation) <= 1e-14);
    }
    // On the vertical loop, every sample is finite and along the tangent (it passes through +-up).
    const BakedRail loop = make_rail(speed_rail(OrientationMode::kTangent), vertical_loop_path());
    for (int k = 0; k <= 1000; ++k) {
      const RailSample s = loop.sample(loop.path().length() * k / 1000, SampleFields::kVelocities);
      REQUIRE(sample_finite(s));
      CHECK(orthonormality_error(s.transform.rotation) <= 1e-12);
    }
  }

  TEST_CASE("look-at a fixed target points the forward axis at it") {
    const glm::dvec3 target(2.0, 7.0, -3.0);
    for (ForwardAxis axis : kAllAxes) {
      RawRail r = speed_rail(OrientationMode::kLookAt, axis);
      r.orientation.has_target = true;
      r.orientation.target = target;
      const BakedRail rail = make_rail(r, helix_path());
      const double L = rail.path().length();
      for (int k = 0; k <= 100; ++k) {
        const RailSample s = rail.sample(L * k / 100, SampleFields::kVelocities);
        const glm::dvec3 aim = unit3(target - s.transform.position);
        CHECK_VEC3_NEAR(world_forward(s, axis), aim, 1e-13);
        const glm::dvec3 up(0, 1, 0);
        CHECK_VEC3_NEAR(world_up(s, axis), unit3(up - dot3(up, aim) * aim), 1e-13);
      }
    }
    // A target on the path: where the rail stands on it, it looks along its tangent (no NaN).
    RawRail r = speed_rail(OrientationMode::kLookAt);
    r.orientation.has_target = true;
    r.orientation.target = {3, 0, -4};
    const BakedRail rail = make_rail(r, linear_path({{0, 0, 0}, {6, 0, -8}}));
    const RailSample on = rail.sample(5.0, SampleFields::kVelocities);
    REQUIRE(sample_finite(on));
    CHECK_VEC3_NEAR(world_forward(on, ForwardAxis::kNegZ), glm::dvec3(0.6, 0, -0.8), 1e-14);
    CHECK_VEC3_NEAR(world_forward(rail.sample(2.5, SampleFields::kVelocities), ForwardAxis::kNegZ), glm::dvec3(0.6, 0, -0.8), 1e-14);
    CHECK_VEC3_NEAR(world_forward(rail.sample(7.5, SampleFields::kVelocities), ForwardAxis::kNegZ), glm::dvec3(-0.6, 0, 0.8), 1e-14);
    // Looking straight up (aim parallel to up) falls back without NaN.
    r.orientation.target = {3, 10, -4};
    const BakedRail up_rail = make_rail(r, linear_path({{0, 0, 0}, {6, 0, -8}}));
    const RailSample s = up_rail.sample(5.0, SampleFields::kVelocities);
    REQUIRE(sample_finite(s));
    CHECK_VEC3_NEAR(world_forward(s, ForwardAxis::kNegZ), glm::dvec3(0, 1, 0), 1e-14);
    CHECK(orthonormality_error(s.transform.rotation) <= 1e-14);
  }

  TEST_CASE("look-at a target rail through RailSet points at its position at the same time") {
    std::vector<RawPath> paths(2);
    paths[0] = helix_path();
    paths[0].name = "track";
    paths[1] = linear_path({{-5, 2, 0}, {5, 2, -10}});
    paths[1].name = "line";
    std::vector<RawRail> rails(2);
    rails[0] = speed_rail(OrientationMode::kLookAt);
    rails[0].name = "camera";
    rails[0].path = "track";
    rails[0].orientation.target_rail = "subject";
    rails[1] = speed_rail();
    rails[1].name = "subject";
    rails[1].path = "line";
    rails[1].timing.speed = 0.5;
    rails[1].timing.start = 1.0;
    Result<RailSet> built = build_rail_set(paths, rails);
    REQUIRE(built.ok());
    const RailSet& set = built.value();
    REQUIRE(set.rails()[0].target_rail_index() == 1);
    const glm::dvec3 dir = unit3({10, 0, -10});
    const double line_length = std::sqrt(200.0);
    for (double t = -1.0; t <= 40.0; t += 0.37) {
      const RailSample s = set.sample(0, t, nullptr, SampleFields::kVelocities);
      // The subject's position, computed here: start + 0.5 (t - 1) along the line, clamped.
      const double d = std::fmin(std::fmax(0.5 * (t - 1.0), 0.0), line_length);
      const glm::dvec3 subject = glm::dvec3(-5, 2, 0) + d * dir;
      CHECK_VEC3_NEAR(world_forward(s, ForwardAxis::kNegZ), unit3(subject - s.transform.position), 1e-6);
    }
    // sample_all gives the same as sampling each rail.
    RailSample all[2];
    set.sample_all(3.3, all, 2, SampleFields::kVelocities);
    const RailSample one = set.sample(0, 3.3, nullptr, SampleFields::kVelocities), two = set.sample(1, 3.3, nullptr, SampleFields::kVelocities);
    CHECK(std::memcmp(&all[0], &one, sizeof(RailSample)) == 0);
    CHECK(std::memcmp(&all[1], &two, sizeof(RailSample)) == 0);
  }

  TEST_CASE("rotation keys: exact on knots, slerp in between, hemisphere kept") {
    RawPath raw = linear_path({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 1}, {4, 0, 1}});
    std::vector<glm::dquat> keys = {
        glm::dquat(1, 0, 0, 0),
        glm::angleAxis(0.8, unit3({1, 1, 0})),
        glm::angleAxis(2.0, glm::dvec3(0, 0, 1)) * glm::angleAxis(0.8, unit3({1, 1, 0})),
        glm::angleAxis(-1.2, glm::dvec3(1, 0, 0)),
        glm::angleAxis(2.9, unit3({0.2, -1, 0.5})),
    };
    keys[2] = -keys[2];  // given in the other hemisphere: must not spin the long way
    RawRail r;
    r.name = "rail";
    r.path = "path";
    r.orientation.mode = OrientationMode::kKeys;
    r.orientation.rotations = keys;
    const BakedRail rail = make_rail(r, raw);  // keys timing: time = global parameter
    for (int i = 0; i < 5; ++i) {
      const glm::dquat q = rail.sample(i, SampleFields::kVelocities).transform.rotation;
      CHECK(quat_distance(q, keys[i]) <= 2e-16);
    }
    for (int i = 0; i < 4; ++i) {
      for (double u : {0.25, 0.5, 0.75, 0.999}) {
        CAPTURE(i);
        CAPTURE(u);
        const glm::dquat q = rail.sample(i + u, SampleFields::kVelocities).transform.rotation;
        CHECK(quat_distance(q, glm::slerp(keys[i], keys[i + 1], u)) <= 1e-13);
        // The short way: the angle from the key is u times the angle between the keys.
        const double full = quat_angle(keys[i], keys[i + 1]);
        CHECK(std::fabs(quat_angle(keys[i], q) - u * full) <= 1e-9);
      }
    }
    // Unnormalized keys (within the 1e-3 the validator allows) are normalized.
    r.orientation.rotations[1] = keys[1] * 1.0005;
    const BakedRail scaled = make_rail(r, raw);
    CHECK(std::fabs(quat_norm(scaled.sample(1.0, SampleFields::kVelocities).transform.rotation) - 1.0) <= 1e-15);
    CHECK(quat_distance(scaled.sample(1.0, SampleFields::kVelocities).transform.rotation, keys[1]) <= 1e-15);
  }

  TEST_CASE("rotation keys, cubic: interpolates, C1 across knots where slerp is not") {
    RawPath raw = linear_path({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 1}, {4, 0, 1}, {5, 0, 0}});
    std::vector<glm::dquat> keys = {
        glm::dquat(1, 0, 0, 0),
        glm::angleAxis(0.8, unit3({1, 1, 0})),
        -(glm::angleAxis(1.5, glm::dvec3(0, 0, 1)) * glm::angleAxis(0.8, unit3({1, 1, 0}))),
        glm::angleAxis(-1.0, glm::dvec3(1, 0, 0)),
        glm::angleAxis(1.4, unit3({0.2, -1, 0.5})),
        glm::angleAxis(0.3, unit3({1, 2, 3})),
    };
    RawRail r;
    r.name = "rail";
    r.path = "path";
    r.orientation.mode = OrientationMode::kKeys;
    r.orientation.rotations = keys;
    r.orientation.interpolation = RotationInterpolation::kCubic;
    const BakedRail cubic = make_rail(r, raw);
    r.orientation.interpolation = RotationInterpolation::kSlerp;
    const BakedRail slerp = make_rail(r, raw);
    for (int i = 0; i < 6; ++i) CHECK(quat_distance(cubic.sample(i, SampleFields::kVelocities).transform.rotation, keys[i]) <= 2e-16);
    auto omega = [](const BakedRail& rail, double t) {
      const double h = 1e-6;
      return angular_velocity(rail.sample(t - h, SampleFields::kVelocities).transform.rotation, rail.sample(t + h, SampleFields::kVelocities).transform.rotation, 2 * h);
    };
    double worst_cubic = 0.0, least_slerp = 1e9;
    for (int i = 1; i < 5; ++i) {
      const double e = 1e-4;
      worst_cubic = std::fmax(worst_cubic, len3(omega(cubic, i - e) - omega(cubic, i + e)));
      least_slerp = std::fmin(least_slerp, len3(omega(slerp, i - e) - omega(slerp, i + e)));
      // The sample's own angular velocity agrees with the difference just off the knot.
      CHECK(len3(cubic.sample(i + 1e-3, SampleFields::kVelocities).angular_velocity - omega(cubic, i + 1e-3)) <= 1e-5 * (1 + len3(omega(cubic, i + 1e-3))));
    }
    MESSAGE("cubic keys: worst angular-velocity jump across a knot ", worst_cubic, " (slerp: at least ", least_slerp, ")");
    CHECK(worst_cubic <= 1e-2);
    CHECK(least_slerp >= 0.1);
    // Neighbouring samples never jump (no long way round).
    for (double t = 0.0; t < 5.0; t += 0.01) CHECK(quat_angle(cubic.sample(t, SampleFields::kVelocities).transform.rotation, cubic.sample(t + 0.01, SampleFields::kVelocities).transform.rotation) < 0.1);
  }

  TEST_CASE("random rails: frames unit and orthonormal within 1e-12, forward along the tangent") {
    pathrail_test::Random rng(0x5eed4a11);
    const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline,
                              PathKind::kLinear};
    const int count = pathrail_test::property_count(200);
    double worst = 0.0, worst_forward = 0.0;
    for (int c = 0; c < count; ++c) {
      RawPath raw = pathrail_test::random_raw_path(rng, kinds[c % 5], 2, 6);
      raw.name = "path";
      if (!raw.validate()) continue;
      RawRail r = speed_rail(static_cast<OrientationMode>(c % 3), kAllAxes[(c / 3) % 6],
                             pathrail_test::random_point(rng, 1.0) + glm::dvec3(0, 2, 0));
      r.timing.speed = pathrail_test::uniform(rng, 0.5, 20.0);
      r.wrap = static_cast<WrapMode>(c % 3);
      if (r.orientation.mode == OrientationMode::kLookAt) {
        r.orientation.has_target = true;
        r.orientation.target = pathrail_test::random_point(rng, 10.0);
      }
      Result<BakedRail> built = build_rail(r, raw);
      if (!built) continue;
      const BakedRail& rail = built.value();
      for (int k = 0; k <= 40; ++k) {
        const double t = -0.1 * rail.duration() + 1.2 * rail.duration() * k / 40;
        const RailSample s = rail.sample(t, SampleFields::kVelocities);
        REQUIRE(sample_finite(s));
        worst = std::fmax(worst, orthonormality_error(s.transform.rotation));
        if (r.orientation.mode != OrientationMode::kLookAt) {
          const glm::dvec3 tangent = rail.path().unit_tangent(rail.path().locate_distance(s.distance));
          if (tangent != glm::dvec3(0.0))
            worst_forward = std::fmax(worst_forward, len3(world_forward(s, r.orientation.forward) - tangent));
        }
      }
    }
    MESSAGE("random rails: worst orthonormality error ", worst, ", worst |forward - tangent| ", worst_forward);
    CHECK(worst <= 1e-12);
    CHECK(worst_forward <= 1e-12);
  }
}
