#pragma once
// JSON and CSV builders for the metric results, key names as in docs/results-json.md (lowercase
// snake case: mota, motp, hota, deta, assa, idsw, frag, recall, precision, ...). For the driver.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/metrics/clear_mot.hpp"
#include "eval/metrics/hota.hpp"
#include "eval/metrics/id_recovery.hpp"
#include "eval/metrics/object_errors.hpp"
#include "eval/metrics/recall_sweep.hpp"
#include "eval/metrics/trajectory_error.hpp"

namespace slammot::eval {

nlohmann::json toJson(const ClearMotResult& r);
/// Means over alpha under hota/deta/assa/loca/detre/detpr/assre/asspr; per-alpha values under
/// "hota_per_alpha" etc. only when `per_alpha`.
nlohmann::json toJson(const HotaResult& r, bool per_alpha = false);
nlohmann::json toJson(const IdentityResult& r);
/// samota, amota, amotp, best_threshold, best_mota, best (a ClearMot object), points.
nlohmann::json toJson(const RecallSweepResult& r);

/// ate_rmse, ate_mean, ate_max, ate_aligned_rmse/mean/max, rpe_trans_rmse_m, rpe_rot_rmse_deg,
/// rpe_trans_mean_m, rpe_rot_mean_deg, rpe_trans_pct, rpe_rot_deg_per_100m, rpe_segments.
nlohmann::json toJson(const TrajectoryErrorResult& r);
/// results.json's "id_recovery" (docs/results-json.md): {"1": rate, ...} gap frames k -> rate.
nlohmann::json idRecoveryRates(const IdRecoveryResult& r);
/// Rates plus counts: {"rates": {...}, "gaps": {...}, "recovered": {...}, "total_rate": ...}.
nlohmann::json toJson(const IdRecoveryResult& r);
/// Summary RMSEs plus one entry per object (Table 4).
nlohmann::json toJson(const ObjectErrorSummary& r);

/// One CSV table from flat JSON objects: the header is the union of their scalar keys in first
/// appearance order; nested objects are flattened as "parent.child"; arrays are skipped.
std::string jsonRowsToCsv(const std::vector<nlohmann::json>& rows);

}  // namespace slammot::eval
