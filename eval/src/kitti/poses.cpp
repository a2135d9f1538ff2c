#include "eval/kitti/poses.hpp"

#include <cstdio>

#include <Eigen/SVD>

#include "eval/kitti/parse_error.hpp"
#include "eval/kitti/plausibility.hpp"
#include "eval/run_paths.hpp"
#include "text_table.hpp"

namespace slammot::eval {

Eigen::Isometry3d nearestIsometry(const Eigen::Affine3d& T) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(T.linear(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0.0) {
    Eigen::Matrix3d U = svd.matrixU();
    U.col(2) *= -1.0;
    R = U * svd.matrixV().transpose();
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = R;
  out.translation() = T.translation();
  return out;
}

namespace {

// A pose 1e300 m away (or a 1 km jump between frames) is finite but no vehicle's motion; the
// shared plausibility table bounds each translation and each step.
void checkTranslation(const kitti_detail::TextTable& t, const Eigen::Affine3d& T,
                      const Eigen::Isometry3d* previous) {
  using plausibility::Quantity;
  static const char* const kNames[3] = {"translation x", "translation y", "translation z"};
  for (int r = 0; r < 3; ++r)
    t.checkPlausible(static_cast<std::size_t>(r * 4 + 3), Quantity::kPoseTranslation, kNames[r],
                     T.translation()[r]);
  if (previous) {
    const double step = (T.translation() - previous->translation()).norm();
    t.checkPlausible(3, Quantity::kPoseStep, "step from the previous pose", step);
  }
}

}  // namespace

std::vector<Eigen::Isometry3d> parseKittiPoses(std::string_view text, const std::string& source) {
  kitti_detail::TextTable t(text, source);
  if (t.blank()) throw KittiParseError(source, 1, 1, "empty pose file");
  std::vector<Eigen::Isometry3d> poses;
  while (t.next()) {
    t.expectColumns(12, "pose");
    Eigen::Affine3d T = Eigen::Affine3d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) T.matrix()(r, c) = t.number(static_cast<std::size_t>(r * 4 + c));
    if (const auto why = plausibility::rotationViolation(T.linear())) t.failAt(0, *why);
    checkTranslation(t, T, poses.empty() ? nullptr : &poses.back());
    poses.push_back(nearestIsometry(T));
  }
  return poses;
}

std::vector<Eigen::Isometry3d> readKittiPoses(const std::filesystem::path& path) {
  return parseKittiPoses(kitti_detail::readFileBytes(path), path.string());
}

std::string formatKittiPoses(const std::vector<Eigen::Isometry3d>& poses) {
  std::string out;
  char buf[32];
  for (const auto& T : poses) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        std::snprintf(buf, sizeof(buf), r + c == 0 ? "%.9e" : " %.9e", T.matrix()(r, c));
        out += buf;
      }
    }
    out += '\n';
  }
  return out;
}

void writeKittiPoses(const std::filesystem::path& path,
                     const std::vector<Eigen::Isometry3d>& poses) {
  writeFileAtomic(path, formatKittiPoses(poses));
}

std::vector<Eigen::Isometry3d> posesOfMountedSensor(const std::vector<Eigen::Isometry3d>& T_b0_bi,
                                                    const Eigen::Affine3d& T_b_a) {
  const Eigen::Affine3d T_a_b = T_b_a.inverse(Eigen::Affine);
  std::vector<Eigen::Isometry3d> out;
  out.reserve(T_b0_bi.size());
  for (const auto& T : T_b0_bi) {
    const Eigen::Affine3d T_b0_bi_affine(T.matrix());
    out.push_back(nearestIsometry(T_a_b * T_b0_bi_affine * T_b_a));
  }
  return out;
}

Trajectory toTrajectory(const std::vector<Eigen::Isometry3d>& poses, double frame_period_s) {
  Trajectory traj;
  traj.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    traj.push_back({static_cast<double>(i) * frame_period_s, poses[i]});
  return traj;
}

}  // namespace slammot::eval
