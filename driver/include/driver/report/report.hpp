#pragma once
// report.html of a run, a KITTI replay (`kitti`) or an evaluation (`eval`), and sweep_report.html
// of a sweep: made by scripts/report.py with matplotlib from the JSON and CSV files the command
// wrote. When Python or the script is unavailable or fails, a tables-only page with a warning is
// written instead, so every command that reports has a report.

#include <filesystem>
#include <string>

#include "driver/run/results_json.hpp"

namespace slammot::driver {

struct ReportOutcome {
  bool with_plots = false;  ///< The script ran and made the plots.
  std::string warning;      ///< Empty when all went well; else what the user should know.
};

/// $SLAMMOT_REPORT_SCRIPT, else <source>/scripts/report.py.
std::filesystem::path reportScriptPath();
/// $SLAMMOT_PYTHON, else /usr/bin/python3 (Debian's, where python3-matplotlib lives).
std::string reportPythonPath();

/// Writes <run_dir>/report.html (plots when possible); the script's messages go to
/// <run_dir>/report.log. Throws only when not even the fallback can be written.
ReportOutcome writeRunReport(const std::filesystem::path& run_dir, const RunResults& results);
/// Writes <sweep_dir>/sweep_report.html from sweep_curve.csv (plots when possible).
ReportOutcome writeSweepReport(const std::filesystem::path& sweep_dir,
                               const std::string& table_text);

/// Writes <dir>/report.html of a `slammot kitti` folder (results.json, <method>/eval_*.csv);
/// `table_text` is the terminal table, the fallback's content.
ReportOutcome writeKittiReport(const std::filesystem::path& dir, const std::string& table_text);
/// Writes <dir>/report.html of a `slammot eval --out` folder (eval.json).
ReportOutcome writeEvalReport(const std::filesystem::path& dir, const std::string& table_text);

/// The tables-only page (also what the fallback writes).
std::string fallbackRunReportHtml(const RunResults& results, const std::string& warning);

}  // namespace slammot::driver
