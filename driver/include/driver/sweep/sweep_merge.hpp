#pragma once
// `slammot sweep --merge DIR`: collects DIR/job-*/{job.json,results.json} into one table per run
// and method (sweep_runs.csv) and the curves of ID recovery and IDSW against the curve axis per
// method, averaged over seeds (sweep_curve.csv), plus the terminal table.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "driver/run/method_scores.hpp"

namespace slammot::driver {

struct SweepRow {
  std::string job;
  std::uint64_t seed = 0;
  std::map<std::string, std::string> params;
  MethodScores scores;
};

struct SweepMerge {
  std::vector<std::string> axes;  ///< Axis names, study order.
  std::string curve_axis;         ///< May be empty (then the curve is per axis combination).
  std::vector<SweepRow> rows;
  std::vector<std::string> missing;  ///< Jobs without a readable results.json (failed, not run).
  /// One line per job in `missing`, saying why ("job-0003: failed or interrupted (...)").
  std::vector<std::string> missing_why;
};

/// Reads the sweep folder. Throws when DIR has no job-* folder at all or a file is malformed.
/// A job is missing when its folder has no results.json, a results.json whose "status" is not
/// "complete", or (listed in DIR/jobs.txt) no folder at all.
SweepMerge mergeSweep(const std::filesystem::path& dir);

/// One row per (job, method): job, seed, axes..., method, mota, hota, idsw, frag, id_recovery
/// (pooled), id_recovery_at_k (at the job's forced gap k), ate_rmse, core_ms.
std::string sweepRunsCsv(const SweepMerge& merge);
/// One row per (axis values except seed, method): axes..., method, runs, idsw_mean, idsw_std,
/// id_recovery_at_k_mean, id_recovery_mean, mota_mean, hota_mean.
std::string sweepCurveCsv(const SweepMerge& merge);
std::string formatSweepTable(const SweepMerge& merge);

}  // namespace slammot::driver
