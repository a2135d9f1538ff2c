// Runs every case of tests/hostile_input_cases.md through the `slammot` binary: each row's setup
// changes a fresh synthetic KITTI folder, then the command must exit with the row's code and
// print the row's message fragment.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "kitti/replay_test_util.hpp"
#include "test_paths.hpp"

namespace slammot {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string id, setup, command, message;
  int exit_code = -1;
  std::string after;  ///< Paths under the case folder that must (or, with '!', must not) exist.
};

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" `");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" `");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> splitOn(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t pos; (pos = s.find(sep, start)) != std::string::npos; start = pos + sep.size())
    out.push_back(s.substr(start, pos - start));
  out.push_back(s.substr(start));
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
    s.replace(pos, from.size(), to);
  return s;
}

/// The rows of the table (after the header and its |---| line).
std::vector<Case> readCases() {
  std::ifstream in(test::sourceDir() / "tests" / "hostile_input_cases.md");
  std::vector<Case> cases;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|---", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.empty() || line[0] != '|') continue;
    const auto cells = splitOn(line.substr(1, line.size() - 2), "|");  // no cell holds a "|"
    if (cells.size() != 6) {
      ADD_FAILURE() << "bad row: " << line;
      continue;
    }
    cases.push_back({trim(cells[0]), trim(cells[1]), trim(cells[2]), trim(cells[4]),
                     std::stoi(trim(cells[3])), trim(cells[5])});
  }
  return cases;
}

void writeFixture(const fs::path& dir) {
  test::writeSyntheticSequence(dir / "kitti", dir / "dets", "0000", 10, true, false);
  test::writeText(dir / "seqmap", "0000 empty 000000 000009\n");
  std::string poses, results;
  for (int f = 0; f < 10; ++f) poses += "1 0 0 0 0 1 0 0 0 0 1 0\n";
  test::writeText(dir / "poses" / "0000.txt", poses);
  std::istringstream labels(test::readText(dir / "kitti" / "label_02" / "0000.txt"));
  for (std::string l; std::getline(labels, l);) results += l + " 0.9\n";
  test::writeText(dir / "res" / "0000.txt", results);
}

/// `\xHH` in a setup stands for the byte 0xHH (binary files); the bytes so written are collected.
std::string decodeBytes(const std::string& s, std::string* binary = nullptr) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "\\x") == 0 && i + 3 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 2, 2), nullptr, 16));
      if (binary) *binary += out.back();
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

void applySetup(const fs::path& dir, const std::string& setup) {
  if (setup.empty()) return;
  for (const std::string& change : splitOn(setup, " ;; ")) {
    const bool append = change.find(" += ") != std::string::npos;
    const auto parts = splitOn(change, append ? " += " : " :=");
    ASSERT_EQ(parts.size(), 2u) << change;
    const fs::path file = dir / trim(parts[0]);
    const std::string text = replaceAll(
        parts[1].empty() || parts[1][0] != ' ' ? parts[1] : parts[1].substr(1), "\\n", "\n");
    const std::string bytes = decodeBytes(text);
    const std::string before = append ? test::readText(file) : "";
    test::writeText(file, before + bytes + (bytes.empty() ? "" : "\n"));
  }
}

std::pair<int, std::string> runCli(const std::string& args) {
  const std::string cmd = std::string(SLAMMOT_CLI_PATH) + " " + args + " 2>&1";
  std::string output;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p)) output += buf.data();
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, output};
}

TEST(HostileInput, EveryCaseOfTheTable) {
  const std::vector<Case> cases = readCases();
  ASSERT_GE(cases.size(), 40u) << "table not found or cut";
  test::TempDir tmp("hostile");
  for (const Case& c : cases) {
    SCOPED_TRACE(c.id);
    const fs::path dir = tmp.path() / c.id;
    writeFixture(dir);
    applySetup(dir, replaceAll(replaceAll(c.setup, "{dir}", dir.string()), "{src}",
                               test::sourceDir().string()));
    std::string args =
        replaceAll(c.command, "{kitti}",
                   "--root {dir}/kitti --detections {dir}/dets --seqmap {dir}/seqmap "
                   "--method ab3dmot --quiet --no-sweep --out {dir}/out");
    args = replaceAll(args, "{eval}",
                      "--gt {dir}/kitti --results {dir}/res --seqmap {dir}/seqmap --no-hota");
    args = replaceAll(args, "{dir}", dir.string());
    const auto [code, output] = runCli(args);
    EXPECT_EQ(code, c.exit_code) << args << "\n" << output;
    std::string binary;
    decodeBytes(c.setup, &binary);
    for (const char b : binary) {  // non-text input is reported, never echoed
      if (static_cast<unsigned char>(b) >= 0x80 || (b != '\n' && b != '\t' && b < 0x20)) {
        EXPECT_EQ(output.find(b), std::string::npos) << "raw byte echoed: " << output;
      }
    }
    const std::string message = replaceAll(c.message, "{dir}", dir.string());
    EXPECT_NE(output.find(message), std::string::npos) << args << "\nexpected: " << message << "\n"
                                                       << output;
    for (std::string path :
         c.after.empty() ? std::vector<std::string>{} : splitOn(c.after, " ;; ")) {
      const bool absent = !path.empty() && path[0] == '!';
      if (absent) path.erase(0, 1);
      EXPECT_EQ(fs::exists(dir / path), !absent)
          << (absent ? "left behind: " : "missing: ") << path;
    }
  }
  // Nothing was written beside the case folders (the seqmap-escape case aims outside --out).
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_TRUE(e.is_directory()) << e.path();
  EXPECT_FALSE(fs::exists(tmp.path().parent_path() / "esc.txt"));
}

}  // namespace
}  // namespace slammot
