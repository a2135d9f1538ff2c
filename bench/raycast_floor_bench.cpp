// The floor under BM_RayCastHdl64e: Embree alone on the same scene and the same rays (the
// scanner's directions, origins and ray times, prepared before the timing), no shading, noise or
// output. What BM_RayCastHdl64e costs above it is the scanner's own per-ray work.

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "scene_impl.hpp"  // sim/src/lidar: the Embree scene behind Scene
#include "sim/lidar/lidar_scanner.hpp"
#include "sim_bench_scene.hpp"

namespace {

using namespace slammot::sim;
using namespace slammot::sim::bench;

/// Every ray of one sweep, in the scanner's packets of 8 (a column's beams, padded lanes invalid).
struct SweepRays {
  std::vector<RTCRay8> packets;
  std::vector<std::array<int, 8>> valid;
};

SweepRays sweepRays(const LidarScanner& scanner, float tnear, float tfar) {
  const int R = scanner.config().rings(), N = scanner.config().azimuth_steps;
  SweepRays rays;
  for (int c = 0; c < N; ++c) {
    const double s = static_cast<double>(c) / N;
    const Eigen::Isometry3d T_c = interpolatePose(sensorPose(), sensorEndPose(), s);
    const Eigen::Matrix3f R_c = T_c.linear().cast<float>();
    const Eigen::Vector3f o = T_c.translation().cast<float>();
    for (int r0 = 0; r0 < R; r0 += 8) {
      RTCRay8 p{};
      std::array<int, 8> valid{};
      for (int i = 0; i < 8; ++i) {
        const int r = std::min(r0 + i, R - 1);
        valid[static_cast<std::size_t>(i)] = r0 + i < R ? -1 : 0;
        const Eigen::Vector3f d = R_c * scanner.direction(c, r).cast<float>();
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
  const int parts = std::max(1, tbb::this_task_arena::max_concurrency());
  std::vector<unsigned> hits(static_cast<std::size_t>(parts));
  for (auto _ : state) {
    tbb::parallel_for(0, parts, [&](int p) {
      unsigned hit = 0;
      alignas(64) RTCRayHit8 rh;
      for (std::size_t i = n * p / parts; i < n * (p + 1) / parts; ++i) {
        rh.ray = rays.packets[i];
        for (int l = 0; l < 8; ++l)
          rh.hit.geomID[l] = rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
        m.intersectStatic8(rays.valid[i].data(), rh);
        m.intersectObjects8(rays.valid[i].data(), rh);
        for (int l = 0; l < 8; ++l) hit += rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
      }
      hits[static_cast<std::size_t>(p)] = hit;
    });
    benchmark::DoNotOptimize(hits.data());
  }
  state.counters["Mrays/s"] = benchmark::Counter(
      static_cast<double>(scanner.config().raysPerScan()) * state.iterations() / 1e6,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RayCastFloorHdl64e)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
