#include "driver/run/results_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slammot::driver {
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

/// Rows per method and class, for the classes the run had ground truth of (MOTA finite); empty
/// when no method carries class figures.
std::string classRows(const std::vector<MethodScores>& methods) {
  std::string rows;
  for (const auto& m : methods)
    for (const auto& c : m.classes) {
      if (!std::isfinite(c.scores.mota)) continue;
      const MethodScores& s = c.scores;
      std::string row =
          m.method + std::string(10 - std::min<std::size_t>(10, m.method.size()), ' ');
      row += " " + pad(c.name, 10) + " " + pad(fmt(s.mota, "%.4f"), 7) + " " +
             pad(fmt(s.hota, "%.4f"), 7) + " " + pad(std::to_string(s.idsw), 5) + " " +
             pad(fmt(s.pooledIdRecovery(), "%.3f"), 7) + " " + pad(fmt(s.recall, "%.3f"), 7) + " " +
             pad(fmt(s.precision, "%.3f"), 7);
      rows += row + "\n";
    }
  if (rows.empty()) return rows;
  const std::string head = std::string("method    ") + " " + pad("class", 10) + " " +
                           pad("MOTA", 7) + " " + pad("HOTA", 7) + " " + pad("IDSW", 5) + " " +
                           pad("IDrec", 7) + " " + pad("recall", 7) + " " + pad("prec", 7);
  return "per class (KITTI evaluation classes: van, truck and bus count as car)\n" + head + "\n" +
         std::string(head.size(), '-') + "\n" + rows;
}

}  // namespace

std::string formatResultsTable(const std::string& scenario, int frames,
                               const std::vector<MethodScores>& methods) {
  struct Col {
    const char* head;
    std::size_t width;
  };
  static const Col cols[] = {{"method", 10}, {"MOTA", 7},  {"HOTA", 7},    {"IDSW", 5},
                             {"IDrec", 7},   {"ATE", 7},   {"ATEmean", 8}, {"odom", 7},
                             {"assoc", 7},   {"solve", 7}, {"core", 7},    {"sim", 7}};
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
    std::string row =
        cells[0] + std::string(cols[0].width - std::min(cols[0].width, cells[0].size()), ' ');
    for (std::size_t i = 1; i < std::size(cols); ++i) row += " " + pad(cells[i], cols[i].width);
    out += row + "\n";
  }
  return out + classRows(methods);
}

}  // namespace slammot::driver
