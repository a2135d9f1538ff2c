#pragma once
// The figures of one method in one run: exactly the results.json entry of docs/results-json.md,
// plus the gap counts behind the ID recovery rates (for the CSV and the pooled rate in the table).

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace slammot::driver {

struct ClassScores;

/// Mean wall time per frame of each stage (ms); sim_ms is the shared simulation + detector time.
struct TimingSummary {
  double odometry_ms = 0.0;
  double association_ms = 0.0;
  double solve_ms = 0.0;
  double core_ms = 0.0;
  double sim_ms = 0.0;
};

struct MethodScores {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::string method;
  double mota = kNaN;
  double motp = kNaN;
  double hota = kNaN;
  double deta = kNaN;
  double assa = kNaN;
  int idsw = 0;
  int frag = 0;
  /// The CLEAR MOT counts behind mota (scored GT boxes, matches, false and missed boxes): what
  /// pools runs as the KITTI devkit pools sequences (results.json `clear_counts`; 0 when read
  /// from a results.json written before them).
  long num_gt = 0, tp = 0, fp = 0, fn = 0;
  double recall = kNaN;
  double precision = kNaN;
  std::map<int, double> id_recovery;    ///< Gap length k (frames) -> recovered fraction.
  std::map<int, int> id_recovery_gaps;  ///< Gap length k -> number of gaps seen (not in JSON).
  double ate_rmse = kNaN;               ///< Unaligned from the known start (m).
  double ate_mean = kNaN;
  /// Mean ego NEES at the due keyframes (ego_covariance.hpp), their count and the 95 % band of
  /// a consistent estimator's mean (NaN / 0 without covariances).
  double ego_nees_mean = kNaN;
  int ego_nees_samples = 0;
  double ego_nees_band_low = kNaN;
  double ego_nees_band_high = kNaN;
  TimingSummary timing;
  /// The same figures per KITTI evaluation class (car, pedestrian, cyclist), each scored on the
  /// GT objects and tracks of that class only; empty in a class entry itself and in results
  /// written before classes were scored.
  std::vector<ClassScores> classes;

  /// Recovered fraction over every gap of any length (NaN without gaps); weights by gap count
  /// when counts are known, else the plain mean of the per-k rates.
  double pooledIdRecovery() const;
};

/// One class entry of MethodScores::classes (results.json `methods[].classes.<name>`).
struct ClassScores {
  std::string name;  ///< "car" | "pedestrian" | "cyclist"
  MethodScores scores;
};

}  // namespace slammot::driver
