#pragma once
// KITTI tracking label (17 columns) and result (18: + score) files, and seqmaps.
// Every parse error names the file, the line and the column; a malformed or truncated line is an
// error, never a silent partial read.

#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "eval/kitti/kitti_types.hpp"

namespace slammot::eval {

enum class KittiTrackingKind {
  kLabels,   ///< 17 columns (an 18th, if present, is read as a score).
  kResults,  ///< 17 or 18 columns; (frame, track_id) must be unique.
};

/// Parses a whole stream; `source` names it in error messages. Throws KittiParseError
/// "<source>:<line>:<column>: field <n> (<name>): ..." on the first bad field (column = character
/// column where the field starts), including a value outside the plausibility table
/// (plausibility.hpp; DontCare rows' 3D sentinels excepted) and, when `num_frames` > 0, a frame
/// beyond the sequence.
KittiTrackingSequence parseKittiTracking(std::istream& in, const std::string& source,
                                         KittiTrackingKind kind, int num_frames = 0);
KittiTrackingSequence readKittiTrackingFile(const std::filesystem::path& path,
                                            KittiTrackingKind kind, int num_frames = 0);

/// One line per row, the devkit's layout (%d %d %s %d %d %f x13 [%f]); score written when
/// `with_score`. Round-trips through parseKittiTracking to 1e-6.
std::string formatKittiTracking(const KittiTrackingSequence& rows, bool with_score);

/// How the 4th seqmap column reads: KITTI's `.training` seqmaps give the last frame index,
/// AB3DMOT's `.val` (and the reference synthetic one) the number of frames.
enum class SeqmapLayout { kLastFrameIndex, kFrameCount };

/// "<seq> empty <first> <n>" lines; returns entries with inclusive [first_frame, last_frame].
/// A sequence listed twice, a name that is not a plain file name (unsafeSequenceName) or a frame
/// beyond the plausibility bound throws KittiParseError naming the line.
std::vector<SeqmapEntry> parseSeqmap(std::istream& in, const std::string& source,
                                     SeqmapLayout layout);
std::vector<SeqmapEntry> readSeqmap(const std::filesystem::path& path, SeqmapLayout layout);
/// Why `name` cannot be a sequence (empty, '..', '/', '\\', a control character), or nothing:
/// the name becomes a file name under the inputs and under --out.
std::optional<std::string> unsafeSequenceName(const std::string& name);
/// Guesses the layout from ground truth: kFrameCount when for every sequence the largest labelled
/// frame equals the 4th column - 1, else kLastFrameIndex. `max_gt_frame[i]` belongs to line i.
SeqmapLayout guessSeqmapLayout(const std::vector<SeqmapEntry>& as_last_index,
                               const std::vector<int>& max_gt_frame);

}  // namespace slammot::eval
