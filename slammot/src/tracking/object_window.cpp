#include "slammot/tracking/object_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "slammot/core/angles.hpp"
#include "slammot/factors/constant_velocity_factor.hpp"
#include "slammot/factors/ctrv_motion_factor.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/tracking/ctrv.hpp"
#include "slammot/tracking/detection_covariance.hpp"
#include "slammot/tracking/prediction_confidence.hpp"
#include "slammot/tracking/prediction_gate.hpp"

namespace slammot {
namespace {

double egoYaw(const double* ego_block) {
  const Eigen::Vector3d x_axis = fromEgoPoseBlock(ego_block).linear().col(0);
  return std::atan2(x_axis.y(), x_axis.x());
}

bool sameClass(const TrackerConfig& config, ObjectClass a, ObjectClass b) {
  return !config.lifecycle.class_aware || kittiEvalClass(a) == kittiEvalClass(b);
}

}  // namespace

PerceptionComponent perceptionComponentFor(const TrackerConfig& config, const Track& track,
                                           const Detection& detection_ego, int detection_index,
                                           const double* ego_block) {
  Box3 box = detection_ego.box_sensor;
  if (config.lifecycle.correct_yaw_flips &&
      std::abs(angleDiff(box.yaw_rad + egoYaw(ego_block), track.current().pose[3])) > M_PI / 2.0) {
    box.yaw_rad = wrapAngle(box.yaw_rad + M_PI);
  }
  const double weight = config.confidence.weight_by_detection_confidence
                            ? std::max(detection_ego.confidence, 1e-3)
                            : 1.0;
  return makePerceptionComponent(
      detection_index, box,
      detectionCovariance(config, detection_ego.cls, box.center_m, detection_ego.confidence),
      weight);
}

ObjectWindow::ObjectWindow(const TrackerConfig& config) : config_(config) {
  config_.window.window_frames = std::max(config_.window.window_frames, 2);
}

void ObjectWindow::beginFrame(int frame_index, double stamp_s,
                              std::vector<Detection> detections_ego, double* ego_block) {
  if (ego_block == nullptr) throw std::invalid_argument("ObjectWindow::beginFrame: null ego block");
  if (!frames_.empty() && !(stamp_s > frames_.back().stamp_s)) {
    throw std::invalid_argument("ObjectWindow::beginFrame: stamps must increase");
  }
  frames_.push_back({frame_index, stamp_s, ego_block, std::move(detections_ego)});
  while (static_cast<int>(frames_.size()) > config_.window.window_frames) frames_.pop_front();
  for (Track& t : tracks_) {
    const ObjectNode& last = t.current();
    const CtrvState predicted = predictMotion(t.state(), stamp_s - last.stamp_s,
                                              config_.model(t.cls).constant_velocity_motion);
    t.nodes.push_back({frame_index, stamp_s, predicted.pose, predicted.velocity, -1});
    while (static_cast<int>(t.nodes.size()) > config_.window.window_frames) t.nodes.pop_front();
    t.c_hat = predictConfidence(t.c_pre, config_.confidence.alpha);  // Eq. 1
    ++t.age_frames;
  }
  const std::size_t n_det = frames_.back().detections.size();
  excluded_.assign(tracks_.size(), std::vector<char>(n_det, 0));
  prediction_gate_costs_.assign(tracks_.size(), {});
  if (config_.gate.gate_with_prediction_covariance) computePredictionGateCosts();
  associations_.assign(tracks_.size(), -1);
  gated_costs_.assign(tracks_.size(), 0.0);
  current_factors_.assign(tracks_.size(), nullptr);
}

void ObjectWindow::computePredictionGateCosts() {
  const WindowFrame& f = frames_.back();
  const std::size_t n_det = f.detections.size();
  const Eigen::Isometry3d T_world_ego = fromEgoPoseBlock(f.ego_block);
  std::vector<Eigen::Vector3d> det_world(n_det);
  for (std::size_t j = 0; j < n_det; ++j)
    det_world[j] = T_world_ego * f.detections[j].box_sensor.center_m;
  for (std::size_t ti = 0; ti < tracks_.size(); ++ti) {
    const Track& t = tracks_[ti];
    auto& costs = prediction_gate_costs_[ti];
    costs.assign(n_det, std::numeric_limits<double>::infinity());
    const double scale = predictionGateScale(config_, t);
    const double trace_p = trackPriorCovariance(config_, t).trace();
    const Eigen::Vector3d p(t.current().pose[0], t.current().pose[1], t.current().pose[2]);
    for (std::size_t j = 0; j < n_det; ++j) {
      const Detection& d = f.detections[j];
      if (!sameClass(config_, d.cls, t.cls)) continue;
      const double reach2 = scale * (trace_p + detectorNoiseTrace(config_, d.cls));
      if ((det_world[j] - p).squaredNorm() > reach2) continue;
      costs[j] = predictionGateCost(config_, t, d, f.ego_block);  // Eq. 7'
    }
  }
}

void ObjectWindow::rebindEgoBlock(int frame_index, double* ego_block) {
  for (WindowFrame& f : frames_) {
    if (f.frame_index == frame_index) f.ego_block = ego_block;
  }
}

const WindowFrame* ObjectWindow::frameByIndex(int frame_index) const {
  for (const WindowFrame& f : frames_) {
    if (f.frame_index == frame_index) return &f;
  }
  return nullptr;
}

std::vector<PerceptionComponent> ObjectWindow::componentsFor(
    const Track& track, const WindowFrame& frame, const std::vector<char>* excluded,
    const std::vector<double>* gate_costs) const {
  std::vector<PerceptionComponent> out;
  out.reserve(frame.detections.size());
  for (std::size_t j = 0; j < frame.detections.size(); ++j) {
    if (excluded != nullptr && (*excluded)[j]) continue;
    if (gate_costs != nullptr && !((*gate_costs)[j] < config_.gate.prediction_gate_chi2)) continue;
    const Detection& d = frame.detections[j];
    if (!sameClass(config_, d.cls, track.cls)) continue;
    out.push_back(perceptionComponentFor(config_, track, d, static_cast<int>(j), frame.ego_block));
  }
  return out;
}

void ObjectWindow::addToProblem(ceres::Problem& problem, const EgoDecoupling* decoupling) {
  if (frames_.empty()) return;
  current_factors_.assign(tracks_.size(), nullptr);
  int blocks = 0;
  for (const WindowFrame& f : frames_) {
    if (!problem.HasParameterBlock(f.ego_block)) {
      throw std::logic_error("ObjectWindow::addToProblem: ego block of frame " +
                             std::to_string(f.frame_index) + " is not in the problem");
    }
  }
  for (std::size_t ti = 0; ti < tracks_.size(); ++ti)
    blocks += addTrackToProblem(problem, ti, decoupling);
  last_residual_blocks_ = blocks;
}

int ObjectWindow::addTrackToProblem(ceres::Problem& problem, std::size_t ti,
                                    const EgoDecoupling* decoupling) {
  const WindowFrame& current = frames_.back();
  const double held_gate = std::numeric_limits<double>::infinity();  // past associations are held
  int blocks = 0;
  Track& t = tracks_[ti];
  if (!t.velocity_initialised || t.nodes.size() < 2) return blocks;
  const bool cv = config_.model(t.cls).constant_velocity_motion;
  const bool held_ego =
      decoupling != nullptr && (horizontalSpeed(t.state(), cv) < decoupling->below_speed_mps ||
                                t.hits < decoupling->min_track_hits);
  auto egoFor = [&](double* block) {
    double* held = held_ego ? decoupling->held_block(block) : nullptr;
    return held != nullptr ? held : block;
  };
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    ObjectNode& n = t.nodes[i];
    problem.AddParameterBlock(n.pose.data(), kObjectPoseSize);
    problem.AddParameterBlock(n.velocity.data(), kObjectVelocitySize);
    if (i == 0) {  // fixed-lag anchor
      problem.SetParameterBlockConstant(n.pose.data());
      problem.SetParameterBlockConstant(n.velocity.data());
      continue;
    }
    ObjectNode& p = t.nodes[i - 1];
    const double dt = n.stamp_s - p.stamp_s;
    const CtrvNoiseConfig& q = config_.model(t.cls).process_noise;
    problem.AddResidualBlock(CtrvMotionFactor::Create(dt, ctrvMotionSqrtInformation(q, dt), cv),
                             nullptr, p.pose.data(), p.velocity.data(), n.pose.data());  // Eq. 11
    problem.AddResidualBlock(ConstantVelocityFactor::Create(velocitySqrtInformation(q, dt, cv)),
                             nullptr, p.velocity.data(), n.velocity.data());  // Eq. 12
    blocks += 2;
    const bool is_current = (i + 1 == t.nodes.size()) && n.frame_index == current.frame_index;
    if (is_current) {
      const bool pre_gated = config_.gate.gate_with_prediction_covariance;
      auto components = componentsFor(t, current, &excluded_[ti],
                                      pre_gated ? &prediction_gate_costs_[ti] : nullptr);
      if (components.empty()) continue;
      const double c_gate = config_.confidence.use_prediction_confidence ? t.c_hat : 1.0;
      // Pre-gated components are all admissible: no null component in the mixture.
      const double sigma =
          pre_gated ? std::numeric_limits<double>::infinity() : config_.gate.gate_sigma;
      auto* factor = MaxMixturePerceptionFactor::Create(std::move(components), c_gate, sigma);
      problem.AddResidualBlock(factor, nullptr, n.pose.data(),
                               egoFor(current.ego_block));  // Eq. 10
      current_factors_[ti] = factor;
      ++blocks;
    } else if (n.detection_index >= 0) {
      const WindowFrame* f = frameByIndex(n.frame_index);
      if (f == nullptr) continue;
      std::vector<PerceptionComponent> held{perceptionComponentFor(
          config_, t, f->detections[n.detection_index], n.detection_index, f->ego_block)};
      problem.AddResidualBlock(MaxMixturePerceptionFactor::Create(std::move(held), 1.0, held_gate),
                               nullptr, n.pose.data(), egoFor(f->ego_block));
      ++blocks;
    }
  }
  return blocks;
}

bool ObjectWindow::resolveAssociations() {
  if (frames_.empty()) return false;
  const double* ego = frames_.back().ego_block;
  // (detection, gated cost, track id, track index) of every track that selected a detection.
  std::vector<std::tuple<int, double, int, std::size_t>> claims;
  for (std::size_t ti = 0; ti < tracks_.size(); ++ti) {
    associations_[ti] = -1;
    gated_costs_[ti] = 0.0;
    const MaxMixturePerceptionFactor* f = current_factors_[ti];
    if (f == nullptr) continue;
    const auto s = f->select(tracks_[ti].current().pose.data(), ego);
    if (s.component < 0) continue;
    const int det = f->components()[s.component].detection_index;
    const double cost = config_.gate.gate_with_prediction_covariance
                            ? prediction_gate_costs_[ti][det]
                            : s.gated_cost;
    claims.emplace_back(det, cost, tracks_[ti].id, ti);
  }
  std::sort(claims.begin(), claims.end());
  bool changed = false;
  for (std::size_t k = 0; k < claims.size(); ++k) {
    const auto& [det, cost, id, ti] = claims[k];
    (void)id;
    if (k > 0 && std::get<0>(claims[k - 1]) == det) {
      excluded_[ti][det] = 1;  // lost the conflict: not a component next round
      changed = true;
      continue;
    }
    associations_[ti] = det;
    gated_costs_[ti] = cost;
  }
  current_factors_.assign(tracks_.size(), nullptr);
  return changed;
}

}  // namespace slammot
