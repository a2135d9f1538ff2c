// Agreement with the reference evaluators (../shared/kitti/reference/EXPECTED.md): AB3DMOT's KITTI
// 3D devkit on AB3DMOT/PointRCNN results, and TrackEval's HOTA/CLEAR/Identity on the synthetic
// case. Files are parsed once per suite.

#include <gtest/gtest.h>

#include <memory>

#include "eval/metrics/kitti_evaluation.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

constexpr double kTol = 1e-3;  // one unit of the last printed digit

std::filesystem::path refDir() { return test::kittiDir() / "reference"; }

class Ab3dmotReference : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(test::kittiDir() / "label_02")) return;
    data_ = std::make_unique<KittiDataset>(
        loadKittiDataset(test::kittiDir(), refDir() / "ab3dmot_pointrcnn_val",
                         test::kittiDir() / "seqmaps" / "evaluate_tracking.seqmap.val"));
  }
  static void TearDownTestSuite() { data_.reset(); }

  static KittiClassReport run(KittiClass cls, double thr, bool sweep = false, bool hota = false) {
    KittiEvalConfig cfg;
    cfg.cls = cls;
    cfg.threshold = thr;
    cfg.sweep = sweep;
    cfg.hota = hota;
    return evaluateKittiClass(*data_, cfg);
  }

  static inline std::unique_ptr<KittiDataset> data_;
};

struct DevkitRow {
  KittiClass cls;
  double thr, mota, motp;
  long tp, fp, fn, ids, frag;
  double mt, ml;
};

void expectRow(const ClearMotResult& r, const DevkitRow& e) {
  EXPECT_NEAR(r.mota, e.mota, kTol);
  EXPECT_NEAR(r.motp, e.motp, kTol);
  EXPECT_EQ(r.tp, e.tp);
  EXPECT_EQ(r.fp, e.fp);
  EXPECT_EQ(r.fn, e.fn);
  EXPECT_EQ(r.idsw, e.ids);
  EXPECT_EQ(r.frag, e.frag);
  EXPECT_NEAR(r.mt_ratio, e.mt, kTol);
  EXPECT_NEAR(r.ml_ratio, e.ml, kTol);
}

TEST_F(Ab3dmotReference, AllBoxesTableMatchesDevkit) {
  SLAMMOT_REQUIRE_KITTI();
  using K = KittiClass;
  const DevkitRow rows[] = {
      {K::kCar, 0.25, 0.6996, 0.7778, 9715, 1898, 619, 0, 28, 0.784, 0.005},
      {K::kPedestrian, 0.25, -0.7087, 0.6568, 8796, 15401, 1249, 73, 175, 0.789, 0.021},
      {K::kCyclist, 0.25, -0.4458, 0.7551, 1383, 1924, 23, 2, 6, 1.000, 0.000},
      {K::kCar, 0.5, 0.6648, 0.7868, 9475, 2030, 779, 0, 64, 0.746, 0.016},
      {K::kPedestrian, 0.5, -0.8248, 0.6758, 8118, 15963, 1863, 33, 236, 0.662, 0.085},
      {K::kCyclist, 0.5, -0.4785, 0.7615, 1358, 1948, 44, 1, 11, 1.000, 0.000},
  };
  for (const auto& e : rows) {
    SCOPED_TRACE(std::string(toString(e.cls)) + " @ " + std::to_string(e.thr));
    expectRow(run(e.cls, e.thr).devkit, e);
  }
}

TEST_F(Ab3dmotReference, ScoreSweepMatchesAb3dmot) {
  SLAMMOT_REQUIRE_KITTI();
  struct Row {
    KittiClass cls;
    double samota, amota, amotp, best_mota, best_motp;
  };
  const Row rows[] = {{KittiClass::kCar, 0.9316, 0.4541, 0.7736, 0.8605, 0.7845},
                      {KittiClass::kPedestrian, 0.8077, 0.3232, 0.6180, 0.7069, 0.6670},
                      {KittiClass::kCyclist, 0.9192, 0.4652, 0.8172, 0.8375, 0.7605}};
  for (const auto& e : rows) {
    SCOPED_TRACE(std::string(toString(e.cls)));
    const KittiClassReport rep = run(e.cls, 0.25, true);
    ASSERT_TRUE(rep.sweep.has_value());
    const auto& s = *rep.sweep;
    EXPECT_NEAR(s.samota, e.samota, kTol);
    EXPECT_NEAR(s.amota, e.amota, kTol);
    EXPECT_NEAR(s.amotp, e.amotp, kTol);
    EXPECT_NEAR(s.best.mota, e.best_mota, kTol);
    EXPECT_NEAR(s.best.motp, e.best_motp, kTol);
    if (e.cls == KittiClass::kCar) {
      EXPECT_NEAR(s.best_threshold, 3.2407, 1e-4);
      EXPECT_EQ(s.best.tp, 9263);
      EXPECT_EQ(s.best.fp, 368);
      EXPECT_EQ(s.best.fn, 801);
      EXPECT_EQ(s.best.idsw, 0);
      EXPECT_EQ(s.best.frag, 14);
      EXPECT_NEAR(s.best.recall, 0.9204, kTol);
      EXPECT_NEAR(s.best.precision, 0.9618, kTol);
    }
  }
}

// EXPECTED.md asks for 1 point; with TrackEval's own KITTI rules (2D height filter included) and
// its CLEAR/Identity threshold at 0.25 every printed digit agrees, so the test holds to 0.001.
TEST_F(Ab3dmotReference, HotaMatchesTrackEval) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiClassReport rep = run(KittiClass::kCar, 0.25, false, true);
  EXPECT_NEAR(100 * rep.hota.hota_mean, 63.057, kTol);
  EXPECT_NEAR(100 * rep.hota.deta_mean, 56.811, kTol);
  EXPECT_NEAR(100 * rep.hota.assa_mean, 70.843, kTol);
  EXPECT_NEAR(100 * rep.hota.detre_mean, 73.131, kTol);
  EXPECT_NEAR(100 * rep.hota.detpr_mean, 63.631, kTol);
  EXPECT_NEAR(100 * rep.hota.loca_mean, 81.727, kTol);
  EXPECT_NEAR(100 * rep.identity.idf1, 80.204, kTol);
}

// TrackEval on the synthetic sequence: 3D IoU, CLEAR threshold 0.25, class car.
KittiClassReport runSynthetic(const std::string& tracker) {
  const auto root = refDir() / "synthetic";
  const KittiDataset data = loadKittiDataset(root / "gt", root / tracker,
                                             root / "gt" / "evaluate_tracking.seqmap.training");
  KittiEvalConfig cfg;
  cfg.cls = KittiClass::kCar;
  cfg.threshold = 0.25;
  return evaluateKittiClass(data, cfg);
}

// Counts, MOTA and IDF1 agree exactly. The similarity-weighted figures do not: here every GT/track
// pair has the same height and y, so top and bottom faces are coplanar, and the reference's 3D IoU
// departs from the exact value there (on the real data, where that never happens, all HOTA digits
// agree). The exact figures (HOTA 75.367, DetA 80.525, AssA 70.651, LocA 90.661, MOTP 89.676) were
// checked with an independent polygon-clipping IoU in Python; they must stay within 1.2 points of
// the reference's.
TEST(SyntheticReference, NoisyTrackerMatchesTrackEval) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiClassReport rep = runSynthetic("noisy");
  const ClearMotResult& c = rep.trackeval_clear;
  EXPECT_NEAR(100 * c.mota, 88.333, kTol);
  EXPECT_NEAR(100 * rep.identity.idf1, 78.333, kTol);
  EXPECT_EQ(c.tp, 57);
  EXPECT_EQ(c.fn, 3);
  EXPECT_EQ(c.fp, 3);
  EXPECT_EQ(c.idsw, 1);
  EXPECT_EQ(c.frag, 1);
  EXPECT_EQ(c.mt, 3);
  EXPECT_NEAR(100 * c.motp, 89.676, kTol);
  EXPECT_NEAR(100 * rep.hota.hota_mean, 75.367, kTol);
  EXPECT_NEAR(100 * rep.hota.deta_mean, 80.525, kTol);
  EXPECT_NEAR(100 * rep.hota.assa_mean, 70.651, kTol);
  EXPECT_NEAR(100 * rep.hota.loca_mean, 90.661, kTol);
  EXPECT_NEAR(100 * c.motp, 89.679, 1.2);
  EXPECT_NEAR(100 * rep.hota.hota_mean, 74.393, 1.2);
  EXPECT_NEAR(100 * rep.hota.deta_mean, 79.712, 1.2);
  EXPECT_NEAR(100 * rep.hota.assa_mean, 69.482, 1.2);
  EXPECT_NEAR(100 * rep.hota.loca_mean, 90.854, 1.2);
  // The devkit's view of the same run: one switch, one fragmentation, three misses, three FPs.
  EXPECT_EQ(rep.devkit.idsw, 1);
  EXPECT_EQ(rep.devkit.fn, 3);
  EXPECT_EQ(rep.devkit.fp, 3);
}

TEST(SyntheticReference, OracleScoresPerfect) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiClassReport rep = runSynthetic("oracle");
  EXPECT_NEAR(rep.hota.hota_mean, 1.0, 1e-9);
  EXPECT_NEAR(rep.hota.deta_mean, 1.0, 1e-9);
  EXPECT_NEAR(rep.hota.assa_mean, 1.0, 1e-9);
  EXPECT_NEAR(rep.hota.loca_mean, 1.0, 1e-6);
  EXPECT_NEAR(rep.trackeval_clear.mota, 1.0, 1e-12);
  EXPECT_NEAR(rep.trackeval_clear.motp, 1.0, 1e-6);
  EXPECT_NEAR(rep.identity.idf1, 1.0, 1e-12);
  EXPECT_EQ(rep.trackeval_clear.tp, 60);
  EXPECT_EQ(rep.trackeval_clear.fp, 0);
  EXPECT_EQ(rep.trackeval_clear.fn, 0);
  EXPECT_EQ(rep.trackeval_clear.idsw, 0);
  EXPECT_EQ(rep.trackeval_clear.mt, 3);
  EXPECT_EQ(rep.devkit.idsw, 0);
  EXPECT_NEAR(rep.devkit.mota, 1.0, 1e-12);
}

}  // namespace
}  // namespace slammot::eval
