#pragma once
// What one `slammot run` records: the shared input stream (ground truth, detections, sim timings)
// and, per method, the estimated ego trajectory, the tracks of every frame and the stage timings.
// Point clouds are not kept: every method consumes a frame in lockstep, so memory stays flat.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "slammot/core/detection.hpp"
#include "slammot/core/ground_truth.hpp"
#include "slammot/core/trajectory.hpp"
#include "slammot/odometry/odometry_result.hpp"

namespace slammot::driver {

/// Wall time of each core stage for one frame of one method (milliseconds).
struct StageTimings {
  double odometry_ms = 0.0;     ///< Scan registration (with dynamic-point removal).
  double association_ms = 0.0;  ///< Prediction + data association.
  double solve_ms = 0.0;        ///< Factor-graph solve (tracker window or joint graph).
  double core_ms = 0.0;         ///< Everything the method did for the frame.
};

/// Per-method record over the whole stream (one entry per frame, same order as the stream).
struct MethodRecord {
  std::string method;
  Trajectory estimate;                           ///< Ego pose in the method's world frame.
  std::vector<std::vector<TrackOutput>> tracks;  ///< Tracks output at each frame.
  std::vector<StageTimings> timings;
  /// (frame position in the stream, solver covariance of the ego pose there), due keyframes only.
  std::vector<std::pair<std::size_t, Matrix6d>> ego_covariances;
};

/// Input side of the run, shared by every method.
struct StreamRecord {
  std::string scenario;
  std::uint64_t seed = 0;
  std::vector<GroundTruthFrame> gt;                    ///< point_hit_id dropped after detection.
  std::vector<std::vector<Detection>> detections;      ///< Sensor frame, as the methods saw them.
  std::vector<std::vector<int>> detection_source_ids;  ///< Per frame; may be empty (unknown).
  std::vector<double> sim_ms;                          ///< Simulation + detector time per frame.
};

struct RunRecord {
  StreamRecord stream;
  std::vector<MethodRecord> methods;
  /// Frames actually processed (the stream may end early, e.g. when the ego arrives).
  std::size_t frameCount() const { return stream.gt.size(); }
};

}  // namespace slammot::driver
