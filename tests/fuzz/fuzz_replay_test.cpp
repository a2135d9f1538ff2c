// The short, deterministic fuzz run that always runs in CI: every seed of corpus/ plus a fixed
// number of seeded mutations of each (byte flips, cuts, insertions, splices of KITTI-ish tokens).
// It passes when nothing crashes and no unexpected exception escapes the parsers.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kitti_fuzz_input.hpp"
#include "test_paths.hpp"

namespace slammot::test {
namespace {

std::vector<std::string> loadCorpus() {
  std::vector<std::string> seeds;
  for (const auto& e : std::filesystem::directory_iterator(sourceDir() / "tests/fuzz/corpus")) {
    std::ifstream in(e.path(), std::ios::binary);
    seeds.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

std::string mutate(std::string s, std::mt19937& rng) {
  static const std::vector<std::string> kTokens = {
      "nan", "inf", "-", "1e309", "+", ",", ",,", " ", "\n", "\r\n", ":", "P2:", "R_rect",
      "2147483647", "-2147483648", "99999999999", "0x1p3", std::string(1, '\0'), "Car", "DontCare"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits && s.size() > 1; ++k) {
    const std::size_t pos = 1 + rng() % (s.size() - 1);  // keep the parser selector byte
    switch (rng() % 5) {
      case 0: s[pos] = static_cast<char>(rng() % 256); break;
      case 1: s.resize(pos); break;                                   // cut file
      case 2: s.erase(pos, 1 + rng() % 8); break;
      case 3: s.insert(pos, kTokens[rng() % kTokens.size()]); break;
      case 4: s.insert(pos, s.substr(pos, rng() % 40)); break;        // duplicate a stretch
    }
  }
  return s;
}

TEST(KittiFuzzReplay, CorpusSeedsParse) {
  const auto seeds = loadCorpus();
  ASSERT_GE(seeds.size(), 8u);
  for (const std::string& s : seeds) {
    EXPECT_TRUE(fuzzKittiParsers(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()))
        << "seed for parser " << static_cast<int>(s[0]);
  }
}

TEST(KittiFuzzReplay, SeededMutationsNeverCrash) {
  const auto seeds = loadCorpus();
  std::mt19937 rng(20240607);
  int rejected = 0, accepted = 0;
  for (const std::string& seed : seeds) {
    for (int i = 0; i < 1500; ++i) {
      const std::string input = mutate(seed, rng);
      const bool ok = fuzzKittiParsers(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
      (ok ? accepted : rejected) += 1;
    }
  }
  // Both outcomes occur: the mutations reach the error paths and the accepting paths. (Since the
  // plausibility table, a mutated digit in a calibration rotation is rejected: ~500 accepted.)
  EXPECT_GT(rejected, 1000);
  EXPECT_GT(accepted, 400);
}

}  // namespace
}  // namespace slammot::test
