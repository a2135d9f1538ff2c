#include "driver/bench/bench_command.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <vector>

#include "sim/simulation.hpp"

namespace slammot::driver {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

/// printf-style formatting onto a stream, so the table reads as it did when printed to stdout.
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void print(std::ostream& out, const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::vector<char> text(static_cast<std::size_t>(std::max(n, 0)) + 1);
  std::vsnprintf(text.data(), text.size(), format, args);
  va_end(args);
  out << text.data();
}

}  // namespace

int benchCommand(const BenchOptions& o, std::ostream& out, std::ostream& err) {
  const sim::Scenario scenario = sim::loadScenario(o.scenario);
  sim::SimulatedRun run(scenario);
  std::vector<double> stages[5];
  sim::SimFrame frame;
  std::size_t points = 0;
  while ((o.frames <= 0 || static_cast<int>(stages[0].size()) < o.frames) && run.next(frame)) {
    const sim::SimTimings& t = frame.timings;
    const double v[5] = {t.sumo_ms, t.scene_ms, t.raycast_ms, t.gt_ms, t.total_ms()};
    for (int i = 0; i < 5; ++i) stages[i].push_back(v[i]);
    points += frame.frame.points.size();
  }
  const auto n = stages[0].size();
  if (n == 0) {
    err << "slammot bench: the scenario produced no frames\n";
    return 1;
  }
  const char* names[5] = {"SUMO step", "scene update", "ray cast", "GT / visibility",
                          "whole frame"};
  // docs/targets.md's targets on the mean per frame (0: none); a missed one is marked, not an
  // error, since a loaded machine misses it without any regression in the code.
  const double targets[5] = {0, 0, 5, 0, 15};
  int missed = 0;
  print(out, "slammot bench: %s, %zu frames, sensor %s (%d rays/scan), %.0f points/frame\n",
        scenario.name.c_str(), n, scenario.sensor.name.c_str(), scenario.sensor.raysPerScan(),
        static_cast<double>(points) / n);
  print(out, "%-16s %9s %9s %9s %9s %8s %s\n", "stage (ms/frame)", "mean", "p50", "p95", "max",
        "target", "verdict (mean)");
  for (int i = 0; i < 5; ++i) {
    double sum = 0;
    for (double x : stages[i]) sum += x;
    const double mean = sum / static_cast<double>(n);
    char target[16] = "";
    if (targets[i] > 0) std::snprintf(target, sizeof(target), "<= %g", targets[i]);
    const bool miss = targets[i] > 0 && !(mean <= targets[i]);
    missed += miss ? 1 : 0;
    print(out, "%-16s %9.2f %9.2f %9.2f %9.2f %8s %s\n", names[i], mean, percentile(stages[i], 0.5),
          percentile(stages[i], 0.95), *std::max_element(stages[i].begin(), stages[i].end()),
          target, targets[i] > 0 ? (miss ? "MISSED" : "met") : "");
  }
  double ray_sum = 0;
  for (double x : stages[2]) ray_sum += x;
  print(out, "ray throughput: %.1f Mrays/s\n",
        scenario.sensor.raysPerScan() * static_cast<double>(n) / (ray_sum * 1e3));
  if (missed > 0)
    print(out, "%d target(s) MISSED (mean over %zu frames; other load on the machine counts)\n",
          missed, n);
  else
    print(out, "every target met\n");
  return 0;
}

}  // namespace slammot::driver
