#include "eval/kitti/point_times.hpp"

#include <cmath>
#include <cstring>

#include "eval/kitti/parse_error.hpp"
#include "eval/run_paths.hpp"
#include "text_table.hpp"

namespace slammot::eval {

std::filesystem::path pointTimesDir(const std::filesystem::path& root, const std::string& seq) {
  return root / "velodyne_point_times" / seq;
}

std::vector<float> parsePointTimes(std::string_view bytes, std::size_t num_points,
                                   const std::string& source) {
  static_assert(sizeof(float) == 4, "times are float32");
  if (bytes.size() != num_points * sizeof(float))
    throw KittiParseError(source, 0, 0,
                          "size " + std::to_string(bytes.size()) + " bytes, expected " +
                              std::to_string(num_points * sizeof(float)) +
                              " (one float32 for each of the " + std::to_string(num_points) +
                              " points of its scan)");
  std::vector<float> times(num_points);
  if (num_points) std::memcpy(times.data(), bytes.data(), bytes.size());
  for (std::size_t i = 0; i < num_points; ++i)
    if (!std::isfinite(times[i]))
      throw KittiParseError(source, 0, 0, "non-finite time of point " + std::to_string(i));
  return times;
}

std::vector<float> readPointTimes(const std::filesystem::path& path, std::size_t num_points) {
  return parsePointTimes(kitti_detail::readFileBytes(path), num_points, path.string());
}

void writePointTimes(const std::filesystem::path& path, const std::vector<float>& times_s) {
  std::string bytes(times_s.size() * sizeof(float), '\0');
  if (!times_s.empty()) std::memcpy(bytes.data(), times_s.data(), bytes.size());
  writeFileAtomic(path, bytes);
}

}  // namespace slammot::eval
