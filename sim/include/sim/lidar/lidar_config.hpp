#pragma once
// Spinning LiDAR model parameters (docs/simulation.md). Defaults: a Velodyne HDL-64E S3 at 10 Hz.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace slammot::sim {

struct LidarConfig {
  std::string name = "hdl64e";
  /// Elevation of each laser, ring 0 = top beam, strictly descending (degrees).
  std::vector<double> elevation_deg;
  int azimuth_steps = 2048;        ///< Firings per laser per revolution (0.176 deg at 10 Hz).
  double rotation_rate_hz = 10.0;  ///< One sweep = 1 / rate; must equal the SUMO step.
  double min_range_m = 0.9;        ///< Returns closer than this are discarded.
  double max_range_m = 120.0;
  double range_noise_sigma_m = 0.02;  ///< Gaussian, per return (spec: +-2 cm).
  double dropout_probability = 0.02;  ///< Random loss of any return.
  /// Extra loss for weak returns: p += weak_dropout_probability * (1 - I / weak_intensity_limit)
  /// for I below the limit (CARLA's DropOffAtZeroIntensity / DropOffIntensityLimit idea).
  double weak_dropout_probability = 0.3;
  double weak_intensity_limit = 0.15;
  double atmosphere_attenuation_per_m = 0.004;  ///< Intensity *= exp(-a r) (CARLA default).
  double mount_height_m = 1.73;                 ///< LiDAR origin above the road (KITTI).
  double mount_forward_m = 0.0;                 ///< LiDAR origin ahead of the ego box centre.
  /// false (default): each point in the sensor frame at its own firing time, as a real spinning
  /// LiDAR (and KITTI's .bin) reports it, so the odometry's deskew has real work to do. true:
  /// points already motion-compensated into the sweep-start frame (an ideal deskew).
  bool motion_compensated = false;

  int rings() const { return static_cast<int>(elevation_deg.size()); }
  double sweepPeriod_s() const { return 1.0 / rotation_rate_hz; }
  int raysPerScan() const { return rings() * azimuth_steps; }
};

/// HDL-64E S3 per-laser vertical angles sorted top to bottom: upper block +1.96 .. -8.56 deg
/// (~1/3 deg), lower block -8.77 .. -24.56 deg (~1/2 deg). Source: ros-drivers/velodyne,
/// velodyne_pointcloud/params/64e_s3-xiesc.yaml (vert_correction, converted to degrees).
std::vector<double> hdl64eElevationsDeg();
/// The default sensor: LidarConfig{} with hdl64eElevationsDeg().
LidarConfig hdl64eConfig();

/// Throws std::invalid_argument "<context>.<field>: why" when the config is unusable.
void validateLidarConfig(const LidarConfig& config, const std::string& context);

/// Directory of the YAML presets: $SLAMMOT_SCENARIOS_DIR/sensors or <repo>/scenarios/sensors.
std::filesystem::path sensorPresetDir();
/// Loads `<sensorPresetDir()>/<name>.yaml` (hdl64e, vlp16, hdl32e, os1-128, ...).
LidarConfig loadLidarPreset(const std::string& name);
/// Loads a LiDAR YAML file (same keys as LidarConfig; `preset:` starts from a named preset).
LidarConfig loadLidarFile(const std::filesystem::path& file);

}  // namespace slammot::sim
