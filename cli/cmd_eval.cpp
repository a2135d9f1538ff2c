// `slammot eval --gt DIR --results DIR [--seqmap FILE] [--class car|pedestrian|cyclist|all]
//  [--iou 0.25] [--similarity iou3d|bev|center] [--sweep] [--out DIR]`: scores any KITTI-format
// tracking results the way AB3DMOT's 3D devkit and TrackEval do (docs/metrics.md, docs/cli.md).

#include <iostream>
#include <memory>
#include <optional>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "eval/metrics/kitti_evaluation.hpp"
#include "eval/report/report.hpp"
#include "eval/run/run_folder.hpp"
#include "eval/run/stop_signal.hpp"
#include "eval/run_paths.hpp"
#include "eval/version.hpp"

namespace slammot::cli {
namespace {

struct EvalOptions {
  std::string gt, results, seqmap, seqmap_layout = "auto", cls = "car", similarity = "iou3d", out;
  double iou = 0.25;
  double max_center_distance_m = 2.0;
  bool sweep = false;
  bool no_hota = false;
  bool allow_seqmap_mismatch = false;
  bool report = true;
};

int runEval(const EvalOptions& o) {
  std::optional<std::filesystem::path> seqmap;
  if (!o.seqmap.empty()) seqmap = o.seqmap;
  std::optional<eval::SeqmapLayout> layout;
  if (o.seqmap_layout == "last-index") layout = eval::SeqmapLayout::kLastFrameIndex;
  if (o.seqmap_layout == "count") layout = eval::SeqmapLayout::kFrameCount;
  eval::requireCompleteFolder(o.gt, "--gt");
  eval::requireCompleteFolder(o.results, "--results");
  const eval::KittiDataset data = eval::loadKittiDataset(o.gt, o.results, seqmap, layout,
                                                          o.allow_seqmap_mismatch);

  std::vector<eval::KittiClass> classes;
  if (o.cls == "all")
    classes = {eval::KittiClass::kCar, eval::KittiClass::kPedestrian, eval::KittiClass::kCyclist};
  else
    classes = {*eval::parseKittiClass(o.cls)};

  std::optional<eval::RunFolder> folder;
  if (!o.out.empty()) folder.emplace(o.out, false, "eval", eval::FolderClaim::kAsIs);
  nlohmann::json all = {{"schema_version", eval::kJsonSchemaVersion},
                        {"gt", o.gt},
                        {"results", o.results},
                        {"version", eval::version()},
                        {"iou_threshold", o.iou},
                        {"similarity", o.similarity},
                        {"classes", nlohmann::json::array()}};
  std::string tables;
  for (const auto cls : classes) {
    eval::throwIfStopped();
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
    std::cout << eval::formatTable(rep) << "\n";
    all["classes"].push_back(eval::toJson(rep));
    if (!o.out.empty())
      eval::writeFileAtomic(std::filesystem::path(o.out) / ("eval_" + std::string(eval::toString(cls)) + ".csv"),
                            eval::toCsv(rep));
  }
  if (!o.out.empty()) {
    const auto path = std::filesystem::path(o.out) / "eval.json";
    eval::writeFileAtomic(path, all.dump(2) + "\n");
    std::cout << "wrote " << path.string() << "\n";
    if (o.report) {
      const eval::ReportOutcome report = eval::writeEvalReport(o.out, tables);
      if (!report.warning.empty()) std::cerr << "slammot eval: warning: " << report.warning << "\n";
    }
    folder->complete();
  }
  return 0;
}

void setupEval(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "eval", "Score KITTI-format tracking results (KITTI 3D devkit CLEAR MOT, sAMOTA, HOTA)");
  auto o = std::make_shared<EvalOptions>();
  cmd->add_option("--gt", o->gt, "KITTI root holding label_02/, or the label_02 folder")->required();
  cmd->add_option("--results", o->results, "Folder with <seq>.txt (or data/<seq>.txt)")->required();
  cmd->add_option("--seqmap", o->seqmap, "Seqmap file (default: every label file)");
  cmd->add_option("--seqmap-layout", o->seqmap_layout,
                  "4th seqmap column: last-index (.training), count (.val), auto (from the labels)")
      ->check(CLI::IsMember({"auto", "last-index", "count"}))
      ->capture_default_str();
  cmd->add_option("--class", o->cls, "car | pedestrian | cyclist | all")
      ->check(CLI::IsMember({"car", "pedestrian", "cyclist", "all"}))
      ->capture_default_str();
  cmd->add_option("--iou", o->iou, "Match threshold on the similarity (3D IoU 0.25, 0.5, 0.7)")
      ->check(iouThreshold())
      ->capture_default_str();
  cmd->add_option("--similarity", o->similarity, "iou3d | bev | center")
      ->check(CLI::IsMember({"iou3d", "bev", "center"}))
      ->capture_default_str();
  cmd->add_option("--max-center-distance", o->max_center_distance_m,
                  "center: distance (m) at which the similarity reaches 0")
      ->check(positive())
      ->capture_default_str();
  cmd->add_flag("--sweep", o->sweep, "Also AB3DMOT's score sweep: sAMOTA, AMOTA, AMOTP, best MOTA");
  cmd->add_flag("--no-hota", o->no_hota, "Skip TrackEval's HOTA/CLEAR/Identity");
  cmd->add_flag("--allow-seqmap-mismatch", o->allow_seqmap_mismatch,
                "Seqmap frame ranges that disagree with the labels: warn instead of failing");
  cmd->add_option("--out", o->out, "Write eval.json, eval_<class>.csv and report.html here");
  cmd->add_flag("!--no-report", o->report, "Skip report.html (plots)");
  cmd->callback([o, &exit_code]() { exit_code = runEval(*o); });
}

const RegisterCommand kRegister{50, "eval", setupEval};

}  // namespace
}  // namespace slammot::cli
