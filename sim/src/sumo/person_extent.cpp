#include "person_extent.hpp"

#include <algorithm>
#include <random>

namespace slammot::sim {
namespace {

// KITTI label_02 Pedestrian rows of the 21 training sequences, one record per track (167 tracks;
// a track keeps one size): mean and standard deviation of h, w, l (eval/BENCHMARKS.md, session 8).
constexpr double kMeanH = 1.736, kSdH = 0.128;
constexpr double kMeanW = 0.681, kSdW = 0.153;
constexpr double kMeanL = 0.820, kSdL = 0.232;
constexpr double kClipSd = 2.0;  // draws beyond 2 sd (a 1 m wide or 0.35 m long box) are clipped

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const unsigned char c : s) h = (h ^ c) * 0x100000001B3ULL;
  return h;
}

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

PersonBoxes personBoxes(const Box3& type_body, const std::string& name, std::uint64_t seed) {
  std::mt19937_64 rng(splitmix(seed ^ fnv1a(name)));
  std::normal_distribution<double> n01;
  auto z = [&] { return std::clamp(n01(rng), -kClipSd, kClipSd); };
  const double zh = z(), zw = z(), zl = z();
  // The type's height stands for KITTI's mean person: a 1.3 m child type scales everything by 0.75.
  const double k = type_body.height_m / kMeanH;
  PersonBoxes out{type_body, type_body};
  out.label.height_m = k * (kMeanH + kSdH * zh);
  out.label.width_m = k * (kMeanW + kSdW * zw);
  out.label.length_m = k * (kMeanL + kSdL * zl);
  // The body is the type's at this person's height, inside the label (a narrow person's shoulders).
  const double g = out.label.height_m / type_body.height_m;
  out.body.height_m = out.label.height_m;
  out.body.width_m = std::min(g * type_body.width_m, out.label.width_m);
  out.body.length_m = std::min(g * type_body.length_m, out.label.length_m);
  // Both stand on the type body's ground point.
  const double ground = type_body.center_m.z() - 0.5 * type_body.height_m;
  out.body.center_m.z() = ground + 0.5 * out.body.height_m;
  out.label.center_m.z() = ground + 0.5 * out.label.height_m;
  return out;
}

}  // namespace slammot::sim
