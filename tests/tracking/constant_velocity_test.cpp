// The constant-velocity reading of the velocity block (ClassModel::constant_velocity_motion): a
// box that slides sideways to its heading, as a parked car does across the sensor frame of an ego
// whose motion is unknown, or a pedestrian side-stepping. CTRV can move it only by its position
// random walk; the holonomic model predicts it.

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "slammot/core/angles.hpp"
#include "slammot/tracking/tracker.hpp"
#include "synthetic_stream.hpp"

namespace slammot {
namespace {

using test::SyntheticTarget;

struct SlideRun {
  double mean_error_m = 0.0;
  int updated = 0;
  int reported = 0;
  std::set<int> ids;
  double last_speed_mps = 0.0;
};

/// Two parked cars side by side 5 m apart (heading +x), both drifting at 7 m/s in -y: what a
/// 25 km/h ego driving along +y sees without its poses.
SlideRun slideSideways(bool constant_velocity) {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  cfg.classes.car.constant_velocity_motion = constant_velocity;
  SyntheticTarget a{[](double t) { return test::carBox(12.0, 20.0 - 7.0 * t, 0.0); }};
  SyntheticTarget b{[](double t) { return test::carBox(12.0, 25.0 - 7.0 * t, 0.0); }};
  a.confidence = b.confidence = 0.95;
  Tracker tracker(cfg);
  std::mt19937 rng(11);
  SlideRun r;
  double sum = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double t = 0.1 * k;
    const auto out = tracker.update(
        test::detectTargets({a, b}, k, 0.1, Eigen::Isometry3d::Identity(), rng, 0.08),
        Eigen::Isometry3d::Identity(), t);
    if (k < 5) continue;
    for (const TrackOutput& o : out) {
      const double ea = (o.box_world.center_m - a.box_world(t).center_m).head<2>().norm();
      const double eb = (o.box_world.center_m - b.box_world(t).center_m).head<2>().norm();
      sum += std::min(ea, eb);
      ++r.reported;
      r.updated += o.updated;
      r.ids.insert(o.id);
      r.last_speed_mps = std::abs(o.speed_mps);
      const double yaw_err = std::abs(angleDiff(o.box_world.yaw_rad, 0.0));
      EXPECT_LT(std::min(yaw_err, M_PI - yaw_err), 0.15)
          << "frame " << k;  // a box flipped by pi is the same box
    }
  }
  r.mean_error_m = sum / std::max(r.reported, 1);
  return r;
}

TEST(ConstantVelocityMotion, FollowsABoxSlidingSidewaysToItsHeading) {
  const SlideRun cv = slideSideways(true);
  EXPECT_EQ(cv.reported, 2 * 35);  // both cars, every frame after confirmation
  EXPECT_EQ(cv.updated, cv.reported);
  EXPECT_EQ(cv.ids.size(), 2u);
  EXPECT_LT(cv.mean_error_m, 0.12);
  // Speed along the heading: the motion is across it.
  EXPECT_LT(cv.last_speed_mps, 1.0);

  const SlideRun ctrv = slideSideways(false);
  EXPECT_GT(ctrv.mean_error_m, 2.0 * cv.mean_error_m)
      << "CTRV moves the box only by its position random walk";
}

}  // namespace
}  // namespace slammot
