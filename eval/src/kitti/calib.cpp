#include "eval/kitti/calib.hpp"

#include <cstdio>
#include <map>

#include "eval/kitti/parse_error.hpp"
#include "eval/kitti/plausibility.hpp"
#include "eval/run_paths.hpp"
#include "slammot/core/conversions.hpp"
#include "text_table.hpp"

namespace slammot::eval {

namespace {

enum class CalibKey { kIgnoredProjection, kP2, kRRect, kTrVeloCam, kTrImuVelo };

struct KeySpec {
  CalibKey key;
  int count;
  const char* canonical;
};

const std::map<std::string_view, KeySpec>& keyTable() {
  static const std::map<std::string_view, KeySpec> table = {
      {"P0", {CalibKey::kIgnoredProjection, 12, "P0"}},
      {"P1", {CalibKey::kIgnoredProjection, 12, "P1"}},
      {"P2", {CalibKey::kP2, 12, "P2"}},
      {"P3", {CalibKey::kIgnoredProjection, 12, "P3"}},
      {"R_rect", {CalibKey::kRRect, 9, "R_rect"}},
      {"R0_rect", {CalibKey::kRRect, 9, "R_rect"}},
      {"Tr_velo_cam", {CalibKey::kTrVeloCam, 12, "Tr_velo_cam"}},
      {"Tr_velo_to_cam", {CalibKey::kTrVeloCam, 12, "Tr_velo_cam"}},
      {"Tr_imu_velo", {CalibKey::kTrImuVelo, 12, "Tr_imu_velo"}},
      {"Tr_imu_to_velo", {CalibKey::kTrImuVelo, 12, "Tr_imu_velo"}},
  };
  return table;
}

template <int R, int C>
Eigen::Matrix<double, R, C> rowMajor(const kitti_detail::TextTable& t) {
  Eigen::Matrix<double, R, C> m;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) m(r, c) = t.number(static_cast<std::size_t>(1 + r * C + c));
  return m;
}

using plausibility::Quantity;

// A zero or sheared extrinsic parses fine and then silently moves every box (an all-zero
// Tr_velo_cam gives zero tracks); a rigid transform is the only plausible value.
void checkRigid(const kitti_detail::TextTable& t, const Eigen::Matrix<double, 3, 4>& T,
                const char* key) {
  if (const auto why = plausibility::rotationViolation(T.leftCols<3>()))
    t.failAt(1, std::string(key) + ": " + *why);
  for (int r = 0; r < 3; ++r) {
    t.checkPlausible(static_cast<std::size_t>(1 + r * 4 + 3), Quantity::kExtrinsicTranslation,
                     (std::string(key) + " translation").c_str(), T(r, 3));
  }
}

void checkProjection(const kitti_detail::TextTable& t, const Eigen::Matrix<double, 3, 4>& P,
                     const char* key) {
  t.checkPlausible(1, Quantity::kFocalLength, (std::string(key) + " fx").c_str(), P(0, 0));
  t.checkPlausible(6, Quantity::kFocalLength, (std::string(key) + " fy").c_str(), P(1, 1));
}

void readKey(const kitti_detail::TextTable& t, const KeySpec& spec, KittiCalib& calib) {
  switch (spec.key) {
    case CalibKey::kIgnoredProjection: rowMajor<3, 4>(t); break;  // validated, not kept
    case CalibKey::kP2:
      calib.P2 = rowMajor<3, 4>(t);
      checkProjection(t, calib.P2, "P2");
      break;
    case CalibKey::kRRect:
      calib.R_rect = rowMajor<3, 3>(t);
      if (const auto why = plausibility::rotationViolation(calib.R_rect))
        t.failAt(1, "R_rect: " + *why);
      break;
    case CalibKey::kTrVeloCam:
      calib.Tr_velo_cam = rowMajor<3, 4>(t);
      checkRigid(t, calib.Tr_velo_cam, "Tr_velo_cam");
      break;
    case CalibKey::kTrImuVelo:
      calib.Tr_imu_velo = rowMajor<3, 4>(t);
      // All zero is how formatKittiCalib writes "absent" (hasImuToVelo); anything else is rigid.
      if (!calib.Tr_imu_velo.isZero(0.0)) checkRigid(t, calib.Tr_imu_velo, "Tr_imu_velo");
      break;
  }
}

template <typename M>
void appendRow(std::string& out, const char* key, const M& m) {
  out += key;
  char buf[32];
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c) {
      std::snprintf(buf, sizeof(buf), " %.12e", m(r, c));
      out += buf;
    }
  }
  out += '\n';
}

}  // namespace

KittiCalib parseKittiCalib(std::string_view text, const std::string& source) {
  kitti_detail::TextTable t(text, source);
  if (t.blank()) throw KittiParseError(source, 1, 1, "empty calibration file");
  KittiCalib calib;
  std::map<std::string, int> seen;  // canonical key -> line
  while (t.next()) {
    std::string_view name = t.token(0).text;
    if (!name.empty() && name.back() == ':') name.remove_suffix(1);
    const auto it = keyTable().find(name);
    if (it == keyTable().end())
      t.failAt(0, "unknown calibration key '" + std::string(t.token(0).text) + "'");
    const KeySpec& spec = it->second;
    const auto [prev, fresh] = seen.emplace(spec.canonical, t.line());
    if (!fresh)
      t.failAt(0, "key " + std::string(spec.canonical) + " repeated (first on line " +
                      std::to_string(prev->second) + ")");
    t.expectColumns(static_cast<std::size_t>(spec.count) + 1, spec.canonical);
    readKey(t, spec, calib);
  }
  for (const char* required : {"P2", "R_rect", "Tr_velo_cam"}) {
    if (!seen.count(required))
      throw KittiParseError(source, 0, 0, std::string("missing calibration key ") + required);
  }
  return calib;
}

KittiCalib readKittiCalib(const std::filesystem::path& path) {
  return parseKittiCalib(kitti_detail::readFileBytes(path), path.string());
}

std::string formatKittiCalib(const KittiCalib& calib) {
  std::string out;
  appendRow(out, "P2:", calib.P2);
  appendRow(out, "R_rect", calib.R_rect);
  appendRow(out, "Tr_velo_cam", calib.Tr_velo_cam);
  appendRow(out, "Tr_imu_velo", calib.Tr_imu_velo);
  return out;
}

void writeKittiCalib(const std::filesystem::path& path, const KittiCalib& calib) {
  writeFileAtomic(path, formatKittiCalib(calib));
}

Eigen::Affine3d rectFromVelo(const KittiCalib& calib) {
  return kittiRectFromVelo(calib.R_rect, calib.Tr_velo_cam);
}

bool hasImuToVelo(const KittiCalib& calib) { return !calib.Tr_imu_velo.isZero(0.0); }

}  // namespace slammot::eval
