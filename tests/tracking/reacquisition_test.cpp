// Re-acquisition after a long gap (TrackerConfig::reacquire_min_misses, the coast-dependent gate
// caps of prediction_gate.hpp): a car that brakes for a red light while it is not seen ends metres
// behind the prediction; the track must take it back with its identity and its box on the car.

#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "slammot/tracking/prediction_gate.hpp"
#include "slammot/tracking/tracker.hpp"
#include "synthetic_stream.hpp"

namespace slammot {
namespace {

/// 12 m/s along +x; from t = 2 s it brakes at 4.5 m/s^2 (SUMO's default decel) to a stop.
Box3 brakingCar(double t) {
  const double v0 = 12.0, a = 4.5, t_brake = 2.0;
  const double tb = std::clamp(t - t_brake, 0.0, v0 / a);
  const double x = v0 * std::min(t, t_brake) + v0 * tb - 0.5 * a * tb * tb;
  return test::carBox(-20.0 + x, 8.0, 0.0);
}

struct GapOutcome {
  std::set<int> ids;         ///< Ids reported on the car (confirmed frames only).
  double max_error_m = 0.0;  ///< Worst box centre error once re-acquired.
};

/// Seen for 2 s, unseen for 12 frames (1.2 s) from the start of braking, then seen again.
GapOutcome runGap(const TrackerConfig& cfg) {
  test::SyntheticTarget car{brakingCar};
  car.confidence = 0.9;
  car.visible = [](int k) { return k < 20 || k >= 32; };
  Tracker tracker(cfg);
  std::mt19937 rng(3);
  GapOutcome o;
  for (int k = 0; k < 45; ++k) {
    const double t = 0.1 * k;
    const auto out =
        tracker.update(test::detectTargets({car}, k, 0.1, Eigen::Isometry3d::Identity(), rng),
                       Eigen::Isometry3d::Identity(), t);
    const int id = test::nearestTrackId(out, brakingCar(t), 3.0);
    if (k >= 3 && (k < 20 || k >= 32)) o.ids.insert(id);
    if (k >= 32) {
      double err = 1e9;
      for (const TrackOutput& tr : out)
        err = std::min(err, (tr.box_world.center_m - brakingCar(t).center_m).norm());
      o.max_error_m = std::max(o.max_error_m, err);
    }
  }
  return o;
}

TEST(Reacquisition, ABrakingCarKeepsItsIdentityAcrossATwelveFrameGap) {
  for (auto m : {TrackerMethod::kConf, TrackerMethod::kConfPred}) {
    const GapOutcome o = runGap(trackerConfigFor(m));
    EXPECT_EQ(o.ids, std::set<int>{1}) << toString(m);  // -1 would be a frame without a track on it
    EXPECT_LT(o.max_error_m, 0.5) << toString(m);
  }
}

TEST(Reacquisition, WithoutReseatingTheBoxTrailsTheCar) {
  // The window's nodes are all predictions after the gap and its anchor is held: the solve
  // cannot bring the state back to the car, whose box then misses it.
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  cfg.lifecycle.reacquire_min_misses = 0;
  EXPECT_GT(runGap(cfg).max_error_m, 1.0);
}

/// Speed of the track after a parked car, seen for 1 s, unseen for 5 frames, is re-acquired on a
/// detection 2 m on (the next car of a row, or a box that slid with the viewpoint).
double speedAfterAHop(const TrackerConfig& cfg) {
  Tracker tracker(cfg);
  std::mt19937 rng(4);
  std::vector<TrackOutput> out;
  for (int k = 0; k < 16; ++k) {
    test::SyntheticTarget parked{
        [k](double) { return test::carBox(k < 15 ? 10.0 : 12.0, 6.0, 0.0); }};
    parked.confidence = 0.9;
    parked.visible = [](int f) { return f < 10 || f == 15; };
    out = tracker.update(
        test::detectTargets({parked}, k, 0.1, Eigen::Isometry3d::Identity(), rng, 0.02),
        Eigen::Isometry3d::Identity(), 0.1 * k);
  }
  return out.size() == 1 ? std::abs(out[0].speed_mps) : -1.0;
}

TEST(Reacquisition, TheReseatedSpeedChangeIsBounded) {
  TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  // 2 m over the 0.6 s chord from a standstill: the constant-acceleration end speed is 6.7 m/s.
  EXPECT_LE(speedAfterAHop(cfg), cfg.lifecycle.reacquire_max_accel_mps2 * 0.6 + 1e-9);
  EXPECT_GE(speedAfterAHop(cfg), 0.0);  // still tracked
  cfg.lifecycle.reacquire_max_accel_mps2 = 100.0;
  EXPECT_GT(speedAfterAHop(cfg), 5.0);
}

TEST(Reacquisition, TheGateCapGrowsWithTheCoast) {
  const TrackerConfig cfg = trackerConfigFor(TrackerMethod::kConf);
  const GateSigmaCaps fresh = gateSigmaCaps(cfg.classes.car, 0.1);
  const GateSigmaCaps coasted = gateSigmaCaps(cfg.classes.car, 1.3);
  EXPECT_NEAR(fresh.along_m, cfg.classes.car.prediction_gate_max_sigma_m, 0.01);
  // 1.3 s: a_sigma tau^2 / 2 on top of the base cap.
  EXPECT_NEAR(coasted.along_m,
              cfg.classes.car.prediction_gate_max_sigma_m +
                  cfg.classes.car.prediction_gate_accel_along_mps2 * 0.845,
              1e-12);
  EXPECT_GT(coasted.along_m, coasted.across_m);
}

}  // namespace
}  // namespace slammot
