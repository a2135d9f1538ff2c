// The short, deterministic fuzz run that always runs in CI: every file of corpus/<reader>/ (the
// seeds and every crash libFuzzer found, kept once fixed) plus seeded mutations of each (byte
// flips, cuts, insertions, splices of KITTI-ish and YAML-ish tokens). It passes when nothing
// crashes and no unexpected exception escapes the readers. SLAMMOT_FUZZ_ITERATIONS sets the
// mutations per corpus file (default 1500).

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reader_fuzz_input.hpp"
#include "scenario_fuzz_input.hpp"
#include "test_paths.hpp"

namespace slammot::test {
namespace {

struct Seed {
  FuzzReader reader;
  std::string name, content;
};

std::vector<Seed> loadCorpus() {
  std::vector<Seed> seeds;
  for (const auto& dir : std::filesystem::directory_iterator(sourceDir() / "tests/fuzz/corpus")) {
    const auto reader = fuzzReaderNamed(dir.path().filename().string());
    EXPECT_TRUE(reader) << "corpus folder of no reader: " << dir.path();
    if (!reader) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
      std::ifstream in(e.path(), std::ios::binary);
      seeds.push_back(
          {*reader, e.path().lexically_relative(dir.path().parent_path()).string(),
           std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>())});
    }
  }
  std::sort(seeds.begin(), seeds.end(),
            [](const Seed& a, const Seed& b) { return a.name < b.name; });
  return seeds;
}

bool fuzzOne(FuzzReader reader, const std::string& input) {
  return reader == FuzzReader::kScenarioYaml ? fuzzScenarioYaml(input)
                                             : fuzzKittiReader(reader, input);
}

int iterations() {
  const char* env = std::getenv("SLAMMOT_FUZZ_ITERATIONS");
  return env ? std::max(0, std::atoi(env)) : 1500;
}

std::string mutate(std::string s, std::mt19937& rng) {
  static const std::vector<std::string> kTokens = {
      "nan",    "inf",        "-",           "1e309",       "+",        ",",
      ",,",     " ",          "\n",          "\r\n",        ":",        "P2:",
      "R_rect", "2147483647", "-2147483648", "99999999999", "0x1p3",    std::string(1, '\0'),
      "Car",    "DontCare",   "{",           "}",           "[",        "]",
      ": ",     "- ",         "&a",          "*a",          "!!binary", "~",
      "'",      "\"",         "\t",          "..",          "/"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits && !s.empty(); ++k) {
    const std::size_t pos = rng() % s.size();
    switch (rng() % 5) {
      case 0: s[pos] = static_cast<char>(rng() % 256); break;
      case 1: s.resize(pos); break;  // cut file
      case 2: s.erase(pos, 1 + rng() % 8); break;
      case 3: s.insert(pos, kTokens[rng() % kTokens.size()]); break;
      case 4: s.insert(pos, s.substr(pos, rng() % 40)); break;  // duplicate a stretch
    }
  }
  return s;
}

TEST(FuzzReplay, EveryReaderHasACorpus) {
  const auto seeds = loadCorpus();
  for (const auto& [reader, folder] : fuzzReaders())
    EXPECT_TRUE(std::any_of(seeds.begin(), seeds.end(),
                            [r = reader](const Seed& s) { return s.reader == r; }))
        << "no corpus for " << folder;
}

TEST(FuzzReplay, CorpusFilesNeverCrash) {
  // Seeds parse; crash inputs (crash-*) only must not crash.
  for (const Seed& s : loadCorpus()) {
    const bool ok = fuzzOne(s.reader, s.content);
    if (s.name.find("crash-") == std::string::npos) {
      EXPECT_TRUE(ok) << "seed " << s.name;
    }
  }
}

TEST(FuzzReplay, SeededMutationsNeverCrash) {
  const auto seeds = loadCorpus();
  const int n = iterations();
  std::mt19937 rng(20240607);
  int rejected = 0, accepted = 0;
  for (const Seed& seed : seeds) {
    for (int i = 0; i < n; ++i) {
      const std::string input = mutate(seed.content, rng);
      SCOPED_TRACE(seed.name + " mutation " + std::to_string(i));
      (fuzzOne(seed.reader, input) ? accepted : rejected) += 1;
    }
  }
  // Both outcomes occur: the mutations reach the error paths and the accepting paths.
  if (n >= 1000) {
    EXPECT_GT(rejected, n);
    EXPECT_GT(accepted, n / 4);
  }
}

}  // namespace
}  // namespace slammot::test
