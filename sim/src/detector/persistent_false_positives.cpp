#include "sim/detector/persistent_false_positives.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "false_positives.hpp"
#include "sim/detector/detector_model.hpp"
#include "slammot/core/angles.hpp"

namespace slammot::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// KITTI class mean sizes (Frustum-PointNet: car 3.88 x 1.63 x 1.53, pedestrian 0.84 x 0.66 x
/// 1.76, cyclist 1.76 x 0.60 x 1.73 m) with a small spread, so phantoms look like their class.
Box3 classSize(ObjectClass cls, const double n[3]) {
  Box3 b;
  if (cls == ObjectClass::kPedestrian) {
    b.length_m = std::clamp(0.84 + 0.1 * n[0], 0.5, 1.2);
    b.width_m = std::clamp(0.66 + 0.08 * n[1], 0.4, 1.0);
    b.height_m = std::clamp(1.76 + 0.1 * n[2], 1.4, 2.0);
  } else if (cls == ObjectClass::kCyclist) {
    b.length_m = std::clamp(1.76 + 0.15 * n[0], 1.3, 2.2);
    b.width_m = std::clamp(0.60 + 0.08 * n[1], 0.4, 0.9);
    b.height_m = std::clamp(1.73 + 0.1 * n[2], 1.4, 2.0);
  } else {
    b.length_m = std::clamp(3.88 + 0.35 * n[0], 2.8, 5.5);
    b.width_m = std::clamp(1.63 + 0.12 * n[1], 1.3, 2.1);
    b.height_m = std::clamp(1.53 + 0.12 * n[2], 1.2, 2.0);
  }
  return b;
}

bool isWall(std::int32_t id) { return id == kHitBuilding || id == kHitObstacle; }

const GroundTruthObject* findObject(const GroundTruthFrame& gt, int id) {
  for (const GroundTruthObject& o : gt.objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

}  // namespace

/// This frame's static clutter: birth candidates (wall or parked-car returns in the fp range) and,
/// for the visibility test, every wall return in world coordinates.
struct PersistentFalsePositives::Clutter {
  detail::ClutterPicker candidates;
  std::vector<Eigen::Vector3d> wall_world;
};

PersistentFalsePositives::PersistentFalsePositives(std::uint64_t seed)
    : rng_{std::mt19937_64(seed), std::mt19937_64(seed ^ 0x9E3779B97F4A7C15ull),
           std::mt19937_64(seed ^ 0xD1B54A32D192ED03ull)} {}

std::mt19937_64& PersistentFalsePositives::rng(ObjectClass cls) {
  return rng_[cls == ObjectClass::kPedestrian ? 1 : cls == ObjectClass::kCyclist ? 2 : 0];
}

void PersistentFalsePositives::birth(ObjectClass cls, const PersistentFpClass& params,
                                     double range_exponent, const Clutter& clutter,
                                     const Frame& frame, const GroundTruthFrame& gt,
                                     double ground_z) {
  std::mt19937_64& g = rng(cls);
  std::uniform_real_distribution<double> u01;
  std::normal_distribution<double> n01;
  // Every draw of a birth is taken before placement, so the stream does not depend on the scene.
  const double u_pick = u01(g), u_a = u01(g), u_b = u01(g);
  const double n_size[3] = {n01(g), n01(g), n01(g)};
  const bool long_mode = u01(g) < params.long_lifetime_fraction;
  const double mean =
      long_mode ? params.long_mean_lifetime_frames : params.short_mean_lifetime_frames;
  std::geometric_distribution<int> extra(1.0 / (1.0 + mean - params.min_lifetime_frames));
  std::exponential_distribution<double> level(1.0 / params.scoreMeanExcess(long_mode));
  Phantom ph;
  ph.long_mode = long_mode;
  ph.frames_left = static_cast<int>(params.min_lifetime_frames) + extra(g);
  ph.score_level = level(g);
  if (clutter.candidates.empty()) return;
  const std::size_t i = clutter.candidates.pick(u_pick, range_exponent);
  ph.id = next_id_++;
  ph.cls = cls;
  ph.anchor_object = gt.point_hit_id[i];
  const Eigen::Vector3d q = frame.points.xyz_m[i].cast<double>();
  ph.anchor_world = gt.T_world_ego * q;
  Box3 b = classSize(cls, n_size);
  const GroundTruthObject* parked =
      isWall(ph.anchor_object) ? nullptr : findObject(gt, ph.anchor_object);
  if (parked != nullptr) {
    detail::placeBesideParked(parked->box_world, u_a, u_b, b);  // as the i.i.d. clutter does
  } else {
    // Straddling the wall, standing on the ground, at a random heading; fixed in the world.
    const Eigen::Vector2d dir = q.head<2>().normalized();
    Box3 s = b;
    s.center_m.head<2>() = q.head<2>() - dir * (0.5 * b.width_m * u_a);
    s.center_m.z() = ground_z + 0.5 * b.height_m;
    s.yaw_rad = wrapAngle(2.0 * kPi * u_b);
    b = transformBox(gt.T_world_ego, s);
  }
  ph.box_world = b;
  live_.push_back(ph);
}

bool PersistentFalsePositives::anchorInView(const Phantom& ph, const DetectorConfig& config,
                                            const Clutter& clutter,
                                            const GroundTruthFrame& gt) const {
  const PersistentFpParams& p = config.profile.persistent_fp;
  if (!isWall(ph.anchor_object)) {
    const GroundTruthObject* o = findObject(gt, ph.anchor_object);
    return o != nullptr && o->points_on_object >= p.anchor_min_points;
  }
  const double r2 = p.anchor_radius_m * p.anchor_radius_m;
  int seen = 0;
  for (const Eigen::Vector3d& w : clutter.wall_world) {
    if ((w - ph.anchor_world).squaredNorm() <= r2 && ++seen >= p.anchor_min_points) return true;
  }
  return false;
}

PersistentFalsePositives::Clutter PersistentFalsePositives::collectClutter(
    const DetectorProfile& p, const Frame& frame, const GroundTruthFrame& gt) {
  Clutter clutter;
  if (gt.point_hit_id.size() == frame.points.size()) {
    std::unordered_set<int> parked;
    for (const GroundTruthObject& o : gt.objects) {
      if (o.parked) parked.insert(o.id);
    }
    const double r_min2 = p.fp_min_range_m * p.fp_min_range_m;
    const double r_max2 = p.fp_max_range_m * p.fp_max_range_m;
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      const std::int32_t id = gt.point_hit_id[i];
      const bool wall = isWall(id);
      if (!wall && (id < 0 || parked.count(id) == 0)) continue;
      const Eigen::Vector3d q = frame.points.xyz_m[i].cast<double>();
      if (wall) clutter.wall_world.push_back(gt.T_world_ego * q);
      const double r2 = q.head<2>().squaredNorm();
      if (r2 >= r_min2 && r2 <= r_max2) clutter.candidates.add(i, r2);
    }
  }
  return clutter;
}

void PersistentFalsePositives::step(const DetectorConfig& config, const Frame& frame,
                                    const GroundTruthFrame& gt, std::vector<Detection>& out,
                                    std::vector<int>& phantom_ids) {
  const DetectorProfile& p = config.profile;
  const PersistentFpParams& pfp = p.persistent_fp;
  const Clutter clutter = collectClutter(p, frame, gt);
  const double ground_z = detail::groundZ(frame, gt, config.ground_z_sensor_m);
  const std::pair<ObjectClass, const PersistentFpClass*> classes[] = {
      {ObjectClass::kCar, &pfp.car},
      {ObjectClass::kPedestrian, &pfp.pedestrian},
      {ObjectClass::kCyclist, &pfp.cyclist}};
  for (const auto& [cls, params] : classes) {
    if (params->birth_rate_per_frame <= 0.0) continue;
    // A phantom pedestrian or cyclist is that class's detector's false positive: none without it.
    if ((cls == ObjectClass::kPedestrian && !config.pedestrian_profile) ||
        (cls == ObjectClass::kCyclist && !config.cyclist_profile))
      continue;
    const DetectorProfile& cp = cls == ObjectClass::kPedestrian ? *config.pedestrian_profile
                                : cls == ObjectClass::kCyclist  ? *config.cyclist_profile
                                                                : p;
    std::poisson_distribution<int> births(detail::sweepRate(p, params->birth_rate_per_frame));
    for (int k = births(rng(cls)); k > 0; --k)
      birth(cls, *params, cp.fp_clutter_range_exponent, clutter, frame, gt, ground_z);
  }

  // Report the living phantoms whose anchor the sensor sees; every phantom ages either way.
  const Eigen::Isometry3d T_ego_world = gt.T_world_ego.inverse();
  for (Phantom& ph : live_) {
    const PersistentFpClass& params = ph.cls == ObjectClass::kPedestrian ? pfp.pedestrian
                                      : ph.cls == ObjectClass::kCyclist  ? pfp.cyclist
                                                                         : pfp.car;
    // Per phantom: a normal distribution keeps the second value of its pair, which would carry
    // one class's generator into the next phantom's draws.
    std::mt19937_64& g = rng(ph.cls);
    std::normal_distribution<double> n01;
    std::uniform_real_distribution<double> u01;
    const double jx = n01(g), jy = n01(g), js = n01(g);
    // A profile without flicker draws nothing more, so its stream stays what it was.
    const double p_interior = params.interiorDetectProbability(ph.long_mode);
    const bool flickers = p_interior < 1.0;
    const bool dark = flickers && u01(g) >= p_interior;
    const bool first_or_last = ph.age == 0 || ph.frames_left == 1;
    ++ph.age;
    Box3 b = ph.box_world;
    b.center_m.x() += params.jitter_sigma_m * jx;
    b.center_m.y() += params.jitter_sigma_m * jy;
    const Box3 bs = transformBox(T_ego_world, b);
    const double range_m = bs.center_m.head<2>().norm();
    --ph.frames_left;
    if (range_m < p.fp_min_range_m || range_m > p.fp_max_range_m) continue;
    if (!inScope(p, bs.center_m)) continue;
    if (!anchorInView(ph, config, clutter, gt)) continue;
    if (dark && !first_or_last) continue;
    // Below the detector's output threshold this frame: not written, as a real box there is not
    // (a clamp to the floor would pile those frames' scores onto it).
    const double excess = ph.score_level + params.score_sigma * js;
    if (excess < 0.0) continue;
    const double s = p.score_floor + excess;
    Detection d;
    d.cls = ph.cls;
    d.box_sensor = bs;
    d.raw_score = rawScoreFromLatent(p, s);
    d.confidence = replayConfidence(p, d.raw_score);
    out.push_back(d);
    phantom_ids.push_back(ph.id);
  }
  live_.erase(std::remove_if(live_.begin(), live_.end(),
                             [](const Phantom& ph) { return ph.frames_left <= 0; }),
              live_.end());
}

}  // namespace slammot::sim
