// The glTF rows of docs/bad-input.md that test_gltf_bad.cpp does not already cover: hostile GLB
// containers built byte by byte, data: URIs, duplicate keys, the remaining accessor and sampler
// rules, every GltfReadOptions limit at its value and one over, and exports to places that cannot
// be written. Each case checks the code and the exact location. PATHRAIL_PRINT_ERRORS=1 prints
// every error seen ("code | location | message"), which is where the catalogue's messages come from.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <dirent.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include "bad_gltf_template.hpp"
#include "oracle.hpp"
#include "pathrail/gltf.hpp"
#include "pathrail/json.hpp"

using namespace pathrail;
using nlohmann::json;

namespace {

const std::string kOut = std::string(PATHRAIL_TEST_OUTPUT) + "/catalogue";

void print_error(const Status& s) {
  if (std::getenv("PATHRAIL_PRINT_ERRORS"))
    std::fprintf(stderr, "%s | %s | %s\n", error_code_name(s.code()), s.location().c_str(), s.message().c_str());
}

// What a failing case saw (a plain struct, so callers may ignore it, unlike the [[nodiscard]] Status).
struct Seen {
  Status status;
  const std::string& message() const { return status.message(); }
};

// REQUIREs failure and CHECKs the code, the exact location and (when given) a part of the message.
Seen expect_failure(const Result<GltfDocument>& r, ErrorCode code, const std::string& location,
                      const std::string& message_part = "") {
  INFO("got: ", r.status().to_string());
  REQUIRE_FALSE(r.ok());
  print_error(r.status());
  CHECK(error_code_name(r.status().code()) == std::string(error_code_name(code)));
  CHECK(r.status().location() == location);
  if (!message_part.empty()) CHECK(r.status().message().find(message_part) != std::string::npos);
  return {r.status()};
}

Seen expect_error(const json& j, ErrorCode code, const std::string& location, const std::string& message_part = "",
                    const GltfReadOptions& options = {}) {
  return expect_failure(read_gltf_memory(j.dump(), "", options), code, location, message_part);
}

void expect_ok(const std::string& bytes, const GltfReadOptions& options = {}, const std::string& dir = "") {
  Result<GltfDocument> r = read_gltf_memory(bytes, dir, options);
  INFO("got: ", r.status().to_string());
  CHECK(r.ok());
}

std::string unbase64(const std::string& text) {
  std::string out;
  unsigned value = 0;
  int bits = 0;
  for (char c : text) {
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(digits, c);
    if (c == '=' || c == '\0' || !at) break;
    value = (value << 6) | static_cast<unsigned>(at - digits);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((value >> bits) & 0xFFu));
    }
  }
  return out;
}

void put_u32(std::string* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

constexpr std::uint32_t kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;

// A GLB container whose every field can be set wrong: the header's magic, version and length (0:
// the real total), and each chunk's declared length (-1: its real length) and type.
struct Glb {
  std::string magic = "glTF";
  std::uint32_t version = 2;
  std::uint32_t length = 0;
  std::string json_text;
  std::int64_t json_length = -1;
  std::uint32_t json_type = kJsonChunk;
  bool pad_json = true;
  bool has_bin = true;
  std::string bin;
  std::int64_t bin_length = -1;

  std::string bytes() const {
    std::string j = json_text;
    if (pad_json)
      while (j.size() % 4) j.push_back(' ');
    std::string b = bin;
    while (b.size() % 4) b.push_back('\0');
    std::string body;
    put_u32(&body, static_cast<std::uint32_t>(json_length < 0 ? static_cast<std::int64_t>(j.size()) : json_length));
    put_u32(&body, json_type);
    body += j;
    if (has_bin) {
      put_u32(&body, static_cast<std::uint32_t>(bin_length < 0 ? static_cast<std::int64_t>(b.size()) : bin_length));
      put_u32(&body, kBinChunk);
      body += b;
    }
    std::string out = magic.substr(0, 4);
    put_u32(&out, version);
    put_u32(&out, length ? length : static_cast<std::uint32_t>(12 + body.size()));
    return out + body;
  }
};

// The bad-input template as a GLB: its buffer moved from the data: URI into the BIN chunk.
Glb glb_template() {
  json j = gltf_bad::base();
  const std::string uri = j["buffers"][0]["uri"].get<std::string>();
  Glb g;
  g.bin = unbase64(uri.substr(uri.find(',') + 1));
  j["buffers"][0].erase("uri");
  g.json_text = j.dump();
  return g;
}

// The template with `extras` nested so that its deepest container is at `depth` (top level = 1).
std::string nested_gltf(int depth) {
  json j = gltf_bad::base();
  j.erase("extras");
  std::string text = j.dump();
  text.pop_back();  // the closing brace
  const std::size_t inner = static_cast<std::size_t>(depth - 1);
  return text + ",\"extras\":" + std::string(inner, '[') + std::string(inner, ']') + "}";
}

// Location of the container one level past `limit` in nested_gltf(limit + 1).
std::string too_deep(int limit) {
  std::string location = "extras";
  for (int i = 1; i < limit; ++i) location += "[0]";
  return location;
}

// The template with `keys` keys on sampler 0 (times 0, 1, ...; translation along x).
json with_keys(std::size_t keys) {
  std::vector<float> times(keys), translations(3 * keys, 0.0f);
  for (std::size_t k = 0; k < keys; ++k) {
    times[k] = static_cast<float>(k);
    translations[3 * k] = static_cast<float>(k);
  }
  std::string bin;
  gltf_bad::put(&bin, times);
  gltf_bad::put(&bin, translations);
  json j = gltf_bad::base();
  j["buffers"].push_back({{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + gltf_bad::b64(bin)}});
  j["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 4 * keys}});
  j["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 4 * keys}, {"byteLength", 12 * keys}});
  const std::size_t views = j["bufferViews"].size();
  j["accessors"].push_back({{"bufferView", views - 2}, {"componentType", 5126}, {"count", keys}, {"type", "SCALAR"},
                            {"min", {0.0}}, {"max", {static_cast<double>(keys - 1)}}});
  j["accessors"].push_back({{"bufferView", views - 1}, {"componentType", 5126}, {"count", keys}, {"type", "VEC3"}});
  const std::size_t accessors = j["accessors"].size();
  j["animations"][0]["samplers"][0]["input"] = accessors - 2;
  j["animations"][0]["samplers"][0]["output"] = accessors - 1;
  return j;
}

std::string write_file(const std::string& name, const std::string& bytes) {
  ::mkdir(PATHRAIL_TEST_OUTPUT, 0755);
  ::mkdir(kOut.c_str(), 0755);
  const std::string path = kOut + "/" + name;
  FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size());
  std::fclose(f);
  return path;
}

// Names in `dir` (without . and ..), to prove a failed write leaves nothing behind.
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d))
      if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) names.push_back(e->d_name);
    ::closedir(d);
  }
  return names;
}

RailSet one_rail() {
  RawPath path;
  path.name = "p";
  path.kind = PathKind::kLinear;
  path.points = {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}};
  RawRail rail;
  rail.name = "r";
  rail.path = "p";
  Result<RailSet> set = build_rail_set({path}, {rail});
  INFO(set.status().to_string());
  REQUIRE(set.ok());
  return std::move(set).value();
}

}  // namespace

TEST_SUITE("GltfCatalogue") {
  TEST_CASE("glb: the template is valid as a GLB, and every header and chunk field is checked") {
    expect_ok(glb_template().bytes());
    Glb g = glb_template();
    g.magic = "glTX";  // not GLB, so read as JSON text, which it is not: its header has NUL bytes
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kParseError, "", "syntax error at byte 6: a NUL byte (offset 5)");
    g = glb_template();
    g.version = 1;
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kUnsupported, "glb", "version 1, expected 2");
    g = glb_template();
    g.length = static_cast<std::uint32_t>(g.bytes().size() + 4);
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kParseError, "glb", "header length");
    g = glb_template();
    g.json_length = 1 << 20;
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kParseError, "glb", "JSON chunk's length runs past");
    g = glb_template();
    g.json_length = 0;
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kParseError, "glb", "JSON chunk's length");
    g = glb_template();
    g.json_type = kBinChunk;
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kParseError, "glb", "first chunk is not JSON");
    g = glb_template();
    g.bin_length = 1 << 20;
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kParseError, "glb", "BIN chunk's length runs past");
    expect_failure(read_gltf_memory(std::string("glTF\x02\x00\x00\x00", 8), ""), ErrorCode::kParseError, "glb",
                   "shorter than a GLB header");
  }

  TEST_CASE("a NUL byte in the .gltf text or the GLB JSON chunk is kParseError at its byte offset") {
    // .gltf text: after the document (nlohmann would stop there and accept it) and inside it.
    std::string text = gltf_bad::base().dump();
    const std::size_t end = text.size();
    expect_ok(text);
    const Seen after = expect_failure(read_gltf_memory(text + std::string(1, '\0') + "junk", ""), ErrorCode::kParseError, "");
    CHECK(after.message().find("byte " + std::to_string(end + 1) + ": a NUL byte (offset " + std::to_string(end) + ")") !=
          std::string::npos);
    const std::size_t inside = text.find("\"asset\"");
    text[inside + 1] = '\0';
    const Seen in = expect_failure(read_gltf_memory(text, ""), ErrorCode::kParseError, "");
    CHECK(in.message().find("(offset " + std::to_string(inside + 1) + ")") != std::string::npos);

    // GLB: offsets in the file (the chunk starts at byte 20). Trailing zeros as the last 1 to 3
    // bytes of the chunk are padding; anything else is an error.
    Glb g = glb_template();
    expect_ok(g.bytes());
    Glb padded = g;
    padded.pad_json = false;
    while (padded.json_text.size() % 4 != 3) padded.json_text.push_back(' ');
    padded.json_text.push_back('\0');
    expect_ok(padded.bytes());
    Glb bad = g;
    const std::size_t at = bad.json_text.find("\"asset\"") + 1;
    bad.json_text[at] = '\0';
    const Seen glb = expect_failure(read_gltf_memory(bad.bytes(), ""), ErrorCode::kParseError, "glb");
    CHECK(glb.message().find("JSON chunk: syntax error at byte " + std::to_string(20 + at + 1) + ": a NUL byte (offset " +
                             std::to_string(20 + at) + ")") != std::string::npos);
    Glb tail = g;
    tail.pad_json = false;
    while (tail.json_text.size() % 4 != 0) tail.json_text.push_back(' ');
    tail.json_text += std::string(4, '\0');  // four zeros: more than padding
    expect_failure(read_gltf_memory(tail.bytes(), ""), ErrorCode::kParseError, "glb", "a NUL byte");
  }

  TEST_CASE("glb: chunks must start and end on 4-byte boundaries") {
    Glb g = glb_template();
    g.pad_json = false;
    g.json_text += "  ";  // make the unpadded length odd whatever the dump's size
    if (g.json_text.size() % 4 == 0) g.json_text += " ";
    expect_failure(read_gltf_memory(g.bytes(), ""), ErrorCode::kParseError, "glb", "multiple of 4");
  }

  TEST_CASE("glb: a buffer of byteLength 0 next to a BIN chunk is an error, not an exception") {
    Glb g = glb_template();
    json j = json::parse(g.json_text);
    j["buffers"][0]["byteLength"] = 0;
    g.json_text = j.dump();
    Result<GltfDocument> r = read_gltf_memory(g.bytes(), "");
    INFO(r.status().to_string());
    REQUIRE_FALSE(r.ok());
    print_error(r.status());
    CHECK(r.status().location() == "buffers[0].byteLength");
  }

  TEST_CASE("data: URIs: wrong media type, bad base64, decoded size unlike byteLength") {
    const json j = gltf_bad::base();
    const std::string uri = j["buffers"][0]["uri"].get<std::string>();
    const std::string payload = uri.substr(uri.find(',') + 1);
    json bad = j;
    bad["buffers"][0]["uri"] = "data:text/plain;base64," + payload;
    expect_error(bad, ErrorCode::kUnsupported, "buffers[0].uri", "media type");
    bad = j;
    bad["buffers"][0]["uri"] = "data:application/octet-stream;base64," + payload.substr(0, 8) + "!!!!" + payload.substr(12);
    expect_error(bad, ErrorCode::kParseError, "buffers[0].uri", "base64");
    bad = j;
    bad["buffers"][0]["uri"] = "data:application/octet-stream," + payload;  // not base64-encoded
    expect_error(bad, ErrorCode::kUnsupported, "buffers[0].uri", "base64");
    bad = j;
    bad["buffers"][0]["byteLength"] = j["buffers"][0]["byteLength"].get<std::size_t>() + 4;
    expect_error(bad, ErrorCode::kBadCount, "buffers[0].byteLength", "decodes to");
    bad = j;
    bad["buffers"][0]["byteLength"] = 1000000000;  // a huge declared size never allocates it
    expect_error(bad, ErrorCode::kBadCount, "buffers[0].byteLength", "decodes to");
    bad = j;
    bad["buffers"][0]["uri"] = "data:application/gltf-buffer;base64," + payload;  // the other allowed type
    expect_ok(bad.dump());
  }

  TEST_CASE("a key repeated in one object is kDuplicateName at that key") {
    std::string text = gltf_bad::base().dump();
    const std::string needle = "\"nodes\":[{\"name\":\"a\"}";
    const std::size_t at = text.find(needle);
    REQUIRE(at != std::string::npos);
    text.replace(at, needle.size(), "\"nodes\":[{\"name\":\"a\",\"name\":\"b\"}");
    expect_failure(read_gltf_memory(text, ""), ErrorCode::kDuplicateName, "nodes[0].name", "duplicate key");
  }

  TEST_CASE("accessors: a bufferView index past the end, float marked normalized, NaN output") {
    json j = gltf_bad::base();
    j["accessors"][1]["bufferView"] = 99;
    Result<GltfDocument> r = read_gltf_memory(j.dump(), "");
    INFO(r.status().to_string());
    REQUIRE_FALSE(r.ok());
    print_error(r.status());
    CHECK(r.status().location() == "accessors[1].bufferView");
    j = gltf_bad::base();
    j["accessors"][1]["normalized"] = true;
    expect_error(j, ErrorCode::kWrongType, "animations[0].samplers[0].output", "normalized float");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    expect_error(gltf_bad::base({0, 1, 2}, {0, 0, 0, 1, nan, 0, 2, 1, 0}), ErrorCode::kNotFinite,
                 "animations[0].samplers[0].output", "value 1 is not finite");
    expect_error(gltf_bad::base({0, 1, 2}, {0, 0, 0, 1, 0, 0, 2, 1, 0}, {0, 0, 0, 0, 0, 0.70710677f, 0, 0.70710677f, 0, 1, 0, 0}),
                 ErrorCode::kOutOfRange, "animations[0].samplers[1].output", "rotation at key 0");
  }

  TEST_CASE("an unknown required extension is kUnsupported; one only used is accepted") {
    json j = gltf_bad::base();
    j["extensionsUsed"] = {"EXT_pathrail_bogus"};
    j["extensionsRequired"] = {"EXT_pathrail_bogus"};
    expect_error(j, ErrorCode::kUnsupported, "extensionsRequired", "EXT_pathrail_bogus is not supported");
    j.erase("extensionsRequired");
    expect_ok(j.dump());
  }

  TEST_CASE("limit: file size, in memory and on disk, at the limit and one byte over") {
    const std::string text = gltf_bad::base().dump();
    GltfReadOptions options;
    options.max_file_bytes = text.size();
    expect_ok(text, options);
    options.max_file_bytes = text.size() - 1;
    expect_failure(read_gltf_memory(text, "", options), ErrorCode::kLimitExceeded, "", "more than the limit");
    const std::string file = write_file("limit.gltf", text);
    options.max_file_bytes = text.size();
    CHECK(read_gltf_file(file, options).ok());
    options.max_file_bytes = text.size() - 1;
    // An error about the file itself is located at the file (pathrail/import.hpp); the message does
    // not repeat its name, and to_string() reads as before.
    const Seen s = expect_failure(read_gltf_file(file, options), ErrorCode::kLimitExceeded, file);
    CHECK(s.message() == std::to_string(text.size()) + " bytes, more than the limit of " + std::to_string(text.size() - 1));
    CHECK(s.status.to_string() == file + ": " + s.message());
  }

  TEST_CASE("limit: JSON nesting, 64 is read and 65 is kLimitExceeded, also for a smaller limit") {
    expect_ok(nested_gltf(64));
    expect_failure(read_gltf_memory(nested_gltf(65), ""), ErrorCode::kLimitExceeded, too_deep(64), "deeper than 64");
    GltfReadOptions options;
    options.max_json_depth = 8;
    expect_ok(nested_gltf(8), options);
    expect_failure(read_gltf_memory(nested_gltf(9), "", options), ErrorCode::kLimitExceeded, too_deep(8), "deeper than 8");
  }

  TEST_CASE("limit: keys per sampler at the limit and one over") {
    GltfReadOptions options;
    options.max_keys = 5;
    expect_ok(with_keys(5).dump(), options);
    const Seen s = expect_error(with_keys(6), ErrorCode::kLimitExceeded, "animations[0].samplers[0].input", "more than 5", options);
    CHECK(s.message().find("6 elements") != std::string::npos);
  }

  TEST_CASE("limit: external buffer size at the limit and one byte over") {
    const json j = gltf_bad::base();
    const std::string uri = j["buffers"][0]["uri"].get<std::string>();
    const std::string bin = unbase64(uri.substr(uri.find(',') + 1));
    write_file("limit.bin", bin);
    json external = j;
    external["buffers"][0]["uri"] = "limit.bin";
    GltfReadOptions options;
    options.max_external_bytes = bin.size();
    expect_ok(external.dump(), options, kOut);
    options.max_external_bytes = bin.size() - 1;
    expect_failure(read_gltf_memory(external.dump(), kOut, options), ErrorCode::kLimitExceeded, "buffers[0].uri",
                   "more than the limit of " + std::to_string(bin.size() - 1));
  }

  TEST_CASE("export to a missing folder, a read-only folder or a folder's name is kIoError and leaves no file") {
    const RailSet set = one_rail();
    ::mkdir(PATHRAIL_TEST_OUTPUT, 0755);
    ::mkdir(kOut.c_str(), 0755);
    Status s = write_gltf_file(set, kOut + "/no/such/folder/out.glb");
    print_error(s);
    CHECK(s.code() == ErrorCode::kIoError);
    CHECK(s.message().find("out.glb") != std::string::npos);

    const std::string folder = kOut + "/is_a_folder.glb";
    ::mkdir(folder.c_str(), 0755);
    s = write_gltf_file(set, folder);
    print_error(s);
    CHECK(s.code() == ErrorCode::kIoError);
    struct stat st;
    REQUIRE(::stat(folder.c_str(), &st) == 0);
    CHECK(S_ISDIR(st.st_mode));

    const std::string locked = kOut + "/read_only";
    ::mkdir(locked.c_str(), 0755);
    REQUIRE(::chmod(locked.c_str(), 0555) == 0);
    if (::geteuid() != 0) {  // root writes anywhere
      s = write_gltf_file(set, locked + "/out.gltf");
      print_error(s);
      CHECK(s.code() == ErrorCode::kIoError);
      CHECK(listing(locked).empty());
    }
    ::chmod(locked.c_str(), 0755);
    for (const std::string& name : listing(kOut)) CHECK(name.find(".tmp") == std::string::npos);
  }
}
