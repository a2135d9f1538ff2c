// `slammot kitti --root DIR [--detections DIR] [--seqmap FILE] [--poses DIR] [--method ...]
// [--out DIR]` (docs/cli.md, issue 9).

#include <iostream>
#include <memory>

#include "cli_contract.hpp"
#include "command_registry.hpp"
#include "driver/replay/kitti_command.hpp"

namespace slammot::cli {
namespace {

void setupKitti(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "kitti",
      "Replay a KITTI tracking root (full SLAMMOT with scans, else tracking-only), write "
      "KITTI result files and score them");
  auto o = std::make_shared<driver::KittiCommandOptions>();
  cmd->add_option("--root", o->root, "KITTI tracking root: calib/, label_02/, [velodyne/, oxts/]")
      ->required();
  cmd->add_option("--detections", o->detections,
                  "Detections: <dir>/<Class>/<seq>.txt (AB3DMOT) or <dir>/<seq>/<frame>.txt "
                  "(default: ROOT/detections, as `slammot export` writes)");
  cmd->add_option("--seqmap", o->seqmap,
                  "Seqmap of the sequences to replay (default: ROOT/evaluate_tracking.seqmap, else "
                  "all labels)");
  cmd->add_option("--poses", o->poses, "Ego poses <dir>/<seq>.txt (KITTI odometry format)");
  cmd->add_option("--poses-frame", o->poses_frame, "Sensor the pose files describe: camera|lidar")
      ->check(CLI::IsMember({"camera", "lidar"}))
      ->capture_default_str();
  cmd->add_option("--method", o->methods,
                  "conf|conf-pred|fg3dmot|ab3dmot|separate|all, or a comma list")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder (default runs/kitti-<time>/)");
  cmd->add_option("--score-calibration", o->score_calibration,
                  "Raw score -> c_det: auto|identity|sigmoid[:SCALE:OFFSET]|linear:SCALE:OFFSET")
      ->capture_default_str();
  cmd->add_option("--mode", o->mode, "auto|full|tracking (auto: full when every scan exists)")
      ->check(CLI::IsMember({"auto", "full", "tracking"}))
      ->capture_default_str();
  cmd->add_option("--iou", o->iou_thresholds, "3D IoU thresholds of the evaluation, each in (0, 1]")
      ->check(iouThreshold())
      ->capture_default_str();
  cmd->add_option("--set", o->sets,
                  "tracker.KEY=VALUE, odometry.KEY=VALUE or joint.KEY=VALUE (e.g. tracker.beta=20; "
                  "repeatable)");
  cmd->add_flag("!--no-sweep", o->sweep, "Skip the sAMOTA score-threshold sweep");
  cmd->add_flag("!--no-report", o->report, "Skip report.html (plots)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->add_flag("--force", o->force,
                "Clear --out first when it is a non-empty run folder (else it is refused)");
  cmd->add_flag("--allow-seqmap-mismatch", o->allow_seqmap_mismatch,
                "Seqmap frame ranges that disagree with the labels: warn instead of failing");
  cmd->callback([o, &exit_code]() { exit_code = driver::kittiCommand(*o, std::cout, std::cerr); });
}

const RegisterCommand kRegister{30, "kitti", setupKitti};

}  // namespace
}  // namespace slammot::cli
