// EgoDecoupling (joint.decouple_ego_below_speed_mps): a parked car seen with noise moves the
// joint ego estimate away from the odometry unless its track is decoupled; moving cars still
// inform the ego when only slow tracks are decoupled, once their tracks are old enough.

#include <vector>

#include <gtest/gtest.h>

#include "joint_ego_deviation.hpp"
#include "slammot/joint/joint_backend.hpp"
#include "synthetic_joint_sequence.hpp"

namespace slammot {
namespace {

using test::maxDeviationFromOdometry;

test::JointScenario scenarioWith(std::vector<test::ConstantVelocityObject> objects) {
  test::JointScenario s;
  s.frames = 60;
  s.step_bias << 0.0, 0.0, 0.0, 0.0, 0.0, 0.001;
  s.step_sigma << 0.01, 0.01, 0.0, 0.0, 0.0, 0.0005;
  s.reported_sigma << 0.03, 0.03, 0.01, 0.001, 0.001, 0.003;
  s.objects = std::move(objects);
  s.detection_confidence = 0.99;
  return s;
}

TEST(EgoDecoupling, ParkedCarsDoNotMoveTheEgoWhenDecoupled) {
  test::JointScenario s =
      scenarioWith({{{20.0, 5.0}, 0.0, 0.0}, {{40.0, -5.0}, 0.0, 0.0}, {{60.0, 5.0}, 0.0, 0.0}});
  s.detection_sigma_m = 0.02;  // two-point initialisation then reads well under 1 m/s
  const auto seq = test::makeJointSequence(s);
  JointConfig jc;
  jc.decouple_ego_below_speed_mps = 0.0;  // every track informs the ego
  jc.couple_ego_min_track_hits = 0;
  const double coupled = maxDeviationFromOdometry(jc, seq);
  jc.decouple_ego_below_speed_mps = 1.0;
  const double decoupled = maxDeviationFromOdometry(jc, seq);
  EXPECT_GT(coupled, 1e-3);    // the parked cars act as landmarks on the ego
  EXPECT_LT(decoupled, 1e-6);  // only the odometry is left on the ego
}

TEST(EgoDecoupling, MovingCarsStillInformTheEgo) {
  const auto seq =
      test::makeJointSequence(scenarioWith({{{15.0, 4.0}, 0.0, 12.0}, {{25.0, -4.0}, 0.0, 9.0}}));
  JointConfig jc;
  jc.decouple_ego_below_speed_mps = 1.0;
  EXPECT_GT(maxDeviationFromOdometry(jc, seq), 1e-3);
}

// joint.couple_ego_min_track_hits: a moving car informs the ego only once its track holds that
// many associated detections.
TEST(EgoDecoupling, YoungTracksDoNotMoveTheEgo) {
  const auto seq =
      test::makeJointSequence(scenarioWith({{{15.0, 4.0}, 0.0, 12.0}, {{25.0, -4.0}, 0.0, 9.0}}));
  const std::vector<test::JointSequenceFrame> first(seq.begin(), seq.begin() + 15);
  JointConfig jc;
  test::noCeilings(jc);
  jc.decouple_ego_below_speed_mps = 1.0;
  jc.couple_ego_min_track_hits = 0;
  EXPECT_GT(maxDeviationFromOdometry(jc, first), 1e-3);  // from their second detection on
  jc.couple_ego_min_track_hits = 20;
  EXPECT_LT(maxDeviationFromOdometry(jc, first), 1e-6);  // under 20 hits: odometry alone
  EXPECT_GT(maxDeviationFromOdometry(jc, seq), 1e-3);    // 60 frames: they inform it later
}

}  // namespace
}  // namespace slammot
