#pragma once
// What the optional offline full-batch smoothing pass (docs/method.md) needs: every keyframe with
// its odometry factor, every frame's anchor (keyframe + T_kf_ego) and its detections in that
// keyframe, and every object state with the detection it was finally tied to. smooth() rebuilds the
// whole graph of Eq. 13 (associations held) and solves it once.

#include <map>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/detection.hpp"
#include "slammot/core/trajectory.hpp"
#include "slammot/joint/ego_keyframe_window.hpp"
#include "slammot/joint/joint_config.hpp"
#include "slammot/tracking/track.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

class BatchHistory {
 public:
  void recordFrame(int frame_index, double stamp_s, int keyframe_serial,
                   const Eigen::Isometry3d& T_kf_ego, const std::vector<Detection>& detections_kf);
  /// Keyframes that left the online window (final online values).
  void recordKeyframes(const std::vector<EgoKeyframe>& keyframes);
  /// Latest values of the window's object states (overwrites earlier ones of the same frame).
  void recordTracks(const std::vector<Track>& tracks);

  /// Solves the full graph from the online values; `live` are the keyframes still in the window.
  /// Returns one pose per recorded frame (the online poses where the solve is rejected).
  Trajectory smooth(const TrackerConfig& tracker, const JointConfig& joint,
                    const std::deque<EgoKeyframe>& live) const;

 private:
  struct FrameRecord {
    int frame_index;
    double stamp_s;
    int keyframe_serial;
    Eigen::Isometry3d T_kf_ego;
    std::vector<Detection> detections_kf;
  };
  struct TrackRecord {
    Track track;                      ///< Identity, class, size (nodes unused).
    std::map<int, ObjectNode> nodes;  ///< By frame index.
  };
  std::vector<FrameRecord> frames_;
  std::map<int, std::size_t> frame_slot_;  ///< frame index -> frames_ position.
  std::vector<EgoKeyframe> keyframes_;
  std::map<int, TrackRecord> tracks_;  ///< By track id.
};

}  // namespace slammot
