// The up-axis and unit-scale options of glTF import and export: a Z-up, scaled import equals the
// Y-up import transformed by the change of basis computed here independently (glm rotation
// matrices and quaternion products); export -> import with the same options reproduces the rails;
// bad unit scales are refused.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "pathrail/gltf.hpp"
#include "pathrail/json.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

const std::string kData = std::string(PATHRAIL_TEST_DATA) + "/gltf/";
const double kPi = 3.14159265358979323846;

// The rotation taking glTF axes to Z-up application axes, built from an axis and an angle.
glm::dquat basis_rotation() { return glm::angleAxis(kPi / 2.0, glm::dvec3(1.0, 0.0, 0.0)); }
glm::dmat3 basis_matrix() { return glm::mat3_cast(basis_rotation()); }

GltfDocument load(const std::string& rel, GltfUpAxis up, double unit_scale) {
  GltfReadOptions options;
  options.up_axis = up;
  options.unit_scale = unit_scale;
  Result<GltfDocument> doc = read_gltf_file(kData + rel, options);
  INFO(rel, ": ", doc.status().to_string());
  REQUIRE(doc.ok());
  return std::move(doc).value();
}

double quat_diff(const glm::dquat& a, const glm::dquat& b) {
  double same = 0.0, flip = 0.0;
  for (int i = 0; i < 4; ++i) {
    same = std::fmax(same, std::fabs(a[i] - b[i]));
    flip = std::fmax(flip, std::fabs(a[i] + b[i]));
  }
  return std::fmin(same, flip);
}

RailSet demo_rails() {
  Result<RailFile> file = read_rail_file(std::string(PATHRAIL_SOURCE_DIR) + "/samples/data/camera_rail.json");
  REQUIRE(file.ok());
  Result<RailSet> set = build_rail_set(file->paths, file->rails);
  REQUIRE(set.ok());
  return std::move(set).value();
}

}  // namespace

TEST_CASE("glTF Z-up basis maps glTF up to application up") {
  const glm::dmat3 m = basis_matrix();
  // glTF +Y (up) is the application's +Z; glTF +Z (toward the viewer) is the application's -Y.
  CHECK(pathrail_test::max_abs_diff(m * glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)) < 1e-15);
  CHECK(pathrail_test::max_abs_diff(m * glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0)) < 1e-15);
  CHECK(pathrail_test::max_abs_diff(m * glm::dvec3(1, 0, 0), glm::dvec3(1, 0, 0)) < 1e-15);
  Transform t;
  t.position = glm::dvec3(1.0, 2.0, 3.0);
  t.rotation = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2));
  t.scale = glm::dvec3(2.0, 3.0, 4.0);
  const Transform app = gltf_to_app(t, GltfUpAxis::kZUp, 100.0);
  CHECK(pathrail_test::max_abs_diff(app.position, 100.0 * (basis_matrix() * t.position)) < 1e-12);
  CHECK(quat_diff(app.rotation, basis_rotation() * t.rotation * glm::inverse(basis_rotation())) < 1e-15);
  CHECK(app.scale == glm::dvec3(2.0, 4.0, 3.0));
  const Transform back = app_to_gltf(app, GltfUpAxis::kZUp, 100.0);
  CHECK(pathrail_test::max_abs_diff(back.position, t.position) < 1e-15);
  CHECK(quat_diff(back.rotation, t.rotation) == 0.0);
  CHECK(back.scale == t.scale);
  // Y-up with unit scale 1 is the identity, bit for bit.
  const Transform same = gltf_to_app(t, GltfUpAxis::kYUp, 1.0);
  CHECK(same.position == t.position);
  CHECK(same.rotation == t.rotation);
  CHECK(same.scale == t.scale);
}

TEST_CASE("glTF Z-up import with unit scale 100 is the Y-up import in the new basis") {
  const glm::dmat3 m = basis_matrix();
  const glm::dquat a = basis_rotation();
  for (const std::string rel : {"InterpolationTest/glTF-Binary/InterpolationTest.glb", "BoxAnimated/glTF-Binary/BoxAnimated.glb",
                                "Cameras/glTF-Embedded/Cameras.gltf", "SimpleMorph/glTF-Embedded/SimpleMorph.gltf"}) {
    const GltfDocument y = load(rel, GltfUpAxis::kYUp, 1.0);
    const GltfDocument z = load(rel, GltfUpAxis::kZUp, 100.0);
    REQUIRE(y.nodes.size() == z.nodes.size());
    for (std::size_t n = 0; n < y.nodes.size(); ++n) {
      INFO(rel, " node ", n);
      CHECK(pathrail_test::max_abs_diff(z.nodes[n].rest.position, 100.0 * (m * y.nodes[n].rest.position)) < 1e-9);
      CHECK(quat_diff(z.nodes[n].rest.rotation, a * y.nodes[n].rest.rotation * glm::inverse(a)) < 1e-12);
    }
    REQUIRE(y.cameras.size() == z.cameras.size());
    for (std::size_t c = 0; c < y.cameras.size(); ++c) {
      CHECK(z.cameras[c].znear == doctest::Approx(100.0 * y.cameras[c].znear).epsilon(1e-12));
      CHECK(z.cameras[c].zfar == doctest::Approx(100.0 * y.cameras[c].zfar).epsilon(1e-12));
      CHECK(z.cameras[c].yfov == y.cameras[c].yfov);
    }
    REQUIRE(y.animations.size() == z.animations.size());
    for (std::size_t an = 0; an < y.animations.size(); ++an) {
      const double d = y.animations[an].duration;
      for (int k = 0; k <= 40; ++k) {
        const double t = -0.1 + (d + 0.2) * k / 40.0;
        const GltfAnimationPose py = sample_gltf_animation(y, an, t);
        const GltfAnimationPose pz = sample_gltf_animation(z, an, t);
        REQUIRE(py.nodes.size() == pz.nodes.size());
        for (std::size_t i = 0; i < py.nodes.size(); ++i) {
          INFO(rel, " animation ", an, " t=", t, " node ", py.nodes[i].node);
          const Transform& ty = py.nodes[i].transform;
          const Transform& tz = pz.nodes[i].transform;
          const double size = std::fmax(1.0, 100.0 * glm::length(ty.position));
          CHECK(pathrail_test::max_abs_diff(tz.position, 100.0 * (m * ty.position)) / size < 1e-12);
          CHECK(quat_diff(tz.rotation, a * ty.rotation * glm::inverse(a)) < 1e-12);
          // A scale vector is the diagonal of the scale matrix in the new basis (no sign change).
          const glm::dmat3 s = m * glm::dmat3(ty.scale.x, 0, 0, 0, ty.scale.y, 0, 0, 0, ty.scale.z) * glm::transpose(m);
          CHECK(pathrail_test::max_abs_diff(tz.scale, glm::dvec3(s[0][0], s[1][1], s[2][2])) < 1e-12);
          CHECK(pz.nodes[i].weights == py.nodes[i].weights);
        }
      }
    }
  }
}

TEST_CASE("glTF export then import with Z-up and a unit scale reproduces the rails") {
  const RailSet set = demo_rails();
  for (const double unit_scale : {100.0, 0.01}) {
    GltfExportOptions out;
    out.up_axis = GltfUpAxis::kZUp;
    out.unit_scale = unit_scale;
    Result<std::string> bytes = export_gltf(set, out);
    INFO(bytes.status().to_string());
    REQUIRE(bytes.ok());
    GltfReadOptions in;
    in.up_axis = GltfUpAxis::kZUp;
    in.unit_scale = unit_scale;
    Result<GltfDocument> doc = read_gltf_memory(bytes.value(), "", in);
    REQUIRE(doc.ok());
    Result<GltfDocument> raw = read_gltf_memory(bytes.value(), "");  // the file itself, Y-up metres
    REQUIRE(raw.ok());
    REQUIRE(doc->nodes.size() == set.rails().size());
    for (std::size_t r = 0; r < set.rails().size(); ++r) {
      const BakedRail& rail = set.rails()[r];
      const double end = rail.start_time() + rail.duration();
      for (int k = 0; k <= 50; ++k) {
        const double t = end * k / 50.0;  // glTF times are rail times
        const RailSample want = set.sample(r, rail.wrap() != WrapMode::kClamp && t >= end ? std::nextafter(end, 0.0) : t, nullptr, SampleFields::kVelocities);
        const GltfAnimationPose pose = sample_gltf_animation(doc.value(), 0, t);
        const GltfAnimationPose file = sample_gltf_animation(raw.value(), 0, t);
        const GltfNodePose* np = nullptr;
        const GltfNodePose* fp = nullptr;
        for (const GltfNodePose& p : pose.nodes)
          if (p.node == static_cast<int>(r)) np = &p;
        for (const GltfNodePose& p : file.nodes)
          if (p.node == static_cast<int>(r)) fp = &p;
        REQUIRE(np != nullptr);
        REQUIRE(fp != nullptr);
        INFO("rail ", r, " t=", t, " unit_scale ", unit_scale);
        const double size = std::fmax(1.0, glm::length(want.transform.position));
        CHECK(pathrail_test::max_abs_diff(np->transform.position, want.transform.position) / size < 1e-6);
        // LINEAR quaternions every 1/60 s: O((w / fps)^2) between keys, as in test_gltf_export.cpp.
        CHECK(quat_diff(np->transform.rotation, glm::normalize(want.transform.rotation)) < 5e-4);
        // In the file: glTF Y-up metres, the rail's position through the inverse basis change.
        const glm::dvec3 in_file = glm::transpose(basis_matrix()) * want.transform.position / unit_scale;
        CHECK(pathrail_test::max_abs_diff(fp->transform.position, in_file) / std::fmax(1.0, glm::length(in_file)) < 1e-6);
      }
      if (rail.has_camera()) {
        const GltfCamera& cam = doc->cameras[static_cast<std::size_t>(doc->nodes[r].camera)];
        const GltfCamera& raw_cam = raw->cameras[static_cast<std::size_t>(raw->nodes[r].camera)];
        const RailSample s0 = set.sample(r, rail.start_time(), nullptr, SampleFields::kVelocities);
        CHECK(cam.znear == doctest::Approx(s0.znear).epsilon(1e-6));
        CHECK(cam.zfar == doctest::Approx(s0.zfar).epsilon(1e-6));
        CHECK(raw_cam.znear == doctest::Approx(s0.znear / unit_scale).epsilon(1e-6));
      }
    }
  }
}

TEST_CASE("glTF bad unit scale is refused on import and export") {
  const RailSet set = demo_rails();
  const std::string file = kData + "BoxAnimated/glTF-Binary/BoxAnimated.glb";
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    INFO("unit_scale ", bad);
    GltfReadOptions in;
    in.unit_scale = bad;
    in.up_axis = GltfUpAxis::kZUp;
    Result<GltfDocument> doc = read_gltf_file(file, in);
    REQUIRE_FALSE(doc.ok());
    CHECK(doc.status().code() == ErrorCode::kOutOfRange);
    CHECK(doc.status().location() == "unit_scale");
    GltfExportOptions out;
    out.unit_scale = bad;
    Result<std::string> bytes = export_gltf(set, out);
    REQUIRE_FALSE(bytes.ok());
    CHECK(bytes.status().code() == ErrorCode::kOutOfRange);
    CHECK(bytes.status().location() == "unit_scale");
    CHECK(check_gltf_axes(GltfUpAxis::kYUp, bad).code() == ErrorCode::kOutOfRange);
  }
  CHECK(check_gltf_axes(GltfUpAxis::kZUp, 1e-3).ok());
}
