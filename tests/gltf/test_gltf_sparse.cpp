// Sparse accessors (glTF 2.0 3.6.2.3) in animation data: the decoded values are the base (the
// bufferView's elements, or zeros without one) with the sparse substitutions, sampled like any
// other; and every rule of the sparse object is an error naming it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "pathrail/gltf.hpp"
#include "sparse_files.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using nlohmann::json;
using gltf_sparse::base_translations;
using gltf_sparse::Buffer;
using gltf_sparse::bytes_of;
using gltf_sparse::sparse_doc;

namespace {

Result<GltfDocument> load(const json& j) { return read_gltf_memory(j.dump(), ""); }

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

// The spec's meaning of sparse_doc: the base (e, 2e, -e) (or zeros), element indices[i] replaced
// by values[3i .. 3i+2].
std::vector<double> expected_values(const std::vector<std::uint32_t>& indices, const std::vector<float>& values, bool with_base) {
  std::vector<double> out(15, 0.0);
  if (with_base) {
    const std::vector<float> b = base_translations(5);
    for (std::size_t i = 0; i < b.size(); ++i) out[i] = b[i];
  }
  for (std::size_t i = 0; i < indices.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) out[indices[i] * 3 + c] = values[i * 3 + c];
  return out;
}

}  // namespace

TEST_SUITE("gltf sparse") {
  TEST_CASE("gltf sparse: substitutions over a base bufferView, for every index type, decode and sample per the spec") {
    for (int index_type : {5121, 5123, 5125}) {
      CAPTURE(index_type);
      const std::vector<std::uint32_t> indices = {1, 3};
      const std::vector<float> values = {10, 11, 12, 30, 31, 32};
      Result<GltfDocument> r = load(sparse_doc(indices, index_type, values));
      INFO(r.status().to_string());
      REQUIRE(r.ok());
      const GltfSampler& s = r->animations[0].samplers[0];
      CHECK(s.values == expected_values(indices, values, true));
      // Keys: element 0 (0, 0, 0), 1 (10, 11, 12), 2 (2, 4, -2), 3 (30, 31, 32), 4 (4, 8, -4).
      const auto at = [&](double t) { return sample_gltf_animation(*r, 0, t).nodes.at(0).transform.position; };
      CHECK(at(1.0) == glm::dvec3(10, 11, 12));
      CHECK(at(3.0) == glm::dvec3(30, 31, 32));
      CHECK(at(2.0) == glm::dvec3(2, 4, -2));
      CHECK(at(4.0) == glm::dvec3(4, 8, -4));
      CHECK(at(9.0) == glm::dvec3(4, 8, -4));  // clamped
      CHECK_VEC3_NEAR(at(0.5), glm::dvec3(5, 5.5, 6), 1e-15);
      CHECK_VEC3_NEAR(at(2.25), glm::dvec3(0.75 * 2 + 0.25 * 30, 0.75 * 4 + 0.25 * 31, 0.75 * -2 + 0.25 * 32), 1e-14);
    }
  }

  TEST_CASE("gltf sparse: without a base bufferView the base is zeros; every element may be substituted") {
    const std::vector<std::uint32_t> some = {0, 4};
    const std::vector<float> v2 = {1, 2, 3, 5, 6, 7};
    Result<GltfDocument> r = load(sparse_doc(some, 5121, v2, false));
    INFO(r.status().to_string());
    REQUIRE(r.ok());
    CHECK(r->animations[0].samplers[0].values == expected_values(some, v2, false));
    CHECK(sample_gltf_animation(*r, 0, 2.0).nodes.at(0).transform.position == glm::dvec3(0, 0, 0));
    CHECK_VEC3_NEAR(sample_gltf_animation(*r, 0, 3.5).nodes.at(0).transform.position, glm::dvec3(2.5, 3, 3.5), 1e-15);

    // sparse.count == accessor.count (the limit) replaces everything.
    const std::vector<std::uint32_t> all = {0, 1, 2, 3, 4};
    std::vector<float> v5;
    for (int i = 0; i < 15; ++i) v5.push_back(float(100 + i));
    r = load(sparse_doc(all, 5125, v5, true));
    INFO(r.status().to_string());
    REQUIRE(r.ok());
    CHECK(r->animations[0].samplers[0].values == expected_values(all, v5, true));
  }

  TEST_CASE("gltf sparse: times (the input accessor) and normalized short rotations, decoded as their base") {
    // Times: 3 keys over zeros, indices 1 and 2 (unsigned byte) set to 0.5 and 1.25.
    // Rotations: 3 VEC4 normalized shorts, base identity; index 1 (unsigned short) gets
    // (0, 23170, 0, 23170) and index 2 gets (-32768, 0, 0, 0), which decodes to exactly (-1, 0, 0, 0).
    Buffer b;
    const int times_idx = b.view(bytes_of(std::vector<std::uint8_t>{1, 2}));
    const int times_val = b.view(bytes_of(std::vector<float>{0.5f, 1.25f}));
    const int rot_base = b.view(bytes_of(std::vector<std::int16_t>{0, 0, 0, 32767, 0, 0, 0, 32767, 0, 0, 0, 32767}));
    const int rot_idx = b.view(bytes_of(std::vector<std::uint16_t>{1, 2}));
    const int rot_val = b.view(bytes_of(std::vector<std::int16_t>{0, 23170, 0, 23170, -32768, 0, 0, 0}));
    const json doc = {
        {"asset", {{"version", "2.0"}}},
        {"buffers", b.buffers()},
        {"bufferViews", b.views},
        {"accessors",
         json::array({{{"componentType", 5126}, {"count", 3}, {"type", "SCALAR"}, {"min", {0.0}}, {"max", {1.25}},
                       {"sparse", {{"count", 2}, {"indices", {{"bufferView", times_idx}, {"componentType", 5121}}},
                                   {"values", {{"bufferView", times_val}}}}}},
                      {{"bufferView", rot_base}, {"componentType", 5122}, {"normalized", true}, {"count", 3}, {"type", "VEC4"},
                       {"sparse", {{"count", 2}, {"indices", {{"bufferView", rot_idx}, {"componentType", 5123}}},
                                   {"values", {{"bufferView", rot_val}}}}}}})},
        {"nodes", json::array({{{"name", "turned"}}})},
        {"animations", json::array({{{"samplers", json::array({{{"input", 0}, {"output", 1}, {"interpolation", "STEP"}}})},
                                     {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}})}}})}};
    Result<GltfDocument> r = load(doc);
    INFO(r.status().to_string());
    REQUIRE(r.ok());
    const GltfSampler& s = r->animations[0].samplers[0];
    CHECK(s.times == std::vector<double>{0.0, 0.5, 1.25});
    const double h = 23170.0 / 32767.0;
    CHECK(s.values == std::vector<double>{0, 0, 0, 1, 0, h, 0, h, -1, 0, 0, 0});
    CHECK(r->animations[0].duration == 1.25);
    const auto rot = [&](double t) { return sample_gltf_animation(*r, 0, t).nodes.at(0).transform.rotation; };
    CHECK(rot(0.25) == glm::dquat(1, 0, 0, 0));
    CHECK(rot(0.75) == glm::dquat(h, 0, h, 0));  // STEP holds key 1
    CHECK(rot(2.0) == glm::dquat(0, -1, 0, 0));
  }

  TEST_CASE("gltf sparse: indices out of range, not increasing, or of a wrong component type") {
    expect_error(sparse_doc({1, 5}), ErrorCode::kOutOfRange, "accessors[1].sparse.indices",
                 "index 5 at position 1 is not below the accessor's count 5");
    expect_error(sparse_doc({70000, 3}, 5125), ErrorCode::kOutOfRange, "accessors[1].sparse.indices", "index 70000 at position 0");
    expect_error(sparse_doc({3, 1}), ErrorCode::kNotIncreasing, "accessors[1].sparse.indices",
                 "index 1 at position 1 not increasing (after 3)");
    expect_error(sparse_doc({2, 2}, 5121), ErrorCode::kNotIncreasing, "accessors[1].sparse.indices", "index 2 at position 1");
    json j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"]["componentType"] = 5126;
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.indices.componentType", "is not UNSIGNED_BYTE");
    j["accessors"][1]["sparse"]["indices"]["componentType"] = 5122;  // signed short
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.indices.componentType");
  }

  TEST_CASE("gltf sparse: count below 1 or above the accessor's count, at the limit, and one over") {
    json j = sparse_doc();
    j["accessors"][1]["sparse"]["count"] = 0;
    expect_error(j, ErrorCode::kBadCount, "accessors[1].sparse.count", "less than 1");
    // 6 indices for an accessor of 5 (the blocks hold them: the count is checked first).
    std::vector<float> v6(18, 1.0f);
    expect_error(sparse_doc({0, 1, 2, 3, 4, 5}, 5123, v6), ErrorCode::kBadCount, "accessors[1].sparse.count",
                 "count 6 is more than the accessor's count 5");
    // More indices than the blocks hold.
    j = sparse_doc();
    j["accessors"][1]["sparse"]["count"] = 3;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.indices", "3 elements of 2 bytes from byteOffset 0 do not fit");
    j["accessors"][1]["sparse"]["indices"]["componentType"] = 5121;  // 3 bytes fit in 4, the values do not
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.values", "3 elements of 12 bytes");
  }

  TEST_CASE("gltf sparse: extents, offsets and alignment are checked with overflow-safe arithmetic") {
    json j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"]["byteOffset"] = 2147483646;  // 2^31 - 2: aligned, far past the view
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.indices", "do not fit in bufferViews[2] (4 bytes)");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["values"]["byteOffset"] = 2147483644;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.values", "do not fit in bufferViews[3]");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["values"]["byteOffset"] = 12;  // one element further: the second runs past
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.values", "from byteOffset 12");
    // tinygltf reads these with static_cast<int>: 2^32 would become 0 and 2^32 + 2 would be 2.
    j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"]["byteOffset"] = 4294967296ULL;
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.indices.byteOffset", "integer in 0 .. 2^31-1");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["count"] = 4294967298ULL;
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.count");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["values"]["byteOffset"] = -4;
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.values.byteOffset");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["count"] = 1.5;
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.count");
    // Alignment: in the view, and in the buffer (the view itself at an odd offset).
    j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"]["byteOffset"] = 1;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.indices.byteOffset", "not a multiple of 2 bytes");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["values"]["byteOffset"] = 2;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.values.byteOffset", "not a multiple of 4 bytes");
    j = sparse_doc();
    j["bufferViews"][2]["byteOffset"] = j["bufferViews"][2]["byteOffset"].get<int>() + 1;
    j["bufferViews"][2]["byteLength"] = 3;
    j["accessors"][1]["sparse"]["count"] = 1;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.indices.byteOffset", "in its buffer) is not a multiple of 2");
    // A view past its buffer.
    j = sparse_doc();
    j["bufferViews"][3]["byteLength"] = 4000;
    Result<GltfDocument> r = load(j);
    INFO(r.status().to_string());
    REQUIRE_FALSE(r.ok());  // tinygltf 2.7.0 refuses it itself, or our check names the view
    CHECK((r.status().location() == "bufferViews[3]" || r.status().message().find("tinygltf") != std::string::npos));
  }

  TEST_CASE("gltf sparse: bufferViews missing, out of range or with a byteStride; malformed sparse objects") {
    json j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"].erase("bufferView");
    expect_error(j, ErrorCode::kMissingField, "accessors[1].sparse.indices.bufferView", "missing");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["values"].erase("bufferView");
    expect_error(j, ErrorCode::kMissingField, "accessors[1].sparse.values.bufferView", "missing");
    j = sparse_doc();
    j["accessors"][1]["sparse"].erase("values");
    expect_error(j, ErrorCode::kMissingField, "accessors[1].sparse.values", "missing");
    j = sparse_doc();
    j["accessors"][1]["sparse"].erase("count");
    expect_error(j, ErrorCode::kMissingField, "accessors[1].sparse.count", "missing");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"].erase("componentType");
    expect_error(j, ErrorCode::kMissingField, "accessors[1].sparse.indices.componentType", "missing");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["values"]["bufferView"] = 9;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.values.bufferView", "bufferView 9 does not exist (4 bufferViews)");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"]["bufferView"] = -1;
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.indices.bufferView");
    j = sparse_doc();
    j["accessors"][1]["sparse"] = json::array();
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse", "expected an object");
    j = sparse_doc();
    j["accessors"][1]["sparse"]["indices"] = 2;
    expect_error(j, ErrorCode::kWrongType, "accessors[1].sparse.indices", "expected an object");
    j = sparse_doc();
    j["bufferViews"][2]["byteStride"] = 4;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.indices.bufferView", "bufferViews[2] has byteStride 4");
    j = sparse_doc();
    j["bufferViews"][3]["byteStride"] = 12;
    expect_error(j, ErrorCode::kOutOfRange, "accessors[1].sparse.values.bufferView", "bufferViews[3] has byteStride 12");
  }

  TEST_CASE("gltf sparse: substituted values are validated like the rest (finite, unit rotations, increasing times)") {
    const float nan = std::nanf("");
    expect_error(sparse_doc({1, 3}, 5123, {10, 11, 12, 30, nan, 32}), ErrorCode::kNotFinite, "animations[0].samplers[0].output",
                 "value 3 is not finite");
    // A sparse time that breaks the order of the base times.
    json j = sparse_doc();
    Buffer b;
    b.view(bytes_of(std::vector<float>{0, 1, 2, 3, 4}));
    b.view(bytes_of(base_translations(5)));
    b.view(bytes_of(std::vector<std::uint16_t>{1, 3}));
    b.view(bytes_of(std::vector<float>{10, 11, 12, 30, 31, 32}));
    b.view(bytes_of(std::vector<std::uint8_t>{2, 0, 0, 0}));
    b.view(bytes_of(std::vector<float>{0.5f}));
    j["buffers"] = b.buffers();
    j["bufferViews"] = b.views;
    j["accessors"][0]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", 4}, {"componentType", 5121}}}, {"values", {{"bufferView", 5}}}};
    expect_error(j, ErrorCode::kNotIncreasing, "animations[0].samplers[0].input", "times not increasing at key 2");
  }
}
