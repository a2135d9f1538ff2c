#include "driver/score/eval_command.hpp"

#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/report/report.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/version.hpp"
#include "eval/metrics/kitti_evaluation.hpp"
#include "eval/run_paths.hpp"

namespace slammot::driver {

int evalCommand(const EvalCommandOptions& o, std::ostream& out, std::ostream& err) {
  std::optional<std::filesystem::path> seqmap;
  if (!o.seqmap.empty()) seqmap = o.seqmap;
  std::optional<eval::SeqmapLayout> layout;
  if (o.seqmap_layout == "last-index") layout = eval::SeqmapLayout::kLastFrameIndex;
  if (o.seqmap_layout == "count") layout = eval::SeqmapLayout::kFrameCount;
  requireCompleteFolder(o.gt, "--gt");
  requireCompleteFolder(o.results, "--results");
  const eval::KittiDataset data =
      eval::loadKittiDataset(o.gt, o.results, seqmap, layout, o.allow_seqmap_mismatch);

  std::vector<eval::KittiClass> classes;
  if (o.cls == "all")
    classes = {eval::KittiClass::kCar, eval::KittiClass::kPedestrian, eval::KittiClass::kCyclist};
  else
    classes = {*eval::parseKittiClass(o.cls)};

  std::optional<RunFolder> folder;
  if (!o.out.empty()) folder.emplace(o.out, false, "eval", FolderClaim::kAsIs);
  nlohmann::json all = {{"schema_version", kJsonSchemaVersion},
                        {"gt", o.gt},
                        {"results", o.results},
                        {"version", version()},
                        {"iou_threshold", o.iou},
                        {"similarity", o.similarity},
                        {"classes", nlohmann::json::array()}};
  std::string tables;
  for (const auto cls : classes) {
    throwIfStopped();
    eval::KittiEvalConfig cfg;
    cfg.cls = cls;
    cfg.threshold = o.iou;
    cfg.sweep = o.sweep;
    cfg.hota = !o.no_hota;
    if (o.similarity == "bev") cfg.similarity.kind = eval::SimilarityKind::kIouBev;
    if (o.similarity == "center") cfg.similarity.kind = eval::SimilarityKind::kCenterDistance;
    cfg.similarity.max_center_distance_m = o.max_center_distance_m;
    const eval::KittiClassReport rep = eval::evaluateKittiClass(data, cfg);
    tables += eval::formatTable(rep) + "\n";
    out << eval::formatTable(rep) << "\n";
    all["classes"].push_back(eval::toJson(rep));
    if (!o.out.empty())
      eval::writeFileAtomic(
          std::filesystem::path(o.out) / ("eval_" + std::string(eval::toString(cls)) + ".csv"),
          eval::toCsv(rep));
  }
  if (!o.out.empty()) {
    const auto path = std::filesystem::path(o.out) / "eval.json";
    eval::writeFileAtomic(path, all.dump(2) + "\n");
    out << "wrote " << path.string() << "\n";
    if (o.report) {
      const ReportOutcome report = writeEvalReport(o.out, tables);
      if (!report.warning.empty()) err << "slammot eval: warning: " << report.warning << "\n";
    }
    folder->complete();
  }
  return 0;
}

}  // namespace slammot::driver
