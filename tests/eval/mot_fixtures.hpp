#pragma once
// Hand-made MOT sequences for the metric tests: unit boxes on a line, similarity = 3D IoU.

#include <vector>

#include "eval/metrics/mot_sequence.hpp"

namespace slammot::eval::test {

inline Box3 boxAt(double x, double y = 0.0) {
  Box3 b;
  b.center_m = {x, y, 0.0};
  b.length_m = b.width_m = b.height_m = 1.0;
  return b;
}

/// Objects far apart (10 m); `gt[f]` / `tr[f]` list (id, x) per frame.
struct Spec {
  std::vector<std::vector<std::pair<int, double>>> gt, tr;
};

inline MotSequence makeSequence(const Spec& s) {
  MotSequence seq;
  seq.name = "test";
  for (std::size_t f = 0; f < s.gt.size(); ++f) {
    MotFrame frame;
    for (auto [id, x] : s.gt[f]) frame.gt.push_back({id, boxAt(x), false});
    if (f < s.tr.size())
      for (auto [id, x] : s.tr[f]) frame.tracks.push_back({id, boxAt(x), 1.0, false});
    seq.frames.push_back(frame);
  }
  computeSimilarities(seq, {});
  return seq;
}

/// `n` frames, GT ids 1 and 2 at x = 0 and 10, tracks copied with ids 101, 102.
inline Spec perfectSpec(int n) {
  Spec s;
  for (int f = 0; f < n; ++f) {
    s.gt.push_back({{1, 0.0}, {2, 10.0}});
    s.tr.push_back({{101, 0.0}, {102, 10.0}});
  }
  return s;
}

}  // namespace slammot::eval::test
