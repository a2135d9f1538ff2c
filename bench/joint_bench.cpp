// Per-frame cost of the tightly coupled core with 30 tracks (docs/targets.md: <= 15 ms on 2 cores,
// flat in sequence length):
//  - BM_JointBackend30Tracks: the joint graph alone (association + solve), synthetic odometry.
//  - BM_JointBackendLongRun: 3000 frames in one pass; mean wall and thread-CPU ms per 500-frame
//    bucket and peak RSS growth as counters, to show the cost and memory stay flat.
//  - BM_SlamMotCore30Tracks: the whole core (dynamic boxes + LiDAR odometry on HDL-64E-like
//    synthetic sweeps + joint graph) per frame, per method.

#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "slammot/core/se3.hpp"
#include "slammot/joint/joint_backend.hpp"
#include "slammot/pipeline/slam_mot.hpp"
#include "synthetic_joint_sequence.hpp"
#include "synthetic_scene.hpp"

namespace {

using slammot::test::ConstantVelocityObject;

constexpr double kEgoSpeedMps = 10.0;

/// 30 cars in 6 lanes around the ego, driving with it at slightly different speeds.
std::vector<ConstantVelocityObject> thirtyCars() {
  std::vector<ConstantVelocityObject> cars;
  for (int lane = 0; lane < 6; ++lane) {
    for (int slot = 0; slot < 5; ++slot) {
      const double y = -11.25 + 4.5 * lane;
      const double x = -32.0 + 16.0 * slot + (lane % 2) * 8.0;
      const double dv = 0.05 * ((lane * 5 + slot) % 5 - 2);
      cars.push_back({{x, y}, 0.0, kEgoSpeedMps + dv});
    }
  }
  return cars;
}

slammot::test::JointScenario scenario(int frames) {
  slammot::test::JointScenario s;
  s.frames = frames;
  s.ego_speed_mps = kEgoSpeedMps;
  s.step_bias << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0005;
  s.step_sigma << 0.01, 0.01, 0.0, 0.0, 0.0, 0.0005;
  s.objects = thirtyCars();
  s.detection_confidence = 0.9;
  return s;
}

void BM_JointBackend30Tracks(benchmark::State& state) {
  const auto seq = slammot::test::makeJointSequence(scenario(400));
  slammot::JointBackend backend(slammot::trackerConfigFor(slammot::TrackerMethod::kConf),
                                slammot::JointConfig{});
  std::size_t k = 0;
  for (; k < 50; ++k)
    backend.step(seq[k].odometry, seq[k].detections, static_cast<int>(k));  // warm up
  double solve_ms = 0.0;
  std::size_t tracks = 0;
  for (auto _ : state) {
    if (k == seq.size()) {
      state.SkipWithError("sequence exhausted");
      break;
    }
    const auto r = backend.step(seq[k].odometry, seq[k].detections, static_cast<int>(k));
    solve_ms += r.solve_ms;
    tracks += r.tracks.size();
    ++k;
  }
  state.counters["tracks"] =
      benchmark::Counter(static_cast<double>(tracks), benchmark::Counter::kAvgIterations);
  state.counters["solve_ms"] = benchmark::Counter(solve_ms, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_JointBackend30Tracks)->Unit(benchmark::kMillisecond)->Iterations(300);

/// CPU time of this thread: unlike wall time it is not inflated when other jobs share the cores.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

long maxRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

void BM_JointBackendLongRun(benchmark::State& state) {
  constexpr int kFrames = 3000;
  constexpr int kBucket = 500;
  const auto seq = slammot::test::makeJointSequence(scenario(kFrames));
  for (auto _ : state) {
    slammot::JointBackend backend(slammot::trackerConfigFor(slammot::TrackerMethod::kConf),
                                  slammot::JointConfig{});
    std::vector<double> bucket_ms(kFrames / kBucket, 0.0);
    std::vector<double> bucket_cpu_ms(kFrames / kBucket, 0.0);
    long rss_at_first_bucket = 0;
    double tracks_last = 0.0;
    for (int k = 0; k < kFrames; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = threadCpuMs();
      const auto r = backend.step(seq[k].odometry, seq[k].detections, k);
      bucket_cpu_ms[k / kBucket] += threadCpuMs() - c0;
      bucket_ms[k / kBucket] +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (k == kBucket - 1) rss_at_first_bucket = maxRssKb();
      tracks_last = static_cast<double>(r.tracks.size());
    }
    for (std::size_t b = 0; b < bucket_ms.size(); ++b) {
      const std::string range =
          std::to_string(b * kBucket) + "_" + std::to_string((b + 1) * kBucket);
      state.counters["wall_ms_" + range] = bucket_ms[b] / kBucket;
      state.counters["cpu_ms_" + range] = bucket_cpu_ms[b] / kBucket;
    }
    state.counters["peak_rss_growth_kb"] = static_cast<double>(maxRssKb() - rss_at_first_bucket);
    state.counters["tracks_at_end"] = tracks_last;
  }
}
BENCHMARK(BM_JointBackendLongRun)->Unit(benchmark::kMillisecond)->Iterations(1);

/// Pre-cast sweeps (HDL-64E-like, 64 x 1024) of a street with the 30 cars, and their detections.
struct SweepSequence {
  std::vector<slammot::Frame> frames;
};

const SweepSequence& sweeps() {
  static const SweepSequence seq = [] {
    SweepSequence s;
    const auto scene = slammot::test::makeStreetScene(11, 200.0);
    slammot::test::ScanPattern pattern;
    pattern.azimuth_steps = 1024;
    const auto cars = thirtyCars();
    std::mt19937 rng(5);
    std::normal_distribution<double> n01(0.0, 1.0);
    auto pose = [](double t) {
      return slammot::poseFromXyzRpy(kEgoSpeedMps * t, 0.0, 1.73, 0.0, 0.0, 0.0);
    };
    for (int k = 0; k < 120; ++k) {
      const double t = 0.1 * k;
      std::vector<slammot::Box3> boxes;
      for (const auto& c : cars) boxes.push_back(c.boxAt(t));
      slammot::Frame f;
      f.index = k;
      f.stamp_s = t;
      f.points = slammot::test::castSweep(scene, pose, t, pattern, rng, boxes);
      for (slammot::Box3 b : boxes) {
        b.center_m += Eigen::Vector3d(n01(rng), n01(rng), 0.0) * 0.1;
        slammot::Detection d;
        d.box_sensor = slammot::transformBox(pose(t).inverse(), b);
        d.confidence = 0.9;
        f.detections.push_back(d);
      }
      s.frames.push_back(std::move(f));
    }
    return s;
  }();
  return seq;
}

void BM_SlamMotCore30Tracks(benchmark::State& state) {
  const auto method = static_cast<slammot::PipelineMethod>(state.range(0));
  const SweepSequence& seq = sweeps();
  slammot::SlamMot pipeline(slammot::slamMotConfigFor(method));
  std::size_t k = 0;
  for (; k < 20; ++k) pipeline.process(seq.frames[k]);  // tracks confirmed, map built
  slammot::StageTimings sum;
  for (auto _ : state) {
    if (k == seq.frames.size()) {
      state.SkipWithError("sequence exhausted");
      break;
    }
    const auto r = pipeline.process(seq.frames[k++]);
    sum.odometry_ms += r.timings.odometry_ms;
    sum.association_ms += r.timings.association_ms;
    sum.solve_ms += r.timings.solve_ms;
  }
  state.SetLabel(std::string(slammot::toString(method)));
  state.counters["odometry_ms"] =
      benchmark::Counter(sum.odometry_ms, benchmark::Counter::kAvgIterations);
  state.counters["association_ms"] =
      benchmark::Counter(sum.association_ms, benchmark::Counter::kAvgIterations);
  state.counters["solve_ms"] = benchmark::Counter(sum.solve_ms, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SlamMotCore30Tracks)
    ->Arg(static_cast<int>(slammot::PipelineMethod::kConf))
    ->Arg(static_cast<int>(slammot::PipelineMethod::kSeparate))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(100);

}  // namespace
