// Time-keyed channels in the rail file (version 2): round trips of seeded random channels, the
// errors of each bad input with its JSON pointer, and sampling through the file against the
// glTF sampler formulas computed here.
#include <cmath>
#include <string>

#include "json_test_helpers.hpp"
#include "pathrail/rail/rail_builder.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

TimeChannel random_channel(Random& rng, std::size_t components, bool rotation, double low, double high) {
  TimeChannel c;
  c.interpolation = static_cast<KeyInterpolation>(uniform_int(rng, 0, 2));
  const int keys = uniform_int(rng, 1, 6);
  double t = uniform(rng, -2.0, 3.0);
  for (int k = 0; k < keys; ++k) {
    c.times.push_back(t);
    t += uniform(rng, 0.01, 2.0);
    for (std::size_t e = 0; e < c.elements_per_key(); ++e) {
      const bool value = c.elements_per_key() == 1 || e == 1;
      if (rotation && value) {
        glm::dquat q(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        q = glm::normalize(q);
        for (double x : {q.x, q.y, q.z, q.w}) c.values.push_back(x);
      } else {
        for (std::size_t i = 0; i < components; ++i) c.values.push_back(value ? uniform(rng, low, high) : uniform(rng, -2, 2));
      }
    }
  }
  return c;
}

std::string camera_rail(const std::string& channels) {
  return document(line_path(), "{\"name\": \"r\", \"path\": \"line\", \"camera\": {}, \"channels\": " + channels + "}", 2);
}

}  // namespace

TEST_SUITE("JsonChannels") {
  TEST_CASE("json: time-keyed channels round-trip bit for bit") {
    const int cases = property_count(60);
    for (int seed = 0; seed < cases; ++seed) {
      Random rng(static_cast<std::uint64_t>(seed) + 9100);
      RailFile file;
      RawPath path;
      path.name = "p";
      path.kind = PathKind::kLinear;
      path.points = {glm::dvec3(0), glm::dvec3(1, 2, 3), glm::dvec3(4, 0, 1)};
      file.paths.push_back(path);
      RawRail r;
      r.name = "r";
      r.path = "p";
      r.has_camera = true;
      if (uniform_int(rng, 0, 1)) r.channels.rotation = random_channel(rng, 4, true, 0, 0);
      if (uniform_int(rng, 0, 1)) r.channels.scale = random_channel(rng, 3, false, -3, 3);
      if (uniform_int(rng, 0, 1)) r.channels.yfov = random_channel(rng, 1, false, 0.1, 3.0);
      if (uniform_int(rng, 0, 1)) r.channels.znear = random_channel(rng, 1, false, 0.01, 1.0);
      r.channels.zfar = random_channel(rng, 1, false, 10.0, 1000.0);
      file.rails.push_back(r);
      INFO("seed ", seed);
      const std::string text = check_round_trip(file);
      CHECK(text.find("\"pathrail\": 2") != std::string::npos);
    }
  }

  TEST_CASE("json: a rail's channels sample as the glTF formulas say") {
    const RailFile file = expect_ok(camera_rail(
        "{\"yfov\": {\"interpolation\": \"CUBICSPLINE\", \"times\": [1, 3], \"values\": [0.5, 0.9],"
        " \"in_tangents\": [0, 0.3], \"out_tangents\": [0.2, 0]},"
        " \"rotation\": {\"interpolation\": \"STEP\", \"times\": [0, 2], \"values\": [[0, 0, 0, 1], [0, 1, 0, 0]]},"
        " \"scale\": {\"times\": [0, 4], \"values\": [[1, 1, 1], [3, 5, 9]]}}"));
    Result<RailSet> set = build_rail_set(file.paths, file.rails);
    REQUIRE(set.ok());
    const BakedRail& rail = set->rails()[0];
    for (double t : {-1.0, 0.0, 0.5, 1.0, 1.7, 2.0, 2.5, 3.0, 4.0, 9.0}) {
      const RailSample s = rail.sample(t);
      // yfov: Hermite on [1, 3] with tangents times t_d = 2, clamped outside.
      double yfov = t <= 1 ? 0.5 : t >= 3 ? 0.9 : 0.0;
      if (t > 1 && t < 3) {
        const double u = (t - 1) / 2, u2 = u * u, u3 = u2 * u;
        yfov = (2 * u3 - 3 * u2 + 1) * 0.5 + 2 * (u3 - 2 * u2 + u) * 0.2 + (-2 * u3 + 3 * u2) * 0.9 + 2 * (u3 - u2) * 0.3;
      }
      INFO("t=", t);
      CHECK(s.yfov == doctest::Approx(yfov).epsilon(1e-15));
      const glm::dquat want = t < 2 ? glm::dquat(1, 0, 0, 0) : glm::dquat(0, 0, 1, 0);
      CHECK(s.transform.rotation == want);
      const double u = std::min(std::max(t / 4, 0.0), 1.0);
      CHECK_VEC3_NEAR(s.transform.scale, glm::dvec3(1 + 2 * u, 1 + 4 * u, 1 + 8 * u), 1e-15);
    }
    // The keys timing's motion spans the channels too: from t = 0 to t = 4 here (the path's keys
    // are at 0 .. 2, its knots' default times).
    CHECK(rail.start_time() == 0.0);
    CHECK(rail.duration() == 4.0);
  }

  TEST_CASE("json: bad time-keyed channels name the field") {
    // Version 1 cannot hold them.
    expect_error(document(line_path(), "{\"name\": \"r\", \"path\": \"line\", \"channels\": {}}", 1),
                 ErrorCode::kUnsupported, "/rails/0/channels");
    expect_error(camera_rail("{\"yfov\": {\"times\": [0, 1]}}"), ErrorCode::kMissingField, "/rails/0/channels/yfov/values");
    expect_error(camera_rail("{\"yfov\": {\"times\": [], \"values\": []}}"), ErrorCode::kTooFewPoints,
                 "/rails/0/channels/yfov/times");
    expect_error(camera_rail("{\"yfov\": {\"times\": [0, 1], \"values\": [0.5]}}"), ErrorCode::kBadCount,
                 "/rails/0/channels/yfov/values");
    expect_error(camera_rail("{\"yfov\": {\"times\": [0, 0], \"values\": [0.5, 0.6]}}"), ErrorCode::kNotIncreasing,
                 "/rails/0/channels/yfov/times/1");
    expect_error(camera_rail("{\"yfov\": {\"times\": [0, 1], \"values\": [0.5, 4]}}"), ErrorCode::kOutOfRange,
                 "/rails/0/channels/yfov/values/1");
    expect_error(camera_rail("{\"znear\": {\"times\": [0], \"values\": [0]}}"), ErrorCode::kOutOfRange,
                 "/rails/0/channels/znear/values/0");
    expect_error(camera_rail("{\"yfov\": {\"interpolation\": \"cubic\", \"times\": [0], \"values\": [0.5]}}"),
                 ErrorCode::kUnknownValue, "/rails/0/channels/yfov/interpolation");
    expect_error(camera_rail("{\"yfov\": {\"interpolation\": \"CUBICSPLINE\", \"times\": [0], \"values\": [0.5]}}"),
                 ErrorCode::kMissingField, "/rails/0/channels/yfov/in_tangents");
    expect_error(camera_rail("{\"scale\": {\"times\": [0], \"values\": [[1, 1]]}}"), ErrorCode::kWrongType,
                 "/rails/0/channels/scale/values/0");
    expect_error(camera_rail("{\"rotation\": {\"times\": [0], \"values\": [[0, 0, 0, 2]]}}"), ErrorCode::kOutOfRange,
                 "/rails/0/channels/rotation/values/0");
    // What a channel replaces may not be given as well.
    expect_error(document(line_path(), "{\"name\": \"r\", \"path\": \"line\", \"orientation\": {\"mode\": \"tangent\"},"
                                       " \"channels\": {\"rotation\": {\"times\": [0], \"values\": [[0, 0, 0, 1]]}}}", 2),
                 ErrorCode::kUnsupported, "/rails/0/channels/rotation");
    expect_error(document(line_path(), "{\"name\": \"r\", \"path\": \"line\", \"roll\": [[0, 1]],"
                                       " \"channels\": {\"rotation\": {\"times\": [0], \"values\": [[0, 0, 0, 1]]}}}", 2),
                 ErrorCode::kUnsupported, "/rails/0/channels/rotation");
    expect_error(document(line_path(), "{\"name\": \"r\", \"path\": \"line\", \"scale\": [[0, [1, 1, 1]]],"
                                       " \"channels\": {\"scale\": {\"times\": [0], \"values\": [[1, 1, 1]]}}}", 2),
                 ErrorCode::kUnsupported, "/rails/0/channels/scale");
    expect_error(document(line_path(), "{\"name\": \"r\", \"path\": \"line\","
                                       " \"channels\": {\"yfov\": {\"times\": [0], \"values\": [1]}}}", 2),
                 ErrorCode::kMissingField, "/rails/0/channels/yfov");
  }
}
