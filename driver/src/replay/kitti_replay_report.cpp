#include "driver/replay/kitti_replay_report.hpp"

#include <cstdio>

#include "driver/version.hpp"
#include "eval/run_paths.hpp"

namespace slammot::driver {

namespace fs = std::filesystem;

namespace {

fs::path seqmapPath(const KittiReplayConfig& config) { return config.out / "seqmap.txt"; }

std::string thresholdTag(double t) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", t);
  return buf;
}

nlohmann::json timingJson(const MethodReplayResult& m) {
  const double n = m.frames > 0 ? static_cast<double>(m.frames) : 1.0;
  return {{"odometry_ms", m.total.odometry_ms / n},
          {"association_ms", m.total.association_ms / n},
          {"solve_ms", m.total.solve_ms / n},
          {"core_ms", m.total.core_ms / n},
          {"sim_ms", 0.0}};
}

}  // namespace

bool canEvaluateKittiReplay(const KittiReplayConfig& config, const KittiReplayResult& result) {
  for (const auto& s : result.sequences)
    if (!fs::exists(config.inputs.root / "label_02" / (s.name + ".txt"))) return false;
  return !result.sequences.empty();
}

std::vector<KittiMethodReport> evaluateKittiReplay(const KittiReplayConfig& config,
                                                   const KittiReplayResult& result,
                                                   const KittiReplayReportConfig& report_config) {
  std::string seqmap;
  for (const auto& s : result.sequences) {
    char line[96];
    std::snprintf(line, sizeof(line), "%s empty %06d %06d\n", s.name.c_str(), 0, s.num_frames - 1);
    seqmap += line;
  }
  eval::writeFileAtomic(seqmapPath(config), seqmap);
  std::vector<KittiMethodReport> out;
  for (const MethodReplayResult& m : result.methods) {
    const eval::KittiDataset data = eval::loadKittiDataset(
        config.inputs.root, m.data_dir, seqmapPath(config), eval::SeqmapLayout::kLastFrameIndex,
        config.inputs.allow_seqmap_mismatch);
    KittiMethodReport report;
    report.method = m.method;
    for (const eval::KittiClass cls : report_config.classes) {
      for (const double thr : report_config.iou_thresholds) {
        eval::KittiEvalConfig ec;
        ec.cls = cls;
        ec.threshold = thr;
        ec.trackeval_threshold = thr;
        ec.sweep = report_config.sweep;
        report.reports.push_back(eval::evaluateKittiClass(data, ec));
      }
    }
    out.push_back(std::move(report));
  }
  return out;
}

nlohmann::json kittiReplayJson(const KittiReplayConfig& config, const KittiReplayResult& result,
                               const std::vector<KittiMethodReport>& reports) {
  nlohmann::json j;
  j["schema_version"] = kJsonSchemaVersion;
  j["command"] = "kitti";
  j["version"] = version();
  j["root"] = config.inputs.root.string();
  j["detections"] = config.inputs.detections.string();
  j["mode"] = result.full_mode ? "full" : "tracking-only";
  j["mode_detail"] = result.mode;
  j["ego_motion"] = result.ego_source;
  j["score_calibration"] = result.score_calibration;
  j["score_calibration_note"] = result.score_calibration_note;
  j["raw_score_range"] = {result.raw_score_min, result.raw_score_max};
  j["detections_total"] = result.detections;
  j["load_s"] = result.load_s;
  j["tracker_yaml"] = config.core.tracker.recordedText();
  j["odometry_yaml"] = config.core.odometry.recordedText();
  j["joint_yaml"] = config.core.joint.recordedText();
  j["sequences"] = nlohmann::json::array();
  for (const auto& s : result.sequences)
    j["sequences"].push_back({{"sequence", s.name}, {"num_frames", s.num_frames}});
  j["methods"] = nlohmann::json::array();
  for (const MethodReplayResult& m : result.methods) {
    nlohmann::json mj;
    mj["method"] = m.method;
    mj["frames"] = m.frames;
    mj["replay_s"] = m.wall_s;
    mj["ms_per_frame"] = m.frames ? 1000.0 * m.wall_s / static_cast<double>(m.frames) : 0.0;
    mj["timing_ms"] = timingJson(m);
    mj["results_dir"] = m.data_dir.string();
    if (m.ate) {  // the keys of `slammot run`'s results.json, and what they were measured against
      mj["ate_rmse"] = m.ate->rmse_m;
      mj["ate_mean"] = m.ate->mean_m;
      mj["ate_reference"] = result.ego_source;
    }
    for (const KittiMethodReport& r : reports) {
      if (r.method != m.method) continue;
      mj["evaluations"] = nlohmann::json::array();
      for (const eval::KittiClassReport& c : r.reports) mj["evaluations"].push_back(toJson(c));
      // The headline keys of a run's results.json (docs/results-json.md): Car, first threshold.
      if (!r.reports.empty()) {
        const nlohmann::json first = toJson(r.reports.front());
        mj["headline"] = {{"class", first["class"]}, {"iou_threshold", first["iou_threshold"]}};
        for (const char* key : {"mota", "motp", "hota", "deta", "assa", "idsw", "frag", "recall",
                                "precision", "idf1"})
          if (first["combined"].contains(key)) mj[key] = first["combined"][key];
        if (first.contains("sweep")) {
          mj["samota"] = first["sweep"].value("samota", 0.0);
          mj["best_mota"] = first["sweep"].value("best_mota", 0.0);
        }
      }
    }
    j["methods"].push_back(mj);
  }
  return j;
}

std::string kittiReplayTable(const std::vector<KittiMethodReport>& reports) {
  std::string out =
      "method      class       IoU    MOTA    MOTP  IDSW  FRAG    HOTA    DetA    AssA  sAMOTA  "
      "bestMOTA\n";
  char buf[256];
  for (const KittiMethodReport& r : reports) {
    for (const eval::KittiClassReport& c : r.reports) {
      if (!hasGroundTruth(c.devkit)) {
        std::snprintf(buf, sizeof(buf), "%-11s %-10s %4.2f no ground truth (FP %ld)\n",
                      r.method.c_str(), std::string(toString(c.cls)).c_str(), c.threshold,
                      c.devkit.fp);
        out += buf;
        continue;
      }
      std::snprintf(buf, sizeof(buf), "%-11s %-10s %4.2f %7.4f %7.4f %5ld %5ld %7.4f %7.4f %7.4f",
                    r.method.c_str(), std::string(toString(c.cls)).c_str(), c.threshold,
                    c.devkit.mota, c.devkit.motp, c.devkit.idsw, c.devkit.frag, c.hota.hota_mean,
                    c.hota.deta_mean, c.hota.assa_mean);
      out += buf;
      if (c.sweep) {
        std::snprintf(buf, sizeof(buf), " %7.4f %9.4f", c.sweep->samota, c.sweep->best.mota);
        out += buf;
      }
      out += "\n";
    }
  }
  return out;
}

void writeKittiReplayOutputs(const KittiReplayConfig& config, const KittiReplayResult& result,
                             const std::vector<KittiMethodReport>& reports) {
  for (const KittiMethodReport& r : reports) {
    for (const eval::KittiClassReport& c : r.reports) {
      eval::writeFileAtomic(config.out / r.method /
                                ("eval_" + std::string(toString(c.cls)) + "_iou" +
                                 thresholdTag(c.threshold) + ".csv"),
                            toCsv(c));
    }
  }
  if (!reports.empty()) eval::writeFileAtomic(config.out / "table.txt", kittiReplayTable(reports));
  eval::writeFileAtomic(config.out / "results.json",
                        kittiReplayJson(config, result, reports).dump(2) + "\n");
}

}  // namespace slammot::driver
