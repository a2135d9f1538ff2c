#include "driver/report/report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "driver/sweep/process_pool.hpp"
#include "eval/run_paths.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string cell(double v, const char* spec) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), spec, v);
  return buf;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `python script args...`, output to `log`; returns the exit status or a reason it could
/// not run.
int runScript(const std::vector<std::string>& args, const fs::path& log, std::string& why) {
  const std::string python = reportPythonPath();
  const fs::path script = reportScriptPath();
  if (access(python.c_str(), X_OK) != 0) {
    why = python + " not found";
    return -1;
  }
  if (!fs::exists(script)) {
    why = script.string() + " not found";
    return -1;
  }
  std::vector<std::string> argv{python, script.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const int rc = runProcessPool({ProcessSpec{argv, log}}, 1).front();
  if (rc != 0) why = "report.py failed (exit " + std::to_string(rc) + "), see " + log.string();
  return rc;
}

/// The script's own warnings (e.g. matplotlib missing), passed on to the user.
std::string scriptWarnings(const fs::path& log) {
  std::string out, line;
  std::stringstream ss(readText(log));
  while (std::getline(ss, line))
    if (line.find("warning:") != std::string::npos) out += (out.empty() ? "" : "; ") + line;
  return out;
}

/// The tables-only page of a command whose script did not run: its terminal table as text.
std::string tablePage(const std::string& title, const std::string& why, const std::string& table,
                      const std::string& data_file) {
  return "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" + title +
         "</title></head><body><h1>" + title + "</h1><p>Plots omitted: " + escape(why) +
         "</p><pre>" + escape(table) + "</pre><p><a href='" + data_file + "'>" + data_file +
         "</a></p></body></html>\n";
}

/// One mechanism for every report: the script as a child process; when it cannot run or fails,
/// `fallback(reason)` is written to `html` and the reason returned as the warning (the command's
/// results are already on disk and the command still succeeds).
template <typename Fallback>
ReportOutcome writeReport(const std::vector<std::string>& args, const fs::path& log,
                          const fs::path& html, const Fallback& fallback) {
  ReportOutcome out;
  std::string why;
  if (runScript(args, log, why) == 0) {
    out.warning = scriptWarnings(log);
    out.with_plots = out.warning.empty();
    return out;
  }
  out.warning = why;
  eval::writeFileAtomic(html, fallback(why));
  return out;
}

}  // namespace

fs::path reportScriptPath() {
  if (const char* env = std::getenv("SLAMMOT_REPORT_SCRIPT")) return env;
  return fs::path(SLAMMOT_SOURCE_DIR) / "scripts" / "report.py";
}

std::string reportPythonPath() {
  if (const char* env = std::getenv("SLAMMOT_PYTHON")) return env;
  return "/usr/bin/python3";
}

std::string fallbackRunReportHtml(const RunResults& results, const std::string& warning) {
  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>slammot run report"
      "</title><style>body{font-family:sans-serif;margin:24px}table{border-collapse:"
      "collapse}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
      ".warn{background:#fff3cd;border:1px solid #e0b000;padding:8px}</style></head>"
      "<body>\n<h1>slammot run: " +
      escape(results.scenario) + "</h1>\n<p>seed " + std::to_string(results.seed) + "</p>\n";
  if (!warning.empty()) h += "<div class='warn'>Plots omitted: " + escape(warning) + "</div>\n";
  h += "<table><tr><th>method</th><th>MOTA</th><th>MOTP</th><th>HOTA</th><th>DetA</th>"
       "<th>AssA</th><th>IDSW</th><th>FRAG</th><th>recall</th><th>precision</th><th>ID recovery"
       "</th><th>ATE RMSE [m]</th><th>ATE mean [m]</th><th>ego NEES (95 % band)</th><th>core "
       "ms</th><th>sim ms</th></tr>\n";
  for (const auto& m : results.methods) {
    h += "<tr><td>" + escape(m.method) + "</td><td>" + cell(m.mota, "%.4f") + "</td><td>" +
         cell(m.motp, "%.4f") + "</td><td>" + cell(m.hota, "%.4f") + "</td><td>" +
         cell(m.deta, "%.4f") + "</td><td>" + cell(m.assa, "%.4f") + "</td><td>" +
         std::to_string(m.idsw) + "</td><td>" + std::to_string(m.frag) + "</td><td>" +
         cell(m.recall, "%.4f") + "</td><td>" + cell(m.precision, "%.4f") + "</td><td>" +
         cell(m.pooledIdRecovery(), "%.3f") + "</td><td>" + cell(m.ate_rmse, "%.3f") + "</td><td>" +
         cell(m.ate_mean, "%.3f") + "</td><td>" + cell(m.ego_nees_mean, "%.2f") + " (" +
         cell(m.ego_nees_band_low, "%.2f") + "-" + cell(m.ego_nees_band_high, "%.2f") + ", n " +
         std::to_string(m.ego_nees_samples) + ")</td><td>" + cell(m.timing.core_ms, "%.2f") +
         "</td><td>" + cell(m.timing.sim_ms, "%.2f") + "</td></tr>\n";
  }
  h += "</table>\n<p><a href='results.json'>results.json</a> and the CSV tables in this folder."
       "</p>\n</body></html>\n";
  return h;
}

ReportOutcome writeRunReport(const fs::path& run_dir, const RunResults& results) {
  return writeReport({run_dir.string()}, run_dir / "report.log", run_dir / "report.html",
                     [&](const std::string& why) { return fallbackRunReportHtml(results, why); });
}

ReportOutcome writeKittiReport(const fs::path& dir, const std::string& table_text) {
  return writeReport({"--kitti", dir.string()}, dir / "report.log", dir / "report.html",
                     [&](const std::string& why) {
                       return tablePage("slammot kitti", why, table_text, "results.json");
                     });
}

ReportOutcome writeEvalReport(const fs::path& dir, const std::string& table_text) {
  return writeReport({"--eval", dir.string()}, dir / "report.log", dir / "report.html",
                     [&](const std::string& why) {
                       return tablePage("slammot eval", why, table_text, "eval.json");
                     });
}

ReportOutcome writeSweepReport(const fs::path& sweep_dir, const std::string& table_text) {
  return writeReport({"--sweep", sweep_dir.string()}, sweep_dir / "sweep_report.log",
                     sweep_dir / "sweep_report.html", [&](const std::string& why) {
                       return tablePage("slammot sweep", why, table_text, "sweep_curve.csv");
                     });
}

}  // namespace slammot::driver
