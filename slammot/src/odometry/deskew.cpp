#include "slammot/odometry/deskew.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace slammot {

void deskewPoints(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
                  const std::vector<float>& time_offset_s, const Vector6d& twist_per_s,
                  double reference_offset_s, std::vector<Eigen::Vector3f>* out,
                  const Eigen::Isometry3d& T_out_ref, int stride) {
  const std::size_t step = static_cast<std::size_t>(std::max(1, stride));
  out->resize((idx.size() + step - 1) / step);
  const Eigen::Matrix3f R_out = T_out_ref.linear().cast<float>();
  const Eigen::Vector3f t_out = T_out_ref.translation().cast<float>();
  const bool have_times = time_offset_s.size() == points.size() && !time_offset_s.empty();
  if (!have_times || !twist_per_s.allFinite() || twist_per_s.isZero(0.0)) {
    for (std::size_t k = 0, o = 0; k < idx.size(); k += step, ++o) {
      (*out)[o] = R_out * points[static_cast<std::size_t>(idx[k])] + t_out;
    }
    return;
  }
  float t_min = 0.0f;
  float t_max = 0.0f;
  bool first = true;
  for (const int i : idx) {
    const float t = time_offset_s[static_cast<std::size_t>(i)];
    if (!std::isfinite(t)) continue;
    t_min = first ? t : std::min(t_min, t);
    t_max = first ? t : std::max(t_max, t);
    first = false;
  }
  constexpr double kBin_s = 1e-4;
  const int bins = std::clamp(static_cast<int>(std::ceil((t_max - t_min) / kBin_s)), 1, 100000);
  std::vector<Eigen::Matrix3f> rotations(static_cast<std::size_t>(bins));
  std::vector<Eigen::Vector3f> translations(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    const double t = t_min + (b + 0.5) * kBin_s;
    const Eigen::Isometry3d T_out_t = T_out_ref * expSE3(twist_per_s * (t - reference_offset_s));
    rotations[static_cast<std::size_t>(b)] = T_out_t.linear().cast<float>();
    translations[static_cast<std::size_t>(b)] = T_out_t.translation().cast<float>();
  }
  // Each output depends on its own input only: a parallel loop gives the same bits.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out->size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t o = range.begin(); o != range.end(); ++o) {
                        const std::size_t i = static_cast<std::size_t>(idx[o * step]);
                        const float t = time_offset_s[i];
                        // A point without a usable time is taken as fired at the reference time.
                        if (!std::isfinite(t)) {
                          (*out)[o] = R_out * points[i] + t_out;
                          continue;
                        }
                        const int b =
                            std::clamp(static_cast<int>((t - t_min) / kBin_s), 0, bins - 1);
                        (*out)[o] = rotations[static_cast<std::size_t>(b)] * points[i] +
                                    translations[static_cast<std::size_t>(b)];
                      }
                    });
}

}  // namespace slammot
