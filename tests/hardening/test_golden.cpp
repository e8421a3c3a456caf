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
    {"catmull-rom uniform open", {0x73b8e19bf993cd08ull, 0xa417edd4d2c31ed1ull, 0x04a7e387ab46d858ull, 0xb7424be26dab8e77ull, 0x98ff7e0a8d7fcc3dull, 0x66cf93fd5f141060ull, 0x33320a02e94391a1ull, 0x965e7337b48098caull}},
    {"catmull-rom uniform closed", {0xee996bbf850af65eull, 0xeb2346dba6348a40ull, 0x26cc737dbf78847full, 0x2d7786296537de21ull, 0x4e6dabfd4d9cdd20ull, 0x62075d0bed627b23ull, 0x640c90597242d44dull, 0x4bab381f5cad24e4ull}},
    {"catmull-rom centripetal open", {0x79129aaf1bc69d4eull, 0x4161c397843af08eull, 0x726da0a97d26d822ull, 0x1652e9a6bc9c23c3ull, 0xccfe047e87bf6364ull, 0xf1d6cea473d4ec17ull, 0xbd0f49df54131804ull, 0x4db404285bae15f6ull}},
    {"catmull-rom centripetal closed", {0x33f192f2520efaafull, 0x932b0b9ef9249b11ull, 0x951132cc7070c984ull, 0x0d587a1cb59740dcull, 0x46179133e3c453d4ull, 0x6f74f6dcce361dc8ull, 0x39e672e1476c64edull, 0xc308e8fea2d9e2e4ull}},
    {"catmull-rom chordal open", {0x856a87072902caa4ull, 0x87af6a8374762990ull, 0x7430abaabf0c46caull, 0x50972eedcaaea0a9ull, 0x5a7245e48d4a4db8ull, 0x6a83982132b78c62ull, 0x316093833caf5aa9ull, 0xc87ff03d28720a23ull}},
    {"catmull-rom chordal closed", {0x062f0013c43c079bull, 0xdf87eea4f340c259ull, 0x8f6ad6a7898e13e4ull, 0x7efc4d3e4a074c62ull, 0x83d90f14bf7bca47ull, 0x4eac96e73f528e94ull, 0xa89a0edd37249ce7ull, 0x1e42f96be6990f49ull}},
    {"catmull-rom times open", {0xd330d69bda716decull, 0x8a425a90abcd4863ull, 0x49af7e56418b09ecull, 0x81f42244d5c7b47eull, 0xb8e9dece2c88c7bdull, 0xeb76210c8072d8acull, 0x9a7330143a035d07ull, 0x3c079a5dfeb06de9ull}},
    {"catmull-rom times closed", {0xa57f9489213aa4e7ull, 0x454aae48b74986eaull, 0xfdbe23d074b63414ull, 0xda2cb6d52cd4b8f4ull, 0x64fe2ce083fa91bdull, 0xaf3d65ad12320172ull, 0xfcfb91157efda55cull, 0x0ba158270e6ae8b2ull}},
    {"hermite open", {0xec58aa2e9a0f1401ull, 0x81c944da30f0f76bull, 0xa3b55967fc6ae815ull, 0xd98c27cad8e3b744ull, 0x71e16cfeac6c7989ull, 0x7902b9d1f7be5368ull, 0x0263a07b89360717ull, 0x3291b7e946451b98ull}},
    {"hermite closed", {0xf41472da8fcf0260ull, 0x7f4ee2a49946c330ull, 0x3f92de8ee41d864cull, 0x34c46515e2859635ull, 0x60c9b87babc9ef5cull, 0x5abae0a13d15b700ull, 0xb8c05e215445652full, 0xb4fa0c5860e74955ull}},
    {"hermite times open", {0x0abff48d22f7fd4bull, 0x6eb6fdd96ff6be86ull, 0x79fea3fadbb3dd15ull, 0x5320efb4f46170e1ull, 0xbbdab4183d52b762ull, 0x82169114a73b7a0cull, 0x99611e8c08059af3ull, 0x14c48ebc3eb65c80ull}},
    {"hermite times closed", {0x293240146bbbd670ull, 0x14d6f967f2dad291ull, 0xffd7366850e0e170ull, 0x35b5db68a9ed3cbcull, 0xdb30cf3b2da33f21ull, 0x3cbcce038ab473fcull, 0xe4860f7b5a2e57f0ull, 0x420d33d5049c7c07ull}},
    {"bezier open", {0xd1c611c6678036bcull, 0x05bbad9667b1c664ull, 0x956d85a1337ccd04ull, 0x2cb7234dcab6135aull, 0xa58bebb9b6237ec2ull, 0x029c5c9b7456a3f3ull, 0xc455426ec732a322ull, 0x2e9699ca0b50388bull}},
    {"bezier closed", {0x8180ef0cba4d5e93ull, 0x556cb2885228b9c0ull, 0xe9b7431e8936142full, 0xdea4c51b368f8d6cull, 0x1e958e8cb3cdccf2ull, 0xaafd152d09ec9980ull, 0x62157ff9be52f78eull, 0x9810f2b1a6c26d02ull}},
    {"bspline open", {0x86c45c2386e59236ull, 0x86f1ae7051aca76dull, 0x3d98b4b534da42afull, 0x78b88fe4f8103cc6ull, 0x7c20bf99d9551813ull, 0x68635fc19748e4d3ull, 0xdaac4b199a33975dull, 0xe9b5b6076602216full}},
    {"bspline closed", {0x167c1b8b1bc543a2ull, 0xcbb5f4e382e65962ull, 0x85fdecd2cfbc7b56ull, 0xecff869aef9a6286ull, 0x8f5a3a34c7c54e91ull, 0xcddfa48127e2231dull, 0xaed67d01fd88038aull, 0xbd664413b2bfe5d2ull}},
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
