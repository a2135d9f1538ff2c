#include "sim/detector/detector_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "slammot/core/iou.hpp"

namespace slammot::sim {
namespace {

std::vector<double> averageRanks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> ranks(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double r = 0.5 * static_cast<double>(i + j);
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = r;
    i = j + 1;
  }
  return ranks;
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double hi = values[mid];
  if (values.size() % 2 == 1) return hi;
  const double lo =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lo + hi);
}

double spearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  const std::vector<double> rx =
      averageRanks(std::vector<double>(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n)));
  const std::vector<double> ry =
      averageRanks(std::vector<double>(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n)));
  const double mean = 0.5 * static_cast<double>(n - 1);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  return sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

DetectorStatsAccumulator::DetectorStatsAccumulator(DetectorStatsConfig config) : config_(config) {}

void DetectorStatsAccumulator::add(const std::vector<Detection>& detections,
                                   const GroundTruthFrame& gt) {
  ++counts_.frames;
  const Eigen::Isometry3d T_ego_world = gt.T_world_ego.inverse();
  std::vector<Box3> gt_boxes;
  std::vector<bool> eligible;
  for (const GroundTruthObject& o : gt.objects) {
    gt_boxes.push_back(transformBox(T_ego_world, o.box_world));
    eligible.push_back(o.points_on_object >= config_.min_gt_points);
    if (eligible.back()) ++counts_.gt_objects;
  }
  std::vector<std::size_t> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return detections[a].confidence > detections[b].confidence;
  });
  std::vector<bool> taken(gt_boxes.size(), false);
  for (std::size_t di : order) {
    const Detection& d = detections[di];
    double best = 0.0;
    int best_k = -1;
    for (std::size_t k = 0; k < gt_boxes.size(); ++k) {
      if (taken[k]) continue;
      if ((gt_boxes[k].center_m - d.box_sensor.center_m).head<2>().norm() > 10.0) continue;
      const double iou = iou3d(d.box_sensor, gt_boxes[k]);
      if (iou > best) {
        best = iou;
        best_k = static_cast<int>(k);
      }
    }
    if (best_k >= 0 && best >= config_.iou_threshold) {
      taken[static_cast<std::size_t>(best_k)] = true;
      if (!eligible[static_cast<std::size_t>(best_k)]) continue;  // don't care
      ++counts_.true_positives;
      tp_confidence_.push_back(d.confidence);
      tp_iou_.push_back(best);
    } else {
      ++counts_.false_positives;
      fp_confidence_.push_back(d.confidence);
    }
  }
}

DetectorStats DetectorStatsAccumulator::result() const {
  DetectorStats s = counts_;
  const int dets = s.true_positives + s.false_positives;
  s.recall = s.gt_objects > 0 ? static_cast<double>(s.true_positives) / s.gt_objects : 0.0;
  s.precision = dets > 0 ? static_cast<double>(s.true_positives) / dets : 0.0;
  s.fp_per_frame = s.frames > 0 ? static_cast<double>(s.false_positives) / s.frames : 0.0;
  s.spearman_conf_iou = spearmanCorrelation(tp_confidence_, tp_iou_);
  s.mean_tp_iou =
      tp_iou_.empty() ? 0.0 : std::accumulate(tp_iou_.begin(), tp_iou_.end(), 0.0) / tp_iou_.size();
  s.median_tp_confidence = median(tp_confidence_);
  s.median_fp_confidence = median(fp_confidence_);
  return s;
}

std::string formatDetectorStatsTable(
    const std::vector<std::pair<std::string, DetectorStats>>& rows) {
  std::string out =
      "| profile | frames | recall | precision | FP/frame | Spearman(conf, IoU) | mean TP IoU | "
      "median conf TP / FP |\n"
      "|---|---|---|---|---|---|---|---|\n";
  char line[256];
  for (const auto& [label, s] : rows) {
    std::snprintf(line, sizeof(line),
                  "| %s | %d | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f / %.2f |\n", label.c_str(),
                  s.frames, s.recall, s.precision, s.fp_per_frame, s.spearman_conf_iou,
                  s.mean_tp_iou, s.median_tp_confidence, s.median_fp_confidence);
    out += line;
  }
  return out;
}

}  // namespace slammot::sim
