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
    {"catmull-rom uniform open", {0x4d676212430f90d3ull, 0x7ce26a90a1dac6c3ull, 0xcce2667a683ed0cbull, 0xf107056ec1fb059aull, 0x98ff7e0a8d7fcc3dull, 0x66cf93fd5f141060ull, 0x5de2e4a87ba695d5ull, 0x39e0962abf1b98b3ull}},
    {"catmull-rom uniform closed", {0x75a1f383d2e57d68ull, 0x1889bf7dab7571b2ull, 0xb95f624c414ab10eull, 0x8b6ca58228fc3d9cull, 0x4e6dabfd4d9cdd20ull, 0x62075d0bed627b23ull, 0x4255fcca40eea73cull, 0xd8c6eb51749d44e3ull}},
    {"catmull-rom centripetal open", {0xfd8cb7be3d39077aull, 0xf5a3fc78a7b149aaull, 0x777dce0e04b7a7d3ull, 0x5bbab5b8165791b6ull, 0xccfe047e87bf6364ull, 0xf1d6cea473d4ec17ull, 0xee2d94c559df129dull, 0x14c70b0f8dea902full}},
    {"catmull-rom centripetal closed", {0x2737bfc33ba11414ull, 0xbcbddbbd54487213ull, 0x75124d985ae5c7f8ull, 0x493e7f4a0396c749ull, 0x46179133e3c453d4ull, 0x6f74f6dcce361dc8ull, 0x96980cdc1e241409ull, 0x9a1f654c02c9c523ull}},
    {"catmull-rom chordal open", {0xd1e80345950e06b9ull, 0xe0a9816c75c7baf1ull, 0x967ab1b367a5cc83ull, 0x9529114a258aef1cull, 0x5a7245e48d4a4db8ull, 0x6a83982132b78c62ull, 0x9b196bfd81503736ull, 0x1f3fa98db4f6ee5dull}},
    {"catmull-rom chordal closed", {0xa2a06bac57341865ull, 0xbe9b772e75f2d843ull, 0xab39c48be2c7473bull, 0x50283eaf00a048cdull, 0x83d90f14bf7bca47ull, 0x4eac96e73f528e94ull, 0x4038c7b8e1078fcdull, 0x7d2e19faefd91659ull}},
    {"catmull-rom times open", {0x32d80c08ab12dff1ull, 0xde4366ed13f2b15bull, 0x81f9448d59147e0full, 0x635762a1f51001b6ull, 0xb8e9dece2c88c7bdull, 0xeb76210c8072d8acull, 0xbb2067bcb53104e5ull, 0xc08d8f77218d194bull}},
    {"catmull-rom times closed", {0x090afe169708c9b3ull, 0x466d6c3bda02bf79ull, 0x17757d7b3179d776ull, 0x556599f2670784bbull, 0x64fe2ce083fa91bdull, 0xaf3d65ad12320172ull, 0xadca69830ca39f92ull, 0x0b9850eed986e8c2ull}},
    {"hermite open", {0x519f7d7ccf4dcda6ull, 0xe2090a6d1e86cc5eull, 0x9396a4229524c833ull, 0xce3204e7d62fb192ull, 0x71e16cfeac6c7989ull, 0x7902b9d1f7be5368ull, 0x157f497400c85077ull, 0x962775af8b822666ull}},
    {"hermite closed", {0x3c60182ff99b9926ull, 0x7458d2d7f722a271ull, 0x871f16478cbbe24aull, 0xa424bc292bb05086ull, 0x60c9b87babc9ef5cull, 0x5abae0a13d15b700ull, 0x9bd266833adf935full, 0xfbfc42a003756733ull}},
    {"hermite times open", {0xe98b31d5a9afbfb4ull, 0x12c42c1b7ab210f4ull, 0x509a733f580eab0eull, 0x21a13f6f9d712dddull, 0xbbdab4183d52b762ull, 0x82169114a73b7a0cull, 0x8dfa6850afc5b92cull, 0x28771ad851dcae8full}},
    {"hermite times closed", {0xad3dc718ced9bdb7ull, 0xdaa8c617a5851c41ull, 0xb60441f49e8bed7dull, 0xd2879ad5bf2361eeull, 0xdb30cf3b2da33f21ull, 0x3cbcce038ab473fcull, 0x2728510facadae61ull, 0x2482d38e953bc6bdull}},
    {"bezier open", {0x16df70ca6ded40f5ull, 0xb51d888a029dcf1cull, 0x5a12f7113b836804ull, 0x9c809d9934252fa1ull, 0xa58bebb9b6237ec2ull, 0x029c5c9b7456a3f3ull, 0x53a549c39874d43aull, 0xbe69f01aadfc14a0ull}},
    {"bezier closed", {0x9f50936a0c4cd794ull, 0x861eca0403329324ull, 0xbf9afc1317ec969full, 0x2f54c7cc2c290763ull, 0x1e958e8cb3cdccf2ull, 0xaafd152d09ec9980ull, 0xa102936690dc49bbull, 0x4c2cd3f272555b96ull}},
    {"bspline open", {0x52e62c3bd5ebb2c2ull, 0x10b1a239d8ad4340ull, 0xf2cfaa01e11e580aull, 0xce3b069f87356073ull, 0x7c20bf99d9551813ull, 0x68635fc19748e4d3ull, 0x29e214161ddc74faull, 0x629c7c26952eb7f4ull}},
    {"bspline closed", {0x8e42c979779f9967ull, 0xa07fcd3e271b9f18ull, 0x7378d2c2f7510a47ull, 0xc7eb4ed4a4ab0925ull, 0x8f5a3a34c7c54e91ull, 0xcddfa48127e2231dull, 0x3df7ca297cf99e00ull, 0xb39b552ef850485dull}},
    {"linear open", {0x9b25c76868c4d896ull, 0x146a9569cd22c78eull, 0x95ada16194a16280ull, 0x96766ee7730fb4c7ull, 0x6be8a0528c430521ull, 0x595ca557bed53b87ull, 0x3aceb3cc7b130b29ull, 0xef34bc7db1d42ce6ull}},
    {"linear closed", {0x2ea22cf8cc86761dull, 0xc0296f3388318df1ull, 0x37848a8a2d894dbbull, 0x779bc8b693be1800ull, 0x5979fc139964d119ull, 0x292244fe74258f1eull, 0xc304729d530a037eull, 0x22369373ed8a3e22ull}},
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
