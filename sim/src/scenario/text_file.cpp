#include "sim/scenario/text_file.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/scenario/scenario.hpp"

namespace slammot::sim {
namespace {

/// Length of the UTF-8 sequence starting at s[i], 0 when it is not valid UTF-8.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const std::size_t n = b < 0x80           ? 1
                        : (b >> 5) == 0x6  ? 2
                        : (b >> 4) == 0xE  ? 3
                        : (b >> 3) == 0x1E ? 4
                                           : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  return n;
}

bool isBadControl(unsigned char b) {
  return (b < 0x20 && b != '\t' && b != '\n' && b != '\r' && b != '\f') || b == 0x7F;
}

}  // namespace

std::string whyNotText(std::string_view content) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < content.size();) {
    const auto b = static_cast<unsigned char>(content[i]);
    const std::size_t n = utf8Length(content, i);
    if (n == 0 || isBadControl(b)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "byte 0x%02X at %d:%d", static_cast<unsigned>(b), line, col);
      return buf;
    }
    if (b == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    i += n;
  }
  return "";
}

void requireTextFile(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string() + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string why = whyNotText(ss.str());
  if (!why.empty())
    throw ScenarioError(file.string() + ": not a text file (" + why + "): " + what +
                        " must be text (a compressed or binary file?)");
}

}  // namespace slammot::sim
