#pragma once
// One fuzz input -> one reader, as a file's whole content. Shared by the libFuzzer targets (one
// per reader) and the always-run replay test; the corpus has one folder per reader, named as in
// fuzzReaders(). A KittiParseError (std::invalid_argument for the score-calibration spec) is the
// expected outcome of bad input; anything else escaping, a crash or a hang is a bug.

#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/detections_file.hpp"
#include "eval/kitti/oxts.hpp"
#include "eval/kitti/parse_error.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/score_calibration.hpp"
#include "eval/kitti/tracking_file.hpp"
#include "eval/kitti/velodyne.hpp"

namespace slammot::test {

enum class FuzzReader {
  kVelodyne,
  kCalib,
  kPoses,
  kOxts,
  kDetectionsAb3dmot,
  kDetectionsKitti,
  kLabels,
  kResults,
  kSeqmap,
  kScoreSpec,
  kScenarioYaml
};

/// Every reader with its corpus folder name.
inline const std::vector<std::pair<FuzzReader, std::string>>& fuzzReaders() {
  static const std::vector<std::pair<FuzzReader, std::string>> readers = {
      {FuzzReader::kVelodyne, "velodyne"},
      {FuzzReader::kCalib, "calib"},
      {FuzzReader::kPoses, "poses"},
      {FuzzReader::kOxts, "oxts"},
      {FuzzReader::kDetectionsAb3dmot, "detections_ab3dmot"},
      {FuzzReader::kDetectionsKitti, "detections_kitti"},
      {FuzzReader::kLabels, "labels"},
      {FuzzReader::kResults, "results"},
      {FuzzReader::kSeqmap, "seqmap"},
      {FuzzReader::kScoreSpec, "score_spec"},
      {FuzzReader::kScenarioYaml, "scenario_yaml"}};
  return readers;
}

inline std::optional<FuzzReader> fuzzReaderNamed(const std::string& name) {
  for (const auto& [reader, folder] : fuzzReaders())
    if (folder == name) return reader;
  return std::nullopt;
}

/// The KITTI readers. Returns true when the input parsed, false when it was rejected with the
/// expected error.
inline bool fuzzKittiReader(FuzzReader which, std::string_view text) {
  Eigen::Affine3d T_rect_velo = Eigen::Affine3d::Identity();
  T_rect_velo.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  eval::DetectionReadOptions options;
  options.score_calibration.kind = eval::ScoreCalibration::kSigmoid;
  try {
    eval::DetectionsPerFrame dets;
    std::istringstream in{std::string(text)};
    switch (which) {
      case FuzzReader::kVelodyne: eval::parseVelodyneBin(text, "fuzz.bin"); break;
      case FuzzReader::kCalib: eval::parseKittiCalib(text, "fuzz_calib"); break;
      case FuzzReader::kPoses: eval::parseKittiPoses(text, "fuzz_poses"); break;
      case FuzzReader::kOxts: eval::oxtsToImuPoses(eval::parseOxts(text, "fuzz_oxts")); break;
      case FuzzReader::kDetectionsAb3dmot:
        eval::parseAb3dmotDetections(text, "fuzz_det", ObjectClass::kCar, T_rect_velo, options,
                                     dets);
        break;
      case FuzzReader::kDetectionsKitti:
        eval::parseKittiObjectDetections(text, "fuzz_obj", 0, T_rect_velo, options, dets);
        break;
      case FuzzReader::kLabels:
        eval::parseKittiTracking(in, "fuzz_labels", eval::KittiTrackingKind::kLabels, 0);
        break;
      case FuzzReader::kResults:
        eval::parseKittiTracking(in, "fuzz_results", eval::KittiTrackingKind::kResults, 200);
        break;
      case FuzzReader::kSeqmap:
        eval::parseSeqmap(in, "fuzz_seqmap", eval::SeqmapLayout::kLastFrameIndex);
        break;
      case FuzzReader::kScoreSpec: try { eval::parseScoreCalibration(std::string(text));
        } catch (const std::invalid_argument&) {
          return false;
        }
        break;
      case FuzzReader::kScenarioYaml:
        throw std::logic_error(
            "fuzzKittiReader: the scenario reader is in scenario_fuzz_input.hpp");
    }
  } catch (const eval::KittiParseError&) {
    return false;
  }
  return true;
}

}  // namespace slammot::test
