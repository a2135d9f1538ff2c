#include "sim/detector/detector_emulator.hpp"

#include <algorithm>
#include <cmath>

#include "false_positives.hpp"
#include "sim/detector/detector_model.hpp"
#include "slammot/core/angles.hpp"
#include "slammot/core/iou.hpp"

namespace slammot::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kFpStreamTag = 0xF0F0A5A5C3C3E1E1ULL;
constexpr std::uint64_t kPhantomStreamTag = 0x9E3779B97F4A7C15ULL;
constexpr std::uint64_t kPedestrianFpStreamTag = 0x5BD1E9955BD1E995ULL;
constexpr std::uint64_t kCyclistFpStreamTag = 0xC2B2AE3D27D4EB4FULL;

/// AR(1) step of a standardised latent over `dt` frames: z <- a z + sqrt(1 - a^2) n, a = rho^dt,
/// so that z stays N(0, 1) and consecutive frames correlate by rho.
void arStep(double& z, double rho, int dt, double n) {
  const double a = std::pow(std::clamp(rho, 0.0, 0.999999), dt);
  z = a * z + std::sqrt(1.0 - a * a) * n;
}

/// One on/off Markov chain advanced by `dt` frames (stationary draw after a long absence).
bool markovStep(bool off, const OnOffMarkov& m, double stationary_off, int dt,
                std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01;
  if (dt > 64) return u01(rng) < stationary_off;
  for (int k = 0; k < dt; ++k) {
    const double u = u01(rng);
    off = off ? !(u < m.p_off_to_on) : (u < m.p_on_to_off);
  }
  return off;
}

struct HitSummary {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
};

}  // namespace

DetectorEmulator::DetectorEmulator(DetectorConfig config)
    : config_(std::move(config)),
      fp_rng_(mixSeed(config_.seed ^ kFpStreamTag)),
      phantoms_(mixSeed(config_.seed ^ kPhantomStreamTag)),
      fp_pedestrian_rng_(mixSeed(config_.seed ^ kPedestrianFpStreamTag)),
      fp_cyclist_rng_(mixSeed(config_.seed ^ kCyclistFpStreamTag)) {}

bool DetectorEmulator::inForcedGap(int object_id, int frame_index) const {
  return std::any_of(
      config_.forced_gaps.begin(), config_.forced_gaps.end(),
      [&](const ForcedGap& g) { return sim::inForcedGap(g, object_id, frame_index); });
}

DetectorEmulator::ObjectState& DetectorEmulator::stateFor(int object_id, int frame_index,
                                                          const DetectorProfile& p) {
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01;
  auto it = states_.find(object_id);
  if (it == states_.end()) {
    // First sight: every latent from its stationary distribution, so the first frame already has
    // the marginal statistics of any later one.
    ObjectState st;
    st.rng.seed(mixSeed(config_.seed ^
                        mixSeed(static_cast<std::uint64_t>(static_cast<std::int64_t>(object_id)))));
    st.last_frame = frame_index;
    st.detect_latent = n01(st.rng);
    for (double& z : st.center_latent) z = n01(st.rng);
    for (double& z : st.size_latent) z = n01(st.rng);
    st.yaw_latent = n01(st.rng);
    st.score_latent = n01(st.rng);
    st.random_miss_off = u01(st.rng) < config_.random_miss_rate;
    st.yaw_flipped = u01(st.rng) < p.yaw_flip_rate;
    return states_.emplace(object_id, std::move(st)).first->second;
  }
  ObjectState& st = it->second;
  const int dt = std::max(1, frame_index - st.last_frame);
  st.last_frame = frame_index;
  arStep(st.detect_latent, p.detection_latent_corr, dt, n01(st.rng));
  for (double& z : st.center_latent) arStep(z, p.center_error_corr, dt, n01(st.rng));
  for (double& z : st.size_latent) arStep(z, p.size_error_corr, dt, n01(st.rng));
  arStep(st.yaw_latent, p.yaw_error_corr, dt, n01(st.rng));
  arStep(st.score_latent, p.score_noise_corr, dt, n01(st.rng));
  st.random_miss_off =
      markovStep(st.random_miss_off,
                 onOffMarkov(config_.random_miss_rate, config_.random_miss_mean_run_frames),
                 config_.random_miss_rate, dt, st.rng);
  st.yaw_flipped =
      markovStep(st.yaw_flipped, onOffMarkov(p.yaw_flip_rate, p.yaw_flip_mean_run_frames),
                 p.yaw_flip_rate, dt, st.rng);
  return st;
}

std::vector<Detection> DetectorEmulator::detect(const Frame& frame, const GroundTruthFrame& gt) {
  std::vector<Detection> out;
  last_source_ids_.clear();
  const Eigen::Isometry3d T_ego_world = gt.T_world_ego.inverse();

  // Where each object was actually hit (sensor frame): the visible faces, for the occlusion bias.
  // Only needed when some object is occluded enough to be pulled.
  std::unordered_map<int, HitSummary> hits;
  const bool any_pull =
      std::any_of(gt.objects.begin(), gt.objects.end(), [&](const GroundTruthObject& o) {
        const DetectorProfile& p = config_.profileFor(o.cls);
        return o.visible_fraction < p.occlusion_bias_below_visible &&
               p.occlusion_bias_fraction > 0.0;
      });
  if (any_pull && gt.point_hit_id.size() == frame.points.size()) {
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      if (gt.point_hit_id[i] < 0) continue;
      HitSummary& h = hits[gt.point_hit_id[i]];
      h.sum += frame.points.xyz_m[i].cast<double>();
      ++h.count;
    }
  }

  std::vector<Box3> boxes_sensor;
  boxes_sensor.reserve(gt.objects.size());
  for (const GroundTruthObject& obj : gt.objects) {
    const Box3 gt_box = transformBox(T_ego_world, obj.box_world);
    boxes_sensor.push_back(gt_box);
    const DetectorProfile& p = config_.profileFor(obj.cls);
    ObjectState& st = stateFor(obj.id, gt.index, p);
    // Per-frame draws that are not AR(1) latents, always taken so outcomes never shift the stream.
    std::uniform_real_distribution<double> u01;
    std::normal_distribution<double> n01;
    const double u_duplicate = u01(st.rng);
    const Eigen::Vector2d duplicate_offset(n01(st.rng), n01(st.rng));

    const double range_m = gt_box.center_m.head<2>().norm();
    const double vf = std::clamp(obj.visible_fraction, 0.0, 1.0);
    const double p_det = detectionProbability(p, obj.points_on_object, vf, range_m);
    const bool seen = standardNormalCdf(st.detect_latent) < p_det && inScope(p, gt_box.center_m);
    if (!seen || st.random_miss_off || inForcedGap(obj.id, gt.index)) continue;

    // Centre error in ray coordinates (docs/simulation.md): larger along the ray than across it.
    const Eigen::Vector2d ray = range_m > 1e-6
                                    ? Eigen::Vector2d(gt_box.center_m.head<2>() / range_m)
                                    : Eigen::Vector2d::UnitX();
    const Eigen::Vector2d across(-ray.y(), ray.x());
    const CenterSigmas cs = centerSigmas(p, range_m, vf);
    Box3 box = gt_box;
    box.center_m.head<2>() +=
        cs.along_m * st.center_latent[0] * ray + cs.across_m * st.center_latent[1] * across;
    box.center_m.z() += cs.z_m * st.center_latent[2];

    // Heavily occluded: pulled toward the faces the sensor saw (centroid of the object's returns,
    // or the near face when the returns are not given).
    const double below = std::max(p.occlusion_bias_below_visible, 1e-9);
    const double pull = p.occlusion_bias_fraction * std::max(0.0, 1.0 - vf / below);
    if (pull > 0.0) {
      Eigen::Vector2d target;
      const auto h = hits.find(obj.id);
      if (h != hits.end() && h->second.count > 0) {
        target = (h->second.sum / h->second.count).head<2>();
      } else {
        const double rel = gt_box.yaw_rad - std::atan2(ray.y(), ray.x());
        const double half_depth = 0.5 * (gt_box.length_m * std::abs(std::cos(rel)) +
                                         gt_box.width_m * std::abs(std::sin(rel)));
        target = gt_box.center_m.head<2>() - 0.5 * half_depth * ray;
      }
      box.center_m.head<2>() += pull * (target - gt_box.center_m.head<2>());
    }

    const SizeSigmas ss =
        sizeSigmas(p, range_m, vf, gt_box.length_m, gt_box.width_m, gt_box.height_m);
    box.length_m =
        std::max(0.3 * gt_box.length_m, gt_box.length_m + ss.length_m * st.size_latent[0]);
    box.width_m = std::max(0.3 * gt_box.width_m, gt_box.width_m + ss.width_m * st.size_latent[1]);
    box.height_m =
        std::max(0.3 * gt_box.height_m, gt_box.height_m + ss.height_m * st.size_latent[2]);
    box.yaw_rad = wrapAngle(gt_box.yaw_rad + yawSigma(p, range_m, vf) * st.yaw_latent +
                            (st.yaw_flipped ? kPi : 0.0));

    // Score: informed by the emitted box's true quality and the evidence, but noisy.
    const double iou = iou3d(box, gt_box);
    const double s = std::max(p.score_floor, latentScoreMean(p, iou, obj.points_on_object) +
                                                 p.score_noise_sigma * st.score_latent);
    Detection d;
    d.box_sensor = box;
    d.cls = obj.cls;
    d.raw_score = rawScoreFromLatent(p, s);
    d.confidence = replayConfidence(p, d.raw_score);
    out.push_back(d);
    last_source_ids_.push_back(obj.id);

    if (u_duplicate < p.duplicate_rate) {
      Detection dup = d;
      dup.box_sensor.center_m.head<2>() += p.duplicate_sigma_m * duplicate_offset;
      const double s_dup = std::max(p.score_floor, s - p.duplicate_score_drop);
      dup.raw_score = rawScoreFromLatent(p, s_dup);
      dup.confidence = replayConfidence(p, dup.raw_score);
      out.push_back(dup);
      last_source_ids_.push_back(obj.id);
    }
  }

  // Car false positives from the main profile, then each per-class detector's own, from their own
  // streams (a config without per-class profiles draws exactly what it drew before classes).
  auto addFalsePositives = [&](const DetectorProfile& p, ObjectClass cls, std::mt19937_64& rng) {
    for (Detection& fp :
         detail::drawFalsePositives(config_, p, cls, frame, gt, boxes_sensor, rng)) {
      out.push_back(fp);
      last_source_ids_.push_back(-1);
    }
  };
  addFalsePositives(config_.profile, ObjectClass::kCar, fp_rng_);
  if (config_.pedestrian_profile)
    addFalsePositives(*config_.pedestrian_profile, ObjectClass::kPedestrian, fp_pedestrian_rng_);
  if (config_.cyclist_profile)
    addFalsePositives(*config_.cyclist_profile, ObjectClass::kCyclist, fp_cyclist_rng_);
  last_phantom_ids_.assign(out.size(), -1);
  if (config_.persistent_fp_enabled) {
    phantoms_.step(config_, frame, gt, out, last_phantom_ids_);
    last_source_ids_.resize(out.size(), -1);
  }
  return out;
}

}  // namespace slammot::sim
