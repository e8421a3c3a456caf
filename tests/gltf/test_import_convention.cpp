// The importers' shared conventions (pathrail/import.hpp), checked on both: an error about the file
// itself is located at the file's name with a message that does not repeat it; errors inside the
// document never name the file; warnings reach an ImportReport the same way from either reader.
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include "bad_gltf_template.hpp"
#include "pathrail/gltf.hpp"
#include "pathrail/import.hpp"
#include "pathrail/json.hpp"

using namespace pathrail;

namespace {

const std::string kDir = std::string(PATHRAIL_TEST_OUTPUT) + "/convention";

std::string scratch(const std::string& name) {
  ::mkdir(PATHRAIL_TEST_OUTPUT, 0755);
  ::mkdir(kDir.c_str(), 0755);
  return kDir + "/" + name;
}

// Both readers' error for `file`, or an ok status.
Status json_error(const std::string& file, std::size_t max_bytes = std::size_t{16} << 20) {
  JsonReadOptions options;
  options.max_file_bytes = max_bytes;
  return read_rail_file(file, options).status();
}
Status gltf_error(const std::string& file, std::size_t max_bytes = std::size_t{64} << 20) {
  GltfReadOptions options;
  options.max_file_bytes = max_bytes;
  return read_gltf_file(file, options).status();
}

void check_located_at_file(const Status& s, const std::string& file, ErrorCode code, const std::string& message) {
  INFO("got: ", s.to_string());
  CHECK(s.code() == code);
  CHECK(s.location() == file);
  CHECK(s.message() == message);
  CHECK(s.message().find(file) == std::string::npos);
  CHECK(s.to_string() == file + ": " + message);
}

}  // namespace

TEST_SUITE("ImportConvention") {
  TEST_CASE("convention: a missing file is located at its name, by both importers") {
    const std::string file = scratch("missing.gltf");
    ::unlink(file.c_str());
    check_located_at_file(json_error(file), file, ErrorCode::kIoError, "cannot open: No such file or directory");
    check_located_at_file(gltf_error(file), file, ErrorCode::kIoError, "cannot open: No such file or directory");
  }

  TEST_CASE("convention: a folder is located at its name, each importer in its own words") {
    const std::string folder = scratch("a_folder");
    ::mkdir(folder.c_str(), 0755);
    check_located_at_file(json_error(folder), folder, ErrorCode::kIoError, "cannot read: not a regular file");
    check_located_at_file(gltf_error(folder), folder, ErrorCode::kIoError, "not a regular file");
  }

  TEST_CASE("convention: a file over the size limit is located at its name") {
    const std::string file = scratch("eleven.txt");
    REQUIRE(write_file_atomic(file, "01234567890").ok());
    check_located_at_file(json_error(file, 10), file, ErrorCode::kLimitExceeded,
                          "the file is 11 bytes, larger than the limit of 10");
    check_located_at_file(gltf_error(file, 10), file, ErrorCode::kLimitExceeded, "11 bytes, more than the limit of 10");
  }

  TEST_CASE("convention: errors inside the document never name the file") {
    const std::string rail = scratch("bad_rail.json");
    REQUIRE(write_file_atomic(rail, R"({"pathrail": 1, "paths": [{"name": "a", "kind": "linear", "points": [[0, 0]]}]})").ok());
    const Status j = json_error(rail);
    CHECK(j.location().rfind("/paths/0", 0) == 0);
    CHECK(j.to_string().find(rail) == std::string::npos);
    nlohmann::json doc = gltf_bad::base();
    doc["animations"][0]["samplers"][0]["interpolation"] = "SMOOTH";
    const std::string gltf = scratch("bad.gltf");
    REQUIRE(write_file_atomic(gltf, doc.dump()).ok());
    const Status g = gltf_error(gltf);
    CHECK(g.location() == "animations[0].samplers[0].interpolation");
    CHECK(g.to_string().find(gltf) == std::string::npos);
  }

  TEST_CASE("convention: both readers report warnings through ImportReport, \"location: message\"") {
    ImportReport json_report;
    const Result<RailFile> file = read_rail_json(
        R"({"pathrail": 1, "extra": 1, "paths": [{"name": "a", "kind": "linear", "points": [[0, 0], [1, 0]]}]})", {},
        &json_report);
    REQUIRE(file.ok());
    REQUIRE(json_report.warnings.size() == 1);
    CHECK(json_report.warnings[0] == "/extra: unknown field");

    nlohmann::json doc = gltf_bad::base();
    doc["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    doc["extensionsRequired"] = {"KHR_materials_emissive_strength"};
    ImportReport gltf_report;
    gltf_report.warn("earlier", "kept");
    const Result<GltfDocument> g = read_gltf_memory(doc.dump(), "", {}, &gltf_report);
    REQUIRE(g.ok());
    REQUIRE_FALSE(g->warnings.empty());
    CHECK(g->warnings[0] ==
          "extensionsRequired: KHR_materials_emissive_strength does not touch animation data; accepted without support");
    REQUIRE(gltf_report.warnings.size() == g->warnings.size() + 1);
    CHECK(gltf_report.warnings[0] == "earlier: kept");
    for (std::size_t i = 0; i < g->warnings.size(); ++i) CHECK(gltf_report.warnings[i + 1] == g->warnings[i]);

    // A failed read leaves the report as it was.
    ImportReport untouched;
    doc["animations"][0]["samplers"][0]["interpolation"] = "SMOOTH";
    CHECK_FALSE(read_gltf_memory(doc.dump(), "", {}, &untouched).ok());
    CHECK(untouched.warnings.empty());
  }
}
