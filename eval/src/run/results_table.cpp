#include "eval/run/results_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slammot::eval {
namespace {

std::string fmt(double v, const char* spec) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), spec, v);
  return buf;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

}  // namespace

std::string formatResultsTable(const std::string& scenario, int frames,
                               const std::vector<MethodScores>& methods) {
  struct Col {
    const char* head;
    std::size_t width;
  };
  static const Col cols[] = {{"method", 10}, {"MOTA", 7},  {"HOTA", 7},   {"IDSW", 5},
                             {"IDrec", 7},   {"ATE", 7},   {"ATEmean", 8}, {"odom", 7},
                             {"assoc", 7},   {"solve", 7}, {"core", 7},   {"sim", 7}};
  std::string out = "scenario " + scenario + ", " + std::to_string(frames) +
                    " frames (ID recovery pooled over all gaps; ATE in m, unaligned from the "
                    "known start; times in ms/frame)\n";
  std::string line;
  for (const auto& c : cols) line += (line.empty() ? "" : " ") + pad(c.head, c.width);
  out += line + "\n" + std::string(line.size(), '-') + "\n";
  for (const auto& m : methods) {
    const std::string cells[] = {m.method,
                                 fmt(m.mota, "%.4f"),
                                 fmt(m.hota, "%.4f"),
                                 std::to_string(m.idsw),
                                 fmt(m.pooledIdRecovery(), "%.3f"),
                                 fmt(m.ate_rmse, "%.3f"),
                                 fmt(m.ate_mean, "%.3f"),
                                 fmt(m.timing.odometry_ms, "%.2f"),
                                 fmt(m.timing.association_ms, "%.2f"),
                                 fmt(m.timing.solve_ms, "%.2f"),
                                 fmt(m.timing.core_ms, "%.2f"),
                                 fmt(m.timing.sim_ms, "%.2f")};
    std::string row = cells[0] + std::string(cols[0].width - std::min(cols[0].width, cells[0].size()), ' ');
    for (std::size_t i = 1; i < std::size(cols); ++i) row += " " + pad(cells[i], cols[i].width);
    out += row + "\n";
  }
  return out;
}

}  // namespace slammot::eval
