#include "eval/metrics/kitti_evaluation.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "eval/kitti/input_warnings.hpp"
#include "eval/kitti/seqmap_check.hpp"
#include "eval/metrics/metrics_json.hpp"

namespace fs = std::filesystem;

namespace slammot::eval {
namespace {

fs::path labelDir(const fs::path& gt_dir) {
  if (fs::is_directory(gt_dir / "label_02")) return gt_dir / "label_02";
  if (fs::is_directory(gt_dir)) return gt_dir;
  throw std::runtime_error(gt_dir.string() + ": ground-truth folder not found");
}

fs::path resultFile(const fs::path& results_dir, const std::string& seq) {
  for (const fs::path& p : {results_dir / (seq + ".txt"), results_dir / "data" / (seq + ".txt")})
    if (fs::is_regular_file(p)) return p;
  throw std::runtime_error(results_dir.string() + ": no result file for sequence " + seq + " (" +
                           seq + ".txt or data/" + seq + ".txt)");
}

int maxFrame(const KittiTrackingSequence& rows) {
  int m = -1;
  for (const auto& r : rows) m = std::max(m, r.frame);
  return m;
}

nlohmann::json sequenceJson(const KittiClassReport& r, std::size_t i) {
  nlohmann::json j = toJson(r.devkit_per_sequence[i]);
  if (!r.hota_per_sequence.empty()) {
    j.update(toJson(r.hota_per_sequence[i]));
    j.update(toJson(r.identity_per_sequence[i]));
    j["trackeval_clear"] = toJson(r.trackeval_clear_per_sequence[i]);
  }
  return j;
}

nlohmann::json combinedJson(const KittiClassReport& r) {
  nlohmann::json j = toJson(r.devkit);
  if (!r.hota_per_sequence.empty()) {
    j.update(toJson(r.hota));
    j.update(toJson(r.identity));
    j["trackeval_clear"] = toJson(r.trackeval_clear);
  }
  return j;
}

}  // namespace

KittiDataset loadKittiDataset(const fs::path& gt_dir, const fs::path& results_dir,
                              const std::optional<fs::path>& seqmap,
                              std::optional<SeqmapLayout> layout, bool allow_seqmap_mismatch) {
  const fs::path labels = labelDir(gt_dir);
  KittiDataset d;
  std::vector<SeqmapEntry> entries;
  if (seqmap) {
    entries = readSeqmap(*seqmap, layout.value_or(SeqmapLayout::kLastFrameIndex));
  } else {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(labels))
      if (e.is_regular_file() && e.path().extension() == ".txt") names.push_back(e.path().stem());
    std::sort(names.begin(), names.end());
    if (names.empty()) throw std::runtime_error(labels.string() + ": no label files");
    for (const auto& n : names) entries.push_back({n, 0, -1});
  }
  std::vector<int> max_gt;
  for (const auto& e : entries) {
    const fs::path label_file = labels / (e.sequence + ".txt");
    d.sequences.push_back(e.sequence);
    d.gt.push_back(readKittiTrackingFile(label_file, KittiTrackingKind::kLabels));
    max_gt.push_back(maxFrame(d.gt.back()));
    if (d.gt.back().empty())
      warnInput(label_file.string() + ": empty ground-truth file: sequence " + e.sequence +
                " has no objects, so every result in it counts as a false positive");
  }
  if (seqmap) {
    if (!layout && guessSeqmapLayout(entries, max_gt) == SeqmapLayout::kFrameCount)
      entries = readSeqmap(*seqmap, SeqmapLayout::kFrameCount);
    checkSeqmapAgainstLabels(entries, max_gt, seqmap->string(), allow_seqmap_mismatch);
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    // A result frame past the sequence (seqmap range, else the labels) does not exist: scoring
    // it would stretch the sequence to that frame.
    const int frames = seqmap ? entries[i].last_frame + 1 : max_gt[i] + 1;
    d.results.push_back(readKittiTrackingFile(resultFile(results_dir, entries[i].sequence),
                                              KittiTrackingKind::kResults, frames));
  }
  for (std::size_t i = 0; i < entries.size(); ++i)
    d.num_frames.push_back(
        std::max({entries[i].last_frame + 1, maxFrame(d.gt[i]) + 1, maxFrame(d.results[i]) + 1}));
  return d;
}

KittiClassReport evaluateKittiClass(const KittiDataset& data, const KittiEvalConfig& cfg) {
  KittiClassReport rep;
  rep.cls = cfg.cls;
  rep.threshold = cfg.threshold;
  rep.sequences = data.sequences;
  KittiProtocolConfig devkit;
  devkit.cls = cfg.cls;
  devkit.similarity = cfg.similarity;
  ClearMotConfig clear;
  clear.protocol = ClearMotProtocol::kKittiDevkit;
  clear.threshold = cfg.threshold;
  std::vector<MotSequence> seqs;
  for (std::size_t i = 0; i < data.sequences.size(); ++i) {
    seqs.push_back(buildKittiSequence(data.sequences[i], data.gt[i], data.results[i],
                                      data.num_frames[i], devkit));
    rep.devkit_per_sequence.push_back(evaluateClearMot(seqs.back(), clear));
  }
  rep.devkit = combineClearMot(rep.devkit_per_sequence);
  if (cfg.sweep) {
    RecallSweepConfig sweep;
    sweep.clear = clear;
    rep.sweep = evaluateRecallSweep(seqs, sweep);
  }
  if (cfg.hota) {
    KittiProtocolConfig te = devkit;
    te.protocol = ClearMotProtocol::kTrackEval;
    te.min_height_filter = cfg.trackeval_min_height_filter;
    ClearMotConfig te_clear;
    te_clear.protocol = ClearMotProtocol::kTrackEval;
    te_clear.threshold = cfg.trackeval_threshold;
    te_clear.ignore_match_threshold = cfg.trackeval_ignore_match_threshold;
    HotaConfig hota_cfg;
    hota_cfg.ignore_match_threshold = cfg.trackeval_ignore_match_threshold;
    IdentityConfig id_cfg;
    id_cfg.threshold = cfg.trackeval_threshold;
    id_cfg.ignore_match_threshold = cfg.trackeval_ignore_match_threshold;
    for (std::size_t i = 0; i < data.sequences.size(); ++i) {
      const MotSequence s = buildKittiSequence(data.sequences[i], data.gt[i], data.results[i],
                                               data.num_frames[i], te);
      rep.hota_per_sequence.push_back(evaluateHota(s, hota_cfg));
      rep.trackeval_clear_per_sequence.push_back(evaluateClearMot(s, te_clear));
      rep.identity_per_sequence.push_back(evaluateIdentity(s, id_cfg));
    }
    rep.hota = combineHota(rep.hota_per_sequence);
    rep.trackeval_clear = combineClearMot(rep.trackeval_clear_per_sequence);
    rep.identity = combineIdentity(rep.identity_per_sequence);
  }
  return rep;
}

bool hasGroundTruth(const ClearMotResult& devkit) { return devkit.num_gt > 0; }

nlohmann::json toJson(const KittiClassReport& r) {
  nlohmann::json j;
  j["class"] = std::string(toString(r.cls));
  j["iou_threshold"] = r.threshold;
  j["has_ground_truth"] = hasGroundTruth(r.devkit);
  j["combined"] = combinedJson(r);
  j["sequences"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.sequences.size(); ++i) {
    nlohmann::json s = sequenceJson(r, i);
    s["sequence"] = r.sequences[i];
    s["has_ground_truth"] = hasGroundTruth(r.devkit_per_sequence[i]);
    j["sequences"].push_back(s);
  }
  if (r.sweep) j["sweep"] = toJson(*r.sweep);
  return j;
}

std::string toCsv(const KittiClassReport& r) {
  std::vector<nlohmann::json> rows;
  for (std::size_t i = 0; i < r.sequences.size(); ++i) {
    nlohmann::json s = {{"sequence", r.sequences[i]}, {"class", std::string(toString(r.cls))}};
    s.update(sequenceJson(r, i));
    rows.push_back(s);
  }
  nlohmann::json c = {{"sequence", "combined"}, {"class", std::string(toString(r.cls))}};
  c.update(combinedJson(r));
  rows.push_back(c);
  return jsonRowsToCsv(rows);
}

std::string formatTable(const KittiClassReport& r) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "class %s, threshold %.2f (KITTI 3D devkit; HOTA/IDF1 TrackEval)\n",
                std::string(toString(r.cls)).c_str(), r.threshold);
  out += buf;
  out +=
      "sequence     MOTA    MOTP   IDSW  FRAG     TP     FP     FN  MT     ML     HOTA   DetA   "
      "AssA   IDF1\n";
  auto line = [&](const std::string& name, const ClearMotResult& c, const HotaResult* h,
                  const IdentityResult* id) {
    if (!hasGroundTruth(c)) {
      std::snprintf(buf, sizeof(buf), "%-10s no ground truth (FP %ld)\n", name.c_str(), c.fp);
      out += buf;
      return;
    }
    std::snprintf(buf, sizeof(buf), "%-10s %7.4f %7.4f %5ld %5ld %6ld %6ld %6ld %6.3f %6.3f",
                  name.c_str(), c.mota, c.motp, c.idsw, c.frag, c.tp, c.fp, c.fn, c.mt_ratio,
                  c.ml_ratio);
    out += buf;
    if (h && id) {
      std::snprintf(buf, sizeof(buf), " %6.3f %6.3f %6.3f %6.3f", h->hota_mean, h->deta_mean,
                    h->assa_mean, id->idf1);
      out += buf;
    }
    out += "\n";
  };
  const bool te = !r.hota_per_sequence.empty();
  for (std::size_t i = 0; i < r.sequences.size(); ++i)
    line(r.sequences[i], r.devkit_per_sequence[i], te ? &r.hota_per_sequence[i] : nullptr,
         te ? &r.identity_per_sequence[i] : nullptr);
  line("combined", r.devkit, te ? &r.hota : nullptr, te ? &r.identity : nullptr);
  if (r.sweep) {
    const auto& s = *r.sweep;
    std::snprintf(
        buf, sizeof(buf),
        "sweep: sAMOTA %.4f AMOTA %.4f AMOTP %.4f | best MOTA %.4f at score %.4f: MOTP %.4f "
        "IDSW %ld FRAG %ld TP %ld FP %ld FN %ld recall %.4f precision %.4f\n",
        s.samota, s.amota, s.amotp, s.best.mota, s.best_threshold, s.best.motp, s.best.idsw,
        s.best.frag, s.best.tp, s.best.fp, s.best.fn, s.best.recall, s.best.precision);
    out += buf;
  }
  return out;
}

}  // namespace slammot::eval
