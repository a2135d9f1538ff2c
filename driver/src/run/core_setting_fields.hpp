#pragma once
// The table behind core_settings.cpp: every settable field of TrackerConfig (its groups
// ConfidenceConfig, GateConfig, LifecycleConfig, WindowConfig, UnknownEgoConfig, whose YAML names
// are flat, and its nested DetectionNoiseConfig, CtrvNoiseConfig, Ab3dmotConfig), OdometryConfig
// and JointConfig, by its YAML name (= the member's name, but for unknown_ego_*). Private to
// driver/src/run.

#include <variant>
#include <vector>

#include "slammot/pipeline/slam_mot_config.hpp"

namespace slammot::driver::core_fields {

/// One settable field: its YAML name and where it lives in the struct.
template <typename S>
struct Field {
  const char* name;
  std::variant<double S::*, int S::*, bool S::*> member;
};
template <typename S>
using Table = std::vector<Field<S>>;

/// Each struct's fields. Not listed: TrackerConfig::method (--method), the tracker's nested
/// blocks (their own tables), OdometryConfig::remove_dynamic (--keep-dynamic-points).
const Table<DetectionNoiseConfig>& detectionNoiseFields();
const Table<CtrvNoiseConfig>& processNoiseFields();
const Table<Ab3dmotConfig>& ab3dmotFields();
const Table<ClassModel>& classModelFields();
const Table<ConfidenceConfig>& confidenceFields();
const Table<GateConfig>& gateFields();
const Table<LifecycleConfig>& lifecycleFields();
const Table<WindowConfig>& windowFields();
const Table<UnknownEgoConfig>& unknownEgoFields();
const Table<OdometryConfig>& odometryFields();
const Table<JointConfig>& jointFields();

}  // namespace slammot::driver::core_fields
