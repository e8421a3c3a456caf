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
    {"catmull-rom uniform open", {0x3d039899a342e357ull, 0xc6a7472051abae12ull, 0x953e4ea390cab251ull, 0xe5d66095368bb2adull, 0xf50428f737ee1baeull, 0x9cba0c3bab93c1afull, 0xbe235ca9261ebc91ull, 0x0b97328a8a205e12ull}},
    {"catmull-rom uniform closed", {0x06c2e88487e9846cull, 0xaeaec9dfb6537e58ull, 0x76a0006f1af3ec48ull, 0x454f900769531f8dull, 0x6a246d2c9254fc6full, 0x30de524670615394ull, 0x5b42e291c66a24a0ull, 0x18159181d77cbea4ull}},
    {"catmull-rom centripetal open", {0x9373d44f2abfefc5ull, 0x2c6c02a27454d9a6ull, 0xbebbf1775842249full, 0x44b41b2b3c75c98cull, 0x16b0e7791d59bb1eull, 0x41d407516f568373ull, 0xf02748d83f021d18ull, 0x95f41a9f95344977ull}},
    {"catmull-rom centripetal closed", {0x2cbe15d093a4331dull, 0x1f677930ac52457full, 0xdd8c5dc5718b89b1ull, 0x5c9fd7538af60534ull, 0x46179133e3c453d4ull, 0x6f74f6dcce361dc8ull, 0x87708b40c69f95f1ull, 0xf03f574ef373984bull}},
    {"catmull-rom chordal open", {0x8bd2f072c5a510f6ull, 0xad215949e88b33bcull, 0x22242b14a578ab72ull, 0x94945c1a4d01497bull, 0x7d124551655ff5bbull, 0xe4c5463295f917ddull, 0x8be19bbbd4a08697ull, 0xfc8714837de55596ull}},
    {"catmull-rom chordal closed", {0xf0053e21d9e7c0dcull, 0xd7b396ec9b3866cfull, 0xe6f94f77a1489d70ull, 0xb9abfca0776ac9f8ull, 0xba301c8f9665c2d0ull, 0x60614c36a56c01bcull, 0x81d315b531def8deull, 0x4a549f1e97e9ef99ull}},
    {"catmull-rom times open", {0x4024fe881da353b4ull, 0xc006cdef85da5607ull, 0x7bf65647e803e413ull, 0xf1a0903c122cd956ull, 0x257be0d4f9be949aull, 0x485a89d83f0ca7c1ull, 0xc9bb2aba3214a2dbull, 0x0308982ccb88dc47ull}},
    {"catmull-rom times closed", {0x3f10b80f0cede242ull, 0xe8ca0eea03a8e082ull, 0x232a9f53cbf7b904ull, 0x9d9ecaabb2f51534ull, 0xb65e1a19daaab719ull, 0xe395fd5d58ac5249ull, 0x435095972000107dull, 0x7cf46ad98e8919fbull}},
    {"hermite open", {0x1e68dc0171ea08d2ull, 0xa5a4b1a9a6a301e3ull, 0x3f2ab3ef715f6ba1ull, 0x68e38f439038a447ull, 0x6d8c99feba4de4a4ull, 0x5b4d51bd59715b9aull, 0x073f824a0d3fcc27ull, 0x844d474db1f0495bull}},
    {"hermite closed", {0x725b9a589136e178ull, 0xfa8dde79f8ca4be7ull, 0x747256bdd18f298full, 0x98e50a4a5eeb28c4ull, 0x5e6dcdb8f7848810ull, 0xb5cc601114a4b810ull, 0x256d163cc5c52184ull, 0x30adacbb999db33full}},
    {"hermite times open", {0xf53b7e9ce3cc2e47ull, 0xf5797bbcc36e4a07ull, 0x4a0591c793f695cfull, 0xea37bc577f964699ull, 0x729454f689f1daadull, 0x69e47e69c7df67a4ull, 0x1a2ac4cdcdd37ce9ull, 0x3fad49810dcb2a55ull}},
    {"hermite times closed", {0xe625cd585ac5e8d6ull, 0x414e436bf884215bull, 0x700462afcead46bdull, 0x5e178708bf383d81ull, 0x70fd2dc03591c105ull, 0xe6ef2422fd0d11bfull, 0xf3609900c28250fbull, 0xd1594353c66caab3ull}},
    {"bezier open", {0xc28ae91bca8ebf57ull, 0xe95ab21c22d07ecdull, 0x471dbf1aee094c52ull, 0x6465a36bc23ef857ull, 0xa58bebb9b6237ec2ull, 0x029c5c9b7456a3f3ull, 0x1b5322be3e693bd0ull, 0x596dbce297aaf744ull}},
    {"bezier closed", {0x2057729491074fceull, 0x894a736e375e4af1ull, 0x5560d64809f7512eull, 0x3a850f9692f6f366ull, 0x8a1838ee7f666a33ull, 0xef715f3001ed40d2ull, 0x158ef3200c71686aull, 0x8cb1d6efb988f7a9ull}},
    {"bspline open", {0x1535ec0da925f430ull, 0x2255f74726ba4120ull, 0x8db6860084d5e123ull, 0x7413b459d933243full, 0xc360729d481b4626ull, 0x5cf0671bb05ec048ull, 0x5e8453a1ebbb7622ull, 0x91caec9ef5293da7ull}},
    {"bspline closed", {0xab41d55483b98bb6ull, 0xb4f1e19b0ed6aeabull, 0x16319dad02579c72ull, 0x8574846af6365531ull, 0xb18eddc41fa3d585ull, 0x0de15ecf701fd0cdull, 0x351d12680b4375d6ull, 0x01025b035633ecdcull}},
    {"linear open", {0xcfef4324306423e4ull, 0x54df1fa415b83175ull, 0x323cc37f8727d1b2ull, 0x4917e2d98311045eull, 0x6be8a0528c430521ull, 0x595ca557bed53b87ull, 0x1c578d3875d16694ull, 0x8423b981740c0802ull}},
    {"linear closed", {0x2096313647870b83ull, 0x43b0188b2f8dc5a8ull, 0x5759a3300d539fcdull, 0x0b05a617cdee4a6cull, 0x5979fc139964d119ull, 0x292244fe74258f1eull, 0xcc97751b574e7b10ull, 0xe64a6629b37effdfull}},
    {"step open", {0x1bb2b428e606d0e0ull, 0xcd02d05b9a3597bdull, 0xa1dff5b31d4f21b2ull, 0xff5f9d43ac362154ull, 0xda6917ab062f5d36ull, 0x2d9e6f4228259818ull, 0xaa478b5c03943c3dull, 0xaa478b5c03943c3dull}},
    {"step closed", {0xc05b22d918c3a178ull, 0xf84fe226cb316c35ull, 0x3f51ef3d690598d0ull, 0x1fc61598f26b7f3aull, 0x04dca321a1b91111ull, 0xc58a645f7fa30926ull, 0xc05b22d918c3a178ull, 0x2f51d56a04ccceb5ull}},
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
