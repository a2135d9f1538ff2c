// Tracking cost per frame with 30 live tracks (target <= 10 ms per frame on the 2-core machine).
// 30 cars on six lanes with seeded box noise and 5% random misses, ego driving along; the tracker
// is warmed up for 30 frames so every track is confirmed and the window is full, then each
// iteration is one frame.

#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "slammot/core/se3.hpp"
#include "slammot/tracking/tracker.hpp"

namespace {

using slammot::Box3;
using slammot::Detection;

struct Scene {
  std::mt19937 rng{42};
  int frame = 0;
  int kTargets = 30;
  int clutter = 0;  ///< Extra false detections per frame, uniform over 200 m x 200 m.
  double clutter_max_confidence = 0.9;  ///< Clutter c_det is uniform in [0.1, this].

  Eigen::Isometry3d ego() const {
    return slammot::poseFromXyzRpy(10.0 * 0.1 * frame, 0.0, 1.7, 0, 0, 0);
  }

  std::vector<Detection> detections() {
    std::normal_distribution<double> n01(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Detection> out;
    const double t = 0.1 * frame;
    const Eigen::Isometry3d T_ego_world = ego().inverse();
    for (int i = 0; i < kTargets; ++i) {
      if (u(rng) < 0.05) continue;
      const int lane = i % 6;
      const double dir = lane < 3 ? 1.0 : -1.0;
      const double speed = 8.0 + 0.5 * (i % 5);
      Box3 w;
      w.center_m = {-40.0 + 14.0 * (i / 6) + dir * speed * t,
                    -10.0 + 3.5 * lane + 24.0 * (i / 30) + 0.1 * n01(rng), 0.8};
      w.center_m.x() += 0.1 * n01(rng);
      w.length_m = 4.5;
      w.width_m = 1.8;
      w.height_m = 1.6;
      w.yaw_rad = (dir > 0 ? 0.0 : M_PI) + 0.02 * n01(rng);
      Detection d;
      d.box_sensor = slammot::transformBox(T_ego_world, w);
      d.confidence = 0.6 + 0.35 * u(rng);
      out.push_back(d);
    }
    for (int k = 0; k < clutter; ++k) {
      Box3 w;
      w.center_m = ego().translation() +
                   Eigen::Vector3d(200.0 * u(rng) - 100.0, 200.0 * u(rng) - 100.0, 0.8);
      w.length_m = 4.5;
      w.width_m = 1.8;
      w.height_m = 1.6;
      w.yaw_rad = 2.0 * M_PI * u(rng);
      Detection d;
      d.box_sensor = slammot::transformBox(T_ego_world, w);
      d.confidence = 0.1 + (clutter_max_confidence - 0.1) * u(rng);
      out.push_back(d);
    }
    ++frame;
    return out;
  }
};

void runMethod(benchmark::State& state, slammot::TrackerMethod method, int targets = 30,
               int clutter = 0, double clutter_max_confidence = 0.9) {
  slammot::Tracker tracker(slammot::trackerConfigFor(method));
  Scene scene;
  scene.kTargets = targets;
  scene.clutter = clutter;
  scene.clutter_max_confidence = clutter_max_confidence;
  std::size_t live = 0;
  for (int k = 0; k < 30; ++k)
    live = tracker.update(scene.detections(), scene.ego(), 0.1 * k).size();
  double solve_ms = 0.0;
  double assoc_ms = 0.0;
  double rounds = 0.0;
  for (auto _ : state) {
    const Eigen::Isometry3d T = scene.ego();
    const double stamp = 0.1 * scene.frame;
    auto dets = scene.detections();
    live = tracker.update(dets, T, stamp).size();
    solve_ms += tracker.lastTimings().solve_ms;
    assoc_ms += tracker.lastTimings().association_ms;
    rounds += tracker.lastTimings().solve_rounds;
    benchmark::DoNotOptimize(live);
  }
  state.counters["live_tracks"] = static_cast<double>(live);
  state.counters["solve_ms"] = solve_ms / static_cast<double>(state.iterations());
  state.counters["solve_rounds"] = rounds / static_cast<double>(state.iterations());
  state.counters["assoc_ms"] = assoc_ms / static_cast<double>(state.iterations());
}

void BM_TrackConf30(benchmark::State& s) { runMethod(s, slammot::TrackerMethod::kConf); }
void BM_TrackConfPred30(benchmark::State& s) { runMethod(s, slammot::TrackerMethod::kConfPred); }
void BM_TrackFg3dmot30(benchmark::State& s) { runMethod(s, slammot::TrackerMethod::kFg3dmot); }
void BM_TrackAb3dmot30(benchmark::State& s) { runMethod(s, slammot::TrackerMethod::kAb3dmot); }
// Flood (issue 18's case): 1000 detections and 200 tracks a frame. 200 true objects and 800
// clutter boxes scored below the birth threshold (0.5), as a detector run at a low threshold
// gives: every clutter box is gated against the tracks, none starts one.
void BM_TrackConfFlood1000(benchmark::State& s) {
  runMethod(s, slammot::TrackerMethod::kConf, 200, 800, 0.49);
}
// Ghost storm: the same 800 clutter boxes scored up to 0.9, so pairs within the two-point birth
// gate start tracks and about 1400 live in the window (a stress case, not a target).
void BM_TrackConfGhostStorm1000(benchmark::State& s) {
  runMethod(s, slammot::TrackerMethod::kConf, 200, 800, 0.9);
}
BENCHMARK(BM_TrackConf30)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_TrackConfFlood1000)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_TrackConfGhostStorm1000)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_TrackConfPred30)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_TrackFg3dmot30)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_TrackAb3dmot30)->Unit(benchmark::kMillisecond)->Iterations(200);

}  // namespace
