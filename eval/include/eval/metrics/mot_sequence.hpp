#pragma once
// What every MOT metric reads: per frame the ground-truth objects and the tracker outputs, both in
// one common frame, with the similarity of every GT/track pair computed once.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "slammot/core/box3.hpp"

namespace slammot::eval {

struct MotGtObject {
  int id = -1;
  Box3 box;
  /// Neither missed nor counted when matched (KITTI: neighbour class, truncated/occluded;
  /// simulator: too few LiDAR points). A track matched to it is not a false positive.
  bool ignored = false;
};

struct MotTrackObject {
  int id = -1;
  Box3 box;
  double score = 0.0;
  /// Dropped when it matches no GT (KITTI: inside a DontCare region, neighbour class, 2D box
  /// too small); counts normally when matched.
  bool ignorable = false;
};

struct MotFrame {
  std::vector<MotGtObject> gt;
  std::vector<MotTrackObject> tracks;
  Eigen::MatrixXd similarity;  ///< gt.size() x tracks.size(), in [0, 1], higher = closer.
};

struct MotSequence {
  std::string name;
  std::vector<MotFrame> frames;
};

enum class SimilarityKind {
  kIou3d,           ///< 3D IoU of the yawed boxes.
  kIouBev,          ///< Bird's-eye-view IoU.
  kCenterDistance,  ///< max(0, 1 - d / max_center_distance_m), d = centre distance.
};

struct SimilarityConfig {
  SimilarityKind kind = SimilarityKind::kIou3d;
  double max_center_distance_m = 2.0;  ///< Only for kCenterDistance: similarity 0 at this range.
};

double similarity(const Box3& gt, const Box3& track, const SimilarityConfig& config);
/// Fills `frame.similarity` of every frame.
void computeSimilarities(MotSequence& sequence, const SimilarityConfig& config);
/// Throws std::invalid_argument naming sequence/frame when a similarity matrix is missing or the
/// wrong size, or when an id repeats within a frame.
void validateSequence(const MotSequence& sequence);

/// TrackEval-style removal of everything ignored: tracks matched (Hungarian on similarity with
/// similarity >= `match_threshold`) to an ignored GT are removed, unmatched ignorable tracks are
/// removed, ignored GT are removed. Afterwards no flag is set.
MotSequence removeIgnored(const MotSequence& sequence, double match_threshold);

/// Keeps only the tracks for which `keep[frame][index]` is true (similarity columns follow).
MotSequence selectTracks(const MotSequence& sequence, const std::vector<std::vector<char>>& keep);

}  // namespace slammot::eval
