// Box noise of the detector emulator: ray geometry, range and occlusion growth, AR(1) correlation,
// size and yaw errors, occlusion bias.

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "sim/detector/detector_model.hpp"
#include "slammot/core/angles.hpp"
#include "synthetic.hpp"

namespace slammot::sim {
namespace {

using test::carAt;
using test::emptyFrame;
using test::gtFrame;

struct Errors {
  std::vector<double> along, across, z, length, width, yaw;
};

double stdDev(const std::vector<double>& v) {
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}
double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

/// Errors of `draws` independent objects (fresh ids) at `range_m`, spread in azimuth.
Errors errorsAt(const DetectorConfig& cfg, double range_m, double visible_fraction, int draws) {
  DetectorConfig c = cfg;
  c.profile.fp_rate_per_frame = 0.0;
  DetectorEmulator emu(c);
  Errors e;
  int id = 0;
  for (int k = 0; k < draws; k += 40) {
    std::vector<GroundTruthObject> objs;
    for (int j = 0; j < 40; ++j)
      objs.push_back(
          carAt(id++, range_m, 0.157 * j, 5000, visible_fraction, test::testEgoPose(), 0.1 * j));
    const GroundTruthFrame gt = gtFrame(0, objs);
    const auto dets = emu.detect(emptyFrame(0), gt);
    for (std::size_t i = 0; i < dets.size(); ++i) {
      const Box3 g =
          test::sensorBox(gt, objs[static_cast<std::size_t>(emu.lastSourceIds()[i] - (id - 40))]);
      const Box3& d = dets[i].box_sensor;
      const Eigen::Vector2d u = g.center_m.head<2>().normalized();
      const Eigen::Vector2d err = (d.center_m - g.center_m).head<2>();
      e.along.push_back(err.dot(u));
      e.across.push_back(err.dot(Eigen::Vector2d(-u.y(), u.x())));
      e.z.push_back(d.center_m.z() - g.center_m.z());
      e.length.push_back(d.length_m - g.length_m);
      e.width.push_back(d.width_m - g.width_m);
      e.yaw.push_back(angleDiff(d.yaw_rad, g.yaw_rad));
    }
  }
  return e;
}

TEST(DetectorNoise, AlongRayExceedsAcrossRayAndMatchesTheModel) {
  for (const auto& name : detectorProfileNames()) {
    const DetectorConfig cfg = test::configFor(name, 41);
    const Errors e = errorsAt(cfg, 35.0, 1.0, 4000);
    ASSERT_GT(e.along.size(), 3000u);
    const CenterSigmas s = centerSigmas(cfg.profile, 35.0, 1.0);
    EXPECT_GT(stdDev(e.along), 1.3 * stdDev(e.across)) << name;
    EXPECT_NEAR(stdDev(e.along), s.along_m, 0.1 * s.along_m) << name;
    EXPECT_NEAR(stdDev(e.across), s.across_m, 0.1 * s.across_m) << name;
    EXPECT_NEAR(stdDev(e.z), s.z_m, 0.1 * s.z_m) << name;
    EXPECT_NEAR(mean(e.along), 0.0,
                4.0 * s.along_m / std::sqrt(e.along.size()));  // unbiased when visible
  }
}

TEST(DetectorNoise, StdGrowsWithRangeAndOcclusion) {
  const DetectorConfig cfg = test::configFor("pvrcnn", 42);
  const Errors near = errorsAt(cfg, 10.0, 1.0, 2000);
  const Errors far = errorsAt(cfg, 50.0, 1.0, 2000);
  const Errors hidden = errorsAt(cfg, 10.0, 0.55, 2000);  // above the bias threshold: noise only
  EXPECT_GT(stdDev(far.along), 1.8 * stdDev(near.along));
  EXPECT_GT(stdDev(far.across), 1.3 * stdDev(near.across));
  EXPECT_GT(stdDev(far.length), 1.2 * stdDev(near.length));
  EXPECT_GT(stdDev(hidden.along), 1.25 * stdDev(near.along));
  EXPECT_GT(stdDev(hidden.across), 1.25 * stdDev(near.across));
}

TEST(DetectorNoise, LengthNoiseExceedsWidthAndHeight) {
  const Errors e = errorsAt(test::configFor("pointrcnn", 43), 25.0, 1.0, 3000);
  EXPECT_GT(stdDev(e.length), 1.8 * stdDev(e.width));
  EXPECT_GT(stdDev(e.length), 1.8 * stdDev(e.z));
}

TEST(DetectorNoise, SmallYawNoisePlusOccasionalPiFlips) {
  DetectorConfig cfg = test::configFor("second", 44);
  cfg.profile.yaw_flip_rate = 0.05;
  const Errors e = errorsAt(cfg, 20.0, 1.0, 6000);
  std::vector<double> small;
  int flips = 0;
  for (double d : e.yaw) {
    if (std::abs(d) > 1.5) {
      ++flips;
      EXPECT_NEAR(std::abs(d), M_PI, 0.3);
    } else {
      small.push_back(d);
    }
  }
  const double n = static_cast<double>(e.yaw.size());
  EXPECT_NEAR(flips / n, 0.05, 4.0 * std::sqrt(0.05 * 0.95 / n));
  EXPECT_NEAR(stdDev(small), yawSigma(cfg.profile, 20.0, 1.0),
              0.15 * yawSigma(cfg.profile, 20.0, 1.0));
  EXPECT_LT(stdDev(small), 0.1);
}

// The same objects over consecutive frames: centre errors follow AR(1), not fresh draws.
TEST(DetectorNoise, CentreErrorIsCorrelatedFrameToFrame) {
  for (const auto& name : detectorProfileNames()) {
    DetectorConfig cfg = test::configFor(name, 45);
    cfg.profile.fp_rate_per_frame = 0.0;
    DetectorEmulator emu(cfg);
    const int n_obj = 20;
    std::vector<std::vector<double>> err(n_obj, std::vector<double>(300, NAN));
    for (int f = 0; f < 300; ++f) {
      std::vector<GroundTruthObject> objs;
      for (int i = 0; i < n_obj; ++i)
        objs.push_back(carAt(i, 12.0 + 2.0 * i, 0.3 * i, 3000, 1.0, test::testEgoPose()));
      const GroundTruthFrame gt = gtFrame(f, objs);
      const auto dets = emu.detect(emptyFrame(f), gt);
      for (std::size_t j = 0; j < dets.size(); ++j) {
        const int i = emu.lastSourceIds()[j];
        const Box3 g = test::sensorBox(gt, objs[static_cast<std::size_t>(i)]);
        err[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] =
            (dets[j].box_sensor.center_m - g.center_m)
                .head<2>()
                .dot(g.center_m.head<2>().normalized());
      }
    }
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (const auto& e : err) {
      double m = 0.0;
      int c = 0;
      for (double x : e)
        if (!std::isnan(x)) {
          m += x;
          ++c;
        }
      m /= c;
      for (std::size_t f = 0; f + 1 < e.size(); ++f) {
        if (std::isnan(e[f]) || std::isnan(e[f + 1])) continue;
        sxy += (e[f] - m) * (e[f + 1] - m);
        sxx += (e[f] - m) * (e[f] - m);
        syy += (e[f + 1] - m) * (e[f + 1] - m);
      }
    }
    const double r = sxy / std::sqrt(sxx * syy);
    EXPECT_GT(r, 0.5) << name;
    EXPECT_LT(r, 0.95) << name;  // still moves: not a constant offset
  }
}

// Heavily occluded: the box centre is pulled toward the returns the sensor actually got.
TEST(DetectorNoise, HeavyOcclusionBiasesTowardTheVisibleFaces) {
  DetectorConfig cfg = test::configFor("pvrcnn", 46);
  cfg.profile.fp_rate_per_frame = 0.0;
  DetectorEmulator emu(cfg);
  const Eigen::Isometry3d T = test::testEgoPose();
  Eigen::Vector2d mean_err_hits = Eigen::Vector2d::Zero(),
                  mean_err_nohits = Eigen::Vector2d::Zero();
  int n_hits = 0, n_nohits = 0;
  for (int f = 0; f < 600; ++f) {
    const GroundTruthObject o = carAt(1000 + f, 15.0, 0.0, 400, 0.1, T, 0.0);
    GroundTruthFrame gt = gtFrame(f, {o});
    Frame frame = emptyFrame(f);
    // Returns only on the left-rear corner region of the car (y > 0 side, near face).
    for (int i = 0; i < 30; ++i) {
      frame.points.xyz_m.emplace_back(13.1f, 0.3f + 0.015f * i, -1.2f);
      gt.point_hit_id.push_back(1000 + f);
    }
    auto dets = emu.detect(frame, gt);
    if (!dets.empty()) {
      mean_err_hits += (dets[0].box_sensor.center_m - test::sensorBox(gt, o).center_m).head<2>();
      ++n_hits;
    }
    gt.point_hit_id.clear();
    frame.points.clear();
    GroundTruthObject o2 = o;
    o2.id = 5000 + f;
    gt.objects = {o2};
    dets = emu.detect(frame, gt);
    if (!dets.empty()) {
      mean_err_nohits += (dets[0].box_sensor.center_m - test::sensorBox(gt, o2).center_m).head<2>();
      ++n_nohits;
    }
  }
  ASSERT_GT(n_hits, 300);
  mean_err_hits /= n_hits;
  mean_err_nohits /= n_nohits;
  // Pull = 0.5 * (1 - 0.1 / 0.5) = 0.4 of the way to the centroid (13.1, 0.52) from (15, 0).
  EXPECT_NEAR(mean_err_hits.x(), 0.4 * -1.9, 0.08);
  EXPECT_NEAR(mean_err_hits.y(), 0.4 * 0.52, 0.05);
  // Without returns, toward the sensor along the ray.
  EXPECT_LT(mean_err_nohits.x(), -0.2);
  EXPECT_NEAR(mean_err_nohits.y(), 0.0, 0.05);
}

}  // namespace
}  // namespace slammot::sim
