#pragma once
// One method of docs/method.md ("The methods compared") as the run loop drives it: frame in, ego
// pose + tracks + timings out. Each method is the SLAMMOT pipeline (slammot::SlamMot) with its own
// odometry, unless the ego poses are given by a shared stage (ground truth: tracking-only
// evaluation), computed once per frame for every method.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "driver/run/core_settings.hpp"
#include "driver/run/run_record.hpp"
#include "slammot/core/frame.hpp"
#include "slammot/core/trajectory.hpp"

namespace slammot::driver {

/// Ego pose of one frame from the shared pose stage.
struct SharedPose {
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();
  bool valid = false;  ///< False when no shared stage ran (no runner needs one).
};

struct MethodStep {
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();
  std::vector<TrackOutput> tracks;       ///< Track boxes in the method's world frame.
  std::vector<TrackOutput> unreported;   ///< SlamMotFrameResult::unreported.
  std::vector<TrackRevision> revisions;  ///< SlamMotFrameResult::revisions.
  StageTimings timings;
  std::optional<Matrix6d> ego_covariance;  ///< SlamMotFrameResult::ego_covariance.
};

class MethodRunner {
 public:
  virtual ~MethodRunner() = default;
  virtual const std::string& name() const = 0;
  /// True when the runner tracks on the shared stage's poses instead of registering scans.
  virtual bool usesSharedPose() const = 0;
  virtual MethodStep step(const Frame& frame, const SharedPose& poses) = 0;
  /// tracker.output_lag_frames: the run loop delays the method's tracks by it (FixedLagOutput).
  virtual int outputLagFrames() const { return 0; }
  /// The static map the method's odometry built, in its world frame (empty: none).
  virtual std::vector<Eigen::Vector3f> staticMap() const { return {}; }
};

/// Produces the shared ego pose per frame (e.g. ground truth).
class PoseStage {
 public:
  virtual ~PoseStage() = default;
  /// `gt` is there for stages that replay ground truth; a real pose source must not read it.
  virtual SharedPose step(const Frame& frame, const GroundTruthFrame& gt) = 0;
};

/// The SLAMMOT pipeline of one method (conf, conf-pred, fg3dmot: joint graph; ab3dmot,
/// separate: tracking on the odometry poses) with its resolved config (resolved_run.hpp). With
/// `poses_given` it uses the shared stage's poses instead of registering scans. `stream` names
/// the input in the detection-flood warning (flood_watch.hpp).
std::unique_ptr<MethodRunner> makeMethodRunner(
    const MethodSetup& setup, bool poses_given,
    std::string stream = "the simulated detection stream");
/// The method's defaults (synthetic streams, tests). Throws std::invalid_argument on an unknown
/// method name.
std::unique_ptr<MethodRunner> makeMethodRunner(const std::string& method, bool poses_given);

/// Replays the ground-truth ego pose (tracking-only evaluation, synthetic streams without points).
std::unique_ptr<PoseStage> makeGroundTruthPoseStage();

}  // namespace slammot::driver
