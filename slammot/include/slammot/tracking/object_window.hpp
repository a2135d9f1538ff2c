#pragma once
// The object half of the factor graph over a fixed-lag window (Sec. III-E, Eq. 10-13): per track,
// object states of the last W frames, CTRV motion factors (Eq. 11) and constant-velocity factors
// (Eq. 12) between consecutive states, and a perception factor (Eq. 10, max-mixture of Eq. 2-7)
// per frame. The oldest state of each track is held constant, so the per-frame cost is flat in
// sequence length. The window adds its blocks into a Problem owned by the caller, so the joint
// graph can add ego keyframe poses and odometry factors to the same problem.

#include <deque>
#include <functional>
#include <vector>

#include <ceres/problem.h>

#include "slammot/core/detection.hpp"
#include "slammot/factors/max_mixture_perception_factor.hpp"
#include "slammot/tracking/track.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

/// A frame in the window: its detections, expressed in the frame of an ego pose block.
struct WindowFrame {
  int frame_index = 0;
  double stamp_s = 0.0;
  double* ego_block = nullptr;        ///< double[7] T_world_ego (ego_pose_block.hpp); not owned.
  std::vector<Detection> detections;  ///< In the ego block's frame.
};

/// Joint graph only: tracks slower than `below_speed_mps`, or with fewer than `min_track_hits`
/// associated detections, see the ego through constant copies of the ego blocks (`held_block`
/// maps an ego block to its copy, already in the problem), so they are tracked on the ego
/// estimate but do not move it (a parked car's box centre shifts with the viewpoint and would
/// pull the ego like a biased landmark; a young track's motion is not yet known, and chains of
/// false detections are young).
struct EgoDecoupling {
  double below_speed_mps = 0.0;
  int min_track_hits = 0;
  std::function<double*(const double* ego_block)> held_block;
};

class ObjectWindow {
 public:
  explicit ObjectWindow(const TrackerConfig& config);

  /// Opens a frame. `ego_block` must stay valid while the frame is in the window (rebind with
  /// rebindEgoBlock). Predicts every track to stamp_s (CTRV mean; Eq. 1 for c_pre) and slides
  /// the window.
  void beginFrame(int frame_index, double stamp_s, std::vector<Detection> detections_ego,
                  double* ego_block);
  void rebindEgoBlock(int frame_index, double* ego_block);

  /// Adds object blocks and factors of every track in the graph (velocity initialised) to
  /// `problem`. The ego blocks of the window's frames must already be in it (constant for
  /// tracking-only). The current frame's perception factor of a track is a max-mixture over the
  /// frame's detections of its class (minus those taken from it by resolveAssociations, and with
  /// gate_with_prediction_covariance only those inside the Eq. 7' gate, no null component); earlier
  /// frames keep their associated detection as the single component. Keeps raw pointers to the
  /// current factors: call resolveAssociations before `problem` is destroyed.
  void addToProblem(ceres::Problem& problem, const EgoDecoupling* decoupling = nullptr);

  /// After a solve: each current factor's selection at the solution. A detection claimed by
  /// several tracks goes to the lowest gated cost (Eq. 7' at the prediction when
  /// gate_with_prediction_covariance, else Eq. 7 at the solution; ties: lower track id); the
  /// others lose it for the next round. Returns true when something was taken away (solve again).
  bool resolveAssociations();

  /// Per track (same order as tracks()), the detection of the current frame it holds, or -1.
  const std::vector<int>& currentAssociations() const { return associations_; }
  /// Per track, Eq. 7's c_pre ||.||^2 of its association (0 when none).
  const std::vector<double>& currentGatedCosts() const { return gated_costs_; }

  std::vector<Track>& tracks() { return tracks_; }
  const std::vector<Track>& tracks() const { return tracks_; }
  const WindowFrame& currentFrame() const { return frames_.back(); }
  const std::deque<WindowFrame>& frames() const { return frames_; }
  bool empty() const { return frames_.empty(); }
  const TrackerConfig& config() const { return config_; }
  /// Residual blocks added by the last addToProblem (for tests and timing).
  int lastResidualBlockCount() const { return last_residual_blocks_; }

 private:
  const WindowFrame* frameByIndex(int frame_index) const;
  /// Eq. 7' costs of the current frame; pairs beyond predictionGateScale's reach stay infinite.
  void computePredictionGateCosts();
  /// One track's factors (addToProblem); returns the residual blocks added.
  int addTrackToProblem(ceres::Problem& problem, std::size_t ti, const EgoDecoupling* decoupling);
  std::vector<PerceptionComponent> componentsFor(const Track& track, const WindowFrame& frame,
                                                 const std::vector<char>* excluded,
                                                 const std::vector<double>* gate_costs) const;

  TrackerConfig config_;
  std::deque<WindowFrame> frames_;
  std::vector<Track> tracks_;
  std::vector<MaxMixturePerceptionFactor*> current_factors_;  ///< Owned by the caller's Problem.
  std::vector<std::vector<char>> excluded_;  ///< Per track, detections taken away this frame.
  /// Per track and detection, Eq. 7' cost at the prediction (gate_with_prediction_covariance).
  std::vector<std::vector<double>> prediction_gate_costs_;
  std::vector<int> associations_;
  std::vector<double> gated_costs_;
  int last_residual_blocks_ = 0;
};

/// Detection j's component for `track` (yaw flipped by pi if it opposes the track's heading).
PerceptionComponent perceptionComponentFor(const TrackerConfig& config, const Track& track,
                                           const Detection& detection_ego, int detection_index,
                                           const double* ego_block);

}  // namespace slammot
