// Core geometry costs: 3D IoU is in the evaluator's and the AB3DMOT baseline's inner loops.

#include <benchmark/benchmark.h>

#include "slammot/core/iou.hpp"

namespace {

void BM_Iou3d(benchmark::State& state) {
  slammot::Box3 a;
  a.center_m = {0.0, 0.0, 0.0};
  a.length_m = 4.5;
  a.width_m = 1.8;
  a.height_m = 1.5;
  slammot::Box3 b = a;
  b.center_m = {0.7, 0.3, 0.1};
  b.yaw_rad = 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(slammot::iou3d(a, b));
  }
}
BENCHMARK(BM_Iou3d);

}  // namespace
