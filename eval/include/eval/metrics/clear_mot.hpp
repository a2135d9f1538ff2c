#pragma once
// CLEAR MOT (Bernardin & Stiefelhagen 2008) with MT/PT/ML (Li et al. 2009), in the two ways the
// reference evaluators count it:
//  - kKittiDevkit: the KITTI tracking devkit as AB3DMOT ships it (evaluate_kitti3dmot): plain
//    per-frame Hungarian on 1 - similarity, ignored GT / ignorable tracks resolved after matching,
//    IDSW/FRAG from each GT trajectory; TP (and so recall, precision, MOTP) include matches with
//    ignored GT, exactly as that devkit prints them.
//  - kTrackEval: TrackEval's CLEAR (as MOTChallenge): ignored objects removed first, then per-frame
//    Hungarian that keeps the previous frame's match when it is still above the threshold.

#include <vector>

#include "eval/metrics/mot_sequence.hpp"

namespace slammot::eval {

enum class ClearMotProtocol { kKittiDevkit, kTrackEval };

struct ClearMotConfig {
  ClearMotProtocol protocol = ClearMotProtocol::kTrackEval;
  double threshold = 0.5;               ///< Minimum similarity of a match (3D IoU 0.25/0.5/0.7).
  double ignore_match_threshold = 0.5;  ///< kTrackEval: matching used to drop ignored objects.
};

/// One matched pair of a frame, by ids.
struct FrameMatch {
  int gt_id = -1;
  int track_id = -1;
  double similarity = 0.0;
};
using SequenceMatches = std::vector<std::vector<FrameMatch>>;  ///< Per frame.

struct ClearMotResult {
  // Additive counts (sum over sequences, then finalize()).
  long tp = 0;          ///< Matches (kKittiDevkit: including those with ignored GT).
  long tp_ignored = 0;  ///< Matches with an ignored GT (kKittiDevkit only).
  long fn = 0;
  long fn_ignored = 0;  ///< Unmatched ignored GT (kKittiDevkit only).
  long fp = 0;
  long idsw = 0;
  long frag = 0;
  long mt = 0, pt = 0, ml = 0;  ///< Counts of non-ignored GT trajectories.
  long num_gt = 0;              ///< Non-ignored GT boxes (the MOTA denominator).
  long num_frames = 0;
  double similarity_sum = 0.0;  ///< Over the `tp` matches (MOTP numerator).
  // Derived by finalize(); denominators clamped to >= 1 as TrackEval does.
  double mota = 0.0, moda = 0.0, motp = 0.0;
  double recall = 0.0, precision = 0.0, f1 = 0.0;
  double mt_ratio = 0.0, pt_ratio = 0.0, ml_ratio = 0.0;

  void finalize();
};

/// CLEAR MOT of one sequence (similarities must be computed). `matches`, when given, receives the
/// pairs the protocol matched per frame.
ClearMotResult evaluateClearMot(const MotSequence& sequence, const ClearMotConfig& config,
                                SequenceMatches* matches = nullptr);
/// Sums the counts of per-sequence results and finalizes.
ClearMotResult combineClearMot(const std::vector<ClearMotResult>& parts);

}  // namespace slammot::eval
