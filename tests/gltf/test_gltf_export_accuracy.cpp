// How closely an exported glTF follows its rail between keys: our export, read back and sampled
// per the spec (sample_gltf_animation), against the rail itself, on the demo rails and on seeded
// random smooth rails of every timing, at 24, 30 and 60 fps. Targets: position within 1e-6 of the
// path's bounding-box diagonal, rotation within 1e-5 rad, yfov within 1e-6 rad.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "pathrail/gltf.hpp"
#include "pathrail/json.hpp"
#include "rail_size.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

struct Errors {
  double position = 0.0;  // relative to the bounding-box diagonal
  double rotation = 0.0;  // radians
  double yfov = 0.0;      // radians
};

// The rotation angle of a^-1 b, from its vector part (acos of the dot product loses half the digits
// near 0).
double angle_between(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat d = glm::conjugate(glm::normalize(a)) * glm::normalize(b);
  return 2.0 * std::asin(std::min(1.0, glm::length(glm::dvec3(d.x, d.y, d.z))));
}

// Exports the set at `fps`, reads it back and compares every rail between and on its keys.
Errors export_errors(const RailSet& set, double fps) {
  GltfExportOptions options;
  options.fps = fps;
  Result<std::string> bytes = export_gltf(set, options);
  INFO(bytes.status().to_string());
  REQUIRE(bytes.ok());
  Result<GltfDocument> doc = read_gltf_memory(bytes.value(), "");
  INFO(doc.status().to_string());
  REQUIRE(doc.ok());
  const GltfAnimation& anim = doc->animations[0];
  Errors worst;
  for (std::size_t r = 0; r < set.rails().size(); ++r) {
    const BakedRail& rail = set.rails()[r];
    const double diag = rail_path_diagonal(rail);
    std::vector<double> keys;
    for (const GltfChannel& ch : anim.channels)
      if (ch.node == static_cast<int>(r) || (ch.path == GltfTargetPath::kCameraProperty && ch.camera == doc->nodes[r].camera))
        for (double t : anim.samplers[ch.sampler].times) keys.push_back(t);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    const double end = rail.start_time() + rail.duration();
    for (std::size_t k = 0; k < keys.size(); ++k) {
      for (double f : {0.0, 0.13, 0.29, 0.5, 0.71, 0.87}) {
        if (f > 0.0 && k + 1 == keys.size()) break;
        const double t = f == 0.0 ? keys[k] : keys[k] + f * (keys[k + 1] - keys[k]);
        // A looping rail's last instant is the end of its motion, not its start again.
        const double at = rail.wrap() != WrapMode::kClamp && t >= end ? std::nextafter(end, 0.0) : t;
        const RailSample want = set.sample(r, at);
        const GltfAnimationPose pose = sample_gltf_animation(doc.value(), 0, t);
        for (const GltfNodePose& p : pose.nodes) {
          if (p.node != static_cast<int>(r)) continue;
          worst.position = std::max(worst.position, glm::length(p.transform.position - want.transform.position) / diag);
          worst.rotation = std::max(worst.rotation, angle_between(p.transform.rotation, want.transform.rotation));
        }
        for (const GltfCameraPose& c : pose.cameras)
          if (c.camera == doc->nodes[r].camera) worst.yfov = std::max(worst.yfov, std::fabs(c.values.yfov - want.yfov));
      }
    }
  }
  return worst;
}

// A random smooth rail of the given timing: a centripetal Catmull-Rom path through 4 to 9 random
// points (unequal spacing), an rmf, tangent or look-at frame, roll, scale and yfov keys.
RailSet random_rail(Random& rng, TimingMode timing) {
  RawPath path;
  path.name = "p";
  path.kind = PathKind::kCatmullRom;
  const int n = uniform_int(rng, 4, 9);
  glm::dvec3 p(0.0);
  for (int i = 0; i < n; ++i) {
    path.points.push_back(p);
    p += glm::dvec3(uniform(rng, 1, 12), uniform(rng, -4, 4), uniform(rng, -6, 6));
  }
  if (timing == TimingMode::kKeys) {
    double t = 0.0;
    for (int i = 0; i < n; ++i) {
      path.times.push_back(t);
      t += uniform(rng, 0.3, 2.0);
    }
  }
  Result<BakedPath> baked = build_path(path);
  REQUIRE(baked.ok());
  const double L = baked->length();
  RawRail rail;
  rail.name = "r";
  rail.path = "p";
  rail.timing.mode = timing;
  rail.timing.speed = uniform(rng, 3, 12);
  rail.timing.duration = uniform(rng, 2, 8);
  rail.timing.ease.kind = Ease::Kind::kSmoothstep;
  rail.timing.distance_keys = {{0.0, 0.0}, {uniform(rng, 1, 3), 0.4 * L}, {uniform(rng, 4, 6), L}};
  rail.timing.max_speed = uniform(rng, 4, 10);
  rail.timing.max_acceleration = uniform(rng, 3, 8);
  const int orientation = uniform_int(rng, 0, 2);
  rail.orientation.mode = orientation == 0 ? OrientationMode::kRmf : orientation == 1 ? OrientationMode::kTangent : OrientationMode::kLookAt;
  rail.orientation.has_target = orientation == 2;
  rail.orientation.target = glm::dvec3(uniform(rng, 0, 40), 25.0, uniform(rng, -10, 10));
  rail.roll = {{0.2 * L, uniform(rng, -0.5, 0.5)}, {0.7 * L, uniform(rng, -0.5, 0.5)}};
  rail.scale = {{0.0, glm::dvec3(1.0)}, {0.5 * L, glm::dvec3(uniform(rng, 0.5, 2.0))}};
  rail.has_camera = true;
  rail.camera.yfov_keys = {{0.1 * L, uniform(rng, 0.4, 1.2)}, {0.6 * L, uniform(rng, 0.4, 1.2)}, {0.9 * L, uniform(rng, 0.4, 1.2)}};
  Result<RailSet> set = build_rail_set({path}, {rail});
  INFO(set.status().to_string());
  REQUIRE(set.ok());
  return std::move(set).value();
}

}  // namespace

TEST_CASE("exported glTF follows the rail between keys: position 1e-6 of the diagonal, rotation 1e-5 rad, yfov 1e-6") {
  Result<RailFile> demo_file = read_rail_file(std::string(PATHRAIL_SOURCE_DIR) + "/samples/data/camera_rail.json");
  REQUIRE(demo_file.ok());
  Result<RailSet> demo = build_rail_set(demo_file->paths, demo_file->rails);
  REQUIRE(demo.ok());
  const TimingMode timings[] = {TimingMode::kKeys, TimingMode::kSpeed, TimingMode::kDuration, TimingMode::kDistanceKeys,
                                TimingMode::kProfile};
  for (double fps : {24.0, 30.0, 60.0}) {
    const Errors d = export_errors(demo.value(), fps);
    MESSAGE("demo rails at ", fps, " fps: position ", d.position, ", rotation ", d.rotation, " rad, yfov ", d.yfov);
    CHECK(d.position <= 1e-6);
    CHECK(d.rotation <= 1e-5);
    CHECK(d.yfov <= 1e-6);
    for (TimingMode timing : timings) {
      Errors worst;
      const int cases = property_count(6);
      for (int seed = 0; seed < cases; ++seed) {
        Random rng(static_cast<std::uint64_t>(seed) * 31 + static_cast<std::uint64_t>(timing) + 700);
        const RailSet set = random_rail(rng, timing);
        const Errors e = export_errors(set, fps);
        INFO("timing ", std::string(timing_mode_name(timing)), " seed ", seed, " fps ", fps);
        CHECK(e.position <= 1e-6);
        CHECK(e.rotation <= 1e-5);
        CHECK(e.yfov <= 1e-6);
        worst.position = std::max(worst.position, e.position);
        worst.rotation = std::max(worst.rotation, e.rotation);
        worst.yfov = std::max(worst.yfov, e.yfov);
      }
      MESSAGE(std::string(timing_mode_name(timing)), " rails at ", fps, " fps: position ", worst.position, ", rotation ", worst.rotation,
              " rad, yfov ", worst.yfov);
    }
  }
}
