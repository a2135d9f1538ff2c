#pragma once
// One fuzz input -> one KITTI parser. The first byte picks the parser, the rest is the file.
// Shared by the libFuzzer target and the always-run replay test. A KittiParseError (or, for the
// score-calibration spec, std::invalid_argument) is the expected outcome of bad input; anything
// else escaping, a crash or a hang is a bug.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/detections_file.hpp"
#include "eval/kitti/oxts.hpp"
#include "eval/kitti/parse_error.hpp"
#include "eval/kitti/poses.hpp"
#include "eval/kitti/score_calibration.hpp"
#include "eval/kitti/velodyne.hpp"

namespace slammot::test {

enum class FuzzParser : std::uint8_t {
  kVelodyne, kCalib, kPoses, kOxts, kAb3dmot, kKittiObject, kScoreSpec, kCount
};

/// Returns true when the input parsed, false when it was rejected with the expected error.
inline bool fuzzKittiParsers(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return false;
  const auto which = static_cast<FuzzParser>(data[0] % static_cast<std::uint8_t>(FuzzParser::kCount));
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  Eigen::Affine3d T_rect_velo = Eigen::Affine3d::Identity();
  T_rect_velo.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  eval::DetectionReadOptions options;
  options.score_calibration.kind = eval::ScoreCalibration::kSigmoid;
  try {
    eval::DetectionsPerFrame dets;
    switch (which) {
      case FuzzParser::kVelodyne: eval::parseVelodyneBin(text, "fuzz.bin"); break;
      case FuzzParser::kCalib: eval::parseKittiCalib(text, "fuzz_calib"); break;
      case FuzzParser::kPoses: eval::parseKittiPoses(text, "fuzz_poses"); break;
      case FuzzParser::kOxts: eval::oxtsToImuPoses(eval::parseOxts(text, "fuzz_oxts")); break;
      case FuzzParser::kAb3dmot:
        eval::parseAb3dmotDetections(text, "fuzz_det", ObjectClass::kCar, T_rect_velo, options, dets);
        break;
      case FuzzParser::kKittiObject:
        eval::parseKittiObjectDetections(text, "fuzz_obj", 0, T_rect_velo, options, dets);
        break;
      case FuzzParser::kScoreSpec:
        try {
          eval::parseScoreCalibration(std::string(text));
        } catch (const std::invalid_argument&) {
          return false;
        }
        break;
      case FuzzParser::kCount: break;
    }
  } catch (const eval::KittiParseError&) {
    return false;
  }
  return true;
}

}  // namespace slammot::test
