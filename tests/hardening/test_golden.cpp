// Golden hashes : FNV-1a 64 over the exact bytes of kFramesPerRail RailSamples (time,
// distance, position, rotation, scale, yfov/znear/zfar, velocity, angular velocity) of every rail
// of the fixed seeded table in hardening_fixture.cpp: per path kind variant, open and closed, per
// orientation mode. Any change in any sampled bit changes them.
//
// To regenerate after an intended change of the numbers (x86-64 Linux, glibc, g++, -ffp-contract=off):
//   PATHRAIL_PRINT_GOLDEN=1 ./build/tests/hardening/test_hardening -tc="golden hashes*"
// and paste the printed rows over kGolden below. Other platforms skip the comparison (libm and
// the floating-point unit may differ) but still check that two builds give the same bits.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "hardening_fixture.hpp"

using namespace pathrail;
using namespace hardening;

namespace {

struct GoldenRow {
  const char* set;
  std::uint64_t hash[kModeCount];  // kModeNames order
};

// clang-format off
const GoldenRow kGolden[] = {
    {"catmull-rom uniform open", {0x4255ca4adb0b856eull, 0x3d74a8c7656e0531ull, 0xd481b9dce2a4b644ull, 0x6f5878c3c98f947cull, 0xf50428f737ee1baeull, 0x9cba0c3bab93c1afull, 0x615ee23cab5a5954ull, 0x45b5b7a312945bdcull}},
    {"catmull-rom uniform closed", {0x6df68a834be3d5f5ull, 0xdb0c82abe8dc0779ull, 0xf8e3fdc5ecfbf0a3ull, 0x1472eccda1bf593cull, 0x6a246d2c9254fc6full, 0x30de524670615394ull, 0x33a6886bc94dece7ull, 0x075fd63690a90396ull}},
    {"catmull-rom centripetal open", {0x87f4713c922978fdull, 0x02ac67c7b53c8715ull, 0xdd11a96296d38492ull, 0xfa84f97910a7fc8aull, 0x3c2bfa6735146b0cull, 0x9dc561b1aa06486cull, 0xdd90262497a972efull, 0x8e6c3d587245d001ull}},
    {"catmull-rom centripetal closed", {0x57511a5cb38d448dull, 0x146fe5ea64516101ull, 0x01440988cde9687eull, 0xcb2a1b7cd9732ce8ull, 0x0f733725b69fb14full, 0xee7c9c36c08ce21eull, 0x62ea39a33b35dd87ull, 0x4379fb3663fe013bull}},
    {"catmull-rom chordal open", {0xe98edcab9234819full, 0x1fd8790e7f784c57ull, 0x03cd116c905f0cbfull, 0x67ce34ac5c1d14e1ull, 0xf4c9a87c3ecc449full, 0x224d600db42ca060ull, 0xbc7f5fb19c456929ull, 0x2200e1204358c2c5ull}},
    {"catmull-rom chordal closed", {0x2a441e8a8c7207eeull, 0xccc414e2a434f5b9ull, 0x8f611638d09bb6c2ull, 0x16d206d2eb36385eull, 0x456026040f908cc8ull, 0x1abf0e9f6bf8822full, 0x265ed0438c8dd83eull, 0x3fb1f95abfb28bcaull}},
    {"catmull-rom times open", {0x4d940f9535eb60cfull, 0x818c1764b6416314ull, 0xec1080a160f86b45ull, 0x2d23184b24d5b436ull, 0x257be0d4f9be949aull, 0x485a89d83f0ca7c1ull, 0xd0367881cf56b8caull, 0x403aa05456bf214dull}},
    {"catmull-rom times closed", {0x5676c0a12a3854efull, 0xa84b570e8f393e07ull, 0xd9c8cf82a1d519c5ull, 0xc644271376756bbdull, 0x46e3a188900e34bfull, 0xa571c10f8c18e795ull, 0xcae221a300bf4058ull, 0x826a0e7b4151121aull}},
    {"hermite open", {0xc7283c95fc5ce7f0ull, 0xc3506136490d41afull, 0x7f208c836578dd17ull, 0x0d100d6a58aae721ull, 0x6d8c99feba4de4a4ull, 0x5b4d51bd59715b9aull, 0x7def5a7a15ffdddaull, 0x01135cb31f5c1c3eull}},
    {"hermite closed", {0x5f0ac9964d9ff5dfull, 0xf0e6881baeccf966ull, 0x625acf30afedde60ull, 0x3bf2fc3ad1bbef02ull, 0x5e6dcdb8f7848810ull, 0xb5cc601114a4b810ull, 0xcb01e4d1d825db1bull, 0x9051d6a9978d94c7ull}},
    {"hermite times open", {0x4176ac41766529b7ull, 0xa5ecc0229693d73bull, 0x6e92dd3f739df902ull, 0xed1d7134f7032f57ull, 0x729454f689f1daadull, 0x69e47e69c7df67a4ull, 0xadac65c160fb41abull, 0x87d81865ce4d4ab4ull}},
    {"hermite times closed", {0x51e5a400cfd6aab9ull, 0x6f9281963c370b1full, 0x5307cdf2b285a0cdull, 0xfb8eeade1cbd9f57ull, 0x70fd2dc03591c105ull, 0xe6ef2422fd0d11bfull, 0xe5ac89f0ee0d1f1full, 0xfe66e2cb66d27b10ull}},
    {"bezier open", {0xf64a05e6a01ca0b0ull, 0xa044159da14a0b97ull, 0x9ce390d148c94a9full, 0x0dde4850437b62b4ull, 0xa58bebb9b6237ec2ull, 0x029c5c9b7456a3f3ull, 0x7a2c8b4cc7e8b837ull, 0x2ace9b7a9488cd0full}},
    {"bezier closed", {0x1a0081783e8f0f18ull, 0x5367400fb331db97ull, 0x43ce8abb3db62970ull, 0x564a83471837a581ull, 0x8a1838ee7f666a33ull, 0xef715f3001ed40d2ull, 0x1d135005d1a28073ull, 0x12d3f58233dd73d1ull}},
    {"bspline open", {0x3acb7bc8e9e7676full, 0xa2acccec023a5719ull, 0x08142ba840967aecull, 0x70e89cf66e145119ull, 0xc360729d481b4626ull, 0x5cf0671bb05ec048ull, 0x9844a83a3c2a118cull, 0x214e835cc387aae1ull}},
    {"bspline closed", {0xae64382a23540b2aull, 0x6bece1836a147af2ull, 0x38b72670382cb196ull, 0xf542f3380bb3f05eull, 0xb18eddc41fa3d585ull, 0x0de15ecf701fd0cdull, 0x58709ae6496a825eull, 0x3beec144feb88facull}},
    {"linear open", {0x5e275c93d5950549ull, 0x7d29fb01fb44cd29ull, 0x0a9546b4e19e1f9eull, 0xf88a881e3b942b1eull, 0x6be8a0528c430521ull, 0x595ca557bed53b87ull, 0x42d95bd222e707a4ull, 0x722ec7fb0e63b26full}},
    {"linear closed", {0x39c8c7f61d882b47ull, 0x804d8d312d494f0bull, 0x5595051f69748abdull, 0xafeb561301931195ull, 0x5979fc139964d119ull, 0x292244fe74258f1eull, 0x254af0b60d06e426ull, 0xd8bb6caaba869259ull}},
    {"step open", {0x1bb2b428e606d0e0ull, 0xcd02d05b9a3597bdull, 0xa1dff5b31d4f21b2ull, 0xcf48b565d5ac62e3ull, 0xda6917ab062f5d36ull, 0x2d9e6f4228259818ull, 0xaa478b5c03943c3dull, 0xaa478b5c03943c3dull}},
    {"step closed", {0xc05b22d918c3a178ull, 0xf84fe226cb316c35ull, 0x3f51ef3d690598d0ull, 0xc532723c7fcc0483ull, 0x04dca321a1b91111ull, 0xc58a645f7fa30926ull, 0xc05b22d918c3a178ull, 0x2f51d56a04ccceb5ull}},
};
// clang-format on

const GoldenRow* find_row(const std::string& label) {
  for (const GoldenRow& row : kGolden)
    if (label == row.set) return &row;
  return nullptr;
}

}  // namespace

TEST_SUITE("Determinism") {
  TEST_CASE("golden hashes per path kind, closure and orientation mode") {
    const bool print = std::getenv("PATHRAIL_PRINT_GOLDEN") != nullptr;
    if (!golden_platform()) MESSAGE("not x86-64 Linux with glibc and SSE2 math: golden values not compared");
    const std::vector<GoldenSet> sets = make_all_golden_sets();
    const std::vector<GoldenSet> again = make_all_golden_sets();  // baking is deterministic too
    REQUIRE(sets.size() == 2 * kKindCaseCount);
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const GoldenSet& g = sets[s];
      CAPTURE(g.label);
      std::uint64_t row[kModeCount];
      for (std::size_t m = 0; m < kModeCount; ++m) {
        CAPTURE(kModeNames[m]);
        REQUIRE(g.set.rails()[m].name() == kModeNames[m]);
        const std::vector<RailSample> frames = reference_frames(g.set, m);
        row[m] = hash_frames(frames);
        CHECK(row[m] == hash_frames(reference_frames(again[s].set, m)));
        // The frames really differ from one another (a hash of a constant would prove little).
        CHECK(std::memcmp(&frames.front(), &frames[frames.size() / 2], sizeof(RailSample)) != 0);
      }
      if (print) {
        std::printf("    {\"%s\", {", g.label.c_str());
        for (std::size_t m = 0; m < kModeCount; ++m)
          std::printf("0x%016llxull%s", static_cast<unsigned long long>(row[m]), m + 1 < kModeCount ? ", " : "");
        std::printf("}},\n");
        continue;
      }
      if (!golden_platform()) continue;
      const GoldenRow* golden = find_row(g.label);
      REQUIRE(golden != nullptr);
      for (std::size_t m = 0; m < kModeCount; ++m) {
        CAPTURE(kModeNames[m]);
        CHECK(row[m] == golden->hash[m]);
      }
    }
  }
}
