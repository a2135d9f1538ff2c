// Per-class detectors (issue 20 item 2): pedestrians follow the pedestrian profile's recall
// curve, the class's own false positives come from their own stream, and a config without
// per-class profiles detects cars exactly as before.

#include <gtest/gtest.h>

#include "sim/detector/detector_emulator.hpp"
#include "sim/detector/detector_model.hpp"
#include "synthetic.hpp"

namespace slammot::sim {
namespace {

using test::carAt;
using test::configFor;
using test::emptyFrame;
using test::gtFrame;

GroundTruthObject pedestrianAt(int id, double range_m, double azimuth_rad, int points) {
  GroundTruthObject o = carAt(id, range_m, azimuth_rad, points, 1.0, test::testEgoPose());
  o.cls = ObjectClass::kPedestrian;
  o.box_world.length_m = 0.5;
  o.box_world.width_m = 0.6;
  o.box_world.height_m = 1.75;
  return o;
}

TEST(ClassProfiles, PedestriansFollowTheirOwnRecallCurve) {
  DetectorConfig cfg = configFor("pointrcnn", 21);
  cfg.pedestrian_profile = detectorProfileByName("pointrcnn-pedestrian");
  cfg.profile.fp_rate_per_frame = 0.0;
  cfg.pedestrian_profile->fp_rate_per_frame = 0.0;
  cfg.random_miss_rate = 0.0;
  DetectorEmulator emu(cfg);
  // 30 points: well above the car curve's half point (8), near the pedestrian's (35).
  int hits = 0, n = 0, id = 0;
  for (int f = 0; f < 100; ++f) {
    std::vector<GroundTruthObject> objs;
    for (int j = 0; j < 20; ++j) objs.push_back(pedestrianAt(id++, 15.0 + j, 0.2 * j, 30));
    hits += static_cast<int>(emu.detect(emptyFrame(f), gtFrame(f, objs)).size());
    n += 20;
  }
  const double expected = detectionProbability(*cfg.pedestrian_profile, 30, 1.0, 20.0);
  const double car = detectionProbability(cfg.profile, 30, 1.0, 20.0);
  ASSERT_GT(car - expected, 0.2);  // the test tells the two curves apart
  EXPECT_NEAR(static_cast<double>(hits) / n, expected,
              4.0 * std::sqrt(expected * (1 - expected) / n));
}

TEST(ClassProfiles, ClassFalsePositivesComeOnTopOfTheUnchangedCarStream) {
  DetectorConfig base = configFor("pointrcnn", 22);
  DetectorConfig with = base;
  with.pedestrian_profile = detectorProfileByName("pointrcnn-pedestrian");
  with.cyclist_profile = detectorProfileByName("pointrcnn-cyclist");
  for (DetectorProfile* p : {&*with.pedestrian_profile, &*with.cyclist_profile})
    p->scope_half_width_m = 0.0;  // the whole fp annulus, so the count is the drawn rate
  DetectorEmulator a(base), b(with);
  int pedestrian_fps = 0, cyclist_fps = 0, frames = 300;
  for (int f = 0; f < frames; ++f) {
    std::vector<GroundTruthObject> objs;
    for (int i = 0; i < 5; ++i)
      objs.push_back(carAt(i, 10.0 + 5.0 * i, 0.4 * i, 200, 0.8, test::testEgoPose()));
    const auto da = a.detect(emptyFrame(f), gtFrame(f, objs));
    const auto db = b.detect(emptyFrame(f), gtFrame(f, objs));
    ASSERT_GE(db.size(), da.size());
    for (std::size_t k = 0; k < da.size(); ++k) {  // cars and car FPs: the same bits
      EXPECT_EQ(da[k].box_sensor.center_m, db[k].box_sensor.center_m);
      EXPECT_EQ(da[k].raw_score, db[k].raw_score);
    }
    for (std::size_t k = da.size(); k < db.size(); ++k) {
      EXPECT_EQ(b.lastSourceIds()[k], -1);
      pedestrian_fps += db[k].cls == ObjectClass::kPedestrian;
      cyclist_fps += db[k].cls == ObjectClass::kCyclist;
      if (db[k].cls == ObjectClass::kPedestrian) {
        EXPECT_LT(db[k].box_sensor.length_m, 1.3);
      }
    }
  }
  // The class rates are counted in the camera's view and drawn over the whole sweep.
  const auto perSweep = [](const DetectorProfile& p) {
    return p.fp_rate_per_frame * 360.0 / p.fp_rate_fov_deg;
  };
  EXPECT_NEAR(pedestrian_fps / double(frames), perSweep(*with.pedestrian_profile), 0.6);
  EXPECT_NEAR(cyclist_fps / double(frames), perSweep(*with.cyclist_profile), 0.4);
}

}  // namespace
}  // namespace slammot::sim
