// LiDAR odometry per scan (issue 5 target: <= 7 ms for an HDL-64E scan of ~120k points).
// Sequences are registered in order (the odometry needs continuity); at the end of a sequence the
// odometry restarts outside the timed region.

#include <benchmark/benchmark.h>

#include <iomanip>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include "eval/kitti/velodyne.hpp"
#include "slammot/core/se3.hpp"
#include "slammot/odometry/lidar_odometry.hpp"
#include "synthetic_scene.hpp"
#include "test_paths.hpp"

namespace {

using slammot::LidarOdometry;
using slammot::OdometryConfig;
using slammot::PointCloud;

struct Sequence {
  std::vector<PointCloud> scans;
  std::vector<double> stamps_s;
};

// 64 x 2048 rays (HDL-64E-like), 12 m/s along a street, sweeps with motion.
const Sequence& syntheticSequence() {
  static const Sequence seq = [] {
    Sequence s;
    const auto scene = slammot::test::makeStreetScene(17, 120.0);
    slammot::test::ScanPattern pattern;  // defaults: 64 x 2048, 120 m
    std::mt19937 rng(3);
    auto pose = [](double t) {
      return slammot::poseFromXyzRpy(12.0 * t, 0.8 * std::sin(t), 1.73, 0.0, 0.0,
                                     0.1 * std::cos(t));
    };
    for (int k = 0; k < 20; ++k) {
      s.scans.push_back(slammot::test::castSweep(scene, pose, 0.1 * k, pattern, rng));
      s.stamps_s.push_back(0.1 * k);
    }
    return s;
  }();
  return seq;
}

const Sequence& kittiSequence() {
  static const Sequence seq = [] {
    Sequence s;
    const auto dir = slammot::test::kittiDir() / "odometry" / "sequences" / "00" / "velodyne";
    for (int k = 0; k < 6; ++k) {
      std::ostringstream name;
      name << std::setw(6) << std::setfill('0') << k << ".bin";
      if (!std::filesystem::exists(dir / name.str())) return Sequence{};
      s.scans.push_back(slammot::eval::readVelodyneBin(dir / name.str()));
      s.stamps_s.push_back(0.1 * k);
    }
    return s;
  }();
  return seq;
}

void runSequence(benchmark::State& state, const Sequence& seq) {
  if (seq.scans.empty()) {
    state.SkipWithError("sequence not available");
    return;
  }
  auto odom = std::make_unique<LidarOdometry>(OdometryConfig{});
  std::size_t k = 0;
  double points = 0.0;
  for (auto _ : state) {
    if (k == seq.scans.size()) {
      state.PauseTiming();
      odom = std::make_unique<LidarOdometry>(OdometryConfig{});
      k = 0;
      state.ResumeTiming();
    }
    const auto r = odom->registerScan(seq.scans[k], seq.stamps_s[k]);
    benchmark::DoNotOptimize(r.T_world_ego);
    points += static_cast<double>(seq.scans[k].size());
    ++k;
  }
  state.counters["points_per_scan"] = points / static_cast<double>(state.iterations());
}

void BM_OdometrySyntheticHdl64(benchmark::State& state) { runSequence(state, syntheticSequence()); }
BENCHMARK(BM_OdometrySyntheticHdl64)->Unit(benchmark::kMillisecond)->Iterations(200);

void BM_OdometryKitti00(benchmark::State& state) { runSequence(state, kittiSequence()); }
BENCHMARK(BM_OdometryKitti00)->Unit(benchmark::kMillisecond)->Iterations(120);

}  // namespace
