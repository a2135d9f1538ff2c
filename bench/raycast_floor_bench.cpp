// The floor under BM_RayCastHdl64e: Embree alone on the same scene and the same rays (the
// scanner's directions, origins, ray times and packets, prepared before the timing), every packet
// through the static and then the objects query, no shading, noise or output. What
// BM_RayCastHdl64e costs above it is the scanner's own work (it also skips the objects query for
// rays that cannot reach an object, which this loop does not).

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "scene_impl.hpp"  // sim/src/lidar: the Embree scene behind Scene
#include "sim/lidar/lidar_scanner.hpp"
#include "sim_bench_scene.hpp"

namespace {

using namespace slammot::sim;
using namespace slammot::sim::bench;

/// Every ray of one sweep in the scanner's packets: per block of 8 columns one packet per ring
/// across the columns (lanes past the last column invalid).
struct SweepRays {
  std::vector<RTCRay8> packets;
  std::vector<std::array<int, 8>> valid;
};

SweepRays sweepRays(const LidarScanner& scanner, float tnear, float tfar) {
  const int R = scanner.config().rings(), N = scanner.config().azimuth_steps;
  SweepRays rays;
  for (int c0 = 0; c0 < N; c0 += 8) {
    for (int r = 0; r < R; ++r) {
      RTCRay8 p{};
      std::array<int, 8> valid{};
      for (int i = 0; i < 8; ++i) {
        const int c = std::min(c0 + i, N - 1);
        const double s = static_cast<double>(c) / N;
        const Eigen::Isometry3d T_c = interpolatePose(sensorPose(), sensorEndPose(), s);
        const Eigen::Vector3f o = T_c.translation().cast<float>();
        const Eigen::Vector3f d =
            T_c.linear().cast<float>() * scanner.direction(c, r).cast<float>();
        valid[static_cast<std::size_t>(i)] = c0 + i < N ? -1 : 0;
        p.org_x[i] = o.x(), p.org_y[i] = o.y(), p.org_z[i] = o.z();
        p.dir_x[i] = d.x(), p.dir_y[i] = d.y(), p.dir_z[i] = d.z();
        p.tnear[i] = tnear, p.tfar[i] = tfar, p.time[i] = static_cast<float>(s);
        p.mask[i] = ~0u, p.id[i] = static_cast<unsigned>(r), p.flags[i] = 0;
      }
      rays.packets.push_back(p);
      rays.valid.push_back(valid);
    }
  }
  return rays;
}

void BM_RayCastFloorHdl64e(benchmark::State& state) {
  Scene scene(defaultScenario().world);
  scene.setObjects(junctionTraffic());
  const LidarScanner scanner(defaultScenario().sensor);
  const SweepRays rays = sweepRays(scanner, static_cast<float>(scanner.config().min_range_m),
                                   static_cast<float>(scanner.config().max_range_m));
  const Scene::Impl& m = scene.impl();
  const std::size_t n = rays.packets.size();
  // Parts of 64 columns handed to whichever thread is free, as the scanner's.
  const std::size_t part = 8 * static_cast<std::size_t>(scanner.config().rings());
  std::atomic<unsigned> hits{0};
  for (auto _ : state) {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, part),
        [&](const tbb::blocked_range<std::size_t>& range) {
          unsigned hit = 0;
          alignas(64) RTCRayHit8 rh;
          for (std::size_t i = range.begin(); i < range.end(); ++i) {
            rh.ray = rays.packets[i];
            for (int l = 0; l < 8; ++l)
              rh.hit.geomID[l] = rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
            m.intersectStatic8(rays.valid[i].data(), rh);
            m.intersectObjects8(rays.valid[i].data(), rh);
            for (int l = 0; l < 8; ++l) hit += rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
          }
          hits += hit;
        },
        tbb::simple_partitioner());
    benchmark::DoNotOptimize(hits.load());
  }
  state.counters["Mrays/s"] = benchmark::Counter(
      static_cast<double>(scanner.config().raysPerScan()) * state.iterations() / 1e6,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RayCastFloorHdl64e)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
