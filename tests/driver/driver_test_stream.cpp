#include "driver_test_stream.hpp"

#include <random>

#include "driver/run/method_runner.hpp"
#include "driver/run/run_loop.hpp"
#include "slammot/core/se3.hpp"

namespace slammot::test {

std::vector<driver::StreamFrame> syntheticStream(const SyntheticStreamConfig& c) {
  std::mt19937 rng(c.seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<driver::StreamFrame> frames;
  for (int f = 0; f < c.frames; ++f) {
    const double t = 0.1 * f;
    driver::StreamFrame sf;
    sf.frame.index = sf.gt.index = f;
    sf.frame.stamp_s = sf.gt.stamp_s = t;
    sf.gt.T_world_ego = poseFromXyzRpy(5.0 * t, 0.0, 1.73, 0.0, 0.0, 0.0);
    sf.sim_ms = 1.0;
    const Eigen::Vector3d centres[2] = {{15.0 + 5.0 * t, 3.5, 0.8}, {60.0 - 5.0 * t, -3.5, 0.8}};
    const double yaws[2] = {0.0, 3.14159265358979};
    for (int i = 0; i < 2; ++i) {
      GroundTruthObject o;
      o.id = i + 1;
      o.name = "car" + std::to_string(i + 1);
      o.box_world.center_m = centres[i];
      o.box_world.length_m = 4.5;
      o.box_world.width_m = 1.9;
      o.box_world.height_m = 1.6;
      o.box_world.yaw_rad = yaws[i];
      o.speed_mps = 5.0;
      o.points_on_object = 200;
      o.visible_fraction = 1.0;
      sf.gt.objects.push_back(o);
      const bool missed = i == 0 && f >= c.gap_start && f < c.gap_start + c.gap_length;
      if (missed) continue;
      Detection d;
      d.box_sensor = transformBox(sf.gt.T_world_ego.inverse(), o.box_world);
      d.box_sensor.center_m.x() += noise(rng);
      d.box_sensor.center_m.y() += noise(rng);
      d.confidence = 0.9;
      d.raw_score = 0.9;
      sf.frame.detections.push_back(d);
      sf.detection_source_ids.push_back(o.id);
    }
    frames.push_back(std::move(sf));
  }
  return frames;
}

SyntheticRun runSynthetic(const std::vector<std::string>& methods,
                          const SyntheticStreamConfig& config, bool parallel) {
  driver::VectorFrameSource source(syntheticStream(config));
  std::vector<std::unique_ptr<driver::MethodRunner>> runners;
  for (const auto& m : methods) runners.push_back(driver::makeMethodRunner(m, true));
  auto poses = driver::makeGroundTruthPoseStage();
  SyntheticRun out;
  out.record = driver::runLockstep(source, poses.get(), runners, 0, {}, parallel);
  out.record.stream.scenario = "synthetic";
  out.record.stream.seed = config.seed;
  out.evaluation = driver::evaluateRun(out.record, driver::EvalSettings{});
  return out;
}

std::filesystem::path freshTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("slammot_driver_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace slammot::test
