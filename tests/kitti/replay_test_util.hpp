#pragma once
// A small synthetic KITTI tracking root for the replay tests: hand-made calibration, cars driving
// ahead of a standing ego, labels and oracle detections written with the project's own writers.

#include <filesystem>
#include <string>
#include <vector>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/detections_file.hpp"
#include "eval/kitti/result_writer.hpp"
#include "eval/kitti/tracking_file.hpp"
#include "kitti_test_util.hpp"

namespace slammot::test {

/// KITTI-like calibration: LiDAR x forward -> camera z, 0.27 m behind camera 0.
inline eval::KittiCalib syntheticCalib() {
  eval::KittiCalib c;
  c.P2 << 721.5377, 0, 609.5593, 44.85728, 0, 721.5377, 172.854, 0.2163791, 0, 0, 1, 0.002745884;
  c.R_rect.setIdentity();
  c.Tr_velo_cam << 0, -1, 0, 0, 0, 0, -1, -0.08, 1, 0, 0, -0.27;
  c.Tr_imu_velo << 1, 0, 0, -0.81, 0, 1, 0, 0.32, 0, 0, 1, -0.8;
  return c;
}

/// Three cars ahead of the LiDAR (sensor frame), driving forward at different speeds.
inline std::vector<std::vector<TrackOutput>> syntheticCars(int frames) {
  std::vector<std::vector<TrackOutput>> per_frame(static_cast<std::size_t>(frames));
  const double start_x[3] = {10.0, 18.0, 26.0}, y[3] = {-3.5, 0.0, 3.5}, v[3] = {0.3, 0.5, 0.2};
  for (int f = 0; f < frames; ++f) {
    for (int k = 0; k < 3; ++k) {
      TrackOutput t;
      t.id = k;
      t.cls = ObjectClass::kCar;
      t.box_world.center_m = {start_x[k] + v[k] * f, y[k], -0.9};
      t.box_world.length_m = 4.2;
      t.box_world.width_m = 1.8;
      t.box_world.height_m = 1.5;
      t.score = 1.0;
      per_frame[static_cast<std::size_t>(f)].push_back(t);
    }
  }
  return per_frame;
}

/// Writes root/{calib,label_02,oxts}/<seq>.txt and det_dir/{Car,Pedestrian,Cyclist}/<seq>.txt for a
/// sequence of `frames` frames (no objects when `with_cars` is false); oxts only when `with_oxts`.
inline void writeSyntheticSequence(const std::filesystem::path& root,
                                   const std::filesystem::path& det_dir, const std::string& seq,
                                   int frames, bool with_cars, bool with_oxts) {
  const eval::KittiCalib calib = syntheticCalib();
  eval::writeKittiCalib(root / "calib" / (seq + ".txt"), calib);
  std::vector<std::vector<TrackOutput>> cars =
      with_cars ? syntheticCars(frames) : std::vector<std::vector<TrackOutput>>(frames);
  const auto rows = eval::tracksToKittiRows(cars, {}, calib);
  writeText(root / "label_02" / (seq + ".txt"), eval::formatKittiTracking(rows, false));
  eval::DetectionsPerFrame dets(cars.size());
  for (std::size_t f = 0; f < cars.size(); ++f) {
    for (const TrackOutput& t : cars[f]) {
      Detection d;
      d.box_sensor = t.box_world;
      d.cls = t.cls;
      d.raw_score = 0.9;
      dets[f].push_back(d);
    }
  }
  eval::writeAb3dmotDetections(det_dir, seq, dets, calib);
  if (with_oxts) {
    std::string oxts;
    for (int f = 0; f < frames; ++f)
      oxts +=
          "49.011 8.4236 112.9 0 0 0.5 0 0 0 0 0 0 0 9.8 0 0 9.8 0 0 0 0 0 0 0.05 0.02 4 10 4 4 "
          "0\n";
    writeText(root / "oxts" / (seq + ".txt"), oxts);
  }
}

}  // namespace slammot::test
