#include "eval/metrics/mot_sequence.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>

#include "eval/metrics/hungarian.hpp"
#include "slammot/core/iou.hpp"

namespace slammot::eval {

double similarity(const Box3& gt, const Box3& track, const SimilarityConfig& config) {
  switch (config.kind) {
    case SimilarityKind::kIou3d: return iou3d(gt, track);
    case SimilarityKind::kIouBev: return iouBev(gt, track);
    case SimilarityKind::kCenterDistance: {
      const double d = (gt.center_m - track.center_m).norm();
      return std::max(0.0, 1.0 - d / config.max_center_distance_m);
    }
  }
  return 0.0;
}

void computeSimilarities(MotSequence& sequence, const SimilarityConfig& config) {
  for (MotFrame& frame : sequence.frames) {
    frame.similarity.resize(static_cast<Eigen::Index>(frame.gt.size()),
                            static_cast<Eigen::Index>(frame.tracks.size()));
    for (std::size_t g = 0; g < frame.gt.size(); ++g)
      for (std::size_t t = 0; t < frame.tracks.size(); ++t)
        frame.similarity(static_cast<Eigen::Index>(g), static_cast<Eigen::Index>(t)) =
            similarity(frame.gt[g].box, frame.tracks[t].box, config);
  }
}

void validateSequence(const MotSequence& sequence) {
  for (std::size_t f = 0; f < sequence.frames.size(); ++f) {
    const MotFrame& frame = sequence.frames[f];
    const std::string where = "sequence '" + sequence.name + "' frame " + std::to_string(f);
    if (frame.similarity.rows() != static_cast<Eigen::Index>(frame.gt.size()) ||
        frame.similarity.cols() != static_cast<Eigen::Index>(frame.tracks.size()))
      throw std::invalid_argument(where + ": similarity matrix missing or of the wrong size");
    std::set<int> gt_ids, track_ids;
    for (const auto& g : frame.gt)
      if (!gt_ids.insert(g.id).second)
        throw std::invalid_argument(where + ": ground-truth id " + std::to_string(g.id) +
                                    " appears twice");
    for (const auto& t : frame.tracks)
      if (!track_ids.insert(t.id).second)
        throw std::invalid_argument(where + ": track id " + std::to_string(t.id) +
                                    " appears twice");
  }
}

MotSequence removeIgnored(const MotSequence& sequence, double match_threshold) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  MotSequence out;
  out.name = sequence.name;
  out.frames.reserve(sequence.frames.size());
  for (const MotFrame& frame : sequence.frames) {
    const auto n_gt = static_cast<int>(frame.gt.size());
    const auto n_tr = static_cast<int>(frame.tracks.size());
    std::vector<char> drop_track(n_tr, 0);
    std::vector<char> matched_track(n_tr, 0);
    if (n_gt > 0 && n_tr > 0) {
      Eigen::MatrixXd score = frame.similarity;
      for (Eigen::Index i = 0; i < score.size(); ++i)
        if (score.data()[i] < match_threshold - kEps) score.data()[i] = 0.0;
      const std::vector<int> col = solveAssignment(-score);
      for (int g = 0; g < n_gt; ++g) {
        if (col[g] < 0 || score(g, col[g]) <= kEps) continue;
        matched_track[col[g]] = 1;
        if (frame.gt[g].ignored) drop_track[col[g]] = 1;
      }
    }
    for (int t = 0; t < n_tr; ++t)
      if (!matched_track[t] && frame.tracks[t].ignorable) drop_track[t] = 1;

    MotFrame kept;
    std::vector<Eigen::Index> rows, cols;
    for (int g = 0; g < n_gt; ++g)
      if (!frame.gt[g].ignored) {
        rows.push_back(g);
        kept.gt.push_back(frame.gt[g]);
      }
    for (int t = 0; t < n_tr; ++t)
      if (!drop_track[t]) {
        cols.push_back(t);
        kept.tracks.push_back(frame.tracks[t]);
        kept.tracks.back().ignorable = false;
      }
    kept.similarity.resize(static_cast<Eigen::Index>(rows.size()),
                           static_cast<Eigen::Index>(cols.size()));
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t c = 0; c < cols.size(); ++c)
        kept.similarity(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
            frame.similarity(rows[r], cols[c]);
    out.frames.push_back(std::move(kept));
  }
  return out;
}

MotSequence selectTracks(const MotSequence& sequence, const std::vector<std::vector<char>>& keep) {
  if (keep.size() != sequence.frames.size())
    throw std::invalid_argument("selectTracks: mask size differs from the frame count");
  MotSequence out;
  out.name = sequence.name;
  out.frames.reserve(sequence.frames.size());
  for (std::size_t f = 0; f < sequence.frames.size(); ++f) {
    const MotFrame& frame = sequence.frames[f];
    MotFrame kept;
    kept.gt = frame.gt;
    std::vector<Eigen::Index> cols;
    for (std::size_t t = 0; t < frame.tracks.size(); ++t)
      if (keep[f][t]) {
        cols.push_back(static_cast<Eigen::Index>(t));
        kept.tracks.push_back(frame.tracks[t]);
      }
    kept.similarity.resize(frame.similarity.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t c = 0; c < cols.size(); ++c)
      kept.similarity.col(static_cast<Eigen::Index>(c)) = frame.similarity.col(cols[c]);
    out.frames.push_back(std::move(kept));
  }
  return out;
}

}  // namespace slammot::eval
