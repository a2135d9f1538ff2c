#pragma once
// Persistent false positives of the detector emulator (issue 20): phantoms born on static clutter
// the sensor sees (building/obstacle returns, parked rows), fixed in the world, living a
// min + geometric lifetime (two modes), jittering each frame, flickering between their first
// and last frame, and reported only while their anchor is in view. Real detectors fire on the same
// wall or parked row for several frames in a row, which the i.i.d. clutter of false_positives.cpp
// never does, so no tracker ever confirms one of those.

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/detector/detector_config.hpp"
#include "slammot/core/detection.hpp"
#include "slammot/core/frame.hpp"
#include "slammot/core/ground_truth.hpp"

namespace slammot::sim {

class PersistentFalsePositives {
 public:
  explicit PersistentFalsePositives(std::uint64_t seed);

  /// Ages the phantoms, draws this frame's births and appends the phantoms in view to `out`
  /// (sensor frame) with their phantom id in `phantom_ids`. Call once per frame, in order.
  void step(const DetectorConfig& config, const Frame& frame, const GroundTruthFrame& gt,
            std::vector<Detection>& out, std::vector<int>& phantom_ids);

  std::size_t liveCount() const { return live_.size(); }

 private:
  struct Phantom {
    int id = 0;
    ObjectClass cls = ObjectClass::kCar;
    int anchor_object = 0;  ///< parked object id, or kHitBuilding/kHitObstacle (a wall)
    Eigen::Vector3d anchor_world{0.0, 0.0, 0.0};  ///< the clutter return it was born on
    Box3 box_world;
    int frames_left = 0;
    int age = 0;               ///< frames since birth
    double score_level = 0.0;  ///< logit units above the profile's score floor
    bool long_mode = false;    ///< drawn from the long lifetime mode (its score and flicker)
  };
  struct Clutter;

  static Clutter collectClutter(const DetectorProfile& p, const Frame& frame,
                                const GroundTruthFrame& gt);
  /// One phantom of class `cls` on a clutter return picked with weight r^range_exponent.
  void birth(ObjectClass cls, const PersistentFpClass& params, double range_exponent,
             const Clutter& clutter, const Frame& frame, const GroundTruthFrame& gt,
             double ground_z);
  bool anchorInView(const Phantom& ph, const DetectorConfig& config, const Clutter& clutter,
                    const GroundTruthFrame& gt) const;

  /// One generator per class (car, pedestrian, cyclist): changing one class's phantoms leaves
  /// every other class's bits alone, so a study of one class does not reshuffle the others.
  std::mt19937_64& rng(ObjectClass cls);
  std::array<std::mt19937_64, 3> rng_;
  std::vector<Phantom> live_;
  int next_id_ = 0;
};

}  // namespace slammot::sim
