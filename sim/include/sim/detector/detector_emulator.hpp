#pragma once
// Detector emulator (docs/simulation.md): turns what the ray caster saw of each ground-truth object
// into the detections a real 3D detector would give, with occlusion-driven and Markov misses,
// range- and occlusion-dependent AR(1) box errors, IoU-informed scores, clutter false positives and
// forced gaps.

#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

#include "sim/detector/detector_config.hpp"
#include "sim/detector/persistent_false_positives.hpp"
#include "slammot/core/detection.hpp"
#include "slammot/core/frame.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {

class DetectorEmulator {
 public:
  explicit DetectorEmulator(DetectorConfig config);

  /// Detections in the sensor frame for one frame. Uses gt.T_world_ego, gt.objects and
  /// gt.point_hit_id + frame.points (clutter for false positives, visible points for the
  /// occlusion bias). Stateful per object id; call once per frame, in order.
  std::vector<slammot::Detection> detect(const slammot::Frame& frame,
                                         const slammot::GroundTruthFrame& gt);

  /// GT object id each detection of the last call came from (-1 = false positive).
  const std::vector<int>& lastSourceIds() const { return last_source_ids_; }
  /// Phantom id of each detection of the last call (-1 = not a persistent false positive).
  const std::vector<int>& lastPhantomIds() const { return last_phantom_ids_; }
  const DetectorConfig& config() const { return config_; }

 private:
  /// Per-object random state: its own engine (seeded from config seed and id, so results do not
  /// depend on object order) and the standardised AR(1) latents of every error component.
  struct ObjectState {
    std::mt19937_64 rng;
    int last_frame = 0;
    double detect_latent = 0.0;                 // Gaussian copula of the point-driven draw
    double center_latent[3] = {0.0, 0.0, 0.0};  // along, across, z
    double size_latent[3] = {0.0, 0.0, 0.0};    // length, width, height
    double yaw_latent = 0.0;
    double score_latent = 0.0;
    bool random_miss_off = false;
    bool yaw_flipped = false;
  };

  ObjectState& stateFor(int object_id, int frame_index, const DetectorProfile& profile);
  bool inForcedGap(int object_id, int frame_index) const;

  DetectorConfig config_;
  std::unordered_map<int, ObjectState> states_;
  std::mt19937_64 fp_rng_;
  std::vector<int> last_source_ids_;
  PersistentFalsePositives phantoms_;  // own stream: enabling it leaves every other draw alone
  std::vector<int> last_phantom_ids_;
  std::mt19937_64 fp_pedestrian_rng_;  // per-class false positives (DetectorConfig::*_profile)
  std::mt19937_64 fp_cyclist_rng_;
};

}  // namespace slammot::sim
