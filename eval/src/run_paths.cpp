#include "eval/run_paths.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace slammot::eval {

std::filesystem::path defaultRunDir(const std::filesystem::path& base, const std::string& scenario,
                                    std::time_t now) {
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", &tm);
  const auto name = std::filesystem::path(scenario).filename().replace_extension().string();
  return base / "runs" / (name + "-" + stamp);
}

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  auto tmp = path;
  tmp += ".tmp";
  std::error_code ec;
  auto fail = [&](const std::string& why) {
    std::filesystem::remove(tmp, ec);  // a .tmp never outlives a failed write
    throw std::runtime_error(why);
  };
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) fail("write failed for " + tmp.string());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

}  // namespace slammot::eval
