#pragma once
// The run folder's CSV tables (one per table; header row, comma separated, '.' decimals):
//   metrics.csv      method, mota, motp, hota, deta, assa, idsw, frag, recall, precision,
//                    ate_rmse, ate_mean, id_recovery, odometry_ms, association_ms, solve_ms,
//                    core_ms, sim_ms
//   id_recovery.csv  method, gap_frames, gaps, recovered
//   ego_error.csv    method, frame, stamp_s, gt_x, gt_y, gt_z, gt_yaw, est_x, est_y, est_z,
//                    est_yaw, trans_err_m, yaw_err_rad              (estimate aligned at the start)
//   tracks.csv       method, frame, stamp_s, track_id, class, x, y, z, length, width, height, yaw,
//                    speed_mps, confidence, updated                 (GT world frame)
//   gt_objects.csv   frame, stamp_s, gt_id, class, x, y, z, length, width, height, yaw, points,
//                    visible_fraction, detected, ignored
//   id_timeline.csv  method, frame, gt_id, track_id, detected       (track_id -1: not followed)
//   timing.csv       method, frame, odometry_ms, association_ms, solve_ms, core_ms, sim_ms
//   object_errors.csv method, gt_id, track_id, gt_frames, tracked_frames, longitudinal_rmse_m,
//                    lateral_rmse_m, yaw_rmse_rad                   (paper Table 4)
//   object_error_frames.csv method, frame, stamp_s, gt_id, track_id, longitudinal_err_m,
//                    lateral_err_m, yaw_err_rad    (each frame matched to the majority track)

#include <map>
#include <string>

#include "driver/run/method_evaluation.hpp"
#include "driver/run/run_record.hpp"

namespace slammot::driver {

/// File name -> CSV text, for every table above.
std::map<std::string, std::string> runTables(const RunRecord& run, const RunEvaluation& eval);

/// Quotes a CSV field when it holds a comma, quote or newline.
std::string csvField(const std::string& s);

}  // namespace slammot::driver
