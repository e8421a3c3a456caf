// Bad glTF input: one case per rule, each asserting its own error (code and glTF object), plus a
// bounded fuzz-style pass of truncated and bit-flipped sample files that must never crash.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include "bad_gltf_template.hpp"
#include "oracle.hpp"
#include "pathrail/gltf.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using nlohmann::json;

namespace {

using gltf_bad::b64;
using gltf_bad::base;
using gltf_bad::put;

Result<GltfDocument> load(const json& j, const GltfReadOptions& options = {}) { return read_gltf_memory(j.dump(), "", options); }

void expect_error(const json& j, ErrorCode code, const std::string& location, const std::string& message_part = "") {
  Result<GltfDocument> r = load(j);
  INFO("got: ", r.status().to_string());
  REQUIRE_FALSE(r.ok());
  // docs/bad-input.md quotes these messages: PATHRAIL_PRINT_ERRORS=1 prints each one.
  if (std::getenv("PATHRAIL_PRINT_ERRORS"))
    std::fprintf(stderr, "%s | %s | %s\n", error_code_name(r.status().code()), r.status().location().c_str(),
                 r.status().message().c_str());
  CHECK(r.status().code() == code);
  CHECK(r.status().location() == location);
  if (!message_part.empty()) CHECK(r.status().message().find(message_part) != std::string::npos);
}

}  // namespace

TEST_CASE("the bad-input template itself is valid") {
  Result<GltfDocument> r = load(base());
  INFO(r.status().to_string());
  REQUIRE(r.ok());
  CHECK(r->animations.size() == 1);
  CHECK(r->animations[0].channels.size() == 2);
}

TEST_CASE("times must increase, be finite and non-negative") {
  expect_error(base({0.0f, 1.0f, 1.0f}), ErrorCode::kNotIncreasing, "animations[0].samplers[0].input",
               "times not increasing at key 2");
  expect_error(base({0.0f, 2.0f, 1.0f}), ErrorCode::kNotIncreasing, "animations[0].samplers[0].input", "at key 2");
  expect_error(base({-1.0f, 1.0f, 2.0f}), ErrorCode::kOutOfRange, "animations[0].samplers[0].input", "negative time at key 0");
  expect_error(base({0.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f}), ErrorCode::kNotFinite,
               "animations[0].samplers[0].input", "key 1");
}

TEST_CASE("output values must be finite and rotations unit") {
  expect_error(base({0, 1, 2}, {0, 0, 0, INFINITY, 0, 0, 2, 1, 0}), ErrorCode::kNotFinite, "animations[0].samplers[0].output");
  expect_error(base({0, 1, 2}, {0, 0, 0, 1, 0, 0, 2, 1, 0}, {0, 0, 0, 1, 0, 0, 0, 2, 0, 1, 0, 0}), ErrorCode::kOutOfRange,
               "animations[0].samplers[1].output", "rotation at key 1");
}

TEST_CASE("indices are range-checked") {
  json j = base();
  j["animations"][0]["channels"][0]["sampler"] = 5;
  expect_error(j, ErrorCode::kOutOfRange, "animations[0].channels[0].sampler");
  j = base();
  j["animations"][0]["channels"][1]["target"]["node"] = 9;
  expect_error(j, ErrorCode::kOutOfRange, "animations[0].channels[1].target.node");
  j = base();
  j["animations"][0]["samplers"][0]["input"] = 42;
  expect_error(j, ErrorCode::kOutOfRange, "animations[0].samplers[0].input", "accessor 42");
  j = base();
  j["animations"][0]["samplers"][0]["output"] = 4294967296ULL;  // tinygltf would read 0
  expect_error(j, ErrorCode::kWrongType, "animations[0].samplers[0].output");
  j = base();
  j["animations"][0]["channels"][0]["sampler"] = -1;
  expect_error(j, ErrorCode::kWrongType, "animations[0].channels[0].sampler");
}

TEST_CASE("accessor extents, strides and alignment are checked") {
  json j = base();
  j["accessors"][1]["count"] = 40;
  expect_error(j, ErrorCode::kOutOfRange, "accessors[1]", "does not fit in bufferViews[1]");
  j = base();
  j["accessors"][1]["byteOffset"] = 4611686018427387904ULL;  // 2^62: overflow-checked arithmetic
  expect_error(j, ErrorCode::kOutOfRange, "accessors[1]");
  j = base();
  j["accessors"][1]["count"] = 4611686018427387904ULL;
  expect_error(j, ErrorCode::kLimitExceeded, "animations[0].samplers[0].output");
  j = base();
  j["accessors"][1]["byteOffset"] = 2;
  j["bufferViews"][1]["byteLength"] = 40;
  expect_error(j, ErrorCode::kOutOfRange, "accessors[1].byteOffset", "multiple of the component size");
  j = base();
  j["bufferViews"][1]["byteStride"] = 4;
  expect_error(j, ErrorCode::kOutOfRange, "bufferViews[1].byteStride");
  j = base();
  j["accessors"][1]["sparse"] = {{"count", 1},
                                 {"indices", {{"bufferView", 4}, {"componentType", 5125}}},
                                 {"values", {{"bufferView", 4}}}};
  // Sparse accessors are read (test_gltf_sparse.cpp has every rule); this one's values do not fit.
  expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.values", "do not fit in bufferViews[4]");
}

TEST_CASE("a buffer view past its buffer is refused") {
  json j = base();
  j["bufferViews"][1]["byteLength"] = 100000;
  j["accessors"][1]["count"] = 3;
  Result<GltfDocument> r = load(j);
  INFO(r.status().to_string());
  REQUIRE_FALSE(r.ok());
  // tinygltf 2.7.0 already rejects it, or our check names the view.
  CHECK((r.status().location() == "bufferViews[1]" || r.status().message().find("tinygltf") != std::string::npos));
}

TEST_CASE("component types and element types per target path") {
  json j = base();
  j["accessors"][1]["componentType"] = 5123;
  j["accessors"][1]["normalized"] = true;
  j["bufferViews"][1]["byteLength"] = 36;
  expect_error(j, ErrorCode::kWrongType, "animations[0].samplers[0].output", "expected VEC3 float");
  j = base();
  j["animations"][0]["samplers"][0]["output"] = 2;  // VEC4 for a translation
  expect_error(j, ErrorCode::kWrongType, "animations[0].samplers[0].output", "accessors[2] is VEC4");
  j = base();
  j["accessors"][2]["componentType"] = 5121;  // rotation as unsigned byte without normalized
  j["accessors"][2]["count"] = 3;
  expect_error(j, ErrorCode::kWrongType, "animations[0].samplers[1].output");
  j = base();
  j["animations"][0]["samplers"][0]["input"] = 1;  // VEC3 times
  expect_error(j, ErrorCode::kWrongType, "animations[0].samplers[0].input", "expected SCALAR float");
}

TEST_CASE("counts per interpolation") {
  json j = base();
  j["accessors"][1]["count"] = 2;
  expect_error(j, ErrorCode::kBadCount, "animations[0].samplers[0].output", "count 2, expected 3");
  j = base();
  j["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE";
  expect_error(j, ErrorCode::kBadCount, "animations[0].samplers[0].output", "expected 9 (3 x 3 keys)");
  j = base();
  j["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE";
  j["animations"][0]["samplers"][0]["output"] = 3;
  CHECK(load(j).ok());  // 9 = 3 x 3
  j["animations"][0]["samplers"][0]["input"] = 4;  // one key
  expect_error(j, ErrorCode::kTooFewPoints, "animations[0].samplers[0].input", "at least 2 keys");
  j = base();
  j["animations"][0]["samplers"][0]["interpolation"] = "BOGUS";
  expect_error(j, ErrorCode::kUnknownValue, "animations[0].samplers[0].interpolation");
}

TEST_CASE("targets: duplicates, matrices, weights without morph targets, unknown paths") {
  json j = base();
  j["animations"][0]["channels"].push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}});
  expect_error(j, ErrorCode::kDuplicateName, "animations[0].channels[2].target", "already animated by channels[0]");
  j = base();
  j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  expect_error(j, ErrorCode::kUnsupported, "animations[0].channels[0].target.node", "matrix");
  j = base();
  j["animations"][0]["channels"][0]["target"] = {{"node", 1}, {"path", "weights"}};
  expect_error(j, ErrorCode::kUnsupported, "animations[0].channels[0].target.node", "no morph targets");
  j = base();
  j["animations"][0]["channels"][0]["target"]["path"] = "colour";
  Result<GltfDocument> r = load(j);
  CHECK_FALSE(r.ok());  // tinygltf or our check, never accepted
}

TEST_CASE("input accessors need min and max") {
  json j = base();
  j["accessors"][0].erase("min");
  expect_error(j, ErrorCode::kMissingField, "animations[0].samplers[0].input", "min/max");
}

TEST_CASE("required extensions that may change animation data are refused") {
  json j = base();
  j["extensionsUsed"] = {"EXT_meshopt_compression"};
  j["extensionsRequired"] = {"EXT_meshopt_compression"};
  expect_error(j, ErrorCode::kUnsupported, "extensionsRequired", "EXT_meshopt_compression");
  j["extensionsUsed"] = {"KHR_materials_unlit"};
  j["extensionsRequired"] = {"KHR_materials_unlit"};
  Result<GltfDocument> r = load(j);
  REQUIRE(r.ok());
  REQUIRE(r->warnings.size() >= 1);
}

TEST_CASE("KHR_animation_pointer channels are read here, validated, or ignored with a warning") {
  json j = base();
  j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
  j["accessors"].push_back({{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "SCALAR"}});
  j["animations"][0]["samplers"].push_back({{"input", 0}, {"output", 5}});
  const auto pointer = [](const std::string& p) {
    return json{{"sampler", 2}, {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", p}}}}}}}};
  };
  json ok = j;
  ok["animations"][0]["channels"].push_back(pointer("/cameras/0/perspective/yfov"));
  Result<GltfDocument> r = load(ok);
  INFO(r.status().to_string());
  REQUIRE(r.ok());
  REQUIRE(r->animations[0].channels.size() == 3);
  CHECK(r->animations[0].channels[2].path == GltfTargetPath::kCameraProperty);
  const GltfAnimationPose pose = sample_gltf_animation(r.value(), 0, 1.5);
  REQUIRE(pose.cameras.size() == 1);
  CHECK(pose.cameras[0].values.yfov == doctest::Approx(1.5));  // the times accessor used as values

  json bad = j;
  bad["animations"][0]["channels"].push_back(pointer("/cameras/3/perspective/yfov"));
  expect_error(bad, ErrorCode::kOutOfRange, "animations[0].channels[2].target.extensions.KHR_animation_pointer.pointer",
               "camera 3");
  bad = j;
  bad["animations"][0]["channels"].push_back(pointer("/cameras/0/perspective/zfar"));  // absent: infinite
  expect_error(bad, ErrorCode::kOutOfRange, "animations[0].channels[2].target.extensions.KHR_animation_pointer.pointer", "no zfar");
  bad = j;
  bad["animations"][0]["channels"].push_back(pointer("/cameras/0/perspective/yfov"));
  bad["animations"][0]["channels"].push_back(pointer("/cameras/0/perspective/yfov"));
  expect_error(bad, ErrorCode::kDuplicateName, "animations[0].channels[3].target");
  bad = j;
  bad["animations"][0]["channels"].push_back(pointer("/nodes/0/translation"));  // same as channels[0]
  expect_error(bad, ErrorCode::kDuplicateName, "animations[0].channels[2].target");
  json warn = j;
  warn["animations"][0]["channels"].push_back(pointer("/materials/0/pbrMetallicRoughness/roughnessFactor"));
  Result<GltfDocument> w = load(warn);
  REQUIRE(w.ok());
  CHECK(w->animations[0].channels.size() == 2);
  CHECK_FALSE(w->warnings.empty());
}

TEST_CASE("cameras are validated") {
  json j = base();
  j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 0.05}}}}});
  expect_error(j, ErrorCode::kOutOfRange, "cameras[0].perspective.zfar");
  j["cameras"] = json::array({{{"type", "orthographic"}, {"orthographic", {{"xmag", 0.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10}}}}});
  expect_error(j, ErrorCode::kOutOfRange, "cameras[0].orthographic.xmag");
}

TEST_CASE("hostile containers and sizes") {
  // Depth bomb: refused before any recursive parser sees it.
  std::string deep = "{\"asset\":{\"version\":\"2.0\"},\"extras\":";
  for (int i = 0; i < 100000; ++i) deep += "[";
  Result<GltfDocument> r = read_gltf_memory(deep, "");
  CHECK(r.status().code() == ErrorCode::kLimitExceeded);
  // Size cap.
  GltfReadOptions small;
  small.max_file_bytes = 100;
  CHECK(read_gltf_memory(base().dump(), "", small).status().code() == ErrorCode::kLimitExceeded);
  // GLB header lies.
  std::string glb = "glTF";
  glb += std::string("\x02\x00\x00\x00\xff\x00\x00\x00", 8);
  glb += std::string(12, '\0');
  CHECK(read_gltf_memory(glb, "").status().location() == "glb");
  CHECK_FALSE(read_gltf_memory("", "").ok());
  CHECK_FALSE(read_gltf_memory("not json", "").ok());
  // Not a regular file, and a FIFO (must not hang).
  CHECK(read_gltf_file(PATHRAIL_TEST_DATA).status().code() == ErrorCode::kIoError);
  const std::string fifo = std::string(PATHRAIL_TEST_OUTPUT) + "/fifo.gltf";
  ::mkdir(PATHRAIL_TEST_OUTPUT, 0755);
  ::unlink(fifo.c_str());
  if (::mkfifo(fifo.c_str(), 0644) == 0) {
    CHECK(read_gltf_file(fifo).status().code() == ErrorCode::kIoError);
    ::unlink(fifo.c_str());
  }
}

TEST_CASE("external URIs cannot leave the asset folder") {
  const std::string dir = std::string(PATHRAIL_TEST_DATA) + "/gltf/InterpolationTest/glTF";
  json j = json::parse(oracle::slurp(dir + "/InterpolationTest.gltf"));
  CHECK(read_gltf_memory(j.dump(), dir).ok());
  GltfReadOptions no_files;
  no_files.allow_external_files = false;
  CHECK_FALSE(read_gltf_memory(j.dump(), dir, no_files).ok());
  for (const char* uri : {"../../../../../../../../etc/hostname", "/etc/hostname", "..%2F..%2F..%2Fetc%2Fhostname", "",
                          "../glTF/interpolation.bin"}) {
    json bad = j;
    bad["buffers"][0]["uri"] = uri;
    Result<GltfDocument> r = read_gltf_memory(bad.dump(), dir);
    INFO("uri '", uri, "': ", r.status().to_string());
    CHECK_FALSE(r.ok());
  }
  // A symlink inside the folder that points out of it.
  const std::string out = PATHRAIL_TEST_OUTPUT;
  ::mkdir(out.c_str(), 0755);
  const std::string box = out + "/sandbox";
  ::mkdir(box.c_str(), 0755);
  ::unlink((box + "/escape.bin").c_str());
  REQUIRE(::symlink((dir + "/interpolation.bin").c_str(), (box + "/escape.bin").c_str()) == 0);
  json link = j;
  link["buffers"][0]["uri"] = "escape.bin";
  CHECK_FALSE(read_gltf_memory(link.dump(), box).ok());
}

TEST_CASE("fuzz-style truncated and bit-flipped samples never crash") {
  const std::string data = std::string(PATHRAIL_TEST_DATA) + "/gltf/";
  const char* files[] = {"InterpolationTest/glTF-Binary/InterpolationTest.glb", "BoxAnimated/glTF-Binary/BoxAnimated.glb",
                         "AnimatedTriangle/glTF-Embedded/AnimatedTriangle.gltf", "SimpleMorph/glTF-Embedded/SimpleMorph.gltf",
                         "AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf", "RiggedSimple/glTF-Binary/RiggedSimple.glb",
                         "Cameras/glTF-Embedded/Cameras.gltf"};
  pathrail_test::Random rng(20240605);
  int runs = 0, accepted = 0;
  for (const char* f : files) {
    const std::string path = data + f;
    const std::string dir = path.substr(0, path.find_last_of('/'));
    const std::string bytes = oracle::slurp(path);
    const int n = pathrail_test::property_count(60);
    for (int i = 0; i < n; ++i) {
      // Truncation: always an error for GLB (the header length no longer matches).
      const std::size_t cut = static_cast<std::size_t>(rng() % bytes.size());
      Result<GltfDocument> t = read_gltf_memory(std::string_view(bytes).substr(0, cut), dir);
      if (bytes.compare(0, 4, "glTF") == 0) CHECK_FALSE(t.ok());
      // Bit flips: 1 to 8 random bits; anything may happen but a crash.
      std::string flipped = bytes;
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int k = 0; k < flips; ++k) flipped[rng() % flipped.size()] ^= static_cast<char>(1u << (rng() % 8));
      Result<GltfDocument> b = read_gltf_memory(flipped, dir);
      if (b.ok()) {
        ++accepted;
        for (std::size_t a = 0; a < b->animations.size(); ++a)
          for (double time : {-1.0, 0.0, 0.3, 1.0, 1e9}) (void)sample_gltf_animation(b.value(), a, time);
      }
      runs += 2;
    }
  }
  MESSAGE(runs, " fuzzed loads, ", accepted, " bit-flipped files still valid (and sampled)");
}
