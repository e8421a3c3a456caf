// Rails out as glTF: export -> import -> sample reproduces the rail; the Khronos validator accepts
// the files; bad exports are refused without touching the target.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include "oracle.hpp"
#include "pathrail/gltf.hpp"
#include "pathrail/json.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

const std::string kOut = PATHRAIL_TEST_OUTPUT;

RailSet rails_from(const std::string& text) {
  Result<RailFile> file = read_rail_json(text);
  INFO(file.status().to_string());
  REQUIRE(file.ok());
  Result<RailSet> set = build_rail_set(file->paths, file->rails);
  INFO(set.status().to_string());
  REQUIRE(set.ok());
  return std::move(set).value();
}

RailSet demo_rails() {
  Result<RailFile> file = read_rail_file(std::string(PATHRAIL_SOURCE_DIR) + "/samples/data/camera_rail.json");
  REQUIRE(file.ok());
  Result<RailSet> set = build_rail_set(file->paths, file->rails);
  REQUIRE(set.ok());
  return std::move(set).value();
}

struct RoundTrip {
  double position_on_keys = 0, position_between = 0, rotation_on_keys = 0, rotation_between = 0, yfov = 0;
};

double quat_diff(const glm::dquat& a, const glm::dquat& b) {
  const double same = std::fmax(std::fmax(std::fabs(a.x - b.x), std::fabs(a.y - b.y)), std::fmax(std::fabs(a.z - b.z), std::fabs(a.w - b.w)));
  const double flip = std::fmax(std::fmax(std::fabs(a.x + b.x), std::fabs(a.y + b.y)), std::fmax(std::fabs(a.z + b.z), std::fabs(a.w + b.w)));
  return std::fmin(same, flip);
}

// Exports `set`, imports the bytes again and compares the glTF playback with the rail, on the
// exported key times and between them.
RoundTrip round_trip(const RailSet& set, bool binary) {
  GltfExportOptions options;
  options.binary = binary;
  Result<std::string> bytes = export_gltf(set, options);
  INFO(bytes.status().to_string());
  REQUIRE(bytes.ok());
  Result<GltfDocument> doc = read_gltf_memory(bytes.value(), "");
  INFO(doc.status().to_string());
  REQUIRE(doc.ok());
  REQUIRE(doc->animations.size() == 1);
  RoundTrip worst;
  const GltfAnimation& anim = doc->animations[0];
  for (std::size_t r = 0; r < set.rails().size(); ++r) {
    const BakedRail& rail = set.rails()[r];
    const GltfSampler* translation = nullptr;
    const GltfSampler* rotation = nullptr;
    for (const GltfChannel& ch : anim.channels) {
      if (ch.node != static_cast<int>(r)) continue;
      if (ch.path == GltfTargetPath::kTranslation) translation = &anim.samplers[ch.sampler];
      if (ch.path == GltfTargetPath::kRotation) rotation = &anim.samplers[ch.sampler];
    }
    REQUIRE(translation != nullptr);
    REQUIRE(rotation != nullptr);
    const double end = rail.start_time() + rail.duration();
    const auto rail_sample = [&](double t) {
      return set.sample(r, rail.wrap() != WrapMode::kClamp && t >= end ? std::nextafter(end, 0.0) : t, nullptr, SampleFields::kVelocities);
    };
    const auto check_at = [&](double t, bool on_key, const GltfSampler& which) {
      const GltfAnimationPose pose = sample_gltf_animation(doc.value(), 0, t);
      const GltfNodePose* np = nullptr;
      for (const GltfNodePose& p : pose.nodes)
        if (p.node == static_cast<int>(r)) np = &p;
      REQUIRE(np != nullptr);
      const RailSample want = rail_sample(t);
      const double scale = std::fmax(1.0, glm::length(want.transform.position));
      const double dp = pathrail_test::max_abs_diff(np->transform.position, want.transform.position) / scale;
      const double dq = quat_diff(np->transform.rotation, want.transform.rotation);
      if (&which == translation) {
        double& slot = on_key ? worst.position_on_keys : worst.position_between;
        slot = std::fmax(slot, dp);
      } else {
        double& slot = on_key ? worst.rotation_on_keys : worst.rotation_between;
        slot = std::fmax(slot, dq);
      }
      if (rail.has_camera()) {
        for (const GltfCameraPose& c : pose.cameras)
          if (c.camera == doc->nodes[r].camera) worst.yfov = std::fmax(worst.yfov, std::fabs(c.values.yfov - want.yfov));
      }
    };
    for (const GltfSampler* s : {translation, rotation}) {
      for (std::size_t k = 0; k < s->key_count(); ++k) {
        // Key times are float32: compare at the float time itself (the rail at that time).
        check_at(s->times[k], true, *s);
        if (k + 1 < s->key_count())
          for (double f : {0.25, 0.5, 0.9}) check_at(s->times[k] + f * (s->times[k + 1] - s->times[k]), false, *s);
      }
    }
  }
  return worst;
}

// Runs the Khronos glTF validator (npm gltf-validator) on `file`; returns its error count, or -1
// when Node.js is absent (the caller skips).
int validator_errors(const std::string& file, std::string* report) {
  if (::access("/usr/bin/node", X_OK) != 0 && std::system("command -v node >/dev/null 2>&1") != 0) return -1;
  const std::string script = kOut + "/validate.js";
  FILE* f = std::fopen(script.c_str(), "w");
  REQUIRE(f != nullptr);
  std::fprintf(f,
               "const v = require('%s/gltf-validator');\n"
               "const fs = require('fs');\n"
               "const data = new Uint8Array(fs.readFileSync(process.argv[2]));\n"
               "v.validateBytes(data).then(r => {\n"
               "  console.log(JSON.stringify({errors: r.issues.numErrors, warnings: r.issues.numWarnings,\n"
               "    messages: r.issues.messages.filter(m => m.severity <= 1)}));\n"
               "}).catch(e => { console.log(JSON.stringify({errors: 9999, fail: String(e)})); });\n",
               PATHRAIL_NODE_MODULES);
  std::fclose(f);
  const std::string cmd = "node " + script + " " + file + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  ::pclose(p);
  *report = out;
  const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);
  if (j.is_discarded() || !j.contains("errors")) return 10000;  // e.g. the validator is not installed
  return j["errors"].get<int>();
}

}  // namespace

TEST_CASE("keys-timed rail exports as exact Bezier CUBICSPLINE and plays back within float32") {
  const RailSet set = rails_from(R"({"pathrail": 1,
    "paths": [{"name": "p", "kind": "catmull-rom", "points": [[0,0,0],[4,1,2],[8,0,3],[12,2,0]], "times": [0, 1.5, 3, 4]}],
    "rails": [{"name": "r", "path": "p", "camera": {"yfov": 0.7, "znear": 0.05, "zfar": 300}}]})");
  Result<std::string> bytes = export_gltf(set);
  REQUIRE(bytes.ok());
  Result<GltfDocument> doc = read_gltf_memory(bytes.value(), "");
  REQUIRE(doc.ok());
  const GltfSampler& s = doc->animations[0].samplers[doc->animations[0].channels[0].sampler];
  CHECK(s.interpolation == GltfInterpolation::kCubicSpline);
  CHECK(s.key_count() == 4);  // one key per knot
  REQUIRE(doc->cameras.size() == 1);
  CHECK(doc->cameras[0].yfov == doctest::Approx(0.7));
  CHECK(doc->cameras[0].zfar == doctest::Approx(300));
  // The tangents are the Bézier form's: out 3 (P1 - P0) / dt.
  const BezierSegment& seg0 = set.rails()[0].path().segments()[0];
  const glm::dvec3 out0 = 3.0 * (seg0.p[1] - seg0.p[0]) / 1.5;
  CHECK_VEC3_NEAR(glm::dvec3(s.value(0)[3], s.value(0)[4], s.value(0)[5]), out0, 1e-5);
  const RoundTrip rt = round_trip(set, true);
  MESSAGE("keys rail: position rel. error on keys ", rt.position_on_keys, ", between ", rt.position_between,
          "; rotation on keys ", rt.rotation_on_keys, ", between ", rt.rotation_between);
  CHECK(rt.position_on_keys <= 2e-6);
  CHECK(rt.position_between <= 2e-6);
  CHECK(rt.rotation_on_keys <= 2e-6);
  CHECK(rt.rotation_between <= 1e-4);
}

TEST_CASE("speed-timed looping look-at camera rail exports sampled keys with exact velocity") {
  const RailSet set = demo_rails();
  for (bool binary : {true, false}) {
    const RoundTrip rt = round_trip(set, binary);
    MESSAGE("demo rails (", std::string(binary ? "glb" : "gltf"), "): position rel. error on keys ", rt.position_on_keys, ", between ",
            rt.position_between, "; rotation on keys ", rt.rotation_on_keys, ", between ", rt.rotation_between, "; yfov ", rt.yfov);
    CHECK(rt.position_on_keys <= 2e-6);
    CHECK(rt.position_between <= 2e-6);
    CHECK(rt.rotation_on_keys <= 2e-6);
    CHECK(rt.rotation_between <= 5e-4);  // LINEAR quaternions at 60 fps: O((w / fps)^2) between keys
    CHECK(rt.yfov <= 1e-5);
  }
  Result<std::string> bytes = export_gltf(set);
  REQUIRE(bytes.ok());
  Result<GltfDocument> doc = read_gltf_memory(bytes.value(), "");
  REQUIRE(doc.ok());
  bool pointer = false;
  for (const GltfChannel& ch : doc->animations[0].channels)
    pointer = pointer || (ch.path == GltfTargetPath::kCameraProperty && ch.pointer == "/cameras/0/perspective/yfov");
  CHECK(pointer);
}

TEST_CASE("a step path exports as STEP keys") {
  const RailSet set = rails_from(R"({"pathrail": 1,
    "paths": [{"name": "p", "kind": "step", "points": [[0,0,0],[1,2,3],[4,5,6]], "times": [0, 1, 2]}],
    "rails": [{"name": "r", "path": "p"}]})");
  Result<std::string> bytes = export_gltf(set);
  REQUIRE(bytes.ok());
  Result<GltfDocument> doc = read_gltf_memory(bytes.value(), "");
  REQUIRE(doc.ok());
  const GltfSampler& s = doc->animations[0].samplers[doc->animations[0].channels[0].sampler];
  CHECK(s.interpolation == GltfInterpolation::kStep);
  for (double t : {0.0, 0.5, 1.0, 1.7, 2.0, 3.0}) {
    const GltfAnimationPose pose = sample_gltf_animation(doc.value(), 0, t);
    CHECK_VEC3_NEAR(pose.nodes[0].transform.position, set.sample(0, t, nullptr, SampleFields::kVelocities).transform.position, 1e-6);
  }
}

TEST_CASE("exports refuse negative times and times that collapse in float32") {
  const RailSet negative = rails_from(R"({"pathrail": 1,
    "paths": [{"name": "p", "kind": "linear", "points": [[0,0,0],[1,0,0]], "times": [-1, 1]}],
    "rails": [{"name": "r", "path": "p"}]})");
  Result<std::string> a = export_gltf(negative);
  REQUIRE_FALSE(a.ok());
  CHECK(a.status().code() == ErrorCode::kOutOfRange);
  CHECK(a.status().message().find("negative time") != std::string::npos);
  const RailSet late = rails_from(R"({"pathrail": 1,
    "paths": [{"name": "p", "kind": "linear", "points": [[0,0,0],[1,0,0]], "times": [100000000, 100000000.001]}],
    "rails": [{"name": "r", "path": "p"}]})");
  Result<std::string> b = export_gltf(late);
  REQUIRE_FALSE(b.ok());
  CHECK(b.status().code() == ErrorCode::kBadCount);
  CHECK(b.status().message().find("collapse in float32") != std::string::npos);
  GltfExportOptions bad_fps;
  bad_fps.fps = 0.0;
  CHECK_FALSE(export_gltf(negative, bad_fps).ok());
}

TEST_CASE("write_gltf_file picks the container by extension and writes atomically") {
  ::mkdir(kOut.c_str(), 0755);
  const RailSet set = demo_rails();
  const std::string glb = kOut + "/demo.glb", gltf = kOut + "/demo.gltf", bad = kOut + "/demo.txt";
  REQUIRE(write_gltf_file(set, glb).ok());
  REQUIRE(write_gltf_file(set, gltf).ok());
  CHECK(oracle::slurp(glb).compare(0, 4, "glTF") == 0);
  CHECK(oracle::slurp(gltf).find("data:application/octet-stream;base64,") != std::string::npos);
  ::unlink(bad.c_str());
  CHECK(write_gltf_file(set, bad).code() == ErrorCode::kUnsupported);
  CHECK(::access(bad.c_str(), F_OK) != 0);
  // A failing export leaves the old file byte-identical.
  const std::string before = oracle::slurp(glb);
  const RailSet negative = rails_from(R"({"pathrail": 1,
    "paths": [{"name": "p", "kind": "linear", "points": [[0,0,0],[1,0,0]], "times": [-1, 1]}],
    "rails": [{"name": "r", "path": "p"}]})");
  CHECK_FALSE(write_gltf_file(negative, glb).ok());
  CHECK(oracle::slurp(glb) == before);
  // Read back from disk too.
  CHECK(read_gltf_file(glb).ok());
  CHECK(read_gltf_file(gltf).ok());
}

TEST_CASE("the Khronos glTF validator reports zero errors on exported files") {
  ::mkdir(kOut.c_str(), 0755);
  const RailSet demo = demo_rails();
  const RailSet keyed = rails_from(R"({"pathrail": 1,
    "paths": [{"name": "p", "kind": "hermite", "points": [[0,0,0],[4,1,2],[8,0,3]], "tangents": [[1,0,0],[2,1,0],[0,0,1]],
               "times": [0.5, 1.5, 3]}, {"name": "s", "kind": "step", "points": [[0,0,0],[1,1,1]], "times": [0, 1]}],
    "rails": [{"name": "r", "path": "p", "camera": {"yfov": 0.7}}, {"name": "q", "path": "s"}]})");
  int checked = 0;
  for (const RailSet* set : {&demo, &keyed})
    for (const char* ext : {".glb", ".gltf"}) {
      const std::string file = kOut + "/validate" + std::to_string(checked) + ext;
      REQUIRE(write_gltf_file(*set, file).ok());
      std::string report;
      const int errors = validator_errors(file, &report);
      if (errors < 0) {
        MESSAGE("SKIPPED: Node.js is not installed, so the Khronos glTF validator cannot run");
        return;
      }
      INFO(file, ": ", report);
      CHECK(errors == 0);
      MESSAGE("validator on ", file, ": ", report);
      ++checked;
    }
}

TEST_CASE("baked rails export directly, byte for byte as their set; a rail looking at another needs its set") {
  Result<RailFile> file = read_rail_file(std::string(PATHRAIL_SOURCE_DIR) + "/samples/data/camera_rail.json");
  REQUIRE(file.ok());
  Result<RailSet> set = build_rail_set(file->paths, file->rails);
  REQUIRE(set.ok());
  std::vector<const BakedRail*> alone;  // every rail that does not look at another rail
  std::vector<std::size_t> indices;
  for (std::size_t r = 0; r < set->rails().size(); ++r)
    if (set->rails()[r].target_rail_index() < 0) {
      alone.push_back(&set->rails()[r]);
      indices.push_back(r);
    }
  REQUIRE_FALSE(alone.empty());
  // The same rails as a set of their own (built from the file's rails, selected).
  Result<RailSet> selected = build_rail_set(file->paths, file->rails, indices);
  REQUIRE(selected.ok());
  REQUIRE(selected->rails().size() == alone.size());
  for (bool binary : {false, true}) {
    GltfExportOptions options;
    options.binary = binary;
    Result<std::string> direct = export_gltf(alone, options);
    Result<std::string> from_set = export_gltf(selected.value(), options);
    REQUIRE(direct.ok());
    REQUIRE(from_set.ok());
    CHECK(direct.value() == from_set.value());
  }
  // Written atomically too, and refused without writing on a bad extension.
  const std::string out = kOut + "/direct_rails.glb";
  std::remove(out.c_str());
  REQUIRE(write_gltf_file(alone, out).ok());
  struct stat info {};
  CHECK(stat(out.c_str(), &info) == 0);
  CHECK(write_gltf_file(alone, kOut + "/direct_rails.txt").code() == ErrorCode::kUnsupported);
  std::vector<const BakedRail*> with_null = alone;
  with_null.push_back(nullptr);
  const Result<std::string> null_rail = export_gltf(with_null);
  REQUIRE_FALSE(null_rail.ok());
  CHECK(null_rail.status().location() == "/rails/" + std::to_string(alone.size()));
  // A look-at rail with a target rail, on its own: refused, located at its place in the list.
  const RailSet looking = rails_from(R"({"pathrail": 1,
    "paths": [{"name": "p", "kind": "linear", "points": [[0,0,0],[10,0,0]]}],
    "rails": [{"name": "runner", "path": "p", "timing": {"mode": "speed", "speed": 2}},
              {"name": "cam", "path": "p", "timing": {"mode": "speed", "speed": 1},
               "orientation": {"mode": "look-at", "target_rail": "runner"}}]})");
  const Result<std::string> refused = export_gltf(std::vector<const BakedRail*>{&looking.rails()[0], &looking.rails()[1]});
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.status().code() == ErrorCode::kUnsupported);
  CHECK(refused.status().location() == "/rails/1/orientation/target_rail");
  CHECK(export_gltf(looking).ok());
  // The same look-at rail built alone (build_rail) names its target without a set: refused too.
  RawRail cam;
  cam.name = "cam";
  cam.path = "p";
  cam.timing.mode = TimingMode::kSpeed;
  cam.timing.speed = 1.0;
  cam.orientation.mode = OrientationMode::kLookAt;
  cam.orientation.target_rail = "runner";
  RawPath line;
  line.name = "p";
  line.kind = PathKind::kLinear;
  line.points = {{0, 0, 0}, {10, 0, 0}};
  Result<BakedRail> alone_cam = build_rail(cam, line);
  REQUIRE(alone_cam.ok());
  CHECK(alone_cam->looks_at_rail());
  CHECK(alone_cam->target_rail_index() == -1);
  const Result<std::string> refused_alone = export_gltf(std::vector<const BakedRail*>{&alone_cam.value()});
  REQUIRE_FALSE(refused_alone.ok());
  CHECK(refused_alone.status().location() == "/rails/0/orientation/target_rail");
}
