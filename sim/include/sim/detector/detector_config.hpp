#pragma once
// The detector emulator's configuration and its YAML edge (a scenario's `detector:` section).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/detector/detector_profile.hpp"
#include "slammot/core/object_class.hpp"

namespace YAML {
class Node;
}

namespace slammot::sim {

/// Forces `length_frames` consecutive missed frames from `start_frame` (GroundTruthFrame::index)
/// for one object, or for every object when object_id is -1, on top of natural misses; repeated
/// every `repeat_every_frames` frames when that is > 0 (stress studies: many gaps per run).
struct ForcedGap {
  int object_id = -1;  ///< -1 = every object
  int start_frame = 0;
  int length_frames = 0;
  int repeat_every_frames = 0;  ///< 0 = once; else gaps start at start_frame + j * repeat
};
/// True when `frame_index` falls in the gap for `object_id`.
bool inForcedGap(const ForcedGap& gap, int object_id, int frame_index);

struct DetectorConfig {
  DetectorProfile profile;
  /// Per-class detectors (issue 20): objects whose KITTI evaluation class is pedestrian / cyclist
  /// use these, with their own false positives of that class; unset, `profile` serves every
  /// class and draws car false positives only (the behaviour before classes, same bits).
  std::optional<DetectorProfile> pedestrian_profile;
  std::optional<DetectorProfile> cyclist_profile;
  std::vector<ForcedGap> forced_gaps;
  /// Stationary share of frames in which an otherwise detectable object is dropped (Markov on/off
  /// per object). 0.02: unoccluded KITTI cars < 40 m missed by PointRCNN in 2.1 % of frames.
  double random_miss_rate = 0.02;
  /// Mean length of one random-miss run (measured 3.7 frames on the same KITTI data, 18 runs).
  double random_miss_mean_run_frames = 3.5;
  /// Ground height in the sensor frame used to stand false positives on when the frame has no
  /// ground hits (HDL-64E mount height 1.73 m on KITTI).
  double ground_z_sensor_m = -1.73;
  /// Phantoms that persist on clutter (profile.persistent_fp); off so that existing scenarios keep
  /// their bits.
  bool persistent_fp_enabled = false;
  std::uint64_t seed = 0;

  /// The profile that detects objects of `cls`.
  const DetectorProfile& profileFor(ObjectClass cls) const;
};

/// Parses a scenario's `detector:` section, given as YAML text (a map). Keys:
///   profile: pvrcnn | pointrcnn | second, or a map {base: <name>, <profile field>: value, ...}
///   pedestrian_profile, cyclist_profile: a profile name (e.g. pointrcnn-pedestrian) or map, as
///     `profile`; shortcuts and overrides apply to `profile` only
///   seed, random_miss_rate, random_miss_mean_run_frames, ground_z_sensor_m,
///   fp_rate_per_frame, duplicate_rate (shortcuts into the profile),
///   overrides: {<profile field>: value, ...},
///   persistent_false_positives: {enabled: true, anchor_radius_m, anchor_min_points,
///                                car|pedestrian|cyclist: {<PersistentFpClass field>: value}},
///   forced_gaps: [{object_id: -1, start_frame: 50, length_frames: 5, repeat_every_frames: 0}, ...]
/// An empty text gives the defaults. Unknown key, bad value -> std::runtime_error naming `where`
/// and the key.
DetectorConfig detectorConfigFromYaml(const std::string& yaml_text, const std::string& where);
/// As detectorConfigFromYaml, on the block's node (undefined or null: the defaults).
DetectorConfig detectorConfigFromNode(const YAML::Node& block, const std::string& where);

/// Parses a profile file (scenarios/detectors/<name>.yaml): `name`, optional `base`,
/// `raw_score_kind` (sigmoid | linear) and any numeric field of DetectorProfile.
DetectorProfile detectorProfileFromYaml(const std::string& yaml_text, const std::string& where);

}  // namespace slammot::sim
