// `slammot eval --gt DIR --results DIR [--seqmap FILE] [--class car|pedestrian|cyclist|all]
//  [--iou 0.25] [--similarity iou3d|bev|center] [--sweep] [--out DIR]`: scores any KITTI-format
// tracking results the way AB3DMOT's 3D devkit and TrackEval do (docs/metrics.md, docs/cli.md).

#include <iostream>
#include <memory>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "driver/score/eval_command.hpp"

namespace slammot::cli {
namespace {

void setupEval(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "eval", "Score KITTI-format tracking results (KITTI 3D devkit CLEAR MOT, sAMOTA, HOTA)");
  auto o = std::make_shared<driver::EvalCommandOptions>();
  cmd->add_option("--gt", o->gt, "KITTI root holding label_02/, or the label_02 folder")
      ->required();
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
  cmd->callback([o, &exit_code]() { exit_code = driver::evalCommand(*o, std::cout, std::cerr); });
}

const RegisterCommand kRegister{50, "eval", setupEval};

}  // namespace
}  // namespace slammot::cli
