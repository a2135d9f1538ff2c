// Simulator benchmarks on the default scenario (intersection-occlusion): targets ray cast <= 5 ms
// per HDL-64E scan (docs/targets.md; issue 20 asks <= 4 ms), whole simulated frame <= 15 ms on the
// 2-core CI machine. BM_RayCastFloorHdl64e (raycast_floor_bench.cpp) is Embree alone on the same
// rays, the floor under BM_RayCastHdl64e.

#include <memory>

#include <benchmark/benchmark.h>

#include "sim/lidar/lidar_scanner.hpp"
#include "sim/lidar/visibility.hpp"
#include "sim/simulation.hpp"
#include "sim_bench_scene.hpp"

namespace {

using namespace slammot::sim;
using namespace slammot::sim::bench;

void BM_RayCastHdl64e(benchmark::State& state) {
  Scene scene(defaultScenario().world);
  scene.setObjects(junctionTraffic());
  const LidarScanner scanner(defaultScenario().sensor);
  ScanResult scan;
  const Eigen::Isometry3d T1 = sensorEndPose();
  std::uint64_t seed = 1;
  for (auto _ : state) {
    scanner.scan(scene, sensorPose(), T1, seed++, scan);
    benchmark::DoNotOptimize(scan.points.xyz_m.data());
  }
  state.counters["Mrays/s"] = benchmark::Counter(
      static_cast<double>(scanner.config().raysPerScan()) * state.iterations() / 1e6,
      benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(scan.points.size());
}
BENCHMARK(BM_RayCastHdl64e)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SceneUpdate30(benchmark::State& state) {
  Scene scene(defaultScenario().world);
  const auto objects = junctionTraffic();
  for (auto _ : state) scene.setObjects(objects);
}
BENCHMARK(BM_SceneUpdate30)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Visibility30(benchmark::State& state) {
  Scene scene(defaultScenario().world);
  scene.setObjects(junctionTraffic());
  const LidarScanner scanner(defaultScenario().sensor);
  ScanResult scan;
  scanner.scan(scene, sensorPose(), sensorPose(), 1, scan);
  for (auto _ : state) benchmark::DoNotOptimize(computeVisibility(scene, scanner, scan));
}
BENCHMARK(BM_Visibility30)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Whole frames of the default scenario through SimulatedRun, restarted when it ends; the
/// counters are the mean stage times per frame.
void BM_SimulatedFrame(benchmark::State& state) {
  auto run = std::make_unique<SimulatedRun>(defaultScenario());
  SimFrame frame;
  SimTimings sum;
  for (auto _ : state) {
    if (!run->next(frame)) {
      state.PauseTiming();
      run.reset();
      run = std::make_unique<SimulatedRun>(defaultScenario());
      state.ResumeTiming();
      run->next(frame);
    }
    sum.sumo_ms += frame.timings.sumo_ms;
    sum.scene_ms += frame.timings.scene_ms;
    sum.raycast_ms += frame.timings.raycast_ms;
    sum.gt_ms += frame.timings.gt_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["sumo_ms"] = sum.sumo_ms / n;
  state.counters["scene_ms"] = sum.scene_ms / n;
  state.counters["raycast_ms"] = sum.raycast_ms / n;
  state.counters["gt_ms"] = sum.gt_ms / n;
}
BENCHMARK(BM_SimulatedFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(450);

}  // namespace
