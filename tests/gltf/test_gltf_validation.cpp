// The glTF structure rules checked before tinygltf (asset version, node trees, scenes, accessor
// bounds, cameras, animation names), every uri's errors at its object, and the budget on the
// external bytes read in total. Each rule has a good and a bad hand-made file; each budget is
// tried at its limit and one over. PATHRAIL_PRINT_ERRORS=1 prints every error seen.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include "bad_gltf_template.hpp"
#include "pathrail/gltf.hpp"

using namespace pathrail;
using nlohmann::json;

namespace {

const std::string kDir = std::string(PATHRAIL_TEST_OUTPUT) + "/validation";

Result<GltfDocument> load(const json& j, const GltfReadOptions& options = {}, const std::string& dir = "") {
  return read_gltf_memory(j.dump(), dir, options);
}

void expect_error(const json& j, ErrorCode code, const std::string& location, const std::string& message_part = "",
                  const GltfReadOptions& options = {}, const std::string& dir = "") {
  Result<GltfDocument> r = load(j, options, dir);
  INFO("got: ", r.status().to_string());
  REQUIRE_FALSE(r.ok());
  if (std::getenv("PATHRAIL_PRINT_ERRORS"))
    std::fprintf(stderr, "%s | %s | %s\n", error_code_name(r.status().code()), r.status().location().c_str(),
                 r.status().message().c_str());
  CHECK(error_code_name(r.status().code()) == std::string(error_code_name(code)));
  CHECK(r.status().location() == location);
  if (!message_part.empty()) CHECK(r.status().message().find(message_part) != std::string::npos);
}

// Loads; REQUIREs success; returns the warnings.
std::vector<std::string> expect_ok(const json& j, const GltfReadOptions& options = {}, const std::string& dir = "") {
  Result<GltfDocument> r = load(j, options, dir);
  INFO("got: ", r.status().to_string());
  REQUIRE(r.ok());
  return r->warnings;
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& start) {
  for (const std::string& w : warnings)
    if (w.rfind(start, 0) == 0) return true;
  return false;
}

json with_nodes(std::vector<std::vector<int>> children) {
  json j = gltf_bad::base();
  for (std::size_t i = 0; i < children.size(); ++i)
    if (!children[i].empty()) j["nodes"][i]["children"] = children[i];
  return j;
}

std::string write_file(const std::string& name, const std::string& bytes) {
  ::mkdir(PATHRAIL_TEST_OUTPUT, 0755);
  ::mkdir(kDir.c_str(), 0755);
  const std::string path = kDir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f);
  REQUIRE(std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size());
  std::fclose(f);
  return path;
}

// The template's buffer, as bytes.
std::string template_bin() {
  const json j = gltf_bad::base();
  const std::string uri = j["buffers"][0]["uri"].get<std::string>();
  const std::string payload = uri.substr(uri.find(',') + 1);
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : payload) {
    const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = std::strchr(t, c);
    if (c == '=' || !p) break;
    v = (v << 6) | static_cast<unsigned>(p - t);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((v >> bits) & 0xff));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("asset.version must be 2.x and asset.minVersion at most 2.0") {
  expect_ok(gltf_bad::base());
  json j = gltf_bad::base();
  j.erase("asset");
  expect_error(j, ErrorCode::kMissingField, "asset");
  j["asset"] = json::object();
  expect_error(j, ErrorCode::kMissingField, "asset.version");
  j["asset"] = "2.0";
  expect_error(j, ErrorCode::kWrongType, "asset");
  for (const char* v : {"1.0", "3.0", "0.9", "20.0"}) {
    j["asset"] = {{"version", v}};
    expect_error(j, ErrorCode::kUnsupported, "asset.version", "not supported");
  }
  for (const char* v : {"2", "2.", ".0", "2.0.1", "v2.0", "2.x", "", " 2.0"}) {
    j["asset"] = {{"version", v}};
    expect_error(j, ErrorCode::kParseError, "asset.version", "MAJOR.MINOR");
  }
  j["asset"] = {{"version", 2.0}};
  expect_error(j, ErrorCode::kWrongType, "asset.version");
  // A newer 2.x loads as 2.0 (with a warning) unless minVersion asks for more.
  j["asset"] = {{"version", "2.1"}};
  CHECK(has_warning(expect_ok(j), "asset.version: "));
  j["asset"] = {{"version", "2.1"}, {"minVersion", "2.1"}};
  expect_error(j, ErrorCode::kUnsupported, "asset.minVersion", "2.1");
  j["asset"] = {{"version", "2.0"}, {"minVersion", "2.0"}};
  expect_ok(j);
  j["asset"] = {{"version", "2.0"}, {"minVersion", "2.1"}};
  expect_error(j, ErrorCode::kOutOfRange, "asset.minVersion", "greater than asset.version");
  j["asset"] = {{"version", "2.0"}, {"minVersion", "2"}};
  expect_error(j, ErrorCode::kParseError, "asset.minVersion");
}

TEST_CASE("nodes form disjoint strict trees") {
  expect_ok(with_nodes({{1, 2}}));
  expect_ok(with_nodes({{1}, {2}}));
  expect_error(with_nodes({{0}}), ErrorCode::kOutOfRange, "nodes[0].children[0]", "lists itself");
  expect_error(with_nodes({{}, {2, 1}}), ErrorCode::kOutOfRange, "nodes[1].children[1]", "lists itself");
  expect_error(with_nodes({{2}, {2}}), ErrorCode::kOutOfRange, "nodes[1].children[0]", "already a child of nodes[0]");
  expect_error(with_nodes({{1, 1}}), ErrorCode::kDuplicateName, "nodes[0].children[1]", "listed twice");
  expect_error(with_nodes({{1}, {2}, {0}}), ErrorCode::kOutOfRange, "nodes[2].children[0]",
               "node 0 is its own ancestor (cycle 0 -> 1 -> 2 -> 0");
  expect_error(with_nodes({{}, {2}, {1}}), ErrorCode::kOutOfRange, "nodes[2].children[0]", "cycle 1 -> 2 -> 1");
  expect_error(with_nodes({{7}}), ErrorCode::kOutOfRange, "nodes[0].children[0]", "node 7 does not exist (3 nodes)");
  json j = gltf_bad::base();
  j["nodes"][0]["children"] = {-1};
  expect_error(j, ErrorCode::kWrongType, "nodes[0].children[0]");
  j["nodes"][0]["children"] = 1;
  expect_error(j, ErrorCode::kWrongType, "nodes[0].children");
  // A long cycle among many nodes, behind a tree that is fine.
  j = gltf_bad::base();
  j.erase("animations");
  j["nodes"] = json::array();
  const int n = 2000;
  for (int i = 0; i < n; ++i) j["nodes"].push_back({{"children", json::array({(i + 1) % n})}});
  j["nodes"].push_back(json::object());
  expect_error(j, ErrorCode::kOutOfRange, "nodes[1999].children[0]", "(2000 nodes)");
}

TEST_CASE("scenes name existing root nodes, once") {
  json j = with_nodes({{1}});
  j["scenes"] = json::array({{{"nodes", {0, 2}}}});
  j["scene"] = 0;
  expect_ok(j);
  j["scenes"][0]["nodes"] = {0, 5};
  expect_error(j, ErrorCode::kOutOfRange, "scenes[0].nodes[1]", "node 5 does not exist");
  j["scenes"][0]["nodes"] = {1};
  expect_error(j, ErrorCode::kOutOfRange, "scenes[0].nodes[0]", "not a root node (it is a child of nodes[0])");
  j["scenes"][0]["nodes"] = {2, 2};
  expect_error(j, ErrorCode::kDuplicateName, "scenes[0].nodes[1]");
  j["scenes"][0]["nodes"] = {0};
  j["scene"] = 1;
  expect_error(j, ErrorCode::kOutOfRange, "scene", "scene 1 does not exist (1 scenes)");
  j.erase("scenes");
  expect_error(j, ErrorCode::kOutOfRange, "scene");
}

TEST_CASE("accessor min and max: one number per component, min <= max") {
  json j = gltf_bad::base();
  j["accessors"][1]["min"] = {0, 0, 0};
  j["accessors"][1]["max"] = {2, 1, 0};
  expect_ok(j);
  json bad = j;
  bad["accessors"][0]["min"] = {3};  // animation input: min above max
  expect_error(bad, ErrorCode::kOutOfRange, "accessors[0].min[0]", "3 is greater than max[0] = 2");
  bad = j;
  bad["accessors"][1]["max"] = {2, -1, 0};  // any accessor
  expect_error(bad, ErrorCode::kOutOfRange, "accessors[1].min[1]", "greater than max[1]");
  bad = j;
  bad["accessors"][1]["min"] = {0, 0};
  expect_error(bad, ErrorCode::kBadCount, "accessors[1].min", "2 numbers for a VEC3 accessor");
  bad = j;
  bad["accessors"][0]["max"] = {"2"};
  expect_error(bad, ErrorCode::kWrongType, "accessors[0].max[0]");
  bad = j;
  bad["accessors"][0]["max"] = 2;
  expect_error(bad, ErrorCode::kWrongType, "accessors[0].max");
}

TEST_CASE("camera fields: MUST rules are errors, SHOULD rules warnings") {
  json j = gltf_bad::base();
  const auto perspective = [&](json p) {
    json c = j;
    c["cameras"] = json::array({{{"type", "perspective"}, {"perspective", p}}});
    return c;
  };
  const auto orthographic = [&](json o) {
    json c = j;
    c["cameras"] = json::array({{{"type", "orthographic"}, {"orthographic", o}}});
    return c;
  };
  expect_ok(perspective({{"yfov", 0.8}, {"znear", 0.1}}));
  expect_ok(perspective({{"yfov", 3.1}, {"znear", 0.1}, {"zfar", 100}, {"aspectRatio", 1.5}}));
  for (double yfov : {0.0, -0.5})
    expect_error(perspective({{"yfov", yfov}, {"znear", 0.1}}), ErrorCode::kOutOfRange, "cameras[0].perspective.yfov", "> 0");
  for (double yfov : {3.14159265358979323846, 4.0})
    CHECK(has_warning(expect_ok(perspective({{"yfov", yfov}, {"znear", 0.1}})), "cameras[0].perspective.yfov: "));
  expect_error(perspective({{"znear", 0.1}}), ErrorCode::kMissingField, "cameras[0].perspective.yfov");
  expect_error(perspective({{"yfov", "wide"}, {"znear", 0.1}}), ErrorCode::kWrongType, "cameras[0].perspective.yfov");
  expect_error(perspective({{"yfov", 0.8}}), ErrorCode::kMissingField, "cameras[0].perspective.znear");
  expect_error(perspective({{"yfov", 0.8}, {"znear", 0.0}}), ErrorCode::kOutOfRange, "cameras[0].perspective.znear");
  for (double a : {0.0, -1.0})
    expect_error(perspective({{"yfov", 0.8}, {"znear", 0.1}, {"aspectRatio", a}}), ErrorCode::kOutOfRange,
                 "cameras[0].perspective.aspectRatio");
  for (double f : {0.1, 0.05, 0.0})
    expect_error(perspective({{"yfov", 0.8}, {"znear", 0.1}, {"zfar", f}}), ErrorCode::kOutOfRange,
                 "cameras[0].perspective.zfar", "greater than znear");

  expect_ok(orthographic({{"xmag", 1}, {"ymag", 1}, {"znear", 0}, {"zfar", 10}}));
  CHECK(has_warning(expect_ok(orthographic({{"xmag", -1}, {"ymag", 1}, {"znear", 0}, {"zfar", 10}})),
                    "cameras[0].orthographic.xmag: "));
  expect_error(orthographic({{"xmag", 1}, {"ymag", 0}, {"znear", 0}, {"zfar", 10}}), ErrorCode::kOutOfRange,
               "cameras[0].orthographic.ymag", "zero");
  expect_error(orthographic({{"xmag", 1}, {"ymag", 1}, {"znear", -0.5}, {"zfar", 10}}), ErrorCode::kOutOfRange,
               "cameras[0].orthographic.znear");
  expect_error(orthographic({{"xmag", 1}, {"ymag", 1}, {"znear", 2}, {"zfar", 2}}), ErrorCode::kOutOfRange,
               "cameras[0].orthographic.zfar");
  expect_error(orthographic({{"xmag", 1}, {"ymag", 1}, {"znear", 0}, {"zfar", 0}}), ErrorCode::kOutOfRange,
               "cameras[0].orthographic.zfar");
  expect_error(orthographic({{"xmag", 1}, {"ymag", 1}, {"znear", 0}}), ErrorCode::kMissingField,
               "cameras[0].orthographic.zfar");

  json c = j;
  c["cameras"] = json::array({{{"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
  expect_error(c, ErrorCode::kMissingField, "cameras[0].type");
  c["cameras"][0]["type"] = "fisheye";
  expect_error(c, ErrorCode::kUnknownValue, "cameras[0].type");
  c["cameras"][0]["type"] = "orthographic";
  expect_error(c, ErrorCode::kWrongType, "cameras[0].perspective", "must not define");
  c["cameras"] = json::array({{{"type", "perspective"}}});
  expect_error(c, ErrorCode::kMissingField, "cameras[0].perspective");
}

TEST_CASE("a repeated animation name is a warning and picks no animation by that name") {
  json j = gltf_bad::base();
  j["animations"][0]["name"] = "walk";
  j["animations"].push_back(j["animations"][0]);
  j["animations"].push_back(j["animations"][0]);
  j["animations"][2]["name"] = "run";
  Result<GltfDocument> r = load(j);
  REQUIRE(r.ok());
  CHECK(has_warning(r->warnings, "animations[1].name: 'walk' is also the name of animations[0]"));
  CHECK(r->find_animation("walk") == -1);
  CHECK(r->animations_named("walk") == std::vector<std::size_t>{0, 1});
  CHECK(r->find_animation("run") == 2);
  CHECK(r->find_animation("1") == 1);
  j["animations"][1]["name"] = "walk2";
  Result<GltfDocument> unique = load(j);
  REQUIRE(unique.ok());
  CHECK(unique->warnings.empty());
  CHECK(unique->find_animation("walk") == 0);
}

TEST_CASE("every refused uri names its object") {
  const std::string bin = template_bin();
  write_file("anim.bin", bin);
  json j = gltf_bad::base();
  j["buffers"][0]["uri"] = "anim.bin";
  expect_ok(j, {}, kDir);
  json bad = j;
  bad["buffers"].push_back({{"byteLength", 4}, {"uri", "missing.bin"}});
  expect_error(bad, ErrorCode::kIoError, "buffers[1].uri", "file not found: missing.bin", {}, kDir);
  bad = j;
  bad["buffers"][0]["uri"] = "../validation/anim.bin";
  expect_error(bad, ErrorCode::kIoError, "buffers[0].uri", "climbs out of the asset folder", {}, kDir);
  bad["buffers"][0]["uri"] = "";
  expect_error(bad, ErrorCode::kIoError, "buffers[0].uri", "the uri is empty", {}, kDir);
  bad["buffers"][0]["uri"] = "anim%2Ebin";  // percent-decoded as tinygltf does
  expect_ok(bad, {}, kDir);
  ::mkdir((kDir + "/folder.bin").c_str(), 0755);
  bad["buffers"][0]["uri"] = "folder.bin";
  expect_error(bad, ErrorCode::kIoError, "buffers[0].uri", "not a regular file: folder.bin", {}, kDir);
  ::unlink((kDir + "/out.bin").c_str());
  if (::symlink("/etc/hostname", (kDir + "/out.bin").c_str()) == 0) {
    bad["buffers"][0]["uri"] = "out.bin";
    expect_error(bad, ErrorCode::kIoError, "buffers[0].uri", "resolves outside the asset folder", {}, kDir);
  }
  bad = j;
  bad["buffers"][0]["byteLength"] = bin.size() + 4;
  expect_error(bad, ErrorCode::kBadCount, "buffers[0].byteLength", "anim.bin has " + std::to_string(bin.size()) + " bytes", {},
               kDir);
  GltfReadOptions no_files;
  no_files.allow_external_files = false;
  expect_error(j, ErrorCode::kIoError, "buffers[0].uri", "external files are not allowed", no_files, kDir);
  expect_error(j, ErrorCode::kIoError, "buffers[0].uri", "external files are not allowed", {}, "");
  // Images are never read: a bad one is a warning at its object, a good one is not opened.
  json image = j;
  image["images"] = json::array({{{"uri", "missing.png"}}, {{"uri", "../../x.png"}}, {{"uri", "anim.bin"}}});
  const std::vector<std::string> warnings = expect_ok(image, {}, kDir);
  CHECK(has_warning(warnings, "images[0].uri: file not found: missing.png"));
  CHECK(has_warning(warnings, "images[1].uri: refused: ../../x.png climbs out"));
  CHECK_FALSE(has_warning(warnings, "images[2]"));
}

TEST_CASE("limit: external bytes in total, at the limit and one byte over") {
  const std::string bin = template_bin();
  write_file("total.bin", bin);
  json j = gltf_bad::base();
  j["buffers"][0]["uri"] = "total.bin";
  for (int i = 0; i < 2; ++i) j["buffers"].push_back(j["buffers"][0]);  // one file, three buffers
  GltfReadOptions options;
  options.max_total_external_bytes = 3 * bin.size();
  expect_ok(j, options, kDir);
  options.max_total_external_bytes = 3 * bin.size() - 1;
  expect_error(j, ErrorCode::kLimitExceeded, "buffers[2].uri",
               "more than the total limit of " + std::to_string(3 * bin.size() - 1), options, kDir);
  // Each file is still capped on its own.
  options = {};
  options.max_external_bytes = bin.size() - 1;
  expect_error(j, ErrorCode::kLimitExceeded, "buffers[0].uri", "more than the limit of " + std::to_string(bin.size() - 1),
               options, kDir);

  // data: URIs decoded count too (the template's buffer is one).
  const json embedded = gltf_bad::base();
  options = {};
  options.max_total_external_bytes = bin.size();
  expect_ok(embedded, options);
  options.max_total_external_bytes = bin.size() - 1;
  expect_error(embedded, ErrorCode::kLimitExceeded, "buffers[0].uri", "the data: URI", options);
  json both = embedded;
  both["buffers"].push_back({{"byteLength", bin.size()}, {"uri", "total.bin"}});
  options.max_total_external_bytes = 2 * bin.size();
  expect_ok(both, options, kDir);
  options.max_total_external_bytes = 2 * bin.size() - 1;
  expect_error(both, ErrorCode::kLimitExceeded, "buffers[1].uri", "total.bin", options, kDir);
}

TEST_CASE("60 buffers naming one 48 MiB file are refused by the default total before anything is read") {
  const std::string path = write_file("big.bin", "");
  const std::size_t size = std::size_t{48} << 20;
  REQUIRE(::truncate(path.c_str(), static_cast<off_t>(size)) == 0);  // sparse: nothing written
  json j = gltf_bad::base();
  for (int i = 0; i < 60; ++i) j["buffers"].push_back({{"byteLength", size}, {"uri", "big.bin"}});
  // 1 data: URI + 5 x 48 MiB fit in 256 MiB; the sixth copy does not.
  expect_error(j, ErrorCode::kLimitExceeded, "buffers[6].uri", "more than the total limit of 268435456", {}, kDir);
  ::unlink(path.c_str());
}
