// Detector emulator cost per frame: it runs once per simulated sweep, so it must stay far below the
// 100 ms sweep period (target: < 5 ms for 120k points and 40 objects on one core).

#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "sim/detector/detector_emulator.hpp"
#include "slammot/core/se3.hpp"

namespace {

using namespace slammot;

struct Scene {
  Frame frame;
  GroundTruthFrame gt;
};

Scene makeScene(int n_objects, int n_points) {
  Scene s;
  s.gt.T_world_ego = poseFromXyzRpy(50.0, 20.0, 0.0, 0.0, 0.0, 0.3);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u01;
  for (int i = 0; i < n_objects; ++i) {
    Box3 b;
    const double r = 5.0 + 60.0 * u01(rng), az = 6.283 * u01(rng);
    b.center_m = Eigen::Vector3d(r * std::cos(az), r * std::sin(az), -0.97);
    b.length_m = 3.9;
    b.width_m = 1.6;
    b.height_m = 1.5;
    b.yaw_rad = az;
    GroundTruthObject o;
    o.id = i;
    o.box_world = transformBox(s.gt.T_world_ego, b);
    o.points_on_object = static_cast<int>(2e5 / (r * r));
    o.visible_fraction = u01(rng);
    o.parked = i % 5 == 0;
    s.gt.objects.push_back(o);
  }
  const std::int32_t codes[] = {kHitGround, kHitBuilding, kHitObstacle, kHitNothing};
  for (int i = 0; i < n_points; ++i) {
    const double r = 3.0 + 70.0 * u01(rng), az = 6.283 * u01(rng);
    s.frame.points.xyz_m.emplace_back(static_cast<float>(r * std::cos(az)),
                                      static_cast<float>(r * std::sin(az)), -1.7f);
    const int k = static_cast<int>(u01(rng) * 5.0);
    s.gt.point_hit_id.push_back(k < 4 ? codes[k] : static_cast<std::int32_t>(i % n_objects));
  }
  return s;
}

void BM_DetectFrame(benchmark::State& state) {
  Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  sim::DetectorConfig cfg;
  cfg.seed = 7;
  sim::DetectorEmulator emu(cfg);
  int f = 0;
  for (auto _ : state) {
    s.gt.index = f++;
    benchmark::DoNotOptimize(emu.detect(s.frame, s.gt));
  }
}
BENCHMARK(BM_DetectFrame)->Args({40, 120000})->Args({40, 0})->Unit(benchmark::kMillisecond);

}  // namespace
