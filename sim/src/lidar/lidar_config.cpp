#include "sim/lidar/lidar_config.hpp"

#include <cmath>
#include <stdexcept>

namespace slammot::sim {

std::vector<double> hdl64eElevationsDeg() {
  return {1.960,   1.562,   1.293,   0.895,   0.591,   0.204,   -0.089,  -0.452,  -0.756,  -1.143,
          -1.459,  -1.810,  -2.091,  -2.488,  -2.792,  -3.119,  -3.469,  -3.819,  -4.157,  -4.530,
          -4.809,  -5.135,  -5.483,  -5.889,  -6.190,  -6.560,  -6.849,  -7.230,  -7.552,  -7.943,
          -8.219,  -8.563,  -8.775,  -9.300,  -9.744,  -10.176, -10.754, -11.295, -11.913, -12.294,
          -12.830, -13.163, -13.806, -14.291, -14.927, -15.385, -15.906, -16.274, -16.801, -17.368,
          -17.964, -18.429, -18.923, -19.247, -19.892, -20.429, -21.064, -21.491, -21.976, -22.358,
          -22.966, -23.549, -24.147, -24.555};
}

LidarConfig hdl64eConfig() {
  LidarConfig config;
  config.elevation_deg = hdl64eElevationsDeg();
  return config;
}

void validateLidarConfig(const LidarConfig& c, const std::string& context) {
  auto fail = [&](const std::string& field, const std::string& why) {
    throw std::invalid_argument(context + "." + field + ": " + why);
  };
  if (c.elevation_deg.empty()) fail("elevation_deg", "no lasers");
  if (c.elevation_deg.size() > 65535) fail("elevation_deg", "too many lasers");
  for (std::size_t i = 0; i < c.elevation_deg.size(); ++i) {
    const double e = c.elevation_deg[i];
    if (!std::isfinite(e) || std::abs(e) >= 89.0) fail("elevation_deg", "angle out of (-89, 89)");
    if (i > 0 && !(e < c.elevation_deg[i - 1]))
      fail("elevation_deg", "must be strictly descending (ring 0 = top beam)");
  }
  if (c.azimuth_steps < 16 || c.azimuth_steps > 100000) fail("azimuth_steps", "out of [16, 1e5]");
  if (!(c.rotation_rate_hz > 0.0)) fail("rotation_rate_hz", "must be > 0");
  if (!(c.max_range_m > c.min_range_m) || !(c.min_range_m >= 0.0))
    fail("max_range_m", "need 0 <= min_range_m < max_range_m");
  if (!(c.range_noise_sigma_m >= 0.0)) fail("range_noise_sigma_m", "must be >= 0");
  if (!(c.dropout_probability >= 0.0 && c.dropout_probability < 1.0))
    fail("dropout_probability", "out of [0, 1)");
  if (!(c.weak_dropout_probability >= 0.0 && c.weak_dropout_probability <= 1.0))
    fail("weak_dropout_probability", "out of [0, 1]");
  if (!(c.weak_intensity_limit >= 0.0)) fail("weak_intensity_limit", "must be >= 0");
  if (!(c.atmosphere_attenuation_per_m >= 0.0))
    fail("atmosphere_attenuation_per_m", "must be >= 0");
  if (!std::isfinite(c.mount_height_m) || !std::isfinite(c.mount_forward_m))
    fail("mount_height_m", "must be finite");
}

}  // namespace slammot::sim
